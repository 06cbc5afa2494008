// The formulas of core/mass_law.hpp, with no include guard and no namespace of
// their own: core/mass_law.hpp includes them once in namespace springbok, for
// doubles, and core/lane_kernel-inl.h once per Highway target inside that
// target's namespace, so that they are compiled for its instruction set. One
// text, every lane type.
// NOLINT(build/header_guard)
template <class V>
struct Vec3Of {
  V x, y, z;
};

// The uniform parameters of the per-mass physics, broadcast into V.
template <class V>
struct MassLaw {
  V zero, one, half;
  V dt, damping, drag;         // [s], per-step factor [-], c [kg/m]
  V gx, gy, gz;                // [m/s^2]
  V kg, mu_s, mu_k;            // K_G [N/m], friction coefficients [-]
  bool reaction_normal = false;  // friction's load: the ground's reaction, or the pressing force
};

// The parameters of a model, each broadcast into V by `broadcast` (a double
// to V).
template <class V, class Broadcast>
inline MassLaw<V> mass_law_of(const Model& m, Broadcast broadcast) {
  MassLaw<V> p;
  p.zero = broadcast(0.0);
  p.one = broadcast(1.0);
  p.half = broadcast(0.5);
  p.dt = broadcast(m.sim.dt);
  p.damping = broadcast(m.sim.damping);
  p.drag = broadcast(m.sim.drag);
  p.gx = broadcast(m.sim.gravity[0]);
  p.gy = broadcast(m.sim.gravity[1]);
  p.gz = broadcast(m.sim.gravity[2]);
  p.kg = broadcast(m.ground.stiffness);
  p.mu_s = broadcast(m.ground.mu_s);
  p.mu_k = broadcast(m.ground.mu_k);
  p.reaction_normal = m.ground.normal == FrictionNormal::reaction;
  return p;
}

// |v|^2 as the step computes it: (x x + y y) + z z.
template <class V>
inline V squared_norm(V x, V y, V z) {
  return Add(Add(Mul(x, x), Mul(y, y)), Mul(z, z));
}

// Adds gravity, drag -c|v|v and (Ground) the penalty -z K_G below the plane to
// f, the springs' force on a mass; returns the load that presses it into the
// ground for friction (Friction; otherwise zero): at or below the plane, K_G
// times the depth (reaction normal) or the downward part of the forces before
// the ground's (the notes' reading).
template <bool Ground, bool Friction, bool Drag, class V>
inline V add_external_forces(Vec3Of<V>& f, V mass, const Vec3Of<V>& v, V z, const MassLaw<V>& p) {
  f.x = Add(f.x, Mul(mass, p.gx));
  f.y = Add(f.y, Mul(mass, p.gy));
  f.z = Add(f.z, Mul(mass, p.gz));
  if constexpr (Drag) {
    const V c = Mul(p.drag, Sqrt(squared_norm(v.x, v.y, v.z)));
    f.x = Sub(f.x, Mul(c, v.x));
    f.y = Sub(f.y, Mul(c, v.y));
    f.z = Sub(f.z, Mul(c, v.z));
  }
  V normal = p.zero;
  if constexpr (Ground) {
    const auto touching = Le(z, p.zero);
    if (AnyTrue(p.zero, touching)) {  // most masses are above the ground most of the time
      const V depth_force = Mul(Neg(z), p.kg);
      if constexpr (Friction) {
        const V pressed =
            p.reaction_normal ? depth_force : IfThenElseZero(Lt(f.z, p.zero), Neg(f.z));
        normal = IfThenElseZero(touching, pressed);
      }
      f.z = IfThenElse(Lt(z, p.zero), Add(f.z, depth_force), f.z);
    }
  }
  return normal;
}

// The velocity force f gives a mass over a time h, h f / m, along an axis
// that may move (free = 1; 0 on an anchored node or a locked axis; inv_mass =
// 1/m). Every integrator's velocity update goes through it: h = 1 gives the
// acceleration exactly (1 f = f).
template <class V>
inline V velocity_change(V h, V f, V inv_mass, V free) {
  return Mul(Mul(Mul(h, f), inv_mass), free);
}

// u + h f / m.
template <class V>
inline V accelerate(V u, V f, V inv_mass, V free, V h) {
  return Add(u, velocity_change(h, f, inv_mass, free));
}

// u + dt f / m: one step.
template <class V>
inline V accelerate(V u, V f, V inv_mass, V free, const MassLaw<V>& p) {
  return accelerate(u, f, inv_mass, free, p.dt);
}

// Velocity damping, the notes' v *= d once per step.
template <class V>
inline void damp(Vec3Of<V>& u, const MassLaw<V>& p) {
  u.x = Mul(u.x, p.damping);
  u.y = Mul(u.y, p.damping);
  u.z = Mul(u.z, p.damping);
}

// Coulomb friction on the horizontal velocity (vx, vy) that the smooth step
// has just produced, where `active` (a node pressed into the ground that may
// move): `normal` is the load N and (fx, fy) the horizontal force at the start
// of the step.
//  - a node at rest whose horizontal force is within the static cone
//    |F_H| <= mu_s N stays at rest (the notes: "zero the horizontal forces");
//  - otherwise kinetic friction mu_k N acts against the sliding direction for
//    the whole step, but never reverses it: if its impulse mu_k N dt exceeds the
//    horizontal momentum, the node stops (and static friction may hold it next step).
// Returns where the node ends the step at rest horizontally.
template <class V, class M>
inline M coulomb(V& vx, V& vy, V normal, V fx, V fy, M at_rest, V mass, M active,
                 const MassLaw<V>& p) {
  const V cone = Mul(p.mu_s, normal);
  const M stays = And(at_rest, Le(Add(Mul(fx, fx), Mul(fy, fy)), Mul(cone, cone)));
  const V speed = Sqrt(Add(Mul(vx, vx), Mul(vy, vy)));
  const V slow = Div(Mul(Mul(p.mu_k, normal), p.dt), mass);  // speed friction removes this step
  const M held = Or(stays, Le(speed, slow));
  const V keep = Sub(p.one, Div(slow, speed));
  vx = IfThenElse(active, IfThenZeroElse(held, Mul(vx, keep)), vx);
  vy = IfThenElse(active, IfThenZeroElse(held, Mul(vy, keep)), vy);
  return And(active, held);
}

// ---------------------------------------------------------------------------
// the energy ledger's per-mass terms (core/energy.hpp, core/ledger_blocks.hpp)

// Running sums over masses of what the ledger needs of them, without their
// constant factors (applied once to a block's sums: mass_terms_of).
template <class V>
struct MassSums {
  V m_v2;                 // sum m |v|^2
  V m_x, m_y, m_z;        // sum m x
  V z2_below;             // sum z^2 over masses below the plane
  V v3;                   // sum |v|^3
  V px, py, pz, m_speed;  // sum m v, sum m |v|
};

template <class V>
inline MassSums<V> no_mass_sums(const MassLaw<V>& p) {
  return {p.zero, p.zero, p.zero, p.zero, p.zero, p.zero, p.zero, p.zero, p.zero, p.zero};
}

// Adds a mass at x with velocity v to the sums; the momentum only where it is
// conserved (Features::conserves_momentum), the only place it means something.
template <bool Ground, bool Drag, bool Momentum, class V>
inline void add_mass_terms(MassSums<V>& t, V mass, const Vec3Of<V>& v, V x, V y, V z,
                           const MassLaw<V>& p) {
  const V v2 = squared_norm(v.x, v.y, v.z);
  t.m_v2 = Add(t.m_v2, Mul(mass, v2));
  t.m_x = Add(t.m_x, Mul(mass, x));
  t.m_y = Add(t.m_y, Mul(mass, y));
  t.m_z = Add(t.m_z, Mul(mass, z));
  if constexpr (Ground) t.z2_below = Add(t.z2_below, IfThenElseZero(Lt(z, p.zero), Mul(z, z)));
  if constexpr (Drag) t.v3 = Add(t.v3, Mul(v2, Sqrt(v2)));
  if constexpr (Momentum) {
    t.px = Add(t.px, Mul(mass, v.x));
    t.py = Add(t.py, Mul(mass, v.y));
    t.pz = Add(t.pz, Mul(mass, v.z));
    t.m_speed = Add(t.m_speed, Mul(mass, Sqrt(v2)));
  }
}

// A block's sums (in MassSums' order) as the ledger's terms (kMassTerms of
// them, core/ledger_blocks.hpp): kinetic 1/2 sum m|v|^2, gravity -g.(sum m x)
// (m g z for g = (0, 0, -g): zero at the ground plane), ground 1/2 K_G sum z^2
// below the plane [J], drag power c sum |v|^3 [W], momentum sum m v and its
// scale sum m |v| [kg m/s].
inline void mass_terms_of(const double (&sums)[10], double gx, double gy, double gz, double kg,
                          double drag, double* terms) {
  terms[0] = 0.5 * sums[0];
  terms[1] = -((gx * sums[1] + gy * sums[2]) + gz * sums[3]);
  terms[2] = 0.5 * kg * sums[4];
  terms[3] = drag * sums[5];
  for (int k = 0; k < 4; ++k) terms[4 + k] = sums[6 + k];
}

// The kinetic energy friction and damping took from a mass whose |v|^2 went
// from `before` to `after` [J].
template <class V>
inline V dissipated_energy(V mass, V before, V after, const MassLaw<V>& p) {
  return Mul(Mul(p.half, mass), Sub(before, after));
}
