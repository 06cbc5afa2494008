#include "core/stability.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "core/model.hpp"
#include "core/state.hpp"

namespace springbok {

namespace {

// The free dofs' indices and M^-1/2 for each.
struct FreeDofs {
  std::vector<int> index;         // into the 3n dofs
  std::vector<double> inv_sqrt_m; // [kg^-1/2]
};

FreeDofs free_dofs(const Model& m) {
  FreeDofs f;
  const double* free_axes[3] = {m.free_x.data(), m.free_y.data(), m.free_z.data()};
  for (std::size_t i = 0; i < m.n_masses; ++i)
    for (int a = 0; a < 3; ++a)
      if (free_axes[a][i] != 0.0) {
        f.index.push_back(static_cast<int>(3 * i + a));
        f.inv_sqrt_m.push_back(1.0 / std::sqrt(m.mass[i]));
      }
  return f;
}

double largest_dense(const Eigen::SparseMatrix<double>& lower, const FreeDofs& f) {
  const auto n = static_cast<Eigen::Index>(f.index.size());
  std::vector<int> position(static_cast<std::size_t>(lower.rows()), -1);
  for (Eigen::Index i = 0; i < n; ++i) position[static_cast<std::size_t>(f.index[i])] = static_cast<int>(i);
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
  for (int col = 0; col < lower.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, col); it; ++it) {
      const int r = position[static_cast<std::size_t>(it.row())], c = position[static_cast<std::size_t>(col)];
      if (r < 0 || c < 0) continue;
      const double v = it.value() * f.inv_sqrt_m[r] * f.inv_sqrt_m[c];
      s(r, c) = v;
      s(c, r) = v;
    }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(s, Eigen::EigenvaluesOnly);
  return eigen.eigenvalues().maxCoeff();
}

// Lanczos on S = M^-1/2 K M^-1/2 (removed dofs carry zero rows, so they add only
// eigenvalues 0). Full reorthogonalisation keeps the Krylov basis orthogonal in
// floating point, so no spurious copies of converged eigenvalues appear.
double largest_lanczos(const Eigen::SparseMatrix<double>& lower, const FreeDofs& f) {
  const Eigen::Index n = lower.rows();
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < f.index.size(); ++i) scale[f.index[i]] = f.inv_sqrt_m[i];
  const Eigen::SparseMatrix<double> k = lower.selfadjointView<Eigen::Lower>();
  const auto apply = [&](const Eigen::VectorXd& u) -> Eigen::VectorXd {
    return scale.cwiseProduct(k * scale.cwiseProduct(u));
  };

  // the basis holds n x steps doubles: at most about 256 MB, so very large models take fewer steps
  const Eigen::Index affordable = std::max<Eigen::Index>(20, Eigen::Index{32} * 1024 * 1024 / std::max<Eigen::Index>(n, 1));
  const int steps = static_cast<int>(
      std::min({Eigen::Index{kLanczosSteps}, affordable, static_cast<Eigen::Index>(f.index.size())}));
  Eigen::MatrixXd basis(n, steps);
  std::vector<double> alpha, beta;
  // a fixed pseudo-random start, so the estimate is reproducible
  Eigen::VectorXd q(n);
  std::uint64_t seed = 0x9e3779b97f4a7c15ull;
  for (Eigen::Index i = 0; i < n; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    q[i] = (static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5) * (scale[i] != 0.0 ? 1.0 : 0.0);
  }
  q.normalize();
  for (int j = 0; j < steps; ++j) {
    basis.col(j) = q;
    Eigen::VectorXd w = apply(q);
    alpha.push_back(q.dot(w));
    w -= basis.leftCols(j + 1) * (basis.leftCols(j + 1).transpose() * w);
    w -= basis.leftCols(j + 1) * (basis.leftCols(j + 1).transpose() * w);  // twice is enough
    const double b = w.norm();
    if (j + 1 == steps || b < 1e-12 * std::abs(alpha.front()) + 1e-300) break;
    beta.push_back(b);
    q = w / b;
  }
  const auto size = static_cast<Eigen::Index>(alpha.size());
  Eigen::VectorXd diagonal = Eigen::Map<Eigen::VectorXd>(alpha.data(), size);
  Eigen::VectorXd sub = Eigen::VectorXd::Zero(std::max<Eigen::Index>(size - 1, 1));
  for (Eigen::Index i = 0; i + 1 < size; ++i) sub[i] = beta[static_cast<std::size_t>(i)];
  if (size == 1) return diagonal[0];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tridiagonal;
  tridiagonal.computeFromTridiagonal(diagonal, sub.head(size - 1), Eigen::EigenvaluesOnly);
  return tridiagonal.eigenvalues().maxCoeff();
}

// The largest eigenvalue of M^-1 A, A the matrix `assemble` fills.
template <class Assemble>
double largest_eigenvalue(const Model& m, EigenMethod method, Assemble&& assemble) {
  const FreeDofs f = free_dofs(m);
  if (f.index.empty()) return 0.0;
  StiffnessMatrix a = make_stiffness_matrix(m);
  assemble(a);
  if (method == EigenMethod::automatic)
    method = static_cast<int>(f.index.size()) <= kDenseDofs ? EigenMethod::dense : EigenMethod::lanczos;
  return method == EigenMethod::dense ? largest_dense(a.lower, f) : largest_lanczos(a.lower, f);
}

}  // namespace

double max_natural_frequency(const Model& m, const State& st, ContactStiffness contact, EigenMethod method) {
  const double lambda = largest_eigenvalue(m, method, [&](StiffnessMatrix& k) {
    assemble_stiffness(m, st.t, st.x.data(), st.y.data(), st.z.data(), contact, k);
  });
  return std::sqrt(std::max(lambda, 0.0));
}

double max_damping_rate(const Model& m, const State& st, ContactStiffness contact, EigenMethod method) {
  if (!m.features.dashpots) return 0.0;
  return std::max(0.0, largest_eigenvalue(m, method, [&](StiffnessMatrix& c) {
    assemble_damping(m, st.t, st.x.data(), st.y.data(), st.z.data(), contact, c);
  }));
}

double stability_limit(Integrator integrator, double omega_max, double gamma_max) {
  const double gamma = gamma_max, omega = omega_max;
  switch (integrator) {
    case Integrator::symplectic_euler:
    case Integrator::verlet:
      return gamma > 0.0 ? 4.0 / (gamma + std::sqrt(gamma * gamma + 4.0 * omega * omega)) : 2.0 / omega;
    case Integrator::rk4: return gamma > 0.0 ? 2.62 / std::max(omega, gamma) : 2.785 / omega;
    case Integrator::explicit_euler: return 0.0;
    case Integrator::implicit_euler: return std::numeric_limits<double>::infinity();
  }
  return 0.0;
}

}  // namespace springbok
