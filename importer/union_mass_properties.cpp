// importer/union_mass_properties.cpp — mass properties of the union of overlapping closed shells: the sum of
// the shells (polyhedron formula) minus what they count twice, integrated exactly over slabs.
//
// Hand-written: the exact alternative, a mesh boolean (CGAL corefine_and_compute_union), needs shells that do
// not intersect themselves, which robot meshes often do, and minutes of compile time. The integration here is
// exact for polyhedra instead of sampling: inside a slab y_k < y < y_k+1 that holds no vertex, every face cuts
// the plane y = const in a segment whose ends move linearly with y, so the union's cross-section integrals
// (area, first and second moments) are polynomials in y of degree <= 4 and 3-point Gauss-Legendre is exact.
// Along each such line, between the x where a segment starts or ends or two segments cross, the union length
// and its z moments are polynomials in x of degree <= 3, and 2-point Gauss-Legendre is exact.
// The slab levels are the y of every vertex and of every point where an edge of one shell crosses a face of
// another (the vertices of the curves where shells cross), so no slab holds a vertex of the union's surface.
// What is not exact: a point where faces of three different shells meet inside a slab (the cross-section area
// has a jump in its second derivative there: a third-order error in the slab width) and, past `max_slabs`
// levels, merged slabs.
#include "importer/mass_properties.hpp"

#include <algorithm>
#include <numeric>
#include <cmath>

namespace rf::importer {
namespace {

struct Segment {  // a face cut by the plane y = const: z linear in x on [x0, x1]
  double x0, x1, z0, z1;
  int group;
  double z_at(double x) const { return z0 + (z1 - z0) * (x - x0) / (x1 - x0); }
};

struct Moments {  // integrals over the solid, coordinates relative to the box centre
  double V = 0, Sx = 0, Sy = 0, Sz = 0, Sxx = 0, Syy = 0, Szz = 0, Sxy = 0, Sxz = 0, Syz = 0;
};

void add_interval(double z0, double z1, double x, double y, double w, Moments& m) {
  const double L = w * (z1 - z0), m1 = w * 0.5 * (z1 * z1 - z0 * z0), m2 = w * (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
  m.V += L;
  m.Sx += L * x;
  m.Sy += L * y;
  m.Sz += m1;
  m.Sxx += L * x * x;
  m.Syy += L * y * y;
  m.Szz += m2;
  m.Sxy += L * x * y;
  m.Sxz += m1 * x;
  m.Syz += m1 * y;
}

// What the groups' inside intervals along the vertical line (x, y) count more than once: the sum of every
// group's intervals minus their union, integrated in z exactly and added with weight w to `excess`.
// Intervals pair the hits of each group by parity (a shell with its voids).
void add_line_excess(const std::vector<const Segment*>& active, double x, double y, double w,
                     std::vector<std::pair<int, double>>& hits, std::vector<std::pair<double, double>>& intervals,
                     Moments& excess) {
  hits.clear();
  for (const Segment* s : active) hits.push_back({s->group, s->z_at(x)});
  std::sort(hits.begin(), hits.end());
  intervals.clear();
  for (size_t k = 0; k < hits.size();) {
    size_t e = k;
    while (e < hits.size() && hits[e].first == hits[k].first) ++e;
    for (size_t q = k; q + 1 < e; q += 2) {
      intervals.push_back({hits[q].second, hits[q + 1].second});
      add_interval(hits[q].second, hits[q + 1].second, x, y, w, excess);
    }
    k = e;
  }
  std::sort(intervals.begin(), intervals.end());
  for (size_t k = 0; k < intervals.size();) {
    const double z0 = intervals[k].first;
    double z1 = intervals[k].second;
    size_t e = k + 1;
    while (e < intervals.size() && intervals[e].first <= z1) z1 = std::max(z1, intervals[e++].second);
    k = e;
    add_interval(z0, z1, x, y, -w, excess);
  }
}

// Whether, along the vertical line through hits `z` (of groups `group`), some z lies inside two groups at
// once (each group's inside toggles at its hits). `order` is scratch.
bool groups_overlap_at(const std::vector<double>& z, const std::vector<int>& group, std::vector<int>& order,
                       std::vector<std::pair<int, bool>>& inside) {
  order.resize(z.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return z[i] < z[j]; });
  inside.clear();  // (group, inside now)
  int n_inside = 0;
  for (int i : order) {
    auto it = std::find_if(inside.begin(), inside.end(), [&](const auto& e) { return e.first == group[i]; });
    if (it == inside.end()) it = inside.insert(inside.end(), {group[i], false});
    it->second = !it->second;
    n_inside += it->second ? 1 : -1;
    if (n_inside >= 2) return true;
  }
  return false;
}

struct PlaneWorkspace {  // reused from plane to plane: no allocation in the inner loops
  std::vector<double> events, cuts, za, zb, zm;
  std::vector<int> group, order;
  std::vector<std::pair<int, bool>> inside;
  std::vector<const Segment*> active;
  std::vector<std::pair<int, double>> hits;
  std::vector<std::pair<double, double>> intervals;
};

// Exact integral over x of the overcount (add_line_excess) in the plane y, weighted by wy. Only where
// segments of two groups are over each other can anything be counted twice.
void add_plane(std::vector<Segment>& segs, double y, double wy, PlaneWorkspace& ws, Moments& m) {
  std::vector<double>& events = ws.events;
  events.clear();
  for (const Segment& s : segs) {
    events.push_back(s.x0);
    events.push_back(s.x1);
  }
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());
  std::sort(segs.begin(), segs.end(), [](const Segment& a, const Segment& b) { return a.x0 < b.x0; });
  std::vector<const Segment*>& active = ws.active;
  active.clear();
  std::vector<double>& cuts = ws.cuts;
  size_t next = 0;
  const double g = 0.5 / std::sqrt(3.0);  // 2-point Gauss-Legendre nodes at mid -+ g (b - a)
  for (size_t k = 0; k + 1 < events.size(); ++k) {
    const double a = events[k], b = events[k + 1];
    active.erase(std::remove_if(active.begin(), active.end(), [&](const Segment* s) { return s->x1 <= a; }),
                 active.end());
    while (next < segs.size() && segs[next].x0 <= a) {
      if (segs[next].x1 > a) active.push_back(&segs[next]);
      ++next;
    }
    if (active.size() < 2) continue;
    const size_t n = active.size();
    ws.za.resize(n);
    ws.zb.resize(n);
    ws.zm.resize(n);
    ws.group.resize(n);
    for (size_t i = 0; i < n; ++i) {
      ws.za[i] = active[i]->z_at(a);
      ws.zb[i] = active[i]->z_at(b);
      ws.zm[i] = 0.5 * (ws.za[i] + ws.zb[i]);
      ws.group[i] = active[i]->group;
    }
    cuts.assign({a, b});
    bool groups_cross = false;
    for (size_t i = 0; i < n; ++i)  // where two segments cross, the union changes shape
      for (size_t j = i + 1; j < n; ++j) {
        const double da = ws.za[i] - ws.za[j], db = ws.zb[i] - ws.zb[j];
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
          cuts.push_back(a + (b - a) * da / (da - db));
          groups_cross |= ws.group[i] != ws.group[j];
        }
      }
    // Without a crossing of two groups' surfaces the z order of the hits of different groups is the same
    // all along (a, b): if no two groups overlap in the middle, they overlap nowhere here. This skips
    // nearly all the work on parts whose shells only touch in a small region.
    if (!groups_cross && !groups_overlap_at(ws.zm, ws.group, ws.order, ws.inside)) continue;
    std::sort(cuts.begin(), cuts.end());
    for (size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double p = cuts[c], q = cuts[c + 1], mid = 0.5 * (p + q), h = q - p;
      if (!(h > 0)) continue;
      add_line_excess(active, mid - g * h, y, 0.5 * h * wy, ws.hits, ws.intervals, m);
      add_line_excess(active, mid + g * h, y, 0.5 * h * wy, ws.hits, ws.intervals, m);
    }
  }
}

// Where the segment p-q meets the triangle (a, b, c), edges included; false when it does not.
bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, Vec3* x) {
  const Vec3 n = (b - a).cross(c - a);
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0) || dp == dq) return false;
  *x = p + dp / (dp - dq) * (q - p);
  // Slightly generous: an edge through another edge (symmetric parts have many) must not be lost to rounding,
  // and a level too many only splits a slab.
  const double tol = -1e-9 * n.squaredNorm();
  return n.dot((b - a).cross(*x - a)) >= tol && n.dot((c - b).cross(*x - b)) >= tol &&
         n.dot((a - c).cross(*x - c)) >= tol;
}

// Appends the y of every point where an edge of a face crosses a face of another group (faces swept by
// their lowest y; only pairs whose boxes overlap are tested).
void add_crossing_levels(const Eigen::MatrixXd& P, const Eigen::MatrixXi& F, const std::vector<int>& group_of_face,
                         const std::vector<int>& order, const Eigen::MatrixXd& box_lo, const Eigen::MatrixXd& box_hi,
                         std::vector<double>& levels) {
  std::vector<int> active;
  for (int f : order) {
    active.erase(std::remove_if(active.begin(), active.end(), [&](int g) { return box_hi(g, 1) < box_lo(f, 1); }),
                 active.end());
    for (int g : active) {
      if (group_of_face[g] == group_of_face[f]) continue;
      if (box_hi(g, 0) < box_lo(f, 0) || box_hi(f, 0) < box_lo(g, 0) || box_hi(g, 2) < box_lo(f, 2) ||
          box_hi(f, 2) < box_lo(g, 2))
        continue;
      for (const auto& [e, t] : {std::pair{f, g}, std::pair{g, f}})
        for (int k = 0; k < 3; ++k) {
          Vec3 x;
          if (segment_meets_triangle(P.row(F(e, k)), P.row(F(e, (k + 1) % 3)), P.row(F(t, 0)), P.row(F(t, 1)),
                                     P.row(F(t, 2)), &x))
            levels.push_back(x.y());
        }
    }
    active.push_back(f);
  }
}

}  // namespace

MassProperties compute_union_mass_properties(const TriMesh& mesh, const std::vector<int>& shell_of_face,
                                             const std::vector<int>& group_of_shell, double density,
                                             int max_slabs, bool* exact) {
  MassProperties mp;
  mp.method = "closed polyhedron (union of overlapping shells)";
  if (exact) *exact = true;
  const int nf = mesh.n_faces();
  if (nf == 0) return mp;
  const Vec3 c = 0.5 * (mesh.V.colwise().minCoeff() + mesh.V.colwise().maxCoeff()).transpose();
  const Eigen::MatrixXd P = mesh.V.rowwise() - c.transpose();  // centred: far-away parts keep their precision
  for (int f = 0; f < nf; ++f) {
    const Vec3 a = P.row(mesh.F(f, 0)), b = P.row(mesh.F(f, 1)), d = P.row(mesh.F(f, 2));
    mp.area += 0.5 * (b - a).cross(d - a).norm();
  }
  // Faces sorted by their lowest y, swept upwards.
  std::vector<int> order(nf), group_of_face(nf);
  std::vector<double> ylo(nf), yhi(nf);
  Eigen::MatrixXd box_lo(nf, 3), box_hi(nf, 3);
  for (int f = 0; f < nf; ++f) {
    order[f] = f;
    group_of_face[f] = group_of_shell[shell_of_face[f]];
    box_lo.row(f) = P.row(mesh.F(f, 0)).cwiseMin(P.row(mesh.F(f, 1))).cwiseMin(P.row(mesh.F(f, 2)));
    box_hi.row(f) = P.row(mesh.F(f, 0)).cwiseMax(P.row(mesh.F(f, 1))).cwiseMax(P.row(mesh.F(f, 2)));
    ylo[f] = box_lo(f, 1);
    yhi[f] = box_hi(f, 1);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ylo[a] < ylo[b]; });
  // Slab boundaries: the y of every vertex a face uses and of every crossing of two groups' surfaces
  // (fewer, merged, past max_slabs).
  std::vector<double> levels;
  levels.reserve(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) levels.push_back(P(mesh.F(f, k), 1));
  const size_t cap = static_cast<size_t>(std::max(2, max_slabs)) + 1;
  if (levels.size() <= 3 * cap) add_crossing_levels(P, mesh.F, group_of_face, order, box_lo, box_hi, levels);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  if (levels.size() > cap) {
    std::vector<double> merged;
    for (size_t k = 0; k < cap; ++k) merged.push_back(levels[k * (levels.size() - 1) / (cap - 1)]);
    levels = std::move(merged);
    if (exact) *exact = false;
  }
  // Only where the y ranges of two groups overlap can the union differ from the sum of the groups.
  std::vector<std::pair<double, int>> group_range_ends;
  {
    std::vector<double> g_lo, g_hi;
    for (int f = 0; f < nf; ++f) {
      const int gr = group_of_face[f];
      if (gr >= static_cast<int>(g_lo.size())) {
        g_lo.resize(gr + 1, INFINITY);
        g_hi.resize(gr + 1, -INFINITY);
      }
      g_lo[gr] = std::min(g_lo[gr], ylo[f]);
      g_hi[gr] = std::max(g_hi[gr], yhi[f]);
    }
    for (size_t gr = 0; gr < g_lo.size(); ++gr)
      if (g_lo[gr] < g_hi[gr]) {
        group_range_ends.push_back({g_lo[gr], +1});
        group_range_ends.push_back({g_hi[gr], -1});
      }
    std::sort(group_range_ends.begin(), group_range_ends.end());
  }
  int groups_here = 0;
  size_t next_end = 0;
  const double gl_node[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gl_weight[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  Moments m;  // the overcount of the sum of the groups
  std::vector<int> active;
  std::vector<Segment> segs;
  PlaneWorkspace ws;
  size_t next = 0;
  for (size_t k = 0; k + 1 < levels.size(); ++k) {
    const double y0 = levels[k], y1 = levels[k + 1], half = 0.5 * (y1 - y0);
    active.erase(std::remove_if(active.begin(), active.end(), [&](int f) { return yhi[f] <= y0; }), active.end());
    while (next < order.size() && ylo[order[next]] < y1) {
      if (yhi[order[next]] > y0) active.push_back(order[next]);
      ++next;
    }
    const double y_mid = 0.5 * (y0 + y1);
    while (next_end < group_range_ends.size() && group_range_ends[next_end].first <= y_mid)
      groups_here += group_range_ends[next_end++].second;
    if (groups_here < 2) continue;
    for (int q = 0; q < 3; ++q) {
      const double y = y0 + half * (1.0 + gl_node[q]);
      segs.clear();
      for (int f : active) {
        if (!(ylo[f] < y && y < yhi[f])) continue;  // merged slabs: faces may start or end inside
        double xs[2], zs[2];
        int n = 0;
        for (int e = 0; e < 3 && n < 2; ++e) {
          const Vec3 a = P.row(mesh.F(f, e)), b = P.row(mesh.F(f, (e + 1) % 3));
          if ((a.y() < y) == (b.y() < y)) continue;
          const double t = (y - a.y()) / (b.y() - a.y());
          xs[n] = a.x() + t * (b.x() - a.x());
          zs[n] = a.z() + t * (b.z() - a.z());
          ++n;
        }
        if (n < 2 || xs[0] == xs[1]) continue;  // a face seen edge-on adds no length
        const int group = group_of_face[f];
        segs.push_back(xs[0] < xs[1] ? Segment{xs[0], xs[1], zs[0], zs[1], group}
                                     : Segment{xs[1], xs[0], zs[1], zs[0], group});
      }
      add_plane(segs, y, half * gl_weight[q], ws, m);
    }
  }
  // The union: the sum of the groups (exact, by the polyhedron formula over all faces) minus the overcount.
  const MassProperties sum = compute_polyhedron_mass_properties(mesh, 1.0);
  const Vec3 d = sum.com_W - c;
  const Mat3 C_sum = 0.5 * sum.I_com_W.trace() * Mat3::Identity() - sum.I_com_W;  // I = tr(C) 1 - C
  const double V = sum.volume - m.V;
  Vec3 S1 = sum.volume * d - Vec3(m.Sx, m.Sy, m.Sz);
  Mat3 S_excess;
  S_excess << m.Sxx, m.Sxy, m.Sxz, m.Sxy, m.Syy, m.Syz, m.Sxz, m.Syz, m.Szz;
  const Mat3 S2 = C_sum + sum.volume * d * d.transpose() - S_excess;
  mp.volume = V;
  mp.mass = density * V;
  if (!(V > 0)) {
    mp.com_W = c;
    return mp;
  }
  const Vec3 g = S1 / V;
  const Mat3 C = density * (S2 - V * g * g.transpose());
  mp.I_com_W = C.trace() * Mat3::Identity() - C;
  mp.com_W = g + c;
  return mp;
}

}  // namespace rf::importer
