#!/usr/bin/env bash
# `graceloop export l1b` read back by an independent parser (docs/export.md): a 0.025-day orbit
# from 2008-01-07 23:40 UTC (across the GPS midnight at 23:59:46 UTC) at 5 s with drag and
# attitude, its noise series, exported. Guards: one file per product, satellite and GPS day
# (GNV1B, SCA1B, ACT1B of C and D, LRI1B of Y), each a YAML header (parsed by PyYAML) whose
# num_records and variables match its records; gps_time the GPS seconds past 2000-01-01 12:00
# (computed here from the UTC epoch and TAI-UTC = 33 s); positions and velocities the orbit
# file's ITRF values, the quaternion the conjugate of q_srf_gcrf, the linear acceleration
# drag + SRP + noise, all to the last bit (%.16e); the LRI range and range rate from the GCRF
# states plus the integrated LRI noise, the range acceleration against a 4th-order central
# difference of the noise-free range rate (1e-10 m/s^2), the angular acceleration against
# the same of the angular velocity (1e-3 of its size); bad inputs named.
# Usage: export_l1b.sh GRACELOOP PYTHON SOURCE_DIR WORKDIR
set -euo pipefail
exe=$1 py=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cat > scenario.yaml <<'YAML'
name: l1b
epoch_utc: "2008-01-07T23:40:00"
span_days: 0.025
output_step_s: 5
satellites:
  A:
    surface: {area_m2: 1.0}
    r_gcrf_m: [1.04106912e6, 3.37233841e6, -5.87039994e6]
    v_gcrf_m_s: [1.68961e3, 6.30209e3, 3.93698e3]
  B:
    surface: {area_m2: 1.0}
    r_gcrf_m: [1.09381033e6, 3.57174758e6, -5.74121787e6]
    v_gcrf_m_s: [1.64626e3, 6.16464e3, 4.16732e3]
forces:
  gravity: {model: low_degree}
  drag: {enabled: true, density: exponential}
  srp: {enabled: false}   # its step at the shadow's edge would make the range rate's derivative rough there
earth_rotation: {model: uniform}
integrator: {method: adams, step_s: 5, order: 12}   # as the campaigns' (a variable step's output is rough at its tolerance)
YAML
"$exe" orbit scenario.yaml -o . > orbit.log 2>&1 || { cat orbit.log; exit 1; }
cat > noise.yaml <<YAML
scenario: l1b
seed: 5
sampling_s: 5.0
duration_s: 2165
f_floor_hz: 1.0e-3
orbit: l1b.orbit.h5
accelerometer: $src/configs/instruments/sgrs.yaml
lri: $src/configs/instruments/lri_2033.yaml
YAML
"$exe" noise series noise.yaml -o noise.h5 > noise.log 2>&1 || { cat noise.log; exit 1; }
"$exe" export l1b l1b.orbit.h5 --noise noise.h5 -o l1b > export.log 2>&1 || { cat export.log; exit 1; }
ls l1b
"$py" - l1b l1b.orbit.h5 noise.h5 "$src/tools" <<'PY'
import datetime, glob, os, sys
import h5py, numpy as np, yaml
sys.path.insert(0, sys.argv[4])
import graceloop_layout as layout
folder, orbit_path, noise_path = sys.argv[1:4]

def read(path):
    text = open(path).read()
    head, marker, body = text.partition("# End of YAML header\n")
    assert marker, f"{path}: no end of header"
    h = yaml.safe_load(head)["header"]
    names = [list(v.keys())[0] for v in h["variables"]]
    rows = [line.split() for line in body.splitlines()]
    assert h["dimensions"]["num_records"] == len(rows), (path, h["dimensions"]["num_records"], len(rows))
    assert all(len(r) == len(names) for r in rows), (path, len(names), {len(r) for r in rows})
    assert names[0] == "gps_time" and names[-1] == "qualflg", (path, names)
    assert all(r[-1] == "00000000" for r in rows), path
    assert h["global_attributes"]["processing_level"] == "1B", path
    return names, rows

def product(name, sat):
    files = sorted(glob.glob(os.path.join(folder, f"{name}_*_{sat}_04.txt")))
    days = [os.path.basename(f).split("_")[1] for f in files]
    assert days == ["2008-01-07", "2008-01-08"], (name, sat, days)
    parts = [read(f) for f in files]
    names = parts[0][0]
    assert all(p[0] == names for p in parts)
    rows = [r for p in parts for r in p[1]]
    # the day boundary: the first file ends before the GPS midnight, the second starts at or after it
    midnight = (datetime.datetime(2008, 1, 8) - datetime.datetime(2000, 1, 1, 12)).total_seconds()
    assert int(parts[0][1][-1][0]) < midnight <= int(parts[1][1][0][0]), (name, sat)
    return names, rows

o, n = h5py.File(orbit_path, "r"), h5py.File(noise_path, "r")
t = o[layout.path("orbit", "t_tt_s")][:]
gps0 = (datetime.datetime(2008, 1, 7, 23, 40, 14) - datetime.datetime(2000, 1, 1, 12)).total_seconds()  # GPS = UTC + 33 s - 19 s
checked = 0
for sat, letter in (("A", "C"), ("B", "D")):
    P = lambda key: o[layout.path("orbit", key, sat)][:]
    names, rows = product("GNV1B", letter)
    assert np.array_equal(np.array([int(r[0]) for r in rows]), gps0 + t), "gps_time"
    assert all(r[1] == letter and r[2] == "E" for r in rows)
    v = np.array([[float(x) for x in r[3:15]] for r in rows])
    assert np.array_equal(v[:, 0:3], P("r_itrf_m")) and np.array_equal(v[:, 6:9], P("v_itrf_m_s")) and not v[:, 3:6].any()
    names, rows = product("SCA1B", letter)
    q = np.array([[float(x) for x in r[3:7]] for r in rows])
    assert np.array_equal(q, P("q_srf_gcrf") * np.array([1, -1, -1, -1])), "quaternion"
    names, rows = product("ACT1B", letter)
    a = np.array([[float(x) for x in r[2:8]] for r in rows])
    want = P("a_drag_srf_m_s2") + P("a_srp_srf_m_s2")
    if layout.path("orbit", "thrust_srf_N", sat) in o:
        m = o[layout.path("orbit", "mass_kg", sat)][0]
        want = want + P("thrust_srf_N") / (m - P("propellant_used_kg"))[:, None]
    want = want + n[layout.path("noise", "accelerometer", sat)][:]
    assert np.allclose(a[:, 0:3], want, rtol=1e-15, atol=0), np.max(np.abs(a[:, 0:3] - want))
    w = P("omega_srf_rad_s")
    d = (-w[4:] + 8 * w[3:-1] - 8 * w[1:-3] + w[:-4]) / 60.0
    # the attitude loop at 1 Hz makes omega rough at 5 s: the two differences agree to 1e-3 of
    # the angular acceleration (a 2nd-order difference is 2 % off), not to the last digit
    gap = np.max(np.abs(a[2:-2, 3:6] - d), axis=0) / np.max(np.abs(a[:, 3:6]), axis=0)
    assert np.all(gap < 1e-3), gap
    checked += 3
names, rows = product("LRI1B", "Y")
assert names[1:4] == ["biased_range", "range_rate", "range_accl"], names
x = np.array([[float(v) for v in r[1:15]] for r in rows])
assert not x[:, 3:].any(), "corrections and SNRs are 0"
dr = o[layout.path("orbit", "r_gcrf_m", "B")][:] - o[layout.path("orbit", "r_gcrf_m", "A")][:]
dv = o[layout.path("orbit", "v_gcrf_m_s", "B")][:] - o[layout.path("orbit", "v_gcrf_m_s", "A")][:]
rho = np.linalg.norm(dr, axis=1)
rate = np.sum(dr * dv, axis=1) / rho
e = n[layout.path("noise", "lri")][:]
e1 = np.concatenate([[0], np.cumsum(2.5 * (e[1:] + e[:-1]))])
e2 = np.concatenate([[0], np.cumsum(2.5 * (e1[1:] + e1[:-1]))])
assert np.allclose(x[:, 0], rho + e2, rtol=1e-15, atol=1e-9) and np.allclose(x[:, 1], rate + e1, rtol=0, atol=1e-12), "range, rate"
accel = (-rate[4:] + 8 * rate[3:-1] - 8 * rate[1:-3] + rate[:-4]) / 60.0
err = np.max(np.abs(x[2:-2, 2] - e[2:-2] - accel))
assert err < 1e-10, err
print(f"l1b: {checked + 1} products read back; range acceleration within {err:.1e} m/s^2 of a 4th-order difference")
PY
# Bad inputs: another stage's file, a noise series of other epochs.
if "$exe" export l1b noise.h5 -o bad > bad.log 2>&1; then echo "a noise file was taken as an orbit"; exit 1; fi
grep -q "export l1b needs the orbit stage's file" bad.log || { cat bad.log; exit 1; }
sed 's/duration_s: 2165/duration_s: 1085/' noise.yaml > short.yaml
"$exe" noise series short.yaml -o short.h5 > /dev/null 2>&1 || { echo "short noise failed"; exit 1; }
if "$exe" export l1b l1b.orbit.h5 --noise short.h5 -o bad2 > bad2.log 2>&1; then echo "noise of other epochs accepted"; exit 1; fi
grep -q "short.h5.*217 samples at 5.* the orbit has 433 epochs" bad2.log || { cat bad2.log; exit 1; }
echo "export l1b: ok"
