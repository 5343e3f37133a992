// model/section_shapes.cpp — closed-form section properties.
#include "model/section_shapes.hpp"

#include <algorithm>
#include <cmath>

namespace rf::model {

double rectangle_torsion_constant(double width, double height) {
  const double a = std::max(width, height), b = std::min(width, height);
  // J = a b^3 / 3 [1 - (192 / pi^5) (b / a) sum_{n odd} tanh(n pi a / 2b) / n^5]
  double sum = 0.0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * M_PI * a / (2.0 * b)) / std::pow(n, 5);
  return a * b * b * b / 3.0 * (1.0 - 192.0 / std::pow(M_PI, 5) * (b / a) * sum);
}

SectionProperties shape_properties(const ShapeSpec& s, double nu) {
  SectionProperties p;
  switch (s.kind) {
    case ShapeSpec::Kind::Circle: {
      const double r = s.radius;
      p.area = M_PI * r * r;
      p.I_y = p.I_z = M_PI * std::pow(r, 4) / 4.0;
      p.torsion_constant = 2.0 * p.I_y;
      p.shear_y = p.shear_z = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
      break;
    }
    case ShapeSpec::Kind::Tube: {
      const double ro = s.outer_radius, ri = s.inner_radius, m = ri / ro, m2 = m * m;
      p.area = M_PI * (ro * ro - ri * ri);
      p.I_y = p.I_z = M_PI * (std::pow(ro, 4) - std::pow(ri, 4)) / 4.0;
      p.torsion_constant = 2.0 * p.I_y;
      const double q = (1.0 + m2) * (1.0 + m2);
      p.shear_y = p.shear_z = 6.0 * (1.0 + nu) * q / ((7.0 + 6.0 * nu) * q + (20.0 + 12.0 * nu) * m2);
      break;
    }
    case ShapeSpec::Kind::Rectangle: {
      const double b = s.width, h = s.height;
      p.area = b * h;
      p.I_y = b * h * h * h / 12.0;
      p.I_z = h * b * b * b / 12.0;
      p.torsion_constant = rectangle_torsion_constant(b, h);
      p.shear_y = p.shear_z = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
      break;
    }
    case ShapeSpec::Kind::None:
      break;
  }
  return p;
}

void section_from_material(const SectionProperties& p, double E, double G, double density, Mat6& C, Vec6& M) {
  C.setZero();
  C.diagonal() << E * p.area, p.shear_y * G * p.area, p.shear_z * G * p.area, G * p.torsion_constant, E * p.I_y,
      E * p.I_z;
  M << density * p.area, density * p.area, density * p.area, density * (p.I_y + p.I_z), density * p.I_y,
      density * p.I_z;
}

}  // namespace rf::model
