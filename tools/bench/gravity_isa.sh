#!/bin/sh
# Benchmark of the gravity kernels' instruction-set paths (docs/performance.md, "Portable and
# native builds"): the portable build with each path forced by GRACELOOP_ISA (the default is
# the best the CPU has) against the native build, in the same run and alternating:
# bench_gravity's U + a per point at d/o 90 and 240 and its d/o 90 design row (BasisGradient),
# and the wall time of the orbit stage of the quick campaign's first scenario (4 days, d/o 90;
# the lut stage before it is not timed).
# Usage (from the source tree, both builds made: cmake --build --preset release; cmake --build
# --preset native --target bench_gravity graceloop):
#   tools/bench/gravity_isa.sh [rounds] [paths of the portable build: default (GRACELOOP_ISA
#   unset), avx512, avx2, sse2; default "default avx2 sse2"]
# Prints one line per run; OpenBLAS's variables are unset (the benchmark does not use BLAS).
set -eu
rounds=${1:-2}
paths=${2:-"default avx2 sse2"}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # build label [GRACELOOP_ISA]
  build=$1 label=$2 isa=${3:-}
  b=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE ${isa:+GRACELOOP_ISA=$isa} "$build/tests/gravity/bench_gravity" |
      awk '$1 == 90 { a = $2; r = $6 } $1 == 240 { b = $2 } END { printf "d/o 90 U+a %6.0f ns   d/o 240 U+a %6.0f ns   d/o 90 design row %6.0f ns", a, b, r }')
  o=$(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE ${isa:+GRACELOOP_ISA=$isa} "$build/apps/graceloop" run jobs/quick.yaml \
        -o "$out/$label" --scenario-index 0 --stages lut,orbit 2>&1 |
      sed -n 's/.*orbit [a-z_]*: done in \([0-9.]*\) s -> .*/\1/p')
  rm -rf "$out/$label"
  printf '%-22s %s   orbit stage %s s\n' "$label" "$b" "$o"
}
i=0
while [ "$i" -lt "$rounds" ]; do
  for p in $paths; do
    if [ "$p" = default ]; then run build/release "portable default"; else run build/release "portable $p" "$p"; fi
  done
  run build/native "native"
  i=$((i + 1))
done
