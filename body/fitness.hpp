// Fitness: how far a robot's centre of mass moves horizontally over T
// simulated seconds after a settle time. The settle phase lets a body drop
// onto the ground and its breathing ramp in (breathing_ramp = settle), so
// neither the landing nor a first violent breath counts as walking.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "body/perturbation.hpp"
#include "core/batch.hpp"
#include "core/model_spec.hpp"
#include "core/name_table.hpp"

namespace springbok {

// How a robust fitness makes one figure of a robot's distances.
enum class RobustRule : std::uint8_t {
  least,       // the least of its distances
  symmetric,   // its distance as given less its largest change under a perturbation, a gain
               // counted as a loss: the audit fails a robot on either
};

inline constexpr NameTable<RobustRule> kRobustRuleNames[] = {{"least", RobustRule::least},
                                                             {"symmetric", RobustRule::symmetric}};

struct FitnessConfig {
  double settle = 0.5;            // simulated before measuring; breathing ramps in over it [s]
  double duration = 3.0;          // T, the measured time [s]
  bool per_body_length = false;   // divide the distance by the body length
  // A robust fitness: the robot is also measured under each of these, and its
  // fitness is made of its distances by robust_rule; diverging under one makes
  // it invalid. Each costs one more evaluation (dt/2: two, dt/4: four;
  // spring_noise: one a draw).
  std::vector<Perturbation> robust;
  int noise_draws = 1;            // draws of spring_noise, each a robot of its own noise
  RobustRule robust_rule = RobustRule::least;
};

constexpr int kMaxNoiseDraws = 16;

// What a fitness is measured in: "body lengths" or "m".
inline const char* fitness_unit(const FitnessConfig& c) { return c.per_body_length ? "body lengths" : "m"; }

// A diverged simulation is an invalid individual: `valid` is false and
// `value` is -inf, which no valid result can rank below.
struct Fitness {
  bool valid = false;
  double value = -std::numeric_limits<double>::infinity();  // what selection ranks: m or body lengths
  double distance = 0.0;      // net horizontal COM distance over the measured time [m]
  double body_length = 0.0;   // horizontal extent of the undeformed body [m]
  std::string cause;          // why it is invalid

  static Fitness invalid(std::string cause);
};

// "1.2345 m" (four decimals, the unit), or "invalid": how logs and summaries print one.
std::string fitness_text(const Fitness& f, const char* unit);

// What one evaluation cost: time steps over both phases and the wall time of
// its runs (not part of the fitness: timings differ from run to run).
struct EvaluationCost {
  std::uint64_t steps = 0;
  // thread-seconds spent on it: its share of its lanes' wall time, times the
  // threads a model large enough to run over several used
  double thread_s = 0.0;
  // of the measured phase: robots stepped side by side with it, and how full
  // their lanes were (core/lane_group.hpp)
  std::uint32_t lanes = 1;
  double lane_fill = 1.0;
};

// The larger of the body's x and y extents, from its masses' initial positions [m].
double body_length(const ModelSpec& spec);

// One Fitness per spec, in order; each spec's sim.duration and
// sim.breathing_ramp are replaced by the settle and measured phases'. Runs
// the settle phase of every model (and of its perturbed copies, for a robust
// fitness), then the measured phase with evaluate_batch from the settled
// states; bit-identical whatever options.threads is. `costs`, when given,
// receives one cost per spec, its perturbed copies' included.
std::vector<Fitness> measure_fitness(std::span<const ModelSpec> specs, const FitnessConfig& config,
                                     const BatchOptions& options, std::vector<EvaluationCost>* costs = nullptr);

}  // namespace springbok
