#include "run/evolve_progress.hpp"

#include <cmath>
#include <cstdio>

#include <spdlog/spdlog.h>

namespace springbok {

std::string duration_text(double seconds) {
  const long s = std::lround(seconds);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buffer;
}

ProgressLog::ProgressLog(const EvolutionConfig& config, std::function<master::DispatchStats()> dispatch)
    : config_(config), dispatch_(std::move(dispatch)), unit_(config.fitness.per_body_length ? "BL" : "m") {}

void ProgressLog::on_generation(const GenerationReport& report, const Archipelago&) {
  const master::DispatchStats d = dispatch_();
  if (report.generation > 0) stepping_s_ += d.wall_s, ++stepped_;
  const int total = config_.run.generations;
  const double per_generation = stepped_ > 0 ? stepping_s_ / stepped_ : d.wall_s;
  const double eta = per_generation * std::max(0, total - static_cast<int>(report.generation));
  std::uint64_t invalid = 0;
  for (const auto& s : report.islands) invalid += s.invalid;
  const double rate = d.wall_s > 0 ? static_cast<double>(d.evaluations) / d.wall_s : 0.0;
  // busy: the share of the simulating threads' time spent simulating
  std::string workers;
  if (d.workers > 0) workers = fmt::format("  {} worker{},", d.workers, d.workers == 1 ? "" : "s");
  if (d.threads > 0)
    workers += fmt::format("{}{} thread{} {:.0f}% busy", workers.empty() ? "  " : " ", d.threads,
                           d.threads == 1 ? "" : "s", 100 * d.utilisation());
  const std::string lanes = fmt::format("  side by side {:.0f}% ({:.0f}% full)", 100 * d.side_by_side_share(),
                                        100 * d.mean_lane_fill());
  spdlog::info("gen {}/{}  {} evaluations  {:.1f} eval/s{}{}  eval p50 {:.1f} ms p95 {:.1f} ms  invalid {}  ETA {}",
               report.generation, total, d.evaluations, rate, workers, lanes, 1e3 * d.evaluation_quantile(0.5),
               1e3 * d.evaluation_quantile(0.95), invalid, duration_text(eta));
  for (const auto& s : report.islands)
    spdlog::info("gen {}/{}  island {}  best {} ({})  mean {}  diversity {:.3f}  invalid {}/{}", report.generation,
                 total, s.island, fitness_text(s.best, unit_), id_name(s.best_id),
                 s.mean ? fmt::format("{:.4f} {}", *s.mean, unit_) : std::string("-"), s.diversity, s.invalid,
                 s.evaluations);
  constexpr std::uint64_t kShown = 3;
  std::uint64_t shown = 0;
  for (const EvaluationRecord& e : report.evaluations)
    if (!e.individual.fitness.valid && shown++ < kShown)
      spdlog::info("  invalid {}: {}", id_name(e.individual.id), e.individual.fitness.cause);
  if (invalid > kShown) spdlog::info("  ... and {} more invalid", invalid - kShown);
  for (const auto& m : report.migrations)
    spdlog::info("  migrant {} ({}) island {} -> {}, replacing {}", id_name(m.id), fitness_text(m.fitness, unit_),
                 m.from, m.to, id_name(m.replaced));
}

}  // namespace springbok
