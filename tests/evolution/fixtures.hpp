// Shared pieces of the evolution tests: small configs, bodies, a toy
// evaluator, and bit-exact fingerprints of genomes, specs and whole runs.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "body/evaluator.hpp"
#include "body/genome.hpp"
#include "core/model_spec.hpp"
#include "core/primitives.hpp"
#include "evolution/config.hpp"
#include "evolution/evolve.hpp"

namespace springbok::test {

inline void put(std::vector<std::uint64_t>& out, double v) { out.push_back(std::bit_cast<std::uint64_t>(v)); }
inline void put(std::vector<std::uint64_t>& out, const std::vector<double>& v) {
  out.push_back(v.size());
  for (double x : v) put(out, x);
}
inline void put(std::vector<std::uint64_t>& out, const std::vector<std::int32_t>& v) {
  out.push_back(v.size());
  for (auto x : v) out.push_back(static_cast<std::uint64_t>(static_cast<std::int64_t>(x)));
}
inline void put(std::vector<std::uint64_t>& out, const std::vector<std::uint64_t>& v) {
  out.push_back(v.size());
  out.insert(out.end(), v.begin(), v.end());
}
inline void put(std::vector<std::uint64_t>& out, const MaterialTable& t) {
  put(out, t.k);
  put(out, t.b);
  put(out, t.c);
}

// every field of a genome, as bits
inline std::vector<std::uint64_t> genome_bits(const Genome& genome) {
  std::vector<std::uint64_t> out{genome.index()};
  std::visit(
      [&](const auto& g) {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, GaitGenome>) {
          put(out, g.k);
          put(out, g.b);
          put(out, g.c);
        } else if constexpr (std::is_same_v<G, MaterialGenome>) {
          put(out, g.table);
          put(out, g.cell_material);
        } else if constexpr (std::is_same_v<G, VoxelGenome>) {
          put(out, g.table);
          put(out, g.cells);
        } else if constexpr (std::is_same_v<G, CppnGenome>) {
          put(out, g.table);
          put(out, g.node_id);
          put(out, g.node_activation);
          put(out, g.link_innovation);
          put(out, g.link_from);
          put(out, g.link_to);
          put(out, g.link_weight);
          out.insert(out.end(), g.link_enabled.begin(), g.link_enabled.end());
        } else {
          put(out, g.table);
          put(out, g.x);
          put(out, g.y);
          put(out, g.z);
          put(out, g.radius);
          put(out, g.material);
        }
        put(out, g.omega);
      },
      genome);
  return out;
}

// every field of a spec that decoding sets, as bits
inline std::vector<std::uint64_t> spec_bits(const ModelSpec& s) {
  std::vector<std::uint64_t> out;
  put(out, s.sim.dt);
  put(out, s.sim.omega);
  put(out, s.sim.damping);
  out.push_back(static_cast<std::uint64_t>(s.sim.integrator));
  out.push_back(s.ground.enabled);
  put(out, s.ground.stiffness);
  for (const auto& m : s.masses) {
    put(out, m.mass);
    for (double x : m.position) put(out, x);
  }
  for (const auto& sp : s.springs) {
    out.push_back(static_cast<std::uint64_t>(sp.a));
    out.push_back(static_cast<std::uint64_t>(sp.b));
    put(out, sp.k);
    put(out, sp.rest);
    put(out, sp.amplitude);
    put(out, sp.phase);
  }
  return out;
}

inline std::string hex(double v) {
  std::ostringstream out;
  out << std::hexfloat << v;
  return out.str();
}

// a whole run, bit for bit: every report, migration and the champion
inline std::string fingerprint(const EvolutionResult& r) {
  std::ostringstream out;
  for (const auto& g : r.history) {
    out << "g" << g.generation << " e" << g.evaluations_total << " x" << g.invalid_total << "\n";
    for (const auto& s : g.islands)
      out << " i" << s.island << " " << s.best_id << " " << hex(s.best.value) << " "
          << (s.mean ? hex(*s.mean) : "-") << " " << hex(s.diversity) << " " << s.evaluations << " " << s.invalid
          << "\n";
    for (const auto& m : g.migrations)
      out << " m " << m.from << ">" << m.to << " " << m.id << " " << m.replaced << " " << hex(m.fitness.value) << "\n";
  }
  out << "champion " << r.champion.id << " " << hex(r.champion.fitness.value);
  for (auto w : genome_bits(r.champion.genome)) out << " " << w;
  return out.str();
}

// The notes' cube resting on the ground: 8 nodes of 0.1 kg, 28 springs.
inline ModelSpec cube_body() {
  ModelSpec spec;
  CubeParams p;
  p.mass = 0.8;
  add_cube(spec, p);
  return spec;
}

// A small gait run on the cube, quick to simulate.
inline EvolutionConfig small_gait_config() {
  EvolutionConfig c = default_config();
  c.genome.kind = GenomeKind::gait;
  c.body.cells = {1, 1, 1};
  c.run.islands = 2;
  c.run.population = 6;
  c.run.generations = 3;
  c.fitness.settle = 0.2;
  c.fitness.duration = 0.5;
  c.migration.every = 2;
  return c;
}

// A rugged but not deceptive function of the gait genome, with no physics:
// each gene, normalised to u in [0, 1], loses |u - 0.7| plus a ripple with
// local optima every 0.1; the fitness is minus the mean loss, 0 at the optimum
// (every gene at 0.7). Answers in reverse order, so that reassembly by id is
// exercised.
class ToyEvaluator final : public Evaluator {
 public:
  explicit ToyEvaluator(const GenomeConfig& genome) : genome_(genome) {}

  static double loss(double u) {
    const double d = u - 0.7;
    return std::abs(d) + 0.05 * (1.0 - std::cos(20.0 * 3.14159265358979323846 * d));
  }

  double value(const GaitGenome& g) const {
    double sum = 0.0;
    for (std::size_t s = 0; s < g.k.size(); ++s)
      sum += loss((g.k[s] - genome_.k.lo) / genome_.k.width()) + loss((g.b[s] - genome_.b.lo) / genome_.b.width()) +
             loss((g.c[s] - genome_.c.lo) / genome_.c.width());
    return -sum / static_cast<double>(3 * g.k.size());
  }

  std::vector<Result> evaluate(std::span<const Candidate> batch) override {
    std::vector<Result> out;
    for (auto it = batch.rbegin(); it != batch.rend(); ++it) {
      Fitness f;
      f.valid = true;
      f.value = value(std::get<GaitGenome>(it->genome));
      out.push_back({it->id, f, {}});
    }
    calls += 1;
    return out;
  }

  int calls = 0;

 private:
  GenomeConfig genome_;
};

}  // namespace springbok::test
