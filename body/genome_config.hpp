// What the genome spaces are configured with: the genome kind and its ranges,
// the body, and the physics every decoded model runs with.
#pragma once

#include <array>
#include <numbers>
#include <string>
#include <string_view>

#include "body/gene_operators.hpp"
#include "core/model_spec.hpp"
#include "core/name_table.hpp"

namespace springbok {

enum class GenomeKind {
  gait,         // per-spring k, b, c on a fixed body
  materials,    // a material per cell of a fixed voxel body, from an evolved table
  morphology,   // which cells of a grid are filled, and with what material
};

// Each genome kind's name in configs, run files and summaries.
inline constexpr NameTable<GenomeKind> kGenomeKindNames[] = {
    {"gait", GenomeKind::gait}, {"materials", GenomeKind::materials}, {"morphology", GenomeKind::morphology}};

constexpr std::string_view name_of(GenomeKind kind) { return name_in(kGenomeKindNames, kind); }

enum class MorphologyEncoding {
  direct,    // the cell array itself
  spheres,   // cells take the material of the spheres they lie in
  cppn,      // a network over a cell's position says whether it is filled, and with what
};

// Each encoding's name in configs, summaries and genomes' JSON.
inline constexpr NameTable<MorphologyEncoding> kMorphologyEncodingNames[] = {
    {"direct", MorphologyEncoding::direct}, {"spheres", MorphologyEncoding::spheres}, {"cppn", MorphologyEncoding::cppn}};

constexpr std::string_view name_of(MorphologyEncoding encoding) { return name_in(kMorphologyEncodingNames, encoding); }

// Physics of every evaluation; durations come from the fitness settings.
struct PhysicsConfig {
  SimulationParams sim;   // sim.duration and sim.omega are not used (omega is a gene)
  GroundParams ground = [] {
    GroundParams g;
    g.enabled = true;
    return g;
  }();
};

// The fixed body of the gait and materials genomes, and the cell geometry of
// every voxel body.
struct BodyConfig {
  std::string scene;               // gait: a scene file providing masses and springs; empty: a block
  ModelSpec scene_body;            // what the loader read from `scene` (masses and springs only)
  std::array<int, 3> cells{1, 1, 1};   // the block of cells (gait without a scene, materials)
  double cell_size = 0.1;          // [m]
  double mass_per_node = 0.1;      // [kg]
};

struct GenomeConfig {
  GenomeKind kind = GenomeKind::morphology;
  // gene ranges; the phase range is periodic: [lo, hi), hi folding onto lo
  Range k{1000.0, 20000.0};                                 // [N/m]
  Range b{0.0, 0.25};                                       // [-]
  Range c{0.0, 2.0 * std::numbers::pi};                     // [rad]
  Range omega{2.0 * std::numbers::pi, 2.0 * std::numbers::pi};  // [rad/s]; lo == hi: fixed
  double sigma = 0.1;              // Gaussian mutation step, as a fraction of a range's width
  // materials and morphology
  int materials = 4;               // table size (the notes' four to start)
  bool evolve_table = true;        // false: the table stays the starting one
  double damping_ratio = 0.0;      // every material's internal damping ratio (body/voxel_body.hpp) [-]
  // morphology
  MorphologyEncoding encoding = MorphologyEncoding::direct;
  std::array<int, 3> grid{6, 6, 6};    // cells along x, y, z
  double fill = 0.5;               // direct: chance a random genome's cell is filled
  int min_spheres = 1, max_spheres = 8;
  Range radius{0.9, 2.5};          // [cells]
  Range weight{-3.0, 3.0};         // cppn: a link's weight
  int hidden_nodes = 16;           // cppn: hidden nodes at most
};

constexpr int kMaxGridCells = 10;         // per axis: a morphology grid of 10 x 10 x 10 at most
constexpr int kMaxBlockCells = 20;        // per axis: a gait or materials block of 20 x 20 x 20 at most
constexpr int kMaxMaterials = 16;
constexpr int kMaxCppnHiddenNodes = 64;

}  // namespace springbok
