// `springbok study [--quick] [--out DIR] [--only PARTS]`: the accuracy study
// of docs/ACCURACY.md.
#pragma once

namespace CLI {
class App;
}

namespace springbok {

// Exit codes: 0 done, 1 an error while running (a file cannot be written,
// the charts failed), 2 bad input.
void add_study_command(CLI::App& app, int& exit_code);

}  // namespace springbok
