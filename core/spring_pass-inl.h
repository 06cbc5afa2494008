// The spring pass: each slot's force on its end a, and with the ledger the
// springs' energy and actuation power.
// Written over a Highway tag like the rest of core/lane_kernel-inl.h, which
// includes this text once per target inside that target's namespace: no
// include guard and no namespace of its own.
// NOLINT(build/header_guard)

// What the spring pass reads and writes, as plain pointers: each loop keeps
// its own copy, so that its stores (which may alias anything, as SIMD stores
// do) do not make it reload them.
struct SpringPass {
  const std::int32_t *a, *b;                  // slot ends (n_springs)
  SpringParameters<const double*> slot;       // per slot, side by side
  const double *x, *y, *z;                    // positions, side by side
  const double *vx, *vy, *vz;                 // velocities, side by side (read with dashpots)
  double *fx, *fy, *fz;                       // out: per slot, side by side
  double* ledger;                             // out with the ledger: kSpringTerms per block
  const LedgerBlocks* blocks;                 // where each region's blocks are
  double sin_wt, cos_wt;                      // breathing phase at t
  double rate_a, rate_b;                      // dL0/dt coefficients at t (ledger)
};

// The ledger's running sums of L springs: twice their energy, the power
// breathing injects and the power dashpots take (core/spring_law.hpp).
template <class D>
struct SpringSums {
  V<D> energy, tension_rs, tension_rc, dashpot;
};

// A per-mass quantity (positions or velocities) at the ends a and b of L springs.
template <class D>
struct SpringEnds {
  V<D> xa, ya, za, xb, yb, zb;
};

// Three per-mass arrays, one per axis, side by side.
struct Axes3 {
  const double *x, *y, *z;
};

// Ends a at [ea, ea + L), ends b at [eb, eb + L): one load per coordinate.
template <class D>
HWY_INLINE SpringEnds<D> ends_at(D d, Axes3 q, std::size_t ea, std::size_t eb) {
  return {hn::LoadU(d, q.x + ea), hn::LoadU(d, q.y + ea), hn::LoadU(d, q.z + ea),
          hn::LoadU(d, q.x + eb), hn::LoadU(d, q.y + eb), hn::LoadU(d, q.z + eb)};
}

// Width 1: the ends of slots [p, p + L), one run of consecutive ends.
template <class D>
HWY_INLINE SpringEnds<D> run_ends(D d, const SpringPass& in, Axes3 q, std::size_t p) {
  return ends_at(d, q, static_cast<std::size_t>(in.a[p]), static_cast<std::size_t>(in.b[p]));
}

// One coordinate of N slots whose ends come in runs of R consecutive masses
// (R < N: several runs), ends[0], ends[R], ... the first end of each: each
// run's R lanes loaded at once, the halves put together (a gather costs more
// on some CPUs than these loads). Combine is found by argument-dependent
// lookup: the scalar target, which has none, never gets here.
template <std::size_t R, std::size_t N>
HWY_INLINE V<Tag<N>> run_pieces(const double* coord, const std::int32_t* ends) {
  if constexpr (N == R) {
    return hn::LoadU(Tag<N>(), coord + ends[0]);
  } else {
    return Combine(Tag<N>(), run_pieces<R, N / 2>(coord, ends + N / 2), run_pieces<R, N / 2>(coord, ends));
  }
}

// Width 1: the ends of slots [p, p + L) of L / R runs of R.
template <std::size_t R, class D>
HWY_INLINE SpringEnds<D> pieced_ends(D, const SpringPass& in, Axes3 q, std::size_t p) {
  constexpr std::size_t L = hn::MaxLanes(D());
  const std::int32_t *a = in.a + p, *b = in.b + p;
  return {run_pieces<R, L>(q.x, a), run_pieces<R, L>(q.y, a), run_pieces<R, L>(q.z, a),
          run_pieces<R, L>(q.x, b), run_pieces<R, L>(q.y, b), run_pieces<R, L>(q.z, b)};
}

HWY_INLINE Axes3 positions_of(const SpringPass& in) { return {in.x, in.y, in.z}; }
HWY_INLINE Axes3 velocities_of(const SpringPass& in) { return {in.vx, in.vy, in.vz}; }

// L springs with those ends (positions e, velocities u when Dashpots), their
// parameters and outputs at [p, p + L); with the ledger, their energy and
// powers added to `sums`. P: the spring physics the view uses (Features).
template <SpringPhysics P, bool Ledger, class D>
HWY_INLINE void spring_lanes(D d, const SpringPass& in, const SpringEnds<D>& e, const SpringEnds<D>& u,
                             std::size_t p, SpringSums<D>& sums) {
  V<D> l0 = hn::LoadU(d, in.slot.rest + p), rs = l0, rc = l0;
  if constexpr (P.breathing) {
    rs = hn::LoadU(d, in.slot.rest_sin + p);
    rc = hn::LoadU(d, in.slot.rest_cos + p);
    l0 = rest_length(l0, rs, rc, hn::Set(d, in.sin_wt), hn::Set(d, in.cos_wt));
  }
  M<D> cable = hn::FirstN(d, 0);
  if constexpr (P.cables) cable = hn::Ne(hn::LoadU(d, in.slot.cable + p), hn::Zero(d));
  const V<D> k = hn::LoadU(d, in.slot.k + p);
  Dashpot<V<D>> dashpot{k, k, k, k};
  if constexpr (P.dashpots)
    dashpot = {hn::LoadU(d, in.slot.dashpot + p), Sub(u.xb, u.xa), Sub(u.yb, u.ya), Sub(u.zb, u.za)};
  const SpringTerms<V<D>> s =
      spring_terms<P.cables, P.dashpots>(e.xa, e.ya, e.za, e.xb, e.yb, e.zb, k, l0, cable, dashpot);
  hn::StoreU(Mul(s.per_length, s.dx), d, in.fx + p);
  hn::StoreU(Mul(s.per_length, s.dy), d, in.fy + p);
  hn::StoreU(Mul(s.per_length, s.dz), d, in.fz + p);
  if constexpr (Ledger) {
    add_spring_energy(sums.energy, s);
    if constexpr (P.breathing) add_actuation_terms(sums.tension_rs, sums.tension_rc, s, rs, rc);
    if constexpr (P.dashpots) add_dashpot_power(sums.dashpot, s);
  }
}

template <class D>
HWY_INLINE SpringSums<D> no_spring_sums(D d) {
  return {hn::Zero(d), hn::Zero(d), hn::Zero(d), hn::Zero(d)};
}

// Width 1: the region of `runs` runs of R springs from slot `begin`, in
// registers of L = kMaxWidth consecutive slots: a register inside one run
// loads its ends with one load per coordinate, one that spans several runs
// (R < L) puts them together run by run, and slots after the last full register go one at a
// time. Without the ledger, thread `me` of `threads` takes its share of the
// registers; with it, its share of the region's blocks of kLedgerBlock slots,
// whose sums go to in.ledger from block `first_block` on: eight partial sums
// per block, slot s in sum (s - begin) mod 8, added pairwise, which every
// width computes alike.
template <std::size_t R, SpringPhysics P, bool Ledger>
HWY_INLINE void spring_runs(const SpringPass& pass, std::size_t begin, std::size_t runs,
                            std::size_t first_block, std::size_t me, std::size_t threads) {
  constexpr std::size_t L = kMaxWidth, kRegisters = 8 / L;
  const Tag<L> d;
  const SpringPass in = pass;
  const std::size_t slots = R * runs, full = slots / L * L;
  // the ends' positions, and their velocities where a force reads them
  const auto ends = [&](auto tag, Axes3 q, std::size_t p) HWY_INLINE_LAMBDA {
    if constexpr (R >= hn::MaxLanes(decltype(tag)())) return run_ends(tag, in, q, p);
    else return pieced_ends<R>(tag, in, q, p);
  };
  const auto springs = [&](auto tag, std::size_t p, auto& sums) HWY_INLINE_LAMBDA {
    const auto e = ends(tag, positions_of(in), p);
    if constexpr (P.dashpots) spring_lanes<P, Ledger>(tag, in, e, ends(tag, velocities_of(in), p), p, sums);
    else spring_lanes<P, Ledger>(tag, in, e, e, p, sums);
  };
  const auto lanes = [&](std::size_t p, SpringSums<Tag<L>>& sums) HWY_INLINE_LAMBDA { springs(d, p, sums); };
  const auto one = [&](std::size_t p) HWY_INLINE_LAMBDA {
    const Tag<1> d1;
    SpringSums<Tag<1>> sums = no_spring_sums(d1);
    springs(d1, p, sums);
    return sums;
  };
  if constexpr (!Ledger) {
    SpringSums<Tag<L>> unused;
    const std::size_t registers = full / L;
    for (std::size_t q = registers * me / threads; q < registers * (me + 1) / threads; ++q)
      lanes(begin + L * q, unused);
    if (me + 1 == threads)
      for (std::size_t p = begin + full; p < begin + slots; ++p) one(p);
  } else {
    const std::size_t blocks = blocks_of(slots, kLedgerBlock);
    for (std::size_t block = blocks * me / threads; block < blocks * (me + 1) / threads; ++block) {
      SpringSums<Tag<L>> sums[kRegisters];
      for (auto& t : sums) t = no_spring_sums(d);
      const std::size_t first = begin + kLedgerBlock * block;
      const std::size_t last = std::min(begin + slots, first + kLedgerBlock);
      std::size_t p = in_eights<L>(first, std::min(last, begin + full),
                                   [&](std::size_t at, std::size_t r) HWY_INLINE_LAMBDA { lanes(at, sums[r]); })
                          .first;
      double energy[8], rs[8], rc[8], dashpot[8];
      for (std::size_t r = 0; r < kRegisters; ++r) {
        hn::StoreU(sums[r].energy, d, energy + L * r);
        hn::StoreU(sums[r].tension_rs, d, rs + L * r);
        hn::StoreU(sums[r].tension_rc, d, rc + L * r);
        if constexpr (P.dashpots) hn::StoreU(sums[r].dashpot, d, dashpot + L * r);
      }
      // the slots one at a time (a partial sum is never -0, so 0 + x then
      // adding it gives the bits of adding x)
      for (; p < last; ++p) {
        const SpringSums<Tag<1>> t = one(p);
        const std::size_t k = (p - begin) % 8;
        energy[k] += hn::GetLane(t.energy);
        rs[k] += hn::GetLane(t.tension_rs);
        rc[k] += hn::GetLane(t.tension_rc);
        if constexpr (P.dashpots) dashpot[k] += hn::GetLane(t.dashpot);
      }
      double* out = in.ledger + kSpringTerms * (first_block + block);
      out[0] = 0.5 * pairwise_sum(energy);
      out[1] = -(in.rate_a * pairwise_sum(rs) + in.rate_b * pairwise_sum(rc));
      if constexpr (P.dashpots) out[2] = pairwise_sum(dashpot);
      else out[2] = 0.0;
    }
  }
}

template <std::size_t W, SpringPhysics P, bool Ledger>
void spring_pass(const Model& m, const SpringPass& pass, std::size_t me, std::size_t threads) {
  if constexpr (W == 1) {
    const SpringRuns& r = m.spring_runs;
    const LedgerBlocks& blocks = *pass.blocks;
    spring_runs<8, P, Ledger>(pass, 0, r.eights, blocks.region[0], me, threads);
    spring_runs<4, P, Ledger>(pass, r.fours_begin(), r.fours, blocks.region[1], me, threads);
    spring_runs<2, P, Ledger>(pass, r.pairs_begin(), r.pairs, blocks.region[2], me, threads);
    spring_runs<1, P, Ledger>(pass, r.singles_begin(), m.n_springs - r.singles_begin(), blocks.region[3], me,
                              threads);
  } else {
    // one slot of all W robots per register (never with the ledger)
    const Tag<W> d;
    const SpringPass in = pass;
    SpringSums<Tag<W>> unused;
    const std::size_t ns = m.n_springs;
    for (std::size_t s = ns * me / threads; s < ns * (me + 1) / threads; ++s) {
      const std::size_t a = W * static_cast<std::size_t>(in.a[s]), b = W * static_cast<std::size_t>(in.b[s]);
      const SpringEnds<Tag<W>> e = ends_at(d, positions_of(in), a, b);
      if constexpr (P.dashpots) spring_lanes<P, false>(d, in, e, ends_at(d, velocities_of(in), a, b), W * s, unused);
      else spring_lanes<P, false>(d, in, e, e, W * s, unused);
    }
  }
}

// The spring pass of a view at time t at positions and velocities `at`, on
// scratch.threads threads (width 1). With the ledger (and a scratch made for
// it), the springs' sums too.
template <std::size_t W>
void run_spring_pass(const LaneView& v, double t, const PositionsVelocities& at, StepScratch& s, bool ledger) {
  ledger = W == 1 && ledger && !s.ledger_springs.empty();
  const Model& m = *v.shape;
  const Features& f = m.features;
  const auto [phase, rate] =
      f.breathing ? m.breathing_clock(t) : std::pair<Model::BreathingPhase, Model::BreathingRate>{};
  if (ledger) s.spring_ledger_time = t;
  const SpringPass in{m.slot_a.data(), m.slot_b.data(), v.slot, at.x, at.y, at.z, at.vx, at.vy, at.vz,
                      s.spring_fx.data(), s.spring_fy.data(), s.spring_fz.data(), s.ledger_springs.data(),
                      &s.ledger_blocks, phase.sin_wt, phase.cos_wt, rate.a, rate.b};
  with_spring_physics(f, [&](auto physics) {
    with_flag(ledger, [&](auto track) {
      constexpr bool Ledger = W == 1 && decltype(track)::value;
      StepTeam::shared().run(W == 1 ? s.threads : 1, [&](std::size_t me, std::size_t threads) {
        spring_pass<W, decltype(physics)::value, Ledger>(m, in, me, threads);
      });
    });
  });
}
