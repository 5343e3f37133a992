// solver/state_space.hpp — the linear model of small motions about a state at rest, for control design: the
// minimal second-order form  M_r z'' + D_r z' + K_r z = B_u u,  y = C_z z + C_v z' + D_yu u  on generalised
// coordinates z of the constrained system (node increments dh = N z, N the constraints' null-space basis from
// rest_linearisation.hpp), and the first-order form  x' = A x + B u,  y = C x + D u  with x = [z; z'].
//
// K_r, D_r and M_r are N^T K N, N^T D N and N^T M N of linearise_at_rest (the static solver's tangent, the joint
// dampers, the dynamics' lumped masses), so eig(A) are the modal analysis's +-i omega when undamped. Inputs are
// generalized forces F_u (n_free columns), B_u = N^T F_u; outputs are increments of nonlinear quantities from
// their values at the state, whose analytic Jacobians J (n_free columns) give C_z = J N (or C_v for rates).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "solver/model.hpp"
#include "solver/state.hpp"

namespace rf::solver {

/// An input u_k of the linear model: a change of a generalized force from its level at the state.
struct LinearInput {
  // JointForce: a force [N] or torque [N m] on a revolute or prismatic joint's coordinate (as a Force drive's tau),
  //   generalized force grad(q)^T u.
  // Load: a change of the multiplier of the nodal loads `loads` (indices into Model::loads: one model-file load can
  //   be many nodal loads) from their level at the state (dimensionless): their generalized force at the state
  //   times u, exact to first order (a dead load's turning is in K).
  // Actuation: a change of the level of Model::actuations[index] (dimensionless, as the load factor): its internal
  //   force change, exact (the element force is affine in the rest strain it shifts).
  enum class Kind { JointForce, Load, Actuation } kind = Kind::Load;
  int index = -1;          // JointForce: joint; Actuation: actuation
  std::vector<int> loads;  // Load
  std::string name;        // for messages and the index ("joint shoulder", "load 0", ...)
};

/// An output of the linear model: the increment of a quantity from its value at the state.
struct LinearOutput {
  // PointPosition: the named point's world position (3) [m]. PointRotation: its rotation vector increment in world
  // axes, log(R R_0^T) (3) [rad]. JointCoordinate: a revolute or prismatic joint's q (1) [rad or m]. JointRate: its
  // q_dot (1) [rad/s or m/s]. ElementStrain: the element's section strain log(X_A^-1 X_B) / L - eps0 (6: axial,
  // shear y, shear z [-], torsion, bending y, bending z [1/m]).
  enum class Kind {
    PointPosition,
    PointRotation,
    JointCoordinate,
    JointRate,
    ElementStrain
  } kind = Kind::PointPosition;
  int index = -1;    // point (Model::points), joint or element
  std::string name;  // for messages and the index
};

/// Rows of one output (3, 3, 1, 1 or 6).
int output_rows(const LinearOutput& output);
/// Unit of an output's row ("m", "rad", "rad/s", "1/m", "1", ...) and of an input.
std::string output_unit(const Model& model, const LinearOutput& output, int row);
std::string input_unit(const Model& model, const LinearInput& input);
/// Label of an output's row: "x", "y", "z" for points; "q", "q_dot"; "axial", "shear_y", ... for strains.
std::string output_component(const LinearOutput& output, int row);

struct StateSpaceOptions {
  // As ModalOptions: the state's residual over its force scale, and ||K_r - K_r^T||_F / ||K_r||_F, above which the
  // state is not an equilibrium.
  double equilibrium_tolerance = 1e-6;
  double symmetry_tolerance = 1e-8;
  // The first-order A and B hold M_r^-1, dense in general: they are formed up to this many generalised coordinates
  // (1000: A is 2000 x 2000, 32 MB); beyond, only the sparse second-order form is (first_order false).
  int first_order_max_dofs = 1000;
};

struct StateSpaceModel {
  int n_free = 0;                 // dofs not held by supports
  int n_dof = 0;                  // generalised coordinates z (null-space dimension of B)
  int rank = 0;                   // independent constraint rows at the state
  std::vector<int> free_dof;      // (n_free) node dof 6 node + k (0-2 translations, 3-5 rotations) of each free dof
  Eigen::SparseMatrix<double> N;  // (n_free x n_dof) dh = N z (the identity without constraint rows)
  Eigen::SparseMatrix<double> M, D, K;  // (n_dof^2) M_r, D_r, K_r (K_r and M_r symmetrised)
  Eigen::SparseMatrix<double> Bu;       // (n_dof x n_inputs)
  Eigen::SparseMatrix<double> Cz, Cv;   // (n_outputs x n_dof), n_outputs the sum of output_rows
  Eigen::SparseMatrix<double> Dyu;      // (n_outputs x n_inputs): zero (no output depends on an input directly)
  // First-order form (when first_order): A (2 n_dof)^2 and B (2 n_dof x n_inputs) dense; C = [C_z C_v] and D = D_yu.
  bool first_order = false;
  std::string first_order_note;  // why A and B were not formed, or ""
  Eigen::MatrixXd A, B;
  Eigen::SparseMatrix<double> C, Dff;
  Eigen::MatrixXd Fu;      // (n_free x n_inputs) the inputs' generalized forces on the free dofs
  Eigen::MatrixXd Jy;      // (n_outputs x n_free) the outputs' Jacobians (rates: with respect to twists)
  double residual = 0.0;   // [N] the state's residual
  double asymmetry = 0.0;  // of K_r before symmetrisation
};

/// Throws std::invalid_argument naming the option out of range.
void check_state_space_options(const StateSpaceOptions& options);

/// The linear model about `about` (taken at rest). Throws std::invalid_argument for bad options, a state that does
/// not fit the model, no inputs or no outputs, an input or output naming nothing (index out of range, a joint
/// without a coordinate or whose coordinate is rigidly driven, an empty load list), follower loads active at the
/// state (their stiffness is not symmetric), a state off equilibrium (as modal_analysis) or a dof without inertia.
StateSpaceModel linearise(const Model& model, const State& about, const std::vector<LinearInput>& inputs,
                          const std::vector<LinearOutput>& outputs, const StateSpaceOptions& options = {});

/// The nonlinear output: its increment at poses X_WN (and node twists v for rates, null: at rest) from its value at
/// `about`. For tests of the Jacobians and for comparing with nonlinear runs.
Eigen::VectorXd output_increment(const Model& model, const State& about, const LinearOutput& output,
                                 const std::vector<SE3>& X_WN, const std::vector<Vec6>* v = nullptr);

}  // namespace rf::solver
