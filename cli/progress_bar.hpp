// A one-line progress bar with the time left, for commands that run long
// (`simulate` of a long scene): drawn on stderr at the first update, then at
// most five times a second, and only when stderr is a terminal, so that logs
// and pipes get nothing extra.
#pragma once

#include <chrono>
#include <string>

namespace springbok {

class ProgressBar {
 public:
  // `what` names the work, `total` its size in `unit`s (e.g. 100 simulated s).
  ProgressBar(std::string what, double total, std::string unit);
  ~ProgressBar();  // finish()

  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(double done);
  // Clears the line, so that what is printed next starts on a clean one.
  void finish();

 private:
  std::string what_, unit_;
  double total_;
  bool shown_ = false, enabled_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace springbok
