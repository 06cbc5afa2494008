#include "core/lane_pair.hpp"

// SSE2, which every x86-64 CPU has; elsewhere no model shares lanes and each
// runs alone through run()
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/coulomb.hpp"
#include "core/model.hpp"
#include "core/spring_pairs.hpp"
#include "core/state.hpp"

namespace springbok {

namespace {

bool same_features(const Features& a, const Features& b) {
  return a.ground == b.ground && a.friction == b.friction && a.drag == b.drag &&
         a.damping == b.damping && a.breathing == b.breathing && a.cables == b.cables;
}

#if defined(__SSE2__)
// A per-mass or per-slot array of both models, element i of model r at [2 i + r].
std::vector<double> side_by_side(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(2 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    out[2 * i] = a[i];
    out[2 * i + 1] = b[i];
  }
  return out;
}

void split(const std::vector<double>& both, std::vector<double>& a, std::vector<double>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = both[2 * i];
    b[i] = both[2 * i + 1];
  }
}

// Both lanes of one constant.
__m128d both(double v) { return _mm_set1_pd(v); }
// Lane 0 from model a, lane 1 from model b.
__m128d lanes(double a, double b) { return _mm_set_pd(b, a); }
__m128d negate(__m128d v) { return _mm_xor_pd(v, _mm_set1_pd(-0.0)); }
// where mask: yes, elsewhere: no (bit for bit, SSE2 has no blend)
__m128d select(__m128d mask, __m128d yes, __m128d no) {
  return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no));
}

struct LanePair {
  const Model& a;  // the shared shape (spring ends, lists) and parameters
  std::size_t n, ns;
  // per model, side by side
  std::vector<double> mass, inv_mass, free_x, free_y, free_z;  // 2 n
  std::vector<double> k, rest, rest_sin, rest_cos;             // 2 ns
  std::vector<std::int64_t> cable;                              // 2 ns: all ones for a cable
  std::vector<double> x, y, z, vx, vy, vz;                      // 2 n: the states
  std::vector<double> fx, fy, fz;                               // 2 ns: each slot's force on end a
  __m128d origin_x, origin_y, origin_z, radius2, speed2;        // divergence bounds
};

// One step of both models; false when either left its bounds (or went NaN).
template <bool Ground, bool Friction, bool Damping, bool Breathing, bool Cables>
bool step_both(LanePair& p, double t) {
  const Model& m = p.a;
  const Model::BreathingPhase phase = Breathing ? m.breathing_phase(t) : Model::BreathingPhase{};
  const __m128d sin_wt = both(phase.sin_wt), cos_wt = both(phase.cos_wt);
  const std::int32_t *slot_a = m.slot_a.data(), *slot_b = m.slot_b.data();
  const double *x = p.x.data(), *y = p.y.data(), *z = p.z.data();
  double *fx = p.fx.data(), *fy = p.fy.data(), *fz = p.fz.data();

  // spring pass: the paired pass's two_springs, lane r for model r
  for (std::size_t s = 0; s < p.ns; ++s) {
    const std::size_t a = 2 * static_cast<std::size_t>(slot_a[s]),
                      b = 2 * static_cast<std::size_t>(slot_b[s]), i = 2 * s;
    __m128d cable = _mm_setzero_pd();
    if constexpr (Cables)
      cable = _mm_castsi128_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(&p.cable[i])));
    two_springs<Breathing, Cables>({x + a, x + b, y + a, y + b, z + a, z + b}, &p.k[i],
                                   &p.rest[i], &p.rest_sin[i], &p.rest_cos[i], cable, sin_wt,
                                   cos_wt, fx + i, fy + i, fz + i);
  }

  // mass pass: the operations of mass_range in core/symplectic_kernel.cpp
  const double dt = m.sim.dt;
  const __m128d dt2 = both(dt), d2 = both(m.sim.damping);
  const __m128d gx = both(m.sim.gravity[0]), gy = both(m.sim.gravity[1]),
                gz = both(m.sim.gravity[2]);
  const __m128d kg = both(m.ground.stiffness), zero = _mm_setzero_pd();
  const bool reaction_normal = m.ground.normal == FrictionNormal::reaction;
  const std::int32_t* list = m.node_spring.data();
  int sane = 3;
  for (std::size_t i = 0; i < p.n; ++i) {
    const std::size_t at = 2 * i;
    __m128d sx = zero, sy = zero, sz = zero;
    const std::int32_t first = m.node_spring_start[i], split_at = m.node_spring_split[i],
                       last = m.node_spring_start[i + 1];
    for (std::int32_t j = first; j < split_at; ++j) {
      const std::size_t s = 2 * static_cast<std::size_t>(list[j]);
      sx = _mm_add_pd(sx, _mm_loadu_pd(fx + s));
      sy = _mm_add_pd(sy, _mm_loadu_pd(fy + s));
      sz = _mm_add_pd(sz, _mm_loadu_pd(fz + s));
    }
    for (std::int32_t j = split_at; j < last; ++j) {
      const std::size_t s = 2 * static_cast<std::size_t>(list[j]);
      sx = _mm_sub_pd(sx, _mm_loadu_pd(fx + s));
      sy = _mm_sub_pd(sy, _mm_loadu_pd(fy + s));
      sz = _mm_sub_pd(sz, _mm_loadu_pd(fz + s));
    }
    const __m128d mass = _mm_loadu_pd(&p.mass[at]);
    const __m128d f_x = _mm_add_pd(sx, _mm_mul_pd(mass, gx));
    const __m128d f_y = _mm_add_pd(sy, _mm_mul_pd(mass, gy));
    __m128d f_z = _mm_add_pd(sz, _mm_mul_pd(mass, gz));
    __m128d ux = _mm_loadu_pd(&p.vx[at]), uy = _mm_loadu_pd(&p.vy[at]),
            uz = _mm_loadu_pd(&p.vz[at]);
    __m128d normal = zero;
    if constexpr (Ground) {
      const __m128d zi = _mm_loadu_pd(&p.z[at]);
      const __m128d depth_force = _mm_mul_pd(negate(zi), kg);  // -z K_G
      if constexpr (Friction) {
        const __m128d pressed = reaction_normal
                                    ? depth_force
                                    : _mm_and_pd(_mm_cmplt_pd(f_z, zero), negate(f_z));
        normal = _mm_and_pd(_mm_cmple_pd(zi, zero), pressed);
      }
      f_z = select(_mm_cmplt_pd(zi, zero), _mm_add_pd(f_z, depth_force), f_z);
    }
    const __m128d at_rest = _mm_and_pd(_mm_cmpeq_pd(ux, zero), _mm_cmpeq_pd(uy, zero));
    const __m128d im = _mm_loadu_pd(&p.inv_mass[at]);
    ux = _mm_add_pd(ux, _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(dt2, f_x), im), _mm_loadu_pd(&p.free_x[at])));
    uy = _mm_add_pd(uy, _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(dt2, f_y), im), _mm_loadu_pd(&p.free_y[at])));
    uz = _mm_add_pd(uz, _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(dt2, f_z), im), _mm_loadu_pd(&p.free_z[at])));
    if constexpr (Friction) {
      const int sliding = _mm_movemask_pd(
          _mm_and_pd(_mm_cmpgt_pd(normal, zero), _mm_cmpneq_pd(im, zero)));
      if (sliding != 0) {
        // friction's branches, lane by lane, as the one-model kernel takes them
        alignas(16) double vxs[2], vys[2], ns[2], fxs[2], fys[2];
        _mm_store_pd(vxs, ux);
        _mm_store_pd(vys, uy);
        _mm_store_pd(ns, normal);
        _mm_store_pd(fxs, f_x);
        _mm_store_pd(fys, f_y);
        const int rest_lanes = _mm_movemask_pd(at_rest);
        for (int r = 0; r < 2; ++r)
          if (sliding & (1 << r))
            coulomb(vxs[r], vys[r], ns[r], fxs[r], fys[r], (rest_lanes & (1 << r)) != 0,
                    p.mass[at + r], dt, m.ground.mu_s, m.ground.mu_k);
        ux = _mm_load_pd(vxs);
        uy = _mm_load_pd(vys);
      }
    }
    if constexpr (Damping) {
      ux = _mm_mul_pd(ux, d2);
      uy = _mm_mul_pd(uy, d2);
      uz = _mm_mul_pd(uz, d2);
    }
    _mm_storeu_pd(&p.vx[at], ux);
    _mm_storeu_pd(&p.vy[at], uy);
    _mm_storeu_pd(&p.vz[at], uz);
    const __m128d px = _mm_add_pd(_mm_loadu_pd(&p.x[at]), _mm_mul_pd(dt2, ux));
    const __m128d py = _mm_add_pd(_mm_loadu_pd(&p.y[at]), _mm_mul_pd(dt2, uy));
    const __m128d pz = _mm_add_pd(_mm_loadu_pd(&p.z[at]), _mm_mul_pd(dt2, uz));
    _mm_storeu_pd(&p.x[at], px);
    _mm_storeu_pd(&p.y[at], py);
    _mm_storeu_pd(&p.z[at], pz);
    const __m128d rx = _mm_sub_pd(px, p.origin_x), ry = _mm_sub_pd(py, p.origin_y),
                  rz = _mm_sub_pd(pz, p.origin_z);
    const __m128d r2 =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(rx, rx), _mm_mul_pd(ry, ry)), _mm_mul_pd(rz, rz));
    const __m128d v2 =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(ux, ux), _mm_mul_pd(uy, uy)), _mm_mul_pd(uz, uz));
    sane &= _mm_movemask_pd(_mm_and_pd(_mm_cmple_pd(r2, p.radius2), _mm_cmple_pd(v2, p.speed2)));
  }
  return sane == 3;
}

template <bool Ground, bool Friction, bool Damping, bool Breathing, bool Cables>
bool steps_both(LanePair& p, double& t, std::uint64_t steps) {
  const double dt = p.a.sim.dt;
  for (std::uint64_t k = 0; k < steps; ++k) {
    if (!step_both<Ground, Friction, Damping, Breathing, Cables>(p, t)) return false;
    t += dt;
  }
  return true;
}

// The step compiled for exactly the features the two models use.
template <bool Ground, bool Friction>
bool dispatch(LanePair& p, double& t, std::uint64_t steps) {
  const Features& f = p.a.features;
  const int which = (f.damping ? 4 : 0) | (f.breathing ? 2 : 0) | (f.cables ? 1 : 0);
  switch (which) {
    case 0: return steps_both<Ground, Friction, false, false, false>(p, t, steps);
    case 1: return steps_both<Ground, Friction, false, false, true>(p, t, steps);
    case 2: return steps_both<Ground, Friction, false, true, false>(p, t, steps);
    case 3: return steps_both<Ground, Friction, false, true, true>(p, t, steps);
    case 4: return steps_both<Ground, Friction, true, false, false>(p, t, steps);
    case 5: return steps_both<Ground, Friction, true, false, true>(p, t, steps);
    case 6: return steps_both<Ground, Friction, true, true, false>(p, t, steps);
    default: return steps_both<Ground, Friction, true, true, true>(p, t, steps);
  }
}

std::vector<std::int64_t> cable_masks(const Model& a, const Model& b) {
  std::vector<std::int64_t> out(2 * a.n_springs);
  for (std::size_t s = 0; s < a.n_springs; ++s) {
    out[2 * s] = a.slot_cable[s] ? -1 : 0;
    out[2 * s + 1] = b.slot_cable[s] ? -1 : 0;
  }
  return out;
}

RunResult result_of(const Model& m, const State& st, const Vec3& com_start, std::uint64_t steps,
                    double wall_s) {
  RunResult r;
  r.t_end = st.t;
  r.steps = steps;
  r.force_evaluations = steps;  // symplectic Euler: one per step
  r.com_start = com_start;
  r.com_end = center_of_mass(m, st);
  r.displacement = std::hypot(r.com_end[0] - com_start[0], r.com_end[1] - com_start[1]);
  r.threads = 1;
  r.wall_s = wall_s;
  if (wall_s > 0.0)
    r.spring_evals_per_s = static_cast<double>(steps) * static_cast<double>(m.n_springs) / wall_s;
  return r;
}

#endif  // __SSE2__

}  // namespace

bool can_share_lanes(const Model& a, const Model& b) {
#if !defined(__SSE2__)
  return false;
#endif
  const SimulationParams &sa = a.sim, &sb = b.sim;
  const GroundParams &ga = a.ground, &gb = b.ground;
  return sa.integrator == Integrator::symplectic_euler &&
         sb.integrator == Integrator::symplectic_euler && !a.features.drag &&
         same_features(a.features, b.features) && sa.dt == sb.dt &&
         sa.duration == sb.duration && sa.omega == sb.omega &&
         sa.breathing_ramp == sb.breathing_ramp && sa.gravity == sb.gravity &&
         sa.damping == sb.damping && ga.enabled == gb.enabled && ga.stiffness == gb.stiffness &&
         ga.mu_s == gb.mu_s && ga.mu_k == gb.mu_k && ga.normal == gb.normal &&
         a.n_masses == b.n_masses && a.n_springs == b.n_springs && a.slot_a == b.slot_a &&
         a.slot_b == b.slot_b && a.node_spring_start == b.node_spring_start &&
         a.node_spring_split == b.node_spring_split && a.node_spring == b.node_spring;
}

std::optional<std::array<RunResult, 2>> run_lane_pair(const Model& a, const Model& b, State& sa,
                                                      State& sb, const RunOptions& options) {
  if (!can_share_lanes(a, b) || sa.t != sb.t)
    throw std::invalid_argument("run_lane_pair: the two models cannot share lanes");
  if (options.track_energy || options.observer != nullptr)
    throw std::invalid_argument("run_lane_pair: no energy ledger or observer side by side");
#if defined(__SSE2__)
  const auto wall_start = std::chrono::steady_clock::now();
  LanePair p{a,
             a.n_masses,
             a.n_springs,
             side_by_side(a.mass, b.mass),
             side_by_side(a.inv_mass, b.inv_mass),
             side_by_side(a.free_x, b.free_x),
             side_by_side(a.free_y, b.free_y),
             side_by_side(a.free_z, b.free_z),
             side_by_side(a.slot_k, b.slot_k),
             side_by_side(a.slot_rest, b.slot_rest),
             side_by_side(a.slot_sin, b.slot_sin),
             side_by_side(a.slot_cos, b.slot_cos),
             cable_masks(a, b),
             side_by_side(sa.x, sb.x),
             side_by_side(sa.y, sb.y),
             side_by_side(sa.z, sb.z),
             side_by_side(sa.vx, sb.vx),
             side_by_side(sa.vy, sb.vy),
             side_by_side(sa.vz, sb.vz),
             std::vector<double>(2 * a.n_springs),
             std::vector<double>(2 * a.n_springs),
             std::vector<double>(2 * a.n_springs),
             {}, {}, {}, {}, {}};
  const RunBounds ba = run_bounds(a, sa, options), bb = run_bounds(b, sb, options);
  p.origin_x = lanes(ba.origin[0], bb.origin[0]);
  p.origin_y = lanes(ba.origin[1], bb.origin[1]);
  p.origin_z = lanes(ba.origin[2], bb.origin[2]);
  p.radius2 = lanes(ba.radius2, bb.radius2);
  p.speed2 = lanes(ba.speed2, bb.speed2);
  const Vec3 com_a = center_of_mass(a, sa), com_b = center_of_mass(b, sb);

  const auto steps = static_cast<std::uint64_t>(std::llround(a.sim.duration / a.sim.dt));
  double t = sa.t;
  const Features& f = a.features;
  const bool sane = !f.ground     ? dispatch<false, false>(p, t, steps)
                    : !f.friction ? dispatch<true, false>(p, t, steps)
                                  : dispatch<true, true>(p, t, steps);
  if (!sane) return std::nullopt;

  for (State* st : {&sa, &sb}) st->t = t;
  split(p.x, sa.x, sb.x);
  split(p.y, sa.y, sb.y);
  split(p.z, sa.z, sb.z);
  split(p.vx, sa.vx, sb.vx);
  split(p.vy, sa.vy, sb.vy);
  split(p.vz, sa.vz, sb.vz);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return std::array<RunResult, 2>{result_of(a, sa, com_a, steps, 0.5 * wall),
                                  result_of(b, sb, com_b, steps, 0.5 * wall)};
#else
  return std::nullopt;  // not reached: can_share_lanes is false
#endif
}

}  // namespace springbok
