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

template <class D>
HWY_INLINE MassLaw<V<D>> mass_law(D d, const Model& m) {
  return mass_law_of<V<D>>(m, [d](double v) { return hn::Set(d, v); });
}

// ---------------------------------------------------------------------------
// the spring pass: each slot's force on its end a

// What the spring pass reads and writes, as plain pointers: each loop keeps
// its own copy, so that its stores (which may alias anything, as SIMD stores
// do) do not make it reload them.
struct SpringPass {
  const std::int32_t *a, *b;                  // slot ends (n_springs)
  const double *k, *rest, *rest_sin, *rest_cos, *cable;  // per slot, side by side
  const double *x, *y, *z;                    // positions, side by side
  double *fx, *fy, *fz;                       // out: per slot, side by side
  double* ledger;                             // out with the ledger: kSpringTerms per block
  const LedgerBlocks* blocks;                 // where each region's blocks are
  double sin_wt, cos_wt;                      // breathing phase at t
  double rate_a, rate_b;                      // dL0/dt coefficients at t (ledger)
};

// The ledger's running sums of L springs: twice their energy, and the power
// breathing injects (core/spring_law.hpp).
template <class D>
struct SpringSums {
  V<D> energy, tension_rs, tension_rc;  // (core/spring_law.hpp)
};

// L springs whose ends a sit at positions [ea, ea + L) and ends b at
// [eb, eb + L), their parameters and outputs at [p, p + L); with the ledger,
// their energy and power added to `sums`.
template <bool Breathing, bool Cables, bool Ledger, class D>
HWY_INLINE void spring_lanes(D d, const SpringPass& in, std::size_t ea, std::size_t eb,
                             std::size_t p, SpringSums<D>& sums) {
  V<D> l0 = hn::LoadU(d, in.rest + p), rs = l0, rc = l0;
  if constexpr (Breathing) {
    rs = hn::LoadU(d, in.rest_sin + p);
    rc = hn::LoadU(d, in.rest_cos + p);
    l0 = rest_length(l0, rs, rc, hn::Set(d, in.sin_wt), hn::Set(d, in.cos_wt));
  }
  M<D> cable = hn::FirstN(d, 0);
  if constexpr (Cables) cable = hn::Ne(hn::LoadU(d, in.cable + p), hn::Zero(d));
  const SpringTerms<V<D>> s = spring_terms<Cables>(
      hn::LoadU(d, in.x + ea), hn::LoadU(d, in.y + ea), hn::LoadU(d, in.z + ea),
      hn::LoadU(d, in.x + eb), hn::LoadU(d, in.y + eb), hn::LoadU(d, in.z + eb),
      hn::LoadU(d, in.k + p), l0, cable);
  hn::StoreU(Mul(s.per_length, s.dx), d, in.fx + p);
  hn::StoreU(Mul(s.per_length, s.dy), d, in.fy + p);
  hn::StoreU(Mul(s.per_length, s.dz), d, in.fz + p);
  if constexpr (Ledger) {
    add_spring_energy(sums.energy, s);
    if constexpr (Breathing) add_actuation_terms(sums.tension_rs, sums.tension_rc, s, rs, rc);
  }
}

// v[0 .. n) added pairwise, neighbours first (n a power of two).
template <std::size_t N>
HWY_INLINE double pairwise_sum(double (&v)[N]) {
  for (std::size_t width = N / 2; width > 0; width /= 2)
    for (std::size_t q = 0; q < width; ++q) v[q] = v[2 * q] + v[2 * q + 1];
  return v[0];
}

// Width 1: the runs of R springs from slot `begin`, each as R / L registers of
// L springs. Without the ledger, thread `me` of `threads` takes its share of
// the runs; with it, its share of the region's blocks, whose sums (one partial
// sum per position in the run, added pairwise: the same on every width) go to
// in.ledger from block `first_block` on.
template <std::size_t R, bool Breathing, bool Cables, bool Ledger>
HWY_INLINE void spring_runs(const SpringPass& pass, std::size_t begin, std::size_t runs,
                            std::size_t first_block, std::size_t me, std::size_t threads) {
  constexpr std::size_t L = std::min(R, kMaxWidth), kRegisters = R / L;
  const Tag<L> d;
  const SpringPass in = pass;
  const auto run = [&](std::size_t q, SpringSums<Tag<L>> (&sums)[kRegisters]) HWY_INLINE_LAMBDA {
    for (std::size_t c = 0; c < kRegisters; ++c) {
      const std::size_t p = begin + R * q + L * c;
      spring_lanes<Breathing, Cables, Ledger>(d, in, static_cast<std::size_t>(in.a[p]),
                                              static_cast<std::size_t>(in.b[p]), p, sums[c]);
    }
  };
  SpringSums<Tag<L>> sums[kRegisters];
  if constexpr (!Ledger) {
    for (std::size_t q = runs * me / threads; q < runs * (me + 1) / threads; ++q) run(q, sums);
  } else {
    constexpr std::size_t kRunsPerBlock = kLedgerBlock / R;
    const std::size_t blocks = blocks_of(runs, kRunsPerBlock);
    for (std::size_t block = blocks * me / threads; block < blocks * (me + 1) / threads; ++block) {
      for (auto& s : sums) s = {hn::Zero(d), hn::Zero(d), hn::Zero(d)};
      const std::size_t last = std::min(runs, (block + 1) * kRunsPerBlock);
      for (std::size_t q = block * kRunsPerBlock; q < last; ++q) run(q, sums);
      double energy[R], rs[R], rc[R];
      for (std::size_t c = 0; c < kRegisters; ++c) {
        hn::StoreU(sums[c].energy, d, energy + L * c);
        hn::StoreU(sums[c].tension_rs, d, rs + L * c);
        hn::StoreU(sums[c].tension_rc, d, rc + L * c);
      }
      double* out = in.ledger + kSpringTerms * (first_block + block);
      out[0] = 0.5 * pairwise_sum(energy);
      out[1] = -(in.rate_a * pairwise_sum(rs) + in.rate_b * pairwise_sum(rc));
    }
  }
}

template <std::size_t W, bool Breathing, bool Cables, bool Ledger>
void spring_pass(const Model& m, const SpringPass& pass, std::size_t me, std::size_t threads) {
  if constexpr (W == 1) {
    const SpringRuns& r = m.spring_runs;
    const LedgerBlocks& blocks = *pass.blocks;
    spring_runs<8, Breathing, Cables, Ledger>(pass, 0, r.eights, blocks.region[0], me, threads);
    spring_runs<4, Breathing, Cables, Ledger>(pass, r.fours_begin(), r.fours, blocks.region[1], me, threads);
    spring_runs<2, Breathing, Cables, Ledger>(pass, r.pairs_begin(), r.pairs, blocks.region[2], me, threads);
    spring_runs<1, Breathing, Cables, Ledger>(pass, r.singles_begin(), m.n_springs - r.singles_begin(),
                                              blocks.region[3], me, threads);
  } else {
    // one slot of all W robots per register (never with the ledger)
    const Tag<W> d;
    const SpringPass in = pass;
    SpringSums<Tag<W>> unused;
    const std::size_t ns = m.n_springs;
    for (std::size_t s = ns * me / threads; s < ns * (me + 1) / threads; ++s)
      spring_lanes<Breathing, Cables, false>(d, in, W * static_cast<std::size_t>(in.a[s]),
                                             W * static_cast<std::size_t>(in.b[s]), W * s, unused);
  }
}

// The spring pass of a view at time t, on scratch.threads threads (width 1).
// With the ledger (and a scratch made for it), the springs' sums too.
template <std::size_t W>
void run_spring_pass(const LaneView& v, double t, const double* x, const double* y,
                     const double* z, StepScratch& s, bool ledger) {
  ledger = W == 1 && ledger && !s.ledger_springs.empty();
  const Model& m = *v.shape;
  const Features& f = m.features;
  const auto [phase, rate] =
      f.breathing ? m.breathing_clock(t) : std::pair<Model::BreathingPhase, Model::BreathingRate>{};
  if (ledger) s.spring_ledger_time = t;
  const SpringPass in{m.slot_a.data(),       m.slot_b.data(),      v.k,
                      v.rest,                v.rest_sin,           v.rest_cos,
                      v.cable,               x,                    y,
                      z,                     s.spring_fx.data(),   s.spring_fy.data(),
                      s.spring_fz.data(),    s.ledger_springs.data(), &s.ledger_blocks, phase.sin_wt,
                      phase.cos_wt,          rate.a,               rate.b};
  with_flag(f.breathing, [&](auto breathing) {
    with_flag(f.cables, [&](auto cables) {
      with_flag(ledger, [&](auto track) {
        constexpr bool Breathing = decltype(breathing)::value, Cables = decltype(cables)::value;
        constexpr bool Ledger = W == 1 && decltype(track)::value;
        StepTeam::shared().run(W == 1 ? s.threads : 1, [&](std::size_t me, std::size_t threads) {
          spring_pass<W, Breathing, Cables, Ledger>(m, in, me, threads);
        });
      });
    });
  });
}

// ---------------------------------------------------------------------------
// the mass pass

// What the mass passes read, as plain pointers (see SpringPass).
struct MassPass {
  const std::int32_t *start, *split, *list;       // CSR (core/model.hpp)
  const double *sfx, *sfy, *sfz;                  // each slot's force on its end a
  const double *mass, *inv_mass, *free_x, *free_y, *free_z;  // per mass, side by side
};

template <class Scratch>
HWY_INLINE MassPass mass_pass_of(const LaneView& v, Scratch& s) {
  const Model& m = *v.shape;
  return {m.node_spring_start.data(), m.node_spring_split.data(), m.node_spring.data(),
          s.spring_fx.data(),         s.spring_fy.data(),         s.spring_fz.data(),
          v.mass,                     v.inv_mass,                 v.free_x,
          v.free_y,                   v.free_z};
}

// The springs' force on mass i of every robot: its "end a" springs added, its
// "end b" springs subtracted, each list in spring order.
template <std::size_t W, class D>
HWY_INLINE Vec3Of<V<D>> gather(D d, const MassPass& in, std::size_t i) {
  const std::int32_t first = in.start[i], split = in.split[i], last = in.start[i + 1];
  Vec3Of<V<D>> f{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
  for (std::int32_t j = first; j < split; ++j) {
    const std::size_t at = W * static_cast<std::size_t>(in.list[j]);
    f.x = Add(f.x, hn::LoadU(d, in.sfx + at));
    f.y = Add(f.y, hn::LoadU(d, in.sfy + at));
    f.z = Add(f.z, hn::LoadU(d, in.sfz + at));
  }
  for (std::int32_t j = split; j < last; ++j) {
    const std::size_t at = W * static_cast<std::size_t>(in.list[j]);
    f.x = Sub(f.x, hn::LoadU(d, in.sfx + at));
    f.y = Sub(f.y, hn::LoadU(d, in.sfy + at));
    f.z = Sub(f.z, hn::LoadU(d, in.sfz + at));
  }
  return f;
}

// The ledger's sums of the masses of one model's state (width 1), block by
// block: a block keeps eight partial sums of each term, mass i in sum i mod 8,
// added pairwise at the block's end, so that every register width (1 to 8
// masses at once) computes the same bits; a last register past the end of the
// masses reads zeros, which add nothing.
template <bool Ground, bool Drag, bool Momentum>
void measure_masses(const LaneView& v, const State& st, StepScratch& s) {
  constexpr std::size_t L = std::min<std::size_t>(8, kMaxWidth), kRegisters = 8 / L;
  using VL = V<Tag<L>>;
  const Tag<L> d;
  const Model& m = *v.shape;
  const MassLaw<VL> law = mass_law(d, m);
  const std::size_t n = m.n_masses;
  const double* const arrays[7] = {v.mass, st.x.data(), st.y.data(), st.z.data(),
                                   st.vx.data(), st.vy.data(), st.vz.data()};
  for (std::size_t begin = 0; begin < n; begin += kLedgerBlock) {
    MassSums<VL> sums[kRegisters];
    for (auto& t : sums) t = no_mass_sums(law);
    const std::size_t end = std::min(n, begin + kLedgerBlock);
    for (std::size_t i = begin, r = 0; i < end; i += L, r = (r + 1) % kRegisters) {
      VL a[7];
      if (i + L <= end) {
        for (int k = 0; k < 7; ++k) a[k] = hn::LoadU(d, arrays[k] + i);
      } else {
        double tail[7][L] = {};
        for (int k = 0; k < 7; ++k)
          for (std::size_t j = 0; i + j < end; ++j) tail[k][j] = arrays[k][i + j];
        for (int k = 0; k < 7; ++k) a[k] = hn::LoadU(d, tail[k]);
      }
      add_mass_terms<Ground, Drag, Momentum>(sums[r], a[0], Vec3Of<VL>{a[4], a[5], a[6]}, a[1], a[2], a[3], law);
    }
    const auto total = [&](VL MassSums<VL>::*term) {
      double lanes[8];
      for (std::size_t r = 0; r < kRegisters; ++r) hn::StoreU(sums[r].*term, d, lanes + L * r);
      return pairwise_sum(lanes);
    };
    const double block[10] = {total(&MassSums<VL>::m_v2), total(&MassSums<VL>::m_x),
                              total(&MassSums<VL>::m_y),  total(&MassSums<VL>::m_z),
                              total(&MassSums<VL>::z2_below), total(&MassSums<VL>::v3),
                              total(&MassSums<VL>::px),   total(&MassSums<VL>::py),
                              total(&MassSums<VL>::pz),   total(&MassSums<VL>::m_speed)};
    mass_terms_of(block, m.sim.gravity[0], m.sim.gravity[1], m.sim.gravity[2], m.ground.stiffness, m.sim.drag,
                  s.ledger_masses.data() + kMassTerms * (begin / kLedgerBlock));
  }
}

// Calls body(first, last) for each thread's share of the masses, on
// scratch.threads threads (width 1; core/step_team.hpp), OR-ing what the
// bodies return.
template <class Body>
HWY_INLINE unsigned for_mass_shares(std::size_t n, const StepScratch& s, Body&& body) {
  std::atomic<unsigned> out{0};
  StepTeam::shared().run(s.threads, [&](std::size_t me, std::size_t threads) {
    out.fetch_or(body(n * me / threads, n * (me + 1) / threads), std::memory_order_relaxed);
  });
  return out.load(std::memory_order_relaxed);
}

// Symplectic Euler on masses [first, last): gather, external forces,
// v += dt F/m, friction, damping, x += dt v, bounds. Returns the lanes that
// left their bounds (or went NaN, which fails every comparison), bit r for
// robot r. Track: the energy each mass lost to friction and damping, into
// scratch.dissipated.
template <std::size_t W, bool Ground, bool Friction, bool Drag, bool Damping, bool Track>
unsigned symplectic_masses(const LaneView& v, State& st, StepScratch& s, std::size_t first,
                           std::size_t last) {
  const Tag<W> d;
  const MassLaw<V<Tag<W>>> law = mass_law(d, *v.shape);
  const MassPass in = mass_pass_of(v, s);
  double *const x = st.x.data(), *const y = st.y.data(), *const z = st.z.data();
  double *const vx = st.vx.data(), *const vy = st.vy.data(), *const vz = st.vz.data();
  double* const dissipated = s.dissipated.data();
  const V<Tag<W>> cx = hn::LoadU(d, s.bound_x.data()), cy = hn::LoadU(d, s.bound_y.data()),
                  cz = hn::LoadU(d, s.bound_z.data());
  const V<Tag<W>> radius2 = hn::LoadU(d, s.bound_radius2.data()),
                  speed2 = hn::LoadU(d, s.bound_speed2.data());
  M<Tag<W>> sane = hn::FirstN(d, W);

  for (std::size_t i = first; i < last; ++i) {
    const std::size_t at = W * i;
    Vec3Of<V<Tag<W>>> f = gather<W>(d, in, i);
    const V<Tag<W>> mass = hn::LoadU(d, in.mass + at);
    Vec3Of<V<Tag<W>>> u{hn::LoadU(d, vx + at), hn::LoadU(d, vy + at), hn::LoadU(d, vz + at)};
    const V<Tag<W>> zi = hn::LoadU(d, z + at);
    const V<Tag<W>> normal = add_external_forces<Ground, Friction, Drag>(f, mass, u, zi, law);
    const M<Tag<W>> at_rest = hn::And(hn::Eq(u.x, law.zero), hn::Eq(u.y, law.zero));
    const V<Tag<W>> im = hn::LoadU(d, in.inv_mass + at);
    u.x = accelerate(u.x, f.x, im, hn::LoadU(d, in.free_x + at), law);
    u.y = accelerate(u.y, f.y, im, hn::LoadU(d, in.free_y + at), law);
    u.z = accelerate(u.z, f.z, im, hn::LoadU(d, in.free_z + at), law);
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
      hn::StoreU(dissipated_energy(mass, before, squared_norm(u.x, u.y, u.z), law), d, dissipated + at);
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

template <std::size_t W>
void symplectic_euler(const LaneView& v, State& st, StepScratch& s, bool ledger) {
  ledger = W == 1 && ledger && !s.ledger_springs.empty();
  run_spring_pass<W>(v, st.t, st.x.data(), st.y.data(), st.z.data(), s, ledger);
  const Features& f = v.shape->features;
  unsigned insane = 0;
  with_flag(f.ground, [&](auto ground) {
    with_flag(f.friction, [&](auto friction) {
      with_flag(f.drag, [&](auto drag) {
        with_flag(f.damping, [&](auto damping) {
          with_flag(ledger, [&](auto track) {
            constexpr bool G = decltype(ground)::value, Fr = G && decltype(friction)::value;
            constexpr bool Track = W == 1 && decltype(track)::value;
            insane = for_mass_shares(v.shape->n_masses, s, [&](std::size_t first, std::size_t last) {
              return symplectic_masses<W, G, Fr, decltype(drag)::value, decltype(damping)::value, Track>(
                  v, st, s, first, last);
            });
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
void node_masses(const LaneView& v, const PositionsVelocities& pv, const ForceOut& out_ref,
                 StepScratch& s, std::size_t first, std::size_t last) {
  const Tag<W> d;
  const MassLaw<V<Tag<W>>> law = mass_law(d, *v.shape);
  const MassPass in = mass_pass_of(v, s);
  const PositionsVelocities p = pv;
  const ForceOut out = out_ref;
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t at = W * i;
    Vec3Of<V<Tag<W>>> f = gather<W>(d, in, i);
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
}

template <std::size_t W>
void force_pass(const LaneView& v, double t, const PositionsVelocities& in, const ForceOut& out,
                StepScratch& s) {
  run_spring_pass<W>(v, t, in.x, in.y, in.z, s, out.ledger_springs);
  const Features& f = v.shape->features;
  with_flag(f.ground, [&](auto ground) {
    with_flag(f.drag, [&](auto drag) {
      with_flag(f.friction && out.normal != nullptr, [&](auto normal) {
        constexpr bool G = decltype(ground)::value;
        for_mass_shares(v.shape->n_masses, s, [&](std::size_t first, std::size_t last) {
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
    if (springs) run_spring_pass<W>(v, st.t, st.x.data(), st.y.data(), st.z.data(), s, true);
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
