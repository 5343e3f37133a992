// tagging/contact_frame.hpp — a joint frame found from the geometry of the two parts it joins (tagging stage):
// where their surfaces touch or come closest, and, for a hinge, the axis of the cylindrical surface there.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/types.hpp"

namespace rf::tagging {

struct ContactFrame {
  Vec3 position = Vec3::Zero();  // centroid of the contact region [m, world]
  double gap = 0.0;              // smallest vertex-to-vertex distance between the two surfaces [m]
  int n_region_vertices = 0;     // surface samples of both parts in the region
  std::optional<Vec3> axis;      // unit axis of the region's surface when it is cylindrical (normals span a plane)
  double axis_quality = 0.0;     // 1 - lambda_min / lambda_mid of the normals' scatter: near 1 for a cylinder
};

using Triangles = std::vector<std::array<int, 3>>;

/// The closest region between two triangle surfaces (world vertices): the surfaces are sampled (points at most
/// half a band apart, on the triangles near the other part only), and the region is every sample of either part
/// within `gap + band` of the other's, `band` being `band_fraction` of the smaller part's bounding-box diagonal.
/// Samples rather than vertices, because two faces can touch without sharing a vertex (a link's end face on a
/// wider base block). The position is the region's area-weighted centroid; the axis is the direction most
/// nearly perpendicular to the region's face normals: the smallest eigenvector of sum a n n^T, given when that
/// eigenvalue is below 10 % of the middle one. Nearest samples are found through a uniform hash grid, so the
/// cost is linear in the number of samples.
ContactFrame find_contact_frame(const std::vector<Vec3>& V_a, const Triangles& F_a, const std::vector<Vec3>& V_b,
                                const Triangles& F_b, double band_fraction = 0.02);

}  // namespace rf::tagging
