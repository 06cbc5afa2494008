// `springbok inspect RUN.h5... [--json]`: what a run file holds, without
// Python: its config, how far the run went and whether it is complete, still
// being written (by which process, on which host: io/run_lock.hpp) or to be
// resumed, its
// evaluations, the best fitness of each island at each generation, the
// champion, and when and by which build the checkpoint was written. --json
// prints evolve --summary's document for the run so far with these added, so a
// stopped and resumed run can be compared with one that never stopped. Text
// from the file is printed escaped (io/file_text.hpp).
#pragma once

namespace CLI {
class App;
}

namespace springbok {

// Registers the subcommand; `exit_code` becomes 2 for a file that is not a
// readable run file (named with its problem).
void add_inspect_command(CLI::App& app, int& exit_code);

}  // namespace springbok
