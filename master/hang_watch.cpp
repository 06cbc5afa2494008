#include "master/hang_watch.hpp"

#include <algorithm>
#include <utility>

namespace springbok::master {

namespace {

WatchClock::duration seconds(double s) {
  return std::chrono::duration_cast<WatchClock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

std::optional<double> time_limit(const WorkersConfig& rule, double seconds_per_candidate, std::size_t size) {
  if (!(seconds_per_candidate > 0)) return std::nullopt;
  return std::max(rule.hang_floor, rule.hang_after * seconds_per_candidate * static_cast<double>(size));
}

HangWatch::HangWatch(std::size_t workers, const WorkersConfig& rule, WatchClock::time_point now)
    : rule_(rule), workers_(workers) {
  for (Worker& w : workers_) w.last_answer = now;
}

void HangWatch::sent(std::size_t w, std::uint64_t request_id, std::size_t size, WatchClock::time_point now) {
  workers_[w].out.push_back({request_id, size, now});
}

bool HangWatch::answered(std::size_t w, std::uint64_t request_id, WatchClock::time_point now) {
  Worker& worker = workers_[w];
  std::erase_if(worker.out, [&](const Sent& s) { return s.request_id == request_id; });
  worker.last_answer = now;
  return std::exchange(worker.hung, false);
}

std::optional<std::pair<WatchClock::time_point, WatchClock::time_point>> HangWatch::oldest(
    const Worker& w, double seconds_per_candidate) const {
  if (w.out.empty()) return std::nullopt;
  const Sent& first = w.out.front();
  const std::optional<double> limit = time_limit(rule_, seconds_per_candidate, first.size);
  if (!limit) return std::nullopt;
  const WatchClock::time_point began = std::max(first.at, w.last_answer);
  return std::pair{began, began + seconds(*limit)};
}

std::optional<WatchClock::time_point> HangWatch::next_deadline(double seconds_per_candidate) const {
  std::optional<WatchClock::time_point> next;
  for (const Worker& w : workers_)
    if (const auto due = oldest(w, seconds_per_candidate); due && !w.hung && (!next || due->second < *next))
      next = due->second;
  return next;
}

std::vector<Overdue> HangWatch::take_overdue(WatchClock::time_point now, double seconds_per_candidate) {
  std::vector<Overdue> overdue;
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    Worker& w = workers_[i];
    const auto due = oldest(w, seconds_per_candidate);
    if (w.hung || !due || now < due->second) continue;
    w.hung = true;
    const auto held = std::chrono::duration<double>(now - due->first).count();
    overdue.push_back({i, w.out.front().request_id, w.out.front().size, held,
                       *time_limit(rule_, seconds_per_candidate, w.out.front().size)});
  }
  return overdue;
}

bool HangWatch::all_hung() const {
  return std::all_of(workers_.begin(), workers_.end(), [](const Worker& w) { return w.hung; });
}

std::vector<std::size_t> HangWatch::hung_workers() const {
  std::vector<std::size_t> hung;
  for (std::size_t i = 0; i < workers_.size(); ++i)
    if (workers_[i].hung) hung.push_back(i);
  return hung;
}

}  // namespace springbok::master
