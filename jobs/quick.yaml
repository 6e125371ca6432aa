# The README's default campaign: three shapes of Leipner et al. (standard c_D 2.25, single and
# double panels on top, c_D 3.0) for 4 days instead of a month, with coarser force tables and
# the gravity field recovered to degree 30 instead of 90 (4 days give ~62 revolutions, enough
# for degree 30 by the Colombo-Nyquist rule, 2L <= revolutions). Under 10 minutes on 2 cores
# (docs/performance.md). Run: mpirun -np 2 graceloop run jobs/quick.yaml -o runs/quick
name: quick
scenarios:
  - ../configs/scenarios/standard.yaml
  - ../configs/scenarios/single_top.yaml
  - ../configs/scenarios/double_top.yaml
stages: [lut, orbit, noise, gfr, report]
overrides:
  span_days: 4
  lut: {resolution_deg: 2.0}
  gfr: {max_degree: 30}
gfr_ranks: all
slurm:
  prepare: {time: "00:20:00", mem: 2G}
  gfr: {ntasks: 2, time: "00:20:00", mem: 2G}
  report: {time: "00:10:00", mem: 1G}
