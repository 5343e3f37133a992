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
  int n_region_vertices = 0;     // vertices of both parts in the region
  std::optional<Vec3> axis;      // unit axis of the region's surface when it is cylindrical (normals span a plane)
  double axis_quality = 0.0;     // 1 - lambda_min / lambda_mid of the normals' scatter: near 1 for a cylinder
};

using Triangles = std::vector<std::array<int, 3>>;

/// The closest region between two triangle surfaces (world vertices): every vertex of either part within
/// `gap + band` of the other part, with `band` = `band_fraction` of the smaller part's bounding-box diagonal.
/// The axis is the direction most nearly perpendicular to the normals of the region's faces (those with all
/// three vertices in it), area-weighted: the smallest eigenvector of sum a n n^T, given when that eigenvalue is
/// below 10 % of the middle one. Face normals rather than vertex normals, so that the rim of a bore (vertices
/// shared with the end faces) does not tilt the estimate. Nearest vertices are found through a uniform hash
/// grid, so the cost is linear in the vertex counts.
ContactFrame find_contact_frame(const std::vector<Vec3>& V_a, const Triangles& F_a, const std::vector<Vec3>& V_b,
                                const Triangles& F_b, double band_fraction = 0.02);

}  // namespace rf::tagging
