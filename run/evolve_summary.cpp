#include "run/evolve_summary.hpp"

#include <type_traits>

#include "body/cppn.hpp"

namespace springbok {

namespace {

// an invalid individual has no fitness to report: null, never a number
nlohmann::json fitness_value(const Fitness& f) { return f.valid ? nlohmann::json(f.value) : nlohmann::json(); }

nlohmann::json table_json(const MaterialTable& t) { return {{"k", t.k}, {"b", t.b}, {"c", t.c}}; }

// ids as strings: JSON readers hold numbers as doubles, exact to 2^53 only
nlohmann::json cppn_nodes_json(const CppnGenome& g) {
  nlohmann::json nodes = nlohmann::json::array();
  for (std::size_t n = 0; n < g.node_id.size(); ++n)
    nodes.push_back({{"id", std::to_string(g.node_id[n])},
                     {"activation", name_of(static_cast<CppnActivation>(g.node_activation[n]))}});
  return nodes;
}

nlohmann::json cppn_links_json(const CppnGenome& g) {
  nlohmann::json links = nlohmann::json::array();
  for (std::size_t l = 0; l < g.link_innovation.size(); ++l)
    links.push_back({{"innovation", std::to_string(g.link_innovation[l])},
                     {"from", std::to_string(g.link_from[l])},
                     {"to", std::to_string(g.link_to[l])},
                     {"weight", g.link_weight[l]},
                     {"enabled", g.link_enabled[l] != 0}});
  return links;
}

}  // namespace

std::string kind_name(const GenomeConfig& g) {
  std::string name(name_of(g.kind));
  if (g.kind == GenomeKind::morphology) name += " (" + std::string(name_of(g.encoding)) + ")";
  return name;
}

std::string algorithm_name(const AlgorithmConfig& a) {
  std::string name(name_of(a.name));
  if (a.name == Algorithm::ga && a.survival == Survival::afpo) name += " (afpo)";
  return name;
}

nlohmann::json genome_json(const Genome& genome) {
  return std::visit(
      [](const auto& g) -> nlohmann::json {
        using G = std::decay_t<decltype(g)>;
        const auto kind = [](GenomeKind k) { return std::string(name_of(k)); };
        const auto encoding = [](MorphologyEncoding e) { return std::string(name_of(e)); };
        if constexpr (std::is_same_v<G, GaitGenome>)
          return {{"kind", kind(GenomeKind::gait)}, {"k", g.k}, {"b", g.b}, {"c", g.c}, {"omega", g.omega}};
        else if constexpr (std::is_same_v<G, MaterialGenome>)
          return {{"kind", kind(GenomeKind::materials)}, {"table", table_json(g.table)},
                  {"cell_material", g.cell_material}, {"omega", g.omega}};
        else if constexpr (std::is_same_v<G, VoxelGenome>)
          return {{"kind", kind(GenomeKind::morphology)}, {"encoding", encoding(MorphologyEncoding::direct)},
                  {"table", table_json(g.table)}, {"cells", g.cells}, {"omega", g.omega}};
        else if constexpr (std::is_same_v<G, SphereGenome>)
          return {{"kind", kind(GenomeKind::morphology)}, {"encoding", encoding(MorphologyEncoding::spheres)},
                  {"table", table_json(g.table)},
                  {"x", g.x}, {"y", g.y}, {"z", g.z}, {"radius", g.radius}, {"material", g.material},
                  {"omega", g.omega}};
        else
          return {{"kind", kind(GenomeKind::morphology)}, {"encoding", encoding(MorphologyEncoding::cppn)},
                  {"table", table_json(g.table)}, {"nodes", cppn_nodes_json(g)}, {"links", cppn_links_json(g)},
                  {"omega", g.omega}};
      },
      genome);
}

nlohmann::json evolve_summary_json(const EvolutionConfig& c, const EvolutionResult& r) {
  nlohmann::json generations = nlohmann::json::array();
  for (const auto& g : r.history) {
    nlohmann::json islands = nlohmann::json::array();
    for (const auto& s : g.islands)
      islands.push_back({{"island", s.island},
                         {"best", fitness_value(s.best)},
                         {"best_id", id_name(s.best_id)},
                         {"mean", s.mean ? nlohmann::json(*s.mean) : nlohmann::json()},
                         {"diversity", s.diversity},
                         {"evaluations", s.evaluations},
                         {"invalid", s.invalid}});
    generations.push_back({{"generation", g.generation},
                           {"evaluations_total", g.evaluations_total},
                           {"invalid_total", g.invalid_total},
                           {"islands", islands}});
  }
  nlohmann::json migrations = nlohmann::json::array();
  for (const auto& m : r.migrations)
    migrations.push_back({{"generation", m.generation},
                          {"from", m.from},
                          {"to", m.to},
                          {"id", id_name(m.id)},
                          {"fitness", fitness_value(m.fitness)},
                          {"replaced", id_name(m.replaced)}});
  const Individual& best = r.champion;
  nlohmann::json parents = nlohmann::json::array();
  for (auto p : best.parents) parents.push_back(id_name(p));
  nlohmann::json champion = {{"id", id_name(best.id)},
                             {"parents", parents},
                             {"valid", best.fitness.valid},
                             {"fitness", fitness_value(best.fitness)},
                             {"distance", best.fitness.valid ? nlohmann::json(best.fitness.distance) : nlohmann::json()},
                             {"body_length", best.fitness.body_length},
                             {"genome", genome_json(best.genome)}};
  if (!best.fitness.valid) champion["cause"] = best.fitness.cause;

  // the final populations, member by member: what two runs must agree on
  nlohmann::json populations = nlohmann::json::array();
  for (const Island& island : r.islands) {
    nlohmann::json members = nlohmann::json::array();
    for (const Individual& m : island.population)
      members.push_back({{"id", id_name(m.id)}, {"fitness", fitness_value(m.fitness)}, {"age", m.age}});
    populations.push_back(members);
  }

  return {{"format", "springbok evolve summary"},
          {"version", 1},
          {"run",
           {{"kind", kind_name(c.genome)},
            {"algorithm", algorithm_name(c.algorithm)},
            {"seed", c.run.seed},
            {"islands", c.run.islands},
            {"population", c.run.population},
            {"generations", c.run.generations},
            {"max_evaluations", c.run.max_evaluations},
            {"settle", c.fitness.settle},
            {"duration", c.fitness.duration},
            {"fitness_unit", fitness_unit(c.fitness)}}},
          {"generations", generations},
          {"migrations", migrations},
          {"champion", champion},
          {"final_populations", populations},
          {"evaluations", r.evaluations},
          {"invalid", r.invalid}};
}

}  // namespace springbok
