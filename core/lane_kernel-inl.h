// The step's passes for one Highway target (core/lane_kernel.hpp says what
// they do); core/lane_kernel.cpp includes this once per target, each time in
// that target's namespace. Everything here is written over a Highway tag D of
// L = Lanes(D) doubles: L robots of a view side by side (element (i, r) at
// [i W + r]), or, for a view of width 1, L springs of one run of consecutive
// ends, or L consecutive masses. The passes are core/spring_pass-inl.h and
// core/mass_pass-inl.h; the physics itself is core/spring_law-inl.h and
// core/mass_law-inl.h.

// per-target include guard (Highway's toggle)
#if defined(SPRINGBOK_CORE_LANE_KERNEL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SPRINGBOK_CORE_LANE_KERNEL_INL_H_
#undef SPRINGBOK_CORE_LANE_KERNEL_INL_H_
#else
#define SPRINGBOK_CORE_LANE_KERNEL_INL_H_
#endif

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "core/forces.hpp"
#include "core/lane_kernel.hpp"
#include "core/lane_ops.hpp"
#include "core/lane_view.hpp"
#include "core/ledger_blocks.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/step_team.hpp"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace springbok {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

// Whether the mask holds in some lane of a register like `like` (core/lane_ops.hpp).
template <class V, class M>
HWY_INLINE bool AnyTrue(V /*like*/, M mask) {
  return !hn::AllFalse(hn::DFromV<V>(), mask);
}

#include "core/mass_law-inl.h"
#include "core/spring_law-inl.h"

// The widest register of doubles this target steps with: 1 on the scalar
// target (the reference), at most 8.
#if HWY_TARGET == HWY_SCALAR || HWY_TARGET == HWY_EMU128
inline constexpr std::size_t kMaxWidth = 1;
#else
inline constexpr std::size_t kMaxWidth = std::min<std::size_t>(8, HWY_LANES(double));
#endif

// Lambdas that hold a loop's body, inlined into it like the rest of the pass.
#define HWY_INLINE_LAMBDA __attribute__((always_inline))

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

// The spring physics a view uses (Features): the spring pass is compiled for
// each combination, so a scene pays only for what it has.
struct SpringPhysics {
  bool breathing = false, cables = false, dashpots = false;
};

// Calls body(std::integral_constant<SpringPhysics, ...>) for the model's.
template <class F>
HWY_INLINE void with_spring_physics(const Features& f, F&& body) {
  with_flag(f.breathing, [&](auto breathing) {
    with_flag(f.cables, [&](auto cables) {
      with_flag(f.dashpots, [&](auto dashpots) {
        constexpr SpringPhysics P{decltype(breathing)::value, decltype(cables)::value, decltype(dashpots)::value};
        body(std::integral_constant<SpringPhysics, P>{});
      });
    });
  });
}

// Positions and velocities of a state.
HWY_INLINE PositionsVelocities of_state(const State& st) {
  return {st.x.data(), st.y.data(), st.z.data(), st.vx.data(), st.vy.data(), st.vz.data()};
}

template <class D>
HWY_INLINE MassLaw<V<D>> mass_law(D d, const Model& m) {
  return mass_law_of<V<D>>(m, [d](double v) { return hn::Set(d, v); });
}

// v[0 .. n) added pairwise, neighbours first (n a power of two).
template <std::size_t N>
HWY_INLINE double pairwise_sum(double (&v)[N]) {
  for (std::size_t width = N / 2; width > 0; width /= 2)
    for (std::size_t q = 0; q < width; ++q) v[q] = v[2 * q] + v[2 * q + 1];
  return v[0];
}

// The full registers of L consecutive elements in [first, last), eight
// elements at a time: body(p, r) for the register at p, r its place in its
// eight (the partial sums it adds to; indices the compiler knows keep them in
// registers). Returns where the full registers end and the next one's place.
template <std::size_t L, class Body>
HWY_INLINE std::pair<std::size_t, std::size_t> in_eights(std::size_t first, std::size_t last, Body&& body) {
  constexpr std::size_t kRegisters = 8 / L;
  std::size_t p = first;
  for (; p + 8 <= last; p += 8)
    for (std::size_t r = 0; r < kRegisters; ++r) body(p + L * r, r);
  std::size_t r = 0;
  for (; r < kRegisters && p + L <= last; ++r, p += L) body(p, r);
  return {p, r};
}

#include "core/spring_pass-inl.h"
#include "core/mass_pass-inl.h"

// ---------------------------------------------------------------------------
// the force pass of the other integrators: gather and external forces

template <std::size_t W, bool Ground, bool Drag, bool Normal>
void node_masses(const LaneView& v, const PositionsVelocities& pv, const ForceOut& out_ref,
                 StepScratch& s, std::size_t first, std::size_t last) {
  const Tag<W> d;
  const MassLaw<V<Tag<W>>> law = mass_law(d, *v.shape);
  const MassPass in = mass_pass_of(v, s);
  const PositionsVelocities p = pv;
  const ForceOut out = out_ref;
  with_flag(in.own_start != nullptr, [&](auto own) {
    for (std::size_t i = first; i < last; ++i) {
      const std::size_t at = W * i;
      Vec3Of<V<Tag<W>>> f = gather<W, decltype(own)::value>(d, in, i);
      const V<Tag<W>> mass = hn::LoadU(d, in.mass + at);
      const Vec3Of<V<Tag<W>>> u{hn::LoadU(d, p.vx + at), hn::LoadU(d, p.vy + at), hn::LoadU(d, p.vz + at)};
      const V<Tag<W>> normal = add_external_forces<Ground, Normal, Drag>(f, mass, u, hn::LoadU(d, p.z + at), law);
      if constexpr (Normal) {
        hn::StoreU(normal, d, out.normal + at);
        hn::StoreU(hn::IfThenElseZero(hn::And(hn::Eq(u.x, law.zero), hn::Eq(u.y, law.zero)), law.one),
                   d, out.at_rest + at);
      }
      hn::StoreU(f.x, d, out.fx + at);
      hn::StoreU(f.y, d, out.fy + at);
      hn::StoreU(f.z, d, out.fz + at);
    }
  });
}

template <std::size_t W>
void force_pass(const LaneView& v, double t, const PositionsVelocities& in, const ForceOut& out,
                StepScratch& s) {
  run_spring_pass<W>(v, t, in, s, out.ledger_springs);
  const Features& f = v.shape->features;
  with_flag(f.ground, [&](auto ground) {
    with_flag(f.drag, [&](auto drag) {
      with_flag(f.friction && out.normal != nullptr, [&](auto normal) {
        constexpr bool G = decltype(ground)::value;
        for_mass_shares(v.shape->n_masses, 1, s, [&](std::size_t first, std::size_t last) {
          node_masses<W, G, decltype(drag)::value, G && decltype(normal)::value>(v, in, out, s, first, last);
          return 0u;
        });
      });
    });
  });
}

// The ledger's sums of a state on its own (width 1): its springs' and/or its masses'.
template <std::size_t W>
void measure(const LaneView& v, const State& st, StepScratch& s, bool springs, bool masses) {
  if constexpr (W == 1) {
    if (springs) run_spring_pass<W>(v, st.t, of_state(st), s, true);
    if (!masses || s.ledger_masses.empty()) return;
    const Features& f = v.shape->features;
    with_flag(f.ground, [&](auto ground) {
      with_flag(f.drag, [&](auto drag) {
        with_flag(f.conserves_momentum, [&](auto momentum) {
          constexpr bool G = decltype(ground)::value, D = decltype(drag)::value;
          measure_masses<G, D, !G && !D && decltype(momentum)::value>(v, st, s);
        });
      });
    });
    s.mass_ledger_time = st.t;
  }
}

// The kernels of this target: every width up to kMaxWidth.
template <std::size_t W>
void fill_width(LaneKernels& k) {
  if constexpr (W <= kMaxWidth) {
    k.symplectic_euler[width_index(W)] = &symplectic_euler<W>;
    k.forces[width_index(W)] = &force_pass<W>;
    if constexpr (W == 1) k.measure = &measure<W>;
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
