#!/usr/bin/env bash
# springbok evolve on a Slurm cluster: one master task and (tasks - 1)
# workers, each worker simulating with --cpus-per-task OpenMP threads. Submit
# the copy that knows where springbok is, from any folder: build/launch/ of a
# build tree, or PREFIX/share/springbok/launch/ of an install.
#   sbatch ~/springbok/build/launch/slurm.sbatch ~/springbok/launch/configs/large.toml run.h5
#   sbatch --nodes=8 --ntasks-per-node=16 --cpus-per-task=4 --time=12:00:00 .../slurm.sbatch C.toml run.h5
# Arguments after the run file go to `springbok evolve` (--generations 500, say).
# A run that outlives its time limit goes on by itself: five minutes before
# the limit Slurm sends this script SIGUSR1 (--signal), which it passes once to
# the tasks; the master finishes the generation in flight, writes its checkpoint
# and exits with 75, and the script requeues the job (scontrol requeue), which
# starts again later from the run file. SPRINGBOK_REQUEUE=no stops there
# instead. After a failure, the same command (or `--resume run.h5`) continues
# from the last checkpoint:
#   sbatch launch/slurm.sbatch --resume run.h5
# Rank 0 (the master) shares its node with workers: it sleeps while it waits,
# so it takes little of its core.
#SBATCH --job-name=springbok
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=springbok-%j.log
#SBATCH --open-mode=append
#SBATCH --requeue
#SBATCH --signal=B:USR1@300
set -euo pipefail

usage="usage: sbatch $0 CONFIG.toml RUN.h5 [evolve options] | --resume RUN.h5 [evolve options]"
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
if [ "$1" = "--resume" ]; then
  run_args=(--resume "$2")
elif [ -e "$2" ]; then
  run_args=(--resume "$2")   # requeued or resubmitted: go on from the checkpoint
else
  run_args=(--config "$1" --out "$2")
fi
shift 2

# where springbok is (sbatch runs a copy of this script from its spool, not
# from beside the others): SPRINGBOK_ROOT, a checkout with build/springbok,
# when set; else the paths written into this copy when it was configured (the
# build tree's build/launch/ or an install's PREFIX/share/springbok/launch/);
# else the checkout it was submitted from; else springbok on PATH and the
# scripts installed beside it. SPRINGBOK_EXE names another binary.
configured_exe='@SPRINGBOK_CONFIGURED_EXE@' configured_launch='@SPRINGBOK_CONFIGURED_LAUNCH@'
if [ -n "${SPRINGBOK_ROOT:-}" ]; then
  exe=$SPRINGBOK_ROOT/build/springbok launch=$SPRINGBOK_ROOT/launch
elif [[ $configured_launch != @* ]]; then
  exe=$configured_exe launch=$configured_launch
elif [ -f "$SLURM_SUBMIT_DIR/launch/slurm_run.sh" ]; then
  exe=$SLURM_SUBMIT_DIR/build/springbok launch=$SLURM_SUBMIT_DIR/launch
elif exe=$(command -v springbok); then
  launch=$(dirname "$exe")/../share/springbok/launch
else
  echo "springbok: cannot find springbok: submit build/launch/$(basename "$0") of a build tree, an installed" \
    "PREFIX/share/springbok/launch/ script, or set SPRINGBOK_ROOT to a checkout" >&2
  exit 1
fi
exe=${SPRINGBOK_EXE:-$exe}

# one OpenMP thread per allocated CPU, threads kept on their task's cores
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PLACES=cores OMP_PROC_BIND=close
# a worker waiting for its next request must not spin on its cores
export OMP_WAIT_POLICY=passive

echo "springbok: job $SLURM_JOB_ID (restart ${SLURM_RESTART_COUNT:-0}), $SLURM_NTASKS tasks on" \
  "$SLURM_JOB_NUM_NODES nodes, $OMP_NUM_THREADS threads each: evolve ${run_args[*]} $*"
source "$launch/slurm_run.sh"
code=0
springbok_srun_and_requeue "$SLURM_JOB_ID" "$exe" "${run_args[@]}" "$@" || code=$?
exit "$code"
