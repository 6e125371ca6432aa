# Issue 24's trade-off campaign: what the panels cost in lifetime and propellant, and whether
# drag compensation removes their penalty on the recovery. The standard, single-top and
# double-top shapes (c_D 3.0, the double panels also at 4.5) at the paper's height (Leipner et
# al.'s states, mean 477 km) and at 400 km (polar), the standard and double-top shapes also on a
# MAGIC-like 70 deg orbit at 420 km; each flying free and drag compensated (the variants: a
# proportional mini ion thruster, 30 kg of propellant, the loop at 1 s and 10 mHz). A month's
# recovery at d/o 40 per scenario (remove the gfr override for d/o 90: 5-9 hours more on 2
# cores), and the lifetime of A from the same start (the lifetime stage). Its results and the
# answer: docs/tradeoff/ (about 2 hours on 2 cores; the run resumes: each finished stage is
# kept, so it may run in parts, e.g. `--stages`, `--scenario-index i` or Slurm array tasks).
# Run: mpirun -np P graceloop run jobs/tradeoff.yaml -o runs/tradeoff
name: tradeoff
scenarios:
  - ../configs/scenarios/tradeoff/standard_paper.yaml
  - ../configs/scenarios/tradeoff/single_top_paper.yaml
  - ../configs/scenarios/tradeoff/double_top_paper.yaml
  - ../configs/scenarios/tradeoff/double_top_cd4.5_paper.yaml
  - ../configs/scenarios/tradeoff/standard_400.yaml
  - ../configs/scenarios/tradeoff/single_top_400.yaml
  - ../configs/scenarios/tradeoff/double_top_400.yaml
  - ../configs/scenarios/tradeoff/double_top_cd4.5_400.yaml
  - ../configs/scenarios/tradeoff/standard_inclined.yaml
  - ../configs/scenarios/tradeoff/double_top_inclined.yaml
variants:
  free: {}
  compensated:
    satellites:
      A: {platform: {mode: drag_compensated, thruster: ../../thrusters/mini_ion.yaml, propellant_kg: 30}}
      B: {platform: {mode: drag_compensated, thruster: ../../thrusters/mini_ion.yaml, propellant_kg: 30}}
    # Through solar cycle 24 (2008-12 to 2019-12): the tank (30 kg) outlasts any cap. No c_D runs:
    # at a held height the thrust is the drag, so the propellant scales as c_D (x0.8, x1.2 exactly,
    # while the thruster does not saturate; docs/tradeoff/README.md).
    lifetime: {max_years: 12, c_d_factors: []}
overrides:
  gfr: {max_degree: 40}        # d/o 40, not 90: docs/tradeoff/README.md says why
  lifetime: {satellites: [A]}  # A and B of one shape and height agree to 0.2 % (docs/lifetime.md)
stages: [lut, orbit, noise, lifetime, gfr, report]
gfr_ranks: group   # each scenario's recovery on one rank, two at a time
slurm:
  prepare: {time: "02:00:00", mem: 4G}
  gfr: {ntasks: 8, time: "04:00:00", mem: 16G}
  report: {time: "00:30:00", mem: 2G}
