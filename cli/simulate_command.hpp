// `springbok simulate [SCENE.toml] [--out TRAJ.h5] [--every N] [--no-xdmf] [--json]`
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace springbok {

struct SimulateOptions {
  std::string scene_path;               // empty: the built-in walking cube
  std::string out;                      // HDF5 trajectory, empty for none
  std::uint64_t every = 100;            // keep every N-th step in the trajectory
  bool xdmf = true;                     // write the .xdmf sidecar and its frame views
  bool json = false;
  std::optional<double> dt, duration;   // override the scene's values
  std::string integrator;               // override the scene's integrator
  bool allow_unstable_dt = false;       // run a dt above the integrator's stability limit
  std::string simd;                     // SIMD target; empty: the default
};

// Exit codes: 0 ok, 1 an error while running (e.g. the trajectory cannot be
// written), 2 bad input, 3 the simulation diverged.
int run_simulate(const SimulateOptions& options);

// Registers the subcommand; `exit_code` receives run_simulate's result.
void add_simulate_command(CLI::App& app, SimulateOptions& options, int& exit_code);

}  // namespace springbok
