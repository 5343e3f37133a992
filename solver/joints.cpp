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

void constraint_row_hessian(const Joint& jt, const ConstraintRow& row, const SE3* X_WA, const SE3& X_WB, Mat12& H) {
  using lie::hat3;
  H.setZero();
  if (row.kind == ConstraintRow::Kind::Coordinate) {
    joint_coordinate_hessian(jt, X_WA, X_WB, H);
    return;
  }
  const SE3 G_A = X_WA ? (*X_WA) * jt.X_NA_J : jt.X_NA_J;
  const SE3 G_B = X_WB * jt.X_NB_J;
  const Mat3& R_B = X_WB.R;
  const Vec3& r_B = jt.X_NB_J.p;
  // Under X <- X exp([dU; dW]): R^T v turns into R^T v + hat(R^T v) dW, and p_G moves by R (dU - hat(r) dW).
  // Blocks: rows 0-2 / 3-5 = grad_a force / moment, 6-8 / 9-11 = grad_b; columns likewise for dA, dB.
  switch (row.kind) {
    case ConstraintRow::Kind::WorldAxis:
    case ConstraintRow::Kind::FrameAxis: {
      const bool frame = row.kind == ConstraintRow::Kind::FrameAxis;
      const Vec3 n = frame ? Vec3(G_A.R.col(row.i)) : Vec3(Vec3::Unit(row.i));
      const Vec3 nB = R_B.transpose() * n;
      // grad_b = [nB; r_B x nB]
      const Mat3 dnB_dWB = hat3(nB);
      H.block<3, 3>(6, 9) = dnB_dWB;
      H.block<3, 3>(9, 9) = hat3(r_B) * dnB_dWB;
      if (!X_WA) break;
      const Mat3& R_A = X_WA->R;
      const Vec3& r_A = jt.X_NA_J.p;
      if (!frame) {
        // grad_a = -[nA; r_A x nA], nA = R_A^T n
        const Mat3 dnA = hat3(R_A.transpose() * n);
        H.block<3, 3>(0, 3) = -dnA;
        H.block<3, 3>(3, 3) = -hat3(r_A) * dnA;
        break;
      }
      // The axis n = R_A a turns with A: d nB / d W_A = -R_B^T R_A hat(a).
      const Vec3 a = jt.X_NA_J.R.col(row.i);
      const Mat3 dnB_dWA = -R_B.transpose() * R_A * hat3(a);
      H.block<3, 3>(6, 3) = dnB_dWA;
      H.block<3, 3>(9, 3) = hat3(r_B) * dnB_dWA;
      // grad_a = -[a; r_A x a] + [0; a x (R_A^T d)], d = p_GB - p_GA
      const Vec3 dA = R_A.transpose() * (G_B.p - G_A.p);
      const Mat3 ha = hat3(a), RAB = R_A.transpose() * R_B;
      H.block<3, 3>(3, 0) = -ha;
      H.block<3, 3>(3, 3) = ha * (hat3(dA) + hat3(r_A));
      H.block<3, 3>(3, 6) = ha * RAB;
      H.block<3, 3>(3, 9) = -ha * RAB * hat3(r_B);
      break;
    }
    case ConstraintRow::Kind::Perpendicular: {
      const Vec3 a_w = G_A.R.col(row.i), b_w = G_B.R.col(row.j);
      const Vec3 b_hat = jt.X_NB_J.R.col(row.j);
      // grad_b = [0; b_hat x (R_B^T a_w)]
      H.block<3, 3>(9, 9) = hat3(b_hat) * hat3(R_B.transpose() * a_w);
      if (!X_WA) break;
      const Mat3& R_A = X_WA->R;
      const Vec3 a_hat = jt.X_NA_J.R.col(row.i);
      H.block<3, 3>(9, 3) = -hat3(b_hat) * R_B.transpose() * R_A * hat3(a_hat);
      // grad_a = [0; a_hat x (R_A^T b_w)]
      H.block<3, 3>(3, 3) = hat3(a_hat) * hat3(R_A.transpose() * b_w);
      H.block<3, 3>(3, 9) = -hat3(a_hat) * R_A.transpose() * R_B * hat3(b_hat);
      break;
    }
    case ConstraintRow::Kind::Coordinate:
      break;
  }
}

void joint_coordinate_hessian(const Joint& joint, const SE3* X_WA, const SE3& X_WB, Mat12& H) {
  using K = ConstraintRow::Kind;
  if (joint.type == JointType::Prismatic) {
    constraint_row_hessian(joint, {0, K::FrameAxis, 2, 2, ""}, X_WA, X_WB, H);
    return;
  }
  // q = atan2(s, c): grad q = (c grad s - s grad c) / rho with rho = s^2 + c^2, so
  // H = (grad s grad c^T + c Hs - grad c grad s^T - s Hc) / rho - grad q (2 s grad s + 2 c grad c)^T / rho.
  const ConstraintRow sin_row{0, K::Perpendicular, 1, 0, ""}, cos_row{0, K::Perpendicular, 0, 0, ""};
  double s, c;
  Vec6 sa, sb, ca, cb;
  constraint_row(joint, sin_row, X_WA, X_WB, s, sa, sb);
  constraint_row(joint, cos_row, X_WA, X_WB, c, ca, cb);
  Vec12 gs, gc;
  gs << sa, sb;
  gc << ca, cb;
  if (!X_WA) gs.head<6>().setZero(), gc.head<6>().setZero();
  Mat12 Hs, Hc;
  constraint_row_hessian(joint, sin_row, X_WA, X_WB, Hs);
  constraint_row_hessian(joint, cos_row, X_WA, X_WB, Hc);
  const double rho = s * s + c * c;
  const Vec12 gq = (c * gs - s * gc) / rho;
  H = (gs * gc.transpose() + c * Hs - gc * gs.transpose() - s * Hc) / rho -
      gq * (2.0 * s * gs + 2.0 * c * gc).transpose() / rho;
}

}  // namespace rf::solver
