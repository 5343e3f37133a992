// tests/topology/shear_coefficients_test.cpp — the flexure solve's shear coefficients against closed-form and
// series solutions of Saint-Venant flexure, with Poisson's ratio.
#include <gtest/gtest.h>

#include <cmath>

#include "topology/section_properties.hpp"
#include "topology/section_stiffness.hpp"
#include "topology/swept_mesh.hpp"

namespace rf::topology {
namespace {

SectionShape solid_shape(const Polygon2& outer) { return SectionShape{{SectionRegion{outer, {}}}}; }

double rel_error(double a, double b) { return std::abs(a - b) / std::abs(b); }

// The coefficient along a physical direction (0: y, 1: z) from the principal ones.
double k_along(const CrossSectionProperties& p, double nu, int direction) {
  const Vec2 k = p.shear_coefficients(nu);
  const Vec2 u1(std::cos(p.principal_angle), std::sin(p.principal_angle));
  return std::abs(u1[direction]) > 0.5 ? k.x() : k.y();
}

// Rectangle, extent H along the shear force and B across it. Energy-consistent k = I^2 / (A int |g|^2 dA) of
// the Saint-Venant flexure field g = grad psi_a + c (grad psi_b + e) (Timoshenko & Goodier 1970, §124):
// psi_a gives the parabola, int |grad psi_a|^2 = B H^5 / 120 (k = 5/6 for nu = 0); psi_b is harmonic with
// d psi_b/dz = -y^2 / 2 on the faces z = +-H/2, solved by the cosine series of y^2 on |y| < B/2, which gives
// int |grad psi_b + e|^2 = H B^5 / 720 - B^6 / (8 pi^5) sum_n tanh(n pi H / B) / n^5.
double rectangle_k(double H, double B, double nu) {
  const double c = nu / (1 + nu);
  double sum = 0;
  for (int n = 1; n <= 200; ++n) sum += std::tanh(n * M_PI * H / B) / std::pow(n, 5);
  const double S0 = B * std::pow(H, 5) / 120, S2 = H * std::pow(B, 5) / 720 - std::pow(B, 6) / (8 * std::pow(M_PI, 5)) * sum;
  return (5.0 / 6.0) / (1 + c * c * S2 / S0);
}

TEST(ShearCoefficients, RectanglesMatchTheSeriesSolutionForEveryAspectAndPoissonRatio) {
  for (double aspect : {1.0, 4.0, 0.25}) {
    const double a = 0.01 * aspect, b = 0.01;  // a along y, b along z
    const auto p = compute_section_properties(solid_shape(rectangle_polygon(a, b)));
    ASSERT_TRUE(p.has_shear);
    for (double nu : {0.0, 0.3, 0.49}) {
      EXPECT_LT(rel_error(k_along(p, nu, 0), rectangle_k(a, b, nu)), 1e-5) << "aspect " << aspect << ", nu " << nu;
      EXPECT_LT(rel_error(k_along(p, nu, 1), rectangle_k(b, a, nu)), 1e-5) << "aspect " << aspect << ", nu " << nu;
    }
  }
  // The anticlastic part is large for a plank sheared through its thickness: k = 0.584 at nu = 0.3, 4:1.
  EXPECT_NEAR(rectangle_k(0.01, 0.04, 0.3), 0.5837, 1e-4);
}

TEST(ShearCoefficients, ErrorFallsWithMeshRefinement) {
  const double a = 0.04, b = 0.01, nu = 0.3;
  const double k_ref = rectangle_k(b, a, nu);
  double previous = 1.0;
  for (int n : {30, 120, 480, 1920}) {
    const double err = rel_error(k_along(compute_section_properties(solid_shape(rectangle_polygon(a, b)), {n}), nu, 1), k_ref);
    EXPECT_LT(err, previous) << n << " triangles";
    previous = err;
  }
  EXPECT_LT(previous, 1e-6);
}

// Circle: Timoshenko & Goodier (1970, §122) give the flexure stresses tau_z = (3 + 2 nu) / (8 (1 + nu))
// (V / I) (r^2 - z^2 - (1 - 2 nu) / (3 + 2 nu) y^2), tau_y = -(1 + 2 nu) / (4 (1 + nu)) (V / I) y z. Their
// energy, integrated by hand over the disc, gives k = 6 (1 + nu)^2 / (7 + 14 nu + 8 nu^2) (6/7 at nu = 0).
TEST(ShearCoefficients, CircleMatchesTheClosedFormFlexureSolution) {
  const auto p = compute_section_properties(solid_shape(circle_polygon(0.01, 512)));
  for (double nu : {0.0, 0.3, 0.45}) {
    const double k = 6 * (1 + nu) * (1 + nu) / (7 + 14 * nu + 8 * nu * nu);
    const Vec2 k12 = p.shear_coefficients(nu);
    EXPECT_LT(rel_error(k12.x(), k), 2e-5) << nu;
    EXPECT_LT(rel_error(k12.y(), k), 2e-5) << nu;
  }
}

// Tube, nu = 0: psi = f(r) sin(theta) with f'' + f'/r - f/r^2 = -r and f' = 0 at both radii:
// f = -r^3/8 + A r + B / r, A = 3 (ro^2 + ri^2) / 8, B = 3 ro^2 ri^2 / 8; int |grad psi|^2 dA =
// pi int (f'^2 + f^2 / r^2) r dr (Simpson's rule here, 4000 intervals).
double tube_k_nu0(double ro, double ri) {
  const double A = 3 * (ro * ro + ri * ri) / 8, B = 3 * ro * ro * ri * ri / 8;
  auto integrand = [&](double r) {
    const double f = -r * r * r / 8 + A * r + B / r, df = -3 * r * r / 8 + A - B / (r * r);
    return (df * df + f * f / (r * r)) * r;
  };
  const int n = 4000;
  const double h = (ro - ri) / n;
  double s = integrand(ri) + integrand(ro);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * integrand(ri + i * h);
  const double S = M_PI * s * h / 3;
  const double I = M_PI * (std::pow(ro, 4) - std::pow(ri, 4)) / 4, area = M_PI * (ro * ro - ri * ri);
  return I * I / (area * S);
}

TEST(ShearCoefficients, TubesMatchTheAnalyticFlexureSolution) {
  for (double ratio : {0.5, 0.9}) {
    const double ro = 0.01, ri = ratio * ro;
    const auto p = compute_section_properties(
        SectionShape{{SectionRegion{circle_polygon(ro, 512), {circle_polygon(ri, 512, true)}}}});
    const double k = tube_k_nu0(ro, ri);
    EXPECT_LT(rel_error(p.shear_coefficients(0.0).x(), k), 2e-4) << ratio;
    EXPECT_LT(rel_error(p.shear_coefficients(0.0).y(), k), 2e-4) << ratio;
  }
  EXPECT_NEAR(tube_k_nu0(1.0, 0.999), 0.5, 1e-3);  // the thin-walled limit
}

TEST(ShearCoefficients, SeparatePiecesFallBackToCowper) {
  Polygon2 left = rectangle_polygon(0.01, 0.01), right = left;
  for (auto& q : left) q.x() -= 0.02;
  for (auto& q : right) q.x() += 0.02;
  const auto p = compute_section_properties(SectionShape{{SectionRegion{left, {}}, SectionRegion{right, {}}}});
  EXPECT_FALSE(p.has_shear);
  const BeamMaterial mat{1e6, 0.3, 1000};
  const auto s = compute_section_stiffness(p, mat);
  const double k_cowper = 10 * (1 + mat.nu) / (12 + 11 * mat.nu);
  EXPECT_NEAR(s.shear_coefficients.x(), k_cowper, 1e-15);
  EXPECT_NEAR(s.C(1, 1), k_cowper * mat.G() * p.area, 1e-9);
}

// A rotated 3:1 rectangle: the shear block of C is G A (k_1 u1 u1^T + k_2 u2 u2^T) in the station frame.
TEST(ShearCoefficients, StiffnessCarriesThemAlongThePrincipalAxes) {
  const double a = 0.03, b = 0.01, angle = 0.4;
  Polygon2 poly = rectangle_polygon(a, b);
  for (auto& q : poly) q = Eigen::Rotation2Dd(angle) * q;
  const BeamMaterial mat{2e6, 0.45, 1000};
  const auto p = compute_section_properties(solid_shape(poly));
  const auto s = compute_section_stiffness(p, mat);
  const Eigen::Matrix2d shear = s.C.block<2, 2>(1, 1);
  const Vec2 u_long(std::cos(angle), std::sin(angle)), u_short(-u_long.y(), u_long.x());
  const double GA = mat.G() * a * b;
  EXPECT_LT(rel_error(u_long.dot(shear * u_long), GA * rectangle_k(a, b, mat.nu)), 1e-5);
  EXPECT_LT(rel_error(u_short.dot(shear * u_short), GA * rectangle_k(b, a, mat.nu)), 1e-5);
  EXPECT_LT(std::abs(u_long.dot(shear * u_short)), 1e-6 * GA);
}

}  // namespace
}  // namespace rf::topology
