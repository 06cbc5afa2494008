// `springbok audit SCENE`: does a robot's fitness survive a finer dt, another
// integrator, 1% noise on its springs and the other friction normal force?
#pragma once

namespace CLI {
class App;
}

namespace springbok {

// Exit codes: 0 every check holds, 4 some check fails, 2 bad input, 1 an
// error while running (the CSV cannot be written).
void add_audit_command(CLI::App& app, int& exit_code);

}  // namespace springbok
