#!/usr/bin/env bash
# run_kill_rerun.sh GRACELOOP MPIEXEC SRCDIR WORKDIR: guards `graceloop run` end to end on
# tests/campaign/tiny.yaml with 2 real MPI ranks:
#  0. a misspelt key of the gfr section fails before any stage runs;
#  1. an unbroken run writes every stage's output; a second run skips every stage (config hash);
#  2. kill -9 of the whole job while the orbit stage is between checkpoints, then the same
#     command: the orbit resumes from its checkpoint and every number equals the unbroken run's;
#  3. the same with the kill during the gravity recovery (which restarts the stage);
#  4. the report stage draws its figures and table from the run;
#  5. the noise and gfr stages' subcommands, given the sections the stages read, write the same
#     numbers as the campaign's stages (both call the stage units of lib/stages).
# "Equal" is bit-identical (tools/compare-runs --rtol 0): the resumed arithmetic is the same.
set -uo pipefail
exe=$1 mpiexec=$2 src=$3 work=$4
py=/usr/bin/python3
job=$src/tests/campaign/tiny.yaml
compare=$src/tools/compare-runs
rm -rf "$work" && mkdir -p "$work"
fail=0
note() { echo "$*"; }
bad() { echo "FAIL: $*"; fail=1; }
run() { "$mpiexec" -n 2 --oversubscribe --allow-run-as-root "$exe" run "$job" -o "$1" --stages "${2:-lut,orbit,noise,gfr}"; }

# 0. A bad key in a later stage's section ends the run before any stage runs, naming it.
sed 's/max_degree: 12/max_degre: 12/' "$job" > "$work/bad.yaml"
sed -i "s#\.\./\.\./configs#$src/configs#" "$work/bad.yaml"
if "$exe" run "$work/bad.yaml" -o "$work/bad" > "$work/bad.log" 2>&1; then bad "a campaign with gfr.max_degre ran"; fi
grep -q "section gfr.*max_degre.*unknown key" "$work/bad.log" && note "ok: the bad gfr key is named up front" || { cat "$work/bad.log"; bad "no error naming max_degre"; }
[ ! -e "$work/bad/standard/lut" ] && note "ok: nothing ran" || bad "stages ran before the check"

# 1. Unbroken run, then a rerun that skips everything.
run "$work/a" > "$work/a.log" 2>&1 || { cat "$work/a.log"; bad "unbroken run failed"; exit 1; }
for s in standard single_top; do
  for f in orbit.h5 noise.h5 gfr.h5 scenario.yaml; do [ -s "$work/a/$s/$f" ] || bad "missing $s/$f"; done
  ls "$work/a/$s"/lut/*.h5 >/dev/null 2>&1 || bad "missing $s/lut/*.h5"
  # The lut stage states its table per satellite; the orbit stage ran on exactly that table
  # (the orbit file's resolved scenario names it as `lut:`, and no shape is left to build from).
  table=$(sed -n 's/^ *table: *//p' "$work/a/$s/lut/tables.yaml" | head -n 1)
  [ -s "$table" ] && [ "$(sed -n 's/^ *table: *//p' "$work/a/$s/lut/tables.yaml" | wc -l)" -eq 2 ] \
    || bad "$s/lut/tables.yaml does not state a table for A and B"
  # grep without -q reads all of h5dump's output: exiting early would end h5dump by SIGPIPE,
  # which pipefail reports as a failure.
  h5dump -w 0 -a /config "$work/a/$s/orbit.h5" 2>/dev/null | grep "lut: $table" > /dev/null \
    && note "ok: $s's orbit ran on the table the lut stage stated" || bad "$s's orbit does not name $table"
done
run "$work/a" > "$work/a2.log" 2>&1 || bad "rerun failed"
skipped=$(grep -c "complete output exists, skipped" "$work/a2.log")
[ "$skipped" -eq 8 ] && note "ok: rerun skipped all 8 stage runs" || { bad "rerun skipped $skipped of 8"; cat "$work/a2.log"; }

# Kills the job (its whole process group) as soon as `pattern` shows up in its log (or file `path` exists).
kill_when() {  # kill_when OUT LOG KIND PATTERN
  local out=$1 log=$2 kind=$3 pat=$4
  setsid "$mpiexec" -n 2 --oversubscribe --allow-run-as-root "$exe" run "$job" -o "$out" --stages lut,orbit,noise,gfr > "$log" 2>&1 &
  local pid=$!
  for _ in $(seq 3000); do
    if [ "$kind" = file ]; then compgen -G "$pat" >/dev/null && break; else grep -q "$pat" "$log" && break; fi
    kill -0 $pid 2>/dev/null || break
    sleep 0.01
  done
  kill -9 -- -$pid 2>/dev/null
  wait $pid 2>/dev/null
  sleep 0.5
}

# 2. Kill during the orbit stage (after its first checkpoint), rerun.
kill_when "$work/b" "$work/b1.log" file "$work/b/standard/orbit.h5.ckpt"
[ -e "$work/b/standard/orbit.h5" ] && bad "kill came too late: standard/orbit.h5 is complete" || note "ok: killed during the orbit stage"
run "$work/b" > "$work/b2.log" 2>&1 || { cat "$work/b2.log"; bad "rerun after the orbit kill failed"; }
grep -q "orbit standard: resuming from" "$work/b2.log" && note "ok: the orbit resumed from its checkpoint" || bad "the orbit did not resume"
$py "$compare" "$work/a" "$work/b" --rtol 0 || bad "results after the orbit kill differ from the unbroken run"

# 3. Kill during the gravity recovery (after its first iteration), rerun.
kill_when "$work/c" "$work/c1.log" log "gfr iteration 0"
[ -e "$work/c/standard/gfr.h5" ] && bad "kill came too late: standard/gfr.h5 is complete" || note "ok: killed during the gfr stage"
run "$work/c" > "$work/c2.log" 2>&1 || { cat "$work/c2.log"; bad "rerun after the gfr kill failed"; }
$py "$compare" "$work/a" "$work/c" --rtol 0 || bad "results after the gfr kill differ from the unbroken run"

# 4. The report stage.
run "$work/a" report > "$work/report.log" 2>&1 || { cat "$work/report.log"; bad "report stage failed"; }
for f in index.html summary.json degree_rms_single.png altitude_standard.png; do
  [ -s "$work/a/report/$f" ] || bad "report/$f missing"
done
# 5. The stages run alone: `graceloop noise series` and `graceloop gfr` on the settings the
# campaign's stages derived from the scenario (its sections, the orbit's sampling and span).
mkdir -p "$work/alone/standard"
cp "$work/a/standard/scenario.yaml" "$work/alone/standard/"
$py - "$work/a/standard/scenario.yaml" "$work/a/standard/orbit.h5" "$work/alone" "$src/configs/scenarios" <<'PY' || bad "cannot write the stages' settings"
import os, sys, yaml, h5py
scenario, orbit, out, folder = sys.argv[1:]
s = yaml.safe_load(open(scenario))
with h5py.File(orbit, "r") as f:
    epochs = f["time/t_tt_s"].shape[0]
step = float(s["output_step_s"])
noise = dict(s["noise"], sampling_s=step, duration_s=epochs * step, orbit=orbit)
# The instrument files as the stage resolves them: from the scenario's folder (the keys'
# defaults, docs/config.md scenario.noise, are relative to it).
for key, default in (("accelerometer", "../instruments/sgrs.yaml"), ("lri", "../instruments/lri_2033.yaml")):
    noise[key] = os.path.normpath(os.path.join(folder, noise.get(key, default)))
gfr = dict(s["gfr"], sampling_s=step)
yaml.safe_dump(noise, open(out + "/noise.yaml", "w"))
yaml.safe_dump(gfr, open(out + "/gfr.yaml", "w"))
PY
"$mpiexec" -n 2 --oversubscribe --allow-run-as-root "$exe" noise series "$work/alone/noise.yaml" -o "$work/alone/standard/noise.h5" \
  > "$work/alone.log" 2>&1 || { cat "$work/alone.log"; bad "graceloop noise series failed"; }
"$mpiexec" -n 2 --oversubscribe --allow-run-as-root "$exe" gfr "$work/alone/gfr.yaml" --orbit "$work/a/standard/orbit.h5" \
  --noise "$work/alone/standard/noise.h5" -o "$work/alone/standard/gfr.h5" >> "$work/alone.log" 2>&1 \
  || { cat "$work/alone.log"; bad "graceloop gfr failed"; }
$py "$compare" "$work/alone" "$work/a" --rtol 0 --files noise.h5,gfr.h5 \
  && note "ok: the subcommands and the campaign's stages write the same numbers" || bad "the stages run alone differ from the campaign's"

[ $fail -eq 0 ] && echo "campaign run/kill/rerun test passed"
exit $fail
