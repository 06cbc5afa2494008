// The stiffness matrix K = -dF/dx of a model's springs and ground contact, as
// an Eigen sparse matrix over the 3n position dofs (dof 3i + axis). Its sparsity
// pattern depends only on the model, so it is built once and refilled per
// state; implicit Euler factorises M + dt^2 K with it and the stability limit
// takes the eigenvalues of M^-1 K from it.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Sparse>

namespace springbok {

struct Model;

// Which nodes the ground's penalty stiffness K_G (on z) applies to.
enum class ContactStiffness {
  below_ground,  // z < 0: exactly where the penalty force acts (the force's Jacobian)
  in_contact,    // z <= 0: a node resting on the plane counts as touching it
  // every node, and every cable counted taut even while slack: contact and
  // tension that may start later (a conservative bound for a stability limit)
  all_nodes,
};

struct StiffnessMatrix {
  // lower triangle only (what SimplicialLDLT<..., Lower> reads), 3n x 3n [N/m]
  Eigen::SparseMatrix<double> lower;
  // indices into lower.valuePtr(): per node the 6 entries of its diagonal block
  // (00, 10, 20, 11, 21, 22) (6 n_masses); per spring the 9 entries of its
  // off-diagonal block, row node max(a, b), column node min(a, b), row-major
  // (9 n_springs)
  std::vector<int> node_entries, spring_entries;
};

// The pattern of `model`, values zero.
StiffnessMatrix make_stiffness_matrix(const Model& model);

// Fills k.lower with K + w C at positions (x, y, z) and time t (breathing rest
// lengths L0(t), slack cables excluded except under ContactStiffness::all_nodes),
// C = -dF/dv the springs' dashpots' damping matrix: c u u^T per spring, u its
// direction (w = 0: K alone; implicit Euler's M + dt^2 K + dt C is M + dt^2 (K + C / dt)).
// Rows and columns of anchored nodes and locked axes are left zero: those dofs never move.
void assemble_stiffness(const Model& model, double t, const double* x, const double* y, const double* z,
                        ContactStiffness contact, StiffnessMatrix& k, double dashpot_weight = 0.0);

// Fills c.lower with C alone (the springs' dashpots, as above; no ground).
void assemble_damping(const Model& model, double t, const double* x, const double* y, const double* z,
                      ContactStiffness contact, StiffnessMatrix& c);

}  // namespace springbok
