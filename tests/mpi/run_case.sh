#!/usr/bin/env bash
# The distributed runs, as a user starts them (launch/local.sh), one case per
# ctest entry: bash run_case.sh CASE. Needs SPRINGBOK_EXE, FAULT_RUNNER,
# SOURCE_DIR and WORK_DIR in the environment.
set -euo pipefail
case_name=$1
src=$SOURCE_DIR
work=$WORK_DIR/$case_name
rm -rf "$work" && mkdir -p "$work" && cd "$work"
local_sh=$src/launch/local.sh
gait=$src/tests/mpi/tiny_gait.toml
# a slower build (launch/test_sanitizers.sh) sets fewer: hang runs of fewer
# generations last as long, and the resume path's code is the same at any kill
hang_generations=${HANG_GENERATIONS:-600}
master_kills=${MASTER_KILLS:-20}
morphology=$src/tests/mpi/tiny_morphology.toml

fail() { echo "FAIL: $*" >&2; exit 1; }
same() { cmp -s "$1" "$2" || { diff <(head -c 3000 "$1") <(head -c 3000 "$2") >&2 || true; fail "$1 and $2 differ"; }; }
# a job must end by itself: a hang is a failure, not a wait
ranks() { local n=$1; shift; timeout 120 "$local_sh" "$n" "$@"; }
expect_in() { grep -q -- "$1" "$2" || { cat "$2" >&2; fail "'$1' not in $2"; }; }
# aborted_job_ok CODE ERR: a job the master ended with MPI_Abort(0) exited
# cleanly: 0, or Open MPI 4.1's mpirun crashing in its own PMIx teardown after
# the abort (SIGSEGV in PMIx_server_finalize, its backtrace in ERR), once the
# run was complete; what the run wrote is checked after either way
aborted_job_ok() {
  [ "$1" -eq 0 ] && return 0
  if [ "$1" -eq 139 ] && grep -q "PMIx_server_finalize" "$2"; then
    echo "mpirun crashed in PMIx_server_finalize after MPI_Abort (Open MPI's teardown, not the run's)"
    return 0
  fi
  cat "$2" >&2
  fail "exit code $1, not 0 (124: it hung)"
}

# stop_at_generation PID GEN SIG LOG CODE [TARGET]: once LOG shows generation
# GEN, sends SIG to TARGET (default PID) and expects PID to exit with CODE
stop_at_generation() {
  local pid=$1 at=$2 sig=$3 log=$4 want=$5 target=${6:-$1} code=0
  # a generation of the tiny gait takes milliseconds on a fast machine: poll often
  for _ in $(seq 1 12000); do
    grep -q "^gen $at/" "$log" 2>/dev/null && break
    sleep 0.002
  done
  kill "-$sig" "$target" 2>/dev/null || fail "the run ended before SIG$sig"
  wait "$pid" || code=$?
  [ "$code" -eq "$want" ] || { cat "$log" >&2; fail "exit code $code after SIG$sig, not $want"; }
}

# inspect --json without what differs between two files of the same run,
# and without its writer, once it is checked that the run has ended
without_file_and_time() {
  /usr/bin/python3 -c 'import json, sys
j = json.load(sys.stdin)
for k in ("file", "written", "written_by"): j.pop(k)
if j.pop("running") is not None:
    sys.exit("the ended run says it is being written")
print(json.dumps(j, indent=1))'
}

# inspect --json of a split run's files, without what differs from one job's
# file (a split run has each file's write time and writer, an array); every
# job has ended, so no file may say it is being written
without_files_and_time() {
  /usr/bin/python3 -c 'import json, sys
j = json.load(sys.stdin)
for k in ("file", "files", "written", "written_by"): j.pop(k, None)
running = j.pop("running", None)
if running is not None and any(w is not None for w in running):
    sys.exit(f"a file of the ended run says it is being written: {running}")
print(json.dumps(j, indent=1))'
}

# rank_pid PATTERN RANK [COMM]: the pid of rank RANK of the job whose command
# line holds PATTERN, once it has started; COMM is the executable's name
# (default springbok; /proc, not pgrep: procps is not part of a minimal Debian)
rank_pid() {
  local p comm=${3:-springbok}
  for _ in $(seq 1 200); do
    for p in /proc/[0-9]*; do
      [ "$(cat "$p/comm" 2>/dev/null)" = "$comm" ] || continue
      # this case's run only, not another test's run of the same command
      [ "$(readlink "$p/cwd" 2>/dev/null)" = "$PWD" ] || continue
      tr '\0' ' ' <"$p/cmdline" 2>/dev/null | grep -q -- "$1" || continue
      grep -qz "^OMPI_COMM_WORLD_RANK=$2\$" "$p/environ" 2>/dev/null && { echo "${p#/proc/}"; return; }
    done
    sleep 0.05
  done
  return 1
}
master_of() { rank_pid "$1" 0; }

# wait_for_line PATTERN LOG: until LOG holds a line matching PATTERN (at most a minute)
wait_for_line() {
  for _ in $(seq 1 3000); do
    grep -q -- "$1" "$2" 2>/dev/null && return
    sleep 0.02
  done
  fail "'$1' never came in $2"
}

# tiny_gait.toml with a short hang rule, so that a silent worker is noticed in seconds
hang_config() {
  cp "$gait" hang.toml
  printf '\n[workers]\nhang_after = 10\nhang_floor = 2\n' >>hang.toml
}

# the undisturbed run a hang case must equal: 600 generations, 6 s on an idle
# 2-core machine, so that the 2 s limit falls within the run (a silence the
# run outlasts is only seen as it stops)
hang_reference() {
  hang_config
  "$SPRINGBOK_EXE" evolve --config hang.toml --generations "$hang_generations" --threads 1 --summary reference.json \
    --out reference.h5 >reference.log
  inspect_hung reference.h5 0
}

# inspect_hung FILE WORKERS: FILE's run counts WORKERS silent workers and at
# least one request copied from them; its inspect --json without them (and
# without what differs between files) goes to FILE.inspect.json
inspect_hung() {
  "$SPRINGBOK_EXE" inspect --json "$1" >"$1.raw.json"
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
path, workers = sys.argv[1], int(sys.argv[2])
j = json.load(open(path + ".raw.json"))
hung, copied = j.pop("hung_workers"), j.pop("hung_requests_copied")
for k in ("file", "written", "written_by"): j.pop(k)
if hung != workers or (workers > 0 and copied < 1):
    sys.exit(f"{path}: {hung} workers reported hung, {copied} requests copied; expected {workers}, and copies")
print(f"{path}: {hung} worker(s) reported hung, {copied} request(s) copied from them")
json.dump(j, open(path + ".inspect.json", "w"), indent=1)
PY
}

# no process of this case left behind (a stopped rank, say)
no_rank_left() {
  local p
  for p in /proc/[0-9]*; do
    case "$(cat "$p/comm" 2>/dev/null)" in springbok | mpi_fault_runne*) ;; *) continue ;; esac
    # this case's processes only, not another test's run of the same command
    [ "$(readlink "$p/cwd" 2>/dev/null)" = "$PWD" ] || continue
    tr '\0' ' ' <"$p/cmdline" 2>/dev/null | grep -q -- "$1" || continue
    grep -q '^State:.*Z' "$p/status" 2>/dev/null && continue
    fail "a rank of the job was left behind: pid ${p#/proc/} ($(grep '^State' "$p/status"))"
  done
}

# launched_rank PID RANK: the pid of rank RANK among the children of mpirun
# PID, once it has started; fails when mpirun has ended (a scan of its
# children, not of every process: a moment measured in milliseconds)
launched_rank() {
  local child
  for _ in $(seq 1 1000); do
    for child in $(cat /proc/"$1"/task/*/children 2>/dev/null); do
      grep -qz "^OMPI_COMM_WORLD_RANK=$2\$" "/proc/$child/environ" 2>/dev/null && { echo "$child"; return; }
    done
    kill -0 "$1" 2>/dev/null || return 1
    sleep 0.01
  done
  return 1
}

# wait_killed_job LAUNCHER LOG: waits for a job whose rank 0 was killed. Open
# MPI 4.1's mpirun at times never exits after reporting the killed rank (a
# PMIx "UNREACHABLE" error in LOG, no rank of its left alive): then, after
# 30 s, it is killed and the case goes on; a job with a rank still alive is
# waited for as long as it takes
wait_killed_job() {
  local launcher=$1 log=$2 child alive
  for _ in $(seq 1 300); do
    kill -0 "$launcher" 2>/dev/null || break
    sleep 0.1
  done
  while kill -0 "$launcher" 2>/dev/null; do
    alive=0
    for child in $(cat /proc/"$launcher"/task/*/children 2>/dev/null); do
      [ "$(awk '{ print $3 }' "/proc/$child/stat" 2>/dev/null)" = Z ] || alive=1
    done
    if [ "$alive" -eq 0 ] && grep -q "PMIX ERROR: UNREACHABLE" "$log"; then
      echo "mpirun hung after reporting its killed rank 0 (Open MPI's PMIx error, every rank gone): killed"
      kill -9 "$launcher" 2>/dev/null || true
      break
    fi
    sleep 1
  done
  wait "$launcher" 2>/dev/null || true
}

# kill_master_after MS TAG EVOLVE_ARGS...: a two-rank evolve, its rank 0
# killed with SIGKILL MS milliseconds after the launch (unless it has ended)
kill_master_after() {
  local ms=$1 tag=$2 launch master waited
  shift 2
  launch=$(date +%s%N)
  "$local_sh" 2 evolve "$@" >"$tag.log" 2>&1 &   # local.sh execs mpirun
  local launcher=$!
  master=$(launched_rank "$launcher" 0) || true
  waited=$((($(date +%s%N) - launch) / 1000000))
  if [ "$waited" -lt "$ms" ]; then sleep "$(awk "BEGIN { print ($ms - $waited) / 1000 }")"; fi
  if [ -n "$master" ]; then kill -9 "$master" 2>/dev/null || true; fi
  wait_killed_job "$launcher" "$tag.log"
}

# kill_master_at_checkpoint N DELAY TAG EVOLVE_ARGS...: the same, killed DELAY
# seconds after the N-th checkpoint write of run.h5 began (run.h5.tmp appeared)
kill_master_at_checkpoint() {
  local nth=$1 delay=$2 tag=$3 master
  shift 3
  "$local_sh" 2 evolve "$@" >"$tag.log" 2>&1 &
  local launcher=$!
  master=$(launched_rank "$launcher" 0) || fail "rank 0 not found"
  /usr/bin/python3 - "$master" run.h5.tmp "$nth" "$delay" <<'PY' || fail "checkpoint write $nth not seen"
import os, sys, time
pid, path, nth, delay = int(sys.argv[1]), sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
seen, present, deadline = 0, False, time.monotonic() + 60
while time.monotonic() < deadline:
    now = os.path.exists(path)
    if now and not present:
        seen += 1
        if seen == nth:
            if delay:
                time.sleep(delay)
            os.kill(pid, 9)
            sys.exit(0)
    present = now
    time.sleep(0.0001)   # a write takes milliseconds; a spinning poll would take a core from the run
sys.exit(1)
PY
  wait_killed_job "$launcher" "$tag.log"
}

# resume_or_start GENERATIONS RUNNER ARGS...: RUNNER ARGS --resume run.h5 when
# a checkpoint is there, else the run from its start (killed before its first)
resume_or_start() {
  local generations=$1
  shift
  if [ -e run.h5 ]; then
    "$@" --resume run.h5
  else
    "$@" --config "$gait" --generations "$generations" --out run.h5
  fi
}

# complete FILE: FILE's run is complete
complete() { [ -e "$1" ] && [[ $("$SPRINGBOK_EXE" inspect --json "$1") == *'"complete": true'* ]]; }

# resume_until_complete GENERATIONS TAG: resumes run.h5 until it is complete
# and says how many runs that took
resume_until_complete() {
  local n=0
  while ! complete run.h5; do
    n=$((n + 1))
    [ "$n" -le 3 ] || fail "run.h5 not complete after 3 resumes"
    resume_or_start "$1" ranks 2 evolve >"$2.resume$n.log" 2>&1 || { cat "$2.resume$n.log" >&2; fail "resume $n failed"; }
  done
  echo "$n"
}

# the in-process run every distributed one must equal
reference() { "$SPRINGBOK_EXE" evolve --config "$1" --threads 1 --summary reference.json >reference.log; }

case $case_name in
  determinism_gait | determinism_morphology)
    config=$gait
    [ "$case_name" = determinism_morphology ] && config=$morphology
    reference "$config"
    for n in 1 2 3 4; do
      for threads in 1 2; do
        OMP_NUM_THREADS=$threads ranks "$n" evolve --config "$config" --summary "s$n.$threads.json" >"log$n.$threads"
        same reference.json "s$n.$threads.json"
      done
    done
    echo "identical summaries, populations included, at 1-4 ranks x 1-2 threads"
    ;;

  two_ranks)
    ranks 2 evolve --config "$gait" --out run.h5 --summary s.json --champion-scene champion.toml >log
    expect_in "1 worker, 2 threads" log
    expect_in "% busy" log
    expect_in "master: .* us CPU per evaluation" log
    [ -s run.h5 ] || fail "no run file"
    "$SPRINGBOK_EXE" simulate champion.toml --json >champion.json || fail "the champion scene does not simulate"
    ;;

  three_ranks_resume)
    reference "$gait"
    ranks 3 evolve --config "$gait" --generations 2 --out run.h5 >first.log
    ranks 3 evolve --resume run.h5 --generations 4 --summary resumed.json >second.log
    expect_in "resuming run.h5 after generation 2" second.log
    same reference.json resumed.json
    # resumed in-process from a file the distributed run wrote: the same again
    ranks 3 evolve --config "$gait" --generations 2 --out run2.h5 >third.log
    "$SPRINGBOK_EXE" evolve --resume run2.h5 --generations 4 --summary resumed2.json >fourth.log
    same reference.json resumed2.json
    ;;

  kill_and_resume)
    # killed at whatever point, the run resumes from its last checkpoint to the same end
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 12 --threads 1 --summary reference.json >reference.log
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 12 --threads 1 --out run.h5 >killed.log &
    pid=$!
    for _ in $(seq 1 600); do
      grep -q "^gen 4/12" killed.log 2>/dev/null && break
      sleep 0.05
    done
    kill -9 "$pid" 2>/dev/null || fail "the run ended before it could be killed"
    wait "$pid" 2>/dev/null || true
    [ -s run.h5 ] || fail "no run file after the kill"
    [ ! -e run.h5.tmp ] || echo "(a half-written run.h5.tmp was left beside it, as expected of a kill mid-write)"
    "$SPRINGBOK_EXE" evolve --resume run.h5 --summary resumed.json >resumed.log
    expect_in "resuming run.h5 after generation" resumed.log
    same reference.json resumed.json
    ;;

  kill_master_anywhere)
    # SIGKILL to rank 0 of a two-rank run at 20 (MASTER_KILLS) moments drawn from a seeded
    # generator over the run's length, and at 4 checkpoint writes (as
    # run.h5.tmp appears, and 1, 3 and 10 ms into it); every killed run is
    # resumed, every third one killed again in its first resume, until it is
    # complete, and each ends as the run that was never killed, bit for bit
    generations=20
    start=$(date +%s%N)
    ranks 2 evolve --config "$gait" --generations "$generations" --out whole.h5 >whole.log
    length_ms=$((($(date +%s%N) - start) / 1000000))
    "$SPRINGBOK_EXE" inspect --json whole.h5 | without_file_and_time >whole.inspect.json
    echo "an uninterrupted run takes $length_ms ms"
    RANDOM=20261218   # the same moments every time
    mid_write=0
    kills=$((master_kills + 4))
    for i in $(seq 1 "$kills"); do
      rm -f run.h5 run.h5.* run.history.h5
      if [ "$i" -le "$master_kills" ]; then
        at=$((RANDOM * length_ms / 32768))
        kill_master_after "$at" "$i.first" --config "$gait" --generations "$generations" --out run.h5
        what="after $at ms"
      else
        delays=(0 0.001 0.003 0.010)
        nth=$((3 + 5 * (i - master_kills - 1)))
        delay=${delays[$((i - master_kills - 1))]}
        kill_master_at_checkpoint "$nth" "$delay" "$i.first" --config "$gait" --generations "$generations" --out run.h5
        what="$delay s into checkpoint write $nth"
      fi
      [ -e run.h5.tmp ] && mid_write=$((mid_write + 1))
      again=""
      if [ $((i % 3)) -eq 0 ]; then
        again=$((RANDOM * length_ms / 32768))
        resume_or_start "$generations" kill_master_after "$again" "$i.again"
        again=", again $again ms into its resume"
      fi
      resumes=$(resume_until_complete "$generations" "$i")
      "$SPRINGBOK_EXE" inspect --json run.h5 | without_file_and_time >"$i.inspect.json"
      same whole.inspect.json "$i.inspect.json"
      echo "killed $what$again: complete after $resumes more run(s), the same as the uninterrupted run"
    done
    echo "$mid_write of $kills kills left a checkpoint half written (run.h5.tmp) beside the intact one"
    ;;

  signal_and_resume)
    # each stop signal, at a random generation: the run ends after that
    # generation with exit 75, and resumed it ends as the run that never stopped
    # (300 generations, so that a fast machine is still running when the
    # signal comes, early in the run)
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 300 --threads 1 --summary reference.json \
      --out reference.h5 >reference.log
    "$SPRINGBOK_EXE" inspect --json reference.h5 | without_file_and_time >reference.inspect.json
    set -m   # background jobs keep SIGINT, as a terminal's would
    for sig in INT TERM USR1; do
      at=$((2 + RANDOM % 30))
      echo "SIG$sig after generation $at"
      rm -f run.h5
      "$SPRINGBOK_EXE" evolve --config "$gait" --generations 300 --threads 1 --out run.h5 >"$sig.log" 2>&1 &
      stop_at_generation $! "$at" "$sig" "$sig.log" 75
      expect_in "SIG$sig: the run stops when the generation in flight ends" "$sig.log"
      expect_in "stopped by SIG$sig after generation" "$sig.log"
      "$SPRINGBOK_EXE" inspect run.h5 >"$sig.inspect.txt"
      expect_in "not complete: go on with springbok evolve --resume run.h5" "$sig.inspect.txt"
      "$SPRINGBOK_EXE" evolve --resume run.h5 --summary "$sig.json" >"$sig.resumed.log"
      same reference.json "$sig.json"
      "$SPRINGBOK_EXE" inspect --json run.h5 | without_file_and_time >"$sig.inspect.json"
      same reference.inspect.json "$sig.inspect.json"
    done
    # two ranks: SIGUSR1 to mpirun (it passes it on), SIGTERM to rank 0 itself
    for sig in USR1 TERM; do
      at=$((2 + RANDOM % 30))
      echo "2 ranks, SIG$sig after generation $at"
      rm -f run.h5
      # not under timeout, which would not pass SIGUSR1 on: local.sh execs mpirun
      "$local_sh" 2 evolve --config "$gait" --generations 300 --out run.h5 >"mpi$sig.log" 2>&1 &
      launcher=$!
      target=$launcher
      if [ "$sig" = TERM ]; then
        target=$(master_of "--out run.h5") || fail "rank 0 not found"
      fi
      stop_at_generation "$launcher" "$at" "$sig" "mpi$sig.log" 75 "$target"
      expect_in "stopped by SIG$sig after generation" "mpi$sig.log"
      ranks 2 evolve --resume run.h5 --summary "mpi$sig.json" >"mpi$sig.resumed.log"
      same reference.json "mpi$sig.json"
    done
    ;;

  split_run)
    # two jobs of two ranks, each evolving one group of the islands, migrants
    # through a shared folder: island by island the run one job makes; then
    # again with one job killed (SIGKILL to its master) and resumed
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 16 --threads 1 --out whole.h5 >whole.log
    "$SPRINGBOK_EXE" inspect --json whole.h5 | without_file_and_time >whole.inspect.json
    timeout 300 "$src/launch/split_local.sh" 2 2 "$gait" split --generations 16 || fail "the split run failed"
    expect_in "group 1 of 2: islands 1 to 1 of 2; migrants through split.migrants" split.g1.log
    # what is left: the files of generations after each job's previous checkpoint (15)
    [ "$(cd split.migrants && echo *)" = "i0.g16.to1.migrants.h5 i1.g16.to0.migrants.h5" ] ||
      fail "the migrant files left are $(cd split.migrants && echo *)"
    "$SPRINGBOK_EXE" inspect --json split.g0.h5 split.g1.h5 | without_files_and_time >split.inspect.json
    same whole.inspect.json split.inspect.json
    "$SPRINGBOK_EXE" inspect split.g1.h5 split.g0.h5 >split.inspect.txt
    expect_in "a run split over 2 jobs" split.inspect.txt
    "$SPRINGBOK_EXE" inspect split.g1.h5 >one.txt
    expect_in "group 1 of 2 of a split run: islands 1 to 1" one.txt
    if /usr/bin/python3 -c "import matplotlib, h5py" 2>/dev/null; then
      "$SPRINGBOK_EXE" report --no-video --out report split.g0.h5 split.g1.h5 >report.log 2>&1 || fail "report failed"
      expect_in "<td>split.g0.h5 + split.g1.h5</td>" report/index.html
      "$SPRINGBOK_EXE" report --no-video --out report1 split.g1.h5 >report1.log 2>&1 && fail "report took one group" || true
      expect_in "group 0 is missing" report1.log
    fi

    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 40 --threads 1 --out whole40.h5 >whole40.log
    "$SPRINGBOK_EXE" inspect --json whole40.h5 | without_file_and_time >whole40.inspect.json
    # the second job starts alone, so that it is still running when killed
    # however fast the machine: it waits at its first migration for the
    # first job's migrants, and is killed there; then the first job starts
    # and the second is resumed beside it
    OMP_NUM_THREADS=1 ranks 2 evolve --config "$gait" --generations 40 --out k.g1.h5 --group 1/2 \
      --migrants k.migrants >k.g1.log 2>&1 &
    second=$!
    wait_for_line "waiting for another job's migrants" k.g1.log
    master=$(master_of "k.g1.h5") || fail "rank 0 of the second job not found"
    kill -9 "$master"
    wait "$second" && fail "the killed job ended well" || true
    OMP_NUM_THREADS=1 ranks 2 evolve --config "$gait" --generations 40 --out k.g0.h5 --group 0/2 \
      --migrants k.migrants >k.g0.log 2>&1 &
    first=$!
    ranks 2 evolve --resume k.g1.h5 >k.g1.resumed.log 2>&1 || { cat k.g1.resumed.log >&2; fail "the resumed job failed"; }
    expect_in "resuming k.g1.h5 after generation" k.g1.resumed.log
    wait "$first" || { cat k.g0.log >&2; fail "the first job failed"; }
    "$SPRINGBOK_EXE" inspect --json k.g0.h5 k.g1.h5 | without_files_and_time >k.inspect.json
    same whole40.inspect.json k.inspect.json

    # a job waiting for migrants that do not come stops at the first signal, at its last report
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 40 --threads 1 --out w.g0.h5 --group 0/2 \
      --migrants w.migrants >w.log 2>&1 &
    pid=$!
    for _ in $(seq 1 600); do
      grep -q "waiting for another job's migrants: w.migrants/i1.g2.to0.migrants.h5" w.log 2>/dev/null && break
      sleep 0.05
    done
    kill -USR1 "$pid"
    code=0
    wait "$pid" || code=$?
    [ "$code" -eq 75 ] || { cat w.log >&2; fail "a job waiting for migrants exited $code on SIGUSR1, not 75"; }
    expect_in "stopped by SIGUSR1 after generation 1 of 40" w.log

    # a migrant file of another run is refused by name
    mkdir o.migrants
    cp split.migrants/i1.g16.to0.migrants.h5 o.migrants/i1.g2.to0.migrants.h5
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 4 --seed 5 --threads 1 --out o.g0.h5 --group 0/2 \
      --migrants o.migrants >other.log 2>&1 && fail "a run took another run's migrants" || true
    expect_in "migrant file o.migrants/i1.g2.to0.migrants.h5 is of another run" other.log
    ;;

  slurm_requeue)
    # launch/slurm.sbatch with srun and scontrol standing in: SIGUSR1 before the
    # time limit stops the run at a checkpoint and requeues the job, and the
    # requeued job (the same script again) goes on to the uninterrupted end
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 60 --threads 1 --summary reference.json >reference.log
    mkdir -p bin
    printf '#!/bin/bash
while [[ $1 == --* ]]; do shift; done
exec "$@"
' >bin/srun
    printf '#!/bin/bash
echo "$@" >>%s/scontrol.calls
' "$PWD" >bin/scontrol
    chmod +x bin/srun bin/scontrol
    export PATH=$PWD/bin:$PATH SLURM_JOB_ID=42 SLURM_NTASKS=1 SLURM_JOB_NUM_NODES=1 SLURM_SUBMIT_DIR=$src
    batch=(bash "$src/launch/slurm.sbatch" "$gait" run.h5 --generations 60 --threads 1 --summary s.json)
    "${batch[@]}" >first.log 2>&1 &
    stop_at_generation $! 10 USR1 first.log 0
    expect_in "requeueing job 42" first.log
    grep -qx "requeue 42" scontrol.calls || fail "scontrol requeue was not called"
    [ ! -e s.json ] || fail "a stopped run wrote its summary"
    "${batch[@]}" >second.log 2>&1 || fail "the requeued job failed"
    expect_in "resuming run.h5 after generation" second.log
    same reference.json s.json
    ;;

  damaged_checkpoint)
    # the latest checkpoint torn (a disk that lied about a flush, say): the run
    # goes on from the one before, keeps the torn file, and ends the same
    reference "$gait"
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 3 --out run.h5 >first.log
    [ -s run.h5.prev ] || fail "no previous checkpoint beside run.h5"
    truncate -s 3000 run.h5
    ranks 2 evolve --resume run.h5 --generations 4 --summary resumed.json >second.log 2>&1
    expect_in "kept as run.h5.corrupt; resuming from run.h5.prev (generation 3)" second.log
    [ -s run.h5.corrupt ] || fail "the torn file was not kept"
    same reference.json resumed.json
    ;;

  worker_throws)
    reference "$gait"
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=throw-on-rank:2 \
      ranks 3 evolve --config "$gait" --summary s.json >log 2>err
    expect_in "threw on rank 2: planted fault; retrying on another worker" err
    same reference.json s.json
    ;;

  slow_worker)
    # rank 2 takes 300 ms longer over each request: idle workers take copies of
    # what it holds at the end of a generation, and the result is the same
    reference "$gait"
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=slow-on-rank:2:300 \
      ranks 3 evolve --config "$gait" --summary s.json >log 2>err
    same reference.json s.json
    grep -Eq "requests, [1-9][0-9]* copied to idle workers" log || { cat log >&2; fail "no request was copied"; }
    ;;

  genome_throws)
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=throw-on-individual:3 \
      ranks 3 evolve --config "$gait" --summary s.json >log 2>err
    expect_in "evaluating i0.g1.n3 threw on ranks" err
    expect_in "it counts as invalid" err
    expect_in "invalid i0.g1.n3: evaluation threw on rank .: planted fault for one individual" log
    grep -q '"invalid": 1' s.json || fail "the summary does not count the invalid individual"
    ;;

  worker_setup_fails)
    set +e
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=setup-fails-on-rank:2 \
      ranks 3 evolve --config "$gait" >log 2>err
    code=$?
    set -e
    [ "$code" -ne 0 ] && [ "$code" -ne 124 ] || fail "exit code $code (124: it hung)"
    expect_in "rank 2 failed: rank 2 (.*): planted setup failure" err
    ;;

  worker_dies)
    # long enough that mpirun ends the job before the run's end
    "$SPRINGBOK_EXE" evolve --config "$gait" --generations 60 --threads 1 --summary reference.json \
      --out reference.h5 >reference.log
    "$SPRINGBOK_EXE" inspect --json reference.h5 | without_file_and_time >reference.inspect.json
    set +e
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=exit-on-rank:2:3 \
      ranks 3 evolve --config "$gait" --generations 60 --out run.h5 >log 2>err
    code=$?
    set -e
    [ "$code" -ne 0 ] && [ "$code" -ne 124 ] || fail "exit code $code (124: it hung)"
    expect_in "rank 2: planted exit" err
    [ -s run.h5 ] || fail "the run file written before the failure is gone"
    # nothing written before the failure is lost: the run goes on from its checkpoint
    ranks 2 evolve --resume run.h5 --summary resumed.json >resumed.log
    expect_in "resuming run.h5 after generation" resumed.log
    same reference.json resumed.json

    # SIGKILL to a worker mid-run: mpirun ends the job and names the rank; the
    # checkpoint before it is intact, and resumed the run ends as the one that
    # never stopped, its whole file (history, champion) included. The signal
    # comes as the worker takes its third request, the same moment of the run
    # however loaded the machine (a scan for its pid could lose the race to
    # a run that ends first)
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=kill-on-rank:2:3 \
      ranks 3 evolve --config "$gait" --generations 60 --out killed.h5 >killed.log 2>killed.err &
    launcher=$!
    code=0
    wait "$launcher" || code=$?
    [ "$code" -ne 0 ] && [ "$code" -ne 124 ] || fail "exit code $code after SIGKILL to a worker (124: it hung)"
    expect_in "rank 2 with PID .* exited on signal 9" killed.err
    "$SPRINGBOK_EXE" inspect killed.h5 >killed.inspect.txt
    # mpirun ends the job, or, on a loaded machine, the master (taking the
    # dead rank's work elsewhere as a silent worker's) ends the run first
    if ! grep -q "generation 60 of 60, complete" killed.inspect.txt; then
      expect_in "not complete: go on with springbok evolve --resume killed.h5" killed.inspect.txt
      ranks 3 evolve --resume killed.h5 >killed.resumed.log
    fi
    "$SPRINGBOK_EXE" inspect --json killed.h5 | without_file_and_time >killed.inspect.json
    same reference.inspect.json killed.inspect.json
    no_rank_left "killed.h5"
    ;;

  worker_hangs)
    # rank 2 never returns from its 3rd request: past its time limit the
    # master reports it, hands what it holds to
    # rank 1, and the run ends as an undisturbed one; rank 2 never answers the
    # stop either, so once the run file is complete the master ends the job
    # with MPI_Abort
    hang_reference
    start=$SECONDS
    set +e
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=hang-on-rank:2:3 \
      ranks 3 evolve --config hang.toml --generations "$hang_generations" --out run.h5 --summary s.json >log 2>err
    code=$?
    set -e
    echo "the job took $((SECONDS - start)) s, exit code $code"
    aborted_job_ok "$code" err
    expect_in "rank 2: planted hang" err
    expect_in "rank 2 is silent: it has held request .* past its limit of 2.0 s" err
    expect_in "rank 2 never answered: the run is complete; ending the job with MPI_Abort" err
    same reference.json s.json
    inspect_hung run.h5 1
    same reference.h5.inspect.json run.h5.inspect.json
    "$SPRINGBOK_EXE" inspect run.h5 >inspect.txt
    expect_in "workers silent past their time limit: 1 reported" inspect.txt
    no_rank_left "hang.toml"
    ;;

  worker_stopped)
    # SIGSTOP to rank 2 mid-run, of three ranks: one worker is left, and the
    # run goes on with it to the end an undisturbed run reaches
    hang_reference
    start=$SECONDS
    ranks 3 evolve --config hang.toml --generations "$hang_generations" --out run.h5 --summary s.json >log 2>err &
    launcher=$!
    wait_for_line "^gen 3/$hang_generations" log
    stopped=$(rank_pid "--out run.h5" 2) || fail "rank 2 not found"
    kill -STOP "$stopped"
    trap 'kill -9 "$stopped" 2>/dev/null || true' EXIT   # never leave a stopped process behind
    code=0
    wait "$launcher" || code=$?
    echo "the job took $((SECONDS - start)) s, exit code $code"
    aborted_job_ok "$code" err
    expect_in "rank 2 is silent: it has held request" err
    expect_in "rank 2 never answered: the run is complete; ending the job with MPI_Abort" err
    same reference.json s.json
    inspect_hung run.h5 1
    same reference.h5.inspect.json run.h5.inspect.json
    no_rank_left "--out run.h5"
    ;;

  every_worker_hangs)
    # the only worker never answers: the run stops with a clear error, and
    # its run file keeps the last checkpoint, from which it resumes to the end
    hang_config
    "$SPRINGBOK_EXE" evolve --config hang.toml --generations 8 --threads 1 --summary reference.json >reference.log
    set +e
    SPRINGBOK_EXE=$FAULT_RUNNER SPRINGBOK_TEST_FAULT=hang-on-rank:1:3 \
      ranks 2 evolve --config hang.toml --generations 8 --out run.h5 >log 2>err
    code=$?
    set -e
    [ "$code" -ne 0 ] && [ "$code" -ne 124 ] || fail "exit code $code (124: it hung)"
    expect_in "every worker is silent past its time limit (ranks 1): the run cannot go on; the run file keeps its last checkpoint" err
    "$SPRINGBOK_EXE" inspect run.h5 >inspect.txt
    expect_in "not complete: go on with springbok evolve --resume run.h5" inspect.txt
    ranks 2 evolve --resume run.h5 --summary resumed.json >resumed.log
    same reference.json resumed.json
    no_rank_left "hang.toml"
    ;;

  bad_input_ends_every_rank)
    printf '[genome]\nkind = "gait"\n[run]\npopulaton = 4\n' >bad.toml
    set +e
    ranks 3 evolve --config bad.toml >log 2>err
    code=$?
    set -e
    [ "$code" -eq 2 ] || fail "exit code $code, not 2"
    expect_in "bad.toml:4:1: run.populaton: unknown key" err
    echo "not hdf5" >not.h5
    set +e
    ranks 2 evolve --resume not.h5 >log2 2>err2
    code=$?
    set -e
    [ "$code" -eq 2 ] || fail "exit code $code, not 2"
    expect_in "run file not.h5: is not an HDF5 file" err2
    ;;

  *)
    fail "unknown case $case_name"
    ;;
esac
echo "PASS $case_name"
