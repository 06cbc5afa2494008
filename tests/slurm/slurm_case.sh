#!/usr/bin/env bash
# One case of the Slurm tests: the project's own scripts submitted with real
# sbatch, stopped with scancel and scontrol, on the one-node cluster of
# tests/slurm/cluster.sh (started by ctest's fixture), each run compared with
# the same run made in one process without Slurm.
#   slurm_case.sh CASE
# Environment (from tests/slurm/CMakeLists.txt): CLUSTER_DIR, SPRINGBOK_BIN
# (the build tree's binary), BUILD_LAUNCH (the build tree's configured
# scripts), INSTALL_PREFIX (an install made by the slurm_install test),
# SOURCE_DIR. Each case works in a scratch folder of its own under /tmp,
# outside the checkout, left there when it fails.
set -euo pipefail

case_name=${1:?usage: slurm_case.sh CASE}
src=$SOURCE_DIR
gait=$src/tests/mpi/tiny_gait.toml
long=$src/tests/slurm/long_gait.toml

fail() {
  echo "FAIL ($case_name): $*" >&2
  echo "scratch folder: $PWD" >&2
  for f in *.log; do [ -f "$f" ] && { echo "--- $f" >&2; tail -n 40 "$f" >&2; }; done
  exit 1
}
expect_in() { grep -Eq -- "$1" "$2" || fail "'$1' not in $2"; }

# nothing of the test's own environment reaches the jobs but SLURM_CONF
unset SPRINGBOK_EXE SPRINGBOK_ROOT SPRINGBOK_LAUNCH_DIR SLURM_MPI_TYPE OMP_NUM_THREADS
[ -s "$CLUSTER_DIR/env.sh" ] ||
  fail "no cluster at $CLUSTER_DIR (the slurm_cluster_start fixture; install with launch/install-deps.sh slurmctld slurmd slurm-client munge)"
# shellcheck source=/dev/null
. "$CLUSTER_DIR/env.sh"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/springbok-slurm-$case_name.XXXXXX")
cd "$scratch"

# inspect --json without what differs between two files of the same run (and
# whether a process is writing them now: one value per file of a split run)
without_file_and_time() {
  /usr/bin/python3 -c 'import json, sys
j = json.load(sys.stdin)
for k in ("file", "files", "written", "written_by", "running"): j.pop(k, None)
print(json.dumps(j, indent=1))'
}
# same_run REFERENCE.h5 RUN.h5...: the run equals the one made in one process
same_run() {
  local reference=$1
  shift
  "$SPRINGBOK_BIN" inspect --json "$reference" | without_file_and_time >reference.inspect.json
  "$SPRINGBOK_BIN" inspect --json "$@" | without_file_and_time >run.inspect.json
  diff -u reference.inspect.json run.inspect.json >inspect.diff || fail "the run differs from the one made in one process (inspect.diff)"
}
reference() {  # reference CONFIG [evolve options]: reference.h5, one process, no Slurm
  "$SPRINGBOK_BIN" evolve --config "$@" --threads 1 --out reference.h5 >reference.log 2>&1 || fail "the reference run failed"
}

field() {  # field JOB NAME: a field of scontrol show job
  scontrol show job -o "$1" | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1
}
# wait_job JOB STATE...: until the job is in one of the states (at most 15 minutes)
wait_job() {
  local job=$1 state=
  shift
  for _ in $(seq 1 4500); do
    state=$(field "$job" JobState)
    for want in "$@"; do [ "$state" = "$want" ] && return 0; done
    case $state in FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE)
      scontrol show job "$job" >&2; fail "job $job ended $state, waiting for $*" ;;
    esac
    sleep 0.2
  done
  fail "job $job is still $state after 15 minutes, waiting for $*"
}
# wait_log FILE PATTERN: until the job's log holds it (at most 5 minutes)
wait_log() {
  for _ in $(seq 1 3000); do grep -Eq -- "$2" "$1" 2>/dev/null && return 0; sleep 0.1; done
  fail "'$2' never came in $1"
}
completed() {  # completed JOB RESTARTS: ended COMPLETED, exit 0, after that many starts - 1
  wait_job "$1" COMPLETED
  [ "$(field "$1" ExitCode)" = 0:0 ] || fail "job $1 ended with ExitCode $(field "$1" ExitCode)"
  [ "$(field "$1" Restarts)" = "$2" ] || fail "job $1 restarted $(field "$1" Restarts) times, not $2"
}

# a 2-task job on the 2-CPU node: one master, one worker
two_tasks=(--nodes=1 --ntasks=2 --ntasks-per-node=2 --cpus-per-task=1 --time=10)

case $case_name in
  build_tree | installed)
    # (a) sbatch of the configured scripts from a folder outside the checkout,
    # nothing added to the environment: they find springbok themselves and
    # start the tasks as one MPI world
    if [ "$case_name" = build_tree ]; then scripts=$BUILD_LAUNCH; else scripts=$INSTALL_PREFIX/share/springbok/launch; fi
    [ -f "$scripts/slurm.sbatch" ] || fail "no $scripts/slurm.sbatch"
    reference "$gait" --generations 6
    job=$(sbatch --parsable "${two_tasks[@]}" "$scripts/slurm.sbatch" "$gait" run.h5 --generations 6)
    completed "$job" 0
    log=springbok-$job.log
    expect_in "srun --mpi=pmix --cpus-per-task=1" "$log"
    expect_in "seed 11, 1 worker," "$log"
    same_run reference.h5 run.h5
    if [ "$case_name" = installed ]; then
      # the installed binary ran, and its files are the install's
      expect_in "^exe=$INSTALL_PREFIX/bin/springbok" <(sed -n 's/^configured_exe=.\([^'"'"']*\).*/exe=\1/p' "$scripts/slurm.sbatch")
      "$INSTALL_PREFIX/bin/springbok" --version | grep -qx "installed at $INSTALL_PREFIX" || fail "--version: $("$INSTALL_PREFIX/bin/springbok" --version)"
    fi
    ;;

  cpus)
    # --cpus-per-task reaches the tasks: a 2-CPU task may run on both CPUs,
    # with as many OpenMP threads (a stand-in binary records what it got)
    cat >record.sh <<EOF
#!/bin/bash
{ grep Cpus_allowed_list /proc/self/status; echo "OMP_NUM_THREADS=\$OMP_NUM_THREADS"; } >"$scratch/task.\$SLURM_PROCID"
exec "$SPRINGBOK_BIN" "\$@"
EOF
    chmod +x record.sh
    reference "$gait"
    job=$(SPRINGBOK_EXE=$scratch/record.sh sbatch --parsable --nodes=1 --ntasks=1 --ntasks-per-node=1 --cpus-per-task=2 --time=10 \
      "$BUILD_LAUNCH/slurm.sbatch" "$gait" run.h5)
    completed "$job" 0
    cat task.0
    grep -Eq "^Cpus_allowed_list:[[:space:]]+0-1$" task.0 || fail "the task may run on $(cat task.0), not CPUs 0-1"
    grep -qx "OMP_NUM_THREADS=2" task.0 || fail "the task has $(grep OMP task.0)"
    same_run reference.h5 run.h5
    ;;

  refusal)
    # srun with no MPI plugin starts two one-rank worlds: evolve refuses, naming
    # the fix; run from the batch script itself (SLURM_NTASKS=2, no step) it is
    # one process and runs
    cat >job.sh <<EOF
#!/bin/bash
srun --mpi=none "$SPRINGBOK_BIN" evolve --config "$gait" --threads 1 --out none.h5 && echo "srun --mpi=none ran"
echo "srun exit \$?"
"$SPRINGBOK_BIN" evolve --config "$gait" --threads 1 --out alone.h5 && echo "alone ran"
EOF
    reference "$gait"
    job=$(sbatch --parsable "${two_tasks[@]}" --output=job.log job.sh)
    completed "$job" 0
    expect_in "srun started 2 tasks \(SLURM_STEP_NUM_TASKS=2\) but MPI_COMM_WORLD has 1 rank" job.log
    expect_in "start it with srun --mpi=pmix" job.log
    ! grep -q "srun --mpi=none ran" job.log || fail "evolve ran in two one-rank worlds"
    [ ! -e none.h5 ] || fail "a refused run wrote its run file"
    expect_in "alone ran" job.log
    same_run reference.h5 alone.h5
    ;;

  usr1_batch)
    # (b) scancel --signal=USR1 --batch mid-run: the script passes it on, the
    # master stops at a checkpoint (75), the script requeues, the job resumes
    reference "$long"
    job=$(sbatch --parsable "${two_tasks[@]}" "$BUILD_LAUNCH/slurm.sbatch" "$long" run.h5)
    log=springbok-$job.log
    wait_log "$log" "^gen 5/"
    scancel --signal=USR1 --batch "$job"
    wait_log "$log" "requeueing job $job"
    expect_in "stopped by SIGUSR1 after generation" "$log"
    expect_in "exit code 75 is a planned stop" "$log"
    completed "$job" 1
    expect_in "resuming run.h5 after generation" "$log"
    same_run reference.h5 run.h5
    ;;

  time_limit)
    # (c) the real warning before a time limit: --time=1 --signal=B:USR1@55.
    # slurmctld looks at time limits every 30 s, so the warning comes 5 to 35 s
    # into the start; the run (about a minute in one process) stops there at a
    # checkpoint and the script requeues it. While it waits in the queue its
    # limit is raised (scontrol update), so that the next start goes on to the
    # end instead of being warned again after as little as 5 s
    reference "$long" --generations 480
    job=$(sbatch --parsable --nodes=1 --ntasks=1 --ntasks-per-node=1 --cpus-per-task=1 --time=1 --signal=B:USR1@55 \
      "$BUILD_LAUNCH/slurm.sbatch" "$long" run.h5 --generations 480)
    log=springbok-$job.log
    wait_log "$log" "requeueing job $job"
    expect_in "stopped by SIGUSR1 after generation" "$log"
    scontrol update JobId="$job" TimeLimit=10
    completed "$job" 1
    ! grep -q "DUE TO TIME LIMIT" "$log" || fail "a start reached its time limit"
    expect_in "resuming run.h5 after generation" "$log"
    same_run reference.h5 run.h5
    ;;

  requeue)
    # (d) preemption as a site does it: scontrol requeue from outside. Slurm
    # sends SIGTERM to every task and the script; the master checkpoints,
    # Slurm requeues, the job resumes
    reference "$long"
    job=$(sbatch --parsable "${two_tasks[@]}" "$BUILD_LAUNCH/slurm.sbatch" "$long" run.h5)
    log=springbok-$job.log
    wait_log "$log" "^gen 5/"
    scontrol requeue "$job"
    wait_log "$log" "stopped by SIGTERM after generation"
    completed "$job" 1
    expect_in "SIGTERM from Slurm" "$log"
    ! grep -q "requeueing job" "$log" || fail "the script requeued a job Slurm requeued"
    ! grep -q "User defined signal\|task 0: Killed" "$log" || fail "the master died by a signal"
    expect_in "resuming run.h5 after generation" "$log"
    same_run reference.h5 run.h5
    ;;

  cancel_resume)
    # (d) a plain scancel, then the same run submitted again with --resume
    reference "$long"
    job=$(sbatch --parsable "${two_tasks[@]}" "$BUILD_LAUNCH/slurm.sbatch" "$long" run.h5)
    log=springbok-$job.log
    wait_log "$log" "^gen 5/"
    scancel "$job"
    wait_log "$log" "stopped by SIGTERM after generation"
    wait_job "$job" CANCELLED COMPLETED
    job2=$(sbatch --parsable "${two_tasks[@]}" "$BUILD_LAUNCH/slurm.sbatch" --resume run.h5)
    completed "$job2" 0
    expect_in "resuming run.h5 after generation" "springbok-$job2.log"
    same_run reference.h5 run.h5
    ;;

  array)
    # (e) slurm_array.sbatch --array=0-1, one task per group in one process:
    # task 1 held, task 0 waits for its migrants (and says so), is signalled
    # while waiting, stops at a checkpoint and requeues; task 1 released; the
    # run ends as one job makes it
    "$SPRINGBOK_BIN" evolve --config "$gait" --generations 8 --threads 1 --out reference.h5 >reference.log 2>&1
    job=$(sbatch --parsable --hold --array=0-1 --nodes=1 --ntasks=1 --ntasks-per-node=1 --cpus-per-task=1 --time=10 \
      "$BUILD_LAUNCH/slurm_array.sbatch" "$gait" split --generations 8)
    scontrol release "${job}_0"
    log0=springbok-${job}_0.log log1=springbok-${job}_1.log
    wait_log "$log0" "waiting for another job's migrants: split.migrants/i1.g2.to0.migrants.h5"
    [ "$(field "${job}_1" JobState)" = PENDING ] || fail "task 1 is not held"
    scancel --signal=USR1 --batch "${job}_0"
    wait_log "$log0" "requeueing job ${job}_0"
    expect_in "stopped by SIGUSR1 after generation" "$log0"
    scontrol release "${job}_1"
    completed "${job}_1" 0
    completed "${job}_0" 1
    same_run reference.h5 split.g0.h5 split.g1.h5
    ;;

  mpirun)
    # (f) mpirun inside an sbatch allocation (Open MPI finds the allocation
    # itself); evolve's refusal does not take its ranks for one-rank worlds
    cat >job.sh <<EOF
#!/bin/bash
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
mpirun -n 2 --oversubscribe --bind-to none "$SPRINGBOK_BIN" evolve --config "$gait" --threads 1 --out run.h5
EOF
    reference "$gait"
    job=$(sbatch --parsable "${two_tasks[@]}" --output=job.log job.sh)
    completed "$job" 0
    expect_in "seed 11, 1 worker," job.log
    same_run reference.h5 run.h5
    ;;

  *) fail "no case $case_name" ;;
esac
echo "PASS ($case_name), scratch folder $scratch"
rm -rf "$scratch"
