# Sourced by launch/slurm.sbatch and launch/slurm_array.sbatch:
#   springbok_srun_and_requeue JOB EXE EVOLVE-ARGUMENTS...
# runs `srun EXE evolve ...` on the job's tasks, passes SIGUSR1 and SIGTERM
# (what Slurm sends before the time limit) on to them, and when the run
# stopped at a checkpoint (exit 75) requeues JOB to go on from it, unless
# SPRINGBOK_REQUEUE=no. Returns the run's exit status (0 once requeued).
springbok_srun_and_requeue() {
  local job=$1 exe=$2
  shift 2
  # srun starts the tasks with the cluster's PMI and passes signals on to them;
  # --cpu-bind=cores keeps each task on its own cores (mpirun users:
  # --map-by node:PE=$OMP_NUM_THREADS, and SIGUSR1 to mpirun to stop a run)
  srun_pid=
  trap '[ -n "$srun_pid" ] && kill -USR1 "$srun_pid" 2>/dev/null || true' USR1 TERM
  srun --cpu-bind=cores "$exe" evolve "$@" --checkpoint-every 1 &
  srun_pid=$!
  # a trapped signal ends `wait` early: wait again until srun itself has ended
  local code=0
  while :; do
    wait "$srun_pid" && code=0 || code=$?
    kill -0 "$srun_pid" 2>/dev/null || break
  done
  if [ "$code" -eq 75 ] && [ "${SPRINGBOK_REQUEUE:-yes}" != no ]; then
    echo "springbok: stopped at a checkpoint; requeueing job $job to go on from it"
    scontrol requeue "$job"
    return 0
  fi
  return "$code"
}
