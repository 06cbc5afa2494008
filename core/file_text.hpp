// A whole text file read in one go, or why it cannot be: what scene files,
// run configs and the Python module's loaders share.
#pragma once

#include <filesystem>
#include <string>

namespace springbok {

struct FileText {
  std::string text;
  int error = 0;   // errno of the failed open (EISDIR for a folder, which opens as an empty file); 0: read
};

FileText read_file_text(const std::filesystem::path& path);

// The reason for `error`, as strerror says it: "No such file or directory".
std::string open_problem(int error);

// What an error about a file that cannot be opened at all carries besides its
// message: the errno of the failed open. Mixed into SceneFileError and
// ConfigFileError, so that a caller (the Python module: OSError) tells them
// from bad contents.
class UnopenedFile {
 public:
  explicit UnopenedFile(int error_number) : error_number_(error_number) {}
  virtual ~UnopenedFile() = default;
  int error_number() const { return error_number_; }

 private:
  int error_number_;
};

}  // namespace springbok
