// topology/slice_section.hpp — plane cuts of a closed part surface (CGAL Polygon_mesh_slicer), assembled into
// polygons with holes in the plane's 2D frame.
#pragma once
#include <memory>
#include <string>

#include "common/diagnostics.hpp"
#include "common/types.hpp"
#include "importer/assembly.hpp"
#include "topology/section_geometry.hpp"

namespace rf::topology {

/// A cutting plane with its 2D frame: 2D coordinates of a point p are ((p - origin).y_axis, (p - origin).z_axis)
/// with z_axis = normal x y_axis, so (normal, y_axis, z_axis) is a right-handed section frame (x along the beam).
struct SectionPlane {
  Vec3 origin = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();   // unit
  Vec3 y_axis = Vec3::UnitY();   // unit, normal to `normal`
  Vec3 z_axis() const { return normal.cross(y_axis); }
  Vec3 to_world(const Vec2& q) const { return origin + q.x() * y_axis + q.y() * z_axis(); }
};

/// What one cut produced.
struct SectionCut {
  SectionShape shape;        // closed loops sorted into regions and holes
  int n_open_polylines = 0;  // pieces that do not close (a hole in the surface, or a non-manifold edge)
};

/// Slices one triangle surface many times; builds the surface and its edge tree once.
class MeshSlicer {
 public:
  /// @param mesh world coordinates; must stay alive while the slicer is used.
  explicit MeshSlicer(const importer::TriMesh& mesh);
  ~MeshSlicer();
  MeshSlicer(const MeshSlicer&) = delete;
  MeshSlicer& operator=(const MeshSlicer&) = delete;

  SectionCut cut(const SectionPlane& plane) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Cuts and reports problems to `sink` naming the part and the station: a plane that misses the part is
/// an error (returns false), open polylines are an error too (the section does not close; the closed loops
/// found are still returned in `cut`). `where` is e.g. "part 'finger', station 3 (s = 0.012 m)".
bool slice_section(const MeshSlicer& slicer, const SectionPlane& plane, const std::string& where, SectionCut& cut,
                   DiagnosticSink& sink);

}  // namespace rf::topology
