#include "body/gene_operators.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace springbok {

double reflect(double v, const Range& r) {
  if (r.fixed()) return r.lo;
  const double w = r.width();
  double t = std::fmod(v - r.lo, 2.0 * w);   // in (-2w, 2w)
  if (t < 0.0) t += 2.0 * w;                 // [0, 2w]
  if (t > w) t = 2.0 * w - t;                // [0, w]
  const double out = r.lo + t;
  return out < r.lo ? r.lo : (out > r.hi ? r.hi : out);
}

double wrap(double v, const Range& r) {
  if (r.fixed()) return r.lo;
  const double w = r.width();
  double t = std::fmod(v - r.lo, w);         // in (-w, w)
  if (t < 0.0) t += w;                       // [0, w], w only by rounding
  const double out = r.lo + t;
  return out < r.hi ? out : r.lo;
}

double gaussian_step(double v, const Range& r, double sigma, Rng& rng) {
  if (r.fixed()) return r.lo;
  return reflect(v + sigma * r.width() * normal(rng), r);
}

double gaussian_step_periodic(double v, const Range& r, double sigma, Rng& rng) {
  if (r.fixed()) return r.lo;
  return wrap(v + sigma * r.width() * normal(rng), r);
}

bool contains_periodic(const Range& r, double v) {
  return r.fixed() ? v == r.lo : (v >= r.lo && v < r.hi);
}

namespace {

// enough digits that a value just past a bound does not print as the bound
std::string range_problem(const std::string& what, double v, const Range& r, const char* close) {
  std::ostringstream out;
  out << std::setprecision(12) << what << ": " << v << " outside [" << r.lo << ", " << r.hi << close;
  return out.str();
}

}  // namespace

std::string out_of_range(const std::string& what, double v, const Range& r) { return range_problem(what, v, r, "]"); }

std::string out_of_periodic_range(const std::string& what, double v, const Range& r) {
  return range_problem(what, v, r, ") (a phase: the upper end is the lower one)");
}

}  // namespace springbok
