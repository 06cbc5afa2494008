# Sourced by launch/slurm.sbatch and launch/slurm_array.sbatch:
#   springbok_srun_and_requeue JOB EXE EVOLVE-ARGUMENTS...
# runs `srun EXE evolve ...` on the job's tasks, passes a SIGUSR1 that reaches
# this script (the time-limit warning, scancel --signal=USR1 --batch) on to
# them, and when the run stopped at a checkpoint (exit 75) for that reason
# requeues JOB to go on from it, unless SPRINGBOK_REQUEUE=no. Returns the
# run's exit status (0 once requeued).

# The MPI plugin srun starts the tasks with: SLURM_MPI_TYPE when set (srun
# reads it itself), else what this Slurm has (srun --mpi=list): pmix, which
# Debian's Open MPI (and springbok's) talks; pmi2 only when there is no pmix
# (an Open MPI without Slurm's PMI-2 fails in MPI_Init). With none, srun
# starts one-rank MPI worlds, which `springbok evolve` refuses.
springbok_mpi_type() {
  if [ -n "${SLURM_MPI_TYPE:-}" ]; then
    echo "$SLURM_MPI_TYPE"
    return
  fi
  local list
  list=$(srun --mpi=list 2>&1 || true)
  if grep -Eq '(^|[[:space:]:])pmix' <<<"$list"; then
    echo pmix
  elif grep -Eq '(^|[[:space:]:])pmi2' <<<"$list"; then
    echo "springbok: warning: this Slurm has no pmix MPI plugin, starting with --mpi=pmi2 (Open MPI needs pmix)" >&2
    echo pmi2
  else
    echo "springbok: warning: this Slurm has no pmix or pmi2 MPI plugin (srun --mpi=list); more than one task will be refused" >&2
    echo none
  fi
}

springbok_srun_and_requeue() {
  local job=$1 exe=$2
  shift 2
  local mpi cpus=${SLURM_CPUS_PER_TASK:-1}
  mpi=$(springbok_mpi_type)
  # Slurm signals every task itself when it ends or requeues the job
  # (scancel, scontrol requeue, preemption, the hard time limit: SIGTERM, then
  # SIGKILL KillWait later): that SIGTERM reaches this script too, and is not
  # passed on again. A SIGUSR1 is for this script alone (--signal=B:USR1@300,
  # scancel --signal=USR1 --batch) and is passed on once.
  srun_pid= stopped_by=
  trap 'if [ -z "$stopped_by" ]; then stopped_by=USR1; [ -n "$srun_pid" ] && kill -USR1 "$srun_pid" 2>/dev/null; fi; true' USR1
  trap 'stopped_by=${stopped_by:-TERM}' TERM
  # --cpus-per-task is not inherited by srun from the allocation (Slurm 22.05
  # and later): given again, so each task gets its CPUs for OMP_NUM_THREADS;
  # --cpu-bind=cores keeps each task on its own cores (mpirun users:
  # --map-by node:PE=$OMP_NUM_THREADS, and SIGUSR1 to mpirun to stop a run)
  echo "springbok: srun --mpi=$mpi --cpus-per-task=$cpus, OMP_NUM_THREADS=${OMP_NUM_THREADS:-unset}"
  srun --mpi="$mpi" --cpus-per-task="$cpus" --cpu-bind=cores "$exe" evolve "$@" --checkpoint-every 1 &
  srun_pid=$!
  # a trapped signal ends `wait` early: wait again until srun itself has ended
  local code=0
  while :; do
    wait "$srun_pid" && code=0 || code=$?
    kill -0 "$srun_pid" 2>/dev/null || break
  done
  if [ "$stopped_by" = TERM ]; then
    # Slurm is ending or requeueing the job itself; the master checkpoints
    # the generation in flight if it ends within KillWait
    echo "springbok: SIGTERM from Slurm (scancel, requeue, preemption or time limit): the master stops at" \
      "a checkpoint; Slurm requeues or ends the job"
    return "$code"
  fi
  if [ "$code" -eq 75 ]; then
    echo "springbok: exit code 75 is a planned stop at a checkpoint (srun's 'Exited with exit code 75' line is expected)"
    if [ "${SPRINGBOK_REQUEUE:-yes}" != no ]; then
      echo "springbok: stopped at a checkpoint; requeueing job $job to go on from it"
      scontrol requeue "$job"
      return 0
    fi
  fi
  return "$code"
}
