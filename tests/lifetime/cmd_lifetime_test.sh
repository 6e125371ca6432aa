#!/bin/bash
# `graceloop lifetime` end to end on 2 ranks: the analytic scenario of test_lifetime.cpp (a
# circular orbit 300 km above the equator, exponential atmosphere, 200 km floor; about 44 days)
# with one sensitivity run. Guards: the printed line per satellite (the issue's format, both
# satellites ending at the floor, c_D x 1.2 shorter), the file (complete, its years equal to the
# line's), no part files left; lifetime.satellites runs only the satellites named (and refuses a
# name that is not one); a run stopped after one run per rank and run again gives the
# same file contents as the unbroken one (resume from the part files), and a part of another
# configuration is not taken; a campaign naming the lifetime stage writes the same file and
# skips it when run again.
# Usage: cmd_lifetime_test.sh GRACELOOP PYTHON WORK_DIR MPIEXEC [MPI ARGS...]
set -euo pipefail
exe=$1 py=$2 work=$3
shift 3
mpi=("$@")
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$py" - > scenario.yaml <<'PY'
import math
GM, Re, a = 3.986004415e14, 6378137.0, 6378137.0 + 300e3
v, i = math.sqrt(GM / a), 1e-3
def state(u):
    return (f"r_gcrf_m: [{a*math.cos(u):.9f}, {a*math.sin(u)*math.cos(i):.9f}, {a*math.sin(u)*math.sin(i):.9f}]\n"
            f"    v_gcrf_m_s: [{-v*math.sin(u):.9f}, {v*math.cos(u)*math.cos(i):.9f}, {v*math.cos(u)*math.sin(i):.9f}]")
body = "mass_kg: 100\n    c_d: 2.2\n    surface: {area_m2: 1.0}"
print(f"""name: analytic
span_days: 1
output_step_s: 30
satellites:
  A:
    {state(0.0)}
    {body}
  B:
    {state(-0.03)}
    {body}
forces:
  gravity: {{model: point_mass}}
  sun: {{enabled: false}}
  moon: {{enabled: false}}
  drag: {{enabled: true, density: exponential, rho0_kg_m3: 1e-11, h0_m: 300e3, scale_height_m: 50e3}}
  srp: {{enabled: false}}
earth_rotation: {{model: uniform, omega_rad_s: 0}}
attitude: {{enabled: false}}
lifetime: {{floor_height_m: 200e3, max_years: 1, c_d_factors: [1.2]}}""")
PY
"${mpi[@]}" "$exe" lifetime scenario.yaml -o unbroken.h5 > unbroken.txt
cat unbroken.txt
grep -Eq '^A end_utc=[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2} years=0\.12 reason=floor years_c_d_x1\.20=0\.10 reason_c_d_x1\.20=floor$' unbroken.txt
grep -Eq '^B end_utc=.* years=0\.12 reason=floor ' unbroken.txt
test -f unbroken.h5 && test ! -e unbroken.h5.parts
# lifetime.satellites: [B] runs B alone, the same line as B's in the run of both; a name that is
# not a satellite is refused, naming the key and the value.
sed 's/c_d_factors: \[1.2\]}/c_d_factors: [1.2], satellites: [B]}/' scenario.yaml > only_b.yaml
grep -q 'satellites: \[B\]' only_b.yaml
"${mpi[@]}" "$exe" lifetime only_b.yaml -o only_b.h5 > only_b.txt
test "$(wc -l < only_b.txt)" -eq 1 && grep '^B ' unbroken.txt | cmp - only_b.txt
"$py" -c 'import sys, h5py; f = h5py.File(sys.argv[1], "r"); assert "satellites/B/years" in f and "satellites/A" not in f' only_b.h5
sed 's/satellites: \[B\]/satellites: [B, C]/' only_b.yaml > bad.yaml
if "${mpi[@]}" "$exe" lifetime bad.yaml -o bad.h5 > /dev/null 2> bad.log; then echo "satellites [B, C] was accepted"; exit 1; fi
grep -q "bad.yaml.*satellites.*'C' is not a satellite: expected A or B" bad.log
test ! -e bad.h5
# Stopped after one run per rank (exit 3, parts kept), a stale part of another configuration
# put beside them, then run again.
set +e
"${mpi[@]}" "$exe" lifetime scenario.yaml -o resumed.h5 --stop-after-runs 1 > /dev/null
status=$?
set -e
test "$status" -eq 3 && test ! -e resumed.h5 && test "$(ls resumed.h5.parts | wc -l)" -eq 2
printf 'graceloop lifetime part 2 0000\nB 1.2 floor 1 0 1 0 0 0\n' > "resumed.h5.parts/B_c_d_x1.2000.txt"
"${mpi[@]}" "$exe" lifetime scenario.yaml -o resumed.h5 > resumed.txt 2> resumed.log
grep -q "taken from" resumed.log
cmp unbroken.txt resumed.txt
test ! -e resumed.h5.parts
"$py" - unbroken.h5 resumed.h5 <<'PY'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
names = []
a.visit(lambda n: names.append(n) if isinstance(a[n], h5py.Dataset) else None)
assert names, "no datasets"
for n in names:
    assert np.array_equal(a[n][()], b[n][()]), n
assert a.attrs["complete"] == b.attrs["complete"]
years = a["satellites/A/years"][0]
assert abs(years - 0.12) < 0.005, years
print(f"{len(names)} datasets equal; A lives {years * 365.25:.2f} d")
PY
# The campaign's lifetime stage (named in its stages): the same file's contents in
# RUN/scenario/lifetime.h5, and a second run skips it as complete.
printf 'name: life\nscenarios: [scenario.yaml]\nstages: [lifetime]\n' > campaign.yaml
"${mpi[@]}" "$exe" run campaign.yaml -o run > run1.log 2>&1
"${mpi[@]}" "$exe" run campaign.yaml -o run > run2.log 2>&1
grep -q "lifetime.*complete output exists, skipped" run2.log
test ! -e run/scenario/lifetime.h5.parts
"$py" - unbroken.h5 run/scenario/lifetime.h5 <<'PY'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
names = []
a.visit(lambda n: names.append(n) if isinstance(a[n], h5py.Dataset) else None)
for n in names:
    assert np.array_equal(a[n][()], b[n][()]), n
print(f"campaign stage: {len(names)} datasets equal to the command's")
PY
echo "lifetime command: ok"
