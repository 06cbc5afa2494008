#include "master/mpi_evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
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

struct InFlight {
  std::size_t worker = 0;              // index into workers_
  std::vector<std::size_t> items;      // candidate indices
  bool copied = false;                 // a copy went to an idle worker (or this is one)
};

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
      options_(options) {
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

std::vector<Result> MpiEvaluator::evaluate(std::span<const Candidate> batch) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const mpi::TrafficCounters traffic_start = endpoint_.traffic();
  last_ = {};
  last_.workers = static_cast<int>(workers_.size());
  last_.threads = threads_;

  const std::size_t n = batch.size();
  std::vector<std::optional<Result>> results(n);
  std::vector<std::vector<int>> failed_on(n);        // ranks on which a candidate threw
  std::unordered_map<IndividualId, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) index_of.emplace(batch[i].id, i);
  std::deque<std::size_t> pending;
  for (const std::size_t i : largest_first(batch)) pending.push_back(i);
  std::unordered_map<std::uint64_t, InFlight> in_flight;
  std::vector<int> outstanding(workers_.size(), 0);
  for (const auto& [id, w] : late_) ++outstanding[w];
  std::vector<int> copies(n, 0);                     // requests in flight holding a candidate
  const int attempts = std::min<int>(options_.max_attempts, static_cast<int>(workers_.size()));
  std::size_t done = 0;

  auto new_request = [&] {
    proto::EvaluationRequest request;
    request.config_hash = config_hash_;
    request.request_id = next_request_++;
    request.kind = config_.genome.kind;
    request.fitness = config_.fitness;
    return request;
  };
  // sends `request` holding `flight.items` to worker w
  auto dispatch = [&](std::size_t w, const proto::EvaluationRequest& request, InFlight flight) {
    endpoint_.send(workers_[w].rank, proto::encode(request));
    ++last_.requests;
    ++outstanding[w];
    for (const std::size_t i : flight.items) ++copies[i];
    in_flight.emplace(request.request_id, std::move(flight));
  };

  auto send_work = [&](std::size_t w) {
    const WorkerInfo& worker = workers_[w];
    const std::size_t size = pack_size(worker, n);
    proto::EvaluationRequest request = new_request();
    InFlight flight{w, {}};
    // A retried candidate goes first, alone (a request that throws fails
    // every candidate in it, and the others may be innocent), and never back
    // to a worker it threw on.
    for (auto it = pending.begin(); it != pending.end() && flight.items.size() < size;) {
      const auto& tried = failed_on[*it];
      const bool retry = !tried.empty();
      if ((retry && !flight.items.empty()) || std::find(tried.begin(), tried.end(), worker.rank) != tried.end()) {
        ++it;
        continue;
      }
      request.candidates.push_back({batch[*it].id, batch[*it].genome});
      flight.items.push_back(*it);
      it = pending.erase(it);
      if (retry) break;
    }
    if (flight.items.empty()) return false;
    dispatch(w, request, std::move(flight));
    return true;
  };

  // At the end of a batch, an idle worker takes a copy of the oldest request
  // another worker still holds: whichever answers first counts (evaluations
  // are deterministic, so both answers are the same), and a slow worker does
  // not hold up the generation.
  auto copy_work = [&](std::size_t w) {
    const WorkerInfo& worker = workers_[w];
    std::uint64_t oldest = 0;
    for (const auto& [id, flight] : in_flight)
      if (!flight.copied && flight.worker != w && (oldest == 0 || id < oldest)) oldest = id;
    if (oldest == 0) return false;
    InFlight& original = in_flight.at(oldest);
    original.copied = true;
    proto::EvaluationRequest request = new_request();
    InFlight copy{w, {}, true};
    for (const std::size_t i : original.items) {
      const auto& tried = failed_on[i];
      if (results[i] || std::find(tried.begin(), tried.end(), worker.rank) != tried.end()) continue;
      request.candidates.push_back({batch[i].id, batch[i].genome});
      copy.items.push_back(i);
    }
    if (copy.items.empty()) return true;   // nothing left to copy from it; look at the next
    ++last_.copies;
    dispatch(w, request, std::move(copy));
    return true;
  };

  while (done < n) {
    for (std::size_t w = 0; w < workers_.size(); ++w)
      while (outstanding[w] < options_.in_flight && !pending.empty() && send_work(w)) {
      }
    if (pending.empty())
      for (std::size_t w = 0; w < workers_.size(); ++w)
        while (outstanding[w] == 0 && copy_work(w)) {
        }
    if (in_flight.empty())
      throw std::logic_error("candidates are pending but no worker may take them");

    const std::optional<mpi::Frame> frame = endpoint_.wait(kPatience);
    if (!frame) continue;
    const int rank = frame->peer;
    const proto::MessageKind kind = proto::peek_kind(frame->bytes, rank);
    if (kind == proto::MessageKind::failure)
      throw RankFailure(rank, proto::decode<proto::Failure>(frame->bytes, rank).what);
    const auto answer = proto::decode<proto::EvaluationResult>(frame->bytes, rank);
    if (const auto late = late_.find(answer.request_id); late != late_.end()) {
      --outstanding[late->second];
      take_late_answer(answer.request_id, rank);
      continue;
    }
    const auto flight = in_flight.find(answer.request_id);
    if (flight == in_flight.end() || workers_[flight->second.worker].rank != rank ||
        answer.results.size() != flight->second.items.size())
      throw RankFailure(rank, "rank " + std::to_string(rank) + " answered request " +
                                  std::to_string(answer.request_id) + ", which it was not sent");
    --outstanding[flight->second.worker];
    if (!answer.results.empty()) {
      // a running mean, weighted to the recent: evaluation times drift as bodies evolve
      const double per = answer.busy_s / static_cast<double>(answer.results.size());
      seconds_per_candidate_ = seconds_per_candidate_ > 0 ? 0.8 * seconds_per_candidate_ + 0.2 * per : per;
    }
    for (const proto::CandidateResult& r : answer.results) {
      const auto it = index_of.find(r.id);
      if (it == index_of.end() || std::find(flight->second.items.begin(), flight->second.items.end(),
                                            it->second) == flight->second.items.end())
        throw RankFailure(rank, "rank " + std::to_string(rank) + " answered for individual " + id_name(r.id) +
                                    ", which it was not sent");
      const std::size_t i = it->second;
      --copies[i];
      if (results[i]) continue;   // the other copy answered first
      if (r.status == proto::EvaluationStatus::error) {
        failed_on[i].push_back(rank);
        if (copies[i] > 0) continue;   // a copy is still out: its answer decides
        if (static_cast<int>(failed_on[i].size()) < attempts) {
          spdlog::warn("evaluating {} threw on rank {}: {}; retrying on another worker", id_name(r.id), rank,
                       r.cause);
          ++last_.retries;
          pending.push_front(i);
          continue;
        }
        spdlog::error("evaluating {} threw on ranks {}: {}; it counts as invalid", id_name(r.id),
                      ranks_text(failed_on[i]), r.cause);
        ++last_.errors;
        results[i] = Result{r.id, Fitness::invalid("evaluation threw on rank " + std::to_string(rank) + ": " + r.cause),
                            {}, static_cast<std::uint32_t>(rank)};
      } else {
        results[i] = Result{r.id, r.fitness, {r.steps, r.thread_s, r.lanes, r.lane_fill}, static_cast<std::uint32_t>(rank)};
        last_.add_evaluation(results[i]->cost);
      }
      ++done;
    }
    in_flight.erase(flight);
  }

  // what is still out was copied and answered by another worker: its answer
  // comes later and is dropped then
  for (const auto& [id, flight] : in_flight) late_.emplace(id, flight.worker);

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

bool MpiEvaluator::take_late_answer(std::uint64_t request_id, int rank) {
  const auto late = late_.find(request_id);
  if (late == late_.end()) return false;
  if (workers_[late->second].rank != rank)
    throw RankFailure(rank, "rank " + std::to_string(rank) + " answered request " + std::to_string(request_id) +
                                ", which it was not sent");
  late_.erase(late);
  return true;
}

void MpiEvaluator::stop(const std::string& reason) {
  // drain: every worker answers what it holds before it is told to stop
  while (!late_.empty()) {
    const std::optional<mpi::Frame> frame = endpoint_.wait(kPatience);
    if (!frame) continue;
    if (proto::peek_kind(frame->bytes, frame->peer) == proto::MessageKind::failure)
      throw RankFailure(frame->peer, proto::decode<proto::Failure>(frame->bytes, frame->peer).what);
    const auto answer = proto::decode<proto::EvaluationResult>(frame->bytes, frame->peer);
    if (!take_late_answer(answer.request_id, frame->peer))
      throw RankFailure(frame->peer, "rank " + std::to_string(frame->peer) + " answered request " +
                                         std::to_string(answer.request_id) + ", which it was not sent");
  }
  const std::vector<char> message = proto::encode(proto::Stop{reason});
  for (const WorkerInfo& w : workers_) endpoint_.send(w.rank, message);
  endpoint_.flush();
}

}  // namespace springbok::master
