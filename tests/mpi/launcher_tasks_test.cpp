// When evolve refuses to start: a launcher that started N > 1 processes which
// each see an MPI world of one (srun without an MPI plugin), and only then.
#include "mpi/launcher_tasks.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace springbok::mpi {
namespace {

using Variables = std::map<std::string, std::string>;

std::optional<LauncherTasks> tasks_in(const Variables& variables) {
  return launcher_tasks([&](const char* name) -> const char* {
    const auto it = variables.find(name);
    return it == variables.end() ? nullptr : it->second.c_str();
  });
}

TEST(LauncherTasks, APlainProcessHasNoLauncher) { EXPECT_FALSE(tasks_in({}).has_value()); }

TEST(LauncherTasks, ABatchScriptIsOneProcessWhateverItsAllocation) {
  // what sbatch's script (and `springbok evolve` run from it without srun) sees: no step
  const Variables batch{{"SLURM_JOB_ID", "7"}, {"SLURM_NTASKS", "2"}, {"SLURM_PROCID", "0"}};
  EXPECT_FALSE(tasks_in(batch).has_value());
  EXPECT_EQ(one_world_refusal(tasks_in(batch), 1), "");
}

TEST(LauncherTasks, ATaskOfAnSrunStepCountsTheStepsTasks) {
  const Variables task{{"SLURM_JOB_ID", "7"}, {"SLURM_NTASKS", "2"}, {"SLURM_STEP_ID", "0"},
                       {"SLURM_STEP_NUM_TASKS", "2"}, {"SLURM_PROCID", "1"}};
  const auto tasks = tasks_in(task);
  ASSERT_TRUE(tasks.has_value());
  EXPECT_EQ(tasks->count, 2);
  EXPECT_EQ(tasks->variable, "SLURM_STEP_NUM_TASKS");
}

TEST(LauncherTasks, AnOlderSlurmWithoutTheStepCountGivesSlurmNtasks) {
  const auto tasks = tasks_in({{"SLURM_STEP_ID", "3"}, {"SLURM_NTASKS", "4"}});
  ASSERT_TRUE(tasks.has_value());
  EXPECT_EQ(tasks->count, 4);
  EXPECT_EQ(tasks->variable, "SLURM_NTASKS");
}

TEST(LauncherTasks, AnMpiLaunchersCountComesBeforeSlurms) {
  // mpirun in an allocation: its ranks inherit the allocation's (or its
  // daemons' step's) Slurm variables, and its own count is the one that holds
  const auto tasks = tasks_in({{"OMPI_COMM_WORLD_SIZE", "3"}, {"SLURM_STEP_ID", "0"}, {"SLURM_STEP_NUM_TASKS", "1"},
                               {"SLURM_NTASKS", "2"}});
  ASSERT_TRUE(tasks.has_value());
  EXPECT_EQ(tasks->count, 3);
  EXPECT_EQ(tasks->variable, "OMPI_COMM_WORLD_SIZE");
  EXPECT_EQ(tasks_in({{"PMI_SIZE", "5"}})->variable, "PMI_SIZE");
}

TEST(LauncherTasks, GarbledCountsSayNothing) {
  EXPECT_FALSE(tasks_in({{"OMPI_COMM_WORLD_SIZE", ""}}).has_value());
  EXPECT_FALSE(tasks_in({{"PMI_SIZE", "two"}}).has_value());
  EXPECT_FALSE(tasks_in({{"SLURM_STEP_ID", "batch"}, {"SLURM_STEP_NUM_TASKS", "2"}}).has_value());
  EXPECT_FALSE(tasks_in({{"SLURM_STEP_ID", "0"}, {"SLURM_STEP_NUM_TASKS", "0"}}).has_value());
}

TEST(OneWorldRefusal, SrunWithoutAnMpiPluginIsRefusedNamingTheFix) {
  const std::string text = one_world_refusal(LauncherTasks{2, "SLURM_STEP_NUM_TASKS"}, 1);
  EXPECT_NE(text.find("srun started 2 tasks (SLURM_STEP_NUM_TASKS=2) but MPI_COMM_WORLD has 1 rank"),
            std::string::npos) << text;
  EXPECT_NE(text.find("--mpi=pmix"), std::string::npos) << text;
}

TEST(OneWorldRefusal, AnotherLaunchersMismatchIsRefused) {
  const std::string text = one_world_refusal(LauncherTasks{4, "OMPI_COMM_WORLD_SIZE"}, 1);
  EXPECT_NE(text.find("the launcher started 4 tasks (OMPI_COMM_WORLD_SIZE=4)"), std::string::npos) << text;
}

TEST(OneWorldRefusal, AWorldAsLargeAsTheLaunchersIsFine) {
  EXPECT_EQ(one_world_refusal(LauncherTasks{2, "SLURM_STEP_NUM_TASKS"}, 2), "");
  EXPECT_EQ(one_world_refusal(LauncherTasks{1, "SLURM_STEP_NUM_TASKS"}, 1), "");
  EXPECT_EQ(one_world_refusal(std::nullopt, 1), "");
}

}  // namespace
}  // namespace springbok::mpi
