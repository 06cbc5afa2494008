#include "io/output_paths.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>

#include "io/file_format.hpp"
#include "io/run_lock.hpp"

namespace springbok {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const OutputPath& o, const std::string& problem) {
  throw OutputPathError(std::string(o.option) + ": " + o.path + ": " + problem);
}

// A file made and removed in `folder`: whether the user may write there
// (root passes every permission check but a read-only mount's).
void check_writable(const OutputPath& o, const fs::path& folder) {
  std::string probe = (folder / ".springbok-write-check-XXXXXX").string();
  const int fd = mkstemp(probe.data());
  if (fd < 0) refuse(o, "cannot write in the folder " + folder.string() + " (" + std::strerror(errno) + ")");
  close(fd);
  unlink(probe.c_str());
}

void check_replacing(const OutputPath& o, bool force) {
  const std::optional<std::string> format = hdf5_file_format(o.path);
  if (!o.format) {
    if (format) refuse(o, "is " + describe_format(*format) + "; it is not replaced by this file (choose another name)");
    return;
  }
  if (!format || *format != o.format)
    refuse(o, "is " + (format ? describe_format(*format) : std::string("a file that is not HDF5")) + ", not " +
                  describe_format(o.format) + "; it is not replaced (choose another name, or remove it)");
  const bool run = *format == kRunFormat || *format == kRunHistoryFormat;
  if (run && !force)
    refuse(o, "holds a run; --resume continues it, --force replaces it");
}

}  // namespace

void check_output_path(const OutputPath& o, bool force) {
  if (o.path.empty()) return;
  const fs::path path(o.path);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code error;
  const fs::file_status folder_status = fs::status(folder, error);
  if (!fs::exists(folder_status)) refuse(o, "the folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder_status)) refuse(o, folder.string() + " is not a folder");
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) refuse(o, "is a folder; give a file name");
  check_writable(o, folder);
  if (!fs::exists(status)) return;
  if (!fs::is_regular_file(status)) refuse(o, "is not a regular file");
  // first: reading the format of a file a run is writing finds it locked
  check_not_in_use(o.option, o.path);
  check_replacing(o, force);
}

void make_output_folder(const char* option, const std::string& folder) {
  const OutputPath o{option, folder};
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) refuse(o, "cannot make the folder (" + error.message() + ")");
  if (!fs::is_directory(folder)) refuse(o, "is not a folder");
  check_writable(o, folder);
}

void check_not_in_use(const char* option, const std::string& path) {
  if (file_in_use(path))
    throw OutputPathError(std::string(option) + ": " + path +
                          " is open in another process (a run writing it, or a program reading it); "
                          "wait for it or close it");
}

}  // namespace springbok
