#include "master/mpi_evaluator.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <unordered_map>
#include <utility>

#include <spdlog/spdlog.h>

#include "core/batch.hpp"
#include "core/lane_kernel.hpp"
#include "evolution/config_hash.hpp"
#include "master/request_size.hpp"
#include "proto/codec.hpp"

namespace springbok::master {

namespace {

// with no time limit to watch (no estimate yet, nothing out): wait for whatever comes
constexpr std::chrono::hours kPatience{24 * 365};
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
      config_hash_(config_hash(config)),
      options_(options),
      schedule_(workers, options.in_flight, options.max_attempts),
      watch_(workers.size(), config.workers, WatchClock::now()) {
  if (workers.empty()) throw std::invalid_argument("MpiEvaluator needs at least one worker");
  const std::vector<char> setup = proto::encode(proto::Setup{config_hash_, evaluation_config(config_)});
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
        w.threads = std::max(1, r.threads), w.host = r.host, w.simd = r.simd, w.lanes = lanes_of(r.simd),
        w.pid = r.pid;
    ++ready;
  }
  total_.workers = static_cast<int>(workers_.size());
  for (const WorkerInfo& w : workers_) threads_ += w.threads;
  total_.threads = threads_;
  clock_ = SpanClock();
  interval_traffic_start_ = endpoint_.traffic();
  watch_ = HangWatch(workers_.size(), config_.workers, WatchClock::now());   // from the end of the setup too
}

std::size_t MpiEvaluator::pack_size(const WorkerInfo& worker) const {
  return request_size({workers_.size(), options_.in_flight, options_.target_request_s, seconds_per_candidate_},
                      worker.threads, worker.lanes, slots_.size());
}

std::vector<IndividualId> MpiEvaluator::largest_first(std::span<const Candidate> batch) const {
  // every robot of a run is simulated for the same time: a step's cost is its cost
  std::vector<std::pair<double, IndividualId>> sized;  // (cost, id)
  for (const Candidate& c : batch) {
    double size = 0;
    try {
      const ModelSpec spec = space_->decode(c.genome);
      size = step_cost(spec.springs.size(), spec.masses.size());
    } catch (const std::exception&) {
      // the worker will say what is wrong with it
    }
    sized.push_back({size, c.id});
  }
  std::stable_sort(sized.begin(), sized.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<IndividualId> order;
  for (const auto& [size, id] : sized) order.push_back(id);
  return order;
}

proto::EvaluationRequest MpiEvaluator::request_for(const Assignment& a) const {
  proto::EvaluationRequest request;
  request.config_hash = config_hash_;
  request.request_id = a.request_id;
  request.kind = config_.genome.kind;
  request.fitness = config_.fitness;
  for (const IndividualId id : a.ids) {
    const Slot& slot = slots_.at(id);
    request.candidates.push_back({id, batches_.at(slot.tag).candidates[slot.index].genome});
  }
  return request;
}

void MpiEvaluator::send(std::size_t w, const Assignment& a) {
  endpoint_.send(workers_[w].rank, proto::encode(request_for(a)));
  watch_.sent(w, a.request_id, a.ids.size(), WatchClock::now());
  ++interval_.requests;
  if (a.copy) ++interval_.copies;
}

void MpiEvaluator::send_work() {
  // a silent worker gets nothing until it answers
  for (std::size_t w = 0; w < workers_.size() && schedule_.pending(); ++w)
    while (!watch_.hung(w) && schedule_.outstanding(w) < schedule_.in_flight_limit() && schedule_.pending())
      if (auto a = schedule_.next_request(w, pack_size(workers_[w])))
        send(w, *a);
      else
        break;   // what is pending has thrown on this worker
  if (schedule_.pending()) return;
  for (std::size_t w = 0; w < workers_.size(); ++w)
    while (!watch_.hung(w))
      if (auto a = schedule_.next_copy(w))
        send(w, *a);
      else
        break;
}

void MpiEvaluator::take_from_silent() {
  for (const Overdue& o : watch_.take_overdue(WatchClock::now(), seconds_per_candidate_)) {
    const std::size_t copied = schedule_.take_back(o.worker);
    spdlog::warn("rank {} is silent: it has held request {} ({} candidate{}) for {:.1f} s, past its limit of "
                 "{:.1f} s; the {} request(s) it holds go to other workers, and it gets no more work until it answers",
                 workers_[o.worker].rank, o.request_id, o.size, o.size == 1 ? "" : "s", o.held_s, o.limit_s, copied);
    ++interval_.hung;
    interval_.hung_copies += copied;
  }
  if (watch_.all_hung()) {
    std::vector<int> ranks;
    for (const WorkerInfo& w : workers_) ranks.push_back(w.rank);
    throw WorkersSilent("every worker is silent past its time limit (ranks " + ranks_text(ranks) +
                        "): the run cannot go on");
  }
  send_work();
}

std::optional<std::pair<std::size_t, proto::EvaluationResult>> MpiEvaluator::next_answer() {
  for (;;) {
    const std::optional<WatchClock::time_point> due = watch_.next_deadline(seconds_per_candidate_);
    const std::optional<mpi::Frame> frame =
        endpoint_.wait(due ? std::chrono::duration<double>(*due - WatchClock::now()) : kPatience);
    if (!frame && due) {
      take_from_silent();
      return std::nullopt;
    }
    if (!frame) continue;
    const int rank = frame->peer;
    if (proto::peek_kind(frame->bytes, rank) == proto::MessageKind::failure)
      throw RankFailure(rank, proto::decode<proto::Failure>(frame->bytes, rank).what);
    const auto w = std::find_if(workers_.begin(), workers_.end(), [&](const WorkerInfo& x) { return x.rank == rank; });
    if (w == workers_.end()) throw RankFailure(rank, "rank " + std::to_string(rank) + " is not a worker of this run");
    return std::pair{static_cast<std::size_t>(w - workers_.begin()),
                     proto::decode<proto::EvaluationResult>(frame->bytes, rank)};
  }
}

void MpiEvaluator::settle(const Slot& slot, Result result) {
  Batch& batch = batches_.at(slot.tag);
  const IndividualId id = result.id;
  batch.results[slot.index] = std::move(result);
  --batch.unsettled;
  ++interval_.evaluations;
  slots_.erase(id);   // last: `slot` may be the entry itself
}

void MpiEvaluator::take(std::size_t w, const proto::EvaluationResult& answer) {
  const int rank = workers_[w].rank;
  if (watch_.answered(w, answer.request_id, WatchClock::now()))
    spdlog::warn("rank {} answered after all: it takes work again", rank);
  std::vector<AnswerItem> items;
  for (const proto::CandidateResult& r : answer.results)
    items.push_back({r.id, r.status == proto::EvaluationStatus::error});
  std::vector<Decided> decisions;
  try {
    decisions = schedule_.answer(w, answer.request_id, items);
  } catch (const ScheduleError& e) {
    throw RankFailure(e.rank(), e.what());
  }
  const bool late = std::all_of(decisions.begin(), decisions.end(),
                                [](const Decided& d) { return d.decision == Decision::superseded; });
  if (!late && !answer.results.empty()) {
    // a running mean, weighted to the recent: evaluation times drift as bodies evolve
    const double per = answer.busy_s / static_cast<double>(answer.results.size());
    seconds_per_candidate_ = seconds_per_candidate_ > 0 ? 0.8 * seconds_per_candidate_ + 0.2 * per : per;
  }
  for (std::size_t k = 0; k < decisions.size(); ++k) {
    const proto::CandidateResult& r = answer.results[k];
    switch (decisions[k].decision) {
      case Decision::superseded:
      case Decision::waiting: break;
      case Decision::retried:
        spdlog::warn("evaluating {} threw on rank {}: {}; retrying on another worker", id_name(r.id), rank, r.cause);
        ++interval_.retries;
        break;
      case Decision::gave_up:
        spdlog::error("evaluating {} threw on ranks {}: {}; it counts as invalid", id_name(r.id),
                      ranks_text(decisions[k].threw_on), r.cause);
        ++interval_.errors;
        settle(slots_.at(r.id), Result{r.id, Fitness::invalid("evaluation threw on rank " + std::to_string(rank) + ": " + r.cause),
                                       {}, static_cast<std::uint32_t>(rank)});
        break;
      case Decision::settled: {
        const EvaluationCost cost{r.steps, r.thread_s, r.lanes, r.lane_fill};
        interval_.add_evaluation(cost);
        settle(slots_.at(r.id), Result{r.id, r.fitness, cost, static_cast<std::uint32_t>(rank)});
        break;
      }
    }
  }
}

void MpiEvaluator::submit(std::uint64_t tag, std::vector<Candidate> batch) {
  if (batches_.count(tag) > 0) throw std::logic_error("MpiEvaluator::submit: batch " + std::to_string(tag) + " is in flight");
  const std::vector<IndividualId> order = largest_first(batch);
  for (std::size_t i = 0; i < batch.size(); ++i)
    if (!slots_.emplace(batch[i].id, Slot{tag, i}).second)
      throw std::logic_error("MpiEvaluator::submit: candidate " + id_name(batch[i].id) + " is in flight");
  schedule_.add(order, tag);   // the lowest tag first: the islands behind catch up
  Batch& b = batches_[tag];
  b.unsettled = batch.size();
  b.results.resize(batch.size());
  b.candidates = std::move(batch);
  send_work();
}

DoneBatch MpiEvaluator::next_done() {
  for (;;) {
    for (auto it = batches_.begin(); it != batches_.end(); ++it)
      if (it->second.unsettled == 0) {
        DoneBatch done{it->first, {}};
        for (auto& r : it->second.results) done.results.push_back(std::move(*r));
        batches_.erase(it);
        return done;
      }
    if (batches_.empty()) throw std::logic_error("MpiEvaluator::next_done with no batch submitted");
    send_work();
    if (!schedule_.in_flight()) throw std::logic_error("candidates are pending but no worker may take them");
    if (const auto got = next_answer()) take(got->first, got->second);
  }
}

std::vector<Result> MpiEvaluator::evaluate(std::span<const Candidate> batch) {
  if (!batches_.empty()) throw std::logic_error("MpiEvaluator::evaluate while batches are in flight");
  submit(0, {batch.begin(), batch.end()});
  return next_done().results;
}

void MpiEvaluator::abandon() {
  // what is out is answered later, and dropped then
  schedule_.abandon();
  batches_.clear();
  slots_.clear();
}

DispatchStats MpiEvaluator::take_interval() {
  const mpi::TrafficCounters& traffic = endpoint_.traffic();
  DispatchStats d = std::exchange(interval_, {});
  d.workers = static_cast<int>(workers_.size());
  d.threads = threads_;
  clock_.close(d);
  d.messages = (traffic.sent - interval_traffic_start_.sent) + (traffic.received - interval_traffic_start_.received);
  interval_traffic_start_ = traffic;
  total_.add(d);
  return d;
}

std::vector<int> MpiEvaluator::stop(const std::string& reason) {
  // drain: every worker answers what it holds before it is told to stop, but
  // one silent past its limit is not waited for
  abandon();
  auto waiting = [&] {
    for (std::size_t w = 0; w < workers_.size(); ++w)
      if (!watch_.hung(w) && schedule_.outstanding(w) > 0) return true;
    return false;
  };
  try {
    while (waiting())
      if (const auto got = next_answer()) take(got->first, got->second);
  } catch (const WorkersSilent&) {
    // the last of them went silent while draining: nobody is left to wait for
  }
  std::vector<int> silent;
  for (const std::size_t w : watch_.hung_workers()) silent.push_back(workers_[w].rank);
  const std::vector<char> message = proto::encode(proto::Stop{reason});
  for (const WorkerInfo& w : workers_) endpoint_.send(w.rank, message);
  // a send to a silent rank may never complete
  endpoint_.flush(silent);
  return silent;
}

}  // namespace springbok::master
