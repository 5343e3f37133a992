// topology/section_stiffness.cpp — material times section properties.
#include "topology/section_stiffness.hpp"

#include <cmath>

#include "model/section_shapes.hpp"

namespace rf::topology {

SectionStiffness compute_section_stiffness(const CrossSectionProperties& p, const BeamMaterial& mat,
                                           double round_tolerance) {
  const double nu = mat.nu;
  // The sliced shape's own shear coefficients from the flexure solve; Cowper's (1966) closed forms only for
  // sections it does not cover (several pieces) or properties given without it.
  Vec2 k12 = p.shear_coefficients(nu);
  if (!p.has_shear) {
    const bool round = std::abs(p.I_1 - p.I_2) <= round_tolerance * std::max(p.I_1, p.I_2);
    // Equivalent tube of the same area and polar moment: ro^2 + ri^2 = 2 I_p / A, ro^2 - ri^2 = A / pi.
    const double sum = 2.0 * p.polar / p.area, diff = p.area / M_PI;
    const double m2 = round ? std::max(0.0, (sum - diff) / (sum + diff)) : 0.0;  // (ri / ro)^2
    double k;
    if (round && m2 > 1e-3) {
      const double q = (1.0 + m2) * (1.0 + m2);
      k = 6.0 * (1.0 + nu) * q / ((7.0 + 6.0 * nu) * q + (20.0 + 12.0 * nu) * m2);
    } else if (round) {
      k = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
    } else {
      k = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
    }
    k12 = Vec2(k, k);
  }
  model::SectionProperties s;
  s.area = p.area;
  s.I_y = p.I_y;
  s.I_z = p.I_z;
  s.torsion_constant = p.torsion_constant;
  s.shear_y = s.shear_z = 1.0;  // the shear block is set below, in the principal axes
  SectionStiffness out;
  out.shear_coefficients = k12;
  model::section_from_material(s, mat.E, mat.G(), mat.density, out.C, out.M);
  // Shear stiffness G A (k_1 u1 u1^T + k_2 u2 u2^T), u1 and u2 the principal axes in the station frame.
  const Vec2 u1(std::cos(p.principal_angle), std::sin(p.principal_angle)), u2(-u1.y(), u1.x());
  out.C.block<2, 2>(1, 1) = mat.G() * p.area * (k12.x() * u1 * u1.transpose() + k12.y() * u2 * u2.transpose());
  out.C(4, 5) = out.C(5, 4) = -mat.E * p.I_yz;
  const Vec3 c(0.0, p.centroid.x(), p.centroid.y());
  if (c.squaredNorm() > 0.0) {
    Mat6 B = Mat6::Identity();
    B.block<3, 3>(0, 3) << 0, c.z(), -c.y(), -c.z(), 0, c.x(), c.y(), -c.x(), 0;  // -hat(c)
    out.C = B.transpose() * out.C * B;
    const double rA = mat.density * p.area;
    out.M(3) += rA * c.squaredNorm();
    out.M(4) += rA * c.z() * c.z();
    out.M(5) += rA * c.y() * c.y();
  }
  return out;
}

}  // namespace rf::topology
