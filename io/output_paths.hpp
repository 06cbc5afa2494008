// Where a command will write, checked before it does any work: a missing or
// read-only folder, a folder given as a file, a file of another kind, a run
// the user did not say to replace, or a run another process has open is
// refused in one line naming the option and the path, instead of after the
// run (or never, with the data gone).
#pragma once

#include <stdexcept>
#include <string>

namespace springbok {

class OutputPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OutputPath {
  const char* option;            // "--out", as the message names it
  std::string path;              // empty: nothing written, nothing checked
  const char* format = nullptr;  // the springbok HDF5 format written there (io/file_format.hpp); null for text
};

// Throws OutputPathError unless `output.path` can be written as asked:
// - its folder exists, is a folder and takes a new file; the path is no folder;
// - an HDF5 output replaces only a file of its own format, a run (or a run's
//   history) only when `force` says so;
// - a text output (null format) replaces no HDF5 file.
void check_output_path(const OutputPath& output, bool force = false);

// A folder a command writes its files into (report, study): made when
// missing; throws OutputPathError when it cannot be made or written in.
void make_output_folder(const char* option, const std::string& folder);

// Throws OutputPathError when another process has `path` open under a lock
// (a run writing it, a program reading it: HDF5 locks what it opens).
void check_not_in_use(const char* option, const std::string& path);

}  // namespace springbok
