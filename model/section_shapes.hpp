// model/section_shapes.hpp — closed-form properties of standard cross-sections (circle, tube, rectangle),
// for beams given by material + shape. Sections sliced from CAD surfaces come from the topology stage proper.
#pragma once
#include "common/types.hpp"
#include "model/spec.hpp"

namespace rf::model {

struct SectionProperties {
  double area = 0.0;             // A [m^2]
  double I_y = 0.0;              // second moment about the local y axis, int z^2 dA [m^4]
  double I_z = 0.0;              // second moment about the local z axis, int y^2 dA [m^4]
  double torsion_constant = 0.0; // Saint-Venant J [m^4] (equals I_y + I_z only for circular sections)
  double shear_y = 0.0;          // shear coefficients k (shear area = k A)
  double shear_z = 0.0;
};

/// Properties of a shape; nu enters the shear coefficients (Cowper 1966).
SectionProperties shape_properties(const ShapeSpec& shape, double nu);

/// Saint-Venant torsion constant of a solid rectangle (series solution, Timoshenko & Goodier 1970, §109).
double rectangle_torsion_constant(double width, double height);

/// Section stiffness diag(EA, k_y G A, k_z G A, G J, E I_y, E I_z) and mass per length
/// [rho A, rho A, rho A, rho (I_y + I_z), rho I_y, rho I_z].
void section_from_material(const SectionProperties& p, double E, double G, double density, Mat6& C, Vec6& M);

}  // namespace rf::model
