#include "io/disk_sync.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace springbok {

void sync_to_disk(const std::filesystem::path& path, const std::string& owner) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  const int error = errno;
  if (fd >= 0) ::close(fd);
  if (!synced)
    throw std::runtime_error(owner + ": cannot flush " + path.string() + " to the disk (" + std::strerror(error) +
                             ")");
}

void replace_durably(const std::string& path, const std::function<void(const std::string& temporary)>& write,
                     const std::function<void()>& before_rename) {
  namespace fs = std::filesystem;
  const std::string temporary = path + ".tmp";
  try {
    write(temporary);
    sync_to_disk(temporary, path);
    if (before_rename) before_rename();
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    const std::string reason = error.message();
    fs::remove(temporary, error);
    throw std::runtime_error(path + ": cannot rename " + temporary + " into place (" + reason + ")");
  }
  // the rename is durable once the folder's entries are
  sync_to_disk(fs::absolute(path).parent_path(), path);
}

}  // namespace springbok
