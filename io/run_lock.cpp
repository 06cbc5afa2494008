#include "io/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "io/run_file_error.hpp"

namespace springbok {

namespace {

struct flock whole_file(short type) {
  struct flock lock {};
  lock.l_type = type;
  lock.l_whence = SEEK_SET;
  lock.l_start = 0;
  lock.l_len = 0;   // to the end, however far the file grows
  return lock;
}

}  // namespace

RunLock RunLock::take(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw RunFileError(path + ": cannot open it to write (" + std::strerror(errno) + ")");
  struct flock lock = whole_file(F_WRLCK);
  if (fcntl(fd, F_OFD_SETLK, &lock) != 0 && (errno == EAGAIN || errno == EACCES)) {
    close(fd);
    throw RunFileError(path + ": another process is writing this run; wait for it to end");
  }
  // any other failure is a file system without locks (some cluster mounts):
  // the run goes on unguarded, as HDF5 does there
  return RunLock(fd);
}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunLock::~RunLock() {
  if (fd_ >= 0) close(fd_);   // closing the description releases its lock
}

bool file_in_use(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;   // missing: nobody has it open
  struct flock lock = whole_file(F_RDLCK);
  const bool run_writes = fcntl(fd, F_OFD_GETLK, &lock) == 0 && lock.l_type != F_UNLCK;
  const bool hdf5_has_it = flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);   // releases the probe's flock, if it took one
  return run_writes || hdf5_has_it;
}

}  // namespace springbok
