#include "core/implicit_euler.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/SparseCholesky>

#include "core/forces.hpp"
#include "core/impulses.hpp"
#include "core/lane_view.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/stiffness.hpp"

namespace springbok {

struct ImplicitEulerWorkspace {
  StiffnessMatrix stiffness;           // K at the Newton iterate [N/m]
  Eigen::SparseMatrix<double> system;  // M + dt^2 K + dt D, lower triangle, K's pattern
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
  Eigen::VectorXd residual, update;    // [N s], [m/s] (3 n_masses)
  std::vector<double> vx0, vy0, vz0;   // velocities at the start of the step [m/s] (n_masses)
};

std::shared_ptr<ImplicitEulerWorkspace> make_implicit_euler_workspace(const Model& m) {
  auto w = std::make_shared<ImplicitEulerWorkspace>();
  w->stiffness = make_stiffness_matrix(m);
  w->system = w->stiffness.lower;
  // the pattern never changes: order and analyse it once, refactorise numerically per iteration
  w->solver.analyzePattern(w->system);
  const auto dofs = static_cast<Eigen::Index>(3 * m.n_masses);
  w->residual.setZero(dofs);
  w->update.setZero(dofs);
  for (auto* v : {&w->vx0, &w->vy0, &w->vz0}) v->assign(m.n_masses, 0.0);
  return w;
}

namespace {

double max_speed_component(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& z) {
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max({worst, std::abs(x[i]), std::abs(y[i]), std::abs(z[i])});
  return worst;
}

// system = M + dt^2 K (+ dt C of the dashpots, in K's assembly) (+ dt D for drag),
// from the stiffness just assembled
void build_system(const Model& m, const State& st, double dt, ImplicitEulerWorkspace& w) {
  const double* k = w.stiffness.lower.valuePtr();
  double* a = w.system.valuePtr();
  const double dt2 = dt * dt;
  const auto nonzeros = static_cast<std::size_t>(w.stiffness.lower.nonZeros());
  for (std::size_t e = 0; e < nonzeros; ++e) a[e] = dt2 * k[e];
  const double c = m.sim.drag;
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const int* at = &w.stiffness.node_entries[6 * i];
    // diagonal entries 00, 11, 22 are at positions 0, 2, 5 of the lower block
    a[at[0]] += m.mass[i];
    a[at[2]] += m.mass[i];
    a[at[5]] += m.mass[i];
    if (!m.features.drag) continue;
    // F = -c |v| v has Jacobian -c (|v| I + v v^T / |v|): symmetric, so it keeps the system SPD
    const double v[3] = {st.vx[i], st.vy[i], st.vz[i]};
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (speed == 0.0) continue;
    const double free[3] = {m.free_x[i], m.free_y[i], m.free_z[i]};
    for (int r = 0, q = 0; r < 3; ++r)
      for (int col = 0; col <= r; ++col, ++q)
        a[at[q]] += dt * c * ((r == col ? speed : 0.0) + v[r] * v[col] / speed) * free[r] * free[col];
  }
}

}  // namespace

int implicit_euler_step(const Model& m, State& st, StepScratch& s, bool track) {
  ImplicitEulerWorkspace& w = *s.implicit;
  const double dt = m.sim.dt, t1 = st.t + dt;
  const std::size_t n = m.n_masses;
  int evaluations = 0;

  if (m.features.friction || track) {
    // friction's inputs (normal loads, at-rest flags, horizontal forces) and the
    // ledger's spring terms come from the start of the step, as in every other
    // integrator
    for (std::size_t i = 0; i < n; ++i) {
      s.start_x[i] = st.x[i];
      s.start_y[i] = st.y[i];
    }
    evaluate_forces(lanes_of(m), st.t,
                    {st.x.data(), st.y.data(), st.z.data(), st.vx.data(), st.vy.data(), st.vz.data()},
                    {s.fx.data(), s.fy.data(), s.fz.data(), s.normal.data(), s.at_rest.data(), track}, s);
    if (m.features.friction) ++evaluations;  // one made for the ledger alone is not the integrator's
  }

  // the state's positions stay x0 until the end of the step; its velocities hold the iterate v1
  w.vx0 = st.vx;
  w.vy0 = st.vy;
  w.vz0 = st.vz;
  const double v0_scale = max_speed_component(w.vx0, w.vy0, w.vz0);
  const double* free_axes[3] = {m.free_x.data(), m.free_y.data(), m.free_z.data()};

  double previous = 0.0;  // residual of the previous iterate, in velocity units [m/s]
  for (int iteration = 0;; ++iteration) {
    // x1 = x0 + dt v1 at the current iterate (the initial guess is v1 = v0)
    for (std::size_t i = 0; i < n; ++i) {
      s.px[i] = st.x[i] + dt * st.vx[i];
      s.py[i] = st.y[i] + dt * st.vy[i];
      s.pz[i] = st.z[i] + dt * st.vz[i];
    }
    evaluate_forces(lanes_of(m), t1, {s.px.data(), s.py.data(), s.pz.data(), st.vx.data(), st.vy.data(), st.vz.data()},
                    {s.gx.data(), s.gy.data(), s.gz.data()}, s);
    ++evaluations;

    // -r, with r = M (v1 - v0) - dt F(x1, v1, t1) on free dofs; |r_i| / m_i measures
    // how far v1 is from solving the step, in m/s
    double largest = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double mi = m.mass[i];
      const auto d = static_cast<Eigen::Index>(3 * i);
      w.residual[d] = -(mi * (st.vx[i] - w.vx0[i]) - dt * s.gx[i]) * free_axes[0][i];
      w.residual[d + 1] = -(mi * (st.vy[i] - w.vy0[i]) - dt * s.gy[i]) * free_axes[1][i];
      w.residual[d + 2] = -(mi * (st.vz[i] - w.vz0[i]) - dt * s.gz[i]) * free_axes[2][i];
      largest = std::max({largest, std::abs(w.residual[d]) * m.inv_mass[i],
                          std::abs(w.residual[d + 1]) * m.inv_mass[i], std::abs(w.residual[d + 2]) * m.inv_mass[i]});
    }
    const double scale = 1.0 + std::max(v0_scale, max_speed_component(st.vx, st.vy, st.vz));
    if (!(largest > kNewtonTolerance * scale)) break;  // converged (a NaN stops too: the run reports it)
    if (iteration == kNewtonMaxIterations) break;

    // The matrix is refactorised only while Newton converges slowly (the residual
    // falls by less than 4x per update): near the solution the previous
    // factorisation still contracts fast, and a factorisation costs far more
    // than a force evaluation.
    if (iteration == 0 || largest > 0.25 * previous) {
      // with the dashpots' C / dt, so that dt^2 (K + C / dt) is their dt C
      assemble_stiffness(m, t1, s.px.data(), s.py.data(), s.pz.data(), ContactStiffness::below_ground,
                         w.stiffness, m.features.dashpots ? 1.0 / dt : 0.0);
      build_system(m, st, dt, w);
      w.solver.factorize(w.system);
    }
    previous = largest;
    w.update = w.solver.solve(w.residual);
    for (std::size_t i = 0; i < n; ++i) {
      const auto d = static_cast<Eigen::Index>(3 * i);
      // anchored nodes and locked axes: their rows are M dv = 0, and the mask makes it exact
      st.vx[i] += w.update[d] * free_axes[0][i];
      st.vy[i] += w.update[d + 1] * free_axes[1][i];
      st.vz[i] += w.update[d + 2] * free_axes[2][i];
    }
  }

  for (std::size_t i = 0; i < n; ++i) {
    st.x[i] += dt * st.vx[i];
    st.y[i] += dt * st.vy[i];
    st.z[i] += dt * st.vz[i];
  }
  apply_impulses(lanes_of(m), st, s, /*shift_positions=*/true, track);
  return evaluations;
}

}  // namespace springbok
