// solver/joints.hpp — joints as relative frames between two nodes (or a node and the ground), written as
// scalar holonomic constraints built from three primitives on the joint frames G_A = H_A J_A, G_B = H_B J_B:
//   world-axis coincidence   e_k . (p_GB - p_GA) = 0
//   frame-axis coincidence   (R_GA e_k) . (p_GB - p_GA) = 0
//   perpendicularity         (R_GA e_i) . (R_GB e_j) = 0
// Their gradients with respect to the nodes' body-frame increments are analytic; the joint types combine
// them (a revolute joint about z_A: three coincidences and z_A perpendicular to x_B and to y_B).
#pragma once
#include <string>
#include <vector>

#include "common/types.hpp"

namespace rf::solver {

enum class JointType { Fixed, Revolute, Prismatic, Cylindrical, Spherical, Universal, Planar };

/// Name of a joint type as in model files ("revolute", ...).
const char* joint_type_name(JointType t);

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int node_a = -1;          // -1: the ground
  int node_b = -1;
  SE3 X_NA_J;               // joint frame in node A's frame (in world when node_a == -1)
  SE3 X_NB_J;               // joint frame in node B's frame at the reference state
  // Flexible joint (revolute and prismatic): a spring and damper on the joint coordinate q (rotation about
  // or translation along the joint z axis, 0 at the reference state): generalized force
  // -(stiffness (q - rest) + damping q_dot). The coordinate itself is then free of constraint rows.
  double stiffness = 0.0;   // [N m/rad] or [N/m]
  double damping = 0.0;     // [N m s/rad] or [N s/m]
  double rest = 0.0;        // [rad] or [m]
  bool flexible() const { return stiffness > 0.0 || damping > 0.0; }
  // Drive (revolute and prismatic): Motion prescribes the coordinate's history q_d(t), as a constraint
  // row q - q_d(t) = 0 on a rigid joint, or, on a flexible one, as the far end of its spring and damper
  // (a series elastic actuator: joint force K (q_d - q) + D (q_d' - q')). Force applies a generalized
  // force tau(t) on the coordinate. `profile` indexes Model::profiles.
  enum class Drive { None, Motion, Force } drive = Drive::None;
  int profile = -1;
  bool driven_rigidly() const { return drive == Drive::Motion && !flexible(); }
};

/// One scalar constraint of a joint.
struct ConstraintRow {
  int joint = -1;
  // Coordinate: the joint coordinate q itself (the row of a rigidly driven joint; q_d(t) is subtracted
  // by the assembly, which knows the time).
  enum class Kind { WorldAxis, FrameAxis, Perpendicular, Coordinate } kind = Kind::WorldAxis;
  int i = 0, j = 0;         // axis indices (0 = x, 1 = y, 2 = z): k = i for the coincidences
  std::string direction;    // for messages: "translation along x", "rotation about y", ...
};

/// The rows of one joint type (the directions it constrains).
std::vector<ConstraintRow> joint_rows(JointType type, int joint_index);
/// The row of a rigidly driven joint's coordinate.
ConstraintRow coordinate_row(JointType type, int joint_index);

/// True when the row's value is an angle (or a cosine), false when it is a length.
inline bool row_is_angular(const Joint& joint, const ConstraintRow& row) {
  return row.kind == ConstraintRow::Kind::Perpendicular ||
         (row.kind == ConstraintRow::Kind::Coordinate && joint.type == JointType::Revolute);
}

/// True for the types with one coordinate (revolute: angle about z; prismatic: translation along z).
bool has_coordinate(JointType type);

/// Joint coordinate q and its gradients with respect to [dU; dW] of node A and node B (body frames):
/// revolute q = atan2(y_A . x_B, x_A . x_B), prismatic q = z_A . (p_GB - p_GA).
void joint_coordinate(const Joint& joint, const SE3* X_WA, const SE3& X_WB, double& q, Vec6& grad_a, Vec6& grad_b);

/// Value of a row and its gradients with respect to [dU; dW] of node A and of node B (body frames).
void constraint_row(const Joint& joint, const ConstraintRow& row, const SE3* X_WA, const SE3& X_WB, double& value,
                    Vec6& grad_a, Vec6& grad_b);

/// Derivative H (12 x 12) of a row's gradient [grad_a; grad_b] with respect to the increments
/// [dU_A; dW_A; dU_B; dW_B] of the two nodes (body frames): the constraint-force stiffness of the row is
/// lambda H. Analytic (tested against central differences of the gradients); ground columns are zero.
void constraint_row_hessian(const Joint& joint, const ConstraintRow& row, const SE3* X_WA, const SE3& X_WB, Mat12& H);

/// The same for the joint coordinate (revolute and prismatic).
void joint_coordinate_hessian(const Joint& joint, const SE3* X_WA, const SE3& X_WB, Mat12& H);

}  // namespace rf::solver
