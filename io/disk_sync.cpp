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

}  // namespace springbok
