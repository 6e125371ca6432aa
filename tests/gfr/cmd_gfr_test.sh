#!/bin/sh
# The `graceloop gfr` command end to end (CTest): writes the test pair orbit and white LRI
# noise (bench_gfr --write-orbit), runs a d/o 12 recovery against EIGEN-6S from the data
# directory on P ranks and checks that it succeeds, writes the output and that iteration 0's
# sigma0 equals the white noise's sigma; then checks that a
# noise file at another rate and a degree above the field's both fail with a clear message
# before the heavy work; and exports the recovered field as ICGEM 2.0 (graceloop export gfc).
# Exit 77 (skip) without the data file.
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
# The recovered field out as ICGEM 2.0 (graceloop export gfc), read back by an independent
# parser here: every coefficient and formal error equal, bit for bit, to gfr.h5's solution; the
# header keys (GM, radius and tide system of the reference, errors formal, format icgem2.0);
# C00 = 1 and degree 1 zero below min_degree. Then graceloop's own reader takes the file
# (the probe evaluates it), and an orbit file is refused as input.
"$graceloop" export gfc gfr.h5 -o field.gfc || { echo "FAIL: export gfc"; exit 1; }
/usr/bin/python3 - gfr.h5 field.gfc "$tools" <<'PY' || { echo "FAIL: field.gfc against gfr.h5"; exit 1; }
import sys
import h5py
sys.path.insert(0, sys.argv[3])
import graceloop_layout as layout
head, rows, body = {}, {}, False
for line in open(sys.argv[2]):
    tok = line.split()
    if not tok:
        continue
    if tok[0] == "end_of_head":
        body = True
    elif body:
        assert tok[0] == "gfc", line
        rows[(int(tok[1]), int(tok[2]))] = [float(t) for t in tok[3:7]]
    elif len(tok) == 2:
        head[tok[0]] = tok[1]
with h5py.File(sys.argv[1], "r") as f:
    C, S = f[layout.path("gfr", "solution_C")][:], f[layout.path("gfr", "solution_S")][:]
    sC, sS = f[layout.path("gfr", "formal_C")][:], f[layout.path("gfr", "formal_S")][:]
    L, gm, R = int(f.attrs["max_degree"]), float(f.attrs["gm_m3_s2"]), float(f.attrs["radius_m"])
assert head["format"] == "icgem2.0" and head["errors"] == "formal" and head["norm"] == "fully_normalized", head
assert head["tide_system"] == "tide_free" and int(head["max_degree"]) == L, head
assert float(head["earth_gravity_constant"]) == gm and float(head["radius"]) == R, head
assert len(rows) == (L + 1) * (L + 2) // 2, len(rows)
assert rows[(0, 0)][:2] == [1.0, 0.0] and rows[(1, 0)][0] == 0.0 and rows[(1, 1)][:2] == [0.0, 0.0]
bad = [(n, m) for n in range(2, L + 1) for m in range(n + 1) if rows[(n, m)] != [C[n, m], S[n, m], sC[n, m], sS[n, m]]]
assert not bad, bad[:5]
print(f"field.gfc: {len(rows)} coefficients equal to gfr.h5's bit for bit, header {head['tide_system']}, {head['errors']}")
PY
"$graceloop" --log-level warn gravity --model "$work/field.gfc" --epoch 2008-01-08T00:00:00 --itrf 0,0,7000000 >/dev/null ||
  { echo "FAIL: graceloop's reader refused field.gfc"; exit 1; }
out=$("$graceloop" export gfc orbit.h5 -o wrong.gfc 2>&1); rc=$?
[ $rc -eq 1 ] && printf '%s\n' "$out" | grep -q "export gfc needs the gfr stage" || { echo "FAIL: an orbit file exported: $out"; exit 1; }
[ ! -f wrong.gfc ] || { echo "FAIL: wrong.gfc written"; exit 1; }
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
# Two pairs (--orbit and --noise once per pair): the same pair twice gives each pair's part
# under /pairs/1 and /pairs/2 (the declared layout), weights 1 (equal sigma0), and the
# solution of the single pair (N and w exactly doubled) to 1e-12 relative; one noise file
# for two orbits, and orbits over different spans, are refused naming the option or file.
out=$("$@" "$graceloop" gfr gfr.yaml --orbit orbit.h5 --orbit orbit.h5 --noise noise.h5 --noise noise.h5 -o two.h5 2>&1); rc=$?
[ $rc -eq 0 ] || { printf '%s\n' "$out"; echo "FAIL: two pairs exited $rc"; exit 1; }
/usr/bin/python3 - gfr.h5 two.h5 "$tools" <<'PY' || { echo "FAIL: two.h5's pairs"; exit 1; }
import sys
import h5py
import numpy as np
sys.path.insert(0, sys.argv[3])
import graceloop_layout as layout
with h5py.File(sys.argv[1], "r") as one, h5py.File(sys.argv[2], "r") as two:
    x1, x2 = one[layout.path("gfr", "solution_x")][:], two[layout.path("gfr", "solution_x")][:]
    w = [two[layout.path("gfr", "pair_weight", k)][:] for k in ("1", "2")]
    r = two[layout.path("gfr", "pair_residuals_m_s2", "2")][:]
    ok = two.attrs["pairs"] == 2 and all((v == 1).all() for v in w) and len(r) == len(one[layout.path("gfr", "residuals_m_s2")][:])
    worst = np.max(np.abs(x2 - x1) / np.abs(x1))
print(f"two pairs: weights {w[1]}, worst relative difference to one pair {worst:.2e}")
sys.exit(0 if ok and worst < 1e-12 else 1)
PY
out=$("$@" "$graceloop" gfr gfr.yaml --orbit orbit.h5 --orbit orbit.h5 --noise noise.h5 -o bad.h5 2>&1); rc=$?
[ $rc -eq 1 ] && printf '%s\n' "$out" | grep -q "1 noise files for 2 orbit files" || { printf '%s\n' "$out"; echo "FAIL: one noise for two orbits accepted"; exit 1; }
out=$("$@" "$graceloop" gfr gfr.yaml --orbit orbit.h5 --orbit orbit10.h5 -o bad.h5 2>&1); rc=$?
[ $rc -eq 1 ] && printf '%s\n' "$out" | grep -q "orbit10.h5.*over one span" || { printf '%s\n' "$out"; echo "FAIL: pairs over different spans accepted"; exit 1; }
[ ! -f bad.h5 ] || { echo "FAIL: bad.h5 written"; exit 1; }
echo "cmd_gfr_test: ok"
