// Fitness fidelity on a handful of short gaits: the comparison is exact
// where it must be, and the defaults follow the bounds.
#include "study/fitness_fidelity.hpp"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "body/genome_space.hpp"
#include "evolution/config_file.hpp"

namespace springbok::study {
namespace {

struct GaitSetup {
  std::unique_ptr<GenomeSpace> space;
  FidelityConfig config;
};

GaitSetup gait_setup() {
  const EvolutionConfig evolution =
      load_config(std::filesystem::path(SPRINGBOK_SOURCE_DIR) / "launch" / "configs" / "gait.toml");
  GaitSetup s{make_genome_space(evolution.genome, evolution.body, evolution.physics), {}};
  s.config.gaits = 5;
  s.config.fitness.settle = 0.2;
  s.config.fitness.duration = 0.3;
  s.config.reference_dt = 5e-5;
  s.config.baseline_dt = 1e-4;
  s.config.repeats = 1;
  return s;
}

// The reference dt again in the sweep, and a floor perturbed by exactly 0:
// both must reproduce the reference bit for bit.
TEST(FitnessFidelity, TheReferenceAgainIsExact) {
  GaitSetup s = gait_setup();
  s.config.dts = {5e-5, 1e-4};
  s.config.floor_noises = {0.0};
  s.config.floor_draws = 1;
  const FidelityResult r = run_fitness_fidelity(*s.space, s.config);
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.fitness[0], r.reference);
  EXPECT_EQ(r.rows[0].spearman, 1.0);
  EXPECT_EQ(r.rows[0].median_rel_error, 0.0);
  EXPECT_TRUE(r.rows[0].within);
  ASSERT_EQ(r.floor.size(), 1u);
  EXPECT_EQ(r.floor[0].spearman, 1.0);
  EXPECT_EQ(r.floor[0].median_rel_error, 0.0);
  // a different dt is not exact, so the default is the reference dt unless 1e-4 is within 1%
  EXPECT_GT(r.rows[1].median_rel_error, 0.0);
  EXPECT_EQ(r.chosen_dt, r.rows[1].within ? 1e-4 : 5e-5);
  for (double f : r.reference) EXPECT_TRUE(std::isfinite(f));
}

TEST(FitnessFidelity, NoDefaultWhenTheBoundsCannotHold) {
  GaitSetup s = gait_setup();
  s.config.dts = {1e-4, 2e-4};
  s.config.min_correlation = 1.01;  // no correlation reaches it
  s.config.floor_draws = 0;
  const FidelityResult r = run_fitness_fidelity(*s.space, s.config);
  EXPECT_EQ(r.chosen_dt, 0.0);
  EXPECT_EQ(r.floor_dt, 0.0);
  for (const FidelityRow& row : r.rows) EXPECT_FALSE(row.within);
}

TEST(FitnessFidelity, RefusesTooFewGaits) {
  GaitSetup s = gait_setup();
  s.config.gaits = 1;
  s.config.dts = {1e-4};
  EXPECT_THROW(run_fitness_fidelity(*s.space, s.config), std::invalid_argument);
}

}  // namespace
}  // namespace springbok::study
