// tagging/contact_frame.cpp — closest region of two surfaces through a hash grid, and its cylinder axis.
#include "tagging/contact_frame.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace rf::tagging {
namespace {

// A uniform grid over one point set; cells keyed by their integer coordinates.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec3>& P, double cell) : P_(P), cell_(cell) {
    for (size_t i = 0; i < P.size(); ++i) cells_[key(P[i])].push_back(static_cast<int>(i));
  }
  /// Distance from q to the nearest point, searching rings of cells outwards until the ring's inner distance
  /// exceeds the best found (or `max_rings`, then infinity).
  double nearest(const Vec3& q, int max_rings, int* index = nullptr) const {
    const Eigen::Vector3i c = cell_of(q);
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= max_rings; ++r) {
      if (best < (r - 1) * cell_) break;
      for (int i = -r; i <= r; ++i)
        for (int j = -r; j <= r; ++j)
          for (int k = -r; k <= r; ++k) {
            if (std::max({std::abs(i), std::abs(j), std::abs(k)}) != r) continue;  // the ring's shell only
            const auto it = cells_.find(pack(c + Eigen::Vector3i(i, j, k)));
            if (it == cells_.end()) continue;
            for (int p : it->second) {
              const double d = (P_[p] - q).norm();
              if (d < best) {
                best = d;
                if (index) *index = p;
              }
            }
          }
    }
    return best;
  }

 private:
  Eigen::Vector3i cell_of(const Vec3& q) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(q.x() / cell_)), static_cast<int>(std::floor(q.y() / cell_)),
                           static_cast<int>(std::floor(q.z() / cell_)));
  }
  static long long pack(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x() & 0x1fffff) << 42) | (static_cast<long long>(c.y() & 0x1fffff) << 21) |
           static_cast<long long>(c.z() & 0x1fffff);
  }
  long long key(const Vec3& q) const { return pack(cell_of(q)); }
  const std::vector<Vec3>& P_;
  double cell_;
  std::unordered_map<long long, std::vector<int>> cells_;
};


}  // namespace

namespace {

// Points spread over the triangles of a surface that come within `reach` of a box, at most `spacing` apart,
// each with its triangle's unit normal and the area it stands for.
struct SurfaceSamples {
  std::vector<Vec3> p, n;
  std::vector<double> area;
};

SurfaceSamples sample_near(const std::vector<Vec3>& V, const Triangles& F, const Eigen::AlignedBox3d& box,
                           double reach, double spacing) {
  SurfaceSamples out;
  Eigen::AlignedBox3d grown(box.min() - Vec3::Constant(reach), box.max() + Vec3::Constant(reach));
  for (const auto& f : F) {
    const Vec3 &a = V[f[0]], &b = V[f[1]], &c = V[f[2]];
    Eigen::AlignedBox3d tb(a);
    tb.extend(b);
    tb.extend(c);
    if (!grown.intersects(tb)) continue;
    const Vec3 n2 = (b - a).cross(c - a);
    const double area = 0.5 * n2.norm();
    if (area <= 0.0) continue;
    const double edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = std::max(1, static_cast<int>(std::ceil(edge / spacing)));
    const int count = (k + 1) * (k + 2) / 2;
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        out.p.push_back(a + (b - a) * (double(i) / k) + (c - a) * (double(j) / k));
        out.n.push_back(n2 / (2.0 * area));
        out.area.push_back(area / count);
      }
  }
  return out;
}

Eigen::AlignedBox3d bounds(const std::vector<Vec3>& V) {
  Eigen::AlignedBox3d box;
  for (const auto& v : V) box.extend(v);
  return box;
}

}  // namespace

ContactFrame find_contact_frame(const std::vector<Vec3>& V_a, const Triangles& F_a, const std::vector<Vec3>& V_b,
                                const Triangles& F_b, double band_fraction) {
  ContactFrame out;
  if (V_a.empty() || V_b.empty() || F_a.empty() || F_b.empty()) return out;
  const Eigen::AlignedBox3d box_a = bounds(V_a), box_b = bounds(V_b);
  const double size = std::min(box_a.diagonal().norm(), box_b.diagonal().norm());
  const double band = band_fraction * size;
  // The gap between the boxes bounds the surfaces' gap from below; a few hundred vertex pairs bound it from
  // above. Only the triangles within that reach of the other part are sampled, a band apart or closer.
  const size_t stride_a = std::max<size_t>(1, V_a.size() / 400), stride_b = std::max<size_t>(1, V_b.size() / 400);
  double gap_bound = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < V_a.size(); i += stride_a)
    for (size_t j = 0; j < V_b.size(); j += stride_b) gap_bound = std::min(gap_bound, (V_a[i] - V_b[j]).norm());
  const double reach = gap_bound + band;
  const double spacing = std::max(band, 1e-9);
  const SurfaceSamples A = sample_near(V_a, F_a, box_b, reach, spacing);
  const SurfaceSamples B = sample_near(V_b, F_b, box_a, reach, spacing);
  if (A.p.empty() || B.p.empty()) return out;
  const double cell = std::max({band, reach / 4.0, 1e-9});
  const int max_rings = static_cast<int>(std::ceil(reach / cell)) + 1;
  const PointGrid grid_a(A.p, cell), grid_b(B.p, cell);
  // Nearest sample of the other part; samples farther than the reach from its box cannot be in the region.
  auto nearest_all = [&](const SurfaceSamples& S, const PointGrid& other, const Eigen::AlignedBox3d& other_box,
                         std::vector<double>& d, std::vector<int>& partner) {
    d.assign(S.p.size(), std::numeric_limits<double>::infinity());
    partner.assign(S.p.size(), -1);
    for (size_t i = 0; i < S.p.size(); ++i)
      if (other_box.exteriorDistance(S.p[i]) <= reach) d[i] = other.nearest(S.p[i], max_rings, &partner[i]);
  };
  std::vector<double> d_a, d_b;
  std::vector<int> p_a, p_b;
  nearest_all(A, grid_b, box_b, d_a, p_a);
  nearest_all(B, grid_a, box_a, d_b, p_b);
  double gap = std::numeric_limits<double>::infinity();
  for (double d : d_a) gap = std::min(gap, d);
  for (double d : d_b) gap = std::min(gap, d);
  if (!std::isfinite(gap)) return out;
  out.gap = gap;
  // The region: samples within a band of the closest approach (plus the spacing, which limits how well the gap
  // is seen) whose nearest sample on the other part faces them (normals more than 120 degrees apart). Facing
  // keeps the faces that meet and drops their neighbours: a link's sides next to the base it stands on, the
  // end faces of a bushing around its shaft.
  const double limit = gap + band + spacing;
  Vec3 sum = Vec3::Zero();
  double weight = 0.0;
  Mat3 scatter = Mat3::Zero();
  for (const bool facing_only : {true, false}) {
    auto take = [&](const SurfaceSamples& S, const SurfaceSamples& other, const std::vector<double>& d,
                    const std::vector<int>& partner) {
      for (size_t i = 0; i < S.p.size(); ++i) {
        if (d[i] > limit) continue;
        if (facing_only && S.n[i].dot(other.n[partner[i]]) > -0.5) continue;
        sum += S.area[i] * S.p[i];
        weight += S.area[i];
        scatter += S.area[i] * S.n[i] * S.n[i].transpose();
        ++out.n_region_vertices;
      }
    };
    take(A, B, d_a, p_a);
    take(B, A, d_b, p_b);
    if (weight > 0.0) break;  // else no facing pair (parts meeting at an edge): every close sample
  }
  out.position = sum / weight;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter);
  const Vec3 lambda = eig.eigenvalues();  // ascending
  if (lambda(1) > 0) {
    out.axis_quality = 1.0 - lambda(0) / lambda(1);
    if (lambda(0) < 0.1 * lambda(1)) out.axis = eig.eigenvectors().col(0).normalized();
  }
  return out;
}

}  // namespace rf::tagging
