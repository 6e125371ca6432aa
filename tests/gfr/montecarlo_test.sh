#!/bin/sh
# Issue 12's integration acceptance (CTest, label montecarlo): the quick campaign's standard
# scenario (4 days at 5 s; its lut and orbit stages run here on P ranks), then `graceloop
# montecarlo` with K = 8 noise realisations (seeds 20080108..+7, the campaign's noise budget
# from the orbit's mean conditions) recovered to d/o 20 with the default model (welch, 4
# solutions), with `budget` and with `paper`. Checks (montecarlo_check.py): formal / Monte-Carlo
# true degree RMS in [0.67, 1.5] at every degree 2..20 and pooled RMS(true/formal) in
# [0.8, 1.25] for welch and budget; welch's true errors at most 1.15x budget's and below
# paper's at every degree; paper fails the formal-error check (its known leakage).
# d/o 20 rather than the campaign's 30 (issue 25: the same checks at ~0.4 of the cost, each
# solution's N of 437 unknowns instead of 957). Measured on 2 ranks: welch 0.866..1.278,
# pooled 0.985; budget 0.864..1.287, 0.976; paper 9.0..36.4, 0.044 (fails, as it must);
# welch/budget at most 1.014, welch/paper at most 0.807 -- the margins of the d/o 30 run
# (docs/gfr.md) kept.
# Exit 77 (skip) without the data directory.
# Usage: montecarlo_test.sh GRACELOOP SOURCE_DIR DATA_DIR WORKDIR MPIEXEC...
set -u
graceloop=$1; src=$2; data=$3; work=$4; shift 4
[ -f "$data/gravity/eigen-6s.gfc" ] || { echo "no $data/gravity/eigen-6s.gfc: skipped"; exit 77; }
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
export GRACELOOP_DATA="$data"
"$@" "$graceloop" run "$src/jobs/quick.yaml" -o run --scenario-index 0 --stages lut,orbit || { echo "FAIL: orbit"; exit 1; }
cat > mc.yaml <<YAML
orbit: run/standard/orbit.h5
realisations: 8
models: [welch, budget, paper]
noise:
  scenario: paper-2008-01
  seed: 20080108
  sampling_s: 5
  duration_s: 345605
  accelerometer: $src/configs/instruments/sgrs.yaml
  lri: $src/configs/instruments/lri_2033.yaml
gfr:
  max_degree: 20
  iterations: 4
YAML
"$@" "$graceloop" montecarlo mc.yaml -o mc || { echo "FAIL: montecarlo exited $?"; exit 1; }
/usr/bin/python3 "$src/tests/gfr/montecarlo_check.py" mc/montecarlo.h5
