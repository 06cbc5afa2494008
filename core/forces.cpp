#include "core/forces.hpp"

#include <cstddef>

#include "core/lane_kernel.hpp"
#include "core/lane_view.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"

namespace springbok {

void evaluate_forces(const LaneView& view, double t, const PositionsVelocities& in,
                     const ForceOut& out, StepScratch& s) {
  s.kernels->forces[width_index(view.width)](view, t, in, out, s);
}

void spring_tensions(const Model& m, double t, const double* x, const double* y, const double* z,
                     double* tension) {
  const Model::BreathingPhase phase = m.breathing_phase(t);
  for (std::size_t i = 0; i < m.n_springs; ++i) {
    const auto a = m.spring_a[i], b = m.spring_b[i];
    const SpringTerms<double> terms = spring_terms<true>(
        x[a], y[a], z[a], x[b], y[b], z[b], m.spring.k[i], m.rest_length(i, phase), m.spring.cable[i] != 0.0);
    tension[i] = terms.tension;
  }
}

}  // namespace springbok
