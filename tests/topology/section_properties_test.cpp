// tests/topology/section_properties_test.cpp — section properties against closed-form and series values.
#include <gtest/gtest.h>

#include <cmath>

#include "topology/section_properties.hpp"
#include "model/section_shapes.hpp"
#include "topology/swept_mesh.hpp"

namespace rf::topology {
namespace {

SectionShape solid(const Polygon2& outer) { return SectionShape{{SectionRegion{outer, {}}}}; }

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(SectionProperties, RectangleMomentsAreExact) {
  const double b = 0.3, h = 0.1;
  Polygon2 p = rectangle_polygon(b, h);
  for (auto& q : p) q += Vec2(2.0, -1.0);  // off the origin: moments are about the centroid
  const auto s = compute_area_moments(solid(p));
  EXPECT_NEAR(s.area, b * h, 1e-14);
  EXPECT_NEAR(s.centroid.x(), 2.0, 1e-12);
  EXPECT_NEAR(s.centroid.y(), -1.0, 1e-12);
  EXPECT_NEAR(s.I_y, b * h * h * h / 12, 1e-15);
  EXPECT_NEAR(s.I_z, h * b * b * b / 12, 1e-15);
  EXPECT_NEAR(s.I_yz, 0.0, 1e-15);
}

TEST(SectionProperties, RotatedRectangleHasItsPrincipalAxes) {
  const double b = 0.4, h = 0.1, angle = 30.0 * M_PI / 180;
  Polygon2 p = rectangle_polygon(b, h);
  const Eigen::Rotation2Dd R(angle);
  for (auto& q : p) q = R * q;
  const auto s = compute_area_moments(solid(p));
  // Axis 1 is the long side, at 30 degrees (the sign of an axis is free).
  EXPECT_NEAR(std::remainder(s.principal_angle - angle, M_PI), 0.0, 1e-12);
  EXPECT_NEAR(s.I_1, b * h * h * h / 12, 1e-15);
  EXPECT_NEAR(s.I_2, h * b * b * b / 12, 1e-15);
  EXPECT_GT(std::abs(s.I_yz), 1e-5);
}

// Solid circle: J = pi r^4 / 2 (Timoshenko & Goodier 1970, §105). The warping of a circle is zero, so the
// solve adds nothing to the polygon's polar moment; the 256-gon differs from the circle by 2e-4.
TEST(SectionProperties, CircleTorsionConstantIsThePolarMoment) {
  const double r = 0.02;
  const auto s = compute_section_properties(solid(circle_polygon(r, 256)));
  EXPECT_LT(rel(s.area, M_PI * r * r), 2e-4);
  EXPECT_LT(rel(s.torsion_constant, M_PI * std::pow(r, 4) / 2), 5e-4);
  EXPECT_LT(rel(s.torsion_constant, s.polar), 1e-3);
}

// Tubes: J = pi (ro^4 - ri^4) / 2, thin (ri/ro = 0.9) and thick (0.5).
TEST(SectionProperties, TubesMatchTheClosedForm) {
  for (double ratio : {0.5, 0.9}) {
    const double ro = 0.01, ri = ratio * ro;
    SectionShape s{{SectionRegion{circle_polygon(ro, 256), {circle_polygon(ri, 256, true)}}}};
    const auto p = compute_section_properties(s);
    const double J = M_PI * (std::pow(ro, 4) - std::pow(ri, 4)) / 2;
    EXPECT_LT(rel(p.area, M_PI * (ro * ro - ri * ri)), 5e-4) << ratio;
    EXPECT_LT(rel(p.I_y, J / 2), 5e-4) << ratio;
    EXPECT_LT(rel(p.torsion_constant, J), 1e-3) << ratio;
  }
}

// Rectangles: J = beta a b^3 with the series of Timoshenko & Goodier (1970, §109), in
// rectangle_torsion_constant; within 1 % at the default resolution, and the error falls with refinement.
TEST(SectionProperties, RectanglesMatchTheSeriesAndConverge) {
  for (double aspect : {1.0, 2.0, 4.0, 10.0}) {
    const double b = 0.01, a = aspect * b;
    const double J = model::rectangle_torsion_constant(a, b);
    const auto p = compute_section_properties(solid(rectangle_polygon(a, b)));
    EXPECT_LT(rel(p.torsion_constant, J), 0.01) << "aspect " << aspect;
    double previous = 1.0;
    for (int n : {50, 200, 800, 3200}) {
      const double err = rel(compute_torsion_constant(solid(rectangle_polygon(a, b)), {n}), J);
      EXPECT_LT(err, previous) << "aspect " << aspect << ", " << n << " triangles";
      previous = err;
    }
    EXPECT_LT(previous, 2e-3) << "aspect " << aspect;
  }
}

// I-section 100 x 200 mm, flanges 10 mm, web 6 mm. Reference: the same solve on a 40 000-triangle mesh
// (no closed form exists; the thin-walled estimate (2 b tf^3 + (h - 2 tf) tw^3) / 3 ignores the junctions
// and is only checked to 15 %).
TEST(SectionProperties, ISectionMatchesAFineMeshReference) {
  const double b = 0.1, h = 0.2, tf = 0.01, tw = 0.006;
  const SectionShape s = solid(i_section_polygon(b, h, tf, tw));
  const double J_ref = compute_torsion_constant(s, {40000});
  const auto p = compute_section_properties(s);
  EXPECT_LT(rel(p.torsion_constant, J_ref), 0.01);
  EXPECT_LT(rel(J_ref, (2 * b * tf * tf * tf + (h - 2 * tf) * tw * tw * tw) / 3), 0.15);
  EXPECT_NEAR(p.area, 2 * b * tf + (h - 2 * tf) * tw, 1e-15);
  const double I_strong = (b * h * h * h - (b - tw) * std::pow(h - 2 * tf, 3)) / 12;
  EXPECT_LT(rel(p.I_y, I_strong), 1e-12);
}

TEST(SectionProperties, EmptyShapeIsAProgrammerError) {
  EXPECT_THROW(compute_section_properties(SectionShape{}), std::invalid_argument);
}

}  // namespace
}  // namespace rf::topology
