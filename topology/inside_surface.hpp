// topology/inside_surface.hpp — point-in-solid queries against a closed triangle surface (CGAL
// Side_of_triangle_mesh on an AABB tree), e.g. to check that a centerline stays inside its part.
#pragma once
#include <memory>

#include "common/types.hpp"
#include "importer/assembly.hpp"

namespace rf::topology {

class InsideSurface {
 public:
  /// @pre `mesh` is closed (the answer is meaningless for an open surface).
  explicit InsideSurface(const importer::TriMesh& mesh);
  ~InsideSurface();
  InsideSurface(const InsideSurface&) = delete;
  InsideSurface& operator=(const InsideSurface&) = delete;

  /// True when `p` is inside the surface or within `tolerance` of it.
  bool contains(const Vec3& p, double tolerance = 0.0) const;
  /// Distance from `p` to the nearest point of the surface.
  double distance(const Vec3& p) const;
  /// True when the segment from `p` to `q` meets the surface.
  bool crossed_by(const Vec3& p, const Vec3& q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rf::topology
