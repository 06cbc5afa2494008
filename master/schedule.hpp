// Which worker evaluates which candidate, as a state machine apart from MPI:
// the master's MpiEvaluator sends what it says and feeds it what comes back.
//
// A candidate is pending (waiting for a worker), out (held by one request or,
// once copied, two), or settled (its result is in, or it threw on every try).
// A request is in flight until its answer comes in; one still out when the
// candidates it holds have settled (a copy that lost the race, or the
// original a copy beat) is late, and its answer is dropped when it comes.
// Events, one function each: a request is sent (next_request), a copy of
// another worker's request is sent (next_copy), an answer comes in (answer;
// a late one is dropped there, an error is retried there).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "evolution/individual.hpp"

namespace springbok::master {

// An answer that does not fit what was sent (an unknown request, a candidate
// it did not hold, another worker's request): the worker cannot be trusted.
class ScheduleError : public std::runtime_error {
 public:
  ScheduleError(int rank, const std::string& what) : std::runtime_error(what), rank_(rank) {}
  int rank() const { return rank_; }

 private:
  int rank_;
};

struct Assignment {
  std::uint64_t request_id = 0;
  std::vector<std::size_t> items;   // the candidates it holds (indices given to add())
  bool copy = false;
};

// One candidate's part of an answer.
struct AnswerItem {
  std::size_t item = 0;
  bool threw = false;   // the evaluation threw on the worker (else it has a result)
};

// What an answer decided for one candidate.
enum class Decision {
  settled,      // its result is this answer's
  superseded,   // the other copy's answer came first: this one is dropped
  waiting,      // it threw here, and a copy still out will decide
  retried,      // it threw here: pending again, for another worker
  gave_up,      // it threw on `max_attempts` workers: it counts as invalid
};

class Schedule {
 public:
  // `ranks`: the workers' ranks; each holds up to `in_flight` requests; a
  // candidate that throws is tried on up to `max_attempts` different workers.
  Schedule(std::vector<int> ranks, int in_flight, int max_attempts);

  // A new batch of `count` candidates (items 0 .. count-1), sent in the order
  // `order` gives; the previous batch must be settled.
  void begin(std::size_t count, std::span<const std::size_t> order);

  // Request sent: up to `size` pending candidates for worker `w`, when it may
  // hold another request and one is pending that it has not thrown on. A
  // retried candidate goes alone (a request that throws fails every candidate
  // in it, and the others may be innocent), and never back to a worker it
  // threw on.
  std::optional<Assignment> next_request(std::size_t w, std::size_t size);

  // Copy sent: at the end of a batch (nothing pending) an idle worker `w`
  // takes a copy of the oldest request another worker holds; whichever
  // answers first counts (evaluations are deterministic). nullopt when there
  // is none to copy.
  std::optional<Assignment> next_copy(std::size_t w);

  // Answer in, from worker `w` (rank `rank`) to `request_id`: the decision
  // for each of its items, in their order; empty for a late answer (dropped).
  // Throws ScheduleError when it does not fit what was sent.
  std::vector<Decision> answer(std::size_t w, std::uint64_t request_id, std::span<const AnswerItem> items);

  // Every candidate of the batch settled; its requests still out are late from here on.
  bool settled() const { return unsettled_ == 0; }
  void end();

  bool pending() const { return !pending_.empty(); }
  bool in_flight() const { return !requests_.empty(); }
  int outstanding(std::size_t w) const { return outstanding_[w]; }
  int in_flight_limit() const { return in_flight_; }
  bool has_late() const { return !late_.empty(); }
  // an answer to it is late: its candidates belong to an earlier batch
  bool late(std::uint64_t request_id) const { return late_.count(request_id) > 0; }
  const std::vector<int>& failed_on(std::size_t item) const { return candidates_[item].failed_on; }

 private:
  struct Candidate {
    bool settled = false;
    int copies = 0;                  // requests in flight holding it
    std::vector<int> failed_on;      // ranks it threw on
  };
  struct Request {
    std::size_t worker = 0;
    std::vector<std::size_t> items;
    bool copied = false;             // a copy went to an idle worker (or this is one)
  };

  bool threw_on(std::size_t item, std::size_t w) const;
  Assignment send(std::size_t w, Request request, bool copy);
  Decision decide(std::size_t item, std::size_t w, bool threw);

  std::vector<int> ranks_;
  int in_flight_, max_attempts_;
  std::uint64_t next_request_ = 1;
  std::vector<Candidate> candidates_;
  std::size_t unsettled_ = 0;
  std::deque<std::size_t> pending_;
  std::unordered_map<std::uint64_t, Request> requests_;
  std::unordered_map<std::uint64_t, std::size_t> late_;   // request id -> worker
  std::vector<int> outstanding_;                           // requests held, late ones included
};

}  // namespace springbok::master
