// The master's side of distributed evaluation: an Evaluator that hands a
// generation's candidates to the worker ranks and collects their results.
// Self-scheduling: each worker holds up to `in_flight` requests (the next is
// queued on the worker while it evaluates the current one) and gets a new one
// as each answer comes in, so a slow worker never holds up the others. The
// largest bodies go out first, so the generation ends on small ones. Which
// worker gets what, copies and retries: master/schedule.hpp.
// How many candidates a request holds: master/request_size.hpp. Results are
// matched to candidates by id: the outcome does not depend on which worker
// answered, or when.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "evolution/config.hpp"
#include "evolution/evaluator.hpp"
#include "evolution/genome_space.hpp"
#include "master/dispatch_stats.hpp"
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
};

class MpiEvaluator final : public Evaluator {
 public:
  // Sends every worker the run's setup and waits until each is ready.
  // Throws RankFailure when one cannot set up.
  MpiEvaluator(mpi::Endpoint& endpoint, std::vector<int> workers, const EvolutionConfig& config,
               const DispatchOptions& options = {});

  std::vector<Result> evaluate(std::span<const Candidate> batch) override;

  // Tells every worker to stop; nothing is outstanding between evaluate() calls.
  void stop(const std::string& reason);

  const DispatchStats& last() const { return last_; }     // of the last evaluate()
  const DispatchStats& total() const { return total_; }
  const std::vector<WorkerInfo>& workers() const { return workers_; }

 private:
  std::size_t pack_size(const WorkerInfo& worker, std::size_t batch_size) const;
  // the batch's indices, the largest bodies first
  std::vector<std::size_t> largest_first(std::span<const Candidate> batch) const;
  proto::EvaluationRequest request_for(const Assignment& a, std::span<const Candidate> batch) const;
  // requests, then copies, to every worker that may take one
  void send_work(std::span<const Candidate> batch);
  // the next answer and the index of the worker that sent it
  std::pair<std::size_t, proto::EvaluationResult> next_answer();
  // an answer's results into `results`, as the schedule decides
  void take(std::size_t w, const proto::EvaluationResult& answer,
            const std::unordered_map<IndividualId, std::size_t>& index_of, std::vector<std::optional<Result>>& results);

  mpi::Endpoint& endpoint_;
  std::vector<WorkerInfo> workers_;
  EvolutionConfig config_;
  std::unique_ptr<GenomeSpace> space_;   // to size the bodies before they are sent
  std::uint64_t config_hash_ = 0;
  DispatchOptions options_;
  Schedule schedule_;
  int threads_ = 0;                      // the workers' threads, summed
  double seconds_per_candidate_ = 0.0;   // running estimate from the workers' busy times
  DispatchStats last_, total_;
};

}  // namespace springbok::master
