#include "bench/busy_core.hpp"

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace springbok::bench {

BusyCore::BusyCore(int cpu) {
  child_ = fork();
  if (child_ == 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    sched_setaffinity(0, sizeof set, &set);
    for (;;) asm volatile("" ::: "memory");  // spin, forever
  }
  // let the scheduler settle the child on its core
  if (child_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(200));
}

BusyCore::~BusyCore() {
  if (child_ <= 0) return;
  kill(child_, SIGKILL);
  waitpid(child_, nullptr, 0);
}

}  // namespace springbok::bench
