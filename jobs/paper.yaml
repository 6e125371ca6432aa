# Leipner et al.'s nine runs at its resolution: epoch 2008-01-08 00:00 UTC, 30 days, output and
# observations every 5 s, gravity forces and recovery to degree and order 90. The c_D study's
# shape is named once "top" and once "bottom" in Leipner et al., so both are run.
# Run: mpirun -np P graceloop run jobs/paper.yaml -o runs/paper   (or `graceloop slurm`)
name: paper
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
gfr_ranks: all
slurm:
  prepare: {time: "01:00:00", mem: 4G}
  gfr: {ntasks: 8, time: "04:00:00", mem: 16G}
  report: {time: "00:30:00", mem: 4G}
