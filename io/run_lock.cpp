#include "io/run_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "io/run_file_error.hpp"
#include "io/utc_time.hpp"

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

std::string this_host() {
  char name[HOST_NAME_MAX + 1] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

// Writes this process's record whole (beside it, then renamed over any stale
// one), so that a reader never sees half of it; "" when it cannot, the lock
// itself being what guards the run.
std::string write_record(const std::string& path) {
  const std::string record = lock_record_of(path), staged = record + ".tmp";
  {
    std::ofstream out(staged, std::ios::trunc);
    out << "pid " << getpid() << "\nhost " << this_host() << "\nsince " << utc_now_iso8601() << "\n";
    if (!out.flush()) {
      std::remove(staged.c_str());
      return "";
    }
  }
  if (std::rename(staged.c_str(), record.c_str()) != 0) {
    std::remove(staged.c_str());
    return "";
  }
  return record;
}

// The record's fields; false when it is missing or not one.
bool read_record(const std::string& record, RunWriter& w) {
  std::ifstream in(record);
  if (!in) return false;
  std::string text(4096, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;
    const std::string key = line.substr(0, space), value = line.substr(space + 1);
    if (key == "pid") {
      char* end = nullptr;
      const long pid = std::strtol(value.c_str(), &end, 10);
      if (end != value.c_str() && *end == '\0' && pid > 0) w.pid = pid;
    } else if (key == "host") {
      w.host = value;
    } else if (key == "since") {
      w.since = value;
    }
  }
  return w.pid > 0 && !w.host.empty();
}

}  // namespace

std::string lock_record_of(const std::string& path) { return path + ".writer"; }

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
  return RunLock(fd, write_record(path));
}

RunLock::RunLock(RunLock&& other) noexcept : fd_(other.fd_), record_(std::move(other.record_)) {
  other.fd_ = -1;
  other.record_.clear();
}

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = other.fd_;
    record_ = std::move(other.record_);
    other.fd_ = -1;
    other.record_.clear();
  }
  return *this;
}

void RunLock::release() {
  // the record first: while the lock is held no other process writes one
  if (!record_.empty()) std::remove(record_.c_str());
  record_.clear();
  if (fd_ >= 0) close(fd_);   // closing the description releases its lock
  fd_ = -1;
}

RunLock::~RunLock() { release(); }

bool file_in_use(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;   // missing: nobody has it open
  struct flock lock = whole_file(F_RDLCK);
  const bool run_writes = fcntl(fd, F_OFD_GETLK, &lock) == 0 && lock.l_type != F_UNLCK;
  const bool hdf5_has_it = flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);   // releases the probe's flock, if it took one
  return run_writes || hdf5_has_it;
}

RunWriter run_writer(const std::string& path) {
  // the lock, where the file system keeps locks: only a RunLock takes one
  bool locks_known = false, held = false;
  if (const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
    struct flock lock = whole_file(F_RDLCK);
    locks_known = fcntl(fd, F_OFD_GETLK, &lock) == 0;
    held = locks_known && lock.l_type != F_UNLCK;
    close(fd);
  }
  RunWriter w;
  const bool recorded = read_record(lock_record_of(path), w);
  if (recorded && w.host != this_host()) {
    w.state = RunWriter::State::elsewhere;   // its pid means nothing here
    return w;
  }
  // a recorded process that is gone left its record behind (killed, or its
  // host went down); one alive but not holding the lock is another process
  // that has its pid since
  const bool pid_alive = recorded && (kill(static_cast<pid_t>(w.pid), 0) == 0 || errno == EPERM);
  if (pid_alive && (held || !locks_known)) {
    w.state = RunWriter::State::alive;
  } else if (held) {
    w = RunWriter{RunWriter::State::alive, 0, "", ""};   // a holder that wrote no record
  } else {
    w = RunWriter{};
  }
  return w;
}

}  // namespace springbok
