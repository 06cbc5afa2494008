// What the readers of run files throw: the message names the file and what
// is wrong with it.
#pragma once

#include <stdexcept>

namespace springbok {

// A file that is not a springbok run file (or run history), of another format
// version, cut short, or whose checkpoint does not decode.
class RunFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A whole file of another kind or another format version (a newer build's,
// say): no damage, so nothing to recover from the previous checkpoint, and
// the file is left as it is.
class ForeignRunFileError : public RunFileError {
 public:
  using RunFileError::RunFileError;
};

}  // namespace springbok
