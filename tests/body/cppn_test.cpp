// The CPPN encoding: its activations, a hand-built network's painting, the
// structural mutations (a node inserted keeps the network's function, a link
// added never closes a cycle), innovation numbers that align two lineages'
// genes in crossover, and check() on broken networks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "../evolution/fixtures.hpp"
#include "body/cppn.hpp"
#include "body/cppn_space.hpp"
#include "evolution/config.hpp"

namespace springbok {
namespace {

GenomeConfig cppn_config(std::array<int, 3> grid, int materials) {
  GenomeConfig g = default_config().genome;
  g.kind = GenomeKind::morphology;
  g.encoding = MorphologyEncoding::cppn;
  g.grid = grid;
  g.materials = materials;
  return g;
}

CppnSpace space_of(const GenomeConfig& g) { return CppnSpace(g, default_config().body, default_config().physics); }

// a network with linear outputs and no links: the links are the test's
CppnGenome bare_network(const CppnSpace& space, Rng& rng) {
  auto g = std::get<CppnGenome>(space.random(rng));
  for (auto& a : g.node_activation) a = static_cast<std::int32_t>(CppnActivation::linear);
  g.link_innovation.clear(), g.link_from.clear(), g.link_to.clear(), g.link_weight.clear(), g.link_enabled.clear();
  return g;
}

constexpr std::uint64_t kX = 0, kZ = 2, kBias = 4;

// every output of the network at every cell centre of `dims`
std::vector<double> outputs_everywhere(const CppnGenome& g, std::size_t outputs, std::array<int, 3> dims) {
  CppnNetwork network(g, outputs);
  std::vector<double> all, out(outputs);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        network.evaluate(cppn_cell_input(i, j, k, dims), out);
        all.insert(all.end(), out.begin(), out.end());
      }
  return all;
}

TEST(CppnActivations, HaveTheirShapes) {
  EXPECT_DOUBLE_EQ(activate(CppnActivation::sine, std::numbers::pi / 2), 1.0);
  EXPECT_EQ(activate(CppnActivation::gaussian, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(activate(CppnActivation::gaussian, 1.0), 2.0 * std::exp(-1.0) - 1.0);
  EXPECT_EQ(activate(CppnActivation::gaussian, 0.5), activate(CppnActivation::gaussian, -0.5));
  EXPECT_EQ(activate(CppnActivation::sigmoid, 0.0), 0.0);
  EXPECT_EQ(activate(CppnActivation::sigmoid, 1e3), 1.0);
  EXPECT_EQ(activate(CppnActivation::sigmoid, -1e3), -1.0);
  EXPECT_EQ(activate(CppnActivation::linear, -2.5), -2.5);
  EXPECT_EQ(activate(CppnActivation::absolute, -2.5), 2.5);
  for (const auto& [name, a] : kCppnActivationNames) EXPECT_EQ(name_of(a), name);
}

TEST(CppnPaint, ACellsInputIsItsCentreScaledToTheGrid) {
  const auto in = cppn_cell_input(0, 0, 2, {4, 1, 3});   // one cell along y: at 0
  EXPECT_EQ(in[0], -0.75);
  EXPECT_EQ(in[1], 0.0);
  EXPECT_DOUBLE_EQ(in[2], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(in[3], std::hypot(0.75, 2.0 / 3.0));
  EXPECT_EQ(in[4], 1.0);
}

TEST(CppnPaint, PresenceAndMaterialFollowTheNetwork) {
  // presence = x: the cells with x > 0, the far half along x; material 0 above
  // the middle (output 1 = z), material 1 below it (output 2 = -z)
  const auto space = space_of(cppn_config({4, 2, 4}, 2));
  Rng rng({1, 0, 0, 0, Stream::initial});
  CppnGenome g = bare_network(space, rng);
  append_cppn_link(g, kX, cppn_output_id(0), 1.0);
  append_cppn_link(g, kZ, cppn_output_id(1), 1.0);
  append_cppn_link(g, kZ, cppn_output_id(2), -1.0);
  ASSERT_EQ(space.check(g), "");
  const VoxelGrid grid = space.paint(g);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i)
        EXPECT_EQ(grid.cells[grid.index(i, j, k)], i < 2 ? 0 : k >= 2 ? 1 : 2) << i << " " << j << " " << k;
  EXPECT_EQ(space.decode(g).masses.size(), 3u * 3u * 5u);   // a 2 x 2 x 4 block of cells
}

TEST(CppnPaint, ANetworkThatFillsNothingStillHasOneCell) {
  const auto space = space_of(cppn_config({3, 3, 3}, 2));
  Rng rng({2, 0, 0, 0, Stream::initial});
  CppnGenome g = bare_network(space, rng);
  append_cppn_link(g, kBias, cppn_output_id(0), -1.0);   // presence -1 + 0.5 d: largest, still negative, at the corners
  append_cppn_link(g, 3, cppn_output_id(0), 0.5);
  const VoxelGrid grid = space.paint(g);
  EXPECT_EQ(grid.occupied(), 1u);
  EXPECT_EQ(grid.cells[0], 1);   // the first corner, material 0 (both material outputs 0: the first)
}

TEST(CppnPaint, AHiddenLayerComposes) {
  // presence = |x| - 0.5 through an absolute-value hidden node: the two outer
  // slabs along x of a 4-cell grid
  const auto space = space_of(cppn_config({4, 1, 1}, 1));
  Rng rng({3, 0, 0, 0, Stream::initial});
  CppnGenome g = bare_network(space, rng);
  const std::uint64_t hidden = cppn_split_node_id(12345);
  g.node_id.push_back(hidden);
  g.node_activation.push_back(static_cast<std::int32_t>(CppnActivation::absolute));
  append_cppn_link(g, kX, hidden, 1.0);
  append_cppn_link(g, hidden, cppn_output_id(0), 1.0);
  append_cppn_link(g, kBias, cppn_output_id(0), -0.5);
  ASSERT_EQ(space.check(g), "");
  EXPECT_EQ(space.paint(g).cells, (std::vector<std::int32_t>{1, 0, 0, 1}));
}

TEST(CppnMutation, AnInsertedNodeKeepsTheNetworksFunction) {
  const GenomeConfig config = cppn_config({5, 4, 3}, 3);
  const auto space = space_of(config);
  for (std::uint32_t i = 0; i < 100; ++i) {
    Rng init({4, 0, 0, i, Stream::initial}), rng({4, 0, 1, i, Stream::mutation});
    auto g = std::get<CppnGenome>(space.random(init));
    for (int n = 0; n < 3; ++n) {
      const auto before = outputs_everywhere(g, space.outputs(), config.grid);
      const std::size_t nodes = g.node_id.size(), links = g.link_innovation.size();
      space.add_node(g, rng);
      ASSERT_EQ(space.check(g), "") << i;
      ASSERT_EQ(g.node_id.size(), nodes + 1) << i;
      ASSERT_EQ(g.link_innovation.size(), links + 2) << i;
      const auto after = outputs_everywhere(g, space.outputs(), config.grid);
      for (std::size_t v = 0; v < before.size(); ++v) ASSERT_NEAR(after[v], before[v], 1e-12) << i << " " << v;
    }
  }
}

TEST(CppnMutation, AddedLinksNeverCloseACycleAndStopWhenEveryPairIsLinked) {
  GenomeConfig config = cppn_config({3, 3, 3}, 2);
  config.hidden_nodes = 4;
  const auto space = space_of(config);
  Rng init({5, 0, 0, 0, Stream::initial}), rng({5, 0, 1, 0, Stream::mutation});
  auto g = std::get<CppnGenome>(space.random(init));
  for (int n = 0; n < 4; ++n) space.add_node(g, rng);
  ASSERT_EQ(g.node_id.size(), space.outputs() + 4);
  std::size_t links = g.link_innovation.size();
  for (int step = 0; step < 200; ++step) {
    space.add_link(g, rng);
    ASSERT_EQ(space.check(g), "") << step;
    if (g.link_innovation.size() == links) break;   // nothing left to add
    links = g.link_innovation.size();
  }
  // saturated: in an acyclic order of the 4 hidden nodes every input and
  // earlier hidden node links to every later hidden node and every output
  const std::size_t inputs = kCppnInputs, hidden = 4, outs = space.outputs();
  EXPECT_EQ(links, inputs * (hidden + outs) + hidden * (hidden - 1) / 2 + hidden * outs);
  space.add_node(g, rng);   // at the node limit
  EXPECT_EQ(g.node_id.size(), outs + 4);
}

TEST(CppnCrossover, TheSameInsertionInTwoLineagesAlignsItsGenes) {
  const auto space = space_of(cppn_config({3, 3, 3}, 2));
  Rng ra({6, 0, 0, 0, Stream::initial}), rb({6, 0, 0, 1, Stream::initial});
  auto a = std::get<CppnGenome>(space.random(ra));
  auto b = std::get<CppnGenome>(space.random(rb));
  // random genomes start with the same links: their innovations agree
  EXPECT_EQ(a.link_innovation, b.link_innovation);
  // the same link split in both, by streams that differ everywhere else
  Rng sa({6, 1, 0, 0, Stream::mutation}), sb({6, 1, 0, 0, Stream::mutation});
  space.add_node(a, sa);
  space.add_node(b, sb);
  ASSERT_EQ(a.node_id.back(), b.node_id.back());
  ASSERT_EQ(a.link_innovation.back(), b.link_innovation.back());
  b.link_weight.back() = a.link_weight.back() == 2.0 ? 2.5 : 2.0;   // tell the parents' copies apart
  // the child keeps a's structure and takes matching genes from either parent
  int from_b = 0;
  for (std::uint32_t i = 0; i < 64; ++i) {
    Rng cross({6, 0, 0, i, Stream::crossover});
    const auto child = std::get<CppnGenome>(space.crossover(a, b, cross));
    ASSERT_EQ(space.check(child), "");
    EXPECT_EQ(child.link_innovation, a.link_innovation);
    EXPECT_EQ(child.node_id, a.node_id);
    from_b += child.link_weight.back() == b.link_weight.back();
  }
  EXPECT_GT(from_b, 10);
  EXPECT_LT(from_b, 54);
}

TEST(CppnCheck, CatchesBrokenNetworks) {
  const auto space = space_of(cppn_config({3, 3, 3}, 2));
  Rng rng({7, 0, 0, 0, Stream::initial}), mut({7, 0, 1, 0, Stream::mutation});
  auto g = std::get<CppnGenome>(space.random(rng));
  space.add_node(g, mut);
  ASSERT_EQ(space.check(g), "");
  const std::uint64_t hidden = g.node_id.back();
  const auto problem = [&](auto&& breaks) {
    auto bad = g;
    breaks(bad);
    return space.check(bad);
  };
  EXPECT_EQ(problem([&](CppnGenome& b) { append_cppn_link(b, cppn_output_id(0), hidden, 1.0); }),
            "link " + std::to_string(g.link_from.size()) + " (5 -> " + std::to_string(hidden) +
                "): reads a node that is neither an input nor a hidden node of the genome");
  // the hidden node feeds an output; that output cannot feed it back, nor can
  // a second hidden node close a loop through it
  auto looped = g;
  const std::uint64_t second = cppn_split_node_id(99);
  looped.node_id.push_back(second);
  looped.node_activation.push_back(0);
  append_cppn_link(looped, hidden, second, 1.0);
  append_cppn_link(looped, second, hidden, 1.0);
  EXPECT_EQ(space.check(looped), "the cppn's links make a cycle");
  EXPECT_NE(problem([](CppnGenome& b) { b.link_innovation[0] ^= 1; }).find("is not its ends'"), std::string::npos);
  EXPECT_NE(problem([](CppnGenome& b) { append_cppn_link(b, b.link_from[0], b.link_to[0], 0.5); })
                .find("a second link between the same nodes"),
            std::string::npos);
  EXPECT_NE(problem([](CppnGenome& b) { b.link_weight[0] = 3.5; }).find("weight"), std::string::npos);
  EXPECT_NE(problem([](CppnGenome& b) { b.node_activation[0] = kCppnActivations; }).find("activation 5"),
            std::string::npos);
  EXPECT_NE(problem([](CppnGenome& b) { b.node_id[1] = 99; }).find("expected output 6"), std::string::npos);
  EXPECT_NE(problem([](CppnGenome& b) { b.node_id.back() = 1234; }).find("is not a hidden node's"), std::string::npos);
  EXPECT_NE(problem([](CppnGenome& b) { b.link_enabled[0] = 2; }).find("enabled is 2"), std::string::npos);
  EXPECT_NE(problem([](CppnGenome& b) { b.link_to.pop_back(); }), "");
  EXPECT_NE(check_cppn_network(g, space.outputs(), 0, Range{-3.0, 3.0}).find("more than 0"), std::string::npos);
}

TEST(CppnDecode, IsPureAndFillsTenCubedGrids) {
  const auto space = space_of(cppn_config({10, 10, 10}, 4));
  std::set<std::size_t> sizes;
  for (std::uint32_t i = 0; i < 20; ++i) {
    Rng a({8, 0, 0, i, Stream::initial}), b({8, 0, 0, i, Stream::initial});
    const Genome g = space.random(a);
    EXPECT_EQ(test::spec_bits(space.decode(g)), test::spec_bits(space.decode(space.random(b))));
    sizes.insert(space.paint(std::get<CppnGenome>(g)).occupied());
  }
  EXPECT_GT(sizes.size(), 5u);   // random networks paint bodies of many sizes
  EXPECT_GE(*sizes.begin(), 1u);
}

}  // namespace
}  // namespace springbok
