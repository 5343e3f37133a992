// topology/section_properties.hpp — area, centroid, second moments, principal axes, the Saint-Venant torsion
// constant and the shear coefficients of a cross-section given as polygons with holes.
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
  /// Shear along principal axis 1 and 2, from the Saint-Venant flexure solve (see compute_section_properties):
  /// the shear-stress energy of a unit shear force is (s[0] + c^2 s[1]) / I^2 with c = nu / (1 + nu) and I
  /// the second moment that carries the bending (shear_I_2 for shear along axis 1).
  /// `has_shear` is false for sections the solve does not cover (several separate pieces).
  bool has_shear = false;
  double shear_energy_1[2] = {0, 0}, shear_energy_2[2] = {0, 0};
  double shear_I_1 = 0.0, shear_I_2 = 0.0, shear_area = 0.0;  // of the solve's mesh
  /// Energy-consistent shear coefficients k_1, k_2 (shear areas k A) for Poisson's ratio nu; Cowper's values
  /// are the caller's fallback when !has_shear.
  Vec2 shear_coefficients(double nu) const;
};

/// Area, centroid and second moments by exact polygon integrals (Green's theorem).
CrossSectionProperties compute_area_moments(const SectionShape& shape);

/// All properties, J from a finite-element solve of the warping function on a constrained Delaunay
/// triangulation of the section (CGAL Delaunay_mesher_2) with 6-node triangles: find omega with
/// int grad(omega).grad(v) dA = int (z dv/dy - y dv/dz) dA for all v (traction-free lateral surface),
/// then J = I_p - int |grad omega|^2 dA (Timoshenko & Goodier 1970, §104). Holes need no special treatment,
/// so multiply connected sections (tubes, cavities) are exact in the limit, and the warping of a circle
/// is zero so its J equals I_p on any mesh.
/// Shear: the same matrix, factorised once, solves the flexure problem of a shear force V along a principal
/// axis (Saint-Venant; Timoshenko & Goodier 1970, §§119-124; Gruttmann & Wagner 2001, Comput. Mech. 27,
/// 199-207): tau = V / I (grad psi + c d), div tau balancing the bending stress's gradient (laplace psi = -z
/// for V along z) and curl dtau_z/dy - dtau_y/dz = c V y / I from compatibility, traction-free sides.
/// d = (0, y^2 / 2) for V along z (its mirror for V along y) has that curl and no divergence, so
/// psi = psi_a + c psi_b with two nu-free solves, and the energy int |tau|^2 dA = V^2 / (k A) is a quadratic
/// in c = nu / (1 + nu) without a linear term.
/// @throws std::invalid_argument for an empty shape.
CrossSectionProperties compute_section_properties(const SectionShape& shape, const TorsionOptions& options = {});

/// The Saint-Venant torsion constant alone (coordinates need not be centred).
double compute_torsion_constant(const SectionShape& shape, const TorsionOptions& options, int* n_triangles = nullptr);

}  // namespace rf::topology
