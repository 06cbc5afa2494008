// Which process writes a run. A run holds an advisory lock on its history
// (the file it appends to in place for its whole life; the run file itself is
// replaced whole at every checkpoint) from before its first write until it
// ends, so a second `evolve` on the same files, --resume or --force, is
// refused before it writes a byte instead of interleaving with the first.
// Open file description locks (F_OFD_SETLK): unlike POSIX record locks they are
// not dropped when the process closes another descriptor of the file (as HDF5
// does after every append), and they do not meet the flock() locks HDF5 takes
// on the files it opens.
#pragma once

#include <string>

namespace springbok {

class RunLock {
 public:
  // Locks `path`, creating it empty when missing. Throws RunFileError naming
  // the file when another process (or another RunLock) holds it.
  static RunLock take(const std::string& path);

  RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunLock& operator=(RunLock&& other) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();

 private:
  explicit RunLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// True when `path` is a run's that another process writes (its RunLock is
// held) or that HDF5 has open in another process (a reader, or a write in
// progress: HDF5 flock()s what it opens). False for a missing file.
bool file_in_use(const std::string& path);

}  // namespace springbok
