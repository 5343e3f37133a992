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
  double nearest(const Vec3& q, int max_rings) const {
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
            for (int p : it->second) best = std::min(best, (P_[p] - q).norm());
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

double diagonal(const std::vector<Vec3>& V) {
  Eigen::AlignedBox3d box;
  for (const auto& v : V) box.extend(v);
  return V.empty() ? 0.0 : box.diagonal().norm();
}

}  // namespace

ContactFrame find_contact_frame(const std::vector<Vec3>& V_a, const Triangles& F_a, const std::vector<Vec3>& V_b,
                                const Triangles& F_b, double band_fraction) {
  ContactFrame out;
  if (V_a.empty() || V_b.empty()) return out;
  const double size = std::min(diagonal(V_a), diagonal(V_b));
  const double band = band_fraction * size;
  // An upper bound of the gap from a few hundred vertices of each part (brute force on the samples), so that
  // every vertex then searches only the few grid rings that can hold a neighbour within gap + band.
  const size_t stride_a = std::max<size_t>(1, V_a.size() / 400), stride_b = std::max<size_t>(1, V_b.size() / 400);
  double gap_bound = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < V_a.size(); i += stride_a)
    for (size_t j = 0; j < V_b.size(); j += stride_b) gap_bound = std::min(gap_bound, (V_a[i] - V_b[j]).norm());
  const double reach = gap_bound + band;
  const double cell = std::max({band, reach / 4.0, 1e-9});
  const int max_rings = static_cast<int>(std::ceil(reach / cell)) + 1;
  const PointGrid grid_a(V_a, cell), grid_b(V_b, cell);
  std::vector<double> d_a(V_a.size()), d_b(V_b.size());
  double gap = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < V_a.size(); ++i) gap = std::min(gap, d_a[i] = grid_b.nearest(V_a[i], max_rings));
  for (size_t i = 0; i < V_b.size(); ++i) gap = std::min(gap, d_b[i] = grid_a.nearest(V_b[i], max_rings));
  if (!std::isfinite(gap)) return out;
  out.gap = gap;
  const double limit = gap + band;
  Vec3 sum = Vec3::Zero();
  Mat3 scatter = Mat3::Zero();
  auto take = [&](const std::vector<Vec3>& V, const Triangles& F, const std::vector<double>& d) {
    for (size_t i = 0; i < V.size(); ++i)
      if (d[i] <= limit) {
        sum += V[i];
        ++out.n_region_vertices;
      }
    for (const auto& f : F) {
      if (d[f[0]] > limit || d[f[1]] > limit || d[f[2]] > limit) continue;
      const Vec3 n2 = (V[f[1]] - V[f[0]]).cross(V[f[2]] - V[f[0]]);  // twice the area times the normal
      const double a2 = n2.norm();
      if (a2 > 0) scatter += n2 * n2.transpose() / a2;                // area-weighted n n^T (times 2)
    }
  };
  take(V_a, F_a, d_a);
  take(V_b, F_b, d_b);
  out.position = sum / out.n_region_vertices;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter);
  const Vec3 lambda = eig.eigenvalues();  // ascending
  if (lambda(1) > 0) {
    out.axis_quality = 1.0 - lambda(0) / lambda(1);
    if (lambda(0) < 0.1 * lambda(1)) out.axis = eig.eigenvectors().col(0).normalized();
  }
  return out;
}

}  // namespace rf::tagging
