// Which process writes a run. A run holds an advisory lock on its history
// (the file it appends to in place for its whole life; the run file itself is
// replaced whole at every checkpoint) from before its first write until it
// ends, so a second `evolve` on the same files, --resume or --force, is
// refused before it writes a byte instead of interleaving with the first.
// Open file description locks (F_OFD_SETLK): unlike POSIX record locks they are
// not dropped when the process closes another descriptor of the file (as HDF5
// does after every append), and they do not meet the flock() locks HDF5 takes
// on the files it opens. Such a lock names no process, so its holder writes
// who it is beside it (PATH.writer: pid, host, since when), for readers such
// as `springbok inspect` to tell a run still going from one that stopped.
#pragma once

#include <string>

namespace springbok {

class RunLock {
 public:
  // Locks `path`, creating it empty when missing, and records this process
  // as its holder in lock_record_of(path). Throws RunFileError naming the
  // file when another process (or another RunLock) holds it.
  static RunLock take(const std::string& path);

  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&& other) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();   // releases the lock and removes its record

 private:
  RunLock(int fd, std::string record) : fd_(fd), record_(std::move(record)) {}
  void release();
  int fd_ = -1;
  std::string record_;   // the holder's record, "" when none was written
};

// True when `path` is a run's that another process writes (its RunLock is
// held) or that HDF5 has open in another process (a reader, or a write in
// progress: HDF5 flock()s what it opens). False for a missing file.
bool file_in_use(const std::string& path);

// PATH.writer: where the holder of `path`'s lock says who it is.
std::string lock_record_of(const std::string& path);

// Who writes the run whose lock is on `path`, as far as this host can tell.
struct RunWriter {
  enum class State {
    none,        // no live holder: never locked, ended, or a stale record (its process is gone)
    alive,       // held by a live process of this host (checked)
    elsewhere,   // recorded by a process of another host: not checkable from here
  };
  State state = State::none;
  long pid = 0;        // 0 when the lock is held but its holder left no record
  std::string host;    // as the holder's record gives them (text from a file)
  std::string since;   // UTC, ISO 8601
};
RunWriter run_writer(const std::string& path);

}  // namespace springbok
