// topology/centerline_polyline.cpp — polyline length, resampling, smoothing and end tangents.
#include "topology/centerline_polyline.hpp"

#include <algorithm>

namespace rf::topology {

double polyline_length(const std::vector<Vec3>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

std::vector<Vec3> resample_polyline(const std::vector<Vec3>& points, int n) {
  if (points.empty()) return {};
  n = std::max(n, 2);
  const double total = polyline_length(points);
  if (points.size() < 2 || total <= 0.0) return std::vector<Vec3>(static_cast<size_t>(n), points.front());
  std::vector<Vec3> out;
  out.reserve(static_cast<size_t>(n));
  out.push_back(points.front());
  size_t seg = 1;
  double seg_start = 0.0;  // arc length at points[seg - 1]
  for (int k = 1; k + 1 < n; ++k) {
    const double s = total * k / (n - 1);
    while (seg + 1 < points.size() && seg_start + (points[seg] - points[seg - 1]).norm() < s) {
      seg_start += (points[seg] - points[seg - 1]).norm();
      ++seg;
    }
    const double len = (points[seg] - points[seg - 1]).norm();
    const double t = len > 0.0 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    out.push_back(points[seg - 1] + t * (points[seg] - points[seg - 1]));
  }
  out.push_back(points.back());
  return out;
}

void taubin_smooth(std::vector<Vec3>& points, int passes) {
  if (points.size() < 3) return;
  std::vector<Vec3> next = points;
  auto step = [&](double factor) {
    for (size_t i = 1; i + 1 < points.size(); ++i)
      next[i] = points[i] + factor * (0.5 * (points[i - 1] + points[i + 1]) - points[i]);
    points.swap(next);
  };
  for (int p = 0; p < passes; ++p) {
    step(0.5);
    step(-0.53);
  }
}

Vec3 end_tangent(const std::vector<Vec3>& points, double window) {
  if (points.size() < 2) return Vec3::Zero();
  const Vec3& end = points.back();
  double walked = 0.0;
  size_t i = points.size() - 1;
  while (i > 0 && walked < window) {
    walked += (points[i] - points[i - 1]).norm();
    --i;
  }
  const Vec3 d = end - points[i];
  const double len = d.norm();
  return len > 0.0 ? Vec3(d / len) : Vec3::Zero();
}

}  // namespace rf::topology
