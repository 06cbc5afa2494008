#include "cli/evolve_command.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "cli/evolve_summary.hpp"
#include "core/scene_writer.hpp"
#include "evolution/archipelago.hpp"
#include "evolution/config_file.hpp"
#include "evolution/evaluator.hpp"
#include "evolution/genome_space.hpp"

namespace springbok {

namespace {

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void apply_overrides(const EvolveOptions& o, EvolutionConfig& c) {
  if (o.seed) c.run.seed = *o.seed;
  if (o.generations) c.run.generations = *o.generations;
  if (o.max_evaluations) c.run.max_evaluations = *o.max_evaluations;
  if (o.threads) c.run.threads = *o.threads;
  if (!o.algorithm.empty()) {
    if (o.algorithm == "ga")
      c.algorithm.name = Algorithm::ga;
    else if (o.algorithm == "hill_climber")
      c.algorithm.name = Algorithm::hill_climber;
    else if (o.algorithm == "random_search")
      c.algorithm.name = Algorithm::random_search;
    else
      throw BadInput("--algorithm: unknown algorithm '" + o.algorithm + "' (ga, hill_climber, random_search)");
  }
  if (const auto problem = validate(c))
    throw BadInput(o.config + " with the command-line overrides: " + problem->field + ": " + problem->problem);
}

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

std::string fitness_text(const Fitness& f, const char* unit) {
  return f.valid ? format("%.4f", f.value) + " " + unit : std::string("invalid");
}

std::string duration_text(double seconds) {
  const long s = std::lround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

// One line per island per generation, and the invalid individuals (a few).
class ProgressLog final : public GenerationObserver {
 public:
  ProgressLog(const EvolutionConfig& c) : config_(c), unit_(c.fitness.per_body_length ? "BL" : "m") {}

  void on_generation(const GenerationReport& report, const Archipelago&) override {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    if (report.generation > 0) stepping_ += seconds;
    const int total = config_.run.generations;
    const double per_generation = report.generation > 0 ? stepping_ / report.generation : seconds;
    const double eta = per_generation * (total - static_cast<int>(report.generation));
    // the islands are evaluated as one batch: the rate is the batch's
    std::uint64_t evaluations = 0;
    for (const auto& s : report.islands) evaluations += s.evaluations;
    const double rate = seconds > 0 ? evaluations / seconds : 0.0;
    for (const auto& s : report.islands) {
      std::cout << "gen " << report.generation << "/" << total << "  island " << s.island << "  best "
                << fitness_text(s.best, unit_) << " (" << id_name(s.best_id) << ")  mean "
                << (s.mean ? format("%.4f", *s.mean) + " " + unit_ : std::string("-")) << "  diversity "
                << format("%.3f", s.diversity) << "  invalid " << s.invalid << "/" << s.evaluations << "  "
                << format("%.1f", rate) << " eval/s  ETA "
                << duration_text(eta) << "\n";
    }
    constexpr std::size_t kShown = 3;
    for (std::size_t i = 0; i < report.invalid.size() && i < kShown; ++i)
      std::cout << "  invalid " << id_name(report.invalid[i].id) << ": " << report.invalid[i].cause << "\n";
    if (report.invalid.size() > kShown) std::cout << "  ... and " << report.invalid.size() - kShown << " more invalid\n";
    for (const auto& m : report.migrations)
      std::cout << "  migrant " << id_name(m.id) << " (" << fitness_text(m.fitness, unit_) << ") island " << m.from
                << " -> " << m.to << ", replacing " << id_name(m.replaced) << "\n";
    std::cout.flush();
  }

 private:
  const EvolutionConfig& config_;
  const char* unit_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  double stepping_ = 0.0;
};

// The champion's robot as a scene: its settle and measured phases in one run,
// with breathing ramping in over the settle time as during evaluation.
void write_champion_scene(const std::string& path, const EvolutionConfig& config,
                          const GenomeSpace& space, const Individual& champion) {
  ModelSpec spec = space.decode(champion.genome);
  spec.sim.duration = config.fitness.settle + config.fitness.duration;
  spec.sim.breathing_ramp = config.fitness.settle;
  const std::string description =
      "champion " + id_name(champion.id) + " of seed " + std::to_string(config.run.seed) + ": " +
      fitness_text(champion.fitness, config.fitness.per_body_length ? "body lengths" : "m") +
      " measured from t = " + format("%g", config.fitness.settle) + " s";
  std::ofstream out(path, std::ios::binary);
  out << write_scene(spec, "champion", description);
  if (!out) throw std::runtime_error("cannot write the champion scene " + path);
}

}  // namespace

int run_evolve(const EvolveOptions& o) {
  EvolutionConfig config;
  std::unique_ptr<GenomeSpace> space;
  try {
    config = load_config(o.config);
    apply_overrides(o, config);
    space = make_genome_space(config.genome, config.body, config.physics);
  } catch (const std::exception& e) {
    std::cerr << "springbok evolve: " << e.what() << "\n";
    return 2;
  }

  try {
    const int threads = config.run.threads > 0 ? config.run.threads : omp_get_max_threads();
    std::cout << "springbok evolve: " << kind_name(config.genome) << ", " << algorithm_name(config.algorithm) << ", "
              << config.run.islands << " islands x " << config.run.population << ", " << config.run.generations
              << " generations, seed " << config.run.seed << ", " << threads << " thread" << (threads == 1 ? "" : "s")
              << "\n";
    LocalEvaluator evaluator(*space, config.fitness, {config.run.threads, 10000});
    ProgressLog log(config);
    const auto start = std::chrono::steady_clock::now();
    const EvolutionResult result = evolve(config, *space, evaluator, &log);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const char* unit = config.fitness.per_body_length ? "body lengths" : "m";
    std::cout << "champion " << id_name(result.champion.id) << ": " << fitness_text(result.champion.fitness, unit);
    if (config.fitness.per_body_length && result.champion.fitness.valid)
      std::cout << " (" << format("%.4f", result.champion.fitness.distance) << " m)";
    std::cout << " after " << result.evaluations << " evaluations (" << result.invalid << " invalid) in "
              << format("%.1f", wall) << " s\n";

    if (!o.champion_scene.empty()) {
      write_champion_scene(o.champion_scene, config, *space, result.champion);
      std::cout << "champion scene " << o.champion_scene << "\n";
    }
    if (!o.summary.empty()) {
      std::ofstream out(o.summary, std::ios::binary);
      out << evolve_summary_json(config, result).dump(2) << "\n";
      if (!out) throw std::runtime_error("cannot write the summary " + o.summary);
      std::cout << "summary " << o.summary << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "springbok evolve: " << e.what() << "\n";
    return 1;
  }
}

void add_evolve_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EvolveOptions>();
  CLI::App* cmd = app.add_subcommand("evolve", "Evolve robots as a run config says (see docs/EVOLUTION.md)");
  cmd->add_option("--config", options->config, "Run config TOML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--seed", options->seed, "Override run.seed");
  cmd->add_option("--generations", options->generations, "Override run.generations")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-evaluations", options->max_evaluations,
                  "Override run.max_evaluations: stop before a generation would pass it (0: no cap)");
  cmd->add_option("--threads", options->threads, "Override run.threads (0: OpenMP's default)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--algorithm", options->algorithm, "Override algorithm.name (ga, hill_climber, random_search)");
  cmd->add_option("--summary", options->summary, "Write a JSON summary of the run (no timings)");
  cmd->add_option("--champion-scene", options->champion_scene,
                  "Write the champion as a scene file, to simulate, view or render");
  cmd->callback([options, &exit_code] { exit_code = run_evolve(*options); });
}

}  // namespace springbok
