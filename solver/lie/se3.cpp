// solver/lie/se3.cpp — SE(3) maps, adjoints and Jacobians as degree-4 polynomials in ad(xi).
#include "solver/lie/se3.hpp"

#include "solver/lie/series.hpp"

#include <array>
#include <cmath>

namespace rf::lie {
namespace {

// Power-series terms. The Bernoulli series converges for |w| < 4 pi^2; at the largest angle used
// (pi, w = -pi^2) each term shrinks by a factor of 4 at least, so 40 terms reach 1e-24.
constexpr int kTerms = 40;
static_assert(kTerms + 3 <= detail::kBernoulliTerms);

// Coefficients of the degree-4 polynomial for Jr^{-1} = I + ad/2 + c2 ad^2 + c4 ad^4 and their
// s-derivatives (s = -angle^2): Hermite interpolation of G at the eigenvalues 0, +-i angle.
struct JinvPoly {
  double c2, c4, dc2, dc4;
};
JinvPoly jinv_poly(double s) {
  // Terms shrink at least like (|s| / 4 pi^2)^k: take just enough for 1e-17 (5 for the small element
  // rotations of fine meshes, up to kTerms at pi), in double (no cancellation: b_k s^k alternate in sign
  // with s < 0, so every term of each series has the same sign).
  const auto& b = detail::bernoulli_over_factorial();
  const double ratio = std::abs(s) / 39.47841760435743;
  int n = kTerms;
  if (ratio < 1e-300) n = 3;
  else if (ratio < 0.5) n = std::min(kTerms, 3 + static_cast<int>(std::ceil(-17.0 / std::log10(ratio))));
  double c2 = 0, c4 = 0, dc2 = 0, dc4 = 0;
  for (int k = n - 1; k >= 0; --k) {  // Horner in s
    c2 = c2 * s + static_cast<double>((1 - k) * b[k + 1]);
    c4 = c4 * s + static_cast<double>((k + 1) * b[k + 2]);
    dc2 = dc2 * s + static_cast<double>(static_cast<long double>(-k) * (k + 1) * b[k + 2]);
    dc4 = dc4 * s + static_cast<double>(static_cast<long double>(k + 2) * (k + 1) * b[k + 3]);
  }
  return {c2, c4, dc2, dc4};
}

// Jr = I + p1 ad^2 + p2 ad^4 + ad (q0 + q1 ad^2): Hermite interpolation of (1 - e^-z)/z, whose even
// part is sinh(z)/z and odd part (1 - cosh z)/z; both series are entire.
struct JrPoly {
  double p1, p2, q0, q1;
};
JrPoly jr_poly(double s) {
  // e_n = 1/(2n+1)!, o_n = -1/(2n+2)!
  constexpr int n_terms = 24;
  struct Tables {
    std::array<long double, n_terms + 3> e{}, o{};
  };
  static const Tables t = [] {
    Tables r;
    long double f = 1.0L;  // running factorial
    for (int m = 1; m <= 2 * (n_terms + 3); ++m) {
      f *= m;
      if (m % 2 == 1) r.e[(m - 1) / 2] = 1.0L / f;  // m = 2n+1
      else r.o[(m - 2) / 2] = -1.0L / f;             // m = 2n+2
    }
    return r;
  }();
  const auto& e = t.e;
  const auto& o = t.o;
  long double p1 = 0, p2 = 0, q0 = 0, q1 = 0;
  const long double ls = s;
  for (int k = n_terms - 1; k >= 0; --k) {
    p1 = p1 * ls + (1 - k) * e[k + 1];           // sum (2-n) e_n s^(n-1), n = k+1
    p2 = p2 * ls + (k + 1) * e[k + 2];           // sum (n-1) e_n s^(n-2), n = k+2
    q0 = q0 * ls + (1 - k) * o[k];               // sum (1-n) o_n s^n,     n = k
    q1 = q1 * ls + (k + 1) * o[k + 1];           // sum n o_n s^(n-1),     n = k+1
  }
  return {static_cast<double>(p1), static_cast<double>(p2), static_cast<double>(q0), static_cast<double>(q1)};
}

}  // namespace

Eigen::Matrix4d hat6(const Vec6& xi) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<3, 3>() = hat3(xi.tail<3>());
  M.topRightCorner<3, 1>() = xi.head<3>();
  return M;
}

Eigen::Matrix4d to_matrix(const SE3& X) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = X.R;
  M.topRightCorner<3, 1>() = X.p;
  return M;
}

SE3 exp_se3(const Vec6& xi) {
  const Vec3 w = xi.tail<3>();
  return {exp_so3(w), Jl_so3(w) * xi.head<3>()};
}

Vec6 log_se3(const SE3& X) {
  Vec6 xi;
  const Vec3 w = log_so3(X.R);
  xi.tail<3>() = w;
  xi.head<3>() = Jl_inv_so3(w) * X.p;
  return xi;
}

Mat6 Ad(const SE3& X) {
  Mat6 A;
  A.topLeftCorner<3, 3>() = X.R;
  A.topRightCorner<3, 3>() = hat3(X.p) * X.R;
  A.bottomLeftCorner<3, 3>().setZero();
  A.bottomRightCorner<3, 3>() = X.R;
  return A;
}

Mat6 Jr_se3(const Vec6& xi) {
  const double s = -xi.tail<3>().squaredNorm();
  const JrPoly c = jr_poly(s);
  const Mat6 A = ad(xi);
  const Mat6 A2 = A * A;
  const Mat6 A4 = A2 * A2;
  return Mat6::Identity() + c.p1 * A2 + c.p2 * A4 + c.q0 * A + c.q1 * (A * A2);
}

Mat6 Jr_inv_se3(const Vec6& xi) {
  const double s = -xi.tail<3>().squaredNorm();
  const JinvPoly c = jinv_poly(s);
  const Mat6 A = ad(xi);
  const Mat6 A2 = A * A;
  return Mat6::Identity() + 0.5 * A + c.c2 * A2 + c.c4 * (A2 * A2);
}

Vec6 Jr_inv_se3_transpose_times(const Vec6& xi, const Vec6& s) {
  const JinvPoly c = jinv_poly(-xi.tail<3>().squaredNorm());
  const Mat6 Bt = ad(xi).transpose();
  const Vec6 v1 = Bt * s, v2 = Bt * v1, v4 = Bt * (Bt * v2);
  return s + 0.5 * v1 + c.c2 * v2 + c.c4 * v4;
}

namespace {
// ad(xi)^T m for xi = [v; w], m = [a; b]: ad^T = [[-hat w, 0], [-hat v, -hat w]], so [a x w; a x v + b x w],
// three cross products instead of a 6x6 product (a third of the multiplications).
inline Vec6 adT_times(const Vec3& v, const Vec3& w, const Vec6& m) {
  Vec6 r;
  r.head<3>() = m.head<3>().cross(w);
  r.tail<3>() = m.head<3>().cross(v) + m.tail<3>().cross(w);
  return r;
}
inline Mat6 adT_times(const Vec3& v, const Vec3& w, const Mat6& M) {
  Mat6 R;
  for (int c = 0; c < 6; ++c) R.col(c) = adT_times(v, w, Vec6(M.col(c)));
  return R;
}
}  // namespace

JrInvWithDerivative Jr_inv_se3_with_derivative(const Vec6& xi, const Vec6& s) {
  // Jr^{-T} s = s + Bt s / 2 + c2 Bt^2 s + c4 Bt^4 s with Bt = ad(xi)^T, and
  // d(Bt^k s)/dxi = sum_j Bt^j coad(Bt^(k-1-j) s), evaluated Horner-style:
  //   d(Bt^4 s) = L3 + Bt (L2 + Bt (L1 + Bt L0)),  d(Bt^2 s) = L1 + Bt L0,  Li = coad(Bt^i s).
  // c2, c4 depend on xi through sq = -|W|^2, whose gradient is [0, -2 W^T].
  const Vec3 v = xi.head<3>(), w = xi.tail<3>();
  const double sq = -w.squaredNorm();
  const JinvPoly c = jinv_poly(sq);
  // ad = [[W, V], [0, W]] is block upper triangular: ad^2 = [[W^2, X], [0, W^2]] with X = W V + V W, and
  // ad^4 = [[W^4, W^2 X + X W^2], [0, W^4]], from 3x3 products.
  const Mat3 W = hat3(w), V = hat3(v);
  const Mat3 W2 = W * W, X = W * V + V * W, W4 = W2 * W2, Y = W2 * X + X * W2;
  JrInvWithDerivative out;
  const Mat3 diag = Mat3::Identity() + 0.5 * W + c.c2 * W2 + c.c4 * W4;
  out.Jr_inv.topLeftCorner<3, 3>() = diag;
  out.Jr_inv.bottomRightCorner<3, 3>() = diag;
  out.Jr_inv.topRightCorner<3, 3>() = 0.5 * V + c.c2 * X + c.c4 * Y;
  out.Jr_inv.bottomLeftCorner<3, 3>().setZero();
  const Vec6 v1 = adT_times(v, w, s), v2 = adT_times(v, w, v1), v3 = adT_times(v, w, v2), v4 = adT_times(v, w, v3);
  out.JrinvT_s = s + 0.5 * v1 + c.c2 * v2 + c.c4 * v4;
  const Mat6 L0 = coad(s);
  const Mat6 X1 = coad(v1) + adT_times(v, w, L0);  // d(Bt^2 s)
  const Mat6 X2 = coad(v2) + adT_times(v, w, X1);  // d(Bt^3 s)
  const Mat6 X3 = coad(v3) + adT_times(v, w, X2);  // d(Bt^4 s)
  out.dJrinvT_s = 0.5 * L0 + c.c2 * X1 + c.c4 * X3;
  const Vec6 dcoef = c.dc2 * v2 + c.dc4 * v4;
  out.dJrinvT_s.rightCols<3>() += dcoef * (-2.0 * w.transpose());
  return out;
}

}  // namespace rf::lie
