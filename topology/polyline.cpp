// topology/polyline.cpp — arc length and sampling of polylines.
#include "topology/polyline.hpp"

#include <algorithm>

namespace rf::topology {

std::vector<double> cumulative_length(const std::vector<Vec3>& P) {
  std::vector<double> cum{0.0};
  for (size_t k = 0; k + 1 < P.size(); ++k) cum.push_back(cum.back() + (P[k + 1] - P[k]).norm());
  return cum;
}

void sample_polyline(const std::vector<Vec3>& P, const std::vector<double>& cum, double s, Vec3& p, Vec3& t) {
  const size_t n = P.size();
  size_t k = 0;
  while (k + 2 < n && cum[k + 1] < s) ++k;
  const double L = cum[k + 1] - cum[k];
  const double u = L > 0 ? std::clamp((s - cum[k]) / L, 0.0, 1.0) : 0.0;
  p = P[k] + u * (P[k + 1] - P[k]);
  // Halfway into a segment the tangent is the segment's direction; at an inner vertex, the mean of both
  // sides; at an end, the tangent of the circle through the three end points.
  const Vec3 dk = (P[k + 1] - P[k]).normalized();
  auto circle_tangent = [](const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    const Vec3 a = p1 - p0, b = p2 - p0;
    const Vec3 d = a * b.squaredNorm() - b * a.squaredNorm();
    return d.norm() > 0 ? Vec3(d.normalized()) : Vec3(a.normalized());
  };
  const Vec3 at_k = k > 0 ? Vec3(((P[k] - P[k - 1]).normalized() + dk).normalized())
                          : (n > 2 ? circle_tangent(P[0], P[1], P[2]) : dk);
  const Vec3 at_k1 = k + 2 < n ? Vec3((dk + (P[k + 2] - P[k + 1]).normalized()).normalized())
                               : (n > 2 ? Vec3(-circle_tangent(P[n - 1], P[n - 2], P[n - 3])) : dk);
  if (u < 0.5)
    t = ((1.0 - 2.0 * u) * at_k + 2.0 * u * dk).normalized();
  else
    t = ((2.0 - 2.0 * u) * dk + (2.0 * u - 1.0) * at_k1).normalized();
}

}  // namespace rf::topology
