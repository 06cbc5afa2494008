// The few statistics the accuracy study needs: medians, ranks with ties,
// Spearman's rank correlation and the observed order of convergence.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace springbok::study {

// Median of the values (the mean of the middle two for an even count);
// throws std::invalid_argument for none.
double median(std::span<const double> values);

// Ranks 1..n in increasing order of value; tied values share the mean of the
// ranks they span (the "fractional" ranking Spearman's coefficient needs).
// -inf ranks lowest, as an invalid individual does in selection; NaN is refused.
std::vector<double> ranks(std::span<const double> values);

// Spearman's rank correlation: Pearson's correlation of the ranks, which is
// exact with ties (the 1 - 6 sum d^2 / (n (n^2 - 1)) shortcut is not).
// Throws for fewer than two values or unequal lengths; 0 when either side is
// constant (no ordering to agree with).
double spearman(std::span<const double> a, std::span<const double> b);

// Least-squares line through (log dt, log error): the slope is the observed
// order p in error ~ C dt^p.
struct OrderFit {
  double order = 0.0;        // slope [-]
  double log_constant = 0.0; // intercept: log C
  std::size_t points = 0;    // points used
  double r2 = 0.0;           // coefficient of determination of the line in log-log [-]
};

// Fits the points with dt > 0 and error > 0; throws std::invalid_argument
// when fewer than two remain or all dt are equal.
OrderFit fit_order(std::span<const double> dt, std::span<const double> error);

}  // namespace springbok::study
