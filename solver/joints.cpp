// solver/joints.cpp — constraint primitives and the joint types built from them.
#include "solver/joints.hpp"

#include <cmath>

#include "solver/lie/so3.hpp"

namespace rf::solver {

const char* joint_type_name(JointType t) {
  switch (t) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Cylindrical: return "cylindrical";
    case JointType::Spherical: return "spherical";
    case JointType::Universal: return "universal";
    case JointType::Planar: return "planar";
  }
  return "?";
}

std::vector<ConstraintRow> joint_rows(JointType type, int jt) {
  using K = ConstraintRow::Kind;
  const char* axis[] = {"x", "y", "z"};
  std::vector<ConstraintRow> rows;
  auto world = [&](int k) { rows.push_back({jt, K::WorldAxis, k, k, std::string("translation along world ") + axis[k]}); };
  auto frame = [&](int k) { rows.push_back({jt, K::FrameAxis, k, k, std::string("translation along the joint's ") + axis[k]}); };
  // Perpendicularity of A's axis i and B's axis j holds the rotation about the third axis k.
  auto perp = [&](int i, int j, int k) {
    rows.push_back({jt, K::Perpendicular, i, j, std::string("rotation about the joint's ") + axis[k]});
  };
  auto all_rotations = [&] { perp(1, 2, 0), perp(2, 0, 1), perp(0, 1, 2); };
  switch (type) {
    case JointType::Fixed: world(0), world(1), world(2), all_rotations(); break;
    case JointType::Revolute: world(0), world(1), world(2), perp(2, 0, 1), perp(2, 1, 0); break;
    case JointType::Prismatic: frame(0), frame(1), all_rotations(); break;
    case JointType::Cylindrical: frame(0), frame(1), perp(2, 0, 1), perp(2, 1, 0); break;
    case JointType::Spherical: world(0), world(1), world(2); break;
    case JointType::Universal: world(0), world(1), world(2), perp(0, 1, 2); break;
    case JointType::Planar: frame(2), perp(2, 0, 1), perp(2, 1, 0); break;
  }
  return rows;
}

ConstraintRow coordinate_row(JointType type, int jt) {
  return {jt, ConstraintRow::Kind::Coordinate, 2, 2,
          type == JointType::Prismatic ? "prescribed translation along the joint's z" : "prescribed rotation about the joint's z"};
}

void constraint_row(const Joint& jt, const ConstraintRow& row, const SE3* X_WA, const SE3& X_WB, double& value,
                    Vec6& ga, Vec6& gb) {
  if (row.kind == ConstraintRow::Kind::Coordinate) {
    joint_coordinate(jt, X_WA, X_WB, value, ga, gb);
    return;
  }
  // Joint frames in world; r_A, r_B are the joint origins in the node frames.
  const SE3 G_A = X_WA ? (*X_WA) * jt.X_NA_J : jt.X_NA_J;
  const SE3 G_B = X_WB * jt.X_NB_J;
  const Vec3& r_B = jt.X_NB_J.p;
  const Mat3& R_B = X_WB.R;
  ga.setZero();
  gb.setZero();
  switch (row.kind) {
    case ConstraintRow::Kind::WorldAxis:
    case ConstraintRow::Kind::FrameAxis: {
      const Vec3 d = G_B.p - G_A.p;
      const Vec3 n = row.kind == ConstraintRow::Kind::WorldAxis ? Vec3(Vec3::Unit(row.i)) : Vec3(G_A.R.col(row.i));
      value = n.dot(d);
      // d p_G = R (dU - hat(r) dW) for each node; n of a frame axis turns with A.
      const Vec3 nB = R_B.transpose() * n;
      gb.head<3>() = nB;
      gb.tail<3>() = r_B.cross(nB);
      if (X_WA) {
        const Vec3 nA = X_WA->R.transpose() * n;
        ga.head<3>() = -nA;
        ga.tail<3>() = -jt.X_NA_J.p.cross(nA);
        if (row.kind == ConstraintRow::Kind::FrameAxis) {
          const Vec3 a_hat = jt.X_NA_J.R.col(row.i);  // the axis in node A's frame
          ga.tail<3>() += a_hat.cross(X_WA->R.transpose() * d);
        }
      }
      break;
    }
    case ConstraintRow::Kind::Perpendicular: {
      const Vec3 a = G_A.R.col(row.i), b = G_B.R.col(row.j);
      value = a.dot(b);
      const Vec3 b_hat = jt.X_NB_J.R.col(row.j);
      gb.tail<3>() = b_hat.cross(R_B.transpose() * a);
      if (X_WA) {
        const Vec3 a_hat = jt.X_NA_J.R.col(row.i);
        ga.tail<3>() = a_hat.cross(X_WA->R.transpose() * b);
      }
      break;
    }
    case ConstraintRow::Kind::Coordinate:
      break;  // handled above
  }
}

bool has_coordinate(JointType t) { return t == JointType::Revolute || t == JointType::Prismatic; }

void joint_coordinate(const Joint& joint, const SE3* X_WA, const SE3& X_WB, double& q, Vec6& ga, Vec6& gb) {
  using K = ConstraintRow::Kind;
  if (joint.type == JointType::Prismatic) {
    constraint_row(joint, {0, K::FrameAxis, 2, 2, ""}, X_WA, X_WB, q, ga, gb);
    return;
  }
  double s, c;
  Vec6 sa, sb, ca, cb;
  constraint_row(joint, {0, K::Perpendicular, 1, 0, ""}, X_WA, X_WB, s, sa, sb);  // y_A . x_B
  constraint_row(joint, {0, K::Perpendicular, 0, 0, ""}, X_WA, X_WB, c, ca, cb);  // x_A . x_B
  q = std::atan2(s, c);
  const double inv = 1.0 / (s * s + c * c);
  ga = (c * sa - s * ca) * inv;
  gb = (c * sb - s * cb) * inv;
}

}  // namespace rf::solver
