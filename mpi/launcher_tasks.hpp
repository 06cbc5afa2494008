// How many processes the launcher that started this one says it started, and
// the refusal when MPI sees fewer: `srun` with no MPI plugin (Slurm's default,
// MpiDefault=none) starts N processes that each find a world of one rank, and
// each would run the whole GA on the same run file.
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace springbok::mpi {

struct LauncherTasks {
  int count = 1;         // processes the launcher started
  std::string variable;  // the environment variable that says so, e.g. "SLURM_STEP_NUM_TASKS"
};

using Environment = std::function<const char*(const char*)>;

// From the environment: an MPI launcher's own count first (OMPI_COMM_WORLD_SIZE
// of Open MPI's mpirun, PMI_SIZE of MPICH's and of srun's PMI-2), else Slurm's
// count for the step this process is a task of (SLURM_STEP_NUM_TASKS, set with
// SLURM_STEP_ID by srun). A batch script, and a command it runs without srun,
// has SLURM_NTASKS (the allocation's tasks) but no step: it is one process,
// not one of N, and gets nothing here.
std::optional<LauncherTasks> launcher_tasks(const Environment& getenv);
std::optional<LauncherTasks> launcher_tasks();  // of this process

// Empty when `world_size` ranks agree with the launcher; else why evolve
// refuses to start, naming the fix.
std::string one_world_refusal(const std::optional<LauncherTasks>& tasks, int world_size);

}  // namespace springbok::mpi
