// solver/workspace.hpp — the solvers' scratch: the assembled forces and tangent in a fixed sparse pattern,
// its factorisation and the Newton iterates. Sized from the Model by make_workspace(); what evolves is in State.
// The pattern and the scatter positions of every element block are computed once, so an iteration only writes
// values (rebuilding from triplets would cost as much as the assembly).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "common/types.hpp"
#include "solver/model.hpp"
#include "solver/sparse_lu.hpp"
#include "solver/state.hpp"

namespace rf::solver {

struct Workspace {
  // ---- sizes and dof map, written by make_workspace
  int n_dof = 0;                       // 6 n_nodes
  int n_free = 0;                      // dofs not held by supports
  int n_constraints = 0;               // joint constraint rows; their multipliers follow the free dofs
  std::vector<int> free_index;         // (n_dof) index among free dofs, -1 when held
  Eigen::SparseMatrix<double> K;       // (n_free + n_constraints)^2: tangent bordered by B and B^T, fixed pattern
  std::vector<int> elem_scatter;       // (144 n_elements) position in K.valuePtr() of each block entry, -1 if held
  std::vector<int> node_scatter;       // (36 n_nodes) same for each node's diagonal block
  std::vector<int> joint_scatter;      // (144 n_joints) node blocks [AA, AB, BA, BB] coupled by each joint
  std::vector<int> row_scatter;        // (24 n_constraints) positions of (row, dof) then (dof, row), 12 dofs each
  std::vector<int> row_diagonal;       // (n_constraints) position of (row, row)

  // ---- written by compute_internal_forces
  Eigen::VectorXd g;                   // (n_dof) internal forces, node body frames
  std::vector<Vec6> elem_strain;       // (n_elements) strain minus reference strain (eps - eps0: the deformation,
                                       // actuation included), section frame
  std::vector<Vec6> elem_stress;       // (n_elements) section forces and moments
  std::vector<Vec6> elem_rest_strain;  // (n_elements when the model has actuations) eps0 + actuation shifts
  double max_relative_angle = 0.0;     // largest element end-to-end rotation [rad]
  double force_roundoff = 0.0;         // estimate of the rounding error in g: sum of eps |C| |d/L| [N]

  // ---- written by compute_constraints
  Eigen::VectorXd phi;                 // (n_constraints) constraint values

  // ---- written by compute_joint_springs (and the driven rows' power by compute_constraints)
  double joint_energy = 0.0;           // elastic energy of the joint springs [J]
  double joint_power_dissipated = 0.0; // D (q_dot - q_d_dot)^2 summed over the dampers [W]
  double drive_power_rows = 0.0;       // power of rigidly driven joints into the system [W]
  double drive_power_joints = 0.0;     // power of series elastic and force drives into the system [W]
  double actuation_power = 0.0;        // power of the beam actuations (active stress) into the system [W]

  // ---- written by compute_external_forces
  Eigen::VectorXd f;                   // (n_dof) external forces at the given load factor, node body frames

  // ---- set by the caller: when non-null, every tangent block of node column j is right-multiplied by
  // (*tangent_right)[j] (the Lie-group integrators' tangent operator T(h dq) of each node)
  const std::vector<Mat6>* tangent_right = nullptr;

  // ---- the solvers' iteration matrix and Newton scratch (step_static, step_dynamic)
  SparseLU lu;                         // factorisation of K; its symbolic analysis is done by make_workspace
  double lu_step = -1.0;               // dynamics: time step of the factorisation held by lu, -1 when none
  int lu_step_iterations = 99;         // dynamics: Newton iterations of the last step (reuse of lu across steps)
  std::vector<Mat6> T;                 // (n_nodes) tangent operators T(h dq) of the iteration matrix
  std::vector<Vec6> dq, v1, vdot1, a1; // (n_nodes) the step's increment, twists, accelerations, pseudo-accelerations
  std::vector<SE3> X_trial;            // (n_nodes) poses being iterated
  Eigen::VectorXd lambda_trial;        // (n_constraints) multipliers being iterated
  Eigen::VectorXd rhs, dx;             // (n_free + n_constraints) Newton right-hand side and correction

  // ---- accelerations from forces: the initial state's, and their jump at an input's jump (dynamic_solver.cpp)
  SparseLU mass_lu;  // [[M, B^T], [B, 0]] in K's pattern; analysed at its first use
  bool mass_lu_analyzed = false;
  Eigen::VectorXd mass_rhs;      // (n_free + n_constraints) its right-hand side, then solution
  Eigen::VectorXd mass_lambda0;  // (n_constraints) zeros: B without the constraint-force stiffness
  Eigen::VectorXd force_jump, forces_before, g_kept, f_kept;  // (n_dof)
  std::vector<Vec6> vdot_jump;                                // (n_nodes)
  Inputs inputs_before;                                       // the inputs before a jump
};

/// Sizes everything from the model, builds the sparse pattern and analyses it for the factorisation.
Workspace make_workspace(const Model& model);

}  // namespace rf::solver
