// The formulas of core/spring_law.hpp, with no include guard and no namespace of
// their own: core/spring_law.hpp includes them once in namespace springbok, for
// doubles, and core/lane_kernel-inl.h once per Highway target inside that
// target's namespace, so that they are compiled for its instruction set. One
// text, every lane type.
// NOLINT(build/header_guard)
// L0(t) = L0_init + rs sin_wt + rc cos_wt, where sin_wt and cos_wt carry the
// breathing ramp (Model::breathing_phase) and rs = L0_init b cos c,
// rc = L0_init b sin c (sin(wt + c) = sin wt cos c + cos wt sin c) [m].
template <class V>
inline V rest_length(V rest, V rs, V rc, V sin_wt, V cos_wt) {
  return Add(Add(rest, Mul(rs, sin_wt)), Mul(rc, cos_wt));
}

template <class V>
struct SpringTerms {
  V dx, dy, dz;     // end b - end a [m]
  V length;         // L [m]
  V stretch;        // L - L0 [m]
  V tension;        // the elastic force k (L - L0), 0 for a slack cable [N]
  V per_length;     // the whole axial force / L: the force on end a is per_length (dx, dy, dz) [N/m]
  V rate;           // dL/dt (Dashpots) [m/s]
  V damping;        // the dashpot's force c dL/dt, 0 for a slack cable (Dashpots) [N]
};

// The relative velocity of end b to end a, and the dashpot's coefficient c
// [N s/m] (a Kelvin-Voigt element beside the spring).
template <class V>
struct Dashpot {
  V c, dvx, dvy, dvz;
};

// Where a spring pulls with 0: a cable no longer than its rest length.
template <class V, class M>
inline M slack(M cable, V length, V l0) {
  return And(cable, Le(length, l0));
}

// A spring from end a to end b, stiffness k [N/m], rest length l0 [m].
// Cables: `cable` is true where the spring is tension-only; a cable no longer
// than its rest length is slack and pulls with 0, its dashpot too.
// Dashpots: the axial force gains c dL/dt, dL/dt = (v_b - v_a) . (b - a) / L,
// which resists stretching and shortening but not the rigid motion of the pair.
template <bool Cables, bool Dashpots, class V, class M>
inline SpringTerms<V> spring_terms(V xa, V ya, V za, V xb, V yb, V zb, V k, V l0, M cable,
                                   const Dashpot<V>& dashpot) {
  SpringTerms<V> s;
  s.dx = Sub(xb, xa);
  s.dy = Sub(yb, ya);
  s.dz = Sub(zb, za);
  s.length = Sqrt(Add(Add(Mul(s.dx, s.dx), Mul(s.dy, s.dy)), Mul(s.dz, s.dz)));
  s.stretch = Sub(s.length, l0);
  s.tension = Mul(k, s.stretch);
  if constexpr (Dashpots) {
    const V closing = Add(Add(Mul(dashpot.dvx, s.dx), Mul(dashpot.dvy, s.dy)), Mul(dashpot.dvz, s.dz));
    s.rate = Div(closing, s.length);
    s.damping = Mul(dashpot.c, s.rate);
    s.per_length = Div(Add(s.tension, s.damping), s.length);
  } else {
    s.per_length = Div(s.tension, s.length);
  }
  if constexpr (Cables) {
    const M is_slack = slack(cable, s.length, l0);
    s.tension = IfThenZeroElse(is_slack, s.tension);
    s.per_length = IfThenZeroElse(is_slack, s.per_length);
    if constexpr (Dashpots) s.damping = IfThenZeroElse(is_slack, s.damping);
  }
  return s;
}

// Without a dashpot.
template <bool Cables, class V, class M>
inline SpringTerms<V> spring_terms(V xa, V ya, V za, V xb, V yb, V zb, V k, V l0, M cable) {
  return spring_terms<Cables, false>(xa, ya, za, xb, yb, zb, k, l0, cable, Dashpot<V>{k, k, k, k});
}

// The ledger's running sums over springs: twice their energy, k (L - L0)^2
// (halving the sum is exact, so it is halved once, not per spring), and the
// power breathing injects, dU/dt at fixed positions, -k (L - L0) dL0/dt
// (core/ledger_blocks.hpp). A slack cable adds nothing.
template <class V>
inline void add_spring_energy(V& twice_energy, const SpringTerms<V>& s) {
  twice_energy = Add(twice_energy, Mul(s.tension, s.stretch));
}

// The power needs dL0/dt = rs a + rc b, with a and b from Model::breathing_rate:
// summing k (L - L0) rs and k (L - L0) rc apart, the power of a set of springs
// is -(a sum_1 + b sum_2), one multiplication per spring fewer than summing
// -k (L - L0) dL0/dt spring by spring.
template <class V>
inline void add_actuation_terms(V& tension_rs, V& tension_rc, const SpringTerms<V>& s, V rs, V rc) {
  tension_rs = Add(tension_rs, Mul(s.tension, rs));
  tension_rc = Add(tension_rc, Mul(s.tension, rc));
}

// The power the dashpots take, c (dL/dt)^2 >= 0 (the ledger books it as
// dissipated; core/ledger_blocks.hpp).
template <class V>
inline void add_dashpot_power(V& power, const SpringTerms<V>& s) {
  power = Add(power, Mul(s.damping, s.rate));
}
