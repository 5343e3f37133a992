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

/// The system on the motions the joints allow, about an equilibrium: K_r = N^T K N and M_r = N^T M N symmetrised,
/// D_r = N^T D N (K, M and D themselves when the model has no constraint rows).
struct ReducedSystem {
  Eigen::SparseMatrix<double> K, D, M;  // (n_dof^2)
  double residual = 0.0;                // [N] the state's residual ||g + B^T lambda - f||, moments over the model size
  double asymmetry = 0.0;               // ||K_r - K_r^T||_F / ||K_r||_F before symmetrisation
};

/// Reduces `lin` (linearise_at_rest at `about`). Throws std::invalid_argument, its message starting with `who`, when
/// the state is not an equilibrium: its residual above equilibrium_tolerance of its force scale (and above 100 times
/// the rounding floor of the stiff terms, which is there even unloaded), or K_r's relative asymmetry above
/// symmetry_tolerance (at an equilibrium of a conservative system the tangent is symmetric: its antisymmetric part is
/// half the co-adjoint of the residual); and, through check_inertia, when a dof has no inertia.
ReducedSystem reduce_at_equilibrium(const Model& model, const State& about, const RestLinearisation& lin,
                                    double equilibrium_tolerance, double symmetry_tolerance, const char* who);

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
