// topology/section_geometry.cpp — nesting of section loops into regions with holes.
#include "topology/section_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace rf::topology {

double signed_area(const Polygon2& p) {
  double a = 0.0;
  for (size_t i = 0, n = p.size(); i < n; ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

bool contains(const Polygon2& p, const Vec2& q) {
  bool inside = false;
  for (size_t i = 0, n = p.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = p[i];
    const Vec2& b = p[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

Polygon2 convex_outline(const SectionShape& shape) {
  // Andrew's monotone chain, written here: CGAL's convex_hull_2 would bring CGAL into this light unit (CGAL is
  // confined to the skeleton and slicing units), for twenty lines.
  std::vector<Vec2> pts;
  for (const SectionRegion& r : shape.regions) pts.insert(pts.end(), r.outer.begin(), r.outer.end());
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  const auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  Polygon2 hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i > 0; --i) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0.0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

SectionShape classify_loops(std::vector<Polygon2> loops) {
  loops.erase(std::remove_if(loops.begin(), loops.end(),
                             [](const Polygon2& p) { return p.size() < 3 || signed_area(p) == 0.0; }),
              loops.end());
  const size_t n = loops.size();
  std::vector<double> area(n);
  for (size_t i = 0; i < n; ++i) area[i] = std::abs(signed_area(loops[i]));
  // Loops from a slice do not cross, so one vertex tells whether a loop lies inside another.
  std::vector<int> depth(n, 0), parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j || area[j] <= area[i] || !contains(loops[j], loops[i][0])) continue;
      ++depth[i];
      if (parent[i] < 0 || area[j] < area[parent[i]]) parent[i] = static_cast<int>(j);
    }
  SectionShape shape;
  std::vector<int> region_of(n, -1);
  for (size_t i = 0; i < n; ++i) {
    if (depth[i] % 2 != 0) continue;
    if (signed_area(loops[i]) < 0) std::reverse(loops[i].begin(), loops[i].end());
    region_of[i] = static_cast<int>(shape.regions.size());
    shape.regions.push_back({loops[i], {}});
  }
  for (size_t i = 0; i < n; ++i) {
    if (depth[i] % 2 == 0) continue;
    if (signed_area(loops[i]) > 0) std::reverse(loops[i].begin(), loops[i].end());
    shape.regions[region_of[parent[i]]].holes.push_back(loops[i]);
  }
  return shape;
}

SectionShape region_at(const SectionShape& shape, const Vec2& q) {
  SectionShape out;
  if (shape.empty()) return out;
  size_t best = 0;
  double best_distance = 1e300;
  for (size_t r = 0; r < shape.regions.size(); ++r) {
    const Polygon2& p = shape.regions[r].outer;
    if (contains(p, q)) {
      best = r;
      break;
    }
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()], ab = b - a;
      const double t = ab.squaredNorm() > 0.0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const double d = (a + t * ab - q).norm();
      if (d < best_distance) best_distance = d, best = r;
    }
  }
  out.regions.push_back(shape.regions[best]);
  return out;
}

}  // namespace rf::topology
