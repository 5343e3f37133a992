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
  Mat6 C = Mat6::Zero();  // EA, k G A, k G A, G J, E I_y, E I_z (+ coupling) in the station frame [N, N m^2]
  Vec6 M = Vec6::Zero();  // [rho A, rho A, rho A, rho (I_y + I_z), rho I_y, rho I_z] [kg/m, kg m]
  double shear_coefficient = 0.0;  // k
};

/// @param p  properties in the station frame. The bending block is E [[I_y, -I_yz], [-I_yz, I_z]] (axial strain
///           z k_y - y k_z at (y, z)), so a frame that is not principal still gets the right stiffness; in
///           principal axes C is diagonal. Shear coefficient k (Cowper 1966): the
/// thick-walled tube value for round sections with a hole, the circle's for round solid ones, the
/// rectangle's otherwise (shear areas of the sliced shape itself are not computed).
SectionStiffness compute_section_stiffness(const CrossSectionProperties& p, const BeamMaterial& material,
                                           double round_tolerance = 0.02);

}  // namespace rf::topology
