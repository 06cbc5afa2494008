// Fitness fidelity: does a coarser dt rank random gaits the way a fine one
// does? For each dt of a sweep, the fitness of the same random gaits against
// a reference dt: Spearman rank correlation and median relative error, and
// the largest dt that keeps both within bounds (the evolution default).
#pragma once

#include <cstdint>
#include <vector>

#include "body/fitness.hpp"
#include "body/genome_space.hpp"

namespace springbok::study {

struct FidelityConfig {
  int gaits = 100;
  std::uint64_t seed = 1;                // gait g is space.random(Rng{seed, 0, 0, g, initial})
  std::vector<double> dts;               // the sweep [s]
  double reference_dt = 1.25e-5;         // [s]
  double baseline_dt = 1e-4;             // the notes' dt, for the speed-up [s]
  FitnessConfig fitness;
  int threads = 0;                       // measure_fitness's batch; 0: OpenMP's default
  int repeats = 3;                       // timed batches per dt; the median is kept
  double min_correlation = 0.99;         // the evolution default's bounds
  double max_median_error = 0.01;
  // The chaos floor: the reference dt again with every spring's k, b, c
  // perturbed by these relative amounts (far below any physical meaning),
  // floor_draws batches each. Stick-slip amplifies such differences, so this
  // is how well the fitness of a gait is defined at all. The tiniest do not
  // grow to saturation within the run; the largest level sets the floor.
  std::vector<double> floor_noises{1e-12, 1e-9, 1e-6};  // [-]
  int floor_draws = 2;
};

struct FidelityRow {
  double dt = 0.0;                       // [s]
  double noise = 0.0;                    // chaos-floor rows: the relative spring noise [-]
  double spearman = 0.0;                 // against the reference, invalid gaits ranked lowest
  double median_rel_error = 0.0;         // over gaits valid at both dt [-]
  int invalid = 0;                       // gaits invalid at this dt (diverged)
  double wall_s = 0.0;                   // median over the repeats of the whole batch [s]
  bool within = false;                   // both bounds hold
};

struct FidelityResult {
  double reference_dt = 0.0;
  double reference_wall_s = 0.0;         // one batch [s]
  int reference_invalid = 0;
  std::vector<FidelityRow> rows;         // in the order of config.dts
  std::vector<double> reference;         // fitness per gait at the reference dt [m]
  std::vector<std::vector<double>> fitness;  // [row][gait] [m], -inf where invalid
  std::vector<FidelityRow> floor;        // the perturbed reference batches (dt = reference_dt)
  double floor_spearman = 1.0;           // the lowest over the largest noise level's draws
  double floor_median_error = 0.0;       // the highest over the largest noise level's draws
  // the largest dt that, with every smaller dt of the sweep, keeps both bounds; 0: none
  double chosen_dt = 0.0;
  double speedup_wall = 0.0;             // wall(baseline_dt) / wall(chosen_dt) [-]
  double speedup_steps = 0.0;            // chosen_dt / baseline_dt [-]
  // the same walk with bounds from the floor: the largest dt statistically
  // indistinguishable (two standard errors) from the floor's largest perturbation
  double floor_spearman_bound = 0.0;     // [-]
  double floor_median_bound = 0.0;       // [-]
  double floor_dt = 0.0;
  double floor_speedup_wall = 0.0, floor_speedup_steps = 0.0;
};

FidelityResult run_fitness_fidelity(const GenomeSpace& space, const FidelityConfig& config);

}  // namespace springbok::study
