#!/usr/bin/env bash
# springbok evolve on a Slurm cluster: one master task and (tasks - 1)
# workers, each worker simulating with --cpus-per-task OpenMP threads.
#   sbatch launch/slurm.sbatch launch/configs/large.toml run.h5
#   sbatch --nodes=8 --ntasks-per-node=16 --cpus-per-task=4 --time=12:00:00 launch/slurm.sbatch C.toml run.h5
# Resuming after a time limit or a failure: the same command with the run file
# that already exists continues it from its last checkpoint:
#   sbatch launch/slurm.sbatch --resume run.h5
# Rank 0 (the master) shares its node with workers: it sleeps while it waits,
# so it takes little of its core.
#SBATCH --job-name=springbok
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=springbok-%j.log
set -euo pipefail

if [ "${1:-}" = "--resume" ]; then
  [ $# -eq 2 ] || { echo "usage: sbatch $0 --resume RUN.h5" >&2; exit 2; }
  run_args=(--resume "$2")
else
  [ $# -eq 2 ] || { echo "usage: sbatch $0 CONFIG.toml RUN.h5 | --resume RUN.h5" >&2; exit 2; }
  if [ -e "$2" ]; then
    run_args=(--resume "$2")   # requeued or resubmitted: go on from the checkpoint
  else
    run_args=(--config "$1" --out "$2")
  fi
fi

# sbatch runs a copy of this script: find the tree from where it was submitted
root=${SPRINGBOK_ROOT:-$SLURM_SUBMIT_DIR}
exe=${SPRINGBOK_EXE:-$root/build/springbok}

# one OpenMP thread per allocated CPU, threads kept on their task's cores
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PLACES=cores OMP_PROC_BIND=close
# a worker waiting for its next request must not spin on its cores
export OMP_WAIT_POLICY=passive

echo "springbok: $SLURM_NTASKS tasks on $SLURM_JOB_NUM_NODES nodes, $OMP_NUM_THREADS threads each"
# srun starts the tasks with the cluster's PMI; --cpu-bind=cores keeps each
# task on its own cores (mpirun users: --map-by node:PE=$OMP_NUM_THREADS)
srun --cpu-bind=cores "$exe" evolve "${run_args[@]}" --checkpoint-every 1
