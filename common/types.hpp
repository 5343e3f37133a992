// common/types.hpp — shared linear-algebra aliases and the SE(3) pose type (every stage may include).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rf {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Quat = Eigen::Quaterniond;

/// A rigid transformation H = [[R, p], [0, 1]]. X_AB maps coordinates in B to coordinates in A.
struct SE3 {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static SE3 identity() { return {}; }
  SE3 operator*(const SE3& o) const { return {R * o.R, R * o.p + p}; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  Vec3 act(const Vec3& x) const { return R * x + p; }
  bool is_identity(double tol = 0.0) const {
    return (R - Mat3::Identity()).cwiseAbs().maxCoeff() <= tol && p.cwiseAbs().maxCoeff() <= tol;
  }
};

}  // namespace rf
