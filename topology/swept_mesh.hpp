// topology/swept_mesh.hpp — closed test and benchmark surfaces: round sections swept along a curve (cylinders,
// tubes, cones, torus segments) and straight extrusions of a simple polygon (rectangles, I-sections).
#pragma once
#include <functional>

#include "importer/assembly.hpp"
#include "topology/section_geometry.hpp"

namespace rf::topology {

/// A centerline curve for sweeping: position and unit tangent at t in [0, 1].
struct SweepPath {
  std::function<Vec3(double)> point;
  std::function<Vec3(double)> tangent;
};
SweepPath straight_path(const Vec3& start, const Vec3& end);
/// Arc in the x-y plane about the origin, of `radius`, from angle 0 to `angle` [rad] (counter-clockwise).
SweepPath arc_path(double radius, double angle);

/// A circle (r_inner = 0) or annulus swept along `path`, radii varying with t; rings of `n_around` vertices at
/// `n_along` + 1 stations, flat end caps normal to the path. Outward, closed, manifold.
importer::TriMesh make_swept_tube(const SweepPath& path, const std::function<double(double)>& r_outer,
                                  const std::function<double(double)>& r_inner, int n_around, int n_along);

/// A Y of three round tubes (radius r, length L each) meeting at the origin in the x-y plane, branch k along
/// angle 2 pi k / 3 from +x: each branch is mitred by the two planes bisecting it and its neighbours, where
/// two equal cylinders meet exactly (on an ellipse), so the surface is one closed, outward, manifold mesh.
/// `n_around` (even) vertices per ring, `n_along` + 1 rings per branch (ring 0 on the mitre, at axial
/// distance r |sin phi| / sqrt(3)), flat end caps; every vertex lies at radius r in a plane normal to its
/// branch's axis (end-cap centres on the axis).
importer::TriMesh make_y_tube(double r, double L, int n_around, int n_along);

/// A simple polygon (counter-clockwise, in the x-y plane) extruded along z from 0 to `length` in `n_along`
/// layers; caps triangulated by ear clipping. Outward, closed, manifold.
importer::TriMesh extrude_polygon(const Polygon2& outline, double length, int n_along);

/// Polygon helpers for the validation cases.
Polygon2 rectangle_polygon(double width, double height);  // centred
Polygon2 i_section_polygon(double flange_width, double height, double flange_thickness, double web_thickness);
Polygon2 circle_polygon(double radius, int n, bool clockwise = false);

}  // namespace rf::topology
