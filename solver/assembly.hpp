// solver/assembly.hpp — global internal/external forces and tangent, assembled into a fixed sparse pattern.
// The pattern and the scatter positions of every element block are computed once by make_workspace(),
// so an iteration only writes values (rebuilding from triplets would cost as much as the assembly).
#pragma once
#include <Eigen/SparseCore>
#include <cmath>
#include <vector>

#include "solver/model.hpp"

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
  std::vector<Vec6> elem_strain;       // (n_elements) strain minus reference strain, section frame
  std::vector<Vec6> elem_stress;       // (n_elements) section forces and moments
  std::vector<Vec6> elem_rest_strain;  // (n_elements when the model has actuations) eps0 + actuation shifts
  double max_relative_angle = 0.0;     // largest element end-to-end rotation [rad]
  double force_roundoff = 0.0;         // estimate of the rounding error in g: sum of eps |C| |d/L| [N]

  // ---- written by compute_constraints
  Eigen::VectorXd phi;                 // (n_constraints) constraint values

  // ---- written by update_joint_coordinates at every accepted state (0 at the reference): the joint
  // coordinates made continuous, so that revolute angles past +-pi keep counting the turns (atan2 alone
  // would wrap them, and a torsion spring would snap)
  std::vector<double> joint_q;         // (n_joints) NaN for joints without a coordinate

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
};

/// When the drives are evaluated: in dynamics at `time`; in statics (time NaN) every drive is at
/// load_factor times its profile's final value (joint motions and forces grow with the loads).
struct DriveTime {
  double time = NAN;
  double load_factor = 1.0;
};

/// The target q_d (with rate and acceleration) of a Motion drive, or the force tau of a Force drive.
ProfileValue drive_value(const Model& model, const Joint& joint, const DriveTime& when);

/// Sizes everything from the model and builds the sparse pattern.
Workspace make_workspace(const Model& model);

/// Internal forces ws.g and, when tangent, resets ws.K and adds the element stiffnesses. `when` sets the level
/// of the beam actuations (as loads: load_factor in statics, load_factor times the profile at `time` in dynamics).
void compute_internal_forces(const Model& model, const std::vector<SE3>& X_WN, bool tangent, Workspace& ws,
                             const DriveTime& when = {});

/// External forces ws.f at load factor lambda and, when tangent, adds -d(ws.f)/dq to ws.K.
/// In dynamics, pass the time: each load is then also scaled by its profile at t.
void compute_external_forces(const Model& model, const std::vector<SE3>& X_WN, double lambda, bool tangent,
                             Workspace& ws, double time = NAN);

/// Joint constraints: ws.phi, their forces B^T lambda added to ws.g and, when tangent, B (right-multiplied by
/// the tangent operator if set), B^T and the constraint-force stiffness d(B^T lambda)/dq into ws.K.
/// Call after compute_internal_forces (which resets ws.g and ws.K). lambda has n_constraints entries.
/// Rows of rigidly driven joints are q - q_d(t) (wrapped to (-pi, pi] for angles).
void compute_constraints(const Model& model, const std::vector<SE3>& X_WN, const Eigen::VectorXd& lambda,
                         bool tangent, Workspace& ws, const DriveTime& when = {});

/// Springs and dampers of flexible joints (about q_d(t) when driven) and prescribed joint forces: their
/// forces added to ws.g (as internal forces), their energy to ws.joint_energy, and when tangent their
/// stiffness (plus damping_factor times the damping matrix, the dynamics' gamma') into ws.K.
/// v: node body twists, or null in statics (no damping).
void compute_joint_springs(const Model& model, const std::vector<SE3>& X_WN, const std::vector<Vec6>* v,
                           bool tangent, double damping_factor, Workspace& ws, const DriveTime& when = {});

/// The continuous value of a revolute angle q (from atan2, in (-pi, pi]) nearest to `near`.
double continuous_angle(double q, double near);

/// Records the joint coordinates of an accepted state in ws.joint_q, continuous with the last ones.
void update_joint_coordinates(const Model& model, const std::vector<SE3>& X_WN, Workspace& ws);

/// What each joint does, for output: its coordinate and rate (revolute/prismatic, else NaN) and the wrench
/// [force; moment about the joint origin] that the joint (constraints and spring) exerts on body B,
/// in B's joint frame.
/// q_ddot needs the accelerations vdot (body frames) and includes the velocity term of d(grad q)/dt;
/// drive_force is the actuator's generalized force on the coordinate (driven joints, else NaN).
/// Every joint also has its relative pose: B's joint frame in A's, as a translation and a rotation vector
/// (the coordinates of cylindrical, spherical, universal and planar joints are among them), with their
/// rates (velocities in dynamics: the translation's rate and the relative angular velocity, in A's joint
/// frame).
struct JointState {
  double q = NAN, q_dot = NAN, q_ddot = NAN;
  double drive_force = NAN;
  Vec6 wrench_on_b = Vec6::Zero();
  Vec3 translation = Vec3::Zero(), rotation = Vec3::Zero();
  Vec3 translation_rate = Vec3::Constant(NAN), angular_velocity = Vec3::Constant(NAN);
};
/// q_near (ws.joint_q of the state) makes revolute angles continuous; null: in (-pi, pi].
std::vector<JointState> compute_joint_states(const Model& model, const std::vector<SE3>& X_WN,
                                             const Eigen::VectorXd& lambda, const std::vector<Vec6>* v,
                                             const std::vector<Vec6>* vdot = nullptr, const DriveTime& when = {},
                                             const std::vector<double>* q_near = nullptr);

/// Generalized force of one load on its node (body frame) and its derivative with respect to the node's
/// right-trivialised rotation increment (zero for follower loads). Exposed for tests.
void nodal_load_force(const NodalLoad& load, const SE3& X_WN, Vec6& gen, Eigen::Matrix<double, 6, 3>& d_gen_dW);

}  // namespace rf::solver
