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
