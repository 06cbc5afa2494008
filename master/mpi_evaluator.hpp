// The master's side of distributed evaluation: an Evaluator that hands the
// islands' batches to the worker ranks as they are submitted and collects
// their results; any worker takes work from any batch. Self-scheduling: each
// worker holds up to `in_flight` requests (the next is queued on the worker
// while it evaluates the current one) and gets a new one as each answer comes
// in, so a slow worker never holds up the others. Within a batch the largest
// bodies go out first, so it ends on small ones. Which worker gets what,
// copies and retries: master/schedule.hpp. A worker silent past its time
// limit (master/hang_watch.hpp) is reported, gets no more work until it
// answers, and what it holds goes to the others.
// How many candidates a request holds: master/request_size.hpp. Results are
// matched to candidates by id: the outcome does not depend on which worker
// answered, or when.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "body/evaluator.hpp"
#include "body/genome_space.hpp"
#include "evolution/config.hpp"
#include "master/dispatch_stats.hpp"
#include "master/hang_watch.hpp"
#include "master/schedule.hpp"
#include "mpi/endpoint.hpp"
#include "proto/messages.hpp"

namespace springbok::master {

// A rank reported that it cannot go on (or sent what the master cannot read).
class RankFailure : public std::runtime_error {
 public:
  RankFailure(int rank, const std::string& what) : std::runtime_error(what), rank_(rank) {}
  int rank() const { return rank_; }

 private:
  int rank_;
};

// Every worker is silent past its time limit: the run cannot go on.
class WorkersSilent : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DispatchOptions {
  int in_flight = 2;               // requests outstanding per worker
  double target_request_s = 0.05;  // pack candidates until a request takes about this long
  int max_attempts = 3;            // a candidate that throws is retried on other workers up to this many tries
};

struct WorkerInfo {
  int rank = 0;
  int threads = 1;
  std::string host;
  std::string simd;  // the SIMD target it simulates on
  std::size_t lanes = 1;  // robots its SIMD target steps side by side at most
  std::int64_t pid = 0;   // its process id on `host`
};

class MpiEvaluator final : public Evaluator {
 public:
  // Sends every worker the run's setup and waits until each is ready.
  // Throws RankFailure when one cannot set up.
  MpiEvaluator(mpi::Endpoint& endpoint, std::vector<int> workers, const EvolutionConfig& config,
               const DispatchOptions& options = {});

  // One batch on its own; nothing else may be in flight.
  std::vector<Result> evaluate(std::span<const Candidate> batch) override;
  // Sends work out at once; next_done() returns batches as their last result comes in.
  void submit(std::uint64_t tag, std::vector<Candidate> batch) override;
  DoneBatch next_done() override;
  void abandon() override;

  // Tells every worker to stop, once each has answered what it holds, except
  // those silent past their time limit: their ranks are returned, and the
  // job must be ended with MPI_Abort (MPI_Finalize would wait for them).
  std::vector<int> stop(const std::string& reason);

  // What the workers did since the last call (or since they were set up),
  // over the wall time since then; added to total().
  DispatchStats take_interval();
  const DispatchStats& total() const { return total_; }
  const std::vector<WorkerInfo>& workers() const { return workers_; }

 private:
  struct Batch {
    std::vector<Candidate> candidates;
    std::vector<std::optional<Result>> results;
    std::size_t unsettled = 0;
  };
  struct Slot {            // where an unsettled candidate is
    std::uint64_t tag = 0;
    std::size_t index = 0;
  };

  std::size_t pack_size(const WorkerInfo& worker) const;
  // the batch's ids, the largest bodies first
  std::vector<IndividualId> largest_first(std::span<const Candidate> batch) const;
  proto::EvaluationRequest request_for(const Assignment& a) const;
  void send(std::size_t w, const Assignment& a);
  // requests, then copies, to every worker that may take one
  void send_work();
  // the next answer and the index of the worker that sent it; nullopt when,
  // before one came, a worker was found silent and dealt with
  std::optional<std::pair<std::size_t, proto::EvaluationResult>> next_answer();
  // reports the workers overdue now and hands what they hold to the others;
  // throws WorkersSilent when every worker is
  void take_from_silent();
  // an answer's results into their batches, as the schedule decides
  void take(std::size_t w, const proto::EvaluationResult& answer);
  void settle(const Slot& slot, Result result);

  mpi::Endpoint& endpoint_;
  std::vector<WorkerInfo> workers_;
  EvolutionConfig config_;
  std::unique_ptr<GenomeSpace> space_;   // to size the bodies before they are sent
  std::uint64_t config_hash_ = 0;
  DispatchOptions options_;
  Schedule schedule_;
  HangWatch watch_;
  int threads_ = 0;                      // the workers' threads, summed
  double seconds_per_candidate_ = 0.0;   // running estimate from the workers' busy times
  std::map<std::uint64_t, Batch> batches_;               // submitted, not yet handed back
  std::unordered_map<IndividualId, Slot> slots_;         // their unsettled candidates
  DispatchStats interval_, total_;
  SpanClock clock_;                      // from the end of the setup
  mpi::TrafficCounters interval_traffic_start_;
};

}  // namespace springbok::master
