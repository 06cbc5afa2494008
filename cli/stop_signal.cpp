#include "cli/stop_signal.hpp"

#include <csignal>

namespace springbok {

namespace {

std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t stop_signal = 0;
struct sigaction previous_int{}, previous_term{};
bool int_installed = false;

extern "C" void on_stop_signal(int signal) {
  stop_signal = signal;
  stop_requested.store(true, std::memory_order_relaxed);  // lock-free: safe in a handler
}

}  // namespace

StopOnSignal::StopOnSignal() {
  static_assert(std::atomic<bool>::is_always_lock_free);
  stop_requested.store(false);
  stop_signal = 0;
  struct sigaction action{};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, &previous_term);
  sigaction(SIGINT, nullptr, &previous_int);
  int_installed = previous_int.sa_handler != SIG_IGN;
  if (int_installed) sigaction(SIGINT, &action, nullptr);
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGTERM, &previous_term, nullptr);
  if (int_installed) sigaction(SIGINT, &previous_int, nullptr);
}

const std::atomic<bool>& StopOnSignal::requested() const { return stop_requested; }

int StopOnSignal::signal() const { return stop_signal; }

}  // namespace springbok
