// topology/section_geometry.hpp — a cross-section as plane polygons with holes, in the section's 2D frame (y, z).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rf::topology {

using Vec2 = Eigen::Vector2d;
/// A closed polygon, vertices in order without repeating the first at the end.
using Polygon2 = std::vector<Vec2>;

/// One connected piece of material: an outer boundary (counter-clockwise) and its holes (clockwise).
struct SectionRegion {
  Polygon2 outer;
  std::vector<Polygon2> holes;
};

/// Everything a plane cuts out of a part: usually one region, several for a part that splits.
struct SectionShape {
  std::vector<SectionRegion> regions;
  bool empty() const { return regions.empty(); }
};

/// Signed area of a polygon (> 0 counter-clockwise).
double signed_area(const Polygon2& p);
/// Even-odd point-in-polygon test (points on the boundary may go either way).
bool contains(const Polygon2& p, const Vec2& q);

/// The convex hull of a section's outer boundaries, counter-clockwise, collinear points left out: where its
/// extreme fibres are (a strain linear over the section peaks at one of these corners). Empty when the shape is.
Polygon2 convex_outline(const SectionShape& shape);

/// Sorts closed loops into regions by nesting: a loop inside an even number of others is an outer
/// boundary, inside an odd number a hole of the smallest loop around it (an island in a hole is a new
/// region). Orients outers counter-clockwise and holes clockwise. Loops with fewer than 3 vertices or
/// zero area are dropped.
SectionShape classify_loops(std::vector<Polygon2> loops);

/// The one region a centerline passing through `q` belongs to: the region whose outer boundary contains
/// q, or (q in no region, e.g. a skeleton cutting across a notch) the one whose outer boundary is nearest.
/// A plane normal to a curved or branched part also cuts its other arms; those regions are not this
/// beam's section. Empty for an empty shape.
SectionShape region_at(const SectionShape& shape, const Vec2& q);

}  // namespace rf::topology
