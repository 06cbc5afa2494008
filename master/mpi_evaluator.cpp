#include "master/mpi_evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <unordered_map>

#include <spdlog/spdlog.h>

#include "core/batch.hpp"
#include "core/lane_kernel.hpp"
#include "master/request_size.hpp"
#include "proto/codec.hpp"

namespace springbok::master {

namespace {

constexpr std::chrono::hours kPatience{24 * 365};     // evaluations have no time limit
constexpr std::chrono::minutes kSetupPatience{10};    // building a genome space is quick

// The widest register of robots a worker's SIMD target steps; 1 for a target
// this binary does not know.
std::size_t lanes_of(const std::string& simd) {
  try {
    return lane_kernels(parse_simd_target(simd, "a worker's SIMD target")).max_width;
  } catch (const std::exception&) {
    return 1;
  }
}

std::string ranks_text(const std::vector<int>& ranks) {
  std::string text;
  for (const int r : ranks) text += (text.empty() ? "" : ", ") + std::to_string(r);
  return text;
}

}  // namespace

MpiEvaluator::MpiEvaluator(mpi::Endpoint& endpoint, std::vector<int> workers, const EvolutionConfig& config,
                           const DispatchOptions& options)
    : endpoint_(endpoint),
      config_(config),
      space_(make_genome_space(config.genome, config.body, config.physics)),
      config_hash_(proto::config_hash(config)),
      options_(options),
      schedule_(workers, options.in_flight, options.max_attempts) {
  if (workers.empty()) throw std::invalid_argument("MpiEvaluator needs at least one worker");
  const std::vector<char> setup = proto::encode(proto::Setup{config_hash_, config_});
  for (const int rank : workers) {
    endpoint_.send(rank, setup);
    workers_.push_back({rank, 1, "", ""});
  }
  std::size_t ready = 0;
  while (ready < workers_.size()) {
    const std::optional<mpi::Frame> frame = endpoint_.wait(kSetupPatience);
    if (!frame) throw RankFailure(0, "workers did not report ready within 10 minutes of the setup");
    const proto::MessageKind kind = proto::peek_kind(frame->bytes, frame->peer);
    if (kind == proto::MessageKind::failure)
      throw RankFailure(frame->peer, proto::decode<proto::Failure>(frame->bytes, frame->peer).what);
    const auto r = proto::decode<proto::Ready>(frame->bytes, frame->peer);
    if (r.config_hash != config_hash_)
      throw RankFailure(frame->peer, "rank " + std::to_string(frame->peer) + " set up another config");
    for (WorkerInfo& w : workers_)
      if (w.rank == frame->peer)
        w.threads = std::max(1, r.threads), w.host = r.host, w.simd = r.simd, w.lanes = lanes_of(r.simd);
    ++ready;
  }
  total_.workers = last_.workers = static_cast<int>(workers_.size());
  for (const WorkerInfo& w : workers_) threads_ += w.threads;
  total_.threads = threads_;
}

std::size_t MpiEvaluator::pack_size(const WorkerInfo& worker, std::size_t batch_size) const {
  return request_size({workers_.size(), options_.in_flight, options_.target_request_s, seconds_per_candidate_},
                      worker.threads, worker.lanes, batch_size);
}

std::vector<std::size_t> MpiEvaluator::largest_first(std::span<const Candidate> batch) const {
  // every robot of a run is simulated for the same time: a step's cost is its cost
  std::vector<std::pair<double, std::size_t>> sized;  // (cost, index)
  for (std::size_t i = 0; i < batch.size(); ++i) {
    double size = 0;
    try {
      const ModelSpec spec = space_->decode(batch[i].genome);
      size = step_cost(spec.springs.size(), spec.masses.size());
    } catch (const std::exception&) {
      // the worker will say what is wrong with it
    }
    sized.push_back({size, i});
  }
  std::stable_sort(sized.begin(), sized.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::size_t> order;
  for (const auto& [size, i] : sized) order.push_back(i);
  return order;
}

proto::EvaluationRequest MpiEvaluator::request_for(const Assignment& a, std::span<const Candidate> batch) const {
  proto::EvaluationRequest request;
  request.config_hash = config_hash_;
  request.request_id = a.request_id;
  request.kind = config_.genome.kind;
  request.fitness = config_.fitness;
  for (const std::size_t i : a.items) request.candidates.push_back({batch[i].id, batch[i].genome});
  return request;
}

void MpiEvaluator::send_work(std::span<const Candidate> batch) {
  for (std::size_t w = 0; w < workers_.size() && schedule_.pending(); ++w)
    while (schedule_.outstanding(w) < schedule_.in_flight_limit() && schedule_.pending())
      if (auto a = schedule_.next_request(w, pack_size(workers_[w], batch.size()))) {
        endpoint_.send(workers_[w].rank, proto::encode(request_for(*a, batch)));
        ++last_.requests;
      } else {
        break;   // what is pending has thrown on this worker
      }
  if (schedule_.pending()) return;
  for (std::size_t w = 0; w < workers_.size(); ++w)
    while (auto a = schedule_.next_copy(w)) {
      endpoint_.send(workers_[w].rank, proto::encode(request_for(*a, batch)));
      ++last_.requests;
      ++last_.copies;
    }
}

std::pair<std::size_t, proto::EvaluationResult> MpiEvaluator::next_answer() {
  for (;;) {
    const std::optional<mpi::Frame> frame = endpoint_.wait(kPatience);
    if (!frame) continue;
    const int rank = frame->peer;
    if (proto::peek_kind(frame->bytes, rank) == proto::MessageKind::failure)
      throw RankFailure(rank, proto::decode<proto::Failure>(frame->bytes, rank).what);
    const auto w = std::find_if(workers_.begin(), workers_.end(), [&](const WorkerInfo& x) { return x.rank == rank; });
    if (w == workers_.end()) throw RankFailure(rank, "rank " + std::to_string(rank) + " is not a worker of this run");
    return {static_cast<std::size_t>(w - workers_.begin()), proto::decode<proto::EvaluationResult>(frame->bytes, rank)};
  }
}

void MpiEvaluator::take(std::size_t w, const proto::EvaluationResult& answer,
                        const std::unordered_map<IndividualId, std::size_t>& index_of,
                        std::vector<std::optional<Result>>& results) {
  const int rank = workers_[w].rank;
  std::vector<AnswerItem> items;
  if (!schedule_.late(answer.request_id))   // else its candidates are of an earlier batch: dropped below
    for (const proto::CandidateResult& r : answer.results) {
      const auto it = index_of.find(r.id);
      if (it == index_of.end())
        throw RankFailure(rank, "rank " + std::to_string(rank) + " answered for individual " + id_name(r.id) +
                                    ", which it was not sent");
      items.push_back({it->second, r.status == proto::EvaluationStatus::error});
    }
  std::vector<Decision> decisions;
  try {
    decisions = schedule_.answer(w, answer.request_id, items);
  } catch (const ScheduleError& e) {
    throw RankFailure(e.rank(), e.what());
  }
  if (decisions.empty()) return;   // a late answer
  if (!answer.results.empty()) {
    // a running mean, weighted to the recent: evaluation times drift as bodies evolve
    const double per = answer.busy_s / static_cast<double>(answer.results.size());
    seconds_per_candidate_ = seconds_per_candidate_ > 0 ? 0.8 * seconds_per_candidate_ + 0.2 * per : per;
  }
  for (std::size_t k = 0; k < decisions.size(); ++k) {
    const proto::CandidateResult& r = answer.results[k];
    const std::size_t i = items[k].item;
    switch (decisions[k]) {
      case Decision::superseded:
      case Decision::waiting: break;
      case Decision::retried:
        spdlog::warn("evaluating {} threw on rank {}: {}; retrying on another worker", id_name(r.id), rank, r.cause);
        ++last_.retries;
        break;
      case Decision::gave_up:
        spdlog::error("evaluating {} threw on ranks {}: {}; it counts as invalid", id_name(r.id),
                      ranks_text(schedule_.failed_on(i)), r.cause);
        ++last_.errors;
        results[i] = Result{r.id, Fitness::invalid("evaluation threw on rank " + std::to_string(rank) + ": " + r.cause),
                            {}, static_cast<std::uint32_t>(rank)};
        break;
      case Decision::settled:
        results[i] = Result{r.id, r.fitness, {r.steps, r.thread_s, r.lanes, r.lane_fill}, static_cast<std::uint32_t>(rank)};
        last_.add_evaluation(results[i]->cost);
        break;
    }
  }
}

std::vector<Result> MpiEvaluator::evaluate(std::span<const Candidate> batch) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const mpi::TrafficCounters traffic_start = endpoint_.traffic();
  last_ = {};
  last_.workers = static_cast<int>(workers_.size());
  last_.threads = threads_;

  const std::size_t n = batch.size();
  std::vector<std::optional<Result>> results(n);
  std::unordered_map<IndividualId, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) index_of.emplace(batch[i].id, i);
  schedule_.begin(n, largest_first(batch));
  while (!schedule_.settled()) {
    send_work(batch);
    if (!schedule_.in_flight()) throw std::logic_error("candidates are pending but no worker may take them");
    const auto [w, answer] = next_answer();
    take(w, answer, index_of, results);
  }
  // what is still out was copied and answered by another worker: its answer
  // comes later and is dropped then
  schedule_.end();

  last_.evaluations = n;
  last_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  last_.master_cpu_s = process_cpu_seconds() - cpu_start;
  last_.messages = (endpoint_.traffic().sent - traffic_start.sent) +
                   (endpoint_.traffic().received - traffic_start.received);
  total_.add(last_);
  std::vector<Result> out;
  out.reserve(n);
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

void MpiEvaluator::stop(const std::string& reason) {
  // drain: every worker answers what it holds before it is told to stop
  while (schedule_.has_late()) {
    const auto [w, answer] = next_answer();
    try {
      if (!schedule_.answer(w, answer.request_id, {}).empty()) throw std::logic_error("an answer in flight at stop");
    } catch (const ScheduleError& e) {
      throw RankFailure(e.rank(), e.what());
    }
  }
  const std::vector<char> message = proto::encode(proto::Stop{reason});
  for (const WorkerInfo& w : workers_) endpoint_.send(w.rank, message);
  endpoint_.flush();
}

}  // namespace springbok::master
