// solver/lie/se3.hpp — the rigid-motion group SE(3) as free functions (Eigen only).
//
// Tangent ordering: xi = [U; W], translation first, as in Sonneville, Cardona & Bruls (2014).
// hat(xi) = [[hat3(W), U], [0, 0]]. Right (body) perturbations: H <- H exp(hat(xi)).
// Right Jacobian ("tangent operator" T_SE3): exp(xi + d) = exp(xi) exp(Jr(xi) d).
// Jr and Jr^{-1} are evaluated as polynomials in ad(xi) of degree 4 (Cayley-Hamilton: the minimal
// polynomial of ad(xi) divides z (z^2 + a^2)^2), with coefficients from power series in -a^2;
// this is uniformly accurate from a = 0 up to a = pi with no small-angle branch to get wrong.
#pragma once
#include "common/types.hpp"
#include "solver/lie/so3.hpp"

namespace rf::lie {

/// The 4x4 matrix of an se(3) vector.
Eigen::Matrix4d hat6(const Vec6& xi);
/// 4x4 homogeneous matrix of a pose.
Eigen::Matrix4d to_matrix(const SE3& X);

/// Exponential map: R = exp_so3(W), p = Jl_so3(W) U.
SE3 exp_se3(const Vec6& xi);
/// Logarithm (rotation angle in [0, pi]): W = log_so3(R), U = Jl_so3^{-1}(W) p.
Vec6 log_se3(const SE3& X);

/// Adjoint of the group: Ad(X) = [[R, hat3(p) R], [0, R]];  X exp(hat y) X^-1 = exp(hat(Ad(X) y)).
Mat6 Ad(const SE3& X);
/// Adjoint of the algebra: ad(xi) = [[hat3(W), hat3(U)], [0, hat3(W)]];  ad(x) y = [x, y].
inline Mat6 ad(const Vec6& xi) {
  Mat6 A;
  const Mat3 W = hat3(xi.tail<3>());
  A.topLeftCorner<3, 3>() = W;
  A.topRightCorner<3, 3>() = hat3(xi.head<3>());
  A.bottomLeftCorner<3, 3>().setZero();
  A.bottomRightCorner<3, 3>() = W;
  return A;
}
/// Co-adjoint operator: ad(x)^T s = coad(s) x for every x; coad([n; m]) = [[0, hat3(n)], [hat3(n), hat3(m)]].
inline Mat6 coad(const Vec6& s) {
  Mat6 C;
  const Mat3 N = hat3(s.head<3>());
  C.topLeftCorner<3, 3>().setZero();
  C.topRightCorner<3, 3>() = N;
  C.bottomLeftCorner<3, 3>() = N;
  C.bottomRightCorner<3, 3>() = hat3(s.tail<3>());
  return C;
}

/// Right Jacobian of SE(3) (Sonneville's T_SE3).
Mat6 Jr_se3(const Vec6& xi);
/// Inverse right Jacobian of SE(3); singular when the rotation angle reaches 2 pi.
Mat6 Jr_inv_se3(const Vec6& xi);

/// Jr^{-T}(xi) s alone (cheaper than with the derivative).
Vec6 Jr_inv_se3_transpose_times(const Vec6& xi, const Vec6& s);

/// Jr^{-1}(xi) and the derivative of Jr^{-T}(xi) s with respect to xi, for the beam's geometric stiffness.
struct JrInvWithDerivative {
  Mat6 Jr_inv;     // Jr^{-1}(xi)
  Vec6 JrinvT_s;   // Jr^{-T}(xi) s
  Mat6 dJrinvT_s;  // d(Jr^{-T}(xi) s)/d(xi)
};
/// Evaluates Jr^{-1}(xi), Jr^{-T}(xi) s and its xi-derivative together (they share the powers of ad).
JrInvWithDerivative Jr_inv_se3_with_derivative(const Vec6& xi, const Vec6& s);

}  // namespace rf::lie
