#include "core/file_text.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace springbok {

FileText read_file_text(const std::filesystem::path& path) {
  FileText file;
  std::error_code unknown;
  errno = std::filesystem::is_directory(path, unknown) ? EISDIR : 0;
  std::ifstream in;
  if (errno == 0) in.open(path, std::ios::binary);
  if (!in.is_open()) {
    file.error = errno ? errno : ENOENT;
    return file;
  }
  std::ostringstream text;
  text << in.rdbuf();
  file.text = text.str();
  return file;
}

std::string open_problem(int error) { return std::strerror(error); }

}  // namespace springbok
