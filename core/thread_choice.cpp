#include "core/thread_choice.hpp"

#include <algorithm>
#include <atomic>
#include <limits>

namespace springbok {

namespace {

constexpr int kTrialSteps = 8;                 // steps a trial of the other count is timed over
constexpr std::uint64_t kFirstTrial = 16;      // steps on all threads before the first trial
constexpr std::uint64_t kBaseInterval = 64;    // steps between trials after a switch
constexpr std::uint64_t kMaxInterval = 4096;   // ... at most, after trials that lost
constexpr double kAbandon = 2.0;               // a trial step this many times slower ends the trial
constexpr double kAbandonWake = 4.0;           // ... its first step, which also wakes the threads
constexpr double kWin = 0.95;                  // a trial wins below this fraction of the chosen time

// where the last choice of the process ended: its count (1, or 0 for all) and
// its interval between trials, so that a process running many large models
// keeps backing off instead of trying again every 64 steps of each
std::atomic<int> last_choice{0};
std::atomic<std::uint64_t> last_interval{kBaseInterval};

}  // namespace

ThreadChoice::ThreadChoice(int most)
    : most_(std::max(1, most)),
      chosen_(last_choice.load(std::memory_order_relaxed) == 1 ? 1 : most_),
      current_(chosen_),
      interval_(last_interval.load(std::memory_order_relaxed)) {
  // on all threads, a busy core shows within a few steps; on one, try again
  // after the interval the last choice reached
  steps_until_trial_ = most_ <= 1 ? ~std::uint64_t{0} : chosen_ == 1 ? interval_ : kFirstTrial;
}

ThreadChoice::~ThreadChoice() {
  if (most_ <= 1) return;
  last_choice.store(chosen_ == 1 ? 1 : 0, std::memory_order_relaxed);
  last_interval.store(interval_, std::memory_order_relaxed);
}

void ThreadChoice::stepped(double seconds) {
  if (most_ <= 1) return;
  if (trial_) {
    // the trial's first step wakes the threads that slept: it is not timed,
    // unless a partner's core was so busy that it is already clearly lost
    if (trial_steps_++ == 0) {
      if (seconds > kAbandonWake * chosen_step_s_) end_trial();
      return;
    }
    trial_s_ += seconds;
    if (trial_steps_ > kTrialSteps || seconds > kAbandon * chosen_step_s_) end_trial();
    return;
  }
  if (untimed_ > 0) {
    --untimed_;
    return;
  }
  // the chosen count's recent step time
  chosen_step_s_ = chosen_step_s_ > 0.0 ? chosen_step_s_ + (seconds - chosen_step_s_) / 16.0 : seconds;
  if (--steps_until_trial_ == 0) start_trial();
}

void ThreadChoice::start_trial() {
  trial_ = true;
  trial_steps_ = 0;
  trial_s_ = 0.0;
  current_ = chosen_ == 1 ? most_ : 1;
}

void ThreadChoice::end_trial() {
  trial_ = false;
  // a trial abandoned on its first step lost
  const double trial_step_s =
      trial_steps_ > 1 ? trial_s_ / (trial_steps_ - 1) : std::numeric_limits<double>::infinity();
  if (trial_step_s < kWin * chosen_step_s_) {
    chosen_ = current_;
    chosen_step_s_ = trial_step_s;
    interval_ = kBaseInterval;
  } else {
    interval_ = std::min(2 * interval_, kMaxInterval);
  }
  current_ = chosen_;
  steps_until_trial_ = interval_;
}

}  // namespace springbok
