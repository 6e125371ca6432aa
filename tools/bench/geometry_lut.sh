#!/bin/sh
# Benchmark of the force lookup tables (docs/performance.md): builds the table of each
# configured shape at the default 1 degree on one rank, then measures the interpolation
# error against direct ray tracing at 1,000 random directions and the lookup time per call.
# Usage (from the source tree, after building): tools/bench/geometry_lut.sh [build/release]
set -eu
build=${1:-build/release}
out=$(mktemp -d)
for s in standard single_top single_bottom double_top double_bottom; do
  "$build/apps/graceloop" lut build "configs/shapes/$s.yaml" -o "$out/$s.h5" 2>&1 | grep -- "-> "
  "$build/apps/graceloop" lut check "$out/$s.h5" "configs/shapes/$s.yaml" --samples 1000 > "$out/$s.json"
  /usr/bin/python3 - "$out/$s.json" "$s" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
d, s = j["drag"], j["srp"]
print("%-14s drag max %.3f%% p99 %.3f%% median %.4f%% | srp max %.3f%% p99 %.3f%% median %.4f%% | within 0.5%%: %.1f%% / %.1f%% | lookup %.0f ns"
      % (sys.argv[2], 100 * d["force_rel_error_max"], 100 * d["force_rel_error_p99"], 100 * d["force_rel_error_median"],
         100 * s["force_rel_error_max"], 100 * s["force_rel_error_p99"], 100 * s["force_rel_error_median"],
         100 * d["fraction_within_0.5_percent"], 100 * s["fraction_within_0.5_percent"], j["lookup_ns_per_call"]))
PY
done
rm -rf "$out"
