#include "core/model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/spring_order.hpp"
#include "core/state.hpp"

namespace springbok {

namespace {

double distance(const Vec3& p, const Vec3& q) {
  const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Whether a mass may move along an axis: neither anchored nor locked there.
bool moves(const MassSpec& m, int axis) { return !m.fixed && !m.locked_axes[axis]; }

bool finite3(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// What is wrong with a spring's own values (not its ends), if anything.
std::string parameter_problem(const SpringSpec& sp) {
  if (!(sp.k >= 0.0) || !std::isfinite(sp.k)) return "k must be >= 0";
  if (!(sp.rest > 0.0) || !std::isfinite(sp.rest)) return "rest length must be > 0";
  if (!std::isfinite(sp.amplitude) || std::abs(sp.amplitude) >= 1.0)
    return "breathing amplitude b must satisfy |b| < 1";
  if (!std::isfinite(sp.phase)) return "phase c must be finite";
  if (!(sp.dashpot >= 0.0) || !std::isfinite(sp.dashpot)) return "dashpot c must be >= 0";
  return {};
}

// The spring physics the kernels specialise on (Features), as the springs have it.
void set_spring_features(Features& f, const std::vector<SpringSpec>& springs) {
  f.breathing = std::any_of(springs.begin(), springs.end(), [](const SpringSpec& s) { return s.amplitude != 0.0; });
  f.cables = std::any_of(springs.begin(), springs.end(), [](const SpringSpec& s) { return s.cable; });
  f.dashpots = std::any_of(springs.begin(), springs.end(), [](const SpringSpec& s) { return s.dashpot != 0.0; });
}

}  // namespace

std::string step_count_problem(double duration, double dt) {
  const double steps = duration / dt;
  if (!(steps > kMaxSteps)) return {};
  char text[160];
  std::snprintf(text, sizeof text, "%.3g s in steps of %.3g s is %.3g steps, more than %.0e: the run would not end",
                duration, dt, steps, kMaxSteps);
  return text;
}

std::string validate(const ModelSpec& spec) {
  const auto& sim = spec.sim;
  if (!(sim.dt > 0.0) || !std::isfinite(sim.dt)) return "simulation.dt must be > 0";
  if (!(sim.duration >= 0.0) || !std::isfinite(sim.duration))
    return "simulation.duration must be >= 0";
  if (const std::string steps = step_count_problem(sim.duration, sim.dt); !steps.empty())
    return "simulation: " + steps;
  if (!finite3(sim.gravity)) return "simulation.gravity must be finite";
  if (!(sim.damping > 0.0 && sim.damping <= 1.0))
    return "simulation.damping must be in (0, 1]";
  if (!(sim.drag >= 0.0) || !std::isfinite(sim.drag)) return "simulation.drag must be >= 0";
  if (!std::isfinite(sim.omega)) return "simulation.omega must be finite";
  if (!(sim.breathing_ramp >= 0.0) || !std::isfinite(sim.breathing_ramp))
    return "simulation.breathing_ramp must be >= 0";
  if (spec.ground.enabled) {
    const auto& g = spec.ground;
    if (!(g.stiffness > 0.0) || !std::isfinite(g.stiffness)) return "ground.stiffness must be > 0";
    if (!(g.mu_s >= 0.0) || !std::isfinite(g.mu_s)) return "ground.mu_s must be >= 0";
    if (!(g.mu_k >= 0.0) || !std::isfinite(g.mu_k)) return "ground.mu_k must be >= 0";
  }
  if (spec.masses.empty()) return "the scene has no masses";
  for (std::size_t i = 0; i < spec.masses.size(); ++i) {
    const auto& m = spec.masses[i];
    const std::string who = "mass " + std::to_string(i);
    if (!(m.mass > 0.0) || !std::isfinite(m.mass)) return who + ": mass must be > 0";
    if (!finite3(m.position)) return who + ": position must be finite";
    if (!finite3(m.velocity)) return who + ": velocity must be finite";
  }
  const auto n = static_cast<std::int64_t>(spec.masses.size());
  if (spec.site_space != 0)
    for (std::size_t i = 0; i < spec.masses.size(); ++i)
      if (spec.masses[i].site < 0 || (i > 0 && spec.masses[i].site <= spec.masses[i - 1].site))
        return "mass " + std::to_string(i) + ": sites must grow with the mass index";
  for (std::size_t s = 0; s < spec.springs.size(); ++s) {
    const auto& sp = spec.springs[s];
    const std::string who = "spring " + std::to_string(s);
    if (sp.a < 0 || sp.a >= n || sp.b < 0 || sp.b >= n)
      return who + ": ends [" + std::to_string(sp.a) + ", " + std::to_string(sp.b) +
             "] name a missing mass (there are " + std::to_string(n) + ")";
    if (sp.a == sp.b) return who + ": both ends are mass " + std::to_string(sp.a);
    if (const std::string problem = parameter_problem(sp); !problem.empty()) return who + ": " + problem;
    if (distance(spec.masses[sp.a].position, spec.masses[sp.b].position) == 0.0)
      return who + ": zero length (its ends coincide)";
  }
  return {};
}

double Model::breathing_scale(double t) const {
  return t < sim.breathing_ramp ? t / sim.breathing_ramp : 1.0;
}

std::pair<Model::BreathingPhase, Model::BreathingRate> Model::breathing_clock(double t) const {
  const double w = sim.omega, wt = w * t, ramp = breathing_scale(t);
  const double ramp_rate = t < sim.breathing_ramp ? 1.0 / sim.breathing_ramp : 0.0;
  const double s = std::sin(wt), c = std::cos(wt);
  return {{ramp * s, ramp * c}, {ramp_rate * s + ramp * w * c, ramp_rate * c - ramp * w * s}};
}

Model::BreathingPhase Model::breathing_phase(double t) const { return breathing_clock(t).first; }

Model::BreathingRate Model::breathing_rate(double t) const { return breathing_clock(t).second; }

Model build_model(const ModelSpec& spec) {
  if (auto problem = validate(spec); !problem.empty()) throw std::invalid_argument(problem);

  Model m;
  m.sim = spec.sim;
  m.ground = spec.ground;
  m.n_masses = spec.masses.size();
  m.n_springs = spec.springs.size();

  const std::size_t n = m.n_masses, ns = m.n_springs;
  m.mass.resize(n);
  m.site.resize(n);
  m.site_space = spec.site_space;
  m.inv_mass.resize(n);
  m.free_x.resize(n);
  m.free_y.resize(n);
  m.free_z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& ms = spec.masses[i];
    m.mass[i] = ms.mass;
    m.site[i] = spec.site_space != 0 ? ms.site : static_cast<std::int64_t>(i);
    m.inv_mass[i] = ms.fixed ? 0.0 : 1.0 / ms.mass;
    m.free_x[i] = moves(ms, 0) ? 1.0 : 0.0;
    m.free_y[i] = moves(ms, 1) ? 1.0 : 0.0;
    m.free_z[i] = moves(ms, 2) ? 1.0 : 0.0;
  }

  m.spring_a.resize(ns);
  m.spring_b.resize(ns);
  for_each_parameter([&](std::vector<double>& values) { values.resize(ns); }, m.spring);
  for (std::size_t s = 0; s < ns; ++s) {
    const auto& sp = spec.springs[s];
    m.spring_a[s] = sp.a;
    m.spring_b[s] = sp.b;
    for_each_parameter([&](std::vector<double>& values, double value) { values[s] = value; }, m.spring,
                       kernel_parameters(sp));
  }

  // CSR: count, prefix-sum, then fill each mass's "as a" part before its "as b"
  // part, both in increasing spring order.
  std::vector<std::int32_t> as_a(n, 0), as_b(n, 0);
  for (std::size_t s = 0; s < ns; ++s) {
    ++as_a[m.spring_a[s]];
    ++as_b[m.spring_b[s]];
  }
  m.node_spring_start.assign(n + 1, 0);
  m.node_spring_split.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    m.node_spring_split[i] = m.node_spring_start[i] + as_a[i];
    m.node_spring_start[i + 1] = m.node_spring_split[i] + as_b[i];
  }
  const SpringOrder order = order_springs(m.spring_a, m.spring_b);
  m.spring_runs = order.runs;
  std::vector<std::int32_t>& slot_of = m.spring_slot;
  slot_of.resize(ns);
  m.slot_a.resize(ns);
  m.slot_b.resize(ns);
  for_each_parameter([&](std::vector<double>& values) { values.resize(ns); }, m.slot);
  for (std::size_t p = 0; p < ns; ++p) {
    const std::int32_t s = order.spring_of_slot[p];
    slot_of[s] = static_cast<std::int32_t>(p);
    m.slot_a[p] = m.spring_a[s];
    m.slot_b[p] = m.spring_b[s];
    for_each_parameter([&](std::vector<double>& slots, const std::vector<double>& springs) { slots[p] = springs[s]; },
                       m.slot, m.spring);
  }
  m.node_spring.resize(2 * ns);
  std::vector<std::int32_t> fill_a(m.node_spring_start.begin(), m.node_spring_start.end() - 1);
  std::vector<std::int32_t> fill_b(m.node_spring_split);
  for (std::size_t s = 0; s < ns; ++s) {
    m.node_spring[fill_a[m.spring_a[s]]++] = slot_of[s];
    m.node_spring[fill_b[m.spring_b[s]]++] = slot_of[s];
  }

  Features& f = m.features;
  f.ground = spec.ground.enabled;
  f.friction = f.ground && (spec.ground.mu_s > 0.0 || spec.ground.mu_k > 0.0);
  f.drag = spec.sim.drag > 0.0;
  f.damping = spec.sim.damping != 1.0;
  set_spring_features(f, spec.springs);
  const bool anchored = std::any_of(spec.masses.begin(), spec.masses.end(), [](const MassSpec& ms) {
    return ms.fixed || ms.locked_axes[0] || ms.locked_axes[1] || ms.locked_axes[2];
  });
  f.conserves_momentum = !f.ground && !f.drag && !f.damping && !anchored &&
                         spec.sim.gravity == Vec3{0.0, 0.0, 0.0};
  return m;
}

void set_springs(Model& m, const std::vector<SpringSpec>& springs, std::span<const std::size_t> changed) {
  if (springs.size() != m.n_springs)
    throw std::invalid_argument("springs: " + std::to_string(springs.size()) + " given, the model has " +
                                std::to_string(m.n_springs));
  // every change is checked before any is made: a refused call leaves the model as it was
  for (const std::size_t s : changed) {
    const std::string who = "spring " + std::to_string(s);
    if (s >= m.n_springs)
      throw std::invalid_argument(who + ": no such spring (there are " + std::to_string(m.n_springs) + ")");
    if (springs[s].a != m.spring_a[s] || springs[s].b != m.spring_b[s])
      throw std::invalid_argument(who + ": its ends cannot change (the model is compiled for them)");
    if (const std::string problem = parameter_problem(springs[s]); !problem.empty())
      throw std::invalid_argument(who + ": " + problem);
  }
  for (const std::size_t s : changed) {
    const std::size_t p = static_cast<std::size_t>(m.spring_slot[s]);
    for_each_parameter([&](std::vector<double>& by_spring, std::vector<double>& by_slot, double value) {
      by_spring[s] = by_slot[p] = value;
    }, m.spring, m.slot, kernel_parameters(springs[s]));
  }
  set_spring_features(m.features, springs);
}

bool same_topology(const Model& a, const Model& b) {
  return a.n_masses == b.n_masses && a.n_springs == b.n_springs && a.site_space == b.site_space &&
         a.site == b.site && a.spring_a == b.spring_a && a.spring_b == b.spring_b;
}

State initial_state(const ModelSpec& spec) {
  State s;
  const std::size_t n = spec.masses.size();
  s.x.resize(n);
  s.y.resize(n);
  s.z.resize(n);
  s.vx.resize(n);
  s.vy.resize(n);
  s.vz.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& m = spec.masses[i];
    s.x[i] = m.position[0];
    s.y[i] = m.position[1];
    s.z[i] = m.position[2];
    s.vx[i] = moves(m, 0) ? m.velocity[0] : 0.0;
    s.vy[i] = moves(m, 1) ? m.velocity[1] : 0.0;
    s.vz[i] = moves(m, 2) ? m.velocity[2] : 0.0;
  }
  return s;
}

Vec3 center_of_mass(const Model& model, const State& state) {
  double mx = 0, my = 0, mz = 0, total = 0;
  for (std::size_t i = 0; i < model.n_masses; ++i) {
    const double m = model.mass[i];
    mx += m * state.x[i];
    my += m * state.y[i];
    mz += m * state.z[i];
    total += m;
  }
  return {mx / total, my / total, mz / total};
}

Vec3 linear_momentum(const Model& model, const State& state) {
  double px = 0, py = 0, pz = 0;
  for (std::size_t i = 0; i < model.n_masses; ++i) {
    const double m = model.mass[i];
    px += m * state.vx[i];
    py += m * state.vy[i];
    pz += m * state.vz[i];
  }
  return {px, py, pz};
}

}  // namespace springbok
