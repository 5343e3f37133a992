// topology/section_stiffness.hpp — a sliced section's properties and the part's material to the beam's section
// stiffness and mass per unit length, in the solver's order [axial, shear y, shear z, torsion, bend y, bend z].
#pragma once
#include "common/types.hpp"
#include "topology/section_properties.hpp"

namespace rf::topology {

/// Isotropic linear-elastic material of a part.
struct BeamMaterial {
  double E = 0.0;        // Young's modulus [Pa]
  double nu = 0.3;       // Poisson's ratio [-]
  double density = 0.0;  // [kg/m^3]
  double G() const { return E / (2.0 * (1.0 + nu)); }
};

struct SectionStiffness {
  Mat6 C = Mat6::Zero();  // in the station frame about its origin [N, N m, N m^2]
  Vec6 M = Vec6::Zero();  // [rho A, rho A, rho A, rho (I_y + I_z), rho I_y, rho I_z] [kg/m, kg m]
  Vec2 shear_coefficients = Vec2::Zero();  // k_1, k_2 along the principal axes 1 and 2 (shear area k A)
};

/// @param p  properties in the station frame; the station origin (the centerline point) may be off the centroid
///           (p.centroid). The stiffness about the centroid, diag(EA, k G A, k G A, G J) and the bending block
///           E [[I_y, -I_yz], [-I_yz, I_z]] (axial strain z k_y - y k_z), is carried to the station origin by the
///           strain map e_centroid = [[I, -hat(c)], [0, I]] e_origin: C = B^T C_c B (the centroid is taken as the
///           shear centre). In principal axes through the centroid C is diagonal. The mass per length is
///           diagonal: rotary inertia about the origin by the parallel-axis rule, the first-moment coupling of
///           an offset is left out.
/// Shear: the section's energy-consistent coefficients k_1, k_2 (p.shear_coefficients(nu), from the flexure
/// solve) along its principal axes, rotated into the station frame. Without them (p.has_shear false: a
/// section of several pieces) Cowper's (1966) closed forms: the thick-walled tube for round sections with a
/// hole, the circle for round solid ones, the rectangle otherwise. The shear centre is taken at the centroid.
SectionStiffness compute_section_stiffness(const CrossSectionProperties& p, const BeamMaterial& material,
                                           double round_tolerance = 0.02);

}  // namespace rf::topology
