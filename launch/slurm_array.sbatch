#!/usr/bin/env bash
# One run split over the jobs of a Slurm job array: array task G evolves
# group G of the islands with its own master and workers (as
# launch/slurm.sbatch runs a whole run), the groups' migrants going through a
# folder every node sees. Submit with as many array tasks as groups:
#   sbatch --array=0-3 launch/slurm_array.sbatch launch/configs/large.toml runs/big
# writes runs/big.g0.h5 ... runs/big.g3.h5, migrants in runs/big.migrants/.
# Arguments after the prefix go to `springbok evolve` of every task
# (--generations 500, --async-migration). Each task requeues itself at its
# time limit like launch/slurm.sbatch and resumes from its own run file; the
# others wait for its migrants meanwhile (deterministic migration), so the run
# ends as one job would have made it. `springbok inspect runs/big.g*.h5`
# reads the tasks' files as one run. Slurm starts the tasks one by one, not
# together: a task whose partner is still queued (or requeued) waits for its
# migrants with its allocation idle, logging the file it waits for, until its
# time-limit warning (--async-migration never waits; docs/SCALING.md, "A run
# over several jobs"). Submit build/launch/slurm_array.sbatch of a build tree
# or PREFIX/share/springbok/launch/slurm_array.sbatch of an install.
#SBATCH --job-name=springbok-split
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=16
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=springbok-%A_%a.log
#SBATCH --open-mode=append
#SBATCH --requeue
#SBATCH --signal=B:USR1@300
set -euo pipefail

usage="usage: sbatch --array=0-(J-1) $0 CONFIG.toml PREFIX [evolve options]"
[ $# -ge 2 ] && [ -n "${SLURM_ARRAY_TASK_ID:-}" ] || { echo "$usage" >&2; exit 2; }
config=$1 prefix=$2
shift 2
group=$SLURM_ARRAY_TASK_ID
groups=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=0-3 ...}
run=$prefix.g$group.h5
# requeued or resubmitted: go on from the checkpoint, the group kept in the run file
if [ -e "$run" ]; then
  run_args=(--resume "$run")
else
  run_args=(--config "$config" --out "$run" --group "$group/$groups" --migrants "$prefix.migrants")
fi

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
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PLACES=cores OMP_PROC_BIND=close
export OMP_WAIT_POLICY=passive

echo "springbok: array job ${SLURM_ARRAY_JOB_ID}_$group (restart ${SLURM_RESTART_COUNT:-0}), group $group of" \
  "$groups, $SLURM_NTASKS tasks: evolve ${run_args[*]} $*"
source "$launch/slurm_run.sh"
code=0
springbok_srun_and_requeue "${SLURM_ARRAY_JOB_ID}_$group" "$exe" "${run_args[@]}" "$@" || code=$?
exit "$code"
