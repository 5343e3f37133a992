// topology/fill_holes.cpp — CGAL hole filling (Polygon_mesh_processing) behind a CGAL-free interface.
#include "topology/fill_holes.hpp"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <exception>
#include <map>

namespace rf::topology {

namespace {
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
}  // namespace

std::optional<importer::TriMesh> fill_holes(const importer::TriMesh& in, double max_hole_perimeter,
                                            DiagnosticSink& sink, const std::string& part) {
  auto fail = [&](const std::string& m) {
    sink.error(SourceLoc{part}, "part '" + part + "': " + m);
    return std::nullopt;
  };
  try {
    std::vector<Point> points;
    for (int i = 0; i < in.n_vertices(); ++i) points.emplace_back(in.V(i, 0), in.V(i, 1), in.V(i, 2));
    std::vector<std::array<std::size_t, 3>> triangles;
    for (int f = 0; f < in.n_faces(); ++f) {
      const int a = in.F(f, 0), b = in.F(f, 1), c = in.F(f, 2);
      if (std::min({a, b, c}) < 0 || std::max({a, b, c}) >= in.n_vertices()) return fail("a triangle refers to a vertex that does not exist");
      if (a != b && b != c && a != c) triangles.push_back({std::size_t(a), std::size_t(b), std::size_t(c)});
    }
    PMP::orient_polygon_soup(points, triangles);
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
    CGAL::Bbox_3 box;
    for (const Point& p : points) box += p.bbox();
    const double diag = std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());
    std::vector<Mesh::Halfedge_index> holes;
    PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
    for (auto h : holes) {
      double perimeter = 0.0;
      for (auto e : CGAL::halfedges_around_face(h, mesh))
        perimeter += std::sqrt(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh))));
      if (perimeter > max_hole_perimeter * diag)
        return fail("the surface is open and cannot be closed: a hole is " + std::to_string(perimeter) +
                    " around, more than " + std::to_string(max_hole_perimeter) + " x the part's size");
      std::vector<Mesh::Face_index> patch;
      std::vector<Mesh::Vertex_index> added;
      PMP::triangulate_and_refine_hole(mesh, h, std::back_inserter(patch), std::back_inserter(added));
      if (patch.empty()) return fail("the surface is open and a hole could not be filled");
    }
    mesh.collect_garbage();
    importer::TriMesh out;
    out.V.resize(static_cast<long>(mesh.number_of_vertices()), 3);
    std::map<Mesh::Vertex_index, int> index;
    int k = 0;
    for (auto v : mesh.vertices()) {
      const Point& p = mesh.point(v);
      out.V.row(k) << p.x(), p.y(), p.z();
      index[v] = k++;
    }
    out.F.resize(static_cast<long>(mesh.number_of_faces()), 3);
    k = 0;
    for (auto f : mesh.faces()) {
      int c = 0;
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) out.F(k, c++) = index[v];
      ++k;
    }
    // Outward, whatever orientation the soup was given: a positive enclosed volume.
    double volume6 = 0.0;
    for (int f = 0; f < out.F.rows(); ++f)
      volume6 += Vec3(out.V.row(out.F(f, 0))).dot(Vec3(out.V.row(out.F(f, 1))).cross(Vec3(out.V.row(out.F(f, 2)))));
    if (volume6 < 0.0) out.F.col(1).swap(out.F.col(2));
    return out;
  } catch (const std::exception& e) {  // CGAL preconditions must not escape as a crash
    return fail(std::string("the surface's holes could not be filled: ") + e.what());
  }
}

}  // namespace rf::topology
