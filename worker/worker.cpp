#include "worker/worker.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <exception>
#include <memory>

#include "body/genome_space.hpp"
#include "core/error_text.hpp"
#include "core/simd_target.hpp"
#include "mpi/endpoint.hpp"
#include "mpi/session.hpp"
#include "proto/codec.hpp"

namespace springbok::worker {

namespace {

constexpr int kMaster = 0;
// the master sends work or stop; a silence this long is the master's problem to report
constexpr std::chrono::hours kPatience{24 * 365};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What serve() keeps while it runs.
struct Run {
  std::uint64_t config_hash = 0;
  GenomeKind kind = GenomeKind::gait;
  BatchFunction evaluate;
};

proto::EvaluationResult evaluate(const proto::EvaluationRequest& request, const Run& run, int rank) {
  const auto start = std::chrono::steady_clock::now();
  proto::EvaluationResult answer;
  answer.request_id = request.request_id;
  answer.worker_rank = rank;
  std::vector<Candidate> batch;
  batch.reserve(request.candidates.size());
  for (const auto& c : request.candidates) batch.push_back({c.id, c.genome});

  std::string error;
  std::vector<Result> results;
  try {
    results = run.evaluate(batch);
    if (results.size() != batch.size())
      error = "the evaluator returned " + std::to_string(results.size()) + " results for " +
              std::to_string(batch.size()) + " candidates";
  } catch (const std::exception& e) {
    error = error_text(e);
  } catch (...) {
    error = "an exception that is not a std::exception";
  }
  for (std::size_t i = 0; i < batch.size(); ++i) {
    proto::CandidateResult r;
    r.id = batch[i].id;
    if (!error.empty()) {
      r.status = proto::EvaluationStatus::error;
      r.cause = error;
    } else {
      r.id = results[i].id;
      r.fitness = results[i].fitness;
      r.status = r.fitness.valid ? proto::EvaluationStatus::ok : proto::EvaluationStatus::invalid;
      r.cause = r.fitness.cause;
      r.steps = results[i].cost.steps;
      r.thread_s = results[i].cost.thread_s;
      r.lanes = results[i].cost.lanes;
      r.lane_fill = results[i].cost.lane_fill;
    }
    answer.results.push_back(std::move(r));
  }
  answer.busy_s = seconds_since(start);
  return answer;
}

}  // namespace

BatchFunctionFactory simulate_batches() {
  return [](const EvaluationConfig& config, int) -> BatchFunction {
    auto space = std::shared_ptr<GenomeSpace>(make_genome_space(config.genome, config.body, config.physics));
    auto evaluator =
        std::make_shared<LocalEvaluator>(*space, config.fitness, BatchOptions{.threads = config.threads});
    return [space, evaluator](std::span<const Candidate> batch) { return evaluator->evaluate(batch); };
  };
}

int serve(const mpi::Session& session, const Options& options) {
  const int rank = session.rank();
  const std::string host = session.host();
  mpi::Endpoint endpoint(session, {kMaster});
  std::unique_ptr<Run> run;
  std::deque<proto::EvaluationRequest> queue;
  bool stopping = false;

  // a failure is told to the master, which ends the job; the worker waits for its stop
  auto report_failure = [&](const std::string& what) {
    endpoint.send(kMaster, proto::encode(proto::Failure{rank, what}));
    endpoint.flush();
    run.reset();
    queue.clear();
  };
  bool failed = false;

  while (!(stopping && queue.empty())) {
    // take in what has arrived; wait only when there is nothing to do
    for (;;) {
      std::optional<mpi::Frame> frame = queue.empty() || failed ? endpoint.wait(kPatience) : endpoint.poll();
      if (!frame) break;
      try {
        switch (proto::peek_kind(frame->bytes, frame->peer)) {
          case proto::MessageKind::setup: {
            auto setup = proto::decode<proto::Setup>(frame->bytes, frame->peer);
            EvaluationConfig config = setup.evaluation;
            if (options.threads > 0) config.threads = options.threads;
            if (!options.simd.empty()) set_default_simd_target(parse_simd_target(options.simd, "--simd"));
            run = std::make_unique<Run>(Run{setup.config_hash, config.genome.kind,
                                            options.make_batch_function(config, rank)});
            const int threads = config.threads > 0 ? config.threads : omp_get_max_threads();
            endpoint.send(kMaster, proto::encode(proto::Ready{
                                       setup.config_hash, threads, host,
                                       std::string(simd_target_name(default_simd_target())), getpid()}));
            break;
          }
          case proto::MessageKind::request: {
            auto request = proto::decode<proto::EvaluationRequest>(frame->bytes, frame->peer);
            if (!run) throw proto::ProtocolError("evaluation request before the setup");
            if (request.config_hash != run->config_hash || request.kind != run->kind)
              throw proto::ProtocolError("evaluation request " + std::to_string(request.request_id) +
                                         " is for another run (config hash or genome kind differs)");
            queue.push_back(std::move(request));
            break;
          }
          case proto::MessageKind::stop:
            proto::decode<proto::Stop>(frame->bytes, frame->peer);
            stopping = true;
            break;
          default:
            throw proto::ProtocolError(std::string("unexpected ") + proto::kind_name(proto::peek_kind(
                                           frame->bytes, frame->peer)) + " message from rank 0");
        }
      } catch (const std::exception& e) {
        if (!failed) report_failure("rank " + std::to_string(rank) + " (" + host + "): " + error_text(e));
        failed = true;
      }
      if (stopping) break;
    }
    if (!queue.empty() && run) {
      const proto::EvaluationResult answer = evaluate(queue.front(), *run, rank);
      queue.pop_front();
      endpoint.send(kMaster, proto::encode(answer));
    }
  }
  endpoint.flush();
  return failed ? 1 : 0;
}

}  // namespace springbok::worker
