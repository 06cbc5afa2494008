// The benchmark scenes: one ModelSpec builder per row of the standard table
// (docs/PERFORMANCE.md) and the feature variants of the 10x10x10 lattice.
// Everything is deterministic: per-spring values come from a fixed-seed
// splitmix64 stream, not from <random> distributions (whose output differs
// between standard libraries).
//
// Unless a variant says otherwise a scene has the course notes' physics, all on:
// ground contact (K_G = 1e5) with friction (mu_s 1, mu_k 0.8), breathing springs
// (b != 0, each spring its own phase), velocity damping 0.999 per step, gravity,
// symplectic Euler, dt = 1e-4, double precision. Robots rest on the ground with
// their bottom face pressed 0.1 mm into it, so contact and friction are exercised
// from the first step, and every spring at its rest length at t = 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/model_spec.hpp"

namespace springbok::bench {

// Deterministic pseudo-random numbers (splitmix64).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();                       // [0, 1)
  double uniform(double lo, double hi);   // [lo, hi)

 private:
  std::uint64_t state_;
};

inline constexpr double kPressDepth = 1e-4;  // bottom face starts this far below z = 0 [m]

// Breathing and stiffness ranges the builders draw from (uniform).
struct Variation {
  double k_lo = 10000.0, k_hi = 10000.0;  // [N/m]
  double b_lo = 0.05, b_hi = 0.15;        // breathing amplitude [-]
  double c_lo = 0.0, c_hi = 6.283185307179586;  // phase [rad]
};

// The notes' simulation and ground parameters, all features on.
ModelSpec notes_physics();

// Draws k, b, c for springs [first, first + count) of spec.
void vary_springs(ModelSpec& spec, std::size_t first, std::size_t count, const Variation& v,
                  std::uint64_t seed);

// Sets each spring's L0_init so that L0(0) = L0_init (1 + b sin c) is its length
// in the spec: a robot starts at rest instead of jumping.
void relax_springs(ModelSpec& spec);

// A cube of cells^3 cells of 0.1 m (cells = 1: the notes' single cube of 8 x 0.1 kg,
// 28 springs of k = 10,000), resting on the ground, breathing with varied phases.
ModelSpec resting_lattice(int cells, std::uint64_t seed);

ModelSpec single_cube();                   // 8 masses, 28 springs
ModelSpec lattice_3();                     // 64 masses, 468 springs
ModelSpec lattice_10();                    // 1,331 masses, 14,230 springs
ModelSpec lattice_20();                    // 9,261 masses, 108,860 springs

// 64 different 3x3x3 robots: per-spring k in [5,000, 15,000], b in [0.05, 0.15],
// c in [0, 2 pi), each robot its own seed.
std::vector<ModelSpec> batch_3(std::size_t robots = 64);

// Bodies cut from one side x side x side grid, as a morphology population has
// them some generations in: a parent with 22 of every 27 cells filled, each
// body the parent with up to 2 of every 27 cells flipped, each cell one of the
// notes' four materials (the largest face-connected piece is the body, as the
// decoder keeps it; body/voxel_body.hpp). On 3x3x3: 22 cells, up to two flipped.
std::vector<ModelSpec> morphologies(int side, std::size_t robots = 64);

// The cube of scenes/bouncing_cube.toml: dropped from 0.3 m, no breathing, no
// damping, default friction (used by the baseline's trajectory check).
ModelSpec bouncing_cube();

// Feature variants of the 10x10x10 lattice, each one change from all-on.
enum class Variant {
  all_on,              // ground, friction, breathing, damping
  free_flight,         // no ground, no gravity
  ground_no_friction,  // mu_s = mu_k = 0
  no_breathing,        // b = 0
  no_damping,          // damping = 1
  drag_on,             // plus viscous drag c = 0.5 kg/m
  cables_on,           // plus every 4th spring tension-only
  dashpots_on,         // plus a dashpot c = 2 N s/m on every spring
};
inline constexpr Variant kVariants[] = {Variant::all_on,      Variant::free_flight,
                                        Variant::ground_no_friction, Variant::no_breathing,
                                        Variant::no_damping,  Variant::drag_on,
                                        Variant::cables_on,   Variant::dashpots_on};
std::string variant_name(Variant v);         // "all_on", "free_flight", ...
std::string variant_description(Variant v);  // for tables
ModelSpec apply_variant(ModelSpec spec, Variant v);
ModelSpec lattice_10(Variant v);

}  // namespace springbok::bench
