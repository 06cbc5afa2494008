// `springbok view | render | plot TRAJ.h5 ...`: the trajectory viewer and the
// tools built on it, which live in viewer/ and run as their own programs (Node
// for the browser side, Debian's Python for the plot). Each subcommand checks
// its arguments, then replaces this process with viewer/launch.sh, which checks
// the tool's own dependencies and starts it.
#pragma once

namespace CLI {
class App;
}

namespace springbok {

// Registers the three subcommands; `exit_code` becomes 1 when the launcher
// cannot be started (on success the process is replaced and never returns).
void add_tool_commands(CLI::App& app, int& exit_code);

}  // namespace springbok
