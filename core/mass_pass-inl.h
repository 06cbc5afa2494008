// The mass pass of symplectic Euler (gather, integrate, friction, damping,
// move, check the bounds) and the ledger's sums of masses.
// Written over a Highway tag like the rest of core/lane_kernel-inl.h, which
// includes this text once per target inside that target's namespace: no
// include guard and no namespace of its own.
// NOLINT(build/header_guard)

// What the mass passes read, as plain pointers (see SpringPass).
struct MassPass {
  const std::int32_t *start, *split, *list;       // CSR (core/model.hpp)
  // each lane's own order, or null (core/lane_view.hpp)
  const std::int32_t *own_start, *own_split, *own_row_start, *own_row;
  const std::uint8_t* own_lanes;
  const double *sfx, *sfy, *sfz;                  // each slot's force on its end a
  const double *mass, *inv_mass, *free_x, *free_y, *free_z;  // per mass, side by side
};

template <class Scratch>
HWY_INLINE MassPass mass_pass_of(const LaneView& v, Scratch& s) {
  const Model& m = *v.shape;
  return {m.node_spring_start.data(), m.node_spring_split.data(), m.node_spring.data(),
          v.own_start,                v.own_split,                v.own_row_start,
          v.own_row,                  v.own_lanes,
          s.spring_fx.data(),         s.spring_fy.data(),         s.spring_fz.data(),
          v.mass,                     v.inv_mass,                 v.free_x,
          v.free_y,                   v.free_z};
}

// Loads of W lanes: a register (tag D), or one double (OneDouble: a loop that
// goes mass by mass adds straight from memory; core/lane_ops.hpp gives its
// operations).
struct OneDouble {};
HWY_INLINE double ZeroLanes(OneDouble) { return 0.0; }
HWY_INLINE double LoadLanes(OneDouble, const double* p) { return *p; }
template <class D>
HWY_INLINE V<D> ZeroLanes(D d) {
  return hn::Zero(d);
}
template <class D>
HWY_INLINE V<D> LoadLanes(D d, const double* p) {
  return hn::LoadU(d, p);
}

// The springs' forces of entry j of W robots that each sum in their own
// order (core/lane_view.hpp): each lane's from the row it takes.
template <std::size_t W, class D>
HWY_INLINE Vec3Of<V<D>> own_entry(D d, const MassPass& in, std::int32_t j) {
  const std::int32_t first = in.own_row_start[j], last = in.own_row_start[j + 1];
  std::size_t at = W * static_cast<std::size_t>(in.own_row[first]);
  Vec3Of<V<D>> f{hn::LoadU(d, in.sfx + at), hn::LoadU(d, in.sfy + at), hn::LoadU(d, in.sfz + at)};
  for (std::int32_t q = first + 1; q < last; ++q) {
    const M<D> lanes = hn::LoadMaskBits(d, in.own_lanes + q);
    at = W * static_cast<std::size_t>(in.own_row[q]);
    f.x = hn::IfThenElse(lanes, hn::LoadU(d, in.sfx + at), f.x);
    f.y = hn::IfThenElse(lanes, hn::LoadU(d, in.sfy + at), f.y);
    f.z = hn::IfThenElse(lanes, hn::LoadU(d, in.sfz + at), f.z);
  }
  return f;
}

// The springs' force on mass i of W robots that each sum in their own order.
// A lane with fewer springs at mass i than another takes, for the rest, slots
// its robot lacks, whose force is exactly zero: a sum that starts at +0 is
// never -0, and adding or subtracting a zero leaves any other sum as it is.
template <std::size_t W, class D>
HWY_INLINE Vec3Of<V<D>> gather_own_orders(D d, const MassPass& in, std::size_t i) {
  const std::int32_t first = in.own_start[i], split = in.own_split[i], last = in.own_start[i + 1];
  Vec3Of<V<D>> f{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
  for (std::int32_t j = first; j < split; ++j) {
    const Vec3Of<V<D>> e = own_entry<W>(d, in, j);
    f.x = hn::Add(f.x, e.x);
    f.y = hn::Add(f.y, e.y);
    f.z = hn::Add(f.z, e.z);
  }
  for (std::int32_t j = split; j < last; ++j) {
    const Vec3Of<V<D>> e = own_entry<W>(d, in, j);
    f.x = hn::Sub(f.x, e.x);
    f.y = hn::Sub(f.y, e.y);
    f.z = hn::Sub(f.z, e.z);
  }
  return f;
}

// The springs' force on mass i of every robot: its "end a" springs added, its
// "end b" springs subtracted, each list in spring order. Own: the view has
// lanes that sum some masses in their own orders (the callers choose once per
// pass, so that the common case pays no test per mass).
template <std::size_t W, bool Own = false, class D>
HWY_INLINE auto gather(D d, const MassPass& in, std::size_t i) {
  if constexpr (Own && W > 1)
    if (in.own_start[i] != in.own_start[i + 1]) return gather_own_orders<W>(d, in, i);
  using Lanes = decltype(ZeroLanes(d));
  const std::int32_t first = in.start[i], split = in.split[i], last = in.start[i + 1];
  Vec3Of<Lanes> f{ZeroLanes(d), ZeroLanes(d), ZeroLanes(d)};
  for (std::int32_t j = first; j < split; ++j) {
    const std::size_t at = W * static_cast<std::size_t>(in.list[j]);
    f.x = Add(f.x, LoadLanes(d, in.sfx + at));
    f.y = Add(f.y, LoadLanes(d, in.sfy + at));
    f.z = Add(f.z, LoadLanes(d, in.sfz + at));
  }
  for (std::int32_t j = split; j < last; ++j) {
    const std::size_t at = W * static_cast<std::size_t>(in.list[j]);
    f.x = Sub(f.x, LoadLanes(d, in.sfx + at));
    f.y = Sub(f.y, LoadLanes(d, in.sfy + at));
    f.z = Sub(f.z, LoadLanes(d, in.sfz + at));
  }
  return f;
}

// The ledger's sums of masses come in blocks of kLedgerBlock (core/ledger_blocks.hpp):
// a block keeps eight partial sums of each term, mass i in sum i mod 8, added
// pairwise at the block's end, so that every register width (1 to 8 masses at
// once) computes the same bits; a last register past the end of the masses
// adds zeros, which add nothing. kRegisters registers of L masses hold the
// eight sums.
template <std::size_t L>
struct MassBlockSums {
  static constexpr std::size_t kRegisters = 8 / L;
  MassSums<V<Tag<L>>> sums[kRegisters];

  explicit MassBlockSums(const MassLaw<V<Tag<L>>>& law) {
    for (auto& t : sums) t = no_mass_sums(law);
  }
  // The block's terms (kMassTerms) into `out`.
  void store(const Model& m, double* out) const {
    const Tag<L> d;
    const auto total = [&](V<Tag<L>> MassSums<V<Tag<L>>>::*term) {
      double lanes[8];
      for (std::size_t r = 0; r < kRegisters; ++r) hn::StoreU(sums[r].*term, d, lanes + L * r);
      return pairwise_sum(lanes);
    };
    using S = MassSums<V<Tag<L>>>;
    const double block[10] = {total(&S::m_v2), total(&S::m_x),  total(&S::m_y),
                              total(&S::m_z),  total(&S::z2_below), total(&S::v3),
                              total(&S::px),   total(&S::py),   total(&S::pz),
                              total(&S::m_speed)};
    mass_terms_of(block, m.sim.gravity[0], m.sim.gravity[1], m.sim.gravity[2], m.ground.stiffness,
                  m.sim.drag, out);
  }
};

// The masses a register of width 1 holds at once.
inline constexpr std::size_t kMassLanes = std::min<std::size_t>(8, kMaxWidth);

// The ledger's sums of the masses of one model's state (width 1), block by block.
template <bool Ground, bool Drag, bool Momentum>
void measure_masses(const LaneView& v, const State& st, StepScratch& s) {
  constexpr std::size_t L = kMassLanes;
  using VL = V<Tag<L>>;
  const Tag<L> d;
  const Model& m = *v.shape;
  const MassLaw<VL> law = mass_law(d, m);
  const std::size_t n = m.n_masses;
  const double* const arrays[7] = {v.mass, st.x.data(), st.y.data(), st.z.data(),
                                   st.vx.data(), st.vy.data(), st.vz.data()};
  // the masses at `from` (mass, x, y, z, vx, vy, vz) into sums r
  const auto add = [&](const double* const (&from)[7], std::size_t at, MassSums<VL>& sums) HWY_INLINE_LAMBDA {
    VL a[7];
    for (int k = 0; k < 7; ++k) a[k] = hn::LoadU(d, from[k] + at);
    add_mass_terms<Ground, Drag, Momentum>(sums, a[0], Vec3Of<VL>{a[4], a[5], a[6]}, a[1], a[2], a[3], law);
  };
  for (std::size_t begin = 0; begin < n; begin += kLedgerBlock) {
    MassBlockSums<L> block(law);
    const std::size_t end = std::min(n, begin + kLedgerBlock);
    const auto [i, r] = in_eights<L>(begin, end, [&](std::size_t at, std::size_t r) HWY_INLINE_LAMBDA {
      add(arrays, at, block.sums[r]);
    });
    if (i < end) {  // the last masses, padded with zeros
      double tail[7][L] = {};
      for (int k = 0; k < 7; ++k) std::copy(arrays[k] + i, arrays[k] + end, tail[k]);
      const double* const padded[7] = {tail[0], tail[1], tail[2], tail[3], tail[4], tail[5], tail[6]};
      add(padded, 0, block.sums[r]);
    }
    block.store(m, s.ledger_masses.data() + kMassTerms * (begin / kLedgerBlock));
  }
}

// Calls body(first, last) for each thread's share of the masses, on
// scratch.threads threads (width 1; core/step_team.hpp), OR-ing what the
// bodies return. Shares start at multiples of `grain` masses.
template <class Body>
HWY_INLINE unsigned for_mass_shares(std::size_t n, std::size_t grain, const StepScratch& s, Body&& body) {
  std::atomic<unsigned> out{0};
  const std::size_t grains = blocks_of(n, grain);
  StepTeam::shared().run(s.threads, [&](std::size_t me, std::size_t threads) {
    const std::size_t first = std::min(n, grains * me / threads * grain);
    const std::size_t last = std::min(n, grains * (me + 1) / threads * grain);
    out.fetch_or(body(first, last), std::memory_order_relaxed);
  });
  return out.load(std::memory_order_relaxed);
}

// The per-mass arrays symplectic Euler reads and writes, side by side.
struct MassArrays {
  double *x, *y, *z, *vx, *vy, *vz;
  const double *mass, *inv_mass, *free_x, *free_y, *free_z;
  double* dissipated;  // out with Track
};

// Each lane's divergence bounds: centre, squared radius and squared speed.
template <class D>
struct LaneBounds {
  V<D> cx, cy, cz, radius2, speed2;
};

// Symplectic Euler on the masses in the lanes at `at`, pulled by their springs
// with f: external forces, v += dt F/m, friction, damping, x += dt v. Track:
// the energy friction and damping took, into a.dissipated, and the masses'
// ledger terms of the state the step starts from, into `sums`. Returns the
// lanes that stayed within their bounds (NaN fails every comparison).
template <bool Ground, bool Friction, bool Drag, bool Damping, bool Track, bool Momentum, class D>
HWY_INLINE M<D> symplectic_lanes(D d, Vec3Of<V<D>> f, const MassArrays& a, std::size_t at,
                                 const MassLaw<V<D>>& law, const LaneBounds<D>& bounds,
                                 MassSums<V<D>>& sums) {
  const V<D> mass = hn::LoadU(d, a.mass + at);
  Vec3Of<V<D>> u{hn::LoadU(d, a.vx + at), hn::LoadU(d, a.vy + at), hn::LoadU(d, a.vz + at)};
  const V<D> xi = hn::LoadU(d, a.x + at), yi = hn::LoadU(d, a.y + at), zi = hn::LoadU(d, a.z + at);
  if constexpr (Track) add_mass_terms<Ground, Drag, Momentum>(sums, mass, u, xi, yi, zi, law);
  const V<D> normal = add_external_forces<Ground, Friction, Drag>(f, mass, u, zi, law);
  const M<D> at_rest = hn::And(hn::Eq(u.x, law.zero), hn::Eq(u.y, law.zero));
  const V<D> im = hn::LoadU(d, a.inv_mass + at);
  u.x = accelerate(u.x, f.x, im, hn::LoadU(d, a.free_x + at), law);
  u.y = accelerate(u.y, f.y, im, hn::LoadU(d, a.free_y + at), law);
  u.z = accelerate(u.z, f.z, im, hn::LoadU(d, a.free_z + at), law);
  V<D> before = law.zero;
  if constexpr (Track) before = squared_norm(u.x, u.y, u.z);
  if constexpr (Friction) {
    const M<D> active = hn::And(hn::Gt(normal, law.zero), hn::Ne(im, law.zero));
    if (!hn::AllFalse(d, active)) coulomb(u.x, u.y, normal, f.x, f.y, at_rest, mass, active, law);
  }
  if constexpr (Damping) damp(u, law);
  if constexpr (Track)
    hn::StoreU(dissipated_energy(mass, before, squared_norm(u.x, u.y, u.z), law), d, a.dissipated + at);
  hn::StoreU(u.x, d, a.vx + at);
  hn::StoreU(u.y, d, a.vy + at);
  hn::StoreU(u.z, d, a.vz + at);
  const V<D> px = Add(xi, Mul(law.dt, u.x)), py = Add(yi, Mul(law.dt, u.y)), pz = Add(zi, Mul(law.dt, u.z));
  hn::StoreU(px, d, a.x + at);
  hn::StoreU(py, d, a.y + at);
  hn::StoreU(pz, d, a.z + at);
  const M<D> inside =
      hn::Le(squared_norm(Sub(px, bounds.cx), Sub(py, bounds.cy), Sub(pz, bounds.cz)), bounds.radius2);
  return hn::And(inside, hn::Le(squared_norm(u.x, u.y, u.z), bounds.speed2));
}

template <class Scratch>
HWY_INLINE MassArrays mass_arrays_of(const LaneView& v, State& st, Scratch& s) {
  return {st.x.data(), st.y.data(), st.z.data(), st.vx.data(), st.vy.data(), st.vz.data(),
          v.mass,      v.inv_mass,  v.free_x,    v.free_y,     v.free_z,     s.dissipated.data()};
}

// Symplectic Euler on masses [first, last) of W robots side by side, one mass
// of every robot per register. Returns the robots that left their bounds (or
// went NaN), bit r for robot r.
template <std::size_t W, bool Ground, bool Friction, bool Drag, bool Damping>
unsigned symplectic_robots(const LaneView& v, State& st, StepScratch& s, std::size_t first,
                           std::size_t last) {
  const Tag<W> d;
  const MassLaw<V<Tag<W>>> law = mass_law(d, *v.shape);
  const MassPass in = mass_pass_of(v, s);
  const MassArrays a = mass_arrays_of(v, st, s);
  const LaneBounds<Tag<W>> bounds{hn::LoadU(d, s.bound_x.data()), hn::LoadU(d, s.bound_y.data()),
                                  hn::LoadU(d, s.bound_z.data()), hn::LoadU(d, s.bound_radius2.data()),
                                  hn::LoadU(d, s.bound_speed2.data())};
  MassSums<V<Tag<W>>> unused;
  M<Tag<W>> sane = hn::FirstN(d, W);
  with_flag(in.own_start != nullptr, [&](auto own) {
    for (std::size_t i = first; i < last; ++i)
      sane = hn::And(sane, symplectic_lanes<Ground, Friction, Drag, Damping, false, false>(
                               d, gather<W, decltype(own)::value>(d, in, i), a, W * i, law, bounds, unused));
  });
  if (hn::AllTrue(d, sane)) return 0;
  std::uint8_t bits[8] = {};
  hn::StoreMaskBits(d, hn::Not(sane), bits);
  return bits[0];
}

// Masses [i, i + count) of `a` copied into L lanes, padded with massless,
// anchored masses at rest at the origin, which add nothing to any sum and stay
// where they are.
template <std::size_t L>
struct PaddedMasses {
  double x[L] = {}, y[L] = {}, z[L] = {}, vx[L] = {}, vy[L] = {}, vz[L] = {};
  double mass[L] = {}, inv_mass[L] = {}, free_x[L] = {}, free_y[L] = {}, free_z[L] = {};
  double dissipated[L] = {};
  std::size_t count;

  PaddedMasses(const MassArrays& a, std::size_t i, std::size_t n) : count(n) {
    const std::pair<const double*, double*> copies[11] = {
        {a.x + i, x},       {a.y + i, y},           {a.z + i, z},           {a.vx + i, vx},
        {a.vy + i, vy},     {a.vz + i, vz},         {a.mass + i, mass},     {a.inv_mass + i, inv_mass},
        {a.free_x + i, free_x}, {a.free_y + i, free_y}, {a.free_z + i, free_z}};
    for (const auto& [from, to] : copies) std::copy_n(from, count, to);
  }
  MassArrays arrays() { return {x, y, z, vx, vy, vz, mass, inv_mass, free_x, free_y, free_z, dissipated}; }
  // What the step wrote, back to masses [i, i + count) of `a`.
  void store(const MassArrays& a, std::size_t i) const {
    const std::pair<const double*, double*> copies[7] = {{x, a.x + i},   {y, a.y + i},   {z, a.z + i},
                                                         {vx, a.vx + i}, {vy, a.vy + i}, {vz, a.vz + i},
                                                         {dissipated, a.dissipated + i}};
    for (const auto& [from, to] : copies) std::copy_n(from, count, to);
  }
};

// Symplectic Euler on masses [first, last) of one robot (a view of width 1),
// kMassLanes consecutive masses per register, block by block of the ledger
// (first a multiple of kLedgerBlock with Track); a block's last register
// works on copies padded with zeros. Returns 1 when the robot left its bounds.
template <bool Ground, bool Friction, bool Drag, bool Damping, bool Track, bool Momentum>
unsigned symplectic_masses(const LaneView& v, State& st, StepScratch& s, std::size_t first,
                           std::size_t last) {
  constexpr std::size_t L = kMassLanes;
  using VL = V<Tag<L>>;
  const Tag<L> d;
  const Model& m = *v.shape;
  const MassLaw<VL> law = mass_law(d, m);
  const MassPass in = mass_pass_of(v, s);
  const MassArrays a = mass_arrays_of(v, st, s);
  const LaneBounds<Tag<L>> bounds{hn::Set(d, s.bound_x[0]), hn::Set(d, s.bound_y[0]), hn::Set(d, s.bound_z[0]),
                                  hn::Set(d, s.bound_radius2[0]), hn::Set(d, s.bound_speed2[0])};
  // the springs' pull on masses [i, i + count)
  const auto pull = [&](std::size_t i, std::size_t count) HWY_INLINE_LAMBDA {
    double f[3][L];
    for (std::size_t j = 0; j < L; ++j) {
      const Vec3Of<double> one = j < count ? gather<1>(OneDouble(), in, i + j) : Vec3Of<double>{};
      f[0][j] = one.x;
      f[1][j] = one.y;
      f[2][j] = one.z;
    }
    return Vec3Of<VL>{hn::LoadU(d, f[0]), hn::LoadU(d, f[1]), hn::LoadU(d, f[2])};
  };
  M<Tag<L>> sane = hn::FirstN(d, L);
  for (std::size_t begin = first; begin < last; begin += kLedgerBlock) {
    MassBlockSums<L> block(law);
    const std::size_t end = std::min(last, begin + kLedgerBlock);
    const auto [i, r] = in_eights<L>(begin, end, [&](std::size_t at, std::size_t r) HWY_INLINE_LAMBDA {
      sane = hn::And(sane, symplectic_lanes<Ground, Friction, Drag, Damping, Track, Momentum>(
                               d, pull(at, L), a, at, law, bounds, block.sums[r]));
    });
    if (i < end) {
      PaddedMasses<L> tail(a, i, end - i);
      const M<Tag<L>> stayed = symplectic_lanes<Ground, Friction, Drag, Damping, Track, Momentum>(
          d, pull(i, end - i), tail.arrays(), 0, law, bounds, block.sums[r]);
      sane = hn::And(sane, hn::Or(stayed, hn::Not(hn::FirstN(d, end - i))));
      tail.store(a, i);
    }
    if constexpr (Track) block.store(m, s.ledger_masses.data() + kMassTerms * (begin / kLedgerBlock));
  }
  return hn::AllTrue(d, sane) ? 0u : 1u;
}

template <std::size_t W>
void symplectic_euler(const LaneView& v, State& st, StepScratch& s, bool ledger) {
  // the spring pass checks its own scratch (a model without springs has none)
  ledger = W == 1 && ledger && !s.ledger_masses.empty();
  run_spring_pass<W>(v, st.t, of_state(st), s, ledger);
  const Features& f = v.shape->features;
  const std::size_t n = v.shape->n_masses;
  unsigned insane = 0;
  with_flag(f.ground, [&](auto ground) {
    with_flag(f.friction, [&](auto friction) {
      with_flag(f.drag, [&](auto drag) {
        with_flag(f.damping, [&](auto damping) {
          constexpr bool G = decltype(ground)::value, Fr = G && decltype(friction)::value;
          constexpr bool Dr = decltype(drag)::value, Da = decltype(damping)::value;
          if constexpr (W > 1) {
            insane = for_mass_shares(n, 1, s, [&](std::size_t first, std::size_t last) {
              return symplectic_robots<W, G, Fr, Dr, Da>(v, st, s, first, last);
            });
          } else {
            with_flag(ledger, [&](auto track) {
              with_flag(ledger && f.conserves_momentum, [&](auto momentum) {
                constexpr bool Track = decltype(track)::value;
                constexpr bool Momentum = Track && !G && !Dr && decltype(momentum)::value;
                insane = for_mass_shares(n, Track ? kLedgerBlock : kMassLanes, s,
                                         [&](std::size_t first, std::size_t last) {
                  return symplectic_masses<G, Fr, Dr, Da, Track, Momentum>(v, st, s, first, last);
                });
              });
            });
          }
        });
      });
    });
  });
  if (ledger) s.mass_ledger_time = st.t;
  s.checked = true;
  s.insane_lanes = insane;
}
