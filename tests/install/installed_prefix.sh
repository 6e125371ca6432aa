#!/bin/sh
# Guards issue 15's installed product: `cmake --install` into a fresh prefix, then from an
# empty directory with PATH=<prefix>/bin:/usr/bin:/bin and GRACELOOP_DATA set, a 2-scenario
# closed loop (the prefix's own scenario files, by absolute path) on 2 MPI ranks through the
# report. Checks: the report and a summary row per scenario with a recovered degree RMS;
# the lut, orbit, noise and gfr files of both scenarios; no file of the source tree written
# during the run; the source tree's path in no output file (so nothing came from it).
# Exit 77 (skip) without the data directory.
# Usage: installed_prefix.sh CMAKE BUILD_DIR SOURCE_DIR DATA_DIR WORKDIR MPIEXEC
set -u
cmake=$1; build=$2; src=$3; data=$4; work=$5; mpiexec=$6
[ -f "$data/gravity/eigen-6s.gfc" ] || { echo "no $data/gravity/eigen-6s.gfc: skipped"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/empty" || exit 1
prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || { cat "$work/install.log"; fail "cmake --install"; }
for f in bin/graceloop share/graceloop/tools/report.py share/graceloop/tools/graceloop_report/__init__.py \
         share/graceloop/tools/graceloop_report/cli.py share/graceloop/tools/plot_lut.py \
         share/graceloop/tools/layout.json share/graceloop/tools/graceloop_layout.py \
         share/graceloop/configs/scenarios/standard.yaml share/graceloop/jobs/quick.yaml; do
  [ -e "$prefix/$f" ] || fail "the prefix lacks $f"
done
marker=$work/marker; touch "$marker"; sleep 1
share=$prefix/share/graceloop
cd "$work/empty" || exit 1
cat > campaign.yaml <<YAML
name: installed
scenarios:
  - $share/configs/scenarios/standard.yaml
  - $share/configs/scenarios/single_top.yaml
stages: [lut, orbit, noise, gfr, report]
overrides:
  span_days: 0.25
  lut: {resolution_deg: 15.0}
  gfr: {max_degree: 8, arc_length_s: 10800, filter_order: 20, iterations: 2}
YAML
env -i PATH="$prefix/bin:/usr/bin:/bin" HOME="$work" GRACELOOP_DATA="$data" OPENBLAS_NUM_THREADS=1 \
  "$mpiexec" -n 2 --oversubscribe --allow-run-as-root graceloop run campaign.yaml -o run > run.log 2>&1 \
  || { tail -30 run.log; fail "graceloop run from the prefix"; }
for s in standard single_top; do
  for f in orbit.h5 noise.h5 gfr.h5; do [ -f "run/$s/$f" ] || fail "run/$s/$f missing"; done
  ls run/$s/lut/*.h5 > /dev/null 2>&1 || fail "run/$s/lut has no table"
done
[ -f run/report/index.html ] || fail "no report"
/usr/bin/python3 - run/report/summary.csv <<'PY' || fail "summary.csv"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["scenario"] for r in rows] == ["standard", "single_top"], rows
for r in rows:
    sigma = r.get("sigma0_last_m_s2")
    assert sigma and 1e-13 < float(sigma) < 1e-7, r
PY
# (Python byte-code caches of other tests running at the same time are not this run's doing.)
written=$(find "$src" -newer "$marker" -not -path "$src/build*" -not -path "$src/.git/*" -not -path "*/__pycache__*" -print | head -5)
[ -z "$written" ] || fail "the run wrote into the source tree: $written"
# (The work directory may lie in a build tree inside the source tree: look for its content.)
if grep -r -a -l -E "$src/(configs|tools|jobs|lib|apps|docs|tests)/" run run.log > "$work/mentions" 2>/dev/null; then
  fail "outputs name files of the source tree $src: $(head -3 "$work/mentions")"
fi
echo "installed prefix: 2 scenarios to a report on 2 ranks, nothing from or into the source tree"
