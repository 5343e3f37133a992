// solver/rest_linearisation.hpp — the model's equations of motion linearised about a state at rest, on the dofs the
// supports leave free, with the joint constraints' null-space basis: what modal analysis and the linear state-space
// models are built from.
//
// Increments are right-trivialised node increments H <- H exp(hat(dh)) (body frames, [dU; dW]), as in the solvers.
// About a state at rest the generalized-alpha solver's equations M dh'' + D dh' + K dh = df subject to B dh = 0 are
// exact to first order: the gyroscopic term ad(v)^T M v and the velocity terms of the tangent vanish with v.
#pragma once
#include <Eigen/SparseCore>

#include "solver/model.hpp"
#include "solver/state.hpp"
#include "solver/workspace.hpp"

namespace rf::solver {

struct RestLinearisation {
  Workspace ws;  // sized for the model, holding its forces at the state (g: internal, constraint and spring forces)
  Eigen::SparseMatrix<double> K;  // (n_free^2) the static solver's tangent: elements with their pre-stress, dead
                                  // loads, joint springs and the constraint-force stiffness of the state's multipliers
  Eigen::SparseMatrix<double> D;  // (n_free^2) the joint dampers' d(g)/dv (zero without dampers)
  Eigen::SparseMatrix<double> M;  // (n_free^2) the dynamics' lumped node masses
  Eigen::SparseMatrix<double> B;  // (n_constraints x n_free) the constraint Jacobian
  // (n_free x n_dof, orthonormal columns) a basis of B's null space: the motions the joints allow. Empty when the
  // model has no constraint rows (every free dof is then a dof).
  Eigen::SparseMatrix<double> N;
  int rank = 0;         // independent constraint rows at the state
  int n_dof = 0;        // N's columns, or n_free
  bool damped = false;  // D has a nonzero entry
};

/// Assembles K, D, M and B at `about` (poses, multipliers, joint coordinates and load factor; twists are taken as
/// zero) and the null-space basis N. Uses model.node_mass (compute_node_masses() when it is empty). The caller checks
/// that the state is an equilibrium (residual_norms on the returned workspace).
RestLinearisation linearise_at_rest(const Model& model, const State& about);

/// A basis N (n_free x n_dof, orthonormal columns) of the null space of B (ws.n_constraints x ws.n_free), and the
/// rank of B (rows that are independent at the state).
Eigen::SparseMatrix<double> constraint_null_space(const Model& model, const Workspace& ws,
                                                  const Eigen::SparseMatrix<double>& B, int& rank);

/// Throws std::invalid_argument, its message starting with `who`, naming the node of the first dof of Mr
/// (N^T M N, or M when N is empty) without inertia: massless dofs would have infinite frequencies. Dofs that the
/// joints tie to others with mass are fine.
void check_inertia(const Model& model, const Workspace& ws, const Eigen::SparseMatrix<double>& N,
                   const Eigen::SparseMatrix<double>& Mr, const char* who);

}  // namespace rf::solver
