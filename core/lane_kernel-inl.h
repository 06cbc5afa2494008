// The step's passes for one Highway target (core/lane_kernel.hpp says what
// they do); core/lane_kernel.cpp includes this once per target, each time in
// that target's namespace. Everything here is written over a Highway tag D of
// L = Lanes(D) doubles: L robots of a view side by side (element (i, r) at
// [i W + r]), or, for a view of width 1, L springs of one run of consecutive
// ends. The physics itself is core/spring_law-inl.h and core/mass_law-inl.h.

// per-target include guard (Highway's toggle)
#if defined(SPRINGBOK_CORE_LANE_KERNEL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SPRINGBOK_CORE_LANE_KERNEL_INL_H_
#undef SPRINGBOK_CORE_LANE_KERNEL_INL_H_
#else
#define SPRINGBOK_CORE_LANE_KERNEL_INL_H_
#endif

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/forces.hpp"
#include "core/lane_kernel.hpp"
#include "core/lane_ops.hpp"
#include "core/lane_view.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace springbok {
namespace HWY_NAMESPACE {

#include "core/mass_law-inl.h"
#include "core/spring_law-inl.h"

namespace hn = hwy::HWY_NAMESPACE;

// The widest register of doubles this target steps with: 1 on the scalar
// target (the reference), at most 8.
#if HWY_TARGET == HWY_SCALAR || HWY_TARGET == HWY_EMU128
inline constexpr std::size_t kMaxWidth = 1;
#else
inline constexpr std::size_t kMaxWidth = std::min<std::size_t>(8, HWY_LANES(double));
#endif

template <std::size_t L>
using Tag = hn::FixedTag<double, L>;
template <class D>
using V = hn::Vec<D>;
template <class D>
using M = hn::Mask<D>;

// Calls f(std::integral_constant<bool, b>) so that a run-time flag picks a
// template instance.
template <class F>
HWY_INLINE void with_flag(bool b, F&& f) {
  if (b) f(std::true_type{});
  else f(std::false_type{});
}

template <class D>
HWY_INLINE MassLaw<V<D>> mass_law(D d, const Model& m) {
  return mass_law_of<V<D>>(m, [d](double v) { return hn::Set(d, v); });
}

// ---------------------------------------------------------------------------
// the spring pass: each slot's force on its end a

struct SpringPass {
  const LaneView& view;
  const double *x, *y, *z;  // positions, side by side
  double *fx, *fy, *fz;     // out: per slot, side by side
  double *energy, *power;   // out with the ledger (width 1): per slot
  double sin_wt, cos_wt;    // breathing phase at t
  double rate_a, rate_b;    // dL0/dt coefficients at t (ledger)
};

// L springs whose ends a sit at positions [ea, ea + L) and ends b at
// [eb, eb + L), their parameters and outputs at [p, p + L).
template <bool Breathing, bool Cables, bool Ledger, class D>
HWY_INLINE void spring_lanes(D d, const SpringPass& in, std::size_t ea, std::size_t eb,
                             std::size_t p) {
  const LaneView& v = in.view;
  V<D> l0 = hn::LoadU(d, v.rest + p);
  if constexpr (Breathing)
    l0 = rest_length(l0, hn::LoadU(d, v.rest_sin + p), hn::LoadU(d, v.rest_cos + p),
                     hn::Set(d, in.sin_wt), hn::Set(d, in.cos_wt));
  M<D> cable = hn::FirstN(d, 0);
  if constexpr (Cables) cable = hn::Ne(hn::LoadU(d, v.cable + p), hn::Zero(d));
  const SpringTerms<V<D>> s = spring_terms<Cables>(
      hn::LoadU(d, in.x + ea), hn::LoadU(d, in.y + ea), hn::LoadU(d, in.z + ea),
      hn::LoadU(d, in.x + eb), hn::LoadU(d, in.y + eb), hn::LoadU(d, in.z + eb),
      hn::LoadU(d, v.k + p), l0, cable);
  hn::StoreU(Mul(s.per_length, s.dx), d, in.fx + p);
  hn::StoreU(Mul(s.per_length, s.dy), d, in.fy + p);
  hn::StoreU(Mul(s.per_length, s.dz), d, in.fz + p);
  if constexpr (Ledger) {
    hn::StoreU(spring_energy(s, hn::Set(d, 0.5)), d, in.energy + p);
    if constexpr (Breathing) {
      const V<D> rate = rest_length_rate(hn::LoadU(d, v.rest_sin + p), hn::LoadU(d, v.rest_cos + p),
                                         hn::Set(d, in.rate_a), hn::Set(d, in.rate_b));
      hn::StoreU(actuation_power(s, rate), d, in.power + p);
    }
  }
}

// Width 1: the runs of R springs from slot `begin`, share `me` of `threads`,
// each run as R / L registers of L springs.
template <std::size_t R, bool Breathing, bool Cables, bool Ledger>
HWY_INLINE void spring_runs(const SpringPass& in, std::size_t begin, std::size_t runs,
                            std::size_t me, std::size_t threads) {
  constexpr std::size_t L = std::min(R, kMaxWidth);
  const Tag<L> d;
  const std::int32_t *a = in.view.shape->slot_a.data(), *b = in.view.shape->slot_b.data();
  const std::size_t first = begin + R * (runs * me / threads),
                    last = begin + R * (runs * (me + 1) / threads);
  for (std::size_t p = first; p < last; p += L)
    spring_lanes<Breathing, Cables, Ledger>(d, in, static_cast<std::size_t>(a[p]),
                                            static_cast<std::size_t>(b[p]), p);
}

template <std::size_t W, bool Breathing, bool Cables, bool Ledger>
void spring_pass(const SpringPass& in, std::size_t me, std::size_t threads) {
  const Model& m = *in.view.shape;
  if constexpr (W == 1) {
    const SpringRuns& r = m.spring_runs;
    spring_runs<8, Breathing, Cables, Ledger>(in, 0, r.eights, me, threads);
    spring_runs<4, Breathing, Cables, Ledger>(in, r.fours_begin(), r.fours, me, threads);
    spring_runs<2, Breathing, Cables, Ledger>(in, r.pairs_begin(), r.pairs, me, threads);
    spring_runs<1, Breathing, Cables, Ledger>(in, r.singles_begin(),
                                              m.n_springs - r.singles_begin(), me, threads);
  } else {
    // one slot of all W robots per register
    const Tag<W> d;
    const std::int32_t *a = m.slot_a.data(), *b = m.slot_b.data();
    const std::size_t ns = m.n_springs;
    for (std::size_t s = ns * me / threads; s < ns * (me + 1) / threads; ++s)
      spring_lanes<Breathing, Cables, Ledger>(d, in, W * static_cast<std::size_t>(a[s]),
                                              W * static_cast<std::size_t>(b[s]), W * s);
  }
}

// The spring pass of a view at time t, on scratch.threads threads (width 1).
template <std::size_t W>
void run_spring_pass(const LaneView& v, double t, const double* x, const double* y,
                     const double* z, StepScratch& s, bool ledger) {
  ledger = ledger && !s.spring_energy.empty();  // a scratch made with the ledger on
  const Model& m = *v.shape;
  const Features& f = m.features;
  const Model::BreathingPhase phase = f.breathing ? m.breathing_phase(t) : Model::BreathingPhase{};
  const Model::BreathingRate rate = f.breathing && ledger ? m.breathing_rate(t) : Model::BreathingRate{};
  if (ledger) s.ledger_time = t;
  const SpringPass in{v, x, y, z, s.spring_fx.data(), s.spring_fy.data(), s.spring_fz.data(),
                      s.spring_energy.data(), s.spring_power.data(), phase.sin_wt, phase.cos_wt,
                      rate.a, rate.b};
  with_flag(f.breathing, [&](auto breathing) {
    with_flag(f.cables, [&](auto cables) {
      with_flag(W == 1 && ledger, [&](auto track) {
        constexpr bool Breathing = decltype(breathing)::value, Cables = decltype(cables)::value;
        constexpr bool Ledger = W == 1 && decltype(track)::value;
        if (W == 1 && s.threads > 1) {
#pragma omp parallel num_threads(s.threads)
          spring_pass<W, Breathing, Cables, Ledger>(in, static_cast<std::size_t>(omp_get_thread_num()),
                                                    static_cast<std::size_t>(omp_get_num_threads()));
        } else {
          spring_pass<W, Breathing, Cables, Ledger>(in, 0, 1);
        }
      });
    });
  });
}

// ---------------------------------------------------------------------------
// the mass pass

// The springs' force on mass i of every robot: its "end a" springs added, its
// "end b" springs subtracted, each list in spring order.
template <std::size_t W, class D>
HWY_INLINE Vec3Of<V<D>> gather(D d, const Model& m, std::size_t i, const StepScratch& s) {
  const std::int32_t* list = m.node_spring.data();
  const std::int32_t first = m.node_spring_start[i], split = m.node_spring_split[i],
                     last = m.node_spring_start[i + 1];
  const double *fx = s.spring_fx.data(), *fy = s.spring_fy.data(), *fz = s.spring_fz.data();
  Vec3Of<V<D>> f{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
  for (std::int32_t j = first; j < split; ++j) {
    const std::size_t at = W * static_cast<std::size_t>(list[j]);
    f.x = Add(f.x, hn::LoadU(d, fx + at));
    f.y = Add(f.y, hn::LoadU(d, fy + at));
    f.z = Add(f.z, hn::LoadU(d, fz + at));
  }
  for (std::int32_t j = split; j < last; ++j) {
    const std::size_t at = W * static_cast<std::size_t>(list[j]);
    f.x = Sub(f.x, hn::LoadU(d, fx + at));
    f.y = Sub(f.y, hn::LoadU(d, fy + at));
    f.z = Sub(f.z, hn::LoadU(d, fz + at));
  }
  return f;
}

// Symplectic Euler on masses [first, last): gather, external forces,
// v += dt F/m, friction, damping, x += dt v, bounds. Returns the lanes that
// left their bounds (or went NaN, which fails every comparison), bit r for robot r.
template <std::size_t W, bool Ground, bool Friction, bool Drag, bool Damping, bool Track>
unsigned symplectic_masses(const LaneView& v, State& st, StepScratch& s, std::size_t first,
                           std::size_t last) {
  const Tag<W> d;
  const Model& m = *v.shape;
  const MassLaw<V<Tag<W>>> law = mass_law(d, m);
  double *x = st.x.data(), *y = st.y.data(), *z = st.z.data();
  double *vx = st.vx.data(), *vy = st.vy.data(), *vz = st.vz.data();
  const V<Tag<W>> cx = hn::LoadU(d, s.bound_x.data()), cy = hn::LoadU(d, s.bound_y.data()),
                  cz = hn::LoadU(d, s.bound_z.data());
  const V<Tag<W>> radius2 = hn::LoadU(d, s.bound_radius2.data()),
                  speed2 = hn::LoadU(d, s.bound_speed2.data());
  M<Tag<W>> sane = hn::FirstN(d, W);

  for (std::size_t i = first; i < last; ++i) {
    const std::size_t at = W * i;
    Vec3Of<V<Tag<W>>> f = gather<W>(d, m, i, s);
    const V<Tag<W>> mass = hn::LoadU(d, v.mass + at);
    Vec3Of<V<Tag<W>>> u{hn::LoadU(d, vx + at), hn::LoadU(d, vy + at), hn::LoadU(d, vz + at)};
    const V<Tag<W>> zi = hn::LoadU(d, z + at);
    const V<Tag<W>> normal = add_external_forces<Ground, Friction, Drag>(f, mass, u, zi, law);
    const M<Tag<W>> at_rest = hn::And(hn::Eq(u.x, law.zero), hn::Eq(u.y, law.zero));
    const V<Tag<W>> im = hn::LoadU(d, v.inv_mass + at);
    u.x = accelerate(u.x, f.x, im, hn::LoadU(d, v.free_x + at), law);
    u.y = accelerate(u.y, f.y, im, hn::LoadU(d, v.free_y + at), law);
    u.z = accelerate(u.z, f.z, im, hn::LoadU(d, v.free_z + at), law);
    V<Tag<W>> before = law.zero;
    if constexpr (Track) before = squared_norm(u.x, u.y, u.z);
    if constexpr (Friction) {
      const M<Tag<W>> active = hn::And(hn::Gt(normal, law.zero), hn::Ne(im, law.zero));
      if (!hn::AllFalse(d, active)) coulomb(u.x, u.y, normal, f.x, f.y, at_rest, mass, active, law);
    }
    if constexpr (Damping) {
      u.x = Mul(u.x, law.damping);
      u.y = Mul(u.y, law.damping);
      u.z = Mul(u.z, law.damping);
    }
    if constexpr (Track)
      hn::StoreU(dissipated_energy(mass, before, squared_norm(u.x, u.y, u.z), law), d,
                 s.dissipated.data() + at);
    hn::StoreU(u.x, d, vx + at);
    hn::StoreU(u.y, d, vy + at);
    hn::StoreU(u.z, d, vz + at);
    const V<Tag<W>> px = Add(hn::LoadU(d, x + at), Mul(law.dt, u.x));
    const V<Tag<W>> py = Add(hn::LoadU(d, y + at), Mul(law.dt, u.y));
    const V<Tag<W>> pz = Add(zi, Mul(law.dt, u.z));
    hn::StoreU(px, d, x + at);
    hn::StoreU(py, d, y + at);
    hn::StoreU(pz, d, z + at);
    const M<Tag<W>> inside = hn::Le(squared_norm(Sub(px, cx), Sub(py, cy), Sub(pz, cz)), radius2);
    sane = hn::And(sane, hn::And(inside, hn::Le(squared_norm(u.x, u.y, u.z), speed2)));
  }
  if (hn::AllTrue(d, sane)) return 0;
  std::uint8_t bits[8] = {};
  hn::StoreMaskBits(d, hn::Not(sane), bits);
  return bits[0];
}

template <std::size_t W, bool Ground, bool Friction, bool Drag, bool Damping, bool Track>
unsigned symplectic_mass_pass(const LaneView& v, State& st, StepScratch& s) {
  const std::size_t n = v.shape->n_masses;
  unsigned insane = 0;
  if (W == 1 && s.threads > 1) {
    // each thread takes one contiguous block of masses
#pragma omp parallel num_threads(s.threads) reduction(| : insane)
    {
      const auto threads = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      insane |= symplectic_masses<W, Ground, Friction, Drag, Damping, Track>(
          v, st, s, n * me / threads, n * (me + 1) / threads);
    }
  } else {
    insane = symplectic_masses<W, Ground, Friction, Drag, Damping, Track>(v, st, s, 0, n);
  }
  return insane;
}

template <std::size_t W>
void symplectic_euler(const LaneView& v, State& st, StepScratch& s, bool ledger) {
  run_spring_pass<W>(v, st.t, st.x.data(), st.y.data(), st.z.data(), s, ledger);
  const Features& f = v.shape->features;
  unsigned insane = 0;
  with_flag(f.ground, [&](auto ground) {
    with_flag(f.friction, [&](auto friction) {
      with_flag(f.drag, [&](auto drag) {
        with_flag(f.damping, [&](auto damping) {
          with_flag(W == 1 && ledger, [&](auto track) {
            constexpr bool G = decltype(ground)::value, Fr = G && decltype(friction)::value;
            insane = symplectic_mass_pass<W, G, Fr, decltype(drag)::value, decltype(damping)::value,
                                          W == 1 && decltype(track)::value>(v, st, s);
          });
        });
      });
    });
  });
  s.checked = true;
  s.insane_lanes = insane;
}

// ---------------------------------------------------------------------------
// the force pass of the other integrators: gather and external forces

template <std::size_t W, bool Ground, bool Drag, bool Normal>
void node_masses(const LaneView& v, const PositionsVelocities& in, const ForceOut& out,
                 StepScratch& s, std::size_t first, std::size_t last) {
  const Tag<W> d;
  const Model& m = *v.shape;
  const MassLaw<V<Tag<W>>> law = mass_law(d, m);
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t at = W * i;
    Vec3Of<V<Tag<W>>> f = gather<W>(d, m, i, s);
    const V<Tag<W>> mass = hn::LoadU(d, v.mass + at);
    const Vec3Of<V<Tag<W>>> u{hn::LoadU(d, in.vx + at), hn::LoadU(d, in.vy + at),
                              hn::LoadU(d, in.vz + at)};
    const V<Tag<W>> zi = hn::LoadU(d, in.z + at);
    const V<Tag<W>> normal = add_external_forces<Ground, Normal, Drag>(f, mass, u, zi, law);
    if constexpr (Normal) {
      hn::StoreU(normal, d, out.normal + at);
      hn::StoreU(hn::IfThenElseZero(hn::And(hn::Eq(u.x, law.zero), hn::Eq(u.y, law.zero)), law.one),
                 d, out.at_rest + at);
    }
    hn::StoreU(f.x, d, out.fx + at);
    hn::StoreU(f.y, d, out.fy + at);
    hn::StoreU(f.z, d, out.fz + at);
  }
}

template <std::size_t W, bool Ground, bool Drag, bool Normal>
void node_pass(const LaneView& v, const PositionsVelocities& in, const ForceOut& out,
               StepScratch& s) {
  const std::size_t n = v.shape->n_masses;
  if (W == 1 && s.threads > 1) {
#pragma omp parallel num_threads(s.threads)
    {
      const auto threads = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      node_masses<W, Ground, Drag, Normal>(v, in, out, s, n * me / threads, n * (me + 1) / threads);
    }
  } else {
    node_masses<W, Ground, Drag, Normal>(v, in, out, s, 0, n);
  }
}

template <std::size_t W>
void force_pass(const LaneView& v, double t, const PositionsVelocities& in, const ForceOut& out,
                StepScratch& s) {
  const bool ledger = W == 1 && out.ledger;
  run_spring_pass<W>(v, t, in.x, in.y, in.z, s, ledger);
  const Features& f = v.shape->features;
  with_flag(f.ground, [&](auto ground) {
    with_flag(f.drag, [&](auto drag) {
      with_flag(f.friction && out.normal != nullptr, [&](auto normal) {
        constexpr bool G = decltype(ground)::value;
        node_pass<W, G, decltype(drag)::value, G && decltype(normal)::value>(v, in, out, s);
      });
    });
  });
}

// The kernels of this target: every width up to kMaxWidth.
template <std::size_t W>
void fill_width(LaneKernels& k) {
  if constexpr (W <= kMaxWidth) {
    k.symplectic_euler[width_index(W)] = &symplectic_euler<W>;
    k.forces[width_index(W)] = &force_pass<W>;
    k.max_width = W;
  }
}

inline LaneKernels make_lane_kernels(SimdTarget target) {
  LaneKernels k;
  k.target = target;
  fill_width<1>(k);
  fill_width<2>(k);
  fill_width<4>(k);
  fill_width<8>(k);
  return k;
}

}  // namespace HWY_NAMESPACE
}  // namespace springbok
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
