// tests/importer/real_data_test.cpp — the real third-party meshes, robots and STEP files of
// ../shared/data/real (see SOURCES.md there for the figures compared here). Skipped when absent.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "importer/import_assembly.hpp"
#include "importer/mass_properties.hpp"
#include "importer/read_step.hpp"
#include "tests/importer/importer_test_utils.hpp"

namespace rf::importer {
namespace {

using ::testing::ContainsRegex;
using test::real_data;

Assembly import_ok(const std::string& file, const ImportOptions& opt, DiagnosticSink& sink) {
  Assembly a = import_assembly(file, opt, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return a;
}

ImportOptions mm() {
  ImportOptions o;
  o.unit = 1e-3;
  return o;
}

TEST(RealData, TrunkStlIsWeldedTo570Vertices) {
  const auto f = real_data("SoftRobots/examples/tutorials/Trunk/mesh/trunk.stl");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  const Assembly a = import_ok(f.string(), mm(), sink);
  ASSERT_EQ(a.parts.size(), 1u);
  const Part& p = a.parts[0];
  EXPECT_EQ(p.repair.n_input_vertices, 3 * 1136);
  EXPECT_EQ(p.mesh.n_vertices(), 570);
  EXPECT_EQ(p.mesh.n_faces(), 1136);
  EXPECT_TRUE(p.repair.closed());
  ASSERT_TRUE(p.mass);
  EXPECT_GT(p.mass->volume, 0.0);
  EXPECT_NEAR(p.mass->com_W.z(), 0.195 / 2, 0.195 / 2);  // somewhere along the trunk
}

TEST(RealData, MillimetreFileWithoutUnitWarns) {
  const auto f = real_data("SoftRobots/examples/tutorials/Trunk/mesh/trunk.stl");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  import_ok(f.string(), {}, sink);
  EXPECT_THAT(sink.format_all(), ContainsRegex("trunk.stl: warning: part 'trunk': .* m across.*--unit mm"));
}

TEST(RealData, PneunetCavityIsAVoidNotAPart) {
  const auto cut = real_data("SoftRobots/examples/tutorials/PneunetGripper/details/data/mesh/pneunetCut.stl");
  const auto cavity = real_data("SoftRobots/examples/tutorials/PneunetGripper/details/data/mesh/pneunetCavityCut.stl");
  RF_REQUIRE_REAL(cut);
  DiagnosticSink sink;
  const Assembly a = import_ok(cut.string(), mm(), sink);
  ASSERT_EQ(a.parts.size(), 1u);
  const auto& r = a.parts[0].repair;
  ASSERT_EQ(r.shells.size(), 2u);
  EXPECT_EQ(r.n_overlapping_shells, 0);
  const int inner = r.shells[0].parent >= 0 ? 0 : 1;
  EXPECT_EQ(r.shells[inner].parent, 1 - inner);
  EXPECT_LT(r.shells[inner].signed_volume, 0.0);
  ASSERT_TRUE(a.parts[0].mass);
  const double outer_v = r.shells[1 - inner].signed_volume, void_v = -r.shells[inner].signed_volume;
  EXPECT_NEAR(a.parts[0].mass->volume, outer_v - void_v, 1e-12);
  // The cavity alone has (nearly) the void's volume.
  DiagnosticSink s2;
  const Assembly c = import_ok(cavity.string(), mm(), s2);
  ASSERT_EQ(c.parts.size(), 1u);
  EXPECT_NEAR(c.parts[0].mass->volume / void_v, 1.0, 0.05);
}

TEST(RealData, OpenVesselIsReportedWithItsHoles) {
  const auto f = real_data("BeamAdapter/examples/mesh/carotids.stl");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  const Assembly a = import_ok(f.string(), mm(), sink);
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_EQ(a.parts[0].repair.n_boundary_loops, 3);
  EXPECT_FALSE(a.parts[0].mass);
  EXPECT_THAT(sink.format_all(), ContainsRegex("carotids.stl: warning: part 'carotids': surface is open \\(3 boundary loops"));
}

TEST(RealData, BlenderObjKeepsNamedObjectsAndTriangulatesQuads) {
  const auto f = real_data("SoftRobots/examples/tutorials/Tripod/details/data/mesh/entierBlender.obj");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  const Assembly a = import_ok(f.string(), mm(), sink);
  int tris = 0;
  bool servo = false, cube = false;
  for (const auto& p : a.parts) {
    tris += p.repair.n_input_faces;
    servo |= p.name.find("SG90") != std::string::npos;
    cube |= p.name.find("Cube") != std::string::npos;
  }
  EXPECT_EQ(tris, 9264);
  EXPECT_TRUE(servo && cube) << a.parts.size() << " parts, first " << a.parts[0].name;
}

TEST(RealData, ColladaAssemblyHas21BodiesAndACameraFrame) {
  const auto f = real_data("example-robot-data/robots/asr_twodof_description/meshes/twodofs/dae/Base2Dof_4040_m.dae");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  const Assembly a = import_ok(f.string(), {}, sink);
  EXPECT_EQ(a.parts.size(), 21u);
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  for (const auto& p : a.parts) {
    const TriMesh W = world_mesh(p);
    lo = lo.cwiseMin(test::box_min(W));
    hi = hi.cwiseMax(test::box_max(W));
  }
  // The file's own (Z-up) axes: SOURCES.md's "ignore-up" box.
  EXPECT_LE((lo - Vec3(0.0011, 0.0001, 0.001)).cwiseAbs().maxCoeff(), 2e-4);
  EXPECT_LE((hi - Vec3(0.0411, 0.2401, 0.201)).cwiseAbs().maxCoeff(), 2e-4);
  EXPECT_FALSE(a.frames.empty());
}

// The largest difference between the box of a link's visual parts and the box of its collision part (m).
double visual_collision_box_gap(const Assembly& a, int* n_compared) {
  double gap = 0.0;
  *n_compared = 0;
  for (const auto& vis : a.parts) {
    if (vis.role != "visual") continue;
    Vec3 vlo = Vec3::Constant(INFINITY), vhi = -vlo;
    for (const auto& p : a.parts)
      if (p.role == "visual" && p.urdf_link == vis.urdf_link) {
        vlo = vlo.cwiseMin(test::box_min(world_mesh(p)));
        vhi = vhi.cwiseMax(test::box_max(world_mesh(p)));
      }
    for (const auto& col : a.parts)
      if (col.role == "collision" && col.urdf_link == vis.urdf_link) {
        const TriMesh W = world_mesh(col);
        gap = std::max({gap, (test::box_min(W) - vlo).cwiseAbs().maxCoeff(), (test::box_max(W) - vhi).cwiseAbs().maxCoeff()});
        ++*n_compared;
      }
  }
  return gap;
}

// UR5: visual DAE (Z-up) and collision STL of each link must coincide in the link frame, and the joints
// are kept with their axes and limits.
TEST(RealData, Ur5VisualMatchesCollisionAndJointsAreKept) {
  const auto f = real_data("example-robot-data/robots/ur_description/urdf/ur5_robot.urdf");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  const Assembly a = import_ok(f.string(), {}, sink);
  EXPECT_EQ(a.frames.size(), 11u);
  int revolute = 0;
  for (const auto& j : a.joints) revolute += j.type == "revolute";
  EXPECT_EQ(revolute, 6);
  const Joint* elbow = nullptr;
  for (const auto& j : a.joints)
    if (j.name == "elbow_joint") elbow = &j;
  ASSERT_TRUE(elbow);
  ASSERT_TRUE(elbow->lower && elbow->upper);
  EXPECT_NEAR(elbow->axis_J.y(), 1.0, 1e-12);
  int compared = 0;
  EXPECT_LE(visual_collision_box_gap(a, &compared), 3e-3);
  EXPECT_GE(compared, 7);
  // Overlapping collision shells: the URDF inertial is used, and said.
  EXPECT_THAT(sink.format_all(), ContainsRegex("upperarm.stl: warning: part 'upper_arm_link/collision': .* closed shells overlap.*<inertial> of URDF link 'upper_arm_link'"));
  // assimp's default (rotating the Z-up DAE files to Y-up) is what breaks it: the boxes then differ by
  // centimetres, so the option that keeps the file's axes is what the match above rests on.
  ImportOptions yup;
  yup.keep_file_axes = false;
  DiagnosticSink sink_yup;
  int compared_yup = 0;
  EXPECT_GT(visual_collision_box_gap(import_ok(f.string(), yup, sink_yup), &compared_yup), 0.02);
  EXPECT_EQ(compared_yup, compared);
}

// UR5 collision meshes are several overlapping closed shells: without the URDF inertials their union is
// integrated, which must lie between the largest shell and the sum of the shells (what summing would give).
TEST(RealData, Ur5OverlappingCollisionShellsGiveTheirUnion) {
  const auto f = real_data("example-robot-data/robots/ur_description/urdf/ur5_robot.urdf");
  RF_REQUIRE_REAL(f);
  ImportOptions opt;
  opt.urdf_geometry = UrdfGeometry::Collision;
  opt.prefer_urdf_inertials = false;
  DiagnosticSink sink;
  const Assembly a = import_ok(f.string(), opt, sink);
  int n_unions = 0;
  for (const Part& p : a.parts) {
    if (p.repair.n_overlapping_shells == 0) continue;
    ++n_unions;
    ASSERT_TRUE(p.mass) << p.name;
    EXPECT_EQ(p.mass->method, "closed polyhedron (union of overlapping shells)") << p.name;
    double sum = 0.0, largest = 0.0;
    for (const auto& sh : p.repair.shells) {
      sum += sh.signed_volume;  // voids count negative
      largest = std::max(largest, sh.signed_volume);
    }
    const double scale3 = std::abs(p.scale.prod());  // shell volumes are in part units
    EXPECT_LT(p.mass->volume, sum * scale3) << p.name;
    EXPECT_GT(p.mass->volume, largest * scale3) << p.name;
  }
  EXPECT_GE(n_unions, 3);
  EXPECT_THAT(sink.format_all(), ContainsRegex("closed shells overlap.*integrated over their union"));
}

TEST(RealData, StepChamberMatchesItsStlTessellation) {
  if (!step_supported()) GTEST_SKIP() << "built without OpenCASCADE";
  const auto step = real_data("Cosserat/examples/python3/tutorial/formation/chiba/data/mesh/CHAMBER20mm.stp");
  const auto stl = real_data("Cosserat/examples/python3/tutorial/formation/chiba/data/mesh/CHAMBER20mm-075mm.stl");
  RF_REQUIRE_REAL(step);
  DiagnosticSink sink;
  const Assembly a = import_ok(step.string(), {}, sink);
  ASSERT_EQ(a.parts.size(), 1u);
  ASSERT_TRUE(a.parts[0].mass);
  EXPECT_NEAR(a.parts[0].mass->volume * 1e9, 1390.3, 1390.3 * 2e-3);  // mm^3
  const Assembly b = import_ok(stl.string(), mm(), sink);
  ASSERT_EQ(b.parts.size(), 1u);
  EXPECT_NEAR(a.parts[0].mass->volume / b.parts[0].mass->volume, 1.0, 5e-3);
  EXPECT_LE((a.parts[0].mass->com_W - b.parts[0].mass->com_W).norm(), 5e-5);
}

TEST(RealData, StepSolidsSharingFacesStayApart) {
  if (!step_supported()) GTEST_SKIP() << "built without OpenCASCADE";
  const auto f = real_data("Cosserat/examples/python3/tutorial/formation/chiba/data/mesh/act23mmwithconnector.stp");
  RF_REQUIRE_REAL(f);
  DiagnosticSink sink;
  const Assembly a = import_ok(f.string(), {}, sink);
  ASSERT_EQ(a.parts.size(), 3u);
  double v = 0;
  for (const auto& p : a.parts) {
    EXPECT_TRUE(p.repair.closed()) << p.name;
    EXPECT_EQ(p.repair.n_non_manifold_edges, 0) << p.name;
    ASSERT_TRUE(p.mass) << p.name;
    v += p.mass->volume;
  }
  EXPECT_NEAR(v * 1e9, 2302.2, 2302.2 * 5e-3);
  ImportOptions fuse;
  fuse.step_fuse_solids = true;
  DiagnosticSink s2;
  const Assembly fused = import_ok(f.string(), fuse, s2);
  ASSERT_EQ(fused.parts.size(), 1u);
  EXPECT_TRUE(fused.parts[0].repair.closed());
}

}  // namespace
}  // namespace rf::importer
