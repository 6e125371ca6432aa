#!/usr/bin/env bash
# Noise of the user's own end to end (docs/sensors.md "Noise of the user's own"): an SGRS
# instrument with a table file on y and z and an expression on z, and an LRI with a term of
# the user's own. Guards: the noise file's per-axis targets are the root sums of squares of
# each axis's components (computed here independently from the shipped budget's x target),
# the x target is the one the gravity recovery reads, the y series' Welch ASD (scipy) follows
# y's target and not x's; the LRI target includes the term; `noise budget` gives a total per
# axis; a table that ends inside the series' band is refused, naming its range and the band.
# Usage: user_asd_series.sh GRACELOOP PYTHON SRCDIR WORKDIR
set -euo pipefail
exe=$1 py=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
root="$src/../.."
cat "$root/configs/instruments/sgrs.yaml" > acc.yaml
cat >> acc.yaml <<'YAML'
  - {kind: user_asd, name: cross_track, source: "test: flat 5e-12", axes: [y, z], file: cross.csv}
  - {kind: user_asd, name: radial, source: "test: 1/f below 10 mHz", axes: [z], expression: "2e-12 * sqrt(1 + (1e-2 / f)^2)"}
YAML
printf '# cross-track test table\nfrequency_hz, asd_m_s2_rthz\n1e-5, 5e-12\n1.0, 5e-12\n' > cross.csv
cat "$root/configs/instruments/lri_2033.yaml" > lri.yaml
printf 'terms:\n  - {name: extra, source: "test: flat 1e-10 m", points: [[1.0e-5, 1.0e-10], [1.0, 1.0e-10]]}\n' >> lri.yaml
cat > settings.yaml <<'YAML'
scenario: user-asd
seed: 11
sampling_s: 5.0
duration_s: 172800
f_floor_hz: 1.0e-4
satellites: [A]
accelerometer: acc.yaml
lri: lri.yaml
YAML
"$exe" noise series settings.yaml -o noise.h5 > series.log 2>&1 || { cat series.log; exit 1; }
grep -q "y 5.*e-12, z" series.log
sed 's|lri: lri.yaml|lri: '"$root"'/configs/instruments/lri_2033.yaml|; s|accelerometer: acc.yaml|accelerometer: '"$root"'/configs/instruments/sgrs.yaml|' settings.yaml > plain.yaml
"$exe" noise series plain.yaml -o plain.h5 > /dev/null 2>&1
"$py" - noise.h5 plain.h5 "$root/tools" <<'PY'
import sys, h5py, numpy as np
from scipy.signal import welch
sys.path.insert(0, sys.argv[3])
import graceloop_layout as layout
f, p = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
fr = f[layout.path("noise", "target_frequency_hz")][:]
axes = f[layout.path("noise", "target_accelerometer_axes", "A")][:]
x = f[layout.path("noise", "target_accelerometer", "A")][:]
plain_x = p[layout.path("noise", "target_accelerometer", "A")][:]
assert axes.shape == (len(fr), 3), axes.shape
assert np.array_equal(axes[:, 0], x) and np.allclose(x, plain_x, rtol=1e-14, atol=0), "x: the shipped budget's"
y_want = np.sqrt(plain_x**2 + 5e-12**2)
z_want = np.sqrt(plain_x**2 + 5e-12**2 + (2e-12 * np.sqrt(1 + (1e-2 / fr)**2))**2)
assert np.allclose(axes[:, 1], y_want, rtol=1e-12, atol=0), np.max(np.abs(axes[:, 1] / y_want - 1))
assert np.allclose(axes[:, 2], z_want, rtol=1e-12, atol=0), np.max(np.abs(axes[:, 2] / z_want - 1))
lri, plain_lri = f[layout.path("noise", "target_lri")][:], p[layout.path("noise", "target_lri")][:]
lri_want = np.sqrt(plain_lri**2 + ((2 * np.pi * fr)**2 * 1e-10)**2)
assert np.allclose(lri, lri_want, rtol=1e-12, atol=0), np.max(np.abs(lri / lri_want - 1))
a = f[layout.path("noise", "accelerometer", "A")][:]
fw, pw = welch(a, fs=0.2, nperseg=4096, axis=0)
band = (fw > 2e-3) & (fw < 5e-2)
ratio_y = np.sqrt(np.mean(pw[band, 1] / np.interp(fw[band], fr, axes[:, 1])**2))
ratio_x = np.sqrt(np.mean(pw[band, 0] / np.interp(fw[band], fr, axes[:, 0])**2))
cross = np.sqrt(np.mean(pw[band, 1] / np.interp(fw[band], fr, axes[:, 0])**2))
print(f"Welch/target 2-50 mHz: x {ratio_x:.3f}, y {ratio_y:.3f}; y against x's target {cross:.2f}")
assert abs(ratio_y - 1) < 0.1 and abs(ratio_x - 1) < 0.1 and cross > 3, (ratio_x, ratio_y, cross)
PY
"$exe" noise budget acc.yaml --lri lri.yaml -o budget.h5 > budget.txt
grep -q "^total x " budget.txt && grep -q "^total z " budget.txt
"$py" -c 'import sys, h5py; d = h5py.File(sys.argv[1], "r")["sgrs/axis_total_asd"]; assert d.shape[1] == 3, d.shape' budget.h5
printf 'frequency_hz, asd\n1e-3, 5e-12\n1.0, 5e-12\n' > cross.csv
if "$exe" noise series settings.yaml -o short.h5 > short.log 2>&1; then echo "a table from 1e-3 Hz was accepted"; exit 1; fi
grep -q "acc.yaml.*component cross_track: the table cross.csv of 2 points covers 0.001 to 1 Hz, but the noise series needs 0.0001 to 0.1 Hz" short.log || { cat short.log; exit 1; }
test ! -e short.h5
echo "user ASD series: ok"
