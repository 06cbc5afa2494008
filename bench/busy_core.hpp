// Another process keeping one core busy, for measuring a step beside it: a
// child that pins itself to a core and spins until it is stopped.
#pragma once

#include <sys/types.h>

namespace springbok::bench {

class BusyCore {
 public:
  // Starts the child on `cpu` (sched_setaffinity); nothing when fork fails.
  explicit BusyCore(int cpu);
  ~BusyCore();  // stops it and reaps it

  bool running() const { return child_ > 0; }

  BusyCore(const BusyCore&) = delete;
  BusyCore& operator=(const BusyCore&) = delete;

 private:
  pid_t child_ = -1;
};

}  // namespace springbok::bench
