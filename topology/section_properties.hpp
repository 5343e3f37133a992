// topology/section_properties.hpp — area, centroid, second moments, principal axes and the Saint-Venant torsion
// constant of a cross-section given as polygons with holes.
#pragma once
#include "topology/section_geometry.hpp"

namespace rf::topology {

/// Resolution of the torsion solve.
struct TorsionOptions {
  int target_triangles = 1000;  // about this many quadratic triangles over the section (boundary may add more)
};

/// Properties of a section in its 2D frame (y, z); moments are about the centroid, wherever the frame's origin
/// is. Units: m^2, m^4.
struct CrossSectionProperties {
  double area = 0.0;
  Vec2 centroid = Vec2::Zero();     // (y, z)
  double I_y = 0.0;                 // int z^2 dA about the centroid (bending about the y axis)
  double I_z = 0.0;                 // int y^2 dA
  double I_yz = 0.0;                // int y z dA
  double I_1 = 0.0, I_2 = 0.0;      // principal second moments, I_1 = int z1^2 dA about principal axis 1
  double principal_angle = 0.0;     // [rad] angle from the y axis to principal axis 1 (counter-clockwise in y-z)
  double polar = 0.0;               // I_y + I_z
  double torsion_constant = 0.0;    // Saint-Venant J
  double max_radius = 0.0;          // largest distance of a boundary vertex from the centroid
  double max_width = 0.0;           // larger of the section's extents along its two principal axes
  int n_triangles = 0;              // of the torsion mesh
};

/// Area, centroid and second moments by exact polygon integrals (Green's theorem).
CrossSectionProperties compute_area_moments(const SectionShape& shape);

/// All properties, J from a finite-element solve of the warping function on a constrained Delaunay
/// triangulation of the section (CGAL Delaunay_mesher_2) with 6-node triangles: find omega with
/// int grad(omega).grad(v) dA = int (z dv/dy - y dv/dz) dA for all v (traction-free lateral surface),
/// then J = I_p - int |grad omega|^2 dA (Timoshenko & Goodier 1970, §104). Holes need no special treatment,
/// so multiply connected sections (tubes, cavities) are exact in the limit, and the warping of a circle
/// is zero so its J equals I_p on any mesh. @throws std::invalid_argument for an empty shape.
CrossSectionProperties compute_section_properties(const SectionShape& shape, const TorsionOptions& options = {});

/// The Saint-Venant torsion constant alone (coordinates need not be centred).
double compute_torsion_constant(const SectionShape& shape, const TorsionOptions& options, int* n_triangles = nullptr);

}  // namespace rf::topology
