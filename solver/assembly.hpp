// solver/assembly.hpp — global internal/external forces and tangent, assembled into a fixed sparse pattern.
// The pattern and the scatter positions of every element block are computed once by make_workspace(),
// so an iteration only writes values (rebuilding from triplets would cost as much as the assembly).
#pragma once
#include <Eigen/SparseCore>
#include <cmath>
#include <vector>

#include "solver/model.hpp"
#include "solver/workspace.hpp"

namespace rf::solver {

struct Inputs;

/// When the drives are evaluated: in dynamics at `time`; in statics (time NaN) every drive is at
/// load_factor times its profile's final value (joint motions and forces grow with the loads).
/// `inputs` (State::inputs, or null: none) replace profile values where they are set (not NaN).
struct DriveTime {
  double time = NAN;
  double load_factor = 1.0;
  const Inputs* inputs = nullptr;
};

/// The target q_d (with rate and acceleration) of a Motion drive, or the force tau of a Force drive, from the
/// joint's profile alone.
ProfileValue drive_value(const Model& model, const Joint& joint, const DriveTime& when);
/// The same for model.joints[joint] with when.inputs: a set target or force replaces the profile's value (held:
/// rate and acceleration 0).
ProfileValue drive_value(const Model& model, int joint, const DriveTime& when);

/// Internal forces ws.g and, when tangent, resets ws.K and adds the element stiffnesses. `when` sets the level
/// of the beam actuations (as loads: load_factor in statics, load_factor times the profile at `time` in dynamics).
void compute_internal_forces(const Model& model, const std::vector<SE3>& X_WN, bool tangent, Workspace& ws,
                             const DriveTime& when = {});

/// External forces ws.f at load factor lambda and, when tangent, adds -d(ws.f)/dq to ws.K.
/// In dynamics, pass the time: each load is then also scaled by its profile at t, or by its source's
/// inputs->load_level where that is set.
void compute_external_forces(const Model& model, const std::vector<SE3>& X_WN, double lambda, bool tangent,
                             Workspace& ws, double time = NAN, const Inputs* inputs = nullptr);

/// The input in slot i of `values` (Inputs' vectors), NaN when there is none (empty vector, i < 0).
inline double input_at(const std::vector<double>& values, int i) {
  return i >= 0 && static_cast<size_t>(i) < values.size() ? values[static_cast<size_t>(i)] : NAN;
}

/// Joint constraints: ws.phi, their forces B^T lambda added to ws.g and, when tangent, B (right-multiplied by
/// the tangent operator if set), B^T and the constraint-force stiffness d(B^T lambda)/dq into ws.K.
/// Call after compute_internal_forces (which resets ws.g and ws.K). lambda has n_constraints entries.
/// Rows of rigidly driven joints are q - q_d(t) (wrapped to (-pi, pi] for angles).
void compute_constraints(const Model& model, const std::vector<SE3>& X_WN, const Eigen::VectorXd& lambda,
                         bool tangent, Workspace& ws, const DriveTime& when = {});

/// Springs and dampers of flexible joints (about q_d(t) when driven) and prescribed joint forces: their
/// forces added to ws.g (as internal forces), their energy to ws.joint_energy, and when tangent their
/// stiffness (plus damping_factor times the damping matrix, the dynamics' gamma') into ws.K.
/// joint_q: the coordinates of the last accepted state (State::joint_q), which make revolute angles continuous.
/// v: node body twists, or null in statics (no damping).
void compute_joint_springs(const Model& model, const std::vector<SE3>& X_WN, const std::vector<double>& joint_q,
                           const std::vector<Vec6>* v, bool tangent, double damping_factor, Workspace& ws,
                           const DriveTime& when = {});

/// The continuous value of a revolute angle q (from atan2, in (-pi, pi]) nearest to `near`.
double continuous_angle(double q, double near);

/// Records the joint coordinates of an accepted state in joint_q (n_joints), continuous with the last ones.
void update_joint_coordinates(const Model& model, const std::vector<SE3>& X_WN, std::vector<double>& joint_q);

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
/// q_near (State::joint_q) makes revolute angles continuous; null: in (-pi, pi].
std::vector<JointState> compute_joint_states(const Model& model, const std::vector<SE3>& X_WN,
                                             const Eigen::VectorXd& lambda, const std::vector<Vec6>* v,
                                             const std::vector<Vec6>* vdot = nullptr, const DriveTime& when = {},
                                             const std::vector<double>* q_near = nullptr);

/// The residual ||g - f|| on the free dofs and the force scale max(||f||, ||g||), with moments divided by the
/// characteristic length so that both halves of a wrench are in newtons (ws.g holds the constraint and joint-spring
/// forces too). The static solver's convergence measure and the modal analysis's equilibrium check.
struct ResidualNorms {
  double residual = 0.0;
  double reference = 0.0;
};
ResidualNorms residual_norms(const Model& model, const Workspace& ws);

/// Generalized force of one load on its node (body frame) and its derivative with respect to the node's
/// right-trivialised rotation increment (zero for follower loads). Exposed for tests.
void nodal_load_force(const NodalLoad& load, const SE3& X_WN, Vec6& gen, Eigen::Matrix<double, 6, 3>& d_gen_dW);

}  // namespace rf::solver
