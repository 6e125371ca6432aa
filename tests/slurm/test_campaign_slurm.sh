#!/usr/bin/env bash
# test_campaign_slurm.sh SLURM_LOCAL GRACELOOP MPIEXEC SRCDIR WORKDIR: guards the README's quick
# campaign (jobs/quick.yaml, reduced in span and degree) on a real single-node Slurm (tools/slurm-local): the scripts of
# `graceloop slurm` (prepare array -> gfr array, task by task -> report) complete, and their
# numbers equal those of `mpirun -np 2 graceloop run` to 1e-10 (tools/compare-runs). Then a
# campaign whose second scenario fails in its prepare task (an epoch before the EOP data):
# that task FAILED, its gfr task and the report are CANCELLED and never run, the good
# scenario's gfr task (2 ranks by mpirun inside the allocation) still completes. Job outcomes from `scontrol show job` (JobState).
set -uo pipefail
slurm_local=$1 exe=$2 mpiexec=$3 src=$4 work=$5
py=/usr/bin/python3
command -v slurmctld >/dev/null && command -v munged >/dev/null || { echo "SKIP: slurm-wlm/munge not installed"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
trap '"$slurm_local" stop "$work/slurm" >/dev/null' EXIT
eval "$("$slurm_local" start "$work/slurm")" || { echo "FAIL: could not start Slurm"; exit 1; }
fail=0
bad() { echo "FAIL: $*"; fail=1; }
state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' ' | sed 's/ $//'; }
wait_done() {  # until no task of job $1 is pending or running (max 15 min)
  for _ in $(seq 9000); do
    s=$(state "$1"); case "$s" in *PENDING*|*RUNNING*|*CONFIGURING*|*COMPLETING*|"") sleep 0.1 ;; *) return 0 ;; esac
  done; bad "job $1 still '$s' after 15 min"; return 1
}
check() { if [ "$2" = "$3" ]; then echo "ok: $1 = $2"; else bad "$1 = '$2', expected '$3'"; fi; }
submit() {  # submit SCRIPTS_DIR: runs submit.sh, sets prepare/gfr/report job ids
  eval "$(bash "$1/submit.sh" | tr ' ' '\n' | grep -E '^(prepare|gfr|report)=')"
  wait_done "$prepare"; wait_done "$gfr"; wait_done "$report"
}

# 1. The quick campaign with mpirun, and the same under Slurm: jobs/quick.yaml as it is (its
# three scenarios, stages, gfr_ranks and slurm sections), its overrides reduced to one day,
# 10 deg force tables and d/o 8 so that the two runs take ~1 min, not ~5 (issue 25).
sed -e "s#\.\./configs/#$src/configs/#" -e 's/span_days: 4/span_days: 1/' -e 's/resolution_deg: 2.0/resolution_deg: 10.0/' \
  -e 's/max_degree: 30/max_degree: 8/' "$src/jobs/quick.yaml" > "$work/quick.yaml"
grep -q "span_days: 1" "$work/quick.yaml" && grep -q "max_degree: 8" "$work/quick.yaml" || bad "jobs/quick.yaml changed: reduce it anew"
"$mpiexec" -n 2 --oversubscribe --allow-run-as-root "$exe" run "$work/quick.yaml" -o "$work/mpirun" > "$work/mpirun.log" 2>&1 ||
  { tail -30 "$work/mpirun.log"; bad "mpirun campaign failed"; }
"$exe" slurm "$work/quick.yaml" -o "$work/scripts" --run-dir "$work/slurm-run" > /dev/null || bad "graceloop slurm failed"
submit "$work/scripts"
check "prepare array" "$(state "$prepare")" "COMPLETED"
check "gfr array" "$(state "$gfr")" "COMPLETED"
check "report job" "$(state "$report")" "COMPLETED"
[ -s "$work/slurm-run/report/index.html" ] && echo "ok: report written under Slurm" || bad "no report under Slurm"
ls "$work/slurm-run/logs/"prepare_"${prepare}"_0.log >/dev/null 2>&1 && echo "ok: array logs %A_%a" || bad "no prepare_${prepare}_0.log"
$py "$src/tools/compare-runs" "$work/mpirun" "$work/slurm-run" --rtol 1e-10 || bad "Slurm and mpirun results differ"

# 2. A campaign with a scenario that fails in its prepare task.
# (a copy outside configs/: its relative paths to shapes and instruments made absolute)
sed -e 's/^epoch_utc: .*/epoch_utc: "1960-01-08T00:00:00"/' -e "s#\.\./shapes/#$src/configs/shapes/#" \
  -e "s#^  seed: \(.*\)#  seed: \1\n  accelerometer: $src/configs/instruments/sgrs.yaml\n  lri: $src/configs/instruments/lri_2033.yaml#" \
  "$src/configs/scenarios/standard.yaml" > "$work/bad_epoch.yaml"
cat > "$work/failing.yaml" <<YAML
name: failing
scenarios: [$src/configs/scenarios/standard.yaml, $work/bad_epoch.yaml]
stages: [lut, orbit, noise, gfr, report]
overrides: {span_days: 0.25, lut: {resolution_deg: 10.0}, gfr: {max_degree: 8}}
slurm: {gfr: {ntasks: 2}}
YAML
# This campaign's gfr jobs start their ranks with mpirun inside the allocation (the quick one used srun).
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$exe" slurm "$work/failing.yaml" -o "$work/fscripts" --run-dir "$work/frun" --launcher mpirun > /dev/null ||
  bad "graceloop slurm (failing) failed"
submit "$work/fscripts"
check "prepare array with a failing task" "$(state "$prepare")" "COMPLETED FAILED"
check "gfr task of the good scenario (mpirun in the allocation)" "$(state "${gfr}_0")" "COMPLETED"
grep -q "2 ranks on a" "$work/frun/logs/gfr_${gfr}_0.log" && echo "ok: mpirun started 2 ranks" || bad "gfr_${gfr}_0.log has no 2-rank recovery"
check "gfr task of the failed scenario" "$(state "${gfr}_1")" "CANCELLED"
check "report after a failed task" "$(state "$report")" "CANCELLED"
grep -q "1960" "$work/frun/logs/prepare_${prepare}_1.log" && echo "ok: the failed task's log names the bad epoch" ||
  { bad "prepare log of the failed task:"; cat "$work/frun/logs/prepare_${prepare}_1.log"; }
[ ! -e "$work/frun/report" ] && echo "ok: the cancelled report did not run" || bad "the report ran"
[ $fail -eq 0 ] && echo "slurm campaign test passed" || { echo "logs in $work"; }
exit $fail
