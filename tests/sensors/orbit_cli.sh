#!/usr/bin/env bash
# `noise budget --orbit` and `noise series` with an orbit file: the budget takes the file's
# mean area, density, height, mass and c_D; the actuation ASD must equal Leipner et al.'s
# 2 a dV/V computed here independently in Python from the values written.
# Usage: orbit_cli.sh GRACELOOP PYTHON SRCDIR WORKDIR
set -euo pipefail
exe=$1 py=$2 src=$3 work=$4
mkdir -p "$work"
# The orbit file's dataset names come from the declared layout (tools/layout.json), as the
# orbit stage's writer takes them from io/layout.hpp; the values are chosen here. It is
# sealed as a finished output (complete, content checksum of tools/graceloop_layout.py),
# which the noise stage verifies: the Python and C++ checksums must agree.
"$py" - "$work/orbit.h5" "$src/../../tools" <<'PY'
import sys, h5py, numpy as np
sys.path.insert(0, sys.argv[2])
import graceloop_layout as layout
with h5py.File(sys.argv[1], "w") as f:
    for sat, area in (("A", [1.40, 1.54]), ("B", [1.16, 1.16])):
        f[layout.path("orbit", "cross_section_area_m2", sat)] = np.array(area)
        f[layout.path("orbit", "density_kg_m3", sat)] = np.array([1.5e-12, 2.5e-12])
        f[layout.path("orbit", "height_m", sat)] = np.array([471e3, 469e3])
        f[layout.path("orbit", "mass_kg", sat)] = np.array([616.814])
        f[layout.path("orbit", "c_d", sat)] = np.array([3.0])  # as the orbit stage writes it
    # What h5py writes beyond graceloop's own types: variable-length strings, integers.
    f.attrs["scenario"] = "orbit-test"
    f["/notes"] = np.array([b"fixed", b"length"])
    f.create_dataset("/words", data=["free", "text"], dtype=h5py.string_dtype())
    f["/notes"].attrs["count"] = np.int32(2)
    f.attrs["complete"] = np.bytes_("yes")
    f.attrs[layout.CONTENT_ATTRIBUTE] = np.bytes_(layout.content_sha256(f))
PY
"$exe" noise budget "$src/../../configs/instruments/sgrs.yaml" --orbit "$work/orbit.h5" --satellite A -o "$work/budget.h5"
"$py" - "$work/budget.h5" <<'PY'
import sys, h5py, numpy as np
GM, R = 3.986004418e14, 6378137.0          # IERS 2010
a = 0.5 * 2e-12 * GM / (R + 470e3) * 3.0 * 1.47 / 616.814
with h5py.File(sys.argv[1]) as f:
    act = f["/sgrs/components/actuation"][...]
    assert abs(f["/sgrs"].attrs["area_m2"] - 1.47) < 1e-12
    rel = np.max(np.abs(act / (2 * a * 0.6e-6) - 1))
print(f"actuation from orbit file vs paper formula: max relative difference {rel:.1e}")
sys.exit(0 if rel < 1e-12 else 1)
PY
cat > "$work/settings.yaml" <<YAML
scenario: orbit-test
seed: 3
sampling_s: 5
duration_s: 86400
f_floor_hz: 1.0e-4
accelerometer: $src/../../configs/instruments/sgrs.yaml
lri: $src/../../configs/instruments/lri_2033.yaml
orbit: orbit.h5
YAML
"$exe" noise series "$work/settings.yaml" -o "$work/noise.h5" 2>&1 | tee "$work/series.log"
grep -q "orbit-test A: A_SC 1.470 m^2, c_D 3.00" "$work/series.log"
grep -q "orbit-test B: A_SC 1.160 m^2, c_D 3.00" "$work/series.log"
