#!/usr/bin/env bash
# test_slurm_scripts.sh GRACELOOP SRCDIR WORKDIR: guards the scripts of `graceloop slurm`
# against injection (docs/faults.md, "Generated scripts"). A campaign file and run directories
# whose paths hold every shell metacharacter a careless or hostile user could type (single and
# double quotes, $(...), backticks, ;, spaces, %, a leading '#SBATCH') get scripts that, run
# with stubbed sbatch, srun and mpirun and a stub graceloop (--executable), hand each path to
# the program as exactly one argument and execute nothing else: no payload's marker file
# appears. The stubs stand in for the batch system only; the scripts are the real output.
set -uo pipefail
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work/stubs" "$work/markers"
work=$(cd "$work" && pwd)
fail=0
bad() { echo "FAIL: $*"; fail=1; }
m=$work/markers

# The stubs: each records its arguments, one per line between '<' and '>', into records/NAME.
cat > "$work/stubs/record" <<'EOF'
#!/bin/bash
name=$(basename "$0")
{ echo "== $name"; for a in "$@"; do printf '<%s>\n' "$a"; done; } >> "$RECORDS/$name"
case $name in
  sbatch) n=$(cat "$RECORDS/.jobs" 2>/dev/null || echo 100); echo $((n + 1)) > "$RECORDS/.jobs"; echo $((n + 1)) ;;
  srun) exec "$@" ;;
  mpirun) shift 2; exec "$@" ;;  # mpirun -np N PROGRAM...
esac
EOF
chmod +x "$work/stubs/record"
for s in sbatch srun mpirun graceloop-stub; do ln -s record "$work/stubs/$s"; done

# Payloads: each would create its own marker file if any part of a path were executed.
payloads=(
  "R'; touch $m/quote; echo '"
  "R\$(touch $m/dollar)"
  "R\`touch $m/backtick\`"
  "R \"; touch $m/dquote; \" x"
  "R;touch $m/semicolon"
  "#SBATCH --wrap=touch $m/wrap"
  "R 100% %A %j"
)
campaign_dir="$work/job '\$(touch $m/campaign)'"
mkdir -p "$campaign_dir"
printf 'name: hostile\nscenarios: [%s, %s]\nstages: [lut, orbit, noise, gfr, report]\nslurm: {gfr: {ntasks: 2}}\n' \
  "$src/configs/scenarios/standard.yaml" "$src/configs/scenarios/single_top.yaml" > "$campaign_dir/J.yaml"

i=0
for p in "${payloads[@]}"; do
  i=$((i + 1))
  run="$work/runs/$p" scripts="$work/scripts-$i" records="$work/records-$i"
  mkdir -p "$records" "$work/runs"
  for launcher in srun mpirun; do
    rm -rf "$scripts" "$records"/* "$records/.jobs"
    if ! "$exe" slurm "$campaign_dir/J.yaml" -o "$scripts" --run-dir "$run" --executable "$work/stubs/graceloop-stub" \
         --launcher $launcher > "$work/slurm-$i.log" 2>&1; then
      cat "$work/slurm-$i.log"; bad "graceloop slurm refused run directory '$p'"; continue
    fi
    export RECORDS=$records
    PATH="$work/stubs:$PATH" bash "$scripts/submit.sh" > "$work/submit-$i.log" 2>&1 || { cat "$work/submit-$i.log"; bad "submit.sh failed"; }
    for job in prepare gfr report; do
      (cd "$work" && SLURM_ARRAY_TASK_ID=1 SLURM_NTASKS=2 SLURM_CPUS_PER_TASK=1 PATH="$work/stubs:$PATH" bash "$scripts/$job.sbatch") \
        > "$work/$job-$i.log" 2>&1 || { cat "$work/$job-$i.log"; bad "$job.sbatch failed"; }
    done
    # What the program was given: each path as one argument, nothing split, nothing expanded.
    expected=$(for stages in lut,orbit,noise gfr; do
                 printf '== graceloop-stub\n<run>\n<%s>\n<-o>\n<%s>\n<--scenario-index>\n<1>\n<--stages>\n<%s>\n' \
                   "$campaign_dir/J.yaml" "$run" "$stages"; done
               printf '== graceloop-stub\n<run>\n<%s>\n<-o>\n<%s>\n<--stages>\n<report>\n' "$campaign_dir/J.yaml" "$run")
    [ "$(cat "$records/graceloop-stub" 2>/dev/null)" = "$expected" ] && echo "ok: run dir '$p' ($launcher): the program got each path as one argument" ||
      { bad "run dir '$p' ($launcher): the program got:"; cat "$records/graceloop-stub"; }
    # sbatch got the log file with % written %% (sbatch's patterns) and the job ids chained.
    logs=${run//%/%%}/logs
    grep -qxF "<--output=$logs/prepare_%A_%a.log>" "$records/sbatch" && grep -qxF "<--dependency=aftercorr:101>" "$records/sbatch" &&
      grep -qxF "<--dependency=afterok:102>" "$records/sbatch" && echo "ok: sbatch got the log files and dependencies" ||
      { bad "sbatch got:"; cat "$records/sbatch"; }
  done
done

# A campaign without some stages: each task runs only those it names (lut left out: the
# prepare task runs orbit and noise; no gfr: its task does nothing).
printf 'name: partial\nscenarios: [%s]\nstages: [orbit, noise, report]\n' "$src/configs/scenarios/standard.yaml" > "$work/partial.yaml"
"$exe" slurm "$work/partial.yaml" -o "$work/partial" --run-dir "$work/partial-run" > "$work/partial.log" 2>&1 || { cat "$work/partial.log"; bad "graceloop slurm refused the partial campaign"; }
grep -q -- '--stages orbit,noise$' "$work/partial/prepare.sbatch" && ! grep -q -- '--stages gfr' "$work/partial/gfr.sbatch" &&
  grep -q '^: # the campaign names none of these stages' "$work/partial/gfr.sbatch" && echo "ok: the tasks run only the campaign's stages" ||
  { bad "partial campaign's scripts:"; cat "$work/partial/prepare.sbatch" "$work/partial/gfr.sbatch"; }

left=$(ls -A "$m")
[ -z "$left" ] && echo "ok: no payload executed" || bad "payloads executed: $left"
[ $fail -eq 0 ] && echo "generated-script test passed"
exit $fail
