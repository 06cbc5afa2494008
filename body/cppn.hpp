// The network of a CPPN genome (compositional pattern-producing network, as
// in CPPN-NEAT): its node activations, the innovation numbers of its genes,
// its structural checks and its evaluation. The genome space that evolves it
// is cppn_space.hpp.
//
// Node ids: the inputs are 0 to 4 (x, y, z, d, bias), the outputs follow
// (kCppnInputs + o), and a hidden node has the id of the link it was inserted
// on, hashed, with the top bit set. A link's innovation number is a hash of
// its (from, to) pair. Both are functions of the structure alone, so the same
// structural mutation made on two ranks, islands or generations gets the same
// number without a shared counter (NEAT's counter needs one), and crossover
// aligns genes by number.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "body/gene_operators.hpp"
#include "body/genome.hpp"
#include "core/name_table.hpp"

namespace springbok {

enum class CppnActivation : std::int32_t {
  sine,       // sin x: repetition
  gaussian,   // 2 exp(-x^2) - 1: symmetry about 0, in (-1, 1]
  sigmoid,    // 2 / (1 + exp(-x)) - 1: a smooth step, in (-1, 1)
  linear,     // x: what an inserted node starts as, so insertion keeps the function
  absolute,   // |x|: mirror symmetry
};

inline constexpr NameTable<CppnActivation> kCppnActivationNames[] = {
    {"sine", CppnActivation::sine},     {"gaussian", CppnActivation::gaussian}, {"sigmoid", CppnActivation::sigmoid},
    {"linear", CppnActivation::linear}, {"absolute", CppnActivation::absolute}};

constexpr std::int32_t kCppnActivations = 5;

constexpr std::string_view name_of(CppnActivation a) { return name_in(kCppnActivationNames, a); }

double activate(CppnActivation a, double x);

// x, y, z in [-1, 1] across the grid, d = |(x, y, z)|, and a constant 1
constexpr std::uint64_t kCppnInputs = 5;

// The network's input at the centre of cell (i, j, k) of a grid of `dims`
// cells; an axis of one cell is at 0.
std::array<double, kCppnInputs> cppn_cell_input(int i, int j, int k, const std::array<int, 3>& dims);

constexpr std::uint64_t cppn_output_id(std::size_t output) { return kCppnInputs + output; }

constexpr std::uint64_t kCppnHiddenBit = std::uint64_t{1} << 63;

constexpr bool is_cppn_hidden(std::uint64_t id) { return (id & kCppnHiddenBit) != 0; }

// The innovation number of a link from `from` to `to`.
std::uint64_t cppn_link_innovation(std::uint64_t from, std::uint64_t to);

// The id of a hidden node inserted on the link with innovation number `innovation`.
std::uint64_t cppn_split_node_id(std::uint64_t innovation);

// Appends an enabled link from `from` to `to`, with its innovation number.
void append_cppn_link(CppnGenome& g, std::uint64_t from, std::uint64_t to, double weight);

// Empty when g's network is well formed for `outputs` outputs: its outputs
// first and in order, hidden ids unique and at most max_hidden of them,
// activations known, every link's innovation that of its ends, from an input
// or hidden node to a hidden or output node, each pair once, weights within
// `weight`, and no cycle; else the first problem.
std::string check_cppn_network(const CppnGenome& g, std::size_t outputs, std::size_t max_hidden,
                               const Range& weight);

// The network's nodes other than the inputs (indices into g.node_id) in an
// order where every node comes after the nodes it reads: nullopt when the
// enabled and disabled links together make a cycle, or a link names a node g
// lacks.
std::optional<std::vector<std::size_t>> cppn_evaluation_order(const CppnGenome& g);

// For each node other than the inputs of a well-formed network, the nodes a
// path of links (enabled or not) leads to from it, itself included.
std::map<std::uint64_t, std::set<std::uint64_t>> cppn_descendants(const CppnGenome& g);

// A well-formed network, laid out for evaluating many inputs. One per thread:
// evaluation writes its own scratch values.
class CppnNetwork {
 public:
  CppnNetwork(const CppnGenome& g, std::size_t outputs);

  // The outputs (in output order) for one input, x, y, z, d, bias.
  void evaluate(const std::array<double, kCppnInputs>& input, std::span<double> output);

 private:
  struct Term {
    std::size_t from;   // a value slot: the inputs, then the nodes in evaluation order
    double weight;
  };
  struct Node {
    CppnActivation activation;
    std::size_t first_term, terms;
  };
  std::vector<Node> nodes_;                   // in evaluation order; node i writes slot kCppnInputs + i
  std::vector<Term> terms_;
  std::vector<std::size_t> output_slot_;      // the slot of each output
  std::vector<double> values_;                // every slot's value for the input at hand
};

}  // namespace springbok
