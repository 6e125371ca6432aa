#!/bin/sh
# Benchmark of the orbit stage against the one limit its work has (docs/performance.md,
# "Benchmarks and their limits"): the orbit stage of the quick campaign's first scenario
# (4 days at 5 s, both satellites, d/o 90 time-variable gravity, attitude at 1 Hz; the lut stage
# before it is not timed) and, in the same run, bench_gravity's time-variable d/o 90 U + a per
# point and its ratio to the core's 256-bit FMA peak. Prints the stage's gravity time per
# evaluated point against the kernel alone (what the stage adds around the kernel: the tides
# as field corrections, computed at their nodes and interpolated into the weights, the rotation
# back to GCRF, the other models between calls taking the kernel's tables out of the caches;
# not measured apart), and gravity's share of the stage. The other parts
# (atmosphere, frames, attitude, output) have no hardware limit; their times are the log's.
# Usage (from the source tree, after cmake --build --preset release):
#   tools/bench/orbit_limits.sh [build folder, default build/release]
# OpenBLAS's variables are unset (neither program uses BLAS here).
set -eu
build=${1:-build/release}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
log=$out/orbit.log
env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$build/apps/graceloop" run jobs/quick.yaml -o "$out/run" \
    --scenario-index 0 --stages lut,orbit > "$log" 2>&1 || { cat "$log"; exit 1; }
line=$(grep -m1 'orbit [a-z_]*: done in [0-9.]* s; ' "$log")
bench=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE "$build/tests/gravity/bench_gravity")
printf '%s\n%s\n' "$line" "$bench" | awk '
  /: done in [0-9.]* s; / {
    for (i = 1; i <= NF; ++i) {
      if ($i == "in" && $(i - 1) == "done") wall = $(i + 1)
      if ($i == "f-evals;") evals = $(i - 1)
      if ($i == "gravity") { g = $(i + 1) }
    }
  }
  /time-variable \(interpolated/ { for (i = 1; i <= NF; ++i) if ($i == "time-variable") tv = $(i + 4) }
  /^d\/o 90 U\+a: / { for (i = 1; i <= NF; ++i) if ($i == "%" && $(i + 1) == "of" && $(i + 4) == "FMA") peak_share = $(i - 1) }
  END {
    if (wall == "" || g == "" || evals == "" || tv == "" || peak_share == "") { print "orbit_limits: could not read the orbit log or bench_gravity" > "/dev/stderr"; exit 1 }
    per_point = g * 1e9 / (2 * evals)
    printf "| orbit stage, 4 days, pair | %.1f s, %d f-evals |\n", wall, evals
    printf "| gravity in the stage | %.2f s = %.0f ns per point (2 per f-eval), %.0f %% of the stage |\n", g, per_point, 100 * g / wall
    printf "| limit: the time-variable d/o 90 kernel alone (bench_gravity, this run) | %.0f ns per point (U + a at %s %% of the 256-bit FMA peak) |\n", tv, peak_share
    printf "| ratio: stage gravity per point / kernel alone | %.2f |\n", per_point / tv
    printf "| the stage with its gravity at the FMA peak (the rest as measured) | %.1f s |\n", wall - g + 2 * evals * tv * peak_share / 100 * 1e-9
  }'
