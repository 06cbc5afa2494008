// The extension L - L0 of a two-mass model's spring, recorded at every frame:
// what the oscillator tests compare with their analytic curves.
#pragma once

#include <cmath>
#include <vector>

#include "core/simulation.hpp"
#include "core/state.hpp"

namespace springbok::testing {

class ExtensionLog final : public FrameObserver {
 public:
  explicit ExtensionLog(double rest) : rest_(rest) {}
  std::vector<double> t, extension;  // [s], [m]
  void on_frame(const Model&, const State& s, const LedgerSample&) override {
    t.push_back(s.t);
    extension.push_back(std::hypot(s.x[1] - s.x[0], s.y[1] - s.y[0], s.z[1] - s.z[0]) - rest_);
  }

 private:
  double rest_;  // L0 [m]
};

}  // namespace springbok::testing
