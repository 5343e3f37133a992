// solver/lie/so3.hpp — the rotation group SO(3) as free functions (Eigen only).
//
// Conventions (see docs/conventions.md): right (body) perturbations, R <- R exp(hat(w)).
// The right Jacobian Jr is the "tangent operator" T of Geradin & Cardona / Sonneville et al.:
//   exp(w + dw) = exp(w) exp(Jr(w) dw),    Jl(w) = Jr(w)^T = Jr(-w).
// Coefficients are evaluated by their Taylor series below kSeriesAngle, where the closed forms
// lose digits to cancellation.
#pragma once
#include "common/types.hpp"

namespace rf::lie {

/// Angle below which SO(3) coefficients use Taylor series (rad).
inline constexpr double kSeriesAngle = 0.3;

/// Skew matrix: hat3(w) x = w x x. Inline, as the other small builders below: they are called in every element
/// and node evaluation, where an out-of-line call costs as much as the copying it does.
inline Mat3 hat3(const Vec3& w) {
  Mat3 W;
  W << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return W;
}
/// Inverse of hat3 (takes the skew part of W).
inline Vec3 vee3(const Mat3& W) { return 0.5 * Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)); }

/// Rodrigues' formula, exact to machine precision at every angle.
Mat3 exp_so3(const Vec3& w);
/// Rotation vector of R with angle in [0, pi]; robust near 0 and pi (via the unit quaternion).
Vec3 log_so3(const Mat3& R);

/// Right Jacobian (tangent operator) T(w) = I - (1-cos a)/a^2 hat(w) + (a - sin a)/a^3 hat(w)^2.
Mat3 Jr_so3(const Vec3& w);
/// Inverse right Jacobian, T^{-1}(w) = I + hat(w)/2 + (1 - (a/2)cot(a/2))/a^2 hat(w)^2; singular at a = 2 pi.
Mat3 Jr_inv_so3(const Vec3& w);
/// Left Jacobian Jl(w) = Jr(w)^T; maps the translational part of an se(3) vector in exp_se3.
inline Mat3 Jl_so3(const Vec3& w) { return Jr_so3(w).transpose(); }
/// Inverse left Jacobian Jl^{-1}(w) = Jr^{-1}(w)^T.
inline Mat3 Jl_inv_so3(const Vec3& w) { return Jr_inv_so3(w).transpose(); }

/// The scalar coefficients of SO(3) for a given angle a (exposed for tests of their series branches).
struct So3Coefficients {
  double sin_a_over_a;          // sin(a)/a
  double one_minus_cos_over_a2; // (1 - cos a)/a^2
  double a_minus_sin_over_a3;   // (a - sin a)/a^3
  double jinv_coefficient;      // (1 - (a/2)cot(a/2))/a^2
};
So3Coefficients so3_coefficients(double angle);

}  // namespace rf::lie
