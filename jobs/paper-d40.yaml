# The paper campaign (jobs/paper.yaml: nine scenarios, one month from 2008-01-08, 5 s, orbit
# forces to d/o 90) with the gravity recovery to degree 40 instead of 90: a run that fits a
# 2-core workstation in about an hour (the assembly grows with the square of the unknowns: d/o 90
# has 4.9x the unknowns of d/o 40 and takes ~25x as long; docs/performance.md). Its report is docs/paper-campaign/d40/.
# Run: mpirun -np 2 graceloop run jobs/paper-d40.yaml -o runs/paper
name: paper-d40
scenarios:
  - ../configs/scenarios/standard.yaml
  - ../configs/scenarios/single_top.yaml
  - ../configs/scenarios/single_bottom.yaml
  - ../configs/scenarios/double_top.yaml
  - ../configs/scenarios/double_bottom.yaml
  - ../configs/scenarios/double_top_cd2.65.yaml
  - ../configs/scenarios/double_top_cd4.5.yaml
  - ../configs/scenarios/double_bottom_cd2.65.yaml
  - ../configs/scenarios/double_bottom_cd4.5.yaml
stages: [lut, orbit, noise, gfr, report]
overrides:
  gfr: {max_degree: 40}
gfr_ranks: group   # each scenario on one rank, two at a time: no rank waits for another
