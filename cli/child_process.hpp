// Running another program to its end, for the commands that hand work to a
// script (study's and report's charts, report's video).
#pragma once

#include <string>
#include <vector>

namespace springbok {

// Runs words[0] (a path, not looked up on PATH) with `words` as its argv and
// waits for it; its exit status, or -1 when it could not start or was killed
// (named on stderr with `who`).
int run_child(const std::vector<std::string>& words, const std::string& who);

}  // namespace springbok
