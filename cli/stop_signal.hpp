// SIGINT and SIGTERM (Ctrl-C, `kill`, a batch system's notice before a time
// limit) as a request to stop: while a StopOnSignal lives, they set a flag that
// a long command polls, so that it ends cleanly (files closed and complete up
// to then) instead of dying mid-write. A SIGINT that was ignored when the
// process started (a background job of a shell) stays ignored.
#pragma once

#include <atomic>

namespace springbok {

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handlers
  ~StopOnSignal();  // restores the previous ones

  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>& requested() const;
  int signal() const;  // the signal that asked, 0 if none
  // The exit status of a command stopped by it: 128 + the signal, as a shell reports a process it killed.
  int exit_code() const { return 128 + signal(); }
};

}  // namespace springbok
