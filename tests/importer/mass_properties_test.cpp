// tests/importer/mass_properties_test.cpp — volume, centre of gravity and inertia against closed forms for
// box, cylinder and sphere, and for transformed and scaled copies; thin shells; voids; overlapping union.
#include <gtest/gtest.h>

#include <cmath>

#include "common/diagnostics.hpp"
#include "importer/mass_properties.hpp"
#include "importer/primitive_meshes.hpp"
#include "importer/repair_mesh.hpp"

namespace rf::importer {
namespace {

constexpr double kRho = 1200.0;

Mat3 box_inertia(double m, const Vec3& s) {
  return Vec3(m / 12 * (s.y() * s.y() + s.z() * s.z()), m / 12 * (s.x() * s.x() + s.z() * s.z()),
              m / 12 * (s.x() * s.x() + s.y() * s.y()))
      .asDiagonal();
}

void expect_mat_near(const Mat3& a, const Mat3& b, double tol) {
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol) << "got\n" << a << "\nexpected\n" << b;
}

// A rotation, translation and (for the scaled variant) a uniform scale of the part frame.
SE3 some_pose() {
  SE3 X;
  X.R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  X.p = Vec3(0.3, -1.2, 2.5);
  return X;
}

TEST(PolyhedronMassProperties, BoxIsExact) {
  const Vec3 s(0.2, 0.3, 0.5);
  const auto mp = compute_polyhedron_mass_properties(make_box(s), kRho);
  const double V = s.prod();
  EXPECT_NEAR(mp.volume, V, 1e-15);
  EXPECT_NEAR(mp.mass, kRho * V, 1e-12);
  EXPECT_LE(mp.com_W.norm(), 1e-15);
  expect_mat_near(mp.I_com_W, box_inertia(kRho * V, s), 1e-14);
  EXPECT_NEAR(mp.area, 2 * (s.x() * s.y() + s.y() * s.z() + s.x() * s.z()), 1e-14);
}

TEST(PolyhedronMassProperties, CylinderMatchesPrismExactlyAndCylinderClosely) {
  const double r = 0.05, L = 0.4;
  const int n = 256;
  const auto mp = compute_polyhedron_mass_properties(make_cylinder(r, L, n), kRho);
  const double V_prism = 0.5 * n * r * r * std::sin(2 * M_PI / n) * L;  // inscribed regular polygon x L
  EXPECT_NEAR(mp.volume, V_prism, 1e-14);
  const double V = M_PI * r * r * L, m = kRho * V;
  EXPECT_NEAR(mp.volume / V, 1.0, 2e-4);
  EXPECT_LE(mp.com_W.norm(), 1e-14);
  const double Ixx = m * (3 * r * r + L * L) / 12, Izz = m * r * r / 2;
  EXPECT_NEAR(mp.I_com_W(0, 0) / Ixx, 1.0, 3e-4);
  EXPECT_NEAR(mp.I_com_W(1, 1) / Ixx, 1.0, 3e-4);
  EXPECT_NEAR(mp.I_com_W(2, 2) / Izz, 1.0, 3e-4);
  EXPECT_NEAR(mp.I_com_W(0, 1), 0.0, 1e-12);
}

TEST(PolyhedronMassProperties, SphereConvergesToClosedForm) {
  const double r = 0.1;
  const auto mp = compute_polyhedron_mass_properties(make_sphere(r, 256), kRho);
  const double V = 4.0 / 3.0 * M_PI * r * r * r, m = kRho * V;
  EXPECT_NEAR(mp.volume / V, 1.0, 5e-4);
  EXPECT_LE(mp.com_W.norm(), 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mp.I_com_W(k, k) / (0.4 * m * r * r), 1.0, 1e-3);
}

class TransformedPrimitive : public ::testing::TestWithParam<int> {};

// The same primitive in a moved, rotated and scaled part frame: volume x s^3, com moved, I rotated x s^5.
TEST_P(TransformedPrimitive, MassPropertiesFollowThePose) {
  const int which = GetParam();
  Part part;
  part.mesh = which == 0 ? make_box(Vec3(0.2, 0.3, 0.5)) : which == 1 ? make_cylinder(0.05, 0.4, 128) : make_sphere(0.1, 64);
  part.mesh.V.rowwise() += Eigen::RowVector3d(0.01, 0.02, -0.03);  // part origin away from the centroid
  const auto ref = compute_polyhedron_mass_properties(part.mesh, kRho);
  part.X_WP = some_pose();
  for (double s : {1.0, 2.5}) {
    part.scale = Vec3::Constant(s);
    const auto mp = compute_polyhedron_mass_properties(world_mesh(part), kRho);
    EXPECT_NEAR(mp.volume / (ref.volume * s * s * s), 1.0, 1e-12);
    EXPECT_LE((mp.com_W - part.X_WP.act(s * ref.com_W)).norm(), 1e-12);
    expect_mat_near(mp.I_com_W, std::pow(s, 5) * part.X_WP.R * ref.I_com_W * part.X_WP.R.transpose(),
                    1e-12 * std::pow(s, 5) * ref.I_com_W.norm() + 1e-15);
  }
  // A mirroring scale keeps the volume positive (faces are reversed).
  part.scale = Vec3(-1, 1, 1);
  EXPECT_NEAR(compute_polyhedron_mass_properties(world_mesh(part), kRho).volume / ref.volume, 1.0, 1e-12);
}
INSTANTIATE_TEST_SUITE_P(BoxCylinderSphere, TransformedPrimitive, ::testing::Values(0, 1, 2));

TEST(ThinShellMassProperties, OpenCubeSurface) {
  // Unit-cube surface (all 6 faces) as a shell: m = rho t 6, I = rho t (5/3) about each axis... per face sums.
  const auto mp = compute_thin_shell_mass_properties(make_box(Vec3::Ones()), 0.002, kRho);
  const double m = kRho * 0.002 * 6;
  EXPECT_NEAR(mp.mass, m, 1e-12);
  EXPECT_LE(mp.com_W.norm(), 1e-14);
  // Two faces perpendicular to x: plate inertia m_f/12*2 each... closed form for a hollow cube: I = 5/18 m a^2.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mp.I_com_W(k, k), 5.0 / 18.0 * m, 1e-12);
}

TEST(PartMassProperties, HollowBoxSubtractsItsCavity) {
  TriMesh outer = make_box(Vec3(0.1, 0.1, 0.1)), inner = make_box(Vec3(0.05, 0.05, 0.05));
  TriMesh m;
  m.V.resize(16, 3);
  m.V << outer.V, inner.V;
  m.F.resize(24, 3);
  m.F << outer.F, (inner.F.array() + 8).matrix();
  Part part;
  part.name = "hollow";
  part.mesh = m;
  part.repair = repair_mesh(part.mesh);
  ASSERT_EQ(part.repair.shells.size(), 2u);
  DiagnosticSink sink;
  const auto mp = compute_part_mass_properties(part, {}, nullptr, sink);
  ASSERT_TRUE(mp);
  EXPECT_NEAR(mp->volume, 1e-3 - 1.25e-4, 1e-15);
  expect_mat_near(mp->I_com_W, box_inertia(1000 * 1e-3, Vec3::Constant(0.1)) - box_inertia(1000 * 1.25e-4, Vec3::Constant(0.05)), 1e-15);
  EXPECT_TRUE(sink.diagnostics().empty()) << sink.format_all();
}

TEST(PartMassProperties, OverlappingShellsUseTheirUnion) {
  // Two unit cubes overlapping by half: union volume 1.5, centroid at x = 0.25.
  TriMesh a = make_box(Vec3::Ones()), b = make_box(Vec3::Ones());
  b.V.col(0).array() += 0.5;
  TriMesh m;
  m.V.resize(16, 3);
  m.V << a.V, b.V;
  m.F.resize(24, 3);
  m.F << a.F, (b.F.array() + 8).matrix();
  Part part;
  part.name = "two_cubes";
  part.source_file = "two_cubes.stl";
  part.mesh = m;
  part.repair = repair_mesh(part.mesh);
  EXPECT_EQ(part.repair.n_overlapping_shells, 2);
  DiagnosticSink sink;
  ImportOptions opt;
  opt.density = 1.0;
  const auto mp = compute_part_mass_properties(part, opt, nullptr, sink);
  ASSERT_TRUE(mp);
  // Exact (importer/union_mass_properties.cpp): the union is the 1.5 x 1 x 1 box.
  EXPECT_NEAR(mp->volume, 1.5, 1e-14);
  EXPECT_NEAR(mp->com_W.x(), 0.25, 1e-14);
  EXPECT_NEAR(mp->I_com_W(0, 0), 1.5 * 2.0 / 12.0, 1e-14);               // (1 + 1) / 12 per unit mass
  EXPECT_NEAR(mp->I_com_W(1, 1), 1.5 * (1.5 * 1.5 + 1.0) / 12.0, 1e-14);  // 1.5 x 1 x 1 box
  ASSERT_EQ(sink.diagnostics().size(), 1u);
  EXPECT_NE(sink.diagnostics()[0].format().find("two_cubes.stl: warning: part 'two_cubes': 2 closed shells overlap"),
            std::string::npos)
      << sink.format_all();

  // With a URDF inertial for the link, that is used (and said).
  part.urdf_link = "arm";
  LinkInertial li{"arm", 3.5, Vec3(1, 2, 3), Mat3::Identity()};
  DiagnosticSink sink2;
  const auto mp2 = compute_part_mass_properties(part, opt, &li, sink2);
  ASSERT_TRUE(mp2);
  EXPECT_EQ(mp2->method, "urdf inertial");
  EXPECT_DOUBLE_EQ(mp2->mass, 3.5);
  EXPECT_NE(sink2.format_all().find("<inertial> of URDF link 'arm'"), std::string::npos);
}

TEST(PartMassProperties, OpenPartSaysSoAndUsesTheChosenFallback) {
  TriMesh box = make_box(Vec3::Ones());
  box.F.conservativeResize(10, 3);  // drop the +x face: one square hole
  Part part;
  part.name = "cup";
  part.source_file = "cup.obj";
  part.mesh = box;
  part.repair = repair_mesh(part.mesh);
  EXPECT_EQ(part.repair.n_boundary_loops, 1);
  DiagnosticSink sink;
  ImportOptions opt;
  EXPECT_FALSE(compute_part_mass_properties(part, opt, nullptr, sink));
  EXPECT_NE(sink.format_all().find("cup.obj: warning: part 'cup': surface is open (1 boundary loops"), std::string::npos)
      << sink.format_all();
  opt.open_part = OpenPartFallback::ThinShell;
  opt.shell_thickness = 0.01;
  const auto thin = compute_part_mass_properties(part, opt, nullptr, sink);
  ASSERT_TRUE(thin);
  EXPECT_NEAR(thin->mass, 1000 * 0.01 * 5, 1e-9);
  opt.open_part = OpenPartFallback::Given;
  opt.given_mass = 2.0;
  const auto given = compute_part_mass_properties(part, opt, nullptr, sink);
  ASSERT_TRUE(given);
  EXPECT_DOUBLE_EQ(given->mass, 2.0);
  EXPECT_EQ(given->method, "given");
}

}  // namespace
}  // namespace rf::importer
