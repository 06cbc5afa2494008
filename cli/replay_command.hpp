// `springbok replay RUN.h5 [--champion | --id ID] [--out TRAJ.h5]`:
// re-simulates one individual of a run from the genome its history recorded
// and checks that the fitness is the recorded one, bit for bit; --out writes
// its trajectory for `view` and `render`.
#pragma once

namespace CLI {
class App;
}

namespace springbok {

// Registers the subcommand; `exit_code` becomes 0 when the fitness matches,
// 1 when it does not (or the trajectory cannot be written), 2 for bad input
// (not a run file, an id the history does not hold).
void add_replay_command(CLI::App& app, int& exit_code);

}  // namespace springbok
