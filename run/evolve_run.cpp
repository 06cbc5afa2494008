#include "run/evolve_run.hpp"

#include <omp.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <spdlog/fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "body/genome_space.hpp"
#include "core/error_text.hpp"
#include "core/simd_target.hpp"
#include "core/scene_writer.hpp"
#include "evolution/config_file.hpp"
#include "evolution/config_hash.hpp"
#include "evolution/evolve.hpp"
#include "io/file_format.hpp"
#include "io/migrant_files.hpp"
#include "io/output_paths.hpp"
#include "io/run_file.hpp"
#include "io/run_history.hpp"
#include "master/in_process_evaluator.hpp"
#include "master/mpi_evaluator.hpp"
#include "mpi/endpoint.hpp"
#include "mpi/launcher_tasks.hpp"
#include "mpi/session.hpp"
#include "proto/codec.hpp"
#include "run/champion_scene.hpp"
#include "run/console_log.hpp"
#include "run/evolve_progress.hpp"
#include "run/evolve_summary.hpp"
#include "run/run_recorder.hpp"
#include "run/stop_signal.hpp"
#include "worker/worker.hpp"

namespace springbok {

namespace {

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "avx2 (4 doubles per register)": what the run reports of its target.
std::string describe_simd_target() {
  const SimdTarget t = default_simd_target();
  const std::size_t lanes = simd_target_lanes(t);
  return std::string(simd_target_name(t)) + " (" + std::to_string(lanes) + " double" +
         (lanes == 1 ? "" : "s") + " per register)";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void apply_overrides(const EvolveOptions& o, EvolutionConfig& c, bool resuming) {
  if (resuming && (o.seed || !o.algorithm.empty()))
    throw BadInput("--seed and --algorithm cannot change a run being resumed");
  if (o.seed) c.run.seed = *o.seed;
  if (o.generations) c.run.generations = *o.generations;
  if (o.max_evaluations) c.run.max_evaluations = *o.max_evaluations;
  if (o.threads) c.run.threads = *o.threads;
  if (!o.algorithm.empty()) {
    const std::optional<Algorithm> named = value_in(kAlgorithmNames, o.algorithm);
    if (!named)
      throw BadInput("--algorithm: unknown algorithm '" + o.algorithm + "' (" + names_in(kAlgorithmNames) + ")");
    c.algorithm.name = *named;
  }
  if (const auto problem = validate(c))
    throw BadInput((resuming ? o.resume : o.config) + " with the command-line overrides: " + problem->field + ": " +
                   problem->problem);
}

// "G/J" -> group G of J
IslandGroup parse_group(const std::string& text) {
  const auto slash = text.find('/');
  try {
    std::size_t used = 0, used_count = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const unsigned long index = std::stoul(text.substr(0, slash), &used);
    const unsigned long count = std::stoul(text.substr(slash + 1), &used_count);
    if (used != slash || used_count != text.size() - slash - 1 || text[0] == '-' || text[slash + 1] == '-')
      throw std::invalid_argument("trailing text");
    return {static_cast<std::uint32_t>(std::min<unsigned long>(index, kMaxIslands)),
            static_cast<std::uint32_t>(std::min<unsigned long>(count, kMaxIslands))};
  } catch (const std::logic_error&) {
    throw BadInput("--group: '" + text + "' is not G/J (group G of J, G from 0), e.g. 0/2");
  }
}

// A split run's job: its group and migrant folder from the command line, or,
// for a resumed run, from its run file (the command line may only repeat them).
void apply_group(const EvolveOptions& o, RunRecord& record, bool resuming) {
  const auto islands = static_cast<std::uint32_t>(record.config.run.islands);
  if (o.group.empty()) {
    if (!o.migrants.empty() || o.async_migration) throw BadInput("--migrants and --async-migration go with --group");
    return;
  }
  const IslandGroup group = parse_group(o.group);
  if (const std::string problem = check_group(group, islands); !problem.empty()) throw BadInput("--group: " + problem);
  if (resuming) {
    namespace fs = std::filesystem;
    std::error_code ignored;
    if (group.index != record.group.index || group.count != record.group.count ||
        (!o.migrants.empty() && !fs::equivalent(o.migrants, record.migrants, ignored)) ||
        o.async_migration == record.migrants_wait)
      throw BadInput("--group, --migrants and --async-migration cannot change a run being resumed (" + o.resume +
                     " is group " + std::to_string(record.group.index) + "/" + std::to_string(record.group.count) +
                     (record.migrants.empty() ? "" : ", migrants in " + record.migrants) + ")");
    return;
  }
  if (group.count > 1 && o.migrants.empty()) throw BadInput("--group needs --migrants FOLDER, shared by the jobs");
  record.group = group;
  record.migrants = o.migrants;
  record.migrants_wait = !o.async_migration;
}

// Every file the run will write, before it starts: a run's output found
// wrong after the run, or a run replaced without a word, is work lost.
void check_outputs(const EvolveOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  try {
    const std::string run = !o.out.empty() ? o.out : o.resume;
    if (!o.resume.empty() && (o.out.empty() || fs::equivalent(o.out, o.resume, ignored))) {
      // goes on in its own files: the checkpoint is replaced whole, the history appended to in place
      check_not_in_use("--resume", history_file_of(run));
    } else if (!run.empty()) {
      check_output_path({"--out", run, kRunFormat}, o.force);
      // a history is read through its run file: without one it is left from a
      // run removed, or killed before its first checkpoint (torn, maybe), and
      // is replaced unless a run still writes it
      if (fs::exists(run))
        check_output_path({"--out", history_file_of(run), kRunHistoryFormat}, o.force);
      else
        check_not_in_use("--out", history_file_of(run));
    }
    check_output_path({"--summary", o.summary});
    check_output_path({"--champion-scene", o.champion_scene});
  } catch (const OutputPathError& e) {
    throw BadInput(e.what());
  }
}

// What the run starts from: a config file, or a run file to continue.
struct Prepared {
  RunRecord record;                    // config, its source and text; the checkpoint when resuming
  Checkpoint checkpoint;               // when resuming: the archipelago and the history so far
  bool resuming = false;
  std::unique_ptr<GenomeSpace> space;
};

Prepared prepare(const EvolveOptions& o) {
  Prepared p;
  try {
    if (!o.simd.empty()) set_default_simd_target(parse_simd_target(o.simd, "--simd"));
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  // before a file is read: a run another process is writing is locked
  check_outputs(o);
  if (!o.resume.empty()) {
    if (!o.config.empty()) throw BadInput("give --config or --resume, not both: a run resumes with its own config");
    try {
      LatestRun latest = read_latest_run_file(o.resume);
      if (!latest.note.empty()) spdlog::warn("{}", latest.note);
      p.record = std::move(latest.record);
      p.checkpoint = read_checkpoint(p.record);
    } catch (const RunFileError& e) {
      throw BadInput(e.what());
    }
    p.resuming = true;
    apply_overrides(o, p.record.config, true);
    const std::uint32_t done = p.record.archipelago.generation;
    // killed between its last generation's checkpoint and the run's end, a run
    // is not complete: resumed, it does no generation and ends (summary, scene)
    if (done >= static_cast<std::uint32_t>(p.record.config.run.generations) && p.record.complete)
      throw BadInput(o.resume + ": the run has done its " + std::to_string(done) +
                     " generations; pass --generations N with N > " + std::to_string(done) + " to go on");
  } else {
    if (o.config.empty()) throw BadInput("--config or --resume is required");
    p.record.config = load_config(o.config);
    p.record.config_source = o.config;
    p.record.config_text = read_text(o.config);
    apply_overrides(o, p.record.config, false);
    p.record.run_id = config_hash(p.record.config);
  }
  apply_group(o, p.record, p.resuming);
  p.space = make_genome_space(p.record.config.genome, p.record.config.body, p.record.config.physics);
  return p;
}

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

// Where the champion's scene goes: --champion-scene, else, for a resumed run,
// where the run put it before. The run file keeps the place relative to its own
// folder, so that a run moved with its folder (from a cluster, say) finds it.
std::string champion_scene_path(const EvolveOptions& o, RunRecord& record, const std::string& run_file) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(run_file.empty() ? fs::path(".") : fs::path(run_file)).parent_path();
  std::string path = o.champion_scene;
  if (path.empty() && !record.champion_scene.empty()) path = (folder / record.champion_scene).lexically_normal().string();
  if (!run_file.empty()) record.champion_scene = path.empty() ? "" : fs::absolute(path).lexically_relative(folder).string();
  return path;
}

// A split run's exchange with the other jobs; none for a whole run.
std::unique_ptr<MigrantFolder> open_migrants(const RunRecord& record) {
  if (record.group.count <= 1) return nullptr;
  const IslandRange range = islands_of(record);
  spdlog::info("group {} of {}: islands {} to {} of {}; migrants through {} ({})", record.group.index,
               record.group.count, range.first, range.end - 1, record.config.run.islands, record.migrants,
               record.migrants_wait ? "deterministic: waiting for those owed" : "asynchronous: never waiting");
  return std::make_unique<MigrantFolder>(record.migrants, record.run_id, record.group.index, record.migrants_wait,
                                         [](const std::string& file) {
                                           spdlog::info("waiting for another job's migrants: {}", file);
                                         });
}

// What sees every generation: the log first, then the run file (if any);
// then the migrant files no checkpoint needs any more go.
class RunObservers final : public GenerationObserver {
 public:
  RunObservers(GenerationObserver& log, RunRecorder* recorder, MigrantFolder* migrants)
      : log_(log), recorder_(recorder), migrants_(migrants) {}
  void on_generation(const GenerationReport& r, const Archipelago& a) override {
    log_.on_generation(r, a);
    if (!recorder_) return;
    recorder_->on_generation(r, a);
    if (const auto done = recorder_->resumable_from(); done && migrants_) migrants_->forget_through(*done);
  }

 private:
  GenerationObserver& log_;
  RunRecorder* recorder_;
  MigrantFolder* migrants_;
};

// Rank 0's part, whatever evaluates: the GA, the log, the run file, the outputs.
int drive(const EvolveOptions& o, Prepared& p, Evaluator& evaluator,
          std::function<master::DispatchStats()> dispatch, const std::string& where) {
  const EvolutionConfig& config = p.record.config;
  spdlog::info("springbok evolve: {}, {}, {} islands x {}, {} generations, seed {}, {}{}", kind_name(config.genome),
               algorithm_name(config.algorithm), config.run.islands, config.run.population, config.run.generations,
               config.run.seed, where, p.resuming ? fmt::format(", resuming {} after generation {}", o.resume,
                                                                p.record.archipelago.generation)
                                                  : std::string());
  std::unique_ptr<RunRecorder> recorder;
  const std::string out = !o.out.empty() ? o.out : o.resume;   // a resumed run goes on writing its file
  const std::string champion_scene = champion_scene_path(o, p.record, out);
  if (!out.empty()) recorder = std::make_unique<RunRecorder>(out, p.record, o.checkpoint_every);
  // the log takes each generation's dispatch statistics before the run file
  // records the generation (RunObservers): the silent workers among them go with it
  ProgressLog log(config, [&, dispatch = std::move(dispatch)] {
    const master::DispatchStats d = dispatch();
    if (recorder) recorder->add_hung(d.hung, d.hung_copies);
    return d;
  });

  const std::unique_ptr<MigrantFolder> migrants = open_migrants(p.record);
  RunObservers observers(log, recorder.get(), migrants.get());

  // the first signal ends the run after the generation in flight, which can take minutes: say so at once
  const StopOnSignal signals("the run stops when the generation in flight ends; a second Ctrl-C stops it now");
  const auto start = std::chrono::steady_clock::now();
  const EvolutionResult result = evolve(config, *p.space, evaluator, &observers, {},
                                        p.resuming ? &p.checkpoint : nullptr,
                                        [&] { return signals.requested().load(); },
                                        {p.record.group, migrants.get()});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (recorder) {
    recorder->finish(!result.stopped);
    spdlog::info("run file {}", out);
  }

  const char* unit = fitness_unit(config.fitness);
  std::string line = "champion " + id_name(result.champion.id) + ": " + fitness_text(result.champion.fitness, unit);
  if (config.fitness.per_body_length && result.champion.fitness.valid)
    line += " (" + format("%.4f", result.champion.fitness.distance) + " m)";
  spdlog::info("{} after {} evaluations ({} invalid) in {:.1f} s", line, result.evaluations, result.invalid, wall);

  if (!champion_scene.empty()) {
    write_champion_scene(champion_scene, config, *p.space, result.champion);
    spdlog::info("champion scene {}", champion_scene);
  }
  if (result.stopped) {
    spdlog::warn("stopped by {} after generation {} of {}: {}", signal_name(signals.signal()),
                 result.history.back().generation, config.run.generations,
                 out.empty() ? "without a run file (--out) it cannot be resumed"
                             : "go on with: springbok evolve --resume " + out);
    return kExitStopped;
  }
  if (!o.summary.empty()) {
    std::ofstream summary(o.summary, std::ios::binary);
    nlohmann::json j = evolve_summary_json(config, result);
    // a split run's job: its islands only (inspect every job's run file for the whole run)
    if (p.record.group.count > 1) j["group"] = {{"index", p.record.group.index}, {"count", p.record.group.count}};
    summary << j.dump(2) << "\n";
    if (!summary) throw std::runtime_error("cannot write the summary " + o.summary);
    spdlog::info("summary {}", o.summary);
  }
  return 0;
}

int run_alone(const EvolveOptions& o) {
  Prepared p;
  try {
    p = prepare(o);
  } catch (const std::exception& e) {
    spdlog::error("springbok evolve: {}", error_text(e));
    return 2;
  }
  try {
    const EvolutionConfig& c = p.record.config;
    const int threads = c.run.threads > 0 ? c.run.threads : omp_get_max_threads();
    master::InProcessEvaluator evaluator(*p.space, c.fitness, {.threads = c.run.threads});
    return drive(o, p, evaluator, [&] { return evaluator.take_interval(); },
                 fmt::format("in-process, {} thread{}, SIMD {}", threads, threads == 1 ? "" : "s",
                             describe_simd_target()));
  } catch (const std::exception& e) {
    spdlog::error("springbok evolve: {}", error_text(e));
    return 1;
  }
}

// A stopped process (SIGSTOP) stays stopped under the SIGTERM with which
// mpirun ends a job, and Open MPI 4.1's mpirun then crashes or hangs in its
// teardown; continued, it ends as any rank does. Only those on this host can
// be reached; for a rank merely stuck, SIGCONT changes nothing.
void wake_silent(const std::vector<master::WorkerInfo>& workers, const std::vector<int>& silent,
                 const std::string& host) {
  for (const master::WorkerInfo& w : workers)
    if (w.host == host && w.pid > 0 && std::find(silent.begin(), silent.end(), w.rank) != silent.end())
      ::kill(static_cast<pid_t>(w.pid), SIGCONT);
}

int run_master(const EvolveOptions& o, const mpi::Session& session) {
  std::vector<int> workers;
  for (int r = 1; r < session.size(); ++r) workers.push_back(r);
  mpi::Endpoint endpoint(session, workers);
  Prepared p;
  try {
    p = prepare(o);
  } catch (const std::exception& e) {
    spdlog::error("springbok evolve: {}", error_text(e));
    // the workers wait for a setup: tell them instead that there is no run
    const std::vector<char> stop = proto::encode(proto::Stop{"bad input on rank 0"});
    for (const int w : workers) endpoint.send(w, stop);
    endpoint.flush();
    return 2;
  }
  try {
    master::MpiEvaluator evaluator(endpoint, workers, p.record.config);
    int threads = 0;
    std::vector<std::string> targets;  // the workers' SIMD targets, each once
    for (const auto& w : evaluator.workers()) {
      threads += w.threads;
      if (std::find(targets.begin(), targets.end(), w.simd) == targets.end()) targets.push_back(w.simd);
    }
    const int code = drive(o, p, evaluator, [&] { return evaluator.take_interval(); },
                           fmt::format("{} worker{}, {} threads, SIMD {}", workers.size(),
                                       workers.size() == 1 ? "" : "s", threads, fmt::join(targets, ", ")));
    const master::DispatchStats& t = evaluator.total();
    spdlog::info("master: {:.1f}% of a core while evaluating, {:.1f} us CPU per evaluation, {:.1f} us per message "
                 "({} messages, {} requests, {} copied to idle workers when nothing was pending, {} from workers "
                 "silent past their limit ({} reported)); worker threads {:.1f}% busy simulating",
                 t.wall_s > 0 ? 100 * t.master_cpu_s / t.wall_s : 0.0,
                 t.evaluations ? 1e6 * t.master_cpu_s / t.evaluations : 0.0,
                 t.messages ? 1e6 * t.master_cpu_s / t.messages : 0.0, t.messages, t.requests, t.copies,
                 t.hung_copies, t.hung, 100 * t.utilisation());
    const std::vector<int> silent = evaluator.stop("done");
    if (silent.empty()) return code;
    wake_silent(evaluator.workers(), silent, session.host());
    // Open MPI's MPI_Finalize waits for every rank, and a silent one may never
    // come: the run file and the outputs are written, so the job ends here
    spdlog::warn("rank{} {} never answered: the run is {}; ending the job with MPI_Abort, which stops them",
                 silent.size() == 1 ? "" : "s", fmt::join(silent, ", "),
                 code == 0 ? "complete" : "stopped with its run file up to date");
    spdlog::default_logger()->flush();
    session.abort(code);
  } catch (const master::WorkersSilent& e) {
    spdlog::error("springbok evolve: {}; the run file keeps its last checkpoint", e.what());
  } catch (const master::RankFailure& e) {
    spdlog::error("springbok evolve: rank {} failed: {}", e.rank(), e.what());
  } catch (const std::exception& e) {
    spdlog::error("springbok evolve: rank 0: {}", error_text(e));
  }
  // Ranks may be mid-evaluation or stuck; waiting for them could hang. The run
  // file holds the last checkpoint, written before this generation began.
  spdlog::default_logger()->flush();
  session.abort(1);
}

}  // namespace

int run_evolve(const EvolveOptions& o, const worker::BatchFunctionFactory& evaluate) {
  use_console_log();
  // N processes that each see a world of one (srun with no MPI plugin) would
  // each run the whole GA on the same run file: refuse before starting any
  const auto tasks = mpi::launcher_tasks();
  if (!mpi::launched_by_mpi()) {
    if (const std::string refusal = mpi::one_world_refusal(tasks, 1); !refusal.empty()) {
      spdlog::error("springbok evolve: {}", refusal);
      return 2;
    }
    return run_alone(o);
  }
  mpi::Session session;
  if (const std::string refusal = mpi::one_world_refusal(tasks, session.size()); !refusal.empty()) {
    spdlog::error("springbok evolve: {}", refusal);
    return 2;
  }
  if (session.size() == 1) return run_alone(o);
  if (session.rank() == 0) return run_master(o, session);
  // mpirun and srun pass a signal on to every rank: rank 0 decides when the job ends
  ignore_stop_signals();
  // workers log only what goes wrong, to stderr, naming their rank
  use_console_log("rank " + std::to_string(session.rank()) + ": ");
  spdlog::set_level(spdlog::level::warn);
  worker::Options options;
  options.make_batch_function = evaluate;
  if (o.threads) options.threads = *o.threads;
  options.simd = o.simd;
  return worker::serve(session, options);
}

}  // namespace springbok
