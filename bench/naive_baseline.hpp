// The reference point for "how fast is springbok": a naive object-oriented
// spring-mass simulator written the way the course notes (MECS 4510) describe
// it. An array of Mass structs and an array of Spring structs; every step
//
//   for each spring: L0 = L0_init (1 + b sin(w t + c))   (std::sin per spring)
//                    F = k (L - L0) along the spring, added to both masses
//   for each mass:   F += m g (+ drag); at or below the ground the notes'
//                    friction rule on F, then the ground's penalty -K_G z;
//                    a = F / m; v += dt a; v *= damping; p += dt v
//
// Same physics as a springbok scene with ground, friction, breathing, damping
// (and drag), so that comparing the two compares implementations, not physics.
// One difference is deliberate and documented (docs/PHYSICS.md): the notes'
// friction acts on forces, springbok's on velocities; both cost a few flops per
// node in contact. Compiled with the project's flags.
#pragma once

#include <cstdint>
#include <vector>

#include "core/model_spec.hpp"

namespace springbok::bench::naive {

struct Vec {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct Mass {
  double m;
  Vec p, v, a, F;
};

struct Spring {
  int m1, m2;
  double k, L0, b, c;  // L0 is L0_init
};

class Simulator {
 public:
  // Converts a spec. Throws std::invalid_argument for what the notes' simulator
  // does not have: anchors, locked axes, cables, an integrator other than
  // symplectic Euler, the "reaction" friction normal.
  explicit Simulator(const ModelSpec& spec);

  void step();
  void run_steps(std::uint64_t steps);

  std::size_t n_masses() const { return masses.size(); }
  std::size_t n_springs() const { return springs.size(); }

  std::vector<Mass> masses;
  std::vector<Spring> springs;
  double t = 0.0;

 private:
  double dt_, damping_, drag_, omega_;
  Vec gravity_;
  bool ground_;
  double kg_, mu_s_, mu_k_;
};

}  // namespace springbok::bench::naive
