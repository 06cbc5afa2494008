#include "body/cppn.hpp"

#include <algorithm>
#include <cmath>

namespace springbok {

namespace {

// splitmix64's finaliser: a bijection of 64-bit words that mixes every bit
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool is_input(std::uint64_t id) { return id < kCppnInputs; }

// node id -> index into g.node_id; nullopt when two nodes share an id
std::optional<std::map<std::uint64_t, std::size_t>> node_index(const CppnGenome& g) {
  std::map<std::uint64_t, std::size_t> index;
  for (std::size_t n = 0; n < g.node_id.size(); ++n)
    if (!index.emplace(g.node_id[n], n).second) return std::nullopt;
  return index;
}

std::string link_name(const CppnGenome& g, std::size_t l) {
  return "link " + std::to_string(l) + " (" + std::to_string(g.link_from[l]) + " -> " + std::to_string(g.link_to[l]) +
         ")";
}

}  // namespace

double activate(CppnActivation a, double x) {
  switch (a) {
    case CppnActivation::sine: return std::sin(x);
    case CppnActivation::gaussian: return 2.0 * std::exp(-x * x) - 1.0;
    case CppnActivation::sigmoid: return 2.0 / (1.0 + std::exp(-x)) - 1.0;
    case CppnActivation::linear: return x;
    case CppnActivation::absolute: return std::abs(x);
  }
  return x;
}

std::uint64_t cppn_link_innovation(std::uint64_t from, std::uint64_t to) { return mix(mix(from) ^ to); }

std::uint64_t cppn_split_node_id(std::uint64_t innovation) { return mix(innovation) | kCppnHiddenBit; }

std::array<double, kCppnInputs> cppn_cell_input(int i, int j, int k, const std::array<int, 3>& dims) {
  const auto centred = [](int c, int n) { return n > 1 ? (2.0 * c + 1.0) / n - 1.0 : 0.0; };
  const double x = centred(i, dims[0]), y = centred(j, dims[1]), z = centred(k, dims[2]);
  return {x, y, z, std::sqrt(x * x + y * y + z * z), 1.0};
}

void append_cppn_link(CppnGenome& g, std::uint64_t from, std::uint64_t to, double weight) {
  g.link_innovation.push_back(cppn_link_innovation(from, to));
  g.link_from.push_back(from);
  g.link_to.push_back(to);
  g.link_weight.push_back(weight);
  g.link_enabled.push_back(1);
}

std::optional<std::vector<std::size_t>> cppn_evaluation_order(const CppnGenome& g) {
  const auto index = node_index(g);
  if (!index) return std::nullopt;
  // Kahn's algorithm over the non-input nodes, lowest index first among the ready
  std::vector<std::size_t> unread(g.node_id.size(), 0);
  std::vector<std::vector<std::size_t>> readers(g.node_id.size());
  for (std::size_t l = 0; l < g.link_from.size(); ++l) {
    const auto to = index->find(g.link_to[l]);
    if (to == index->end()) return std::nullopt;
    if (is_input(g.link_from[l])) continue;
    const auto from = index->find(g.link_from[l]);
    if (from == index->end()) return std::nullopt;
    readers[from->second].push_back(to->second);
    ++unread[to->second];
  }
  std::set<std::size_t> ready;
  for (std::size_t n = 0; n < unread.size(); ++n)
    if (unread[n] == 0) ready.insert(n);
  std::vector<std::size_t> order;
  while (!ready.empty()) {
    const std::size_t n = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(n);
    for (const std::size_t r : readers[n])
      if (--unread[r] == 0) ready.insert(r);
  }
  if (order.size() != g.node_id.size()) return std::nullopt;   // the rest lie on a cycle
  return order;
}

std::map<std::uint64_t, std::set<std::uint64_t>> cppn_descendants(const CppnGenome& g) {
  std::map<std::uint64_t, std::set<std::uint64_t>> descendants;
  const std::vector<std::size_t> order = *cppn_evaluation_order(g);
  // readers before the nodes they read: each node's set is complete when its writers need it
  for (auto n = order.rbegin(); n != order.rend(); ++n) {
    const std::uint64_t id = g.node_id[*n];
    auto& mine = descendants[id];
    mine.insert(id);
    for (std::size_t l = 0; l < g.link_from.size(); ++l)
      if (g.link_from[l] == id) mine.insert(descendants[g.link_to[l]].begin(), descendants[g.link_to[l]].end());
  }
  return descendants;
}

std::string check_cppn_network(const CppnGenome& g, std::size_t outputs, std::size_t max_hidden,
                               const Range& weight) {
  if (g.node_activation.size() != g.node_id.size()) return "cppn node fields of different lengths";
  if (g.node_id.size() < outputs)
    return std::to_string(g.node_id.size()) + " cppn nodes, fewer than its " + std::to_string(outputs) + " outputs";
  if (g.node_id.size() - outputs > max_hidden)
    return std::to_string(g.node_id.size() - outputs) + " hidden cppn nodes, more than " + std::to_string(max_hidden);
  for (std::size_t n = 0; n < g.node_id.size(); ++n) {
    const std::string who = "cppn node " + std::to_string(n);
    if (n < outputs && g.node_id[n] != cppn_output_id(n))
      return who + ": id " + std::to_string(g.node_id[n]) + ", expected output " + std::to_string(cppn_output_id(n));
    if (n >= outputs && !is_cppn_hidden(g.node_id[n]))
      return who + ": id " + std::to_string(g.node_id[n]) + " is not a hidden node's";
    if (g.node_activation[n] < 0 || g.node_activation[n] >= kCppnActivations)
      return who + ": activation " + std::to_string(g.node_activation[n]) + " is not one of the " +
             std::to_string(kCppnActivations) + " (" + names_in(kCppnActivationNames) + ")";
  }
  const auto index = node_index(g);
  if (!index) return "two cppn nodes share an id";
  const std::size_t n_links = g.link_innovation.size();
  if (g.link_from.size() != n_links || g.link_to.size() != n_links || g.link_weight.size() != n_links ||
      g.link_enabled.size() != n_links)
    return "cppn link fields of different lengths";
  std::set<std::uint64_t> innovations;
  for (std::size_t l = 0; l < n_links; ++l) {
    const std::string who = link_name(g, l);
    const std::uint64_t from = g.link_from[l], to = g.link_to[l];
    if (!is_input(from) && !(index->contains(from) && is_cppn_hidden(from)))
      return who + ": reads a node that is neither an input nor a hidden node of the genome";
    if (!index->contains(to) || is_input(to)) return who + ": writes a node the genome lacks";
    if (g.link_innovation[l] != cppn_link_innovation(from, to))
      return who + ": innovation " + std::to_string(g.link_innovation[l]) + " is not its ends'";
    if (!innovations.insert(g.link_innovation[l]).second) return who + ": a second link between the same nodes";
    if (!weight.contains(g.link_weight[l])) return out_of_range(who + ": weight", g.link_weight[l], weight);
    if (g.link_enabled[l] > 1) return who + ": enabled is " + std::to_string(g.link_enabled[l]) + ", not 0 or 1";
  }
  if (!cppn_evaluation_order(g)) return "the cppn's links make a cycle";
  return {};
}

CppnNetwork::CppnNetwork(const CppnGenome& g, std::size_t outputs) {
  const std::vector<std::size_t> order = *cppn_evaluation_order(g);
  std::map<std::uint64_t, std::size_t> slot;   // node id -> value slot
  for (std::uint64_t i = 0; i < kCppnInputs; ++i) slot[i] = i;
  for (std::size_t position = 0; position < order.size(); ++position)
    slot[g.node_id[order[position]]] = kCppnInputs + position;
  for (const std::size_t n : order) {
    Node node{static_cast<CppnActivation>(g.node_activation[n]), terms_.size(), 0};
    // a node's terms in link order: the sum's rounding is the genome's own
    for (std::size_t l = 0; l < g.link_to.size(); ++l)
      if (g.link_enabled[l] && g.link_to[l] == g.node_id[n]) {
        terms_.push_back({slot.at(g.link_from[l]), g.link_weight[l]});
        ++node.terms;
      }
    nodes_.push_back(node);
  }
  for (std::size_t o = 0; o < outputs; ++o) output_slot_.push_back(slot.at(cppn_output_id(o)));
  values_.assign(kCppnInputs + nodes_.size(), 0.0);
}

void CppnNetwork::evaluate(const std::array<double, kCppnInputs>& input, std::span<double> output) {
  std::copy(input.begin(), input.end(), values_.begin());
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    double sum = 0.0;
    for (std::size_t t = nodes_[n].first_term; t < nodes_[n].first_term + nodes_[n].terms; ++t)
      sum += terms_[t].weight * values_[terms_[t].from];
    values_[kCppnInputs + n] = activate(nodes_[n].activation, sum);
  }
  for (std::size_t o = 0; o < output_slot_.size(); ++o) output[o] = values_[output_slot_[o]];
}

}  // namespace springbok
