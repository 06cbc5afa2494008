// The study's statistics against hand-computed cases.
#include "study/statistics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "study/work_precision.hpp"

namespace springbok::study {
namespace {

TEST(Ranks, TiesShareTheMeanOfTheirRanks) {
  const std::vector<double> v{3.0, 1.0, 3.0, 2.0, 3.0};
  EXPECT_EQ(ranks(v), (std::vector<double>{4.0, 1.0, 4.0, 2.0, 4.0}));
}

TEST(Ranks, InvalidFitnessRanksLowestAndNaNIsRefused) {
  const double ninf = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(ranks(std::vector<double>{0.2, ninf, -5.0, ninf}), (std::vector<double>{4.0, 1.5, 3.0, 1.5}));
  EXPECT_THROW(ranks(std::vector<double>{1.0, std::nan("")}), std::invalid_argument);
}

// a = 1, 2, 2, 3, 5 ranks 1, 2.5, 2.5, 4, 5; b = 2, 1, 4, 4, 6 ranks 2, 1, 3.5, 3.5, 5.
// Deviations from the mean rank 3: (-2, -.5, -.5, 1, 2) and (-1, -2, .5, .5, 2):
// sum of products 7.25, sums of squares 9.5 and 9.5, so rho = 7.25 / 9.5.
// The tie-blind shortcut 1 - 6 sum d^2 / (n (n^2 - 1)) would give 0.775.
TEST(Spearman, HandComputedCaseWithTies) {
  const std::vector<double> a{1.0, 2.0, 2.0, 3.0, 5.0}, b{2.0, 1.0, 4.0, 4.0, 6.0};
  EXPECT_NEAR(spearman(a, b), 7.25 / 9.5, 1e-15);
  EXPECT_NEAR(spearman(b, a), 7.25 / 9.5, 1e-15);
}

TEST(Spearman, MonotoneMapsGivePlusOrMinusOne) {
  const std::vector<double> x{0.1, 0.5, 0.3, 0.9, 0.7};
  std::vector<double> up, down;
  for (double v : x) {
    up.push_back(std::exp(10.0 * v));
    down.push_back(-v * v * v);
  }
  EXPECT_DOUBLE_EQ(spearman(x, up), 1.0);
  EXPECT_DOUBLE_EQ(spearman(x, down), -1.0);
}

TEST(Spearman, RefusesMismatchedOrTooFewAndIsZeroForAConstant) {
  EXPECT_THROW(spearman(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(spearman(std::vector<double>{1.0}, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_EQ(spearman(std::vector<double>{1.0, 2.0, 3.0}, std::vector<double>{4.0, 4.0, 4.0}), 0.0);
}

TEST(Median, OddAndEvenCounts) {
  EXPECT_EQ(median(std::vector<double>{5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median(std::vector<double>{4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_THROW(median(std::vector<double>{}), std::invalid_argument);
}

TEST(FitOrder, RecoversThePowerOfSyntheticData) {
  std::vector<double> dt, err;
  for (int i = 0; i < 6; ++i) {
    dt.push_back(1e-3 / std::pow(2.0, i));
    err.push_back(7.0 * std::pow(dt.back(), 2.0) * (i % 2 ? 1.01 : 0.99));  // +-1% wobble
  }
  const OrderFit fit = fit_order(dt, err);
  EXPECT_NEAR(fit.order, 2.0, 0.01);
  EXPECT_NEAR(std::exp(fit.log_constant), 7.0, 0.2);
  EXPECT_EQ(fit.points, 6u);
  EXPECT_GT(fit.r2, 0.999);
  EXPECT_THROW(fit_order(std::vector<double>{1e-3, 1e-3}, std::vector<double>{1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(fit_order(std::vector<double>{1e-3}, std::vector<double>{1.0}), std::invalid_argument);
}

// A fourth-order sweep whose finest points sit on the reference's floor and
// whose coarsest diverged or lost all accuracy: only the points in between count.
TEST(FitOrder, AsymptoticRangeLeavesOutFloorCeilingAndDiverged) {
  const double floor = 1e-9, scale = 0.1;
  std::vector<WorkPrecisionPoint> sweep;
  for (int i = 0; i < 9; ++i) {
    WorkPrecisionPoint p;
    p.scene = "synthetic";
    p.method = Integrator::rk4;
    p.dt = 1.6e-2 / std::pow(2.0, i);
    p.error = std::max(2e4 * std::pow(p.dt, 4.0), 2.0 * floor);  // flattens at 2x the floor
    if (i == 0) p.diverged = true;
    if (i == 1) p.error = 0.5 * scale;                            // no accuracy left
    sweep.push_back(p);
  }
  const OrderRow row = fit_asymptotic_order(sweep, floor, scale);
  ASSERT_TRUE(row.fitted);
  EXPECT_NEAR(row.order, 4.0, 1e-9);
  // kept: 4e-3 (error 5.1e-6) to 1e-3 (2e-8); 5e-4 and below sit on the floor
  EXPECT_EQ(row.dt_max, 4e-3);
  EXPECT_EQ(row.dt_min, 1e-3);
  EXPECT_EQ(row.points, 3u);

  sweep.resize(4);  // only two points left in range: no fit
  EXPECT_FALSE(fit_asymptotic_order(sweep, floor, scale).fitted);
}

// Errors that wander up and down with dt (a chaotic run) have a slope but no order.
TEST(FitOrder, AScatterIsNotAnOrder) {
  std::vector<WorkPrecisionPoint> sweep;
  const double errors[] = {3e-3, 8e-4, 5e-3, 1e-3, 4e-3};
  for (int i = 0; i < 5; ++i) {
    WorkPrecisionPoint p;
    p.dt = 1.6e-3 / std::pow(2.0, i);
    p.error = errors[i];
    sweep.push_back(p);
  }
  const OrderRow row = fit_asymptotic_order(sweep, 1e-9, 0.1);
  EXPECT_FALSE(row.fitted);
  EXPECT_EQ(row.points, 5u);
  EXPECT_LT(row.r2, kMinOrderR2);
}

// Errors that fall as dt grows (a method gaining energy over more steps) are no order.
TEST(FitOrder, ANegativeSlopeIsNotConvergence) {
  std::vector<WorkPrecisionPoint> sweep;
  for (int i = 0; i < 4; ++i) {
    WorkPrecisionPoint p;
    p.dt = 1.6e-3 / std::pow(2.0, i);
    p.error = 1e-3 * std::pow(2.0, 0.3 * i);
    sweep.push_back(p);
  }
  const OrderRow row = fit_asymptotic_order(sweep, 1e-9, 0.1);
  EXPECT_FALSE(row.fitted);
  EXPECT_NEAR(row.order, -0.3, 1e-9);
  EXPECT_GT(row.r2, 0.999);
}

}  // namespace
}  // namespace springbok::study
