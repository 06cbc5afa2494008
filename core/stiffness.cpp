#include "core/stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/model.hpp"

namespace springbok {

namespace {

int entry(Eigen::SparseMatrix<double>& m, int row, int col) {
  return static_cast<int>(&m.coeffRef(row, col) - m.valuePtr());
}

}  // namespace

StiffnessMatrix make_stiffness_matrix(const Model& m) {
  const int n = static_cast<int>(m.n_masses), dofs = 3 * n;
  std::vector<Eigen::Triplet<double>> pattern;
  pattern.reserve(6 * m.n_masses + 9 * m.n_springs);
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= r; ++c) pattern.emplace_back(3 * i + r, 3 * i + c, 0.0);
  for (std::size_t s = 0; s < m.n_springs; ++s) {
    const int hi = std::max(m.spring_a[s], m.spring_b[s]), lo = std::min(m.spring_a[s], m.spring_b[s]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) pattern.emplace_back(3 * hi + r, 3 * lo + c, 0.0);
  }
  StiffnessMatrix k;
  k.lower.resize(dofs, dofs);
  k.lower.setFromTriplets(pattern.begin(), pattern.end());  // duplicate springs share entries
  k.lower.makeCompressed();

  k.node_entries.reserve(6 * m.n_masses);
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= r; ++c) k.node_entries.push_back(entry(k.lower, 3 * i + r, 3 * i + c));
  k.spring_entries.reserve(9 * m.n_springs);
  for (std::size_t s = 0; s < m.n_springs; ++s) {
    const int hi = std::max(m.spring_a[s], m.spring_b[s]), lo = std::min(m.spring_a[s], m.spring_b[s]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) k.spring_entries.push_back(entry(k.lower, 3 * hi + r, 3 * lo + c));
  }
  return k;
}

namespace {

// K weighted by `elastic` (the ground's part too) plus C weighted by `viscous`.
void assemble(const Model& m, double t, const double* x, const double* y, const double* z,
              ContactStiffness contact, double elastic, double viscous, StiffnessMatrix& k) {
  double* values = k.lower.valuePtr();
  std::fill(values, values + k.lower.nonZeros(), 0.0);
  const Model::BreathingPhase phase = m.breathing_phase(t);
  const double* free_axes[3] = {m.free_x.data(), m.free_y.data(), m.free_z.data()};

  for (std::size_t s = 0; s < m.n_springs; ++s) {
    const std::int32_t a = m.spring_a[s], b = m.spring_b[s];
    const double l0 = m.rest_length(s, phase), ks = m.spring.k[s];
    const SpringTerms<double> spring = spring_terms<false>(x[a], y[a], z[a], x[b], y[b], z[b], ks, l0, false);
    const double len = spring.length;
    // a slack cable exerts no force (but may pull later: all_nodes counts it)
    if (contact != ContactStiffness::all_nodes && slack(m.spring.cable[s] != 0.0, len, l0)) continue;
    const double n[3] = {spring.dx / len, spring.dy / len, spring.dz / len};
    // dF_a/dx_b = k [(1 - L0/L)(I - n n^T) + n n^T]. The transverse factor
    // 1 - L0/L is negative for a compressed spring (it buckles), which would
    // make M + dt^2 K indefinite; it is clamped at 0 so the matrix stays SPD.
    // The axial term is exact, and a Newton matrix that is approximate only in
    // compression costs iterations, not accuracy: the residual is exact.
    const double transverse = std::max(0.0, 1.0 - l0 / len);
    // the dashpot's c u u^T: dF_a/dv_b = c n n^T
    const double cs = viscous * m.spring.dashpot[s];
    double block[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        block[r][c] = elastic * ks * ((1.0 - transverse) * n[r] * n[c] + (r == c ? transverse : 0.0));
        if (cs != 0.0) block[r][c] += cs * n[r] * n[c];
      }

    // K_aa = K_bb = +block, K_ab = K_ba = -block; locked dofs drop out
    const int ends[2] = {a, b};
    for (int e = 0; e < 2; ++e) {
      const int i = ends[e];
      const int* at = &k.node_entries[6 * static_cast<std::size_t>(i)];
      for (int r = 0, q = 0; r < 3; ++r)
        for (int c = 0; c <= r; ++c, ++q)
          values[at[q]] += block[r][c] * free_axes[r][i] * free_axes[c][i];
    }
    const int hi = std::max(a, b), lo = std::min(a, b);
    const int* at = &k.spring_entries[9 * s];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        values[at[3 * r + c]] -= block[r][c] * free_axes[r][hi] * free_axes[c][lo];
  }

  if (!m.features.ground || elastic == 0.0) return;
  const double kg = elastic * m.ground.stiffness;
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const bool touching = contact == ContactStiffness::all_nodes ||
                          (contact == ContactStiffness::in_contact ? z[i] <= 0.0 : z[i] < 0.0);
    if (touching) values[k.node_entries[6 * i + 5]] += kg * m.free_z[i];
  }
}

}  // namespace

void assemble_stiffness(const Model& m, double t, const double* x, const double* y, const double* z,
                        ContactStiffness contact, StiffnessMatrix& k, double dashpot_weight) {
  assemble(m, t, x, y, z, contact, 1.0, dashpot_weight, k);
}

void assemble_damping(const Model& m, double t, const double* x, const double* y, const double* z,
                      ContactStiffness contact, StiffnessMatrix& c) {
  assemble(m, t, x, y, z, contact, 0.0, 1.0, c);
}

}  // namespace springbok
