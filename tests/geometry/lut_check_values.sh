#!/usr/bin/env bash
# Reads back a table written by `graceloop lut build` (geometry.lut_build_2ranks, 15 deg grid)
# with `graceloop lut check` and checks its values against direct ray tracing of the shape:
# the JSON must describe the file (resolution 15 deg, the requested number of directions) and
# the drag and SRP forces interpolated from the table must agree with the ray-traced ones to
# 10 % at every direction and 5 % in the median (at 15 deg the bilinear interpolation error
# of single_top is 4 % at most, 1-2 % in the median; a table read with wrong axes, units or
# values is off by O(1)), with finite torque errors below 0.05 m x |F|.
# Usage: lut_check_values.sh GRACELOOP PYTHON LUT.h5 SHAPE.yaml SAMPLES
set -euo pipefail
exe=$1 py=$2 lut=$3 shape=$4 samples=$5
json=$("$exe" lut check "$lut" "$shape" --samples "$samples")
printf '%s\n' "$json"
printf '%s\n' "$json" | "$py" -c '
import json, math, sys
j = json.load(sys.stdin)
samples = int(sys.argv[1])
assert j["resolution_deg"] == 15.0, j["resolution_deg"]
assert j["directions"] == samples, j["directions"]
for which in ("drag", "srp"):
    e = j[which]
    for k, v in e.items():
        assert math.isfinite(v), (which, k, v)
    assert 0 < e["force_rel_error_max"] < 0.10, (which, e["force_rel_error_max"])
    assert e["force_rel_error_median"] < 0.05, (which, e["force_rel_error_median"])
    assert e["torque_error_per_force_m_max"] < 0.05, (which, e["torque_error_per_force_m_max"])
print("lut check values: as expected")
' "$samples"
