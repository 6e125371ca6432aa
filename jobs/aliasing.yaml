# Issue 21's aliasing campaign: the standard and the double-panel shape (c_D 3.0), each as the
# paper's polar pair alone and as a Bender double pair with a 70 deg pair at 420 km (MAGIC-like),
# times what the recovery's background gets wrong (the variants): nothing (instrument noise
# only), the ocean tide (FES2004 with a seeded 10 % error of every wave's degree RMS as the
# background: docs/gfr.md, "The ocean-tide model error"), and that plus EIGEN-6S's
# time-variable field held at its mean over the span (its variation within the span aliases).
# The truth has every force model on (configs/scenarios/aliasing/). Committed results:
# docs/aliasing/ (reduced: 4 days at d/o 30, the README there says why).
# Run: mpirun -np P graceloop run jobs/aliasing.yaml -o runs/aliasing
name: aliasing
scenarios:
  - ../configs/scenarios/aliasing/standard.yaml
  - ../configs/scenarios/aliasing/standard_double_pair.yaml
  - ../configs/scenarios/aliasing/standard_inclined.yaml
  - ../configs/scenarios/aliasing/double_top.yaml
  - ../configs/scenarios/aliasing/double_top_double_pair.yaml
  - ../configs/scenarios/aliasing/double_top_inclined.yaml
variants:
  none: {}
  ocean_tides: {gfr: {background: {ocean_tides: {enabled: true, error_relative: 0.1}}}}
  ocean_tides_his: {gfr: {background: {ocean_tides: {enabled: true, error_relative: 0.1}, time_variable: mean}}}
stages: [lut, orbit, noise, gfr, report]
overrides:
  span_days: 4
  lut: {resolution_deg: 2.0}
  gfr: {max_degree: 30}
gfr_ranks: all
slurm:
  prepare: {time: "00:30:00", mem: 2G}
  gfr: {ntasks: 2, time: "00:30:00", mem: 2G}
  report: {time: "00:10:00", mem: 1G}
