#include "evolution/config.hpp"

#include <cmath>
#include <sstream>

#include "evolution/individual.hpp"

namespace springbok {

EvolutionConfig default_config() {
  EvolutionConfig c;
  c.physics.sim.damping = 0.999;
  return c;
}

namespace {

std::string str(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

using Problem = std::optional<ConfigProblem>;

Problem bad(std::string field, std::string problem) { return ConfigProblem{std::move(field), std::move(problem)}; }

Problem check_int(const std::string& field, long long v, long long lo, long long hi) {
  if (v < lo || v > hi)
    return bad(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  return {};
}

Problem check_real(const std::string& field, double v, double lo, double hi, bool open_lo = false) {
  const bool ok = std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi;
  if (!ok)
    return bad(field, std::string("must be in ") + (open_lo ? "(" : "[") + str(lo) + ", " + str(hi) + "], got " + str(v));
  return {};
}

Problem check_range(const std::string& field, const Range& r, double lo, double hi, bool open_lo = false) {
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi) || r.lo > r.hi)
    return bad(field, "must be [lo, hi] with lo <= hi, got [" + str(r.lo) + ", " + str(r.hi) + "]");
  if (auto p = check_real(field, r.lo, lo, hi, open_lo)) return bad(field, "lo " + p->problem);
  if (auto p = check_real(field, r.hi, lo, hi, open_lo)) return bad(field, "hi " + p->problem);
  return {};
}

Problem check_run(const RunConfig& r) {
  if (auto p = check_int("run.generations", r.generations, 0, kMaxGenerations)) return p;
  if (auto p = check_int("run.islands", r.islands, 1, kMaxIslands)) return p;
  if (auto p = check_int("run.population", r.population, 2, 1 << 20)) return p;
  if (auto p = check_int("run.threads", r.threads, 0, 1024)) return p;
  // generation 0 evaluates every member: a smaller budget cannot be kept
  const auto first = static_cast<std::uint64_t>(r.islands) * static_cast<std::uint64_t>(r.population);
  if (r.max_evaluations > 0 && r.max_evaluations < first)
    return bad("run.max_evaluations", "must be 0 (no cap) or at least generation 0's " + std::to_string(first) +
                                          " evaluations (islands x population), got " +
                                          std::to_string(r.max_evaluations));
  return {};
}

Problem check_workers(const WorkersConfig& w) {
  if (auto p = check_real("workers.hang_after", w.hang_after, 1.0, 1e6)) return p;
  return check_real("workers.hang_floor", w.hang_floor, 0.0, 1e9, true);
}

Problem check_algorithm(const AlgorithmConfig& a, int population) {
  if (auto p = check_int("algorithm.tournament", a.tournament, 1, population)) return p;
  if (a.name == Algorithm::ga && a.survival == Survival::generational)
    if (auto p = check_int("algorithm.elitism", a.elitism, 0, population - 1)) return p;
  if (auto p = check_real("algorithm.crossover_rate", a.crossover_rate, 0.0, 1.0)) return p;
  if (auto p = check_real("algorithm.mutation_rate", a.mutation_rate, 0.0, 1.0)) return p;
  return {};
}

Problem check_migration(const MigrationConfig& m, int population) {
  if (auto p = check_int("migration.every", m.every, 0, kMaxGenerations)) return p;
  if (auto p = check_int("migration.migrants", m.migrants, 0, population)) return p;
  return {};
}

Problem check_physics(const PhysicsConfig& ph, const FitnessConfig& f) {
  if (auto p = check_real("fitness.settle", f.settle, 0.0, 1e6)) return p;
  if (auto p = check_real("fitness.duration", f.duration, 0.0, 1e6, true)) return p;
  if (auto p = check_int("fitness.noise_draws", f.noise_draws, 1, kMaxNoiseDraws)) return p;
  const SimulationParams& s = ph.sim;
  if (auto p = check_real("simulation.dt", s.dt, 0.0, 1.0, true)) return p;
  if (const std::string steps = step_count_problem(f.settle + f.duration, s.dt); !steps.empty())
    return bad("simulation.dt", "fitness.settle + fitness.duration = " + steps);
  if (auto p = check_real("simulation.damping", s.damping, 0.0, 1.0, true)) return p;
  if (auto p = check_real("simulation.drag", s.drag, 0.0, 1e12)) return p;
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(s.gravity[a])) return bad("simulation.gravity", "must be finite");
  const GroundParams& g = ph.ground;
  if (auto p = check_real("ground.stiffness", g.stiffness, 0.0, 1e15, true)) return p;
  if (auto p = check_real("ground.mu_s", g.mu_s, 0.0, 1e6)) return p;
  if (auto p = check_real("ground.mu_k", g.mu_k, 0.0, 1e6)) return p;
  return {};
}

Problem check_genome(const GenomeConfig& g) {
  if (auto p = check_range("genome.k", g.k, 0.0, 1e15, true)) return p;
  if (auto p = check_range("genome.b", g.b, -0.999, 0.999)) return p;
  if (auto p = check_range("genome.c", g.c, -1e6, 1e6)) return p;
  if (auto p = check_range("genome.omega", g.omega, -1e6, 1e6)) return p;
  if (auto p = check_real("genome.sigma", g.sigma, 0.0, 10.0, true)) return p;
  if (g.kind == GenomeKind::gait) return {};
  if (auto p = check_int("genome.materials", g.materials, 1, kMaxMaterials)) return p;
  if (g.kind == GenomeKind::materials) return {};
  for (int a = 0; a < 3; ++a)
    if (auto p = check_int("genome.grid", g.grid[a], 1, kMaxGridCells)) return p;
  if (g.encoding == MorphologyEncoding::direct) return check_real("genome.fill", g.fill, 0.0, 1.0, true);
  if (g.encoding == MorphologyEncoding::cppn) {
    if (auto p = check_range("genome.weight", g.weight, -1e3, 1e3)) return p;
    return check_int("genome.hidden_nodes", g.hidden_nodes, 0, kMaxCppnHiddenNodes);
  }
  if (auto p = check_int("genome.spheres", g.min_spheres, 1, 64)) return bad(p->field, "min " + p->problem);
  if (auto p = check_int("genome.spheres", g.max_spheres, g.min_spheres, 64))
    return bad(p->field, "max " + p->problem);
  // a sphere must reach the centre of the cell its own centre lies in (at most
  // sqrt(3)/2 cells away), so that no genome paints an empty grid
  if (auto p = check_range("genome.radius", g.radius, 0.87, 1e3)) return p;
  return {};
}

Problem check_body(const BodyConfig& b, GenomeKind kind) {
  if (auto p = check_real("body.cell_size", b.cell_size, 0.0, 1e3, true)) return p;
  if (auto p = check_real("body.mass_per_node", b.mass_per_node, 0.0, 1e6, true)) return p;
  if (kind == GenomeKind::morphology) return {};
  if (kind == GenomeKind::gait && !b.scene.empty()) {
    if (b.scene_body.springs.empty()) return bad("body.scene", "the scene has no springs to animate");
    return {};
  }
  const int limit = kMaxBlockCells;
  for (int a = 0; a < 3; ++a)
    if (auto p = check_int("body.cells", b.cells[a], 1, limit)) return p;
  return {};
}

}  // namespace

EvaluationConfig evaluation_config(const EvolutionConfig& config) {
  return {config.genome, config.body, config.physics, config.fitness, config.run.threads};
}

std::optional<ConfigProblem> validate(const EvolutionConfig& c) {
  if (auto p = check_run(c.run)) return p;
  if (auto p = check_workers(c.workers)) return p;
  if (auto p = check_algorithm(c.algorithm, c.run.population)) return p;
  if (auto p = check_migration(c.migration, c.run.population)) return p;
  if (auto p = check_physics(c.physics, c.fitness)) return p;
  if (auto p = check_genome(c.genome)) return p;
  if (auto p = check_body(c.body, c.genome.kind)) return p;
  return {};
}

}  // namespace springbok
