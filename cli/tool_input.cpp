#include "cli/tool_input.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "body/genome_space.hpp"
#include "cli/simulate_command.hpp"
#include "io/file_format.hpp"
#include "io/run_file.hpp"
#include "run/champion_scene.hpp"

namespace springbok {

namespace {

// A run file's champion simulated into a trajectory of a folder of its own.
std::string champion_trajectory(const std::string& tool, const std::string& path) {
  const RunRecord record = read_run_file(path);
  const Individual& champion = record.archipelago.champion;
  if (!record.archipelago.has_champion)
    throw ToolInputError(path + ": the run has no champion yet");
  const auto space = make_genome_space(record.config.genome, record.config.body, record.config.physics);
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("springbok_" + tool + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  SimulateOptions simulate;
  simulate.scene_path = (folder / "champion.toml").string();
  simulate.out = (folder / "champion.h5").string();
  simulate.xdmf = false;  // for the viewer and the renderer, which read the .h5 alone
  write_champion_scene(simulate.scene_path, record.config, *space, champion);
  std::cerr << "springbok " << tool << ": " << path << " is an evolution run; showing its champion "
            << id_name(champion.id) << ", re-simulated from its genome (" << simulate.scene_path << ")\n";
  if (run_simulate(simulate) != 0) throw std::runtime_error(path + ": its champion did not simulate");
  return simulate.out;
}

}  // namespace

std::string trajectory_for_tool(const std::string& tool, const std::string& path) {
  const std::string takes = "`springbok " + tool +
                            "` takes a trajectory (`springbok simulate --out`) or a run file (`springbok evolve --out`)";
  const std::optional<std::string> format = hdf5_file_format(path);
  if (!format) throw ToolInputError(path + " is not an HDF5 file: " + takes);
  if (format == kTrajectoryFormat) return path;
  if (format == kRunFormat) return champion_trajectory(tool, path);
  throw ToolInputError(path + " is an HDF5 file but not springbok's (" +
                       (format->empty() ? std::string("no 'format' attribute") : "format '" + *format + "'") +
                       "): " + takes);
}

}  // namespace springbok
