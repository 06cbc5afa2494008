// Which worker evaluates which candidate, as a state machine apart from MPI:
// the master's MpiEvaluator sends what it says and feeds it what comes back.
// Candidates are added batch by batch while earlier ones are still out, so a
// worker never waits for a generation to end while another has work.
//
// A candidate is pending (waiting for a worker), out (held by one request or,
// once copied, two), or settled (its result is in, or it threw on every try).
// A request is in flight until its answer comes in; one still out when the
// candidates it holds have settled (a copy that lost the race, or the
// original a copy beat) is late, and its answer is dropped when it comes.
// Events, one function each: candidates are added (add), a request is sent
// (next_request), a copy of another worker's request is sent (next_copy), a
// silent worker's candidates are taken back (take_back), an answer comes in
// (answer; a late one is dropped there, an error is retried there).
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
  std::vector<IndividualId> ids;   // the candidates it holds
  bool copy = false;
};

// One candidate's part of an answer.
struct AnswerItem {
  IndividualId id = 0;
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

struct Decided {
  Decision decision = Decision::settled;
  std::vector<int> threw_on;   // retried or gave up: the ranks it threw on so far
};

class Schedule {
 public:
  // `ranks`: the workers' ranks; each holds up to `in_flight` requests; a
  // candidate that throws is tried on up to `max_attempts` different workers.
  Schedule(std::vector<int> ranks, int in_flight, int max_attempts);

  // Candidates added, pending in the order given: behind those pending of the
  // same or a lower `priority` (lower goes first), ahead of the others.
  // Throws std::logic_error for an id the schedule still holds.
  void add(std::span<const IndividualId> ids, std::uint64_t priority = 0);

  // Request sent: up to `size` pending candidates for worker `w`, when it may
  // hold another request and one is pending that it has not thrown on. A
  // retried candidate goes alone (a request that throws fails every candidate
  // in it, and the others may be innocent), and never back to a worker it
  // threw on.
  std::optional<Assignment> next_request(std::size_t w, std::size_t size);

  // Copy sent: when nothing is pending, an idle worker `w` takes a copy of the
  // oldest request another worker holds; whichever answers first counts
  // (evaluations are deterministic). nullopt when there is none to copy.
  std::optional<Assignment> next_copy(std::size_t w);

  // Worker `w` is silent (master/hang_watch.hpp): the unsettled candidates of
  // the requests it holds go pending again, ahead of the others, for the
  // other workers (the caller sends `w` nothing until it answers); its
  // requests stay in flight, and whichever answer comes first counts. Returns
  // how many of its requests are now left to others (copied by idle workers
  // before, or taken back here), each counted once.
  std::size_t take_back(std::size_t w);

  // Answer in, from worker `w` to `request_id`: the decision for each of its
  // items, in their order; every item superseded for a late answer. Throws
  // ScheduleError when it does not fit what was sent.
  std::vector<Decided> answer(std::size_t w, std::uint64_t request_id, std::span<const AnswerItem> items);

  // The candidates no longer wanted (the run stops): the pending ones are
  // dropped, and the answers of those out will be superseded.
  void abandon();

  bool pending() const { return !pending_.empty(); }
  bool in_flight() const { return !requests_.empty(); }
  int outstanding(std::size_t w) const { return outstanding_[w]; }
  int in_flight_limit() const { return in_flight_; }

 private:
  struct Candidate {
    std::uint64_t priority = 0;
    bool settled = false;
    int copies = 0;                  // requests in flight holding it
    bool taken_back = false;         // pending again while a silent worker holds it
    std::vector<int> failed_on;      // ranks it threw on
  };
  struct Request {
    std::size_t worker = 0;
    std::vector<IndividualId> ids;
    bool copied = false;             // a copy went to an idle worker (or this is one)
    bool taken_back = false;         // its worker went silent
  };

  bool threw_on(IndividualId id, std::size_t w) const;
  Assignment send(std::size_t w, Request request, bool copy);
  Decided decide(IndividualId id, std::size_t w, bool threw);

  std::vector<int> ranks_;
  int in_flight_, max_attempts_;
  std::uint64_t next_request_ = 1;
  // held until settled and out of every request
  std::unordered_map<IndividualId, Candidate> candidates_;
  std::deque<IndividualId> pending_;
  std::unordered_map<std::uint64_t, Request> requests_;    // in flight, late ones included
  std::vector<int> outstanding_;                           // requests held, late ones included
};

}  // namespace springbok::master
