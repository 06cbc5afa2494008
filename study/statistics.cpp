#include "study/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace springbok::study {

double median(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("median of no values");
  std::vector<double> v(values.begin(), values.end());
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

std::vector<double> ranks(std::span<const double> values) {
  const std::size_t n = values.size();
  for (double v : values)
    if (std::isnan(v)) throw std::invalid_argument("cannot rank NaN");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
  std::vector<double> r(n);
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first + 1;  // [first, last) is one run of equal values
    while (last < n && values[order[last]] == values[order[first]]) ++last;
    // ranks first+1 .. last, averaged
    const double shared = 0.5 * (static_cast<double>(first + 1) + static_cast<double>(last));
    for (std::size_t k = first; k < last; ++k) r[order[k]] = shared;
    first = last;
  }
  return r;
}

double spearman(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) throw std::invalid_argument("spearman: the two samples differ in length");
  if (a.size() < 2) throw std::invalid_argument("spearman: needs at least two pairs");
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size());
  const double mean = (n + 1.0) / 2.0;  // the mean of any fractional ranking of n values
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    const double da = ra[i] - mean, db = rb[i] - mean;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  if (saa == 0.0 || sbb == 0.0) return 0.0;
  return sab / std::sqrt(saa * sbb);
}

OrderFit fit_order(std::span<const double> dt, std::span<const double> error) {
  if (dt.size() != error.size()) throw std::invalid_argument("fit_order: dt and error differ in length");
  std::vector<double> x, y;
  for (std::size_t i = 0; i < dt.size(); ++i) {
    if (!(dt[i] > 0.0) || !(error[i] > 0.0) || !std::isfinite(error[i])) continue;
    x.push_back(std::log(dt[i]));
    y.push_back(std::log(error[i]));
  }
  if (x.size() < 2) throw std::invalid_argument("fit_order: needs two points with dt > 0 and error > 0");
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0.0) throw std::invalid_argument("fit_order: every dt is the same");
  OrderFit fit;
  fit.order = sxy / sxx;
  fit.log_constant = my - fit.order * mx;
  fit.points = x.size();
  fit.r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
  return fit;
}

}  // namespace springbok::study
