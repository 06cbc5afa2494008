// How many threads a large model steps on, chosen as the run goes: one, or
// all it may use, whichever is stepping faster now. Two threads meet at a
// barrier twice a step; when another process holds one of the cores, the
// thread that shares it is descheduled for whole time slices and its partner
// waits, so a step that takes 80 us on free cores can take milliseconds. The
// choice times every step, tries the other count now and then for a few steps,
// and keeps whichever was faster; each trial that loses makes the next one
// come later, so a loaded machine costs a few percent and a freed one is
// noticed within a second or so. A run starts from the count the previous run
// ended on, so that a process running many large models does not learn the
// machine anew each time. Results do not depend on it: every thread count
// gives the same bits.
#pragma once

#include <cstdint>

namespace springbok {

class ThreadChoice {
 public:
  // Chooses between 1 and `most` threads (most <= 1: always 1), starting from
  // the count the process's last choice ended on (all, at first).
  explicit ThreadChoice(int most);
  ~ThreadChoice();  // remembers its count for the next choice

  // Threads for the next step.
  int threads() const { return current_; }

  // The wall time the step just made took [s].
  void stepped(double seconds);

 private:
  void start_trial();
  void end_trial();

  int most_;
  int chosen_;          // the count that won the last comparison
  int current_;         // chosen_, or the other count during a trial
  bool trial_ = false;
  int trial_steps_ = 0;
  double trial_s_ = 0.0;
  double chosen_step_s_ = 0.0;  // the chosen count's mean step time, recently
  int untimed_ = 2;             // the run's first steps start the threads: not timed
  std::uint64_t steps_until_trial_;
  std::uint64_t interval_;      // steps between trials
};

}  // namespace springbok
