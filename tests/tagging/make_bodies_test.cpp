// tests/tagging/make_bodies_test.cpp — rigid parts made into bodies from hand-made parts: masses rescaled to the
// material, the common centre of gravity, the parallel axis theorem, and a body's principal axes as its
// orientation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tagging/make_bodies.hpp"
#include "tests/tagging/pass_fixtures.hpp"

namespace {

using rf::Mat3;
using rf::Vec3;

// A part whose mass properties were computed at 1000 kg/m^3: 1 kg at `com`, inertia diag(I).
rf::importer::Part point_like(const std::string& name, const Vec3& com, const Vec3& I) {
  rf::importer::Part p;
  p.name = name;
  p.mesh = rf::importer::make_box(Vec3(0.1, 0.1, 0.1));
  rf::importer::MassProperties m;
  m.mass = 1.0;
  m.com_W = com;
  m.I_com_W = I.asDiagonal();
  m.method = "closed polyhedron";
  p.mass = m;
  return p;
}

TEST(SurfacesMass, PartsAddUpAboutTheirCommonCentreOfGravity) {
  const auto a = point_like("a", Vec3(-1, 0, 0), Vec3(1, 1, 1)), b = point_like("b", Vec3(1, 0, 0), Vec3(1, 1, 1));
  std::string failed;
  const auto m = rf::tagging::surfaces_mass({&a, &b}, 2000.0, failed);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->mass, 4.0);  // twice the density of the import
  EXPECT_EQ(m->com, Vec3::Zero());
  // Each part: 2 (1 + d^2) about the axes across the pair, 2 along it.
  EXPECT_EQ(m->I, Mat3(Vec3(4, 8, 8).asDiagonal()));
  EXPECT_THAT(m->source, ::testing::HasSubstr("2 closed surfaces (closed polyhedron) at 2000 kg/m^3"));
}

TEST(SurfacesMass, AnOpenSurfaceHasNoMass) {
  auto a = point_like("a", Vec3::Zero(), Vec3(1, 1, 1));
  a.mass.reset();
  std::string failed;
  EXPECT_FALSE(rf::tagging::surfaces_mass({&a}, std::nullopt, failed).has_value());
  EXPECT_EQ(failed, "a");
}

TEST(MakeBodies, AGivenMassAndInertiaWinAndTheAxesAreTheWorlds) {
  rf::tagging::ProjectItems found;
  found.assembly.parts.push_back(point_like("lid", Vec3(0, 0, 1), Vec3(1, 2, 3)));
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node sel = YAML::Load("{select: lid, role: rigid, material: alu, mass: 3, inertia: [0.1, 0.2, 0.25]}");
  rf::tagging::make_bodies(sel, "parts[0]", {&found.assembly.parts[0]}, rf::tagging::PartMaterial{70e9, 0.33, 2700}, "",
                           y, found);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(found.bodies.size(), 1u);
  const rf::model::RigidBodySpec& body = found.bodies[0];
  EXPECT_EQ(body.name, "lid");
  EXPECT_EQ(body.mass, 3.0);
  EXPECT_EQ(body.inertia, Mat3(Vec3(0.1, 0.2, 0.25).asDiagonal()));
  EXPECT_EQ(body.position, Vec3(0, 0, 1));
  EXPECT_TRUE(body.orientation.toRotationMatrix().isIdentity(0.0));
  EXPECT_EQ(body.src.line, 1);
  ASSERT_EQ(found.surfaces.size(), 1u);
  EXPECT_EQ(found.surfaces[0].item, "lid");
  EXPECT_EQ(found.alias.at("lid"), 0);
}

TEST(MakeBodies, AnImpossibleInertiaIsReportedAtItsPlace) {
  rf::tagging::ProjectItems found;
  found.assembly.parts.push_back(point_like("lid", Vec3::Zero(), Vec3(1, 1, 1)));
  rf::DiagnosticSink sink;
  rf::tagging::ProjectYaml y("p.yaml", sink);
  const YAML::Node sel = YAML::Load("{select: lid, role: rigid, mass: 1, inertia: [1, 1, 3]}");
  rf::tagging::make_bodies(sel, "parts[0]", {&found.assembly.parts[0]}, std::nullopt, "", y, found);
  EXPECT_THAT(sink.format_all(), ::testing::HasSubstr("p.yaml:1:46: error: parts[0]: inertia: the principal moments"));
  EXPECT_TRUE(found.bodies.empty());
}

}  // namespace
