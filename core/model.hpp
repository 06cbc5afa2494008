// The compiled, immutable spring-mass model: structure of arrays for the hot loops
// and a per-mass list of springs (CSR) so that forces are gathered without races,
// in a fixed order, whatever the number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/model_spec.hpp"
#include "core/spring_law.hpp"
#include "core/spring_order.hpp"

namespace springbok {

// What a model actually uses; the step skips (and is specialised on) what is absent.
struct Features {
  bool ground = false;      // penalty contact with z = 0
  bool friction = false;    // Coulomb friction at the ground (mu_s or mu_k > 0)
  bool drag = false;        // viscous drag c > 0
  bool damping = false;     // velocity multiplier d != 1
  bool breathing = false;   // some spring has b != 0
  bool cables = false;      // some spring is tension-only
  bool dashpots = false;    // some spring has a dashpot c > 0
  // no external force, no anchor or locked axis, no damping: linear momentum
  // is conserved, and the ledger measures how well (RunResult::momentum_drift)
  bool conserves_momentum = false;
};

struct Model {
  SimulationParams sim;
  GroundParams ground;
  Features features;

  std::size_t n_masses = 0;
  std::size_t n_springs = 0;

  // masses (n_masses)
  std::vector<double> mass;        // [kg]
  std::vector<std::int64_t> site;  // where each mass sits in site_space (ModelSpec)
  std::uint64_t site_space = 0;
  std::vector<double> inv_mass;    // 1/m, 0 for anchored nodes [1/kg]
  std::vector<double> free_x, free_y, free_z;  // 1 where the axis may move, else 0 [-]

  // springs (n_springs)
  std::vector<std::int32_t> spring_a, spring_b;  // endpoint mass indices
  // the kernel's parameters of each spring (core/spring_attributes.hpp)
  SpringParameters<std::vector<double>> spring;

  // The spring pass's copy of the per-spring data, in its own order
  // (core/spring_order.hpp): slot p holds one spring's ends and parameters,
  // springs with consecutive ends in runs at the front. The per-spring forces
  // of a step are kept in slot order.
  SpringRuns spring_runs;
  std::vector<std::int32_t> slot_a, slot_b;
  std::vector<std::int32_t> spring_slot;  // the slot of each spring (n_springs)
  SpringParameters<std::vector<double>> slot;

  // per-mass spring lists (CSR), naming slots: the springs of mass i where it is
  // endpoint a are node_spring[node_spring_start[i] .. node_spring_split[i]), those
  // where it is endpoint b follow up to node_spring_start[i+1]; each part in
  // increasing spring order (not slot order), so the sums do not depend on the
  // spring pass's order. A mass adds the first part's forces and subtracts the second's.
  std::vector<std::int32_t> node_spring_start;  // (n_masses + 1)
  std::vector<std::int32_t> node_spring_split;  // (n_masses)
  std::vector<std::int32_t> node_spring;        // (2 n_springs)

  // The breathing terms every spring shares at one time: ramp*sin(wt) and
  // ramp*cos(wt). Computed once per step (or per energy evaluation), not per spring.
  struct BreathingPhase {
    double sin_wt = 0.0, cos_wt = 0.0;  // [-]
  };
  BreathingPhase breathing_phase(double t) const;

  // dL0/dt = rest_sin*a + rest_cos*b for every spring at one time
  // (core/spring_law.hpp): a = ramp' sin(wt) + ramp w cos(wt),
  // b = ramp' cos(wt) - ramp w sin(wt), where ramp' is the ramp's rate [1/s].
  struct BreathingRate {
    double a = 0.0, b = 0.0;  // [1/s]
  };
  BreathingRate breathing_rate(double t) const;
  // Both from one sine and cosine of wt.
  std::pair<BreathingPhase, BreathingRate> breathing_clock(double t) const;

  // rest length of spring s [m], the expression the step evaluates
  double rest_length(std::size_t s, const BreathingPhase& phase) const {
    return springbok::rest_length(spring.rest[s], spring.rest_sin[s], spring.rest_cos[s], phase.sin_wt,
                                  phase.cos_wt);
  }
  double rest_length(std::size_t s, double t) const { return rest_length(s, breathing_phase(t)); }
  // how much of the breathing amplitude acts at time t: t / ramp during the
  // ramp, then 1 [-]
  double breathing_scale(double t) const;
};

// Whether two models have one topology: the same sites and spring ends, so the
// same slots and spring lists.
bool same_topology(const Model& a, const Model& b);

// Compiles a validated spec; throws std::invalid_argument naming the problem otherwise.
Model build_model(const ModelSpec& spec);

// Gives the springs `changed` the parameters of springs[s] (k, rest, breathing,
// cable, dashpot; not their ends), in spring and in slot order, and the model
// the spring features (breathing, cables, dashpots) all of `springs`, the
// model's every spring, have: what build_model would make of them. Between
// steps only (a step reads both each time). Throws std::invalid_argument
// naming the spring before changing anything.
void set_springs(Model& model, const std::vector<SpringSpec>& springs, std::span<const std::size_t> changed);

}  // namespace springbok
