#!/bin/sh
# The `graceloop gfr` command end to end (CTest): writes the test pair orbit and white LRI
# noise (bench_gfr --write-orbit), runs a d/o 12 recovery against EIGEN-6S from the data
# directory on P ranks and checks that it succeeds, writes the output and that iteration 0's
# sigma0 equals the white noise's sigma; then checks that a
# noise file at another rate and a degree above the field's both fail with a clear message
# before the heavy work. Exit 77 (skip) without the data file.
# Usage: cmd_gfr_test.sh GRACELOOP BENCH_GFR DATA_DIR WORKDIR MPIEXEC...
set -u
graceloop=$1; bench=$2; data=$3; work=$4; shift 4
tools=$(cd "$(dirname "$0")/../../tools" && pwd)
[ -f "$data/gravity/eigen-6s.gfc" ] || { echo "no $data/gravity/eigen-6s.gfc: skipped"; exit 77; }
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
"$bench" --write-orbit orbit.h5 --write-noise noise.h5 --days 1 --sigma 1e-9 >/dev/null || exit 1
"$bench" --write-orbit orbit10.h5 --write-noise noise10.h5 --days 0.5 >/dev/null || exit 1
cat > gfr.yaml <<YAML
max_degree: 12
iterations: 2
filter_order: 10
functional_model: gradient_only
reference_field: $data/gravity/eigen-6s.gfc
YAML
out=$("$@" "$graceloop" gfr gfr.yaml --orbit orbit.h5 --noise noise.h5 -o gfr.h5 2>&1); rc=$?
printf '%s\n' "$out"
[ $rc -eq 0 ] || { echo "FAIL: gfr exited $rc"; exit 1; }
[ -f gfr.h5 ] || { echo "FAIL: no gfr.h5"; exit 1; }
# Read from gfr.h5, not from the log: its sigma0 per iteration (the declared layout,
# tools/layout.json). Two iterations were asked for, and iteration 0 weights with P = I, so
# sigma0 = sqrt(v^T v / redundancy) estimates the white noise's sigma = 1e-9 m/s^2 (the field
# is the reference, so the residuals are the noise minus what the unknowns absorb, which the
# redundancy accounts for): within 3 % (17,280 samples: the estimate's own scatter is
# 1/sqrt(2 n) = 0.5 %).
/usr/bin/python3 - gfr.h5 "$tools" <<'PY' || { echo "FAIL: gfr.h5's sigma0"; exit 1; }
import sys
import h5py
sys.path.insert(0, sys.argv[2])
import graceloop_layout as layout
with h5py.File(sys.argv[1], "r") as f:
    s = f[layout.path("gfr", "sigma0")][:]
print(f"sigma0 per iteration {list(s)} m/s^2 (white noise sigma 1e-9)")
sys.exit(0 if len(s) == 2 and 0.97 < s[0] / 1e-9 < 1.03 else 1)
PY
# Noise on other epochs than the orbit.
out=$("$@" "$graceloop" gfr gfr.yaml --orbit orbit.h5 --noise noise10.h5 -o bad.h5 2>&1); rc=$?
printf '%s\n' "$out"
[ $rc -eq 1 ] && printf '%s\n' "$out" | grep -q "differs from the orbit" || { echo "FAIL: mismatched noise accepted"; exit 1; }
# Degree above the reference field's (EIGEN-6S: 240).
sed 's/max_degree: 12/max_degree: 300/' gfr.yaml > deg.yaml
out=$("$@" "$graceloop" gfr deg.yaml --orbit orbit.h5 -o bad.h5 2>&1); rc=$?
printf '%s\n' "$out"
[ $rc -eq 1 ] && printf '%s\n' "$out" | grep -q "max_degree" || { echo "FAIL: degree above the field's accepted"; exit 1; }
[ ! -f bad.h5 ] || { echo "FAIL: bad.h5 written"; exit 1; }
echo "cmd_gfr_test: ok"
