// tests/topology/slice_section_test.cpp — plane cuts of generated closed surfaces.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "importer/primitive_meshes.hpp"
#include "topology/section_properties.hpp"
#include "topology/slice_section.hpp"
#include "topology/swept_mesh.hpp"

namespace rf::topology {
namespace {

using ::testing::HasSubstr;

SectionPlane plane_z(double z) {
  SectionPlane p;
  p.origin = Vec3(0, 0, z);
  p.normal = Vec3::UnitZ();
  p.y_axis = Vec3::UnitX();
  return p;
}

TEST(SliceSection, CylinderGivesOneDiscOfThePolygonArea) {
  const double r = 0.01;
  const auto mesh = importer::make_cylinder(r, 0.1, 64);  // along z, centred
  MeshSlicer slicer(mesh);
  DiagnosticSink sink;
  SectionCut cut;
  ASSERT_TRUE(slice_section(slicer, plane_z(0.013), "part 'rod', station 1", cut, sink)) << sink.format_all();
  ASSERT_EQ(cut.shape.regions.size(), 1u);
  EXPECT_TRUE(cut.shape.regions[0].holes.empty());
  const double polygon_area = 0.5 * 64 * r * r * std::sin(2 * M_PI / 64);
  EXPECT_NEAR(signed_area(cut.shape.regions[0].outer), polygon_area, 1e-12);
}

TEST(SliceSection, TubeGivesARegionWithAHole) {
  const auto mesh = make_swept_tube(straight_path(Vec3::Zero(), Vec3(0, 0, 0.1)), [](double) { return 0.01; },
                                    [](double) { return 0.006; }, 48, 10);
  MeshSlicer slicer(mesh);
  DiagnosticSink sink;
  SectionCut cut;
  ASSERT_TRUE(slice_section(slicer, plane_z(0.0512), "tube", cut, sink));
  ASSERT_EQ(cut.shape.regions.size(), 1u);
  ASSERT_EQ(cut.shape.regions[0].holes.size(), 1u);
  EXPECT_GT(signed_area(cut.shape.regions[0].outer), 0.0);
  EXPECT_LT(signed_area(cut.shape.regions[0].holes[0]), 0.0);
  const auto p = compute_area_moments(cut.shape);
  const double n = 48, ring = 0.5 * n * std::sin(2 * M_PI / n);
  EXPECT_NEAR(p.area, ring * (0.01 * 0.01 - 0.006 * 0.006), 1e-12);
  EXPECT_NEAR(p.centroid.norm(), 0.0, 1e-12);
}

// A cut of a cylinder tessellated with n segments converges to the circle as n grows: area and second
// moment within 0.5 % from 64 segments (the n-gon's deficit, (2 pi^2 / 3) / n^2 for the area).
TEST(SliceSection, CutsOfFinerCylindersConvergeToTheCircle) {
  const double r = 0.01;
  double previous_area = 1.0, previous_I = 1.0;
  for (int n : {16, 32, 64, 128}) {
    MeshSlicer slicer(importer::make_cylinder(r, 0.1, n));
    DiagnosticSink sink;
    SectionCut cut;
    ASSERT_TRUE(slice_section(slicer, plane_z(0.021), "rod", cut, sink));
    const auto p = compute_area_moments(cut.shape);
    const double e_area = std::abs(p.area / (M_PI * r * r) - 1), e_I = std::abs(p.I_y / (M_PI * std::pow(r, 4) / 4) - 1);
    EXPECT_LT(e_area, previous_area) << n;
    EXPECT_LT(e_I, previous_I) << n;
    if (n >= 64) EXPECT_LT(std::max(e_area, e_I), 5e-3) << n;
    previous_area = e_area, previous_I = e_I;
  }
}

TEST(SliceSection, PlaneMissingThePartIsReportedWithItsStation) {
  const auto mesh = importer::make_cylinder(0.01, 0.1, 32);
  MeshSlicer slicer(mesh);
  DiagnosticSink sink;
  SectionCut cut;
  EXPECT_FALSE(slice_section(slicer, plane_z(0.2), "part 'rod', station 7 (s = 0.2 m)", cut, sink));
  ASSERT_TRUE(sink.has_errors());
  EXPECT_THAT(sink.format_all(), HasSubstr("part 'rod', station 7 (s = 0.2 m): the cutting plane misses the part"));
}

TEST(SliceSection, OpenSurfaceIsASectionThatDoesNotClose) {
  auto mesh = importer::make_cylinder(0.01, 0.1, 32);
  // Remove one side face crossing z = 0 (side quads are the faces whose corners span both ends).
  int removed = -1;
  for (int f = 0; f < mesh.n_faces() && removed < 0; ++f) {
    const double z0 = mesh.V(mesh.F(f, 0), 2), z1 = mesh.V(mesh.F(f, 1), 2), z2 = mesh.V(mesh.F(f, 2), 2);
    if (std::min({z0, z1, z2}) < 0 && std::max({z0, z1, z2}) > 0) removed = f;
  }
  ASSERT_GE(removed, 0);
  Eigen::MatrixXi F(mesh.n_faces() - 1, 3);
  for (int f = 0, k = 0; f < mesh.n_faces(); ++f)
    if (f != removed) F.row(k++) = mesh.F.row(f);
  mesh.F = F;
  MeshSlicer slicer(mesh);
  DiagnosticSink sink;
  SectionCut cut;
  EXPECT_FALSE(slice_section(slicer, plane_z(0.0), "part 'leaky', station 2", cut, sink));
  EXPECT_THAT(sink.format_all(), HasSubstr("part 'leaky', station 2: the section does not close"));
}

}  // namespace
}  // namespace rf::topology
