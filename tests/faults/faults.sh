#!/usr/bin/env bash
# Fault cases of issue 16 (docs/faults.md), each run as its own CTest test:
#   disk_full_hdf5     io::Writer on a 1 MB tmpfs, serial, 1 and 2 MPI ranks, on an empty disk and
#                      on one that stays full: a clear error on every rank naming the file and
#                      the full disk, no .tmp left, no crash in MPI_Finalize, no hang
#   writer_bad_slab    a parallel io::Writer whose rank 1 writes outside its dataset: every rank
#                      ends with rank 1's error (no hang in the collective write)
#   disk_full_stage_*  a stage of `graceloop run` whose disk fills after the free-space check
#                      (noise on 1 and 2 ranks, orbit, lut, gfr on 2 ranks): every rank ends
#                      within seconds with exit 1 and the message; no crash, no .tmp, no .lock
#   read_only_stage_noise_2ranks  the noise stage's file on a read-only file system: both
#                      ranks end with exit 1 and the message, not by MPI_Abort
#   disk_full_orbit    an orbit into an 11 MB tmpfs: refused before the run (free space), exit 1
#   disk_full_noise    a 2-rank noise series into a 2 MB tmpfs: refused, exit 1, nothing left
#   concurrent_orbit   two `orbit -o` of the same file at once: one completes, the other is
#                      refused naming the holder; no stale checkpoint
#   concurrent_run     two `run -o DIR` at once: the second is refused naming the holder
#   killed_rank        kill -9 of one of 2 ranks: the job ends within 10 s
#   stopped_rank       SIGSTOP of one of 2 ranks: the other waits idle (not at 99 % CPU) and
#                      ends the job after GRACELOOP_WAIT_TIMEOUT_S
#   signal_orbit       SIGTERM to a running `orbit -o`: exit 143, no .lock, no .tmp
#   signal_run         SIGINT to a running `run -o DIR`: exit 130, no .lock, no .tmp
#   orbit_error_no_rows an orbit failing before its first checkpoint leaves no row log
#   progress_lut       a long `lut build` states its work and shows progress within seconds
# The disk cases mount a tmpfs (root only): without root they exit 77 (CTest: skipped).
# Usage: faults.sh GRACELOOP DISK_FULL_WRITER MPIEXEC SRCDIR WORKDIR CASE
set -uo pipefail
exe=$1 writer=$2 mpiexec=$3 src=$4 work=$5 name=$6
fix=$work/fixture  # the corpus fixture (bad_input.sh fixture)
dir=$work/fault-$name
mpirun=("$mpiexec" -n 2 --oversubscribe --allow-run-as-root -x OPENBLAS_NUM_THREADS=1)
rm -rf "$dir" && mkdir -p "$dir"
fail=0
bad() { echo "FAIL: $*"; fail=1; }
ok() { echo "ok: $*"; }
no_tmp() { local left; left=$(find "$1" -name '*.tmp*' 2>/dev/null); [ -z "$left" ] && ok "no temporary file left" || bad "temporary files left: $left"; }

mounted=""
cleanup() { [ -n "$mounted" ] && umount "$mounted" 2>/dev/null; }
trap cleanup EXIT
small_disk() {  # small_disk SIZE [MOUNT_OPTIONS]: a tmpfs at $dir/disk, or exit 77 (skipped)
  mkdir -p "$dir/disk"
  if ! mount -t tmpfs -o size="$1"${2:+,$2} tmpfs "$dir/disk" 2>"$dir/mount.log"; then
    echo "skipped: cannot mount a tmpfs (needs root): $(cat "$dir/mount.log")"
    exit 77
  fi
  mounted=$dir/disk
}

writer_run() {  # writer_run DIR MODE RANKS: disk_full_writer must pass within 30 s
  local cmd=("$writer" "$1" "$2") rc
  [ "$3" -gt 1 ] && cmd=("${mpirun[@]}" "${cmd[@]}")
  timeout -k 5 30 "${cmd[@]}" > "$dir/$2.log" 2>&1; rc=$?
  cat "$dir/$2.log"
  [ $rc -eq 0 ] && ok "$2 on $3 rank(s): every rank named the error, MPI_Finalize passed" \
    || bad "$2 on $3 rank(s): exit code $rc (124: a hang, killed after 30 s; 139: a crash)"
}

case_disk_full_hdf5() {
  small_disk 1m
  writer_run "$dir/disk" serial 1
  writer_run "$dir/disk" parallel 1
  writer_run "$dir/disk" parallel 2
  writer_run "$dir/disk" parallel-whole 2
  no_tmp "$dir/disk"
  # A disk that stays full when the file is discarded (another file holds the rest): the
  # close of the discarded file must not need it (it used to fail and crash MPI_Finalize).
  fallocate -l 1016k "$dir/disk/filler" || bad "fallocate"
  writer_run "$dir/disk" serial 1
  writer_run "$dir/disk" parallel 1
  writer_run "$dir/disk" parallel-whole 2
  no_tmp "$dir/disk"
}

case_writer_bad_slab() { writer_run "$dir" bad-slab 2; no_tmp "$dir"; }

# A disk that fills after the free-space check, deterministically: the stage's temporary
# output OUTPUT.tmp (in the run directory, on the big disk that the check measures) is a link
# to a file on a 256 kB tmpfs that a filler leaves 8 kB of: HDF5 creates the file, meets
# ENOSPC part-way, and the discarded file cannot be flushed onto that disk either.
full_after_check() {  # full_after_check OUTPUT
  small_disk 256k
  fallocate -l 248k "$dir/disk/filler" || bad "fallocate"
  mkdir -p "$(dirname "$1")"
  ln -s "$dir/disk/$(basename "$1").tmp" "$1.tmp"
}
stage_campaign() {  # the fixture's scenario as a one-scenario campaign, run directory $dir/R
  printf 'name: c\nscenarios: [%s]\nstages: [lut, orbit, noise, gfr]\noverrides:\n  lut: {resolution_deg: 30}\n  gfr: {max_degree: 8, arc_length_s: 1800, filter_order: 10, iterations: 2}\n' "$fix/S.yaml" > "$dir/J.yaml"
  mkdir -p "$dir/R/S"
}
# stage_fails STAGE RANKS OUTPUT PATTERN: `graceloop run --stages STAGE` on RANKS ranks must end
# every rank within 30 s with exit code 1 and PATTERN in its output, without a crash or an
# MPI_Abort, and leave no OUTPUT, temporary file or lock.
stage_fails() {
  local stage=$1 ranks=$2 out=$3 pattern=$4 rc t0=$SECONDS
  local run=("$exe" run "$dir/J.yaml" -o "$dir/R" --stages "$stage")
  [ "$ranks" -gt 1 ] && run=("${mpirun[@]}" "${run[@]}")
  timeout -k 5 30 "${run[@]}" > "$dir/log" 2>&1; rc=$?
  cat "$dir/log"
  [ $rc -eq 1 ] && ok "$stage on $ranks rank(s): exit code 1 after $((SECONDS - t0)) s" \
    || bad "$stage on $ranks rank(s): exit code $rc, expected 1 (124: a hang, killed after 30 s; 139: a crash)"
  grep -Eq -- "$pattern" "$dir/log" && ok "the message matches '$pattern'" || bad "no message matching '$pattern'"
  grep -Eq "Segmentation|aborting all|MPI_ABORT" "$dir/log" && bad "a crash or an MPI_Abort" || ok "no crash, no MPI_Abort"
  [ ! -e "$out" ] || bad "$out written"
  no_tmp "$dir/R"
  [ ! -e "$dir/R/S/.lock" ] && ok "no lock left" || bad "lock left: $dir/R/S/.lock"
}
disk_full() { echo "$(basename "$1").tmp.*the disk is full"; }

case_disk_full_stage_noise() {
  stage_campaign && cp "$fix/orbit.h5" "$dir/R/S/"
  full_after_check "$dir/R/S/noise.h5"
  stage_fails noise 1 "$dir/R/S/noise.h5" "$(disk_full noise.h5)"
}
case_disk_full_stage_noise_2ranks() {
  stage_campaign && cp "$fix/orbit.h5" "$dir/R/S/"
  full_after_check "$dir/R/S/noise.h5"
  stage_fails noise 2 "$dir/R/S/noise.h5" "$(disk_full noise.h5)"
}
case_disk_full_stage_orbit() {
  stage_campaign
  full_after_check "$dir/R/S/orbit.h5"
  stage_fails orbit 1 "$dir/R/S/orbit.h5" "$(disk_full orbit.h5)"
}
case_disk_full_stage_gfr_2ranks() {
  stage_campaign && cp "$fix/orbit.h5" "$fix/noise.h5" "$dir/R/S/"
  full_after_check "$dir/R/S/gfr.h5"
  stage_fails gfr 2 "$dir/R/S/gfr.h5" "$(disk_full gfr.h5)"
}
case_disk_full_stage_lut() {
  # The table's name holds its identity: a first run elsewhere says it.
  stage_campaign
  "$exe" run "$dir/J.yaml" -o "$dir/R0" --stages lut > "$dir/first.log" 2>&1 || { cat "$dir/first.log"; bad "lut stage"; return; }
  local table; table=$(cd "$dir/R0/S" && ls lut/*.h5)
  full_after_check "$dir/R/S/$table"
  stage_fails lut 1 "$dir/R/S/$table" "$(disk_full "$table")"
}
case_read_only_stage_noise_2ranks() {
  stage_campaign && cp "$fix/orbit.h5" "$dir/R/S/"
  small_disk 64k ro
  ln -s "$dir/disk/noise.h5.tmp" "$dir/R/S/noise.h5.tmp"
  stage_fails noise 2 "$dir/R/S/noise.h5" "noise.h5.tmp.*is not writable \(Read-only file system\)"
}

case_disk_full_orbit() {
  small_disk 11m
  "$exe" orbit "$fix/S.yaml" -o "$dir/disk/orbit.h5" > "$dir/log" 2>&1; local rc=$?
  cat "$dir/log"
  [ $rc -eq 1 ] || bad "exit code $rc, expected 1"
  grep -q "orbit.h5.*available (disk full?)" "$dir/log" && ok "refused naming the file and the free space" || bad "no disk-full message"
  [ ! -e "$dir/disk/orbit.h5" ] || bad "orbit.h5 written"
  no_tmp "$dir/disk"
}

case_disk_full_noise() {
  small_disk 2m
  sed 's/^duration_s: .*/duration_s: 864005/' "$fix/N.yaml" > "$dir/N.yaml"
  "${mpirun[@]}" "$exe" noise series "$dir/N.yaml" -o "$dir/disk/noise.h5" > "$dir/log" 2>&1; local rc=$?
  cat "$dir/log"
  [ $rc -eq 1 ] || bad "exit code $rc, expected 1"
  grep -q "noise.h5.*available (disk full?)" "$dir/log" && ok "refused naming the file and the free space" || bad "no disk-full message"
  [ ! -e "$dir/disk/noise.h5" ] || bad "noise.h5 written"
  no_tmp "$dir/disk"
}

case_concurrent_orbit() {
  sed 's/^span_days: .*/span_days: 2/' "$fix/S.yaml" > "$dir/S.yaml"
  "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5" > "$dir/first.log" 2>&1 &
  local first=$!
  for _ in $(seq 200); do [ -e "$dir/o.h5.lock" ] && break; sleep 0.05; done
  "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5" > "$dir/second.log" 2>&1; local rc=$?
  wait $first; local rc1=$?
  cat "$dir/second.log"
  [ $rc -eq 1 ] || bad "second run: exit code $rc, expected 1"
  grep -q "o.h5.lock: in use by pid $first" "$dir/second.log" && ok "second run refused naming the holder (pid $first)" || bad "no holder named"
  [ $rc1 -eq 0 ] || { cat "$dir/first.log"; bad "first run: exit code $rc1"; }
  /usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1]); sys.exit(0 if f.attrs['complete']==b'yes' or f.attrs['complete']=='yes' else 1)" "$dir/o.h5" \
    && ok "the first run's orbit is complete" || bad "orbit.h5 not complete"
  [ ! -e "$dir/o.h5.ckpt" ] && [ ! -e "$dir/o.h5.lock" ] && ok "no stale checkpoint or lock" || bad "stale side files: $(ls "$dir")"
}

case_concurrent_run() {
  printf 'name: c\nscenarios: [%s]\nstages: [lut, orbit]\noverrides: {span_days: 2}\n' "$fix/S.yaml" > "$dir/J.yaml"
  "$exe" run "$dir/J.yaml" -o "$dir/R" > "$dir/first.log" 2>&1 &
  local first=$!
  for _ in $(seq 200); do [ -e "$dir/R/S/.lock" ] && break; sleep 0.05; done
  "$exe" run "$dir/J.yaml" -o "$dir/R" > "$dir/second.log" 2>&1; local rc=$?
  wait $first; local rc1=$?
  cat "$dir/second.log"
  [ $rc -eq 1 ] || bad "second run: exit code $rc, expected 1"
  grep -q "R/S/.lock: in use by pid $first" "$dir/second.log" && ok "second run refused naming the holder" || bad "no holder named"
  [ $rc1 -eq 0 ] || { cat "$dir/first.log"; bad "first run: exit code $rc1"; }
  [ -s "$dir/R/S/orbit.h5" ] && ok "the first run completed" || bad "no orbit.h5"
}

# The pid of MPI rank R among the processes whose command line matches PATTERN.
rank_pid() {  # rank_pid R PATTERN
  local p
  for p in $(pgrep -f -- "$2"); do
    { tr '\0' '\n' < /proc/$p/environ; } 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1" && { echo $p; return; }
  done
}
cpu_ticks() { awk '{print $14 + $15}' /proc/$1/stat 2>/dev/null; }

case_killed_rank() {
  # A 2-rank campaign of one scenario: kill -9 of rank 0 while it runs the orbit (rank 1
  # waits for it): mpiexec must end the job, and no orbit.h5 may appear.
  printf 'name: c\nscenarios: [%s]\nstages: [lut, orbit]\noverrides: {span_days: 5}\n' "$fix/S.yaml" > "$dir/J.yaml"
  setsid "${mpirun[@]}" "$exe" run "$dir/J.yaml" -o "$dir/R" > "$dir/log" 2>&1 &
  local job=$! rank0=""
  for _ in $(seq 400); do
    grep -q "orbit S: started" "$dir/log" 2>/dev/null && rank0=$(rank_pid 0 "run $dir/J.yaml") && [ -n "$rank0" ] && break
    sleep 0.05
  done
  [ -n "$rank0" ] || { cat "$dir/log"; bad "rank 0 not found"; kill -9 -- -$job 2>/dev/null; return; }
  local t0=$SECONDS
  kill -9 "$rank0"
  for _ in $(seq 200); do kill -0 $job 2>/dev/null || break; sleep 0.05; done
  if kill -0 $job 2>/dev/null; then bad "the job still runs 10 s after a rank was killed"; kill -9 -- -$job; else ok "the job ended $((SECONDS - t0)) s after kill -9 of rank 0"; fi
  wait $job 2>/dev/null
  [ ! -e "$dir/R/S/orbit.h5" ] && ok "no orbit.h5" || bad "orbit.h5 written"
}

case_stopped_rank() {
  # A 2-rank campaign of one scenario: rank 0 runs the orbit while rank 1 waits for it. Stop
  # rank 0: rank 1 must wait idle and end the job when GRACELOOP_WAIT_TIMEOUT_S has passed.
  export GRACELOOP_WAIT_TIMEOUT_S=4
  printf 'name: c\nscenarios: [%s]\nstages: [lut, orbit]\noverrides: {span_days: 5}\n' "$fix/S.yaml" > "$dir/J.yaml"
  setsid "${mpirun[@]}" -x GRACELOOP_WAIT_TIMEOUT_S "$exe" run "$dir/J.yaml" -o "$dir/R" > "$dir/log" 2>&1 &
  local job=$! rank0="" rank1=""
  for _ in $(seq 400); do
    grep -q "orbit S: started" "$dir/log" 2>/dev/null && rank0=$(rank_pid 0 "run $dir/J.yaml") && rank1=$(rank_pid 1 "run $dir/J.yaml") &&
      [ -n "$rank0" ] && [ -n "$rank1" ] && break
    sleep 0.05
  done
  [ -n "$rank0" ] && [ -n "$rank1" ] || { cat "$dir/log"; bad "ranks not found"; kill -9 -- -$job; return; }
  kill -STOP "$rank0"
  sleep 0.5
  local c0 c1
  c0=$(cpu_ticks "$rank1"); sleep 2; c1=$(cpu_ticks "$rank1")
  local pct=$(( (c1 - c0) / 2 ))  # ticks of 1/100 s over 2 s
  [ "$pct" -lt 20 ] && ok "the waiting rank used $pct % CPU" || bad "the waiting rank used $pct % CPU (spins)"
  for _ in $(seq 300); do kill -0 $job 2>/dev/null || break; sleep 0.05; done
  if kill -0 $job 2>/dev/null; then bad "the job still runs after the wait limit"; kill -CONT "$rank0"; kill -9 -- -$job 2>/dev/null; fi
  kill -CONT "$rank0" 2>/dev/null
  wait $job 2>/dev/null
  tail -5 "$dir/log"
  grep -q "GRACELOOP_WAIT_TIMEOUT_S" "$dir/log" && ok "the waiting rank ended the job, naming the limit" || bad "no wait-limit message"
}

# signal_case SIGNAL CODE LOCK LOG COMMAND...: starts COMMAND, sends SIGNAL half a second after
# LOCK appeared, and checks: exit code CODE (128 + signal: killed by it), LOCK removed, no
# temporary file in the case's folder.
signal_case() {
  local sig=$1 code=$2 lock=$3 log=$4
  shift 4
  set -m  # its own process group: without job control bash starts background jobs with SIGINT ignored
  "$@" > "$log" 2>&1 &
  local pid=$!
  set +m
  for _ in $(seq 400); do [ -e "$lock" ] && break; sleep 0.05; done
  [ -e "$lock" ] || { cat "$log"; bad "no lock file $lock"; kill -9 $pid; return; }
  sleep 0.5
  kill -"$sig" $pid
  wait $pid; local rc=$?
  tail -3 "$log"
  [ $rc -eq "$code" ] && ok "SIG$sig: exit code $rc" || bad "SIG$sig: exit code $rc, expected $code"
  [ ! -e "$lock" ] && ok "the lock file is removed" || bad "$lock left behind"
  no_tmp "$dir"
}

case_signal_orbit() {
  sed 's/^span_days: .*/span_days: 2/' "$fix/S.yaml" > "$dir/S.yaml"
  signal_case TERM 143 "$dir/o.h5.lock" "$dir/orbit.log" "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5"
  [ ! -e "$dir/o.h5" ] && ok "no orbit.h5" || bad "orbit.h5 written"
}

case_signal_run() {
  printf 'name: c\nscenarios: [%s]\nstages: [lut, orbit]\noverrides: {span_days: 2}\n' "$fix/S.yaml" > "$dir/J.yaml"
  signal_case INT 130 "$dir/R/S/.lock" "$dir/run.log" "$exe" run "$dir/J.yaml" -o "$dir/R"
}

case_orbit_error_no_rows() {
  # An orbit that fails after its row log was opened and before its first checkpoint (a
  # constant density of 1e-4 kg/m^3, that of 50 km altitude, makes the satellites fall at the
  # first steps) ends with exit 1 and removes its row log: without a checkpoint no resume can use it.
  sed 's/drag: {enabled: true, density: nrlmsise00}/drag: {enabled: true, density: constant, rho_kg_m3: 1.0e-4}/' "$fix/S.yaml" > "$dir/S.yaml"
  "$exe" orbit "$dir/S.yaml" -o "$dir/o.h5" > "$dir/log" 2>&1; local rc=$?
  tail -3 "$dir/log"
  [ $rc -eq 1 ] && ok "exit code 1" || bad "exit code $rc, expected 1"
  [ ! -e "$dir/o.h5" ] && [ ! -e "$dir/o.h5.rows" ] && [ ! -e "$dir/o.h5.ckpt" ] && ok "no orbit, row log or checkpoint left" || bad "left: $(ls "$dir")"
}

case_progress_lut() {
  # A long table (single_bottom at 0.25 deg: 1,038,240 directions, about 5 min) must say at
  # once how much work it is and show a progress line within seconds, not after minutes.
  timeout 12 "$exe" lut build "$src/configs/shapes/single_bottom.yaml" -o "$dir/t.h5" --resolution-deg 0.25 > "$dir/log" 2>&1
  cat "$dir/log"
  grep -q "lut single_bottom: 1038240 directions at 0.25 deg, up to [0-9]* rays each" "$dir/log" && ok "the work is stated up front" || bad "no work estimate"
  grep -Eq "lut single_bottom: [0-9.]+% done, elapsed [0-9]+ s, remaining ~[0-9]+ s" "$dir/log" && ok "a progress line within 12 s" || bad "no progress line within 12 s"
}

declare -F "case_$name" >/dev/null || { echo "faults.sh: no case '$name'"; exit 2; }
"case_$name"
exit $fail
