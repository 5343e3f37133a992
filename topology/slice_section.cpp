// topology/slice_section.cpp — CGAL Polygon_mesh_slicer on a Surface_mesh copy of the part (the only CGAL
// slicing translation unit).
#include "topology/slice_section.hpp"

// Boost.Graph inside the slicer trips GCC's -Wmaybe-uninitialized on an edge descriptor it fills later.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Surface_mesh.h>
#pragma GCC diagnostic pop

#include <Eigen/Geometry>
#include <vector>

namespace rf::topology {

namespace {
using SliceKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SlicePoint = SliceKernel::Point_3;
using SliceMesh = CGAL::Surface_mesh<SlicePoint>;
using Slicer = CGAL::Polygon_mesh_slicer<SliceMesh, SliceKernel>;
}  // namespace

struct MeshSlicer::Impl {
  SliceMesh mesh;
  std::unique_ptr<Slicer> slicer;
  Eigen::MatrixXd V;  // vertices, to keep planes off them
  double size = 0.0;  // bounding-box diagonal
};

MeshSlicer::MeshSlicer(const importer::TriMesh& m) : impl_(std::make_unique<Impl>()) {
  std::vector<SliceMesh::Vertex_index> v(m.n_vertices());
  for (int i = 0; i < m.n_vertices(); ++i) v[i] = impl_->mesh.add_vertex(SlicePoint(m.V(i, 0), m.V(i, 1), m.V(i, 2)));
  for (int f = 0; f < m.n_faces(); ++f) impl_->mesh.add_face(v[m.F(f, 0)], v[m.F(f, 1)], v[m.F(f, 2)]);
  impl_->slicer = std::make_unique<Slicer>(impl_->mesh);
  impl_->V = m.V;
  if (m.n_vertices() > 0) impl_->size = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
}

MeshSlicer::~MeshSlicer() = default;

SectionCut MeshSlicer::cut(const SectionPlane& plane_in) const {
  // A plane within rounding of a mesh vertex (not exactly through it) makes the slicer's inexact
  // intersection points zigzag, and the loop crosses itself; such planes are moved by a millionth of the
  // part's size, far below any section property's accuracy.
  SectionPlane plane = plane_in;
  const Vec3& n = plane.normal;
  const double near = 1e-8 * impl_->size, shift = 1e-6 * impl_->size;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const Eigen::ArrayXd d = ((impl_->V * n).array() - n.dot(plane.origin)).abs();
    if (!((d > 0.0) && (d <= near)).any()) break;  // exactly through a vertex is handled exactly
    plane.origin += shift * n;
  }
  const SliceKernel::Plane_3 p(n.x(), n.y(), n.z(), -n.dot(plane.origin));
  std::vector<std::vector<SlicePoint>> polylines;
  (*impl_->slicer)(p, std::back_inserter(polylines));
  const Vec3 ey = plane.y_axis, ez = plane.z_axis();
  SectionCut out;
  std::vector<Polygon2> loops;
  for (const auto& line : polylines) {
    if (line.size() < 2) continue;
    const bool closed = line.front() == line.back();
    if (!closed) {
      ++out.n_open_polylines;
      continue;
    }
    Polygon2 raw;
    Eigen::AlignedBox2d box;
    for (size_t k = 0; k + 1 < line.size(); ++k) {
      const Vec3 d = Vec3(line[k].x(), line[k].y(), line[k].z()) - plane.origin;
      raw.emplace_back(d.dot(ey), d.dot(ez));
      box.extend(raw.back());
    }
    // A plane through a mesh vertex gives the same point twice (up to rounding); near-coincident vertices
    // would make the section mesher refine without end, so they are merged.
    const double tol = 1e-9 * box.diagonal().norm();
    Polygon2 loop;
    for (const Vec2& q : raw)
      if (loop.empty() || (q - loop.back()).norm() > tol) loop.push_back(q);
    while (loop.size() > 1 && (loop.front() - loop.back()).norm() <= tol) loop.pop_back();
    loops.push_back(std::move(loop));
  }
  out.shape = classify_loops(std::move(loops));
  return out;
}

bool slice_section(const MeshSlicer& slicer, const SectionPlane& plane, const std::string& where, SectionCut& cut,
                   DiagnosticSink& sink) {
  cut = slicer.cut(plane);
  if (cut.n_open_polylines > 0)
    sink.error({}, where + ": the section does not close (" + std::to_string(cut.n_open_polylines) +
                       " open piece(s) of cut); the surface has a hole or a non-manifold edge there");
  if (cut.shape.empty() && cut.n_open_polylines == 0) {
    sink.error({}, where + ": the cutting plane misses the part");
    return false;
  }
  return cut.n_open_polylines == 0;
}

}  // namespace rf::topology
