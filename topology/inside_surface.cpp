// topology/inside_surface.cpp — Side_of_triangle_mesh and AABB distance behind a CGAL-free interface.
#include "topology/inside_surface.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <optional>

namespace rf::topology {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
}  // namespace

struct InsideSurface::Impl {
  Mesh mesh;
  std::optional<Tree> tree;
  std::optional<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
};

InsideSurface::InsideSurface(const importer::TriMesh& m) : impl_(std::make_unique<Impl>()) {
  std::vector<Point> points;
  for (int i = 0; i < m.n_vertices(); ++i) points.emplace_back(m.V(i, 0), m.V(i, 1), m.V(i, 2));
  std::vector<std::array<std::size_t, 3>> triangles;
  for (int f = 0; f < m.n_faces(); ++f)
    triangles.push_back({std::size_t(m.F(f, 0)), std::size_t(m.F(f, 1)), std::size_t(m.F(f, 2))});
  CGAL::Polygon_mesh_processing::orient_polygon_soup(points, triangles);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, impl_->mesh);
  impl_->tree.emplace(faces(impl_->mesh).first, faces(impl_->mesh).second, impl_->mesh);
  impl_->tree->accelerate_distance_queries();
  impl_->side.emplace(*impl_->tree);
}

InsideSurface::~InsideSurface() = default;

bool InsideSurface::contains(const Vec3& p, double tolerance) const {
  const Point q(p.x(), p.y(), p.z());
  if ((*impl_->side)(q) != CGAL::ON_UNBOUNDED_SIDE) return true;
  return tolerance > 0.0 && impl_->tree->squared_distance(q) <= tolerance * tolerance;
}

double InsideSurface::distance(const Vec3& p) const {
  return std::sqrt(impl_->tree->squared_distance(Point(p.x(), p.y(), p.z())));
}

bool InsideSurface::crossed_by(const Vec3& p, const Vec3& q) const {
  return impl_->tree->do_intersect(Kernel::Segment_3(Point(p.x(), p.y(), p.z()), Point(q.x(), q.y(), q.z())));
}

}  // namespace rf::topology
