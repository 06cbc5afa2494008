// Run files named on a command line, as a shell's `runs/*.h5` names them:
// with their histories (RUN.history.h5) among them.
#pragma once

#include <string>
#include <vector>

namespace springbok {

// `paths` without the run histories whose run files are among them; a
// history given without its run file is bad input: throws
// std::invalid_argument naming the run file to give instead.
std::vector<std::string> run_files_among(const std::vector<std::string>& paths);

}  // namespace springbok
