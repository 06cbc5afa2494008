// What `view`, `render` and `plot` show for the file they are given.
#pragma once

#include <stdexcept>
#include <string>

namespace springbok {

// A file these tools cannot show; the message names it and says what they take.
class ToolInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The trajectory that `springbok TOOL` shows for `path`: the file itself when
// it is a springbok trajectory; for a run file of `springbok evolve`, its
// champion re-simulated from its genome into a trajectory in a temporary
// folder (said on stderr). Throws ToolInputError for anything else (not HDF5,
// another format, a run with no champion yet).
std::string trajectory_for_tool(const std::string& tool, const std::string& path);

}  // namespace springbok
