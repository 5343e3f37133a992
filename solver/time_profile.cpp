// solver/time_profile.cpp — evaluation of the time histories and cubic-spline construction.
#include "solver/time_profile.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rf::solver {
namespace {

// Normalised shapes s(tau) on [0, 1] with s(0) = 0, s(1) = 1 and their derivatives in tau.
ProfileValue bang_bang(double u) {
  if (u < 0.5) return {2.0 * u * u, 4.0 * u, 4.0};
  const double w = 1.0 - u;
  return {1.0 - 2.0 * w * w, 4.0 * w, -4.0};
}

ProfileValue trapezoid(double u, double f) {
  const double v_max = 1.0 / (1.0 - f), a = v_max / f;
  if (u < f) return {0.5 * a * u * u, a * u, a};
  if (u <= 1.0 - f) return {0.5 * a * f * f + v_max * (u - f), v_max, 0.0};
  const double w = 1.0 - u;
  return {1.0 - 0.5 * a * w * w, a * w, -a};
}

ProfileValue smoothstep(double u, int order) {
  const double u2 = u * u;
  switch (order) {
    case 3: return {u2 * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u), 6.0 - 12.0 * u};
    case 7: {
      const double w = 1.0 - u;
      // 35u^4 - 84u^5 + 70u^6 - 20u^7; s' = 140 u^3 (1-u)^3; s'' = 420 u^2 (1-u)^2 (1-2u)
      return {u2 * u2 * (35.0 + u * (-84.0 + u * (70.0 - 20.0 * u))), 140.0 * u2 * u * w * w * w,
              420.0 * u2 * w * w * (1.0 - 2.0 * u)};
    }
    default: {
      const double w = 1.0 - u;
      return {u2 * u * (10.0 + u * (-15.0 + 6.0 * u)), 30.0 * u2 * w * w, 60.0 * u * w * (1.0 - 2.0 * u)};
    }
  }
}

}  // namespace

ProfileValue TimeProfile::evaluate(double t) const {
  switch (kind) {
    case Kind::Constant:
      return {to, 0.0, 0.0};
    case Kind::Sine: {
      const double w = 2.0 * M_PI * frequency, arg = w * t + phase;
      return {offset + amplitude * std::sin(arg), amplitude * w * std::cos(arg), -amplitude * w * w * std::sin(arg)};
    }
    case Kind::Ramp:
    case Kind::Smooth:
    case Kind::BangBang:
    case Kind::Trapezoid:
    case Kind::Polynomial: {
      if (t < start) return {from, 0.0, 0.0};  // right limits: a ramp starting at t = 0 has its rate at 0
      if (t >= end) return {to, 0.0, 0.0};
      const double T = end - start, u = (t - start) / T, d = to - from;
      ProfileValue s;
      if (kind == Kind::Ramp) s = {u, 1.0, 0.0};
      else if (kind == Kind::BangBang) s = bang_bang(u);
      else if (kind == Kind::Trapezoid) s = trapezoid(u, accel_fraction);
      else s = smoothstep(u, kind == Kind::Smooth ? 5 : order);
      return {from + d * s.value, d * s.rate / T, d * s.accel / (T * T)};
    }
    case Kind::Spline:
    case Kind::Table: {
      const size_t n = knot_t.size();
      if (n == 0) return {};
      if (t <= knot_t.front()) return {knot_value.front(), 0.0, 0.0};
      if (t >= knot_t.back()) return {knot_value.back(), 0.0, 0.0};
      // Binary search: tables from measurements can be long.
      const size_t k = static_cast<size_t>(std::upper_bound(knot_t.begin(), knot_t.end(), t) - knot_t.begin()) - 1;
      const double h = knot_t[k + 1] - knot_t[k], a = (knot_t[k + 1] - t) / h, b = 1.0 - a;
      const double y0 = knot_value[k], y1 = knot_value[k + 1];
      if (kind == Kind::Table) return {a * y0 + b * y1, (y1 - y0) / h, 0.0};
      const double m0 = knot_accel[k], m1 = knot_accel[k + 1];
      return {a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0,
              (y1 - y0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0, a * m0 + b * m1};
    }
  }
  return {};
}

double TimeProfile::final_value() const {
  switch (kind) {
    case Kind::Sine: return offset;
    case Kind::Spline:
    case Kind::Table: return knot_value.empty() ? 0.0 : knot_value.back();
    default: return to;
  }
}

double TimeProfile::settle_time() const {
  switch (kind) {
    case Kind::Constant: return 0.0;
    case Kind::Sine: return std::numeric_limits<double>::infinity();
    case Kind::Spline:
    case Kind::Table: return knot_t.empty() ? 0.0 : knot_t.back();
    default: return end;
  }
}

void make_spline(TimeProfile& p, bool rest_ends) {
  // The tridiagonal system for the knot second derivatives (Press et al., Numerical Recipes, 3.3),
  // solved with Eigen's sparse LU rather than a hand-written Thomas sweep.
  const int n = static_cast<int>(p.knot_t.size());
  p.knot_accel.assign(n, 0.0);
  if (n < 2) return;
  std::vector<Eigen::Triplet<double>> A;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  const auto& x = p.knot_t;
  const auto& y = p.knot_value;
  for (int i = 0; i < n; ++i) {
    if (i == 0 || i == n - 1) {
      if (!rest_ends) {
        A.emplace_back(i, i, 1.0);
        continue;
      }
      // Zero end slope: (y1 - y0)/h - h (2 m0 + m1)/6 = 0 at the start, mirrored at the end.
      const int j = i == 0 ? 1 : n - 2;
      const double h = std::abs(x[j] - x[i]);
      A.emplace_back(i, i, h / 3.0);
      A.emplace_back(i, j, h / 6.0);
      rhs[i] = i == 0 ? (y[1] - y[0]) / h : -(y[n - 1] - y[n - 2]) / h;
      continue;
    }
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    A.emplace_back(i, i - 1, h0 / 6.0);
    A.emplace_back(i, i, (h0 + h1) / 3.0);
    A.emplace_back(i, i + 1, h1 / 6.0);
    rhs[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
  }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(A.begin(), A.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(M);
  const Eigen::VectorXd m = lu.solve(rhs);
  for (int i = 0; i < n; ++i) p.knot_accel[i] = m[i];
}

}  // namespace rf::solver
