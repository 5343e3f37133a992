// topology/skeleton_centerline.cpp — CGAL mean curvature flow skeleton to a part's centerline. The only
// translation unit that includes CGAL's skeletonization (about a minute and 1.4 GB to compile at -O2).
#include "topology/skeleton_centerline.hpp"

// Before any CGAL header: CGAL's node containers in this unit allocate from the address-ordered arena (see
// there why), which makes the skeleton a function of the part alone.
#include "common/format_number.hpp"
#include "topology/address_ordered_arena.hpp"
#define CGAL_ALLOCATOR(T) rf::topology::AddressOrderedAllocator<T>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <exception>
#include <sstream>

#include "topology/centerline_polyline.hpp"
#include "topology/skeleton_graph.hpp"

namespace rf::topology {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }
Point to_point(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

class Extraction {
 public:
  Extraction(const SkeletonOptions& o, DiagnosticSink& sink, const std::string& part)
      : opt_(o), sink_(sink), part_(part) {}

  void error(const std::string& m) { sink_.error(SourceLoc{part_}, "part '" + part_ + "': " + m); }
  void warning(const std::string& m) { sink_.warning(SourceLoc{part_}, "part '" + part_ + "': " + m); }

  /// The triangles as a CGAL surface, consistently oriented (non-manifold vertices are split by
  /// orient_polygon_soup rather than rejected).
  bool build_mesh(const importer::TriMesh& in, Mesh& mesh) {
    if (in.V.cols() != 3 || in.F.cols() != 3 || in.n_faces() < 4) {
      error("the surface has " + std::to_string(in.n_faces()) + " triangles; a closed surface needs at least 4");
      return false;
    }
    if (!in.V.allFinite()) {
      error("the surface has vertex coordinates that are not finite numbers");
      return false;
    }
    // Only vertices some triangle uses: an isolated vertex would be a skeleton component of its own.
    std::vector<Point> points;
    std::vector<std::size_t> index(static_cast<std::size_t>(in.n_vertices()), SIZE_MAX);
    auto point_of = [&](int v) {
      if (index[v] == SIZE_MAX) {
        index[v] = points.size();
        points.emplace_back(in.V(v, 0), in.V(v, 1), in.V(v, 2));
      }
      return index[v];
    };
    std::vector<std::array<std::size_t, 3>> triangles;
    for (int f = 0; f < in.n_faces(); ++f) {
      const int a = in.F(f, 0), b = in.F(f, 1), c = in.F(f, 2);
      if (std::min({a, b, c}) < 0 || std::max({a, b, c}) >= in.n_vertices()) {
        error("triangle " + std::to_string(f) + " refers to a vertex that does not exist");
        return false;
      }
      if (a == b || b == c || a == c) continue;
      triangles.push_back({point_of(a), point_of(b), point_of(c)});
    }
    PMP::orient_polygon_soup(points, triangles);
    PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
    if (num_faces(mesh) < 4) {
      error("the surface has fewer than 4 usable triangles");
      return false;
    }
    return true;
  }

  /// Keeps the shell with the largest bounding box: a hollow part's cavity is an inner shell, and the
  /// flow needs exactly one connected component.
  void keep_largest_shell(Mesh& mesh) {
    auto fcc = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
    const std::size_t n = PMP::connected_components(mesh, fcc);
    if (n <= 1) return;
    std::vector<CGAL::Bbox_3> boxes(n);
    for (auto f : faces(mesh))
      for (auto v : vertices_around_face(halfedge(f, mesh), mesh)) boxes[fcc[f]] += mesh.point(v).bbox();
    auto diag = [](const CGAL::Bbox_3& b) {
      return std::hypot(b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin());
    };
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (diag(boxes[i]) > diag(boxes[best])) best = i;
    PMP::keep_connected_components(mesh, std::vector<std::size_t>{best}, fcc);
    mesh.collect_garbage();
    warning("the surface has " + std::to_string(n) + " shells; the centerline follows the largest (inner shells " +
            "are cavities, which belong to the sections, not to the centerline)");
  }

  /// Fills the holes of an open surface (a vessel's open ends) unless one is too large to be a hole.
  bool close_surface(Mesh& mesh, double diag) {
    std::vector<Mesh::Halfedge_index> holes;
    PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
    if (holes.empty()) return true;
    if (!opt_.fill_holes) {
      error("the surface is open (" + std::to_string(holes.size()) + " hole(s)) and hole filling is off; the " +
            "skeleton needs a closed surface");
      return false;
    }
    for (auto h : holes) {
      double perimeter = 0.0;
      int n_edges = 0;
      for (auto e : CGAL::halfedges_around_face(h, mesh)) {
        perimeter += std::sqrt(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh))));
        ++n_edges;
      }
      if (perimeter > opt_.max_hole_perimeter * diag) {
        error("the surface is open and cannot be closed: a hole of " + std::to_string(n_edges) + " edges is " +
              format_significant(perimeter, 3) + " around, more than " +
              format_significant(opt_.max_hole_perimeter, 3) + " x the part's size (" + format_significant(diag, 3) +
              "), so a side is missing rather than an end left open");
        return false;
      }
      std::vector<Mesh::Face_index> patch;
      std::vector<Mesh::Vertex_index> added;
      PMP::triangulate_and_refine_hole(mesh, h, std::back_inserter(patch), std::back_inserter(added));
      if (patch.empty()) {
        error("the surface is open and a hole of " + std::to_string(n_edges) + " edges could not be filled");
        return false;
      }
    }
    if (!CGAL::is_closed(mesh)) {
      error("the surface is still open after hole filling; the skeleton needs a closed surface");
      return false;
    }
    return true;
  }

  /// Skeleton graph with, per vertex, the local section size: twice the largest distance to the surface
  /// vertices that collapsed into it (or to the surface when none did).
  SkeletonGraph skeleton_graph(const Mesh& mesh, const Tree& tree) {
    Skeletonization::Skeleton skeleton;  // a boost graph on std::allocator: it outlives the arena's scope
    {
      const AddressOrderedArena::Scope ordered_addresses;
      Skeletonization mcs(mesh);
      mcs.contract_until_convergence();
      mcs.convert_to_skeleton(skeleton);
    }
    SkeletonGraph g;
    for (auto v : CGAL::make_range(boost::vertices(skeleton))) {
      const Point& p = skeleton[v].point;
      double size = 0.0;
      Vec3 centroid = Vec3::Zero();
      for (auto mv : skeleton[v].vertices) {
        size = std::max(size, std::sqrt(CGAL::squared_distance(p, mesh.point(mv))));
        centroid += to_vec(mesh.point(mv));
      }
      if (skeleton[v].vertices.empty()) {
        size = std::sqrt(tree.squared_distance(p));
        centroid = to_vec(p);
      } else {
        centroid /= double(skeleton[v].vertices.size());
      }
      g.points.push_back(to_vec(p));
      g.section_size.push_back(2.0 * size);
      g.surface_centroid.push_back(centroid);
    }
    for (auto e : CGAL::make_range(boost::edges(skeleton)))
      g.edges.push_back({int(boost::source(e, skeleton)), int(boost::target(e, skeleton))});
    return g;
  }

  /// How far a ray from `p` (inside) along unit `t` runs through the part: to its first exit, or past gaps
  /// outside no longer than `gap` to a later exit (the ray crosses a groove between ridges or chambers, as on
  /// the PneuNet's top, and the part goes on); 0 when it exits farther than `reach` or not at all.
  double run_inside(const Vec3& p, const Vec3& t, double gap, double reach, const Tree& tree,
                    const CGAL::Side_of_triangle_mesh<Mesh, Kernel>& inside) {
    using Hit = Tree::Intersection_and_primitive_id<Kernel::Ray_3>::Type;
    std::vector<Hit> hits;
    tree.all_intersections(Kernel::Ray_3(to_point(p), to_point(p + t)), std::back_inserter(hits));
    std::vector<double> d;
    for (const Hit& h : hits)
      if (const Point* q = boost::get<Point>(&h.first)) d.push_back((to_vec(*q) - p).dot(t));
    std::sort(d.begin(), d.end());
    if (d.empty() || d[0] > reach) return 0.0;
    double end = d[0];
    for (size_t i = 0; i + 1 < d.size() && d[i + 1] <= reach; ++i) {
      const double mid = 0.5 * (d[i] + d[i + 1]);
      if (d[i + 1] - d[i] < 1e-12 * reach) continue;  // the same crossing through an edge of two triangles
      if (inside(to_point(p + mid * t)) == CGAL::ON_BOUNDED_SIDE) end = d[i + 1];
      else if (d[i + 1] - d[i] > gap) break;
    }
    return end;
  }

  /// The polyline prolonged to the surface along direction `t` from its end, or (t zero) along its end
  /// tangent after cutting `trim` of arc length off, the tangent averaged over the `window` before the cut.
  /// Empty when the ray exits farther than `reach` (grazing a side wall) or not at all.
  std::vector<Vec3> extended(const std::vector<Vec3>& pts, Vec3 t, double trim, double window, double gap,
                             double reach, const Tree& tree, const CGAL::Side_of_triangle_mesh<Mesh, Kernel>& inside) {
    std::vector<Vec3> kept = pts;
    const double length = polyline_length(pts);
    while (t.isZero() && kept.size() > 2 && length - polyline_length(kept) < trim &&
           polyline_length(kept) > trim + window)
      kept.pop_back();
    if (t.isZero()) t = end_tangent(kept, window);
    if (t.isZero() || inside(to_point(kept.back())) != CGAL::ON_BOUNDED_SIDE) return {};
    const double run = run_inside(kept.back(), t, gap, reach, tree, inside);
    if (!(run > 0.0)) return {};
    kept.push_back(kept.back() + run * t);
    return kept;
  }

  /// Extends the polyline's last point to the surface (skeletons stop about a radius short of a tip).
  /// Three rays are tried: the end tangent, the tangent a radius before the end (the skeleton's last
  /// radius often curls towards a corner of the end face), and towards the centroid of the surface points
  /// that collapsed into the end (`tip_centroid`, around and beyond it). The one that reaches farthest
  /// along the part's local axis (the tangent over four radii) wins, the earlier on a tie, so that a step
  /// or a ramp near the tip does not stop the centerline short.
  bool extend_to_surface(std::vector<Vec3>& pts, const Vec3& tip_centroid, double radius, const Tree& tree,
                         const CGAL::Side_of_triangle_mesh<Mesh, Kernel>& inside) {
    const double reach = 6.0 * radius;
    const Vec3 axis = end_tangent(pts, 4.0 * radius), end = pts.back(), to_tip = tip_centroid - end;
    std::vector<std::vector<Vec3>> candidates;
    const double gap = radius;
    candidates.push_back(extended(pts, Vec3::Zero(), 0.0, 2.0 * radius, gap, reach, tree, inside));
    candidates.push_back(extended(pts, Vec3::Zero(), radius, 2.0 * radius, gap, reach, tree, inside));
    if (to_tip.norm() > 0.1 * radius)
      candidates.push_back(extended(pts, to_tip.normalized(), 0.0, 0.0, gap, reach, tree, inside));
    const std::vector<Vec3>* best = nullptr;
    double best_reach = 0.0;
    for (const auto& c : candidates) {
      if (c.empty()) continue;
      const double along = (c.back() - end).dot(axis);
      if (!best || along > best_reach + 0.01 * radius) {
        best = &c;
        best_reach = along;
      }
    }
    if (!best) return false;
    pts = *best;
    return true;
  }

  /// Moves points that lie outside the part (the skeleton cuts across notches, as on the SOFA tentacle) to
  /// just inside the nearest surface point, `margin` deep (halved until inside). Points on the surface
  /// (within `on_surface`) stay. Returns how many were moved.
  int pull_inside(std::vector<Vec3>& pts, double margin, double on_surface, const Tree& tree,
                  const CGAL::Side_of_triangle_mesh<Mesh, Kernel>& inside) {
    int moved = 0;
    for (Vec3& v : pts) {
      const Point p = to_point(v);
      if (inside(p) == CGAL::ON_BOUNDED_SIDE || tree.squared_distance(p) <= on_surface * on_surface) continue;
      const Vec3 closest = to_vec(tree.closest_point(p));
      const Vec3 into = (closest - v).normalized();
      for (double depth = margin; depth > 0.01 * margin; depth *= 0.5) {
        const Vec3 candidate = closest + depth * into;
        if (inside(to_point(candidate)) == CGAL::ON_BOUNDED_SIDE) {
          v = candidate;
          ++moved;
          break;
        }
      }
    }
    return moved;
  }

  Centerline run(const importer::TriMesh& in) {
    Centerline out;
    out.method = "skeleton";
    // Remeshing and hole filling draw from CGAL's default random generator: seed it so that a part gives
    // the same centerline whatever ran before.
    CGAL::get_default_random() = CGAL::Random(0);
    Mesh mesh;
    if (!build_mesh(in, mesh)) return out;
    keep_largest_shell(mesh);
    const CGAL::Bbox_3 box = PMP::bbox(mesh);
    const double diag = std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());
    if (!(diag > 0.0)) {
      error("the surface has no extent");
      return out;
    }
    if (!close_surface(mesh, diag)) return out;
    // The part's own (closed) surface: ends are extended to it and points kept inside it. The remeshed
    // copy only feeds the flow.
    Tree tree(faces(mesh).first, faces(mesh).second, mesh);
    tree.accelerate_distance_queries();
    const CGAL::Side_of_triangle_mesh<Mesh, Kernel> inside(tree);
    Mesh flow_mesh = mesh;
    if (opt_.remesh_relative_edge > 0.0)
      PMP::isotropic_remeshing(faces(flow_mesh), opt_.remesh_relative_edge * diag, flow_mesh,
                               PMP::parameters::number_of_iterations(static_cast<unsigned>(opt_.remesh_iterations)));
    flow_mesh.collect_garbage();

    const SkeletonGraph graph = skeleton_graph(flow_mesh, tree);
    SkeletonBranches sb = skeleton_branches(graph, opt_.prune_factor, sink_, part_);
    if (sb.branches.empty()) {
      error("the skeleton has no usable branch (it collapsed to " + std::to_string(graph.points.size()) +
            " point(s)); the part is too compact for a beam: model it as a rigid body");
      return out;
    }

    const double fine = 0.002 * diag;  // smoothing resolution, well below any requested spacing
    const double spacing = opt_.spacing > 0.0 ? opt_.spacing : 0.01 * diag;
    const double on_surface = 1e-9 * diag;
    double longest = 0.0, total = 0.0, thickness = 0.0;
    int n_not_extended = 0, n_pulled = 0;
    for (SkeletonBranch& b : sb.branches) {
      std::vector<double> sizes = b.section_size;
      std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
      const double median_size = sizes[sizes.size() / 2];
      std::vector<Vec3> pts = resample_polyline(b.points, std::max(3, int(std::ceil(polyline_length(b.points) / fine))));
      taubin_smooth(pts, opt_.smoothing_passes);
      const double margin = 0.05 * median_size, radius = 0.5 * median_size;
      n_pulled += pull_inside(pts, margin, on_surface, tree, inside);
      if (opt_.extend_ends) {
        auto extend = [&](const Vec3& tip) { return extend_to_surface(pts, tip, radius, tree, inside); };
        if (b.end_junction < 0 && !extend(b.surface_centroid.back())) ++n_not_extended;
        if (b.start_junction < 0) {
          std::reverse(pts.begin(), pts.end());
          if (!extend(b.surface_centroid.front())) ++n_not_extended;
          std::reverse(pts.begin(), pts.end());
        }
      }
      const double length = polyline_length(pts);
      total += length;
      if (length > longest) {
        longest = length;
        thickness = median_size;
      }
      const int n = opt_.points_per_branch >= 2 ? opt_.points_per_branch
                                                : std::max(2, int(std::ceil(length / spacing)) + 1);
      CenterlineBranch cb;
      cb.points = resample_polyline(pts, n);
      pull_inside(cb.points, margin, on_surface, tree, inside);  // chords across a notch's tip
      cb.start_junction = b.start_junction;
      cb.end_junction = b.end_junction;
      out.branches.push_back(std::move(cb));
    }
    if (n_pulled > 0)
      warning(std::to_string(n_pulled) + " point(s) of the skeleton lay outside the part (notches or thin " +
              "necks the flow cut across) and were moved just inside its surface");
    if (n_not_extended > 0)
      warning(std::to_string(n_not_extended) + " free end(s) of the centerline could not be extended to the " +
              "surface along their tangent and stop about a section radius short of the tip");
    // All branches together: a side branch that survived pruning must not make a slender part look compact.
    if (total < opt_.min_slenderness * thickness) {
      error("the part is not slender enough for a beam: its centerline is " + format_significant(total, 3) +
            " long in all and " + format_significant(thickness, 3) + " thick (less than " +
            format_significant(opt_.min_slenderness, 3) + " x); model it as a rigid body");
      out.branches.clear();
      return out;
    }
    // A junction moved inside by pull_inside moved alike in every branch that meets there.
    out.junctions = sb.junctions;
    for (const CenterlineBranch& cb : out.branches) {
      if (cb.start_junction >= 0) out.junctions[cb.start_junction] = cb.points.front();
      if (cb.end_junction >= 0) out.junctions[cb.end_junction] = cb.points.back();
    }
    return out;
  }

 private:
  const SkeletonOptions& opt_;
  DiagnosticSink& sink_;
  const std::string& part_;
};

}  // namespace

Centerline skeleton_centerline(const importer::TriMesh& mesh, const SkeletonOptions& options, DiagnosticSink& sink,
                               const std::string& part_name) {
  Extraction extraction(options, sink, part_name);
  try {
    return extraction.run(mesh);
  } catch (const std::exception& e) {  // CGAL preconditions and solver failures must not escape as a crash
    extraction.error(std::string("the skeleton could not be computed: ") + e.what());
    Centerline empty;
    empty.method = "skeleton";
    return empty;
  }
}

}  // namespace rf::topology
