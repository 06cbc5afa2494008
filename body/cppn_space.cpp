#include "body/cppn_space.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "body/cell_operators.hpp"
#include "body/cppn.hpp"
#include "body/distributions.hpp"
#include "body/voxel_space.hpp"

namespace springbok {

namespace {

CppnActivation random_activation(Rng& rng) {
  return static_cast<CppnActivation>(uniform_below(rng, static_cast<std::uint64_t>(kCppnActivations)));
}

// 1 + the material whose output is largest, the first of equals; a NaN output
// (weights at a config's extremes can overflow a linear chain) is never the largest
std::int32_t largest_material_output(const std::vector<double>& out) {
  std::size_t best = 1;
  for (std::size_t o = 2; o < out.size(); ++o)
    if (out[o] > out[best] || std::isnan(out[best])) best = o;
  return static_cast<std::int32_t>(best);
}

}  // namespace

CppnSpace::CppnSpace(const GenomeConfig& genome, const BodyConfig& body, const PhysicsConfig& physics)
    : enc_(genome.grid, genome, body, physics), weight_(genome.weight),
      max_hidden_(static_cast<std::size_t>(genome.hidden_nodes)) {}

// every input linked to every output, with random weights and activations
Genome CppnSpace::random(Rng& rng) const {
  CppnGenome g;
  g.table = starting_table(enc_.materials, enc_.ranges, rng);
  for (std::size_t o = 0; o < outputs(); ++o) {
    g.node_id.push_back(cppn_output_id(o));
    g.node_activation.push_back(static_cast<std::int32_t>(random_activation(rng)));
  }
  for (std::size_t o = 0; o < outputs(); ++o)
    for (std::uint64_t in = 0; in < kCppnInputs; ++in)
      append_cppn_link(g, in, cppn_output_id(o), uniform_real(rng, weight_.lo, weight_.hi));
  g.omega = uniform_real(rng, enc_.omega.lo, enc_.omega.hi);
  return g;
}

std::string CppnSpace::check(const Genome& genome) const {
  const auto* g = std::get_if<CppnGenome>(&genome);
  if (!g) return "not a cppn morphology genome";
  if (auto problem = check_table(g->table, enc_.materials, enc_.ranges); !problem.empty()) return problem;
  if (auto problem = check_cppn_network(*g, outputs(), max_hidden_, weight_); !problem.empty()) return problem;
  if (!enc_.omega.contains(g->omega)) return out_of_range("omega", g->omega, enc_.omega);
  return {};
}

// a link between two nodes not yet linked, uniformly among those that keep the
// network acyclic; none when every such pair is linked
void CppnSpace::add_link(CppnGenome& g, Rng& rng) const {
  std::vector<std::uint64_t> sources(kCppnInputs), targets;
  for (std::uint64_t in = 0; in < kCppnInputs; ++in) sources[in] = in;
  for (const std::uint64_t id : g.node_id) {
    if (is_cppn_hidden(id)) sources.push_back(id);
    targets.push_back(id);
  }
  const std::set<std::uint64_t> linked(g.link_innovation.begin(), g.link_innovation.end());
  const auto descendants = cppn_descendants(g);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> candidates;
  for (const std::uint64_t from : sources)
    for (const std::uint64_t to : targets)
      // from -> to closes a cycle when from is already downstream of to (or is to)
      if (!linked.contains(cppn_link_innovation(from, to)) && !descendants.at(to).contains(from))
        candidates.emplace_back(from, to);
  if (candidates.empty()) return;
  const auto [from, to] = candidates[uniform_below(rng, candidates.size())];
  append_cppn_link(g, from, to, uniform_real(rng, weight_.lo, weight_.hi));
}

// a linear node on a random enabled link; none at the node limit, without an
// enabled link, or when the link already had one (re-enabled by no operator,
// but a genome read from elsewhere may hold it)
void CppnSpace::add_node(CppnGenome& g, Rng& rng) const {
  if (g.node_id.size() - outputs() >= max_hidden_) return;
  std::vector<std::size_t> enabled;
  for (std::size_t l = 0; l < g.link_enabled.size(); ++l)
    if (g.link_enabled[l]) enabled.push_back(l);
  if (enabled.empty()) return;
  const std::size_t l = enabled[uniform_below(rng, enabled.size())];
  const std::uint64_t node = cppn_split_node_id(g.link_innovation[l]);
  if (std::find(g.node_id.begin(), g.node_id.end(), node) != g.node_id.end()) return;
  g.link_enabled[l] = 0;
  g.node_id.push_back(node);
  g.node_activation.push_back(static_cast<std::int32_t>(CppnActivation::linear));
  const std::uint64_t from = g.link_from[l], to = g.link_to[l];
  const double old_weight = g.link_weight[l];
  append_cppn_link(g, from, node, std::clamp(1.0, weight_.lo, weight_.hi));
  append_cppn_link(g, node, to, old_weight);
}

void CppnSpace::mutate(Genome& genome, double rate, Rng& rng) const {
  auto& g = std::get<CppnGenome>(genome);
  const std::size_t n_links = g.link_weight.size(), n_nodes = g.node_id.size();
  const std::size_t n_table = enc_.evolve_table ? table_genes(enc_.materials) : 0;
  const std::size_t n_omega = enc_.omega.fixed() ? 0 : 1;
  const std::size_t first_structural = n_links + n_nodes + n_table + n_omega;
  // the structural genes are last, so that the genes before them keep their numbers
  for_mutated_genes(first_structural + 2, rate, rng, [&](std::size_t i) {
    if (i < n_links) {
      g.link_weight[i] = gaussian_step(g.link_weight[i], weight_, enc_.sigma, rng);
    } else if (i < n_links + n_nodes) {
      auto& activation = g.node_activation[i - n_links];
      activation = other_value(activation, kCppnActivations, rng);
    } else if (i < n_links + n_nodes + n_table) {
      mutate_table_gene(g.table, i - n_links - n_nodes, enc_.ranges, enc_.sigma, rng);
    } else if (i < first_structural) {
      g.omega = gaussian_step(g.omega, enc_.omega, enc_.sigma, rng);
    } else if (i == first_structural) {
      add_link(g, rng);
    } else {
      add_node(g, rng);
    }
  });
}

Genome CppnSpace::crossover(const Genome& ga, const Genome& gb, Rng& rng) const {
  const auto& a = std::get<CppnGenome>(ga);
  const auto& b = std::get<CppnGenome>(gb);
  std::map<std::uint64_t, double> b_weight;
  for (std::size_t l = 0; l < b.link_innovation.size(); ++l) b_weight[b.link_innovation[l]] = b.link_weight[l];
  std::map<std::uint64_t, std::int32_t> b_activation;
  for (std::size_t n = 0; n < b.node_id.size(); ++n) b_activation[b.node_id[n]] = b.node_activation[n];

  CppnGenome child = a;
  for (std::size_t l = 0; l < child.link_innovation.size(); ++l)
    if (const auto match = b_weight.find(child.link_innovation[l]); match != b_weight.end() && bernoulli(rng, 0.5))
      child.link_weight[l] = match->second;
  for (std::size_t n = 0; n < child.node_id.size(); ++n)
    if (const auto match = b_activation.find(child.node_id[n]); match != b_activation.end() && bernoulli(rng, 0.5))
      child.node_activation[n] = match->second;
  child.table = enc_.evolve_table ? crossover_tables(a.table, b.table, rng) : a.table;
  child.omega = bernoulli(rng, 0.5) ? b.omega : a.omega;
  return child;
}

VoxelGrid CppnSpace::paint(const CppnGenome& g) const {
  VoxelGrid grid;
  grid.dims = enc_.dims;
  grid.cells.assign(enc_.cells(), 0);
  CppnNetwork network(g, outputs());
  std::vector<double> out(outputs());
  std::size_t most_present = 0;
  double most_presence = -INFINITY;
  std::int32_t most_present_material = 1;
  for (int k = 0; k < enc_.dims[2]; ++k)
    for (int j = 0; j < enc_.dims[1]; ++j)
      for (int i = 0; i < enc_.dims[0]; ++i) {
        network.evaluate(cppn_cell_input(i, j, k, enc_.dims), out);
        const std::int32_t material = largest_material_output(out);
        const std::size_t cell = grid.index(i, j, k);
        if (out[0] > 0.0) grid.cells[cell] = material;
        if (out[0] > most_presence) {
          most_presence = out[0];
          most_present = cell;
          most_present_material = material;
        }
      }
  if (grid.occupied() == 0) grid.cells[most_present] = most_present_material;
  return grid;
}

ModelSpec CppnSpace::decode(const Genome& genome) const {
  const auto& g = std::get<CppnGenome>(genome);
  return decode_grid(paint(g), g.table, g.omega, enc_.voxel, enc_.physics);
}

double CppnSpace::distance(const Genome& ga, const Genome& gb) const {
  return fraction_different(paint(std::get<CppnGenome>(ga)).cells, paint(std::get<CppnGenome>(gb)).cells);
}

}  // namespace springbok
