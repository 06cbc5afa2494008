// The command line's log through spdlog: progress to stdout, warnings and
// errors to stderr, each line as written (no timestamps, so two logs of the
// same run compare), optionally prefixed, e.g. with a worker's rank.
#pragma once

#include <string>

namespace springbok {

void use_console_log(const std::string& prefix = "");

}  // namespace springbok
