#include "run/stop_signal.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace springbok {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGUSR1};
constexpr int kCount = sizeof kSignals / sizeof kSignals[0];

std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t stop_signal = 0;
const char* stop_notice = nullptr;
struct sigaction previous[kCount]{};
bool installed[kCount]{};

extern "C" void on_stop_signal(int signal) {
  if (stop_requested.load(std::memory_order_relaxed)) {
    // a repeated SIGTERM or SIGUSR1 is the same request again: a batch system
    // signals every process of a job, and a launcher passes on what it gets
    // as well (srun, scancel --batch), so one stop may arrive twice. Its hard
    // end is SIGKILL (Slurm's KillWait after SIGTERM).
    if (signal != SIGINT) return;
    // a second Ctrl-C: end as the signal's default would (sigaction and raise are async-signal-safe)
    struct sigaction fallback{};
    fallback.sa_handler = SIG_DFL;
    sigemptyset(&fallback.sa_mask);
    sigaction(signal, &fallback, nullptr);
    raise(signal);
    return;
  }
  stop_signal = signal;
  stop_requested.store(true, std::memory_order_relaxed);  // lock-free: safe in a handler
  if (stop_notice) {
    // write() is async-signal-safe, stdio is not
    for (const char* part : {signal_name(signal), ": ", stop_notice, "\n"})
      if (::write(STDERR_FILENO, part, std::strlen(part)) < 0) return;
  }
}

}  // namespace

StopOnSignal::StopOnSignal(const char* notice) {
  static_assert(std::atomic<bool>::is_always_lock_free);
  stop_requested.store(false);
  stop_signal = 0;
  stop_notice = notice;
  struct sigaction action{};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  for (int i = 0; i < kCount; ++i) {
    sigaction(kSignals[i], nullptr, &previous[i]);
    installed[i] = !(kSignals[i] == SIGINT && previous[i].sa_handler == SIG_IGN);
    if (installed[i]) sigaction(kSignals[i], &action, nullptr);
  }
}

StopOnSignal::~StopOnSignal() {
  for (int i = 0; i < kCount; ++i)
    if (installed[i]) sigaction(kSignals[i], &previous[i], nullptr);
}

const std::atomic<bool>& StopOnSignal::requested() const { return stop_requested; }

int StopOnSignal::signal() const { return stop_signal; }

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGUSR1: return "SIGUSR1";
    default: return "another signal";
  }
}

void ignore_stop_signals() {
  for (const int s : kSignals) std::signal(s, SIG_IGN);
}

}  // namespace springbok
