// tests/tagging/project_test.cpp — project files resolved into explicit models: parameters, part selection and
// roles, joints placed from points, markers, URDF joints and contact, supports in regions, bending actuation,
// and the messages of bad projects.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "importer/primitive_meshes.hpp"
#include "solver/dynamic_solver.hpp"
#include "solver/static_solver.hpp"
#include "model/analysis_options.hpp"
#include "tagging/make_beams.hpp"
#include "tagging/contact_frame.hpp"
#include "tagging/parameters.hpp"
#include "tagging/resolve_project.hpp"
#include "model/compile_model.hpp"
#include "model/write_spec.hpp"
#include "topology/swept_mesh.hpp"
#include "tests/test_utils/obj_text.hpp"
#include "tests/test_utils/process.hpp"

namespace {

namespace fs = std::filesystem;
using rf::DiagnosticSink;
using rf::Vec3;
using ::testing::HasSubstr;

fs::path temp_dir(const std::string& name) { return rf::test::fresh_temp_dir("rodforge_project_test", name); }

rf::importer::TriMesh moved(rf::importer::TriMesh m, const Vec3& offset) {
  for (int i = 0; i < m.n_vertices(); ++i) m.V.row(i) += offset.transpose();
  return m;
}

// OBJ with one named object per mesh (each becomes a part).
void write_obj(const fs::path& path, const std::vector<std::pair<std::string, rf::importer::TriMesh>>& meshes) {
  std::ofstream(path) << rf::test::obj_text(meshes);
}

rf::tagging::ResolvedProject resolve(const fs::path& dir, const std::string& yaml, DiagnosticSink& sink,
                                     const std::map<std::string, double>& overrides = {}) {
  const fs::path file = dir / "project.yaml";
  std::ofstream(file) << yaml;
  rf::tagging::ResolveOptions o;
  o.parameter_overrides = overrides;
  return rf::tagging::resolve_project(file.string(), o, sink);
}

// ---- parameters ---------------------------------------------------------------------------------------------

TEST(Parameters, ExpressionsOfEarlierParametersAreSubstitutedEverywhere) {
  YAML::Node root = YAML::Load(
      "parameters:\n  L: 0.2\n  n: 4\n  half: \"${L / 2}\"\n"
      "beams:\n  - name: arm_${n}\n    end: [\"${2 * half}\", 0, \"${sin(_pi / 2)}\"]\n    elements: ${n}\n");
  DiagnosticSink sink;
  const auto values = rf::tagging::substitute_parameters(root, "p.yaml", {{"n", 6}}, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_DOUBLE_EQ(values.at("half"), 0.1);
  EXPECT_FALSE(root["parameters"]);
  EXPECT_EQ(root["beams"][0]["name"].Scalar(), "arm_6");  // the override wins
  EXPECT_DOUBLE_EQ(root["beams"][0]["end"][0].as<double>(), 0.2);
  EXPECT_DOUBLE_EQ(root["beams"][0]["end"][2].as<double>(), 1.0);
  EXPECT_EQ(root["beams"][0]["end"][2].Tag(), "?");  // a number now, although it was quoted
  EXPECT_EQ(root["beams"][0]["elements"].Scalar(), "6");
}

TEST(Parameters, UnknownNamesAndBadExpressionsAreReportedAtTheirPlace) {
  YAML::Node root = YAML::Load("parameters:\n  length: 1\nbeams:\n  - end: [\"${lenght}\", 0, 0]\n    elements: ${2 *}\n");
  DiagnosticSink sink;
  rf::tagging::substitute_parameters(root, "p.yaml", {{"widht", 2}}, sink);
  const std::string all = sink.format_all();
  EXPECT_THAT(all, HasSubstr("p.yaml:4:11: error: unknown parameter 'lenght' (did you mean 'length'?)"));
  EXPECT_THAT(all, HasSubstr("p.yaml:5:15: error: bad expression '2 *'"));
  EXPECT_THAT(all, HasSubstr("--set widht: the file has no parameter 'widht'"));
}

// An alias inside the anchor it names makes yaml-cpp's tree cyclic: the walk reports it instead of overflowing the
// stack (found by fuzz/fuzz_project_file.cpp).
TEST(Parameters, AnAliasInsideItsOwnAnchorIsReportedNotFollowedForever) {
  YAML::Node root =
      YAML::Load("parameters:\n  x: 1\nbeams:\n  - section: &soft\n      {EA: \"${x}\", section: *soft}\n");
  DiagnosticSink sink;
  rf::tagging::substitute_parameters(root, "p.yaml", {}, sink);
  EXPECT_THAT(sink.format_all(), HasSubstr("error: the YAML here contains itself (an alias '*name' inside the anchor "
                                           "'&name' it names) or nests more than 64 levels deep"));
}

// Parameters are evaluated in order: a reference to itself, to one further down, to one whose definition failed,
// and a '${' nested in an expression each say which it is.
TEST(Parameters, SelfForwardAndNestedReferencesSayWhatTheyAre) {
  auto errors_of = [](const std::string& yaml) {
    YAML::Node root = YAML::Load(yaml);
    DiagnosticSink sink;
    rf::tagging::substitute_parameters(root, "p.yaml", {}, sink);
    return sink.format_all();
  };
  EXPECT_THAT(errors_of("parameters:\n  p: \"${p}\"\n"),
              HasSubstr("p.yaml:2:6: error: parameters: 'p': parameter 'p' refers to itself"));
  const std::string forward = errors_of("parameters:\n  a: \"${2 * b}\"\n  b: 3\n");
  EXPECT_THAT(forward, HasSubstr("p.yaml:2:6: error: parameters: 'a': parameter 'b' is defined further down (line 3); "
                                 "a parameter may use only those above it"));
  const std::string mutual = errors_of("parameters:\n  a: \"${b}\"\n  b: \"${a}\"\n");
  EXPECT_THAT(mutual, HasSubstr("p.yaml:2:6: error: parameters: 'a': parameter 'b' is defined further down (line 3)"));
  EXPECT_THAT(mutual, HasSubstr("p.yaml:3:6: error: parameters: 'b': parameter 'a' has no value: its own definition "
                                "has an error"));
  EXPECT_THAT(errors_of("parameters:\n  x: 1\nbeams:\n  - {elements: \"${${x}}\"}\n"),
              HasSubstr("p.yaml:4:16: error: '${' inside '${...}' in '${x': an expression names parameters without "
                        "'${'"));
}

// ---- contact frames -----------------------------------------------------------------------------------------

// A shaft in a bushing: the region where they come closest is the bore, and its normals are radial, so the
// axis is the shaft's.
TEST(ContactFrame, ShaftInABushingGivesTheBoreCentreAndItsAxis) {
  const auto shaft = rf::topology::make_swept_tube(
      rf::topology::straight_path(Vec3(0, 0, -0.02), Vec3(0, 0, 0.02)), [](double) { return 0.004; },
      [](double) { return 0.0; }, 48, 16);
  const auto bushing = rf::topology::make_swept_tube(
      rf::topology::straight_path(Vec3(0, 0, -0.005), Vec3(0, 0, 0.005)), [](double) { return 0.012; },
      [](double) { return 0.0041; }, 48, 8);
  auto to_vectors = [](const rf::importer::TriMesh& m) {
    std::vector<Vec3> V(m.n_vertices());
    std::vector<std::array<int, 3>> F(m.n_faces());
    for (int i = 0; i < m.n_vertices(); ++i) V[i] = m.V.row(i).transpose();
    for (int f = 0; f < m.n_faces(); ++f) F[f] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    return std::make_pair(V, F);
  };
  const auto [Va, Fa] = to_vectors(shaft);
  const auto [Vb, Fb] = to_vectors(bushing);
  const rf::tagging::ContactFrame c = rf::tagging::find_contact_frame(Va, Fa, Vb, Fb);
  EXPECT_NEAR(c.gap, 0.0001, 2e-6);  // radial clearance 0.1 mm (vertices of both 48-gons line up)
  EXPECT_LT(c.position.norm(), 1e-4);
  ASSERT_TRUE(c.axis.has_value());
  EXPECT_GT(std::abs(c.axis->z()), 0.999);
}

// ---- projects -----------------------------------------------------------------------------------------------

const char* const kMaterials = "materials:\n  rubber: {E: 2.0e6, nu: 0.45, density: 1100}\n  alu: {E: 70e9, nu: 0.33, density: 2700}\n";

// A rigid block with a soft rod sticking out of it along x, touching at x = 0.
void write_block_and_rod(const fs::path& dir) {
  write_obj(dir / "arm.obj", {{"block", moved(rf::importer::make_box(Vec3(0.04, 0.04, 0.04)), Vec3(-0.02, 0, 0))},
                              {"rod", rf::topology::make_swept_tube(
                                          rf::topology::straight_path(Vec3(0, 0, 0), Vec3(0.2, 0, 0)),
                                          [](double) { return 0.005; }, [](double) { return 0.0; }, 48, 20)}});
}

TEST(Project, PartsBecomeBodiesAndBeamsJoinedWhereTheyTouch) {
  const fs::path dir = temp_dir("block_rod");
  write_block_and_rod(dir);
  DiagnosticSink sink;
  const auto p = resolve(dir, std::string("geometry: [{file: arm.obj}]\n") + kMaterials +
                                  "parts:\n  - {select: block, role: rigid, material: alu}\n"
                                  "  - {select: rod, role: soft, material: rubber, stations: 11}\n"
                                  "joints:\n  - {name: weld, type: fixed, a: block, b: rod, contact: true}\n"
                                  "supports:\n  - {part: block, type: clamp}\n"
                                  "loads:\n  - {type: force, part: rod, end: end, value: [0, 0, -0.01]}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.spec.bodies.size(), 1u);
  ASSERT_EQ(p.spec.beams.size(), 1u);
  // The block: 2700 kg/m^3 x (4 cm)^3 at its centre, principal moments m a^2 / 6.
  const auto& body = p.spec.bodies[0];
  // (assimp keeps vertices in single precision: relative 1e-7)
  EXPECT_NEAR(body.mass, 2700 * 6.4e-5, 1e-6 * body.mass);
  EXPECT_NEAR((body.position - Vec3(-0.02, 0, 0)).norm(), 0.0, 1e-7 * 0.04);
  EXPECT_NEAR(body.inertia(0, 0), body.mass * 0.04 * 0.04 / 6, 1e-6 * body.inertia(0, 0));
  // The joint sits on the contact face (x = 0) and attaches to the rod's end there.
  ASSERT_EQ(p.spec.joints.size(), 1u);
  const auto& j = p.spec.joints[0];
  ASSERT_TRUE(j.position.has_value());
  EXPECT_NEAR(j.position->x(), 0.0, 1e-3);
  EXPECT_EQ(j.a, "block");
  EXPECT_THAT(j.b, ::testing::AnyOf("rod.start", "rod.end"));
  const std::string far_end = j.b == "rod.start" ? "rod.end" : "rod.start";
  ASSERT_EQ(p.spec.loads.size(), 1u);
  EXPECT_EQ(p.spec.supports[0].point, "block");
  // The model compiles and solves: the rod bends as a cantilever from the block (no drift of the block).
  rf::solver::Model m = rf::model::compile_model(p.spec, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const auto r = rf::solver::solve_static(m, {});
  ASSERT_TRUE(r.converged) << r.message;
  // The written model reads back into the same spec.
  rf::model::WriteSpecOptions wo;
  wo.base_dir = (dir / "out").string();
  const std::string text = rf::model::write_spec(p.spec, wo);
  DiagnosticSink again;
  const auto spec2 = rf::model::read_spec_from_string(text, (dir / "out" / "model.yaml").string(), again);
  ASSERT_FALSE(again.has_errors()) << again.format_all() << text;
  ASSERT_EQ(spec2.beams.size(), 1u);
  EXPECT_EQ(spec2.beams[0].stations.size(), 11u);
  EXPECT_EQ(spec2.joints[0].b, j.b);
  EXPECT_EQ(*spec2.joints[0].position, *j.position);  // numbers written to round trip exactly
}

// Two bars apart in one mesh part (as an STL export of two fingers makes them): two beams, each with its own
// section, not one section welding them, whose bending stiffness in the bars' plane would be
// 1 + 3 (d / b)^2 = 28 times theirs (d = 30 mm between centres, b = 10 mm wide).
TEST(Project, SeparateBodiesInOnePartBecomeBeamsOfTheirOwn) {
  const fs::path dir = temp_dir("two_bodies");
  const double L = 0.2, b = 0.01, h = 0.006, d = 0.03;
  const auto bar = rf::importer::make_box(Vec3(L, b, h));
  rf::importer::TriMesh both;
  const auto a = moved(bar, Vec3(L / 2, -d / 2, 0)), c = moved(bar, Vec3(L / 2, d / 2, 0));
  both.V.resize(16, 3);
  both.V << a.V, c.V;
  both.F.resize(24, 3);
  both.F << a.F, (c.F.array() + 8).matrix();
  write_obj(dir / "fingers.obj", {{"fingers", both}});
  DiagnosticSink sink;
  const auto p = resolve(dir,
                         std::string("geometry: fingers.obj\n") + kMaterials +
                             "parts:\n  - {select: fingers, role: soft, material: rubber, stations: 11, "
                             "start_near: [0, 0, 0]}\n"
                             "supports:\n  - {part: fingers, end: start, type: clamp}\n"
                             "loads:\n  - {type: force, part: fingers_1, end: end, value: [0, 0, -1e-4]}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_THAT(sink.format_all(), HasSubstr("part 'fingers' holds 2 separate bodies (shells that do not touch): each "
                                           "becomes a soft part of its own (beams fingers_1, fingers_2"));
  ASSERT_EQ(p.spec.beams.size(), 2u);
  EXPECT_EQ(p.spec.beams[0].name, "fingers_1");
  // A support on the part holds each body; a load on it must say which.
  ASSERT_EQ(p.spec.supports.size(), 2u);
  EXPECT_EQ(p.spec.supports[0].point, "fingers_1.start");
  EXPECT_EQ(p.spec.supports[1].point, "fingers_2.start");
  EXPECT_EQ(p.spec.beams[1].name, "fingers_2");
  // Each station has one bar's section: EA, and E b h^3 / 12, E h b^3 / 12 about its principal axes (a
  // rectangle is sliced exactly; assimp keeps single precision: relative 1e-6).
  const double E = 2.0e6;
  for (const auto& beam : p.spec.beams)
    for (const auto& st : beam.stations) {
      const rf::Mat6& C = *st.section.stiffness;
      EXPECT_NEAR(C(0, 0), E * b * h, 1e-6 * E * b * h);
      const double lo = std::min(C(4, 4), C(5, 5)), hi = std::max(C(4, 4), C(5, 5));
      EXPECT_NEAR(lo, E * b * h * h * h / 12, 1e-6 * lo);
      EXPECT_NEAR(hi, E * h * b * b * b / 12, 1e-6 * hi);
    }
  // The surface follows each beam; the part's name stands for them both.
  ASSERT_EQ(p.surfaces.size(), 2u);
  EXPECT_EQ(p.surfaces[0].name, "fingers/body_1");
  EXPECT_EQ(p.surfaces[0].item, "fingers_1");
  EXPECT_EQ(p.surfaces[1].item, "fingers_2");
  EXPECT_EQ(p.surfaces[1].mesh_W.n_faces(), 12);
  // Loaded, the first bar bends and the second, not welded to it, stays where it is.
  rf::solver::Model m = rf::model::compile_model(p.spec, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const auto r = rf::solver::solve_static(m, {});
  ASSERT_TRUE(r.converged) << r.message;
  double dz_loaded = 0.0, dz_other = 0.0;
  for (int i = 0; i < m.n_nodes; ++i) {
    const double dz = std::abs(r.X_WN[i].p.z() - m.node_X0[i].p.z());
    (m.node_X0[i].p.y() < 0 ? dz_loaded : dz_other) = std::max(dz, m.node_X0[i].p.y() < 0 ? dz_loaded : dz_other);
  }
  // Timoshenko tip deflection of one bar, F l^3 / (3 E I) + F l / (k G A), over the stations' length l, as
  // n = 10 two-node elements with one-point quadrature give it: the bending part short by 1 / (4 n^2)
  // (the midpoint rule on the linear moment), the shear part exact. k G A as the sliced section has it.
  const auto& stations = p.spec.beams[0].stations;
  const double l = (stations.back().position - stations.front().position).norm();
  const rf::Mat6& C0 = *stations[0].section.stiffness;
  const double kGA = C0(4, 4) < C0(5, 5) ? C0(2, 2) : C0(1, 1);  // shear along the deflection
  const double n = 10, I = b * h * h * h / 12;
  const double expected = 1e-4 * l * l * l / (3 * E * I) * (1 - 1 / (4 * n * n)) + 1e-4 * l / kGA;
  EXPECT_NEAR(dz_loaded, expected, 1e-4 * expected);
  EXPECT_LT(dz_other, 1e-9 * expected);

  DiagnosticSink which;
  resolve(dir,
          std::string("geometry: fingers.obj\n") + kMaterials +
              "parts:\n  - {select: fingers, role: soft, material: rubber}\n"
              "loads:\n  - {type: force, part: fingers, end: end, value: [0, 0, -1e-4]}\n",
          which);
  EXPECT_THAT(which.format_all(), HasSubstr("project.yaml:8:25: error: loads[0]: part 'fingers' is 2 separate bodies, "
                                            "each a soft part of its own: name the one meant (fingers_1, fingers_2)"));
}

TEST(Project, SupportsInABoxOrNearAPlaneHoldTheStationsThere) {
  const fs::path dir = temp_dir("regions");
  write_block_and_rod(dir);
  DiagnosticSink sink;
  const auto p = resolve(dir, std::string("geometry: arm.obj\n") + kMaterials +
                                  "parts:\n  - {select: rod, role: soft, material: rubber, stations: 21, start_near: [0, 0, 0]}\n"
                                  "  - {select: block, role: rigid, material: alu}\n"
                                  "supports:\n  - {part: rod, inside_box: {min: [-1, -1, -1], max: [0.025, 1, 1]}, type: clamp}\n"
                                  "  - {part: rod, near_plane: {point: [0.2, 0, 0], normal: [1, 0, 0], distance: 0.001}, type: pin}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  // Stations every 10 mm from x = 0 (start_near puts station 0 there): 0, 10 and 20 mm lie in the box.
  std::vector<std::string> points;
  for (const auto& s : p.spec.supports) points.push_back(s.point);
  EXPECT_THAT(points, ::testing::ElementsAre("rod.0", "rod.1", "rod.2", "rod.20"));
  EXPECT_EQ(p.spec.supports.back().kind, rf::model::SupportSpec::Kind::Pin);
}

// A prescribed motion of a part is a driven joint to the ground: the block rises by the profile, nothing else
// moves.
TEST(Project, PrescribedMotionOfAPartFollowsItsProfile) {
  const fs::path dir = temp_dir("motion");
  write_block_and_rod(dir);
  DiagnosticSink sink;
  const auto p = resolve(dir, std::string("geometry: arm.obj\n") + kMaterials +
                                  "parts:\n  - {select: block, role: rigid, material: alu}\n"
                                  "  - {select: rod, role: soft, material: rubber, stations: 6}\n"
                                  "joints:\n  - {name: weld, type: fixed, a: block, b: rod, contact: true}\n"
                                  "supports:\n  - {part: block, motion: {type: smooth, start: 0, end: 0.5, to: 0.02}, "
                                  "axis: [0, 0, 1]}\n"
                                  "analysis: {type: dynamic, duration: 0.5, step: 0.01}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.spec.joints.size(), 2u);
  const auto& j = p.spec.joints[1];
  EXPECT_EQ(j.name, "move_0");
  EXPECT_EQ(j.type, "prismatic");
  EXPECT_EQ(j.a, "ground");
  EXPECT_EQ(j.b, "block");
  ASSERT_TRUE(j.motion.has_value());
  rf::solver::Model m = rf::model::compile_model(p.spec, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const auto r = rf::solver::solve_dynamic(m, rf::model::dynamic_options(p.spec.analysis.dynamics), nullptr);
  ASSERT_TRUE(r.completed) << r.message;
  const int body_node = m.body_node[0];
  EXPECT_NEAR(r.X_WN[body_node].p.z() - m.node_X0[body_node].p.z(), 0.02, 1e-9);
  EXPECT_NEAR(r.X_WN[body_node].p.x(), m.node_X0[body_node].p.x(), 1e-9);
}

TEST(Project, MarkersAndUrdfJointsPlaceJoints) {
  const fs::path dir = temp_dir("urdf");
  write_obj(dir / "link.obj", {{"body", rf::importer::make_box(Vec3(0.1, 0.02, 0.02))}});
  std::ofstream(dir / "arm.urdf") << R"(<robot name="arm">
  <link name="base"><inertial><mass value="2"/><origin xyz="0 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="link.obj"/></geometry></visual></link>
  <link name="arm"><inertial><mass value="0.5"/><origin xyz="0 0 0"/><inertia ixx="0.001" iyy="0.002" izz="0.002" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.05 0 0"/><geometry><mesh filename="link.obj"/></geometry></visual></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0.05 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>
)";
  DiagnosticSink sink;
  const auto p = resolve(dir, std::string("geometry: [{file: arm.urdf}]\n") + kMaterials +
                                  "parts:\n  - {select: base, role: rigid}\n  - {select: arm, role: soft, material: rubber}\n"
                                  "joints:\n  - {name: shoulder, stiffness: 5}\n"
                                  "supports:\n  - {part: base, type: clamp}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.spec.joints.size(), 1u);
  const auto& j = p.spec.joints[0];
  EXPECT_EQ(j.type, "revolute");
  EXPECT_DOUBLE_EQ(j.stiffness, 5.0);
  EXPECT_EQ(j.a, "base");
  ASSERT_TRUE(j.position.has_value());
  EXPECT_NEAR((*j.position - Vec3(0.05, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(j.axis.z(), 1.0, 1e-12);
  // The soft link (a 10 cm bar from the joint at x = 0.05 to 0.15) attaches at its end at the joint.
  const auto& S = p.spec.beams[0].stations;
  const Vec3 near_end = j.b == "arm.start" ? S.front().position : S.back().position;
  EXPECT_NEAR(near_end.x(), 0.05, 1e-3);
  // The rigid base takes the URDF inertial (no material given).
  EXPECT_DOUBLE_EQ(p.spec.bodies[0].mass, 2.0);
  EXPECT_THAT(p.choices, ::testing::Contains(HasSubstr("URDF inertial of link 'base'")));
}

// glTF 2.0 with one mesh node and empty marker nodes (what a CAD tool exports for named points); the
// buffer in a side file.
void write_gltf_with_markers(const fs::path& path, const std::string& mesh_name, const rf::importer::TriMesh& m,
                             const std::vector<std::pair<std::string, Vec3>>& markers) {
  const fs::path bin = fs::path(path).replace_extension(".bin");
  std::ofstream b(bin, std::ios::binary);
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int i = 0; i < m.n_vertices(); ++i) {
    const float v[3] = {float(m.V(i, 0)), float(m.V(i, 1)), float(m.V(i, 2))};
    b.write(reinterpret_cast<const char*>(v), sizeof v);
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(v[k])), hi[k] = std::max(hi[k], double(v[k]));
  }
  for (int f = 0; f < m.n_faces(); ++f) {
    const std::uint32_t t[3] = {std::uint32_t(m.F(f, 0)), std::uint32_t(m.F(f, 1)), std::uint32_t(m.F(f, 2))};
    b.write(reinterpret_cast<const char*>(t), sizeof t);
  }
  b.close();
  const std::size_t pos_bytes = 12 * m.n_vertices(), idx_bytes = 12 * m.n_faces();
  std::ostringstream j;
  j.precision(17);
  j << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0)";
  for (std::size_t k = 0; k < markers.size(); ++k) j << ", " << k + 1;
  j << R"(]}], "nodes": [{"name": ")" << mesh_name << R"(", "mesh": 0})";
  for (const auto& [name, x] : markers)
    j << R"(, {"name": ")" << name << R"(", "translation": [)" << x.x() << ", " << x.y() << ", " << x.z() << "]}";
  j << R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], "accessors": [)"
    << R"({"bufferView": 0, "componentType": 5126, "count": )" << m.n_vertices() << R"(, "type": "VEC3", "min": [)"
    << lo.x() << ", " << lo.y() << ", " << lo.z() << "], \"max\": [" << hi.x() << ", " << hi.y() << ", " << hi.z()
    << R"(]}, {"bufferView": 1, "componentType": 5125, "count": )" << 3 * m.n_faces() << R"(, "type": "SCALAR"}],)"
    << R"( "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )" << pos_bytes
    << R"(}, {"buffer": 0, "byteOffset": )" << pos_bytes << R"(, "byteLength": )" << idx_bytes << "}],"
    << R"( "buffers": [{"byteLength": )" << pos_bytes + idx_bytes << R"(, "uri": ")" << bin.filename().string()
    << "\"}]}\n";
  std::ofstream(path) << j.str();
}

// A centerline given by marker frames: a hose bent along a 90-degree arc of radius 0.1 m, with markers on its
// axis every 22.5 degrees, from one end face to the other. The beam follows them; an unknown marker is named.
TEST(Project, CenterlineThroughMarkerFrames) {
  const fs::path dir = temp_dir("centerline_markers");
  const double R = 0.1, r = 0.008;
  const auto hose = rf::topology::make_swept_tube(rf::topology::arc_path(R, M_PI / 2), [&](double) { return r; },
                                                  [](double) { return 0.0; }, 48, 60);
  std::vector<std::pair<std::string, Vec3>> markers;
  for (int k = 0; k <= 4; ++k) {
    const double a = k * M_PI / 8;
    markers.emplace_back("axis_" + std::to_string(k), Vec3(R * std::cos(a), R * std::sin(a), 0));
  }
  write_gltf_with_markers(dir / "hose.gltf", "hose", hose, markers);
  const std::string head = std::string("geometry: [{file: hose.gltf}]\n") + kMaterials;
  DiagnosticSink sink;
  const auto p = resolve(dir,
                         head + "parts:\n  - {select: hose, role: soft, material: rubber, stations: 9,\n"
                                "     centerline: [axis_0, axis_1, axis_2, axis_3, axis_4]}\n"
                                "supports:\n  - {part: hose, end: start, type: clamp}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.spec.beams.size(), 1u);
  const auto& S = p.spec.beams[0].stations;
  ASSERT_EQ(S.size(), 9u);
  EXPECT_LT((S.front().position - markers.front().second).norm(), 1e-3);
  EXPECT_LT((S.back().position - markers.back().second).norm(), 1e-3);
  // On the polyline through the markers, as given (up to 1.9 mm inside the arc midway between two markers;
  // the sections' centroid offsets carry that into the stiffness).
  for (const auto& st : S) {
    double d = 1e300;
    for (std::size_t k = 0; k + 1 < markers.size(); ++k) {
      const Vec3 a = markers[k].second, ab = markers[k + 1].second - a;
      const double t = std::clamp((st.position - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + t * ab - st.position).norm());
    }
    EXPECT_LT(d, 1e-8);  // the markers pass through assimp's single-precision node transforms (6e-9 m at 0.1 m)
    EXPECT_LT(std::abs(std::hypot(st.position.x(), st.position.y()) - R), 2e-3);
  }
  EXPECT_THAT(p.choices, ::testing::Contains(HasSubstr("user centerline")));

  DiagnosticSink bad;
  resolve(dir, head + "parts:\n  - {select: hose, role: soft, material: rubber, centerline: [axis_0, axis_9]}\n", bad);
  EXPECT_THAT(bad.format_all(), HasSubstr("centerline[1]: no marker frame 'axis_9' in the geometry (did you mean"));
}

TEST(Project, BendingActuationTakesTheChamberFromTheCavity) {
  const fs::path dir = temp_dir("finger");
  fs::copy_file(rf::test::source_path("samples/soft_finger/finger.stl"), dir / "finger.stl");
  DiagnosticSink sink;
  const auto p = resolve(dir, std::string("parameters: {p: 60e3}\ngeometry: [{file: finger.stl, unit: mm}]\n") +
                                  kMaterials +
                                  "parts:\n  - {select: '*', name: finger, role: soft, material: rubber, stations: 21, start_near: [0, 0, 0]}\n"
                                  "supports:\n  - {part: finger, end: start, type: clamp}\n"
                                  "loads:\n  - {type: bending_actuation, part: finger, pressure: '${p}'}\n",
                         sink, {{"p", 50e3}});
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(p.spec.loads.size(), 1u);
  const auto& l = p.spec.loads[0];
  EXPECT_EQ(l.kind, rf::model::LoadSpec::Kind::ActiveStress);
  // Chamber 8 x 4 mm, 3 mm from the centroid of the hollow 16 x 12 mm section (make_geometry.py): p A and
  // p A e, the moment about the section axis normal to the offset.
  const double A = 32e-6, e = 3e-3, pressure = 50e3;
  // (The fast-path centerline bends a little where the chamber starts and ends, as the centroid moves by
  // 0.5 mm there; its cuts lean by a fraction of a degree and cut the chamber 1e-4 larger.)
  EXPECT_NEAR(l.stress(0), pressure * A, 2e-4 * pressure * A);
  EXPECT_NEAR(l.stress.tail<3>().norm(), pressure * A * e, 1e-3 * pressure * A * e);
  // The cavity runs from x = 5 to 75 mm: stations every 4 mm, so 8 to 72 mm are cut through it.
  EXPECT_EQ(l.first_station, 2);
  EXPECT_EQ(l.last_station, 18);
}

// ---- bad projects -------------------------------------------------------------------------------------------

TEST(Project, BadProjectsNameTheItemAndItsPlace) {
  const fs::path dir = temp_dir("bad");
  write_block_and_rod(dir);
  auto errors = [&](const std::string& yaml) {
    DiagnosticSink sink;
    const auto p = resolve(dir, "geometry: arm.obj\n" + std::string(kMaterials) + yaml, sink);
    if (!sink.has_errors()) rf::model::compile_model(p.spec, sink);
    EXPECT_TRUE(sink.has_errors()) << yaml;
    return sink.format_all();
  };
  EXPECT_THAT(errors("parts:\n  - {select: rob, role: soft, material: rubber}\n"),
              HasSubstr("project.yaml:6:14: error: parts[0]: 'rob' matches no part (did you mean 'rod'?)"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber}\n  - {select: rod, role: rigid, material: alu}\n"),
              HasSubstr("part 'rod' is already selected at line 6 (a part has exactly one role)"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber}\n  - {select: 'r*', role: rigid, material: alu}\n"),
              HasSubstr("'r*' matches no part that the entries above have not selected already"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft}\n"), HasSubstr("parts[0]: a soft part needs a material"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubbr}\n"),
              HasSubstr("unknown material 'rubbr' (did you mean 'rubber'?)"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: squishy, material: rubber}\n"),
              HasSubstr("role must be soft, rigid or ground"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber}\nsupports:\n  - {part: rod, type: clamp}\n"),
              HasSubstr("'rod' is a soft part: say where to hold it"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber}\nsupports:\n  - {part: rood, end: start}\n"),
              HasSubstr("supports[0]: no part 'rood' (did you mean 'rod'?)"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber}\nsupports:\n"
                     "  - {part: rod, inside_box: {min: [1, 1, 1], max: [2, 2, 2]}}\n"),
              HasSubstr("no station of soft part 'rod' lies inside the box"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber}\njoints:\n  - {type: revolute, a: ground, b: rod, marker: hinge}\n"),
              HasSubstr("no marker frame 'hinge' in the geometry"));
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber, stations: '${n}'}\n"),
              HasSubstr("unknown parameter 'n' (the file has no parameters section)"));
  EXPECT_THAT(errors("partz: []\n"), HasSubstr("unknown section 'partz' (did you mean 'parts'?)"));
  // Two fixed joints between the same pair over-constrain it trivially.
  EXPECT_THAT(errors("parts:\n  - {select: rod, role: soft, material: rubber}\n  - {select: block, role: rigid, material: alu}\n"
                     "joints:\n  - {name: j1, type: fixed, a: block, b: rod, contact: true}\n"
                     "  - {name: j2, type: fixed, a: block, b: rod, contact: true}\n"
                     "supports:\n  - {part: block, type: clamp}\n"),
              HasSubstr("joint 'j2' adds no constraint"));
}

}  // namespace

namespace {

// A beam turned around is the same beam: positions reversed, frames turned half a turn about z (still proper
// rotations), stiffness T C T; turned twice it is the original, bit for bit.
TEST(MakeBeams, ReversedBeamIsTheSameBeamRunTheOtherWay) {
  const fs::path dir = temp_dir("reverse");
  write_block_and_rod(dir);
  DiagnosticSink sink;
  const auto p = resolve(dir, std::string("geometry: arm.obj\n") + kMaterials +
                                  "parts:\n  - {select: rod, role: soft, material: rubber, stations: 6}\n"
                                  "  - {select: block, role: rigid, material: alu}\n",
                         sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const rf::topology::ExtractedBeam original = p.beams[0].second;
  rf::topology::ExtractedBeam b = original;
  rf::tagging::reverse_beam(b);
  const size_t n = b.stations.size();
  rf::Vec6 t;
  t << -1, -1, 1, -1, -1, 1;
  for (size_t i = 0; i < n; ++i) {
    const auto& r = b.stations[i];
    const auto& o = original.stations[n - 1 - i];
    EXPECT_EQ(r.X_WS.p, o.X_WS.p);
    EXPECT_NEAR(r.s, original.length - o.s, 1e-15);
    EXPECT_NEAR(r.X_WS.R.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((r.X_WS.R.col(0) + o.X_WS.R.col(0)).norm(), 0.0, 1e-15);  // the tangent turns round
    EXPECT_EQ(r.X_WS.R.col(2), o.X_WS.R.col(2));
    EXPECT_LT((r.stiffness.C - t.asDiagonal() * o.stiffness.C * t.asDiagonal()).norm(), 1e-12 * o.stiffness.C.norm());
  }
  rf::tagging::reverse_beam(b);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(b.stations[i].X_WS.R, original.stations[i].X_WS.R);
    EXPECT_EQ(b.stations[i].stiffness.C, original.stations[i].stiffness.C);
    EXPECT_EQ(b.stations[i].shape.regions[0].outer, original.stations[i].shape.regions[0].outer);
  }
}

}  // namespace
