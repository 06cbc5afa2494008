#include "mpi/launcher_tasks.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>

namespace springbok::mpi {

namespace {

// a whole number, else nothing (an empty or garbled variable says nothing)
std::optional<int> number_in(const char* text) {
  if (!text || !*text) return std::nullopt;
  int value = 0;
  const char* end = text + std::strlen(text);
  const auto [last, error] = std::from_chars(text, end, value);
  if (error != std::errc{} || last != end || value < 0) return std::nullopt;
  return value;
}

std::optional<int> count_in(const char* text) {
  const auto n = number_in(text);
  return n && *n > 0 ? n : std::nullopt;
}

}  // namespace

std::optional<LauncherTasks> launcher_tasks(const Environment& getenv) {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const auto n = count_in(getenv(variable))) return LauncherTasks{*n, variable};
  // a task of an srun step; SLURM_NTASKS is the step's count there too (older Slurm)
  if (number_in(getenv("SLURM_STEP_ID")))
    for (const char* variable : {"SLURM_STEP_NUM_TASKS", "SLURM_NTASKS"})
      if (const auto n = count_in(getenv(variable))) return LauncherTasks{*n, variable};
  return std::nullopt;
}

std::optional<LauncherTasks> launcher_tasks() {
  return launcher_tasks([](const char* name) { return static_cast<const char*>(std::getenv(name)); });
}

std::string one_world_refusal(const std::optional<LauncherTasks>& tasks, int world_size) {
  if (!tasks || tasks->count <= world_size) return {};
  const std::string n = std::to_string(tasks->count), env = tasks->variable + "=" + n;
  std::string text = (tasks->variable.rfind("SLURM_", 0) == 0 ? "srun started " : "the launcher started ") + n +
                     " tasks (" + env + ") but MPI_COMM_WORLD has " + std::to_string(world_size) +
                     (world_size == 1 ? " rank" : " ranks") +
                     ": each would run the whole GA on its own. ";
  if (tasks->variable.rfind("SLURM_", 0) == 0)
    text += "srun named no MPI plugin (Slurm's default is MpiDefault=none): start it with srun --mpi=pmix "
            "(or export SLURM_MPI_TYPE=pmix; launch/slurm.sbatch chooses it by itself)";
  else
    text += "this MPI library is not the one the launcher belongs to: run springbok with the mpirun of the Open MPI "
            "it was built with";
  return text;
}

}  // namespace springbok::mpi
