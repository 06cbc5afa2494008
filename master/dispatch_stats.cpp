#include "master/dispatch_stats.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

namespace springbok::master {

double DispatchStats::utilisation() const {
  const double capacity = threads * wall_s;
  return capacity > 0 ? thread_busy_s / capacity : 0.0;
}

double DispatchStats::evaluation_quantile(double q) const {
  if (evaluation_s.empty()) return 0.0;
  std::vector<double> sorted = evaluation_s;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

void DispatchStats::add(const DispatchStats& o) {
  evaluations += o.evaluations;
  requests += o.requests;
  messages += o.messages;
  retries += o.retries;
  copies += o.copies;
  errors += o.errors;
  hung += o.hung;
  hung_copies += o.hung_copies;
  wall_s += o.wall_s;
  thread_busy_s += o.thread_busy_s;
  master_cpu_s += o.master_cpu_s;
  workers = o.workers;
  threads = o.threads;
  side_by_side += o.side_by_side;
  lane_fill_sum += o.lane_fill_sum;
}

void DispatchStats::add_evaluation(const EvaluationCost& cost) {
  evaluation_s.push_back(cost.thread_s);
  thread_busy_s += cost.thread_s;
  if (cost.lanes > 1) {
    ++side_by_side;
    lane_fill_sum += cost.lane_fill;
  }
}

double DispatchStats::side_by_side_share() const {
  return evaluations > 0 ? static_cast<double>(side_by_side) / static_cast<double>(evaluations) : 0.0;
}

double DispatchStats::mean_lane_fill() const {
  return side_by_side > 0 ? lane_fill_sum / static_cast<double>(side_by_side) : 0.0;
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

SpanClock::SpanClock() : start_(std::chrono::steady_clock::now()), cpu_start_(process_cpu_seconds()) {}

void SpanClock::close(DispatchStats& d) {
  const auto now = std::chrono::steady_clock::now();
  const double cpu = process_cpu_seconds();
  d.wall_s = std::chrono::duration<double>(now - start_).count();
  d.master_cpu_s = cpu - cpu_start_;
  start_ = now;
  cpu_start_ = cpu;
}

}  // namespace springbok::master
