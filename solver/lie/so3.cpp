// solver/lie/so3.cpp — SO(3) maps and Jacobians; series branches below kSeriesAngle.
#include "solver/lie/so3.hpp"

#include <cmath>

#include "solver/lie/series.hpp"

namespace rf::lie {

namespace detail {
const std::array<long double, kBernoulliTerms>& bernoulli_over_factorial() {
  // From b_n = (-1)^(n+1) 2 zeta(2n) / (2 pi)^(2n); zeta by direct summation for n >= 5.
  static const std::array<long double, kBernoulliTerms> b = [] {
    std::array<long double, kBernoulliTerms> t{};
    const long double pi = 3.141592653589793238462643383279502884L;
    t[0] = 1.0L;
    for (int n = 1; n < kBernoulliTerms; ++n) {
      long double zeta = 0.0L;
      if (n == 1) zeta = pi * pi / 6.0L;
      else if (n == 2) zeta = std::pow(pi, 4) / 90.0L;
      else if (n == 3) zeta = std::pow(pi, 6) / 945.0L;
      else if (n == 4) zeta = std::pow(pi, 8) / 9450.0L;
      else
        for (int k = 60; k >= 1; --k) zeta += std::pow(static_cast<long double>(k), -2.0L * n);
      const long double mag = 2.0L * zeta / std::pow(2.0L * pi, 2.0L * n);
      t[n] = (n % 2 == 1) ? mag : -mag;
    }
    return t;
  }();
  return b;
}
}  // namespace detail

So3Coefficients so3_coefficients(double a) {
  // Each coefficient switches to its Taylor series where its closed form would cancel digits:
  // sin(a)/a and (1-cos a)/a^2 = (sin(a/2)/(a/2))^2/2 never cancel, so they use the series only
  // below 0.3; (a - sin a)/a^3 and (1 - (a/2)cot(a/2))/a^2 cancel ~a^2 of their digits, so they
  // use series up to 1 rad (truncation there below 1e-17).
  So3Coefficients c{};
  const double a2 = a * a;
  if (a < kSeriesAngle) {
    c.sin_a_over_a = 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0 * (1.0 - a2 / 72.0 * (1.0 - a2 / 110.0))));
    c.one_minus_cos_over_a2 =
        0.5 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0 * (1.0 - a2 / 90.0 * (1.0 - a2 / 132.0)))));
  } else {
    c.sin_a_over_a = std::sin(a) / a;
    const double h = std::sin(0.5 * a) / (0.5 * a);
    c.one_minus_cos_over_a2 = 0.5 * h * h;
  }
  if (a < 1.0) {
    // Only as many terms as the angle needs (increments of a time step are small, and this runs for
    // every node and element in every iteration): the first term left out is below 1e-18 relative.
    const int k_max = a < 0.1 ? 4 : a < 0.3 ? 6 : 9;
    const int n_max = a < 0.1 ? 6 : a < 0.3 ? 8 : 12;
    // (a - sin a)/a^3 = sum_k (-1)^k a^2k / (2k+3)!
    double t = 0.0;
    for (int k = k_max; k >= 0; --k) t = 1.0 / ((2.0 * k + 2.0) * (2.0 * k + 3.0)) * (1.0 - a2 * t);
    c.a_minus_sin_over_a3 = t;
    // (1 - (a/2)cot(a/2))/a^2 = sum_{n>=1} |b_n| a^(2n-2), |b_n| ~ 2 (2 pi)^(-2n)
    const auto& b = detail::bernoulli_over_factorial();
    double j = 0.0;
    for (int n = n_max; n >= 1; --n) j = j * a2 + static_cast<double>(std::abs(b[n]));
    c.jinv_coefficient = j;
  } else {
    c.a_minus_sin_over_a3 = (a - std::sin(a)) / (a2 * a);
    const double half = 0.5 * a;
    c.jinv_coefficient = (1.0 - half * std::cos(half) / std::sin(half)) / a2;
  }
  return c;
}

Mat3 exp_so3(const Vec3& w) {
  const So3Coefficients c = so3_coefficients(w.norm());
  const Mat3 W = hat3(w);
  return Mat3::Identity() + c.sin_a_over_a * W + c.one_minus_cos_over_a2 * (W * W);
}

Vec3 log_so3(const Mat3& R) {
  // Through the unit quaternion: Eigen's conversion picks the best-conditioned pivot, and
  // angle = 2 atan2(|v|, w) keeps full precision at both ends of [0, pi].
  Quat q(R);
  q.normalize();
  double w = q.w();
  Vec3 v = q.vec();
  if (w < 0.0) w = -w, v = -v;
  const double n = v.norm();
  if (n < 1e-4 * w) {
    const double r2 = (n / w) * (n / w);
    return (2.0 / w) * (1.0 - r2 / 3.0 + r2 * r2 / 5.0) * v;  // 2 atan(r)/r series
  }
  return (2.0 * std::atan2(n, w) / n) * v;
}

Mat3 Jr_so3(const Vec3& w) {
  const So3Coefficients c = so3_coefficients(w.norm());
  const Mat3 W = hat3(w);
  return Mat3::Identity() - c.one_minus_cos_over_a2 * W + c.a_minus_sin_over_a3 * (W * W);
}

Mat3 Jr_inv_so3(const Vec3& w) {
  const So3Coefficients c = so3_coefficients(w.norm());
  const Mat3 W = hat3(w);
  return Mat3::Identity() + 0.5 * W + c.jinv_coefficient * (W * W);
}

}  // namespace rf::lie
