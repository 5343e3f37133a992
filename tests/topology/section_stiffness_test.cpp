// tests/topology/section_stiffness_test.cpp — material x section to the solver's C and M, about the centroid
// and about an offset reference point.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "topology/section_properties.hpp"
#include "topology/section_stiffness.hpp"
#include "topology/swept_mesh.hpp"

namespace rf::topology {
namespace {

const BeamMaterial kMat{2.0e6, 0.4, 1200.0};

CrossSectionProperties rectangle(double w, double h, const Vec2& offset) {
  Polygon2 p = rectangle_polygon(w, h);
  for (auto& q : p) q += offset;
  return compute_section_properties(SectionShape{{SectionRegion{p, {}}}});
}

TEST(SectionStiffness, CentredRectangleIsDiagonalInTheSolverOrder) {
  const double w = 0.02, h = 0.01, A = w * h;
  const auto p = rectangle(w, h, Vec2::Zero());
  const auto s = compute_section_stiffness(p, kMat);
  const double G = kMat.E / (2 * (1 + kMat.nu)), k = p.shear_coefficients(kMat.nu)[0];  // shear along y, axis 1
  EXPECT_NEAR(s.C(0, 0), kMat.E * A, 1e-9);
  EXPECT_NEAR(s.C(1, 1), k * G * A, 1e-9);
  EXPECT_NEAR(s.C(3, 3), G * p.torsion_constant, 1e-15);
  EXPECT_NEAR(s.C(4, 4), kMat.E * w * h * h * h / 12, 1e-12);  // bending about y: int z^2
  EXPECT_NEAR(s.C(5, 5), kMat.E * h * w * w * w / 12, 1e-12);
  EXPECT_NEAR((s.C - Mat6(s.C.diagonal().asDiagonal())).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.M(0), kMat.density * A, 1e-12);
  EXPECT_NEAR(s.M(3), kMat.density * (p.I_y + p.I_z), 1e-15);
}

// A centroid offset by d along z from the reference: axial-bending coupling E A d and the parallel-axis
// term E (I + A d^2); shear along y couples with torsion (a twist moves the centroid along y by -d).
TEST(SectionStiffness, OffsetCentroidCouplesAxialAndBendingAboutTheReference) {
  const double w = 0.02, h = 0.01, A = w * h, d = 0.003;
  const auto c = compute_section_stiffness(rectangle(w, h, Vec2::Zero()), kMat);
  const auto s = compute_section_stiffness(rectangle(w, h, Vec2(0.0, d)), kMat);
  EXPECT_NEAR(s.C(0, 0), c.C(0, 0), 1e-9);
  EXPECT_NEAR(s.C(0, 4), kMat.E * A * d, 1e-9);
  EXPECT_NEAR(s.C(4, 4), c.C(4, 4) + kMat.E * A * d * d, 1e-9);
  EXPECT_NEAR(s.C(5, 5), c.C(5, 5), 1e-9);
  EXPECT_NEAR(s.C(1, 3), -c.C(1, 1) * d, 1e-9);
  EXPECT_NEAR(s.C(3, 3), c.C(3, 3) + c.C(1, 1) * d * d, 1e-9);
  EXPECT_NEAR((s.C - s.C.transpose()).norm(), 0.0, 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(s.C).eigenvalues().minCoeff(), 0.0);
  EXPECT_NEAR(s.M(4), c.M(4) + kMat.density * A * d * d, 1e-15);
}

}  // namespace
}  // namespace rf::topology
