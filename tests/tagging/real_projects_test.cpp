// tests/tagging/real_projects_test.cpp — project files on the real third-party parts in ../shared/data/real
// (SOURCES.md there): a cable-driven soft finger, the PneuNet actuator with its cavity, the STEP chamber, and
// the UR5 with its upper-arm tube made soft. Read from there, never copied; skipped when the folder is absent.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "solver/static_solver.hpp"
#include "tagging/resolve_project.hpp"
#include "tests/test_utils/process.hpp"
#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "tests/test_utils/paths.hpp"

namespace {

namespace fs = std::filesystem;
using rf::DiagnosticSink;
using rf::Vec3;
using ::testing::HasSubstr;

const fs::path kReal = rf::test::real_data("");

#define REQUIRE_REAL(rel) RF_REQUIRE_REAL(kReal / (rel))

struct Solved {
  rf::tagging::ResolvedProject project;
  rf::solver::Model model;
  rf::solver::StaticResult result;
};

// Resolves a project written next to nothing (absolute geometry paths), compiles and solves it statically.
Solved solve_project(const std::string& name, const std::string& yaml) {
  Solved s;
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_real_projects", name);
  std::ofstream(dir / "project.yaml") << yaml;
  DiagnosticSink sink;
  s.project = rf::tagging::resolve_project((dir / "project.yaml").string(), {}, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  if (sink.has_errors()) return s;
  s.model = rf::model::compile_model(s.project.spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  if (sink.has_errors()) return s;
  s.result = rf::solver::solve_static(s.model, rf::model::static_options(s.project.spec.analysis.statics));
  EXPECT_TRUE(s.result.converged) << s.result.message;
  return s;
}

Vec3 point(const Solved& s, const std::string& name) {
  for (const auto& p : s.model.points)
    if (p.name == name) return (s.result.X_WN[p.node] * p.X_NP).p;
  ADD_FAILURE() << "no point " << name;
  return Vec3::Zero();
}
Vec3 point0(const Solved& s, const std::string& name) {
  for (const auto& p : s.model.points)
    if (p.name == name) return (s.model.node_X0[p.node] * p.X_NP).p;
  return Vec3::Zero();
}

const char* const kSilicone = "materials:\n  silicone: {E: 1.0e6, nu: 0.45, density: 1070}\n"
                              "  aluminium: {E: 70e9, nu: 0.33, density: 2700}\n";

// The CableGripper finger (103 mm, base face at x = 0) clamped at its base by a plane selection, a tip force
// down: it bends down, and its cantilever deflection is of the order P L^3 / (3 E I) of its mean section.
TEST(RealProjects, CableGripperFingerClampedAtItsBaseBendsUnderATipForce) {
  const std::string rel = "SoftRobots/examples/tutorials/CableGripper/details/data/mesh/finger.stl";
  REQUIRE_REAL(rel);
  const Solved s = solve_project(
      "cable_finger", "geometry: [{file: " + (kReal / rel).string() + ", unit: mm}]\n" + kSilicone +
                          "parts:\n  - {select: '*', name: finger, role: soft, material: silicone, stations: 21, "
                          "start_near: [0, 0, 0]}\n"
                          "supports:\n  - {part: finger, near_plane: {point: [0, 0, 0], normal: [1, 0, 0], distance: 0.002}}\n"
                          "loads:\n  - {type: force, part: finger, end: end, value: [0, 0, -0.01]}\n");
  ASSERT_TRUE(s.result.converged);
  const Vec3 d = point(s, "finger.end") - point0(s, "finger.end");
  EXPECT_LT(d.z(), -1e-4);
  EXPECT_LT(std::abs(d.y()), 0.1 * std::abs(d.z()));
  // The base station is held (the clamp found it within 2 mm of the plane).
  EXPECT_LT((point(s, "finger.start") - point0(s, "finger.start")).norm(), 1e-12);
}

// The PneuNet: the chamber network is the part's second shell, so its sections have holes; pressure alone is
// enough, the chamber's area and offset come from them, and the actuator curls.
TEST(RealProjects, PneuNetCurlsUnderPressureWithTheChamberFromItsCavity) {
  const std::string rel = "SoftRobots/examples/tutorials/PneunetGripper/details/data/mesh/pneunetCut.stl";
  REQUIRE_REAL(rel);
  const Solved s = solve_project(
      "pneunet", "geometry: [{file: " + (kReal / rel).string() + ", unit: mm}]\n" + kSilicone +
                     "parts:\n  - {select: '*', name: pneunet, role: soft, material: silicone, stations: 31, "
                     "start_near: [0, 15, 0]}\n"
                     "supports:\n  - {part: pneunet, end: start}\n"
                     "loads:\n  - {type: bending_actuation, part: pneunet, pressure: 20e3}\n"
                     "analysis: {type: static, load_steps: 4}\n");
  ASSERT_TRUE(s.result.converged);
  ASSERT_EQ(s.project.spec.loads.size(), 1u);
  const auto& l = s.project.spec.loads[0];
  EXPECT_EQ(l.kind, rf::model::LoadSpec::Kind::ActiveStress);
  EXPECT_GT(l.stress(0), 0.0);                          // p A > 0: a chamber was found
  EXPECT_GT(l.stress.tail<3>().norm(), 1e-4 * l.stress(0));  // and it is off the centerline
  // The cavity spans x = -99 .. -16 mm of the 115 mm part (SOURCES.md): the actuated stations lie inside it.
  const auto& S = s.project.beams[0].second.stations;
  EXPECT_GT(S[l.first_station].X_WS.p.x(), -0.1);
  EXPECT_LT(S[l.last_station].X_WS.p.x(), -0.015);
  // Statically determinate: the tip section turns by the active curvature C^-1 sigma summed over the actuated
  // elements (exact for the helicoidal element when the bending stays in one plane, as here by symmetry).
  Vec3 turn = Vec3::Zero();
  for (int e = l.first_station; e < l.last_station; ++e)
    turn += s.model.elem_length[e] * s.model.elem_stiffness[e].ldlt().solve(l.stress).tail<3>();
  const rf::Mat3 R0 = s.model.node_X0[s.model.points.back().node].R;
  int tip = -1;
  for (const auto& p : s.model.points)
    if (p.name == "pneunet.end") tip = p.node;
  ASSERT_GE(tip, 0);
  const Eigen::AngleAxisd rotation(Eigen::Matrix3d(s.model.node_X0[tip].R.transpose() * s.result.X_WN[tip].R));
  (void)R0;
  EXPECT_GT(turn.norm(), 1e-3);
  EXPECT_NEAR(rotation.angle(), turn.norm(), 0.02 * turn.norm());
}

// The STEP chamber as a rigid aluminium part: OpenCASCADE's tessellation, the mass from its volume (SOURCES.md:
// 1388.2 mm^3 for the Gmsh tessellation of the same STEP), hanging from a pin under gravity.
TEST(RealProjects, StepChamberIsARigidBodyWithItsVolumesMass) {
  const std::string rel = "Cosserat/examples/python3/tutorial/formation/chiba/data/mesh/CHAMBER20mm.stp";
  REQUIRE_REAL(rel);
  const fs::path dir = rf::test::fresh_temp_dir("rodforge_real_projects", "chamber");
  std::ofstream(dir / "project.yaml") << "geometry: [{file: " << (kReal / rel).string() << "}]\n" << kSilicone
                                      << "parts:\n  - {select: '*', name: chamber, role: rigid, material: aluminium}\n"
                                         "supports:\n  - {part: chamber, type: clamp}\n";
  DiagnosticSink sink;
  const auto p = rf::tagging::resolve_project((dir / "project.yaml").string(), {}, sink);
  if (sink.format_all().find("STEP") != std::string::npos && sink.has_errors())
    GTEST_SKIP() << "built without the STEP reader: " << sink.format_all();
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.spec.bodies.size(), 1u);
  EXPECT_NEAR(p.spec.bodies[0].mass, 2700 * 1388.2e-9, 0.01 * 2700 * 1388.2e-9);
}

// The UR5 with its forearm tube made soft: the tube (a visual sub-mesh of the forearm link) becomes a beam, the
// housings at its two ends rigid aluminium bodies fixed to it where they touch, the URDF joints attach to the
// housing at their end, every other link is rigid with its URDF inertial, and servos hold the joints at zero
// under gravity. (The upper-arm tube is too stocky for a beam, 0.28 m over 0.11 m: rodforge says so.)
TEST(RealProjects, Ur5WithASoftForearmSagsUnderGravity) {
  const std::string rel = "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";
  REQUIRE_REAL(rel);
  std::string joints;
  for (const char* j : {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
                        "wrist_3_joint"})
    joints += std::string("  - {name: ") + j + ", motion: {type: constant, value: 0}}\n";
  const Solved s = solve_project(
      "ur5", "geometry: [{file: " + (kReal / rel).string() + ", packages: {example-robot-data: " +
                 (kReal / "example-robot-data").string() + "}}]\n" + kSilicone +
                 "  polymer: {E: 2.0e8, nu: 0.4, density: 1200}\n"
                 "parts:\n"
                 "  - {select: 'forearm_link/visual/Actor1', name: tube, role: soft, material: polymer, stations: 16}\n"
                 "  - {select: 'forearm_link/visual/Actor3', name: fa_proximal, role: rigid, material: aluminium}\n"
                 "  - {select: 'forearm_link/visual/Actor[02]*', name: fa_distal, role: rigid, material: aluminium}\n"
                 "  - {select: base_link, role: ground}\n"
                 "  - {select: '*', role: rigid}\n"
                 "joints:\n" + joints +
                 "  - {name: tube_proximal, type: fixed, a: fa_proximal, b: tube, contact: true}\n"
                 "  - {name: tube_distal, type: fixed, a: tube, b: fa_distal, contact: true}\n"
                 "loads:\n  - {type: gravity, value: [0, 0, -9.81]}\n"
                 "analysis: {type: static, load_steps: 2}\n");
  ASSERT_TRUE(s.result.converged);
  // The URDF's elbow and first wrist joints went to the housings at their ends of the forearm.
  std::map<std::string, std::pair<std::string, std::string>> ab;
  for (const auto& j : s.project.spec.joints) ab[j.name] = {j.a, j.b};
  EXPECT_EQ(ab["elbow_joint"].second, "fa_proximal");
  EXPECT_EQ(ab["wrist_1_joint"].first, "fa_distal");
  EXPECT_EQ(ab["shoulder_pan_joint"].first, "ground");
  // The soft tube's far end (and the wrist with it) drops under the wrist's weight.
  const Vec3 d = point(s, "fa_distal") - point0(s, "fa_distal");
  EXPECT_LT(d.z(), -1e-5);
}

}  // namespace
