#include "core/forces.hpp"

#include <omp.h>

#include <cmath>
#include <cstddef>

#include "core/gather.hpp"
#include "core/model.hpp"
#include "core/parallel_for.hpp"
#include "core/scratch.hpp"
#include "core/spring_pairs.hpp"

namespace springbok {

namespace {

// ---------------------------------------------------------------------------
// spring pass: force on endpoint a of every spring, independently of the others,
// in slot order (core/spring_order.hpp)

// Springs [first, last). Pointers come in as restrict arguments, not through a
// lambda's captures: that is what lets GCC vectorise the loop without alias
// checks (measured 3.4 against 5.3 ns per spring on the 10x10x10 lattice).
template <bool Breathing, bool Cables>
void spring_range(std::size_t first, std::size_t last, const std::int32_t* __restrict a,
                  const std::int32_t* __restrict b, const double* __restrict k,
                  const double* __restrict rest, const double* __restrict rs,
                  const double* __restrict rc, const std::uint8_t* __restrict cable,
                  const double* __restrict x, const double* __restrict y,
                  const double* __restrict z, double sin_wt, double cos_wt, double* __restrict fx,
                  double* __restrict fy, double* __restrict fz) {
#pragma omp simd
  for (std::size_t i = first; i < last; ++i) {
    const double dx = x[b[i]] - x[a[i]];
    const double dy = y[b[i]] - y[a[i]];
    const double dz = z[b[i]] - z[a[i]];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    double l0 = rest[i];
    if constexpr (Breathing) l0 = l0 + rs[i] * sin_wt + rc[i] * cos_wt;
    double per_length = k[i] * (len - l0) / len;  // tension / L
    if constexpr (Cables) per_length = (cable[i] && len <= l0) ? 0.0 : per_length;
    fx[i] = per_length * dx;
    fy[i] = per_length * dy;
    fz[i] = per_length * dz;
  }
}

template <bool Breathing, bool Cables>
void spring_pass(const Model& m, double t, const double* x, const double* y, const double* z,
                 StepScratch& s) {
  const std::size_t ns = m.n_springs;
  // one sin and one cos per step: L0(t) = rest + rs*sin(wt) + rc*cos(wt)
  // (times the ramp's scale, while breathing ramps in)
  const Model::BreathingPhase phase = Breathing ? m.breathing_phase(t) : Model::BreathingPhase{};
  const double sin_wt = phase.sin_wt, cos_wt = phase.cos_wt;
  const SpringSlots sl{m.slot_a.data(), m.slot_b.data(), m.slot_k.data(), m.slot_rest.data(),
                       m.slot_sin.data(), m.slot_cos.data(), m.slot_cable.data()};
  double *fx = s.spring_fx.data(), *fy = s.spring_fy.data(), *fz = s.spring_fz.data();
  const std::size_t pairs = m.n_spring_pairs, singles = ns - 2 * pairs;
  // share `me` of `threads`: its block of the pairs, then its block of the rest
  const auto range = [&](std::size_t me, std::size_t threads) {
    spring_pairs<Breathing, Cables>(pairs * me / threads, pairs * (me + 1) / threads, sl, x, y, z,
                                    sin_wt, cos_wt, fx, fy, fz);
    spring_range<Breathing, Cables>(2 * pairs + singles * me / threads,
                                    2 * pairs + singles * (me + 1) / threads, sl.a, sl.b, sl.k,
                                    sl.rest, sl.rs, sl.rc, sl.cable, x, y, z, sin_wt, cos_wt, fx,
                                    fy, fz);
  };
  if (s.threads > 1) {
#pragma omp parallel num_threads(s.threads)
    range(static_cast<std::size_t>(omp_get_thread_num()),
          static_cast<std::size_t>(omp_get_num_threads()));
  } else {
    range(0, 1);
  }
}

// ---------------------------------------------------------------------------
// node pass: gather springs, add gravity, drag and ground reaction

template <bool Ground, bool Drag, bool Normal>
void node_pass(const Model& m, const PositionsVelocities& in, const ForceOut& out,
               StepScratch& s) {
  const std::size_t n = m.n_masses;
  const double* __restrict mass = m.mass.data();
  const double *__restrict sfx = s.spring_fx.data(), *__restrict sfy = s.spring_fy.data(),
               *__restrict sfz = s.spring_fz.data();
  const double gx = m.sim.gravity[0], gy = m.sim.gravity[1], gz = m.sim.gravity[2];
  const double drag = m.sim.drag;
  const double kg = m.ground.stiffness;
  const bool reaction_normal = m.ground.normal == FrictionNormal::reaction;

  parallel_for(n, s.threads, [&](std::size_t i) {
    const Force3 springs = gather_spring_forces(m, i, sfx, sfy, sfz);
    double fx = springs.x, fy = springs.y, fz = springs.z;
    fx += mass[i] * gx;
    fy += mass[i] * gy;
    fz += mass[i] * gz;
    if constexpr (Drag) {
      const double vx = in.vx[i], vy = in.vy[i], vz = in.vz[i];
      const double c = drag * std::sqrt(vx * vx + vy * vy + vz * vz);
      fx -= c * vx;
      fy -= c * vy;
      fz -= c * vz;
    }
    if constexpr (Ground) {
      const double zi = in.z[i];
      if constexpr (Normal) {
        // friction acts at or below the plane, while the node is pressed into it
        double load = 0.0;
        if (zi <= 0.0) load = reaction_normal ? -zi * kg : (fz < 0.0 ? -fz : 0.0);
        out.normal[i] = load;
        out.at_rest[i] = (in.vx[i] == 0.0 && in.vy[i] == 0.0) ? 1 : 0;
      }
      if (zi < 0.0) fz += -zi * kg;
    }
    out.fx[i] = fx;
    out.fy[i] = fy;
    out.fz[i] = fz;
  });
}

}  // namespace

void evaluate_spring_forces(const Model& m, double t, const double* x, const double* y,
                            const double* z, StepScratch& s) {
  const Features& f = m.features;
  if (f.breathing) {
    if (f.cables) spring_pass<true, true>(m, t, x, y, z, s);
    else spring_pass<true, false>(m, t, x, y, z, s);
  } else {
    if (f.cables) spring_pass<false, true>(m, t, x, y, z, s);
    else spring_pass<false, false>(m, t, x, y, z, s);
  }
}

void evaluate_forces(const Model& m, double t, const PositionsVelocities& in, const ForceOut& out,
                     StepScratch& s) {
  const Features& f = m.features;
  evaluate_spring_forces(m, t, in.x, in.y, in.z, s);

  const bool normal = f.friction && out.normal != nullptr;
  if (f.ground) {
    if (f.drag) {
      if (normal) node_pass<true, true, true>(m, in, out, s);
      else node_pass<true, true, false>(m, in, out, s);
    } else {
      if (normal) node_pass<true, false, true>(m, in, out, s);
      else node_pass<true, false, false>(m, in, out, s);
    }
  } else {
    if (f.drag) node_pass<false, true, false>(m, in, out, s);
    else node_pass<false, false, false>(m, in, out, s);
  }
}

void spring_tensions(const Model& m, double t, const double* x, const double* y, const double* z,
                     double* tension) {
  const Model::BreathingPhase phase = m.breathing_phase(t);
  for (std::size_t i = 0; i < m.n_springs; ++i) {
    const auto a = m.spring_a[i], b = m.spring_b[i];
    const double dx = x[b] - x[a], dy = y[b] - y[a], dz = z[b] - z[a];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double l0 = m.rest_length(i, phase);
    tension[i] = (m.spring_cable[i] && len <= l0) ? 0.0 : m.spring_k[i] * (len - l0);
  }
}

}  // namespace springbok
