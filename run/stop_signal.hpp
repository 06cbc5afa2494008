// SIGINT, SIGTERM and SIGUSR1 (Ctrl-C, `kill`, the notice a batch system sends
// before a time limit) as a request to stop: while a StopOnSignal lives, the
// first of them sets a flag that a long command polls, so that it ends cleanly
// (files closed and complete up to then) instead of dying mid-write. A second
// SIGINT is not a request: the process ends by it at once, as it would have
// without the handler (what a user pressing Ctrl-C twice means). A repeated
// SIGTERM or SIGUSR1 is the same request again (a batch system signals every
// process of a job, and srun passes on what it gets too). A SIGINT that
// was ignored when the process started (a background job of a shell) stays
// ignored.
#pragma once

#include <atomic>

namespace springbok {

class StopOnSignal {
 public:
  // Installs the handlers. `notice`, when given, is printed on stderr as soon
  // as the first signal arrives ("SIGTERM: " then the notice), for a command
  // that takes a while to reach the point where it stops.
  explicit StopOnSignal(const char* notice = nullptr);
  ~StopOnSignal();  // restores the previous ones

  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>& requested() const;
  int signal() const;  // the signal that asked, 0 if none
  // The exit status of a command stopped by it: 128 + the signal, as a shell reports a process it killed.
  int exit_code() const { return 128 + signal(); }
};

// "SIGINT", "SIGTERM" or "SIGUSR1"; "another signal" for the rest.
const char* signal_name(int signal);

// Makes SIGINT, SIGTERM and SIGUSR1 do nothing in this process from now on:
// for a worker rank, whose master decides when the job ends (mpirun and srun
// pass a signal on to every rank).
void ignore_stop_signals();

}  // namespace springbok
