# Beyond Leipner et al.: its shapes under high solar activity. Leipner et al.'s runs at 2008-01-08
# (solar minimum, F10.7 ~ 72) moved to 2002-01-08 00:00 UTC (cycle 23's maximum: observed
# F10.7 192.6, 81-day mean ~220, Ap 3-19 in the days around), the same initial GCRF states,
# a month at 5 s, recovery to d/o 90. Four of the nine runs: the standard shape, the single
# and double panels on top at c_D 3.0, and the double panels on top at c_D 4.5 (the largest
# drag of the c_D study). The answer: docs/solar-max/README.md.
# Run: mpirun -np P graceloop run jobs/solar-max.yaml -o runs/solar-max   (or `graceloop slurm`)
name: solar-max
scenarios:
  - ../configs/scenarios/standard.yaml
  - ../configs/scenarios/single_top.yaml
  - ../configs/scenarios/double_top.yaml
  - ../configs/scenarios/double_top_cd4.5.yaml
stages: [lut, orbit, noise, gfr, report]
overrides:
  epoch_utc: "2002-01-08T00:00:00"
gfr_ranks: all
slurm:
  prepare: {time: "01:00:00", mem: 4G}
  gfr: {ntasks: 8, time: "04:00:00", mem: 16G}
  report: {time: "00:30:00", mem: 4G}
