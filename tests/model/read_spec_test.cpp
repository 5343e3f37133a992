// tests/model/read_spec_test.cpp — the strict model-file reader (stage 3 input): every field of a valid
// model, unknown and missing keys, files and documents, and input that must never crash it.
// The YAML texts start with a newline, so their first line is line 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "model/spec.hpp"
#include "tests/model/read_spec_test_util.hpp"
#include "tests/test_utils/process.hpp"

namespace rf::model {
namespace {

using namespace read_spec_testing;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Every section of a model and every form of a beam; the ReadsCompleteModel tests check it part by part.
constexpr char kCompleteModel[] = R"(
title: Two-arm test model
materials:
  steel:
    E: 2.1e11
    nu: 0.3
    density: 7850
  rubber:
    E: 1.0e7
    G: 3.4e6
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1.5, 0, 0]
    elements: 10
    z_axis: [0, 1, 1]
    section:
      EA: 1.0e7
      GA2: 5.0e6
      GA3: 4.0e6
      GJ: 200
      EI2: 150
      EI3: 120.5
      mass_per_length: 2.5
      rotary_inertia: [1.0e-4, 5.0e-5, 6.0e-5]
  - name: link
    start: arm.end
    end: [1.5, 1.0, 0]
    elements: 4
    section:
      material: steel
      shape: {type: tube, outer_radius: 0.02, inner_radius: 0.015}
  - name: hoop
    start: [1.5, 1.0, 0]
    arc:
      center: [1.5, 0.5, 0]
      axis: [0, 0, 2]
      angle_deg: -90
    elements: 8
    section:
      material: rubber
      shape: {type: rectangle, width: 0.01, height: 0.02}
  - name: wire
    points: [[0, 0, 1], [0.5, 0, 1], [0.5, 0.5, 1]]
    elements: 6
    section:
      stiffness:
        - [1.0e6, 0, 0, 0, 0, 10]
        - [0, 5.0e5, 0, 0, 0, 0]
        - [0, 0, 5.0e5, 0, 0, 0]
        - [0, 0, 0, 2.0, 0, 0]
        - [0, 0, 0, 0, 3.0, 0]
        - [10, 0, 0, 0, 0, 3.0]
  - name: rod
    start: hub
    end: [0, 0, -1]
    elements: 1
    section: {material: steel, shape: {type: circle, radius: 0.01}}
rigid_bodies:
  - name: hub
    mass: 2.5
    inertia: [0.1, 0.2, 0.25]
    position: [0, 0, 0.5]
    orientation: [1, 1, 0, 0]
    attached_to: wire.start
  - name: tip_mass
    mass: 0.1
    inertia: [[1.0e-3, 1.0e-5, 0], [1.0e-5, 2.0e-3, 0], [0, 0, 2.5e-3]]
supports:
  - point: arm.start
  - point: rod.end
    type: pin
loads:
  - type: force
    point: arm.end
    value: [0, 0, -10]
    follower: true
  - type: moment
    point: hub
    value: [0, 1, 0]
  - type: gravity
    value: [0, 0, -9.81]
  - type: distributed_force
    beam: wire
    value: [0, 1.5, 0]
  - type: distributed_moment
    beam: link
    value: [0.1, 0, 0]
analysis:
  type: static
  load_steps: 5
  max_load_steps: 200
  min_step: 1.0e-4
  max_iterations: 30
  residual_tolerance: 1.0e-9
  increment_tolerance: 1.0e-8
outputs:
  points: [arm.end, hub]
  all_steps: false
)";

// kCompleteModel, read once; each test checks one section or form of it.
class ReadsCompleteModel : public ::testing::Test {
 protected:
  static const Loaded& loaded() {
    static const Loaded l = load(kCompleteModel);
    return l;
  }
  static const Spec& spec() { return loaded().spec; }
  void SetUp() override { ASSERT_FALSE(loaded().sink.has_errors()) << loaded().sink.format_all(); }
};

TEST_F(ReadsCompleteModel, FileAndTitle) {
  const Spec& s = spec();
  EXPECT_EQ(s.file, "inline.yaml");
  EXPECT_EQ(s.title, "Two-arm test model");
}

TEST_F(ReadsCompleteModel, Materials) {
  const Spec& s = spec();
  ASSERT_EQ(s.materials.size(), 2u);
  const MaterialSpec& steel = s.materials.at("steel");
  EXPECT_EQ(steel.name, "steel");
  EXPECT_DOUBLE_EQ(steel.E, 2.1e11);
  ASSERT_TRUE(steel.nu.has_value());
  EXPECT_DOUBLE_EQ(*steel.nu, 0.3);
  EXPECT_FALSE(steel.G.has_value());
  EXPECT_DOUBLE_EQ(steel.density, 7850);
  EXPECT_EQ(steel.src.line, 5);
  const MaterialSpec& rubber = s.materials.at("rubber");
  EXPECT_FALSE(rubber.nu.has_value());
  ASSERT_TRUE(rubber.G.has_value());
  EXPECT_DOUBLE_EQ(*rubber.G, 3.4e6);
  EXPECT_DOUBLE_EQ(rubber.density, 0.0);  // default
}

// arm: straight, explicit diagonal section
TEST_F(ReadsCompleteModel, StraightBeamWithDiagonalSection) {
  const Spec& s = spec();
  ASSERT_EQ(s.beams.size(), 5u);
  const BeamSpec& arm = s.beams[0];
  EXPECT_EQ(arm.name, "arm");
  EXPECT_EQ(arm.src.file, "inline.yaml");
  EXPECT_EQ(arm.src.line, 12);
  EXPECT_EQ(arm.src.column, 5);
  ASSERT_TRUE(arm.start.coords.has_value());
  EXPECT_TRUE(arm.start.ref.empty());
  EXPECT_EQ(*arm.start.coords, Vec3(0, 0, 0));
  EXPECT_EQ(arm.start.src.line, 13);
  EXPECT_EQ(arm.start.src.column, 12);
  ASSERT_TRUE(arm.end.has_value());
  ASSERT_TRUE(arm.end->coords.has_value());
  EXPECT_EQ(*arm.end->coords, Vec3(1.5, 0, 0));
  EXPECT_TRUE(arm.points.empty());
  EXPECT_FALSE(arm.arc.has_value());
  EXPECT_EQ(arm.elements, 10);
  EXPECT_EQ(arm.elements_src.line, 15);
  ASSERT_TRUE(arm.z_axis.has_value());
  EXPECT_EQ(*arm.z_axis, Vec3(0, 1, 1));
  ASSERT_TRUE(arm.section.stiffness.has_value());
  Mat6 diag = Mat6::Zero();
  diag.diagonal() << 1.0e7, 5.0e6, 4.0e6, 200, 150, 120.5;
  EXPECT_EQ(*arm.section.stiffness, diag);
  ASSERT_TRUE(arm.section.mass_per_length.has_value());
  EXPECT_DOUBLE_EQ(*arm.section.mass_per_length, 2.5);
  ASSERT_TRUE(arm.section.rotary_inertia.has_value());
  EXPECT_EQ(*arm.section.rotary_inertia, Vec3(1.0e-4, 5.0e-5, 6.0e-5));
  EXPECT_TRUE(arm.section.material.empty());
  EXPECT_EQ(arm.section.shape.kind, ShapeSpec::Kind::None);
  EXPECT_EQ(arm.section.src.line, 18);
}

// link: start by reference, material form with a tube
TEST_F(ReadsCompleteModel, BeamFromNamedPointWithMaterialTube) {
  const Spec& s = spec();
  ASSERT_EQ(s.beams.size(), 5u);
  const BeamSpec& link = s.beams[1];
  EXPECT_EQ(link.start.ref, "arm.end");
  EXPECT_FALSE(link.start.coords.has_value());
  EXPECT_EQ(link.start.src.line, 27);
  EXPECT_EQ(link.start.src.column, 12);
  EXPECT_FALSE(link.section.stiffness.has_value());
  EXPECT_FALSE(link.section.mass_per_length.has_value());
  EXPECT_EQ(link.section.material, "steel");
  EXPECT_EQ(link.section.material_src.line, 31);
  EXPECT_EQ(link.section.material_src.column, 17);
  EXPECT_EQ(link.section.shape.kind, ShapeSpec::Kind::Tube);
  EXPECT_DOUBLE_EQ(link.section.shape.outer_radius, 0.02);
  EXPECT_DOUBLE_EQ(link.section.shape.inner_radius, 0.015);
}

// hoop: arc given in degrees, axis normalised
TEST_F(ReadsCompleteModel, ArcInDegreesWithNormalisedAxis) {
  const Spec& s = spec();
  ASSERT_EQ(s.beams.size(), 5u);
  const BeamSpec& hoop = s.beams[2];
  EXPECT_FALSE(hoop.end.has_value());
  ASSERT_TRUE(hoop.arc.has_value());
  EXPECT_EQ(hoop.arc->center, Vec3(1.5, 0.5, 0));
  EXPECT_EQ(hoop.arc->axis, Vec3(0, 0, 1));
  EXPECT_NEAR(hoop.arc->angle, -kPi / 2, 1e-15);
  EXPECT_EQ(hoop.arc->src.line, 36);
  EXPECT_EQ(hoop.section.material, "rubber");
  EXPECT_EQ(hoop.section.shape.kind, ShapeSpec::Kind::Rectangle);
  EXPECT_DOUBLE_EQ(hoop.section.shape.width, 0.01);
  EXPECT_DOUBLE_EQ(hoop.section.shape.height, 0.02);
}

// wire: polyline, full stiffness matrix stored as written
TEST_F(ReadsCompleteModel, PolylineWithFullStiffnessMatrix) {
  const Spec& s = spec();
  ASSERT_EQ(s.beams.size(), 5u);
  const BeamSpec& wire = s.beams[3];
  ASSERT_EQ(wire.points.size(), 3u);
  EXPECT_EQ(wire.points[2], Vec3(0.5, 0.5, 1));
  EXPECT_EQ(wire.points_src.line, 44);
  ASSERT_TRUE(wire.section.stiffness.has_value());
  Mat6 K = Mat6::Zero();
  K.diagonal() << 1.0e6, 5.0e5, 5.0e5, 2.0, 3.0, 3.0;
  K(0, 5) = K(5, 0) = 10;
  EXPECT_EQ(*wire.section.stiffness, K);
  EXPECT_FALSE(wire.section.mass_per_length.has_value());
}

// rod: starts at a rigid body, material form with a circle
TEST_F(ReadsCompleteModel, BeamFromRigidBodyWithCircleShape) {
  const Spec& s = spec();
  ASSERT_EQ(s.beams.size(), 5u);
  const BeamSpec& rod = s.beams[4];
  EXPECT_EQ(rod.start.ref, "hub");
  EXPECT_EQ(rod.section.shape.kind, ShapeSpec::Kind::Circle);
  EXPECT_DOUBLE_EQ(rod.section.shape.radius, 0.01);
  EXPECT_EQ(rod.section.shape.src.line, 58);
}

TEST_F(ReadsCompleteModel, RigidBodies) {
  const Spec& s = spec();
  ASSERT_EQ(s.bodies.size(), 2u);
  const RigidBodySpec& hub = s.bodies[0];
  EXPECT_EQ(hub.name, "hub");
  EXPECT_EQ(hub.src.line, 60);
  EXPECT_DOUBLE_EQ(hub.mass, 2.5);
  EXPECT_EQ(hub.inertia, Mat3(Vec3(0.1, 0.2, 0.25).asDiagonal()));
  EXPECT_EQ(hub.position, Vec3(0, 0, 0.5));
  EXPECT_NEAR(hub.orientation.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(hub.orientation.x(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(hub.orientation.norm(), 1.0, 1e-15);
  EXPECT_EQ(hub.attached_to, "wire.start");
  EXPECT_EQ(hub.attached_to_src.line, 65);
  EXPECT_EQ(hub.attached_to_src.column, 18);
  const RigidBodySpec& tip = s.bodies[1];
  Mat3 I;
  I << 1.0e-3, 1.0e-5, 0, 1.0e-5, 2.0e-3, 0, 0, 0, 2.5e-3;
  EXPECT_EQ(tip.inertia, I);
  EXPECT_EQ(tip.position, Vec3::Zero());                       // default
  EXPECT_TRUE(tip.orientation.isApprox(Quat::Identity()));     // default
  EXPECT_TRUE(tip.attached_to.empty());
}

TEST_F(ReadsCompleteModel, Supports) {
  const Spec& s = spec();
  ASSERT_EQ(s.supports.size(), 2u);
  EXPECT_EQ(s.supports[0].point, "arm.start");
  EXPECT_EQ(s.supports[0].kind, SupportSpec::Kind::Clamp);  // default
  EXPECT_EQ(s.supports[0].point_src.line, 70);
  EXPECT_EQ(s.supports[0].point_src.column, 12);
  EXPECT_EQ(s.supports[1].kind, SupportSpec::Kind::Pin);
}

TEST_F(ReadsCompleteModel, Loads) {
  const Spec& s = spec();
  ASSERT_EQ(s.loads.size(), 5u);
  EXPECT_EQ(s.loads[0].kind, LoadSpec::Kind::PointForce);
  EXPECT_EQ(s.loads[0].point, "arm.end");
  EXPECT_EQ(s.loads[0].target_src.line, 75);
  EXPECT_EQ(s.loads[0].target_src.column, 12);
  EXPECT_EQ(s.loads[0].value, Vec3(0, 0, -10));
  EXPECT_TRUE(s.loads[0].follower);
  EXPECT_EQ(s.loads[1].kind, LoadSpec::Kind::PointMoment);
  EXPECT_EQ(s.loads[1].point, "hub");
  EXPECT_FALSE(s.loads[1].follower);  // default
  EXPECT_EQ(s.loads[2].kind, LoadSpec::Kind::Gravity);
  EXPECT_EQ(s.loads[2].value, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.loads[3].kind, LoadSpec::Kind::DistributedForce);
  EXPECT_EQ(s.loads[3].beam, "wire");
  EXPECT_EQ(s.loads[3].target_src.line, 84);
  EXPECT_EQ(s.loads[4].kind, LoadSpec::Kind::DistributedMoment);
  EXPECT_EQ(s.loads[4].beam, "link");
}

TEST_F(ReadsCompleteModel, StaticAnalysis) {
  const Spec& s = spec();
  EXPECT_EQ(s.analysis.type, "static");
  EXPECT_EQ(s.analysis.src.line, 90);
  EXPECT_EQ(s.analysis.statics.load_steps, 5);
  EXPECT_EQ(s.analysis.statics.max_load_steps, 200);
  EXPECT_DOUBLE_EQ(s.analysis.statics.min_step, 1.0e-4);
  EXPECT_EQ(s.analysis.statics.max_iterations, 30);
  EXPECT_DOUBLE_EQ(s.analysis.statics.residual_tolerance, 1.0e-9);
  EXPECT_DOUBLE_EQ(s.analysis.statics.increment_tolerance, 1.0e-8);
}

TEST_F(ReadsCompleteModel, Outputs) {
  const Spec& s = spec();
  EXPECT_THAT(s.outputs.points, ElementsAre("arm.end", "hub"));
  EXPECT_EQ(s.outputs.points_src.line, 98);
  EXPECT_FALSE(s.outputs.all_steps);
}

TEST(LoadSpec, AppliesDefaults) {
  constexpr char kYaml[] = R"(
beams:
  - name: ring
    start: [1, 0, 0]
    arc: {center: [0, 0, 0], angle: 3.0}
    elements: 3
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";
  const Loaded l = load(kYaml);
  ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  const Spec& s = l.spec;
  EXPECT_TRUE(s.title.empty());
  ASSERT_TRUE(s.beams[0].arc.has_value());
  EXPECT_EQ(s.beams[0].arc->axis, Vec3::UnitZ());
  EXPECT_DOUBLE_EQ(s.beams[0].arc->angle, 3.0);
  EXPECT_FALSE(s.beams[0].z_axis.has_value());
  EXPECT_FALSE(s.beams[0].section.mass_per_length.has_value());
  const StaticAnalysisSpec defaults;
  EXPECT_EQ(s.analysis.type, "static");
  EXPECT_EQ(s.analysis.statics.load_steps, defaults.load_steps);
  EXPECT_EQ(s.analysis.statics.max_load_steps, defaults.max_load_steps);
  EXPECT_EQ(s.analysis.statics.min_step, defaults.min_step);
  EXPECT_EQ(s.analysis.statics.max_iterations, defaults.max_iterations);
  EXPECT_EQ(s.analysis.statics.residual_tolerance, defaults.residual_tolerance);
  EXPECT_EQ(s.analysis.statics.increment_tolerance, defaults.increment_tolerance);
  EXPECT_TRUE(s.outputs.points.empty());
  EXPECT_TRUE(s.outputs.all_steps);
}

TEST(LoadSpec, ReadsFromFile) {
  const auto path = rf::test::fresh_temp_dir("rodforge_read_spec_test", "from_file") / "model.yaml";
  {
    std::ofstream out(path);
    out << kMinimal;
  }
  DiagnosticSink sink;
  const Spec s = read_spec(path.string(), sink);
  std::filesystem::remove(path);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  EXPECT_EQ(s.file, path.string());
  ASSERT_EQ(s.beams.size(), 1u);
  EXPECT_EQ(s.beams[0].src.file, path.string());
  EXPECT_EQ(s.beams[0].elements, 4);
}

// ---------------------------------------------------------------------------------------------
// Unknown and missing keys

TEST(LoadSpec, RejectsUnknownKeyWithSuggestion) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elments: 4
    elements: 4
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";
  EXPECT_EQ(single_error(kYaml),
            "inline.yaml:6:5: error: beams[0] 'arm': unknown key 'elments' (did you mean 'elements'?)");
}

TEST(LoadSpec, RejectsUnknownKeyAtEveryLevel) {
  constexpr char kYaml[] = R"(
rigid_body:
  - name: hub
materials:
  steel: {E: 1, nu: 0.3, densty: 7800}
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section:
      material: steel
      shape: {type: circle, radius: 0.1, radus: 0.1}
analysis:
  load_step: 2
  colour: red
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:2:1: error: unknown key 'rigid_body' (did you mean 'rigid_bodies'?)",
                          "inline.yaml:5:26: error: materials 'steel': unknown key 'densty' (did you mean 'density'?)",
                          "inline.yaml:13:42: error: beams[0] 'arm': section: shape: unknown key 'radus' "
                          "(did you mean 'radius'?)",
                          "inline.yaml:15:3: error: analysis: unknown key 'load_step' (did you mean 'load_steps'?)",
                          MatchesRegex("inline.yaml:16:3: error: analysis: unknown key 'colour' \\(valid keys: type, "
                                       "load_steps, .*\\)")));
}

TEST(LoadSpec, RejectsDuplicateKey) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    elements: 5
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";
  EXPECT_EQ(single_error(kYaml),
            "inline.yaml:7:5: error: beams[0] 'arm': duplicate key 'elements' (first given at line 6)");
}

TEST(LoadSpec, ReportsMissingRequiredKeyAtParentMap) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
rigid_bodies:
  - name: hub
    inertia: [1, 1, 1]
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:3:5: error: beams[0] 'arm': missing required key 'elements'",
                          "inline.yaml:8:5: error: rigid_bodies[0] 'hub': missing required key 'mass'"));
}

TEST(LoadSpec, ReportsMissingNameAndSection) {
  constexpr char kYaml[] = R"(
beams:
  - start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink), ElementsAre("inline.yaml:3:5: error: beams[0]: missing required key 'name'",
                                          "inline.yaml:3:5: error: beams[0]: missing required key 'section'"));
}

TEST(LoadSpec, MaterialNeedsNuOrG) {
  constexpr char kYaml[] = R"(
materials:
  steel:
    E: 2.0e11
)";
  EXPECT_EQ(single_error(kYaml),
            "inline.yaml:4:5: error: materials 'steel': missing required key 'nu' or 'G' (give at least one)");
}

// ---------------------------------------------------------------------------------------------
// Files and documents

TEST(LoadSpec, ReportsYamlSyntaxErrorWithLocation) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]: 2
)";
  EXPECT_EQ(single_error(kYaml), "inline.yaml:5:19: error: YAML syntax error: illegal map value");
}

TEST(LoadSpec, ReportsUnclosedFlowSequence) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0
)";
  EXPECT_THAT(single_error(kYaml),
              MatchesRegex("inline.yaml:[0-9]+:[0-9]+: error: YAML syntax error: end of sequence flow not found"));
}

// yaml-cpp 0.7's LoadAll loops forever, allocating, on these (jbeder/yaml-cpp#1040); the reader must not.
TEST(LoadSpec, ReportsStrayCommaWithoutHanging) {
  EXPECT_EQ(single_error(",\n"), "inline.yaml:1:1: error: YAML syntax error: unexpected ','");
  EXPECT_EQ(single_error("\n   , beams: []\n"), "inline.yaml:2:4: error: YAML syntax error: unexpected ','");
  EXPECT_EQ(single_error(std::string(kMinimal) + "---\n,\n"),
            "inline.yaml:9:1: error: YAML syntax error: unexpected ','");
}

TEST(LoadSpec, ReportsMissingFile) {
  DiagnosticSink sink;
  read_spec("/nonexistent/dir/model.yaml", sink);
  ASSERT_EQ(sink.error_count(), 1);
  EXPECT_EQ(sink.errors()[0].format(),
            "/nonexistent/dir/model.yaml: error: cannot open model file '/nonexistent/dir/model.yaml': no such file");
}

TEST(LoadSpec, ReportsDirectoryAsUnreadable) {
  DiagnosticSink sink;
  const std::string dir = std::filesystem::temp_directory_path().string();
  read_spec(dir, sink);
  ASSERT_EQ(sink.error_count(), 1);
  EXPECT_THAT(sink.errors()[0].format(), HasSubstr("': a folder, not a file"));
}

// A profile table that is a FIFO, a device or a folder is refused at its entry without being read (a FIFO
// would block the reader forever, /dev/zero never end).
TEST(LoadSpec, ProfileTablesMustBeRegularFiles) {
  const auto dir = rf::test::fresh_temp_dir("rodforge_read_spec_test", "tables");
  ASSERT_EQ(::mkfifo((dir / "fifo.csv").c_str(), 0600), 0);
  std::filesystem::create_directories(dir / "folder.csv");
  for (const auto& [table, problem] : {std::make_pair(std::string("fifo.csv"), std::string("not a regular file")),
                                       std::make_pair(std::string("/dev/zero"), std::string("not a regular file")),
                                       std::make_pair(std::string("folder.csv"), std::string("a folder, not a file"))}) {
    const auto path = dir / "model.yaml";
    std::ofstream(path) << "beams:\n  - {name: arm, start: [0, 0, 0], end: [1, 0, 0], elements: 2,\n"
                           "     section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}}\n"
                           "supports:\n  - {point: arm.start, type: clamp}\n"
                           "loads:\n  - {type: force, point: arm.end, value: [0, 0, 1],\n"
                           "     profile: {type: table, file: "
                        << table << "}}\n";
    DiagnosticSink sink;
    read_spec(path.string(), sink);
    ASSERT_EQ(sink.error_count(), 1) << table;
    const std::string shown = table[0] == '/' ? table : (dir / table).string();
    EXPECT_THAT(sink.errors()[0].format(), HasSubstr(path.string() + ":8:35: error: loads[0]: profile: file: "));
    EXPECT_THAT(sink.errors()[0].format(), HasSubstr("cannot read the table '" + shown + "': " + problem));
  }
  std::filesystem::remove_all(dir);
}

// Binary data (a binary STL given as a model file) is named as such, at its first NUL byte, and not echoed.
TEST(LoadSpec, RejectsBinaryDataWithoutEchoingIt) {
  const std::string binary("title: x\nsolid part\0\0\x01\x02", 22);
  EXPECT_EQ(single_error(binary),
            "inline.yaml:2:11: error: not a text file: a NUL byte here (binary data, such as a binary STL); a model "
            "file is YAML text");
}

// One encoding (common/utf8.hpp): a Latin-1 byte is named at its place, before it can reach JSON or SVG.
TEST(LoadSpec, RejectsTextThatIsNotUtf8AtItsPlace) {
  EXPECT_EQ(single_error("title: ok\n# comment\ntitle2: Caf\xE9 design\n"),
            "inline.yaml:3:12: error: not UTF-8 text: the byte 0xE9 is not UTF-8 (text saved as Latin-1 or "
            "Windows-1252?); save the model file as UTF-8");
  const Loaded utf8 = load(std::string("title: Café, λ = 1 \xE2\x82\xAC\n") + kMinimal);
  EXPECT_FALSE(utf8.sink.has_errors()) << utf8.sink.format_all();
  EXPECT_EQ(utf8.spec.title, "Café, λ = 1 €");
}

// Names become parts of file names (plots/forces_NAME.svg): one longer than a file system takes is refused here,
// not after the solve.
TEST(LoadSpec, RejectsANameTooLongForAFileName) {
  std::string yaml = kMinimal;
  const std::string long_name(5000, 'a');
  yaml.replace(yaml.find("name: arm"), 9, "name: " + long_name);
  const std::string start = long_name.substr(0, 40) + "...";
  EXPECT_EQ(single_error(yaml), "inline.yaml:3:11: error: beams[0] '" + start + "': name '" + start +
                                    "' is 5000 characters long; names are at most 128 (they become parts of "
                                    "file names)");
}

// yaml-cpp reports nesting past its depth guard as "bad file": the message says what it is.
TEST(LoadSpec, NestingTooDeepIsNamedAsSuch) {
  const std::string deep = "title: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  EXPECT_THAT(single_error(deep), HasSubstr("error: the YAML is nested too deeply here (yaml-cpp stops at depth "));
}

TEST(LoadSpec, RejectsEmptyFile) {
  EXPECT_THAT(single_error(""), MatchesRegex("inline.yaml: error: the model file is empty; .*"));
  EXPECT_THAT(single_error("# nothing but a comment\n"), HasSubstr("the model file is empty"));
}

TEST(LoadSpec, RejectsNonMapDocument) {
  EXPECT_EQ(single_error("\n- a\n- b\n"),
            "inline.yaml:2:1: error: expected the model as a map of sections (title, materials, beams, "
            "rigid_bodies, supports, loads, analysis, outputs), got a sequence");
  EXPECT_THAT(single_error("just text\n"), HasSubstr("got the string 'just text'"));
}

TEST(LoadSpec, RejectsSeveralDocuments) {
  const std::string yaml = std::string(kMinimal) + "---\ntitle: second\n";
  EXPECT_THAT(single_error(yaml), HasSubstr("the file holds 2 YAML documents; a model file holds exactly one"));
}

TEST(LoadSpec, RejectsNullSections) {
  constexpr char kYaml[] = R"(
beams:
analysis:
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink), ElementsAre("inline.yaml:2:1: error: beams: expected a list, got null",
                                          "inline.yaml:3:1: error: analysis: expected a map, got null"));
}

// ---------------------------------------------------------------------------------------------
TEST(LoadSpec, ReportsSeveralErrorsTogether) {
  constexpr char kYaml[] = R"(
materials:
  steel: {E: -1, nu: 0.3}
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elments: 4
    section:
      material: steal
      shape: {type: square, width: 1}
  - name: arm
    start: arm.end
    end: [2, 0, 0]
    elements: 2
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 0}
loads:
  - type: gravity
    value: [0, 0, .nan]
analysis:
  type: quasi-static
)";
  const Loaded l = load(kYaml);
  const auto e = errors(l.sink);
  EXPECT_EQ(e.size(), 9u) << l.sink.format_all();
  EXPECT_THAT(e, ElementsAre(HasSubstr("3:14: error: materials 'steel': E must be > 0, got -1"),
                             HasSubstr("8:5: error: beams[0] 'arm': unknown key 'elments' (did you mean 'elements'?)"),
                             HasSubstr("5:5: error: beams[0] 'arm': missing required key 'elements'"),
                             HasSubstr("11:21: error: beams[0] 'arm': section: shape: unknown type 'square'"),
                             HasSubstr("12:11: error: beams[1] 'arm': duplicate name 'arm'"),
                             HasSubstr("16:58: error: beams[1] 'arm': section: EI3 must be > 0, got 0"),
                             HasSubstr("19:19: error: loads[0]: value[2] must be a finite number, got .nan"),
                             HasSubstr("21:9: error: analysis: unknown type 'quasi-static'; valid: static"),
                             HasSubstr("10:17: error: beams[0] 'arm': section: unknown material 'steal' (did you "
                                       "mean 'steel'?)")));
}

// Whatever the input, read_spec reports and returns; it never throws or crashes. Every prefix of a valid
// model, and the model with each character replaced by a YAML-significant one, must be handled.
TEST(LoadSpec, NeverThrowsOnMangledInput) {
  const std::string base = std::string(kMinimal) + R"(rigid_bodies:
  - {name: hub, mass: 1, inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], orientation: [1, 0, 0, 0]}
loads:
  - {type: force, point: arm.end, value: [0, 0, 1]}
analysis: {type: static, load_steps: 2}
outputs: {points: [arm.end], all_steps: true}
)";
  const char kNoise[] = {'[', ']', '{', '}', ':', '-', ',', '&', '*', '!', '"', '\'', '\t', '\n', '#', '|', '%'};
  for (size_t i = 0; i <= base.size(); ++i) {
    DiagnosticSink sink;
    EXPECT_NO_THROW(read_spec_from_string(base.substr(0, i), "inline.yaml", sink));
    for (char c : kNoise) {
      if (i == base.size()) break;
      std::string mangled = base;
      mangled[i] = c;
      DiagnosticSink sink2;
      EXPECT_NO_THROW(read_spec_from_string(mangled, "inline.yaml", sink2));
    }
  }
}

}  // namespace
}  // namespace rf::model
