// When a worker counts as hung: a genome whose evaluation never returns, a
// process stopped or swapped out. A worker answers its requests in the order
// sent, so only its oldest request is watched, from when the worker could
// have started it (when it was sent, or when the worker last answered,
// whichever is later). The request is overdue once it has taken longer than
//   max(hang_floor, hang_after x seconds per candidate x its candidates)
// where the seconds per candidate are the master's running estimate from the
// workers' answers. Until there is an estimate (no answer yet) nothing is
// overdue: there is nothing to measure "too long" against. A hung worker is
// reported once; it counts as hung until it answers again. Time comes in as an
// argument, so the rule runs and is tested without MPI or a clock.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "evolution/config.hpp"

namespace springbok::master {

using WatchClock = std::chrono::steady_clock;

// The seconds a request of `size` candidates may take; nullopt while there
// is no estimate (`seconds_per_candidate` 0).
std::optional<double> time_limit(const WorkersConfig& rule, double seconds_per_candidate, std::size_t size);

// A worker found overdue: it has held `request_id` for `held_s` seconds
// against a limit of `limit_s`.
struct Overdue {
  std::size_t worker = 0;
  std::uint64_t request_id = 0;
  std::size_t size = 0;
  double held_s = 0.0;
  double limit_s = 0.0;
};

class HangWatch {
 public:
  HangWatch(std::size_t workers, const WorkersConfig& rule, WatchClock::time_point now);

  // A request of `size` candidates went to worker `w`.
  void sent(std::size_t w, std::uint64_t request_id, std::size_t size, WatchClock::time_point now);
  // Worker `w` answered `request_id`. True when it counted as hung: it is back.
  bool answered(std::size_t w, std::uint64_t request_id, WatchClock::time_point now);

  // The next moment a worker not yet hung becomes overdue; nullopt when none can.
  std::optional<WatchClock::time_point> next_deadline(double seconds_per_candidate) const;
  // The workers not yet hung whose oldest request is overdue at `now`; they
  // count as hung from here on.
  std::vector<Overdue> take_overdue(WatchClock::time_point now, double seconds_per_candidate);

  bool hung(std::size_t w) const { return workers_[w].hung; }
  bool all_hung() const;
  std::vector<std::size_t> hung_workers() const;

 private:
  struct Sent {
    std::uint64_t request_id = 0;
    std::size_t size = 0;
    WatchClock::time_point at;
  };
  struct Worker {
    std::deque<Sent> out;                 // in the order sent
    WatchClock::time_point last_answer;   // or when the watch began
    bool hung = false;
  };

  // when worker `w`'s oldest request began and when it is due; nullopt when it holds none
  std::optional<std::pair<WatchClock::time_point, WatchClock::time_point>> oldest(const Worker& w,
                                                                              double seconds_per_candidate) const;

  WorkersConfig rule_;
  std::vector<Worker> workers_;
};

}  // namespace springbok::master
