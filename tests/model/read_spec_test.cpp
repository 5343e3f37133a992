// tests/model/read_spec_test.cpp — the strict model-file reader (stage 3 input): every field of a valid
// model, and the message and file:line:col of each kind of bad input.
// The YAML texts start with a newline, so their first line is line 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "model/spec.hpp"
#include "tests/test_utils/process.hpp"

namespace rf::model {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

constexpr double kPi = 3.14159265358979323846;

struct Loaded {
  Spec spec;
  DiagnosticSink sink;
};

Loaded load(const std::string& yaml) {
  Loaded l;
  l.spec = read_spec_from_string(yaml, "inline.yaml", l.sink);
  return l;
}

// Every error, formatted as the user sees it ("inline.yaml:5:5: error: ...").
std::vector<std::string> errors(const DiagnosticSink& sink) {
  std::vector<std::string> out;
  for (const auto& d : sink.errors()) out.push_back(d.format());
  return out;
}

// The single error of a model that has exactly one problem.
std::string single_error(const std::string& yaml) {
  const Loaded l = load(yaml);
  EXPECT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
  return l.sink.errors().empty() ? std::string() : l.sink.errors()[0].format();
}

// A minimal valid model that tests append to or edit.
constexpr char kMinimal[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";

// ---------------------------------------------------------------------------------------------
TEST(LoadSpec, ReadsCompleteModel) {
  constexpr char kYaml[] = R"(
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
  const Loaded l = load(kYaml);
  ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  const Spec& s = l.spec;
  EXPECT_EQ(s.file, "inline.yaml");
  EXPECT_EQ(s.title, "Two-arm test model");

  // materials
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

  ASSERT_EQ(s.beams.size(), 5u);
  // arm: straight, explicit diagonal section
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

  // link: start by reference, material form with a tube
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

  // hoop: arc given in degrees, axis normalised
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

  // wire: polyline, full stiffness matrix stored as written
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

  const BeamSpec& rod = s.beams[4];
  EXPECT_EQ(rod.start.ref, "hub");
  EXPECT_EQ(rod.section.shape.kind, ShapeSpec::Kind::Circle);
  EXPECT_DOUBLE_EQ(rod.section.shape.radius, 0.01);
  EXPECT_EQ(rod.section.shape.src.line, 58);

  // rigid bodies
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

  // supports
  ASSERT_EQ(s.supports.size(), 2u);
  EXPECT_EQ(s.supports[0].point, "arm.start");
  EXPECT_EQ(s.supports[0].kind, SupportSpec::Kind::Clamp);  // default
  EXPECT_EQ(s.supports[0].point_src.line, 70);
  EXPECT_EQ(s.supports[0].point_src.column, 12);
  EXPECT_EQ(s.supports[1].kind, SupportSpec::Kind::Pin);

  // loads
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

  // analysis and outputs
  EXPECT_EQ(s.analysis.type, "static");
  EXPECT_EQ(s.analysis.src.line, 90);
  EXPECT_EQ(s.analysis.statics.load_steps, 5);
  EXPECT_EQ(s.analysis.statics.max_load_steps, 200);
  EXPECT_DOUBLE_EQ(s.analysis.statics.min_step, 1.0e-4);
  EXPECT_EQ(s.analysis.statics.max_iterations, 30);
  EXPECT_DOUBLE_EQ(s.analysis.statics.residual_tolerance, 1.0e-9);
  EXPECT_DOUBLE_EQ(s.analysis.statics.increment_tolerance, 1.0e-8);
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
// Types and values

TEST(LoadSpec, RejectsWrongTypes) {
  constexpr char kYaml[] = R"(
title: [not, a, string]
materials:
  steel: {E: [1, 2], nu: 0.3}
beams:
  - name: arm
    start: [0, 0]
    end: {x: 1}
    elements: 2.5
    z_axis: [0, 0, up]
    section: {EA: "1", GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
loads:
  - type: force
    point: 42
    value: [0, 0, 1]
    follower: yes
outputs: [a, b]
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(
      errors(l.sink),
      ElementsAre(
          "inline.yaml:2:8: error: title: expected a string, got a sequence",
          "inline.yaml:4:14: error: materials 'steel': E: expected a number, got a sequence",
          "inline.yaml:7:12: error: beams[0] 'arm': start: expected a list of 3 numbers, got a list of 2",
          "inline.yaml:8:10: error: beams[0] 'arm': end: expected a list of 3 numbers or a point name, got a map",
          "inline.yaml:9:15: error: beams[0] 'arm': elements: expected an integer, got the number 2.5",
          "inline.yaml:10:20: error: beams[0] 'arm': z_axis[2]: expected a number, got the string 'up'",
          "inline.yaml:11:19: error: beams[0] 'arm': section: EA: expected a number, got the string \"1\"",
          "inline.yaml:14:12: error: loads[0]: point: expected a string, got the number 42 (quote it if it is "
          "meant as a name)",
          "inline.yaml:16:15: error: loads[0]: follower: expected true or false, got the string 'yes'",
          "inline.yaml:17:10: error: outputs: expected a map, got a sequence"));
}

TEST(LoadSpec, RejectsNonPositiveStiffness) {
  constexpr char kYaml[] = R"(
beams:
  - name: root
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
  - name: tip
    start: root.end
    end: [2, 0, 0]
    elements: 1
    section:
      EA: 0
      GA2: 1
      GA3: 1
      GJ: 1
      EI2: -3
      EI3: 1
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:13:11: error: beams[1] 'tip': section: EA must be > 0, got 0",
                          "inline.yaml:17:12: error: beams[1] 'tip': section: EI2 must be > 0, got -3"));
  EXPECT_FALSE(l.spec.beams[1].section.stiffness.has_value());
}

TEST(LoadSpec, RejectsIncompleteDiagonalStiffness) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, EI2: 1}
)";
  EXPECT_EQ(single_error(kYaml), "inline.yaml:7:14: error: beams[0] 'arm': section: explicit stiffness needs all of "
                                 "EA, GA2, GA3, GJ, EI2, EI3; missing GJ, EI3");
}

TEST(LoadSpec, RejectsNonSymmetricStiffnessMatrix) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section:
      stiffness:
        - [1, 0, 0, 0.5, 0, 0]
        - [0, 1, 0, 0, 0, 0]
        - [0, 0, 1, 0, 0, 0]
        - [0, 0, 0, 1, 0, 0]
        - [0, 0, 0, 0, 1, 0]
        - [0, 0, 0, 0, 0, 1]
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre(MatchesRegex("inline.yaml:9:9: error: beams\\[0\\] 'arm': section: stiffness is not "
                                       "symmetric: \\[[03]\\]\\[[03]\\] = .*")));
  EXPECT_FALSE(l.spec.beams[0].section.stiffness.has_value());
}

TEST(LoadSpec, AcceptsStiffnessSymmetricWithinRoundOff) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section:
      stiffness:
        - [1.0e6, 0, 0, 0, 0, 0.1]
        - [0, 1, 0, 0, 0, 0]
        - [0, 0, 1, 0, 0, 0]
        - [0, 0, 0, 1, 0, 0]
        - [0, 0, 0, 0, 1, 0]
        - [0.1000001, 0, 0, 0, 0, 1]
)";
  const Loaded l = load(kYaml);
  EXPECT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  ASSERT_TRUE(l.spec.beams[0].section.stiffness.has_value());
  EXPECT_DOUBLE_EQ((*l.spec.beams[0].section.stiffness)(5, 0), 0.1000001);  // stored as written
}

TEST(LoadSpec, RejectsIndefiniteStiffnessMatrix) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section:
      stiffness:
        - [1, 2, 0, 0, 0, 0]
        - [2, 1, 0, 0, 0, 0]
        - [0, 0, 1, 0, 0, 0]
        - [0, 0, 0, 1, 0, 0]
        - [0, 0, 0, 0, 1, 0]
        - [0, 0, 0, 0, 0, 1]
)";
  EXPECT_EQ(single_error(kYaml), "inline.yaml:9:9: error: beams[0] 'arm': section: stiffness is not positive "
                                 "definite (smallest eigenvalue -1)");
}

TEST(LoadSpec, RejectsMalformedStiffnessMatrix) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section:
      stiffness: [[1, 0, 0, 0, 0, 0], [0, 1, 0, 0, 0]]
)";
  EXPECT_EQ(single_error(kYaml), "inline.yaml:8:18: error: beams[0] 'arm': section: stiffness: expected a 6x6 "
                                 "matrix (a list of 6 rows of 6 numbers), got a list of 2");
}

TEST(LoadSpec, ReadsNumbersAsYaml12Does) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1.0e+0, .5, -2.]
    elements: 0x10
    section: {EA: 1e3, GA2: 0o17, GA3: 0b11, GJ: 4.0, EI2: +2, EI3: 1}
)";
  const Loaded l = load(kYaml);
  ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  EXPECT_EQ(*l.spec.beams[0].end->coords, Vec3(1, 0.5, -2));
  EXPECT_EQ(l.spec.beams[0].elements, 16);
  Vec6 diag;
  diag << 1000, 15, 3, 4, 2, 1;
  EXPECT_EQ(Vec6(l.spec.beams[0].section.stiffness->diagonal()), diag);
}

TEST(LoadSpec, RejectsMalformedNameReferences) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: true
    end: "arm tip"
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
rigid_bodies:
  - {name: hub, mass: 1, inertia: [1, 1, 1], attached_to: ""}
supports:
  - point: 12
outputs:
  points: [arm.end, ~]
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:4:12: error: beams[0] 'arm': start: expected a list of 3 numbers or a point "
                          "name, got the boolean true",
                          "inline.yaml:5:10: error: beams[0] 'arm': end: 'arm tip' is not a point name (such as "
                          "'arm.end' or 'hub'): names contain no spaces",
                          HasSubstr("9:59: error: rigid_bodies[0] 'hub': attached_to: empty name; expected a point "
                                    "name"),
                          HasSubstr("11:12: error: supports[0]: point: expected a string, got the number 12"),
                          "inline.yaml:13:11: error: outputs: points[1]: expected a string, got null"));
}

TEST(LoadSpec, RejectsNonFiniteNumbers) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, .nan, 0]
    end: [1, 0, 0]
    elements: .inf
    section: {EA: 1, GA2: 1, GA3: 1, GJ: -.Inf, EI2: 1, EI3: 1e999}
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:4:16: error: beams[0] 'arm': start[1] must be a finite number, got .nan",
                          "inline.yaml:6:15: error: beams[0] 'arm': elements must be a finite integer, got .inf",
                          "inline.yaml:7:42: error: beams[0] 'arm': section: GJ must be a finite number, got -.Inf",
                          "inline.yaml:7:62: error: beams[0] 'arm': section: EI3: 1e999 is outside the range of a "
                          "double"));
}

TEST(LoadSpec, ChecksRangesOfMaterialsShapesAndAnalysis) {
  constexpr char kYaml[] = R"(
materials:
  steel: {E: 2.0e11, nu: 0.5, density: -1}
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 0
    section:
      material: steel
      shape: {type: tube, outer_radius: 0.01, inner_radius: 0.02}
analysis:
  min_step: 0
  max_iterations: 0
  residual_tolerance: -1.0e-9
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:3:26: error: materials 'steel': nu must be in (-1, 0.5), got 0.5",
                          "inline.yaml:3:40: error: materials 'steel': density must be >= 0, got -1",
                          "inline.yaml:8:15: error: beams[0] 'arm': elements must be >= 1, got 0",
                          "inline.yaml:11:61: error: beams[0] 'arm': section: shape: inner_radius (0.02) must be "
                          "smaller than outer_radius (0.01)",
                          "inline.yaml:13:13: error: analysis: min_step must be in (0, 1], got 0",
                          "inline.yaml:14:19: error: analysis: max_iterations must be >= 1, got 0",
                          "inline.yaml:15:23: error: analysis: residual_tolerance must be > 0, got -1.0e-9"));
}

TEST(LoadSpec, ShapeTakesOnlyItsOwnDimensions) {
  constexpr char kYaml[] = R"(
materials:
  steel: {E: 2.0e11, nu: 0.3}
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section:
      material: steel
      shape: {type: circle, width: 0.1}
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:11:29: error: beams[0] 'arm': section: shape: 'width' is not allowed for a "
                          "circle shape (it takes 'radius')",
                          "inline.yaml:11:14: error: beams[0] 'arm': section: shape: missing required key 'radius'"));
}

TEST(LoadSpec, RejectsBadNames) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm.left
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
rigid_bodies:
  - name: 2nd body
    mass: 1
    inertia: [1, 1, 1]
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre(HasSubstr("3:11: error: beams[0] 'arm.left': name 'arm.left' must not contain '.'"),
                          HasSubstr("9:11: error: rigid_bodies[0] '2nd body': name '2nd body' is not a valid name")));
}

TEST(LoadSpec, RejectsDuplicateNameAcrossBeamsAndBodies) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
rigid_bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
)";
  EXPECT_THAT(single_error(kYaml),
              MatchesRegex("inline.yaml:9:11: error: rigid_bodies\\[0\\] 'arm': duplicate name 'arm': already used "
                           "by beams\\[0\\] \\(line 3\\).*"));
}

TEST(LoadSpec, RejectsTwoGeometryForms) {
  constexpr char kYaml[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    points: [[0, 0, 0], [1, 0, 0]]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
  - name: bow
    start: [0, 0, 0]
    end: [1, 0, 0]
    arc: {center: [0, 1, 0], angle: 1}
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre(MatchesRegex("inline.yaml:6:5: error: beams\\[0\\] 'arm': two geometry forms given "
                                       "\\('start' \\+ 'end' and 'points'\\); give exactly one of .*"),
                          MatchesRegex("inline.yaml:12:5: error: beams\\[1\\] 'bow': two geometry forms given "
                                       "\\('start' \\+ 'end' and 'start' \\+ 'arc'\\); .*")));
}

TEST(LoadSpec, RejectsIncompleteOrMissingGeometry) {
  constexpr char kYaml[] = R"(
beams:
  - name: a
    start: [0, 0, 0]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
  - name: b
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
  - name: c
    points: [[0, 0, 0], arm.end, [1, 0, 0], [1, 0, 0]]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(
      errors(l.sink),
      ElementsAre("inline.yaml:4:5: error: beams[0] 'a': 'start' needs 'end' (straight beam) or 'arc' (circular arc)",
                  MatchesRegex("inline.yaml:7:5: error: beams\\[1\\] 'b': missing geometry: give exactly one of .*"),
                  "inline.yaml:11:25: error: beams[2] 'c': points[1]: point names are not allowed in 'points' "
                  "(connect with 'start'/'end' instead)",
                  "inline.yaml:11:45: error: beams[2] 'c': points[3] is the same as the previous point (zero-length "
                  "segment)"));
}

TEST(LoadSpec, ChecksArc) {
  constexpr char kYaml[] = R"(
beams:
  - name: a
    start: [0, 0, 0]
    arc: {center: [0, 0, 0], angle: 1}
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
  - name: b
    start: [1, 0, 0]
    arc: {center: [0, 0, 0], axis: [0, 0, 0], angle: 7, angle_deg: 30}
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
  - name: c
    start: [1, 0, 0]
    arc: {center: [0, 0, 0], angle_deg: 400}
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre(HasSubstr("5:10: error: beams[0] 'a': arc: radius is zero"),
                          "inline.yaml:10:36: error: beams[1] 'b': arc: axis must be a nonzero vector",
                          "inline.yaml:10:57: error: beams[1] 'b': arc: give either 'angle' [rad] or 'angle_deg', "
                          "not both",
                          "inline.yaml:15:41: error: beams[2] 'c': arc: angle_deg must be nonzero and at most 360 "
                          "in magnitude, got 400"));
}

TEST(LoadSpec, MaterialFormExcludesExplicitStiffnessAndMass) {
  constexpr char kYaml[] = R"(
materials:
  steel: {E: 2.0e11, nu: 0.3}
beams:
  - name: a
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1, material: steel, shape: {type: circle, radius: 1}}
  - name: b
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section: {material: steel, shape: {type: circle, radius: 1}, mass_per_length: 3}
  - name: c
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section: {mass_per_length: 3}
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre(HasSubstr("9:61: error: beams[0] 'a': section: explicit stiffness ('EA', 'GA2', 'GA3', "
                                    "'GJ', 'EI2', 'EI3') and the material form ('material' + 'shape') are mutually "
                                    "exclusive"),
                          "inline.yaml:14:66: error: beams[1] 'b': section: 'mass_per_length' is not allowed with "
                          "'material' (the mass comes from the material's density)",
                          MatchesRegex("inline.yaml:19:14: error: beams\\[2\\] 'c': section: missing stiffness: give "
                                       "'material' \\+ 'shape', .*")));
}

TEST(LoadSpec, RejectsUnknownMaterialWithSuggestion) {
  constexpr char kYaml[] = R"(
materials:
  steel: {E: 2.0e11, nu: 0.3}
  aluminium: {E: 7.0e10, nu: 0.33}
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 1
    section:
      material: stel
      shape: {type: circle, radius: 0.01}
)";
  EXPECT_EQ(single_error(kYaml), "inline.yaml:11:17: error: beams[0] 'arm': section: unknown material 'stel' (did "
                                 "you mean 'steel'?); known: aluminium, steel");
}

TEST(LoadSpec, ChecksRigidBodyInertia) {
  constexpr char kYaml[] = R"(
rigid_bodies:
  - name: a
    mass: 1
    inertia: [1, 1, 3]
  - name: b
    mass: 0
    inertia: [[1, 0, 0], [0, 1, 0.5], [0, 0, 1]]
  - name: c
    mass: 1
    inertia: [1, 1]
  - name: d
    mass: 1
    inertia: [1, 1, 1]
    orientation: [0, 0, 0, 0]
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:5:14: error: rigid_bodies[0] 'a': inertia violates the triangle inequality: "
                          "Izz = 3 > Ixx + Iyy = 2 (no real body has such an inertia)",
                          "inline.yaml:7:11: error: rigid_bodies[1] 'b': mass must be > 0, got 0",
                          MatchesRegex("inline.yaml:8:14: error: rigid_bodies\\[1\\] 'b': inertia is not symmetric.*"),
                          "inline.yaml:11:14: error: rigid_bodies[2] 'c': inertia: expected a list of 3 numbers "
                          "(principal moments) or a 3x3 matrix, got a list of 2",
                          "inline.yaml:15:18: error: rigid_bodies[3] 'd': orientation must be a nonzero quaternion "
                          "[w, x, y, z]"));
}

TEST(LoadSpec, AcceptsInertiaOnTheTriangleBoundary) {
  // A thin disc: Izz = Ixx + Iyy exactly, up to round-off in the input.
  const Loaded l = load(R"(
rigid_bodies:
  - name: disc
    mass: 1
    inertia: [0.1, 0.2, 0.30000000000000004]
)");
  EXPECT_FALSE(l.sink.has_errors()) << l.sink.format_all();
}

TEST(LoadSpec, ChecksLoadTargetsByType) {
  constexpr char kYaml[] = R"(
loads:
  - type: force
    beam: arm
    value: [0, 0, 1]
  - type: distributed_force
    point: arm.end
    value: [0, 0, 1]
  - type: gravity
    value: [0, 0, -9.81]
    follower: true
  - type: torque
    point: arm.end
    value: [0, 0, 1]
  - point: arm.end
)";
  const Loaded l = load(kYaml);
  EXPECT_THAT(errors(l.sink),
              ElementsAre("inline.yaml:4:5: error: loads[0]: 'beam' is not allowed for a force load (it acts at a "
                          "'point')",
                          "inline.yaml:3:5: error: loads[0]: missing required key 'point'",
                          "inline.yaml:7:5: error: loads[1]: 'point' is not allowed for a distributed_force load (it "
                          "acts along a 'beam')",
                          "inline.yaml:6:5: error: loads[1]: missing required key 'beam'",
                          "inline.yaml:11:5: error: loads[2]: 'follower' is not allowed for gravity",
                          "inline.yaml:12:11: error: loads[3]: unknown type 'torque'; valid: force, moment, gravity, "
                          "distributed_force, distributed_moment, active_stress",
                          "inline.yaml:15:5: error: loads[4]: missing required key 'type'",
                          "inline.yaml:15:5: error: loads[4]: missing required key 'value'"));
}

TEST(LoadSpec, RejectsUnknownSupportType) {
  const std::string yaml = std::string(kMinimal) + R"(supports:
  - point: arm.start
    type: clmap
)";
  EXPECT_EQ(single_error(yaml),
            "inline.yaml:10:11: error: supports[0]: unknown type 'clmap' (did you mean 'clamp'?); valid: clamp, pin");
}

TEST(LoadSpec, RejectsBadAnalysisType) {
  const std::string yaml = std::string(kMinimal) + R"(analysis:
  type: dinamic
)";
  EXPECT_EQ(single_error(yaml),
            "inline.yaml:9:9: error: analysis: unknown type 'dinamic' (did you mean 'dynamic'?); valid: static, dynamic");
}

TEST(LoadSpec, AnalysisKeysMustMatchItsType) {
  // A static setting in a dynamic analysis (or the reverse) is an error, never silently ignored.
  const std::string dyn = std::string(kMinimal) + R"(analysis:
  type: dynamic
  duration: 1.0
  step: 0.01
  load_steps: 10
)";
  EXPECT_EQ(single_error(dyn), "inline.yaml:12:3: error: analysis: 'load_steps' is not allowed for a dynamic analysis");
  const std::string sta = std::string(kMinimal) + R"(analysis:
  type: static
  rho_inf: 0.5
)";
  EXPECT_EQ(single_error(sta), "inline.yaml:10:3: error: analysis: 'rho_inf' is not allowed for a static analysis");
  const std::string missing = std::string(kMinimal) + "analysis: {type: dynamic, step: 0.01}\n";
  EXPECT_THAT(single_error(missing), HasSubstr("missing required key 'duration'"));
}

TEST(LoadSpec, ReadsDynamicAnalysisAndProfiles) {
  const std::string yaml = std::string(kMinimal) + R"(analysis:
  type: dynamic
  duration: 2.0
  step: 0.005
  output_interval: 0.1
  rho_inf: 0.8
  adaptive: false
)";
  Loaded l = load(yaml);
  ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  EXPECT_EQ(l.spec.analysis.type, "dynamic");
  EXPECT_DOUBLE_EQ(l.spec.analysis.dynamics.duration, 2.0);
  EXPECT_DOUBLE_EQ(l.spec.analysis.dynamics.step, 0.005);
  EXPECT_DOUBLE_EQ(l.spec.analysis.dynamics.output_interval, 0.1);
  EXPECT_DOUBLE_EQ(l.spec.analysis.dynamics.rho_inf, 0.8);
  EXPECT_FALSE(l.spec.analysis.dynamics.adaptive);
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
  EXPECT_THAT(sink.errors()[0].format(), HasSubstr("not a regular file"));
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

// ---------------------------------------------------------------------------------------------
// surfaces: CAD meshes bound to a beam or a rigid body; mesh paths are relative to the model file.

namespace rf::model {
namespace {

constexpr char kTwoItems[] = R"(
beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 4
    section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}
rigid_bodies:
  - {name: hub, mass: 1, inertia: [1, 1, 1], position: [0, 0, 0]}
surfaces:
)";

// Writes `yaml` as DIR/model.yaml next to an (empty) DIR/parts/arm.stl and loads it from there.
Loaded load_in_dir(const std::string& yaml, std::string* path_out = nullptr) {
  const auto dir = rf::test::fresh_temp_dir("rodforge_read_spec_test", "surfaces");
  std::filesystem::create_directories(dir / "parts");
  std::ofstream(dir / "parts" / "arm.stl") << "solid x\nendsolid x\n";
  const auto path = (dir / "model.yaml").string();
  std::ofstream(path) << yaml;
  if (path_out) *path_out = path;
  Loaded l;
  l.spec = read_spec(path, l.sink);
  return l;
}

TEST(LoadSpecSurfaces, ReadsBeamAndBodySurfaces) {
  const Loaded l = load_in_dir(std::string(kTwoItems) +
                               "  - {name: arm_skin, mesh: parts/arm.stl, beam: arm}\n"
                               "  - {name: hub_shell, mesh: parts/arm.stl, body: hub}\n"
                               "  - {name: base, mesh: parts/arm.stl, body: ground}\n");
  ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  ASSERT_EQ(l.spec.surfaces.size(), 3u);
  EXPECT_EQ(l.spec.surfaces[0].name, "arm_skin");
  EXPECT_EQ(l.spec.surfaces[0].mesh, "parts/arm.stl");
  EXPECT_EQ(l.spec.surfaces[0].beam, "arm");
  EXPECT_EQ(l.spec.surfaces[0].body, "");
  EXPECT_EQ(l.spec.surfaces[1].body, "hub");
  EXPECT_EQ(l.spec.surfaces[1].mesh_src.line, 12);
  EXPECT_FALSE(l.spec.surfaces[1].on_ground());
  EXPECT_TRUE(l.spec.surfaces[2].on_ground());  // a static part, as in joints' 'a: ground'
}

TEST(LoadSpecSurfaces, ReportsEachProblemAtItsPlace) {
  std::string path;
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: arm, colour: red}\n", &path);
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), MatchesRegex(".*model.yaml:11:47: error: surfaces\\[0\\] 's': unknown key 'colour'.*"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: arm, body: hub}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:47: error: surfaces[0] 's': 'body' is not allowed together with 'beam'"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:5: error: surfaces[0] 's': missing required key 'beam', 'beams' or 'body'"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/nothere.stl, beam: arm}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:21: error: surfaces[0] 's': mesh: no such file '"));
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("parts/nothere.stl'"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: amr}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":11:42: error: surfaces[0] 's': unknown beam 'amr' (did you mean 'arm'?)"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: hub}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("'hub' is a rigid body, not a beam (write 'body: hub')"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  - {name: s, mesh: parts/arm.stl, beam: arm}\n"
                                                          "  - {name: t, mesh: parts/arm.stl, beam: arm}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr(":12:42: error: surfaces[1] 't': beam 'arm' already carries surfaces[0]"));
  }
  {
    const Loaded l = load_in_dir(std::string(kTwoItems) + "  name: s\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("surfaces: expected a list"));
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

// A branched soft part's surface on all its beams (`beams:`): each name checked at its own place.
TEST(LoadSpecSurfaces, BranchedPartOnSeveralBeams) {
  const std::string three = std::string(kTwoItems).substr(0, std::string(kTwoItems).find("rigid_bodies:")) +
                            "  - {name: arm_2, start: [1, 0, 0], end: [2, 0, 0], elements: 2, section: {EA: 1, GA2: 1, "
                            "GA3: 1, GJ: 1, EI2: 1, EI3: 1}}\n"
                            "rigid_bodies:\n  - {name: hub, mass: 1, inertia: [1, 1, 1], position: [0, 0, 0]}\n"
                            "surfaces:\n";
  std::string path;
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, arm_2]}\n", &path);
    ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
    ASSERT_EQ(l.spec.surfaces.size(), 1u);
    EXPECT_EQ(l.spec.surfaces[0].beams, (std::vector<std::string>{"arm", "arm_2"}));
    EXPECT_TRUE(l.spec.surfaces[0].beam.empty());
    EXPECT_FALSE(l.spec.surfaces[0].on_ground());
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, amr_2]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(),
                HasSubstr(":12:49: error: surfaces[0] 'y': unknown beam 'amr_2' (did you mean 'arm_2'?); known: arm, arm_2"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: []}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(),
                HasSubstr(":12:43: error: surfaces[0] 'y': beams: expected a non-empty list of beam names"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beam: arm, beams: [arm_2]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("surfaces[0] 'y': 'beams' is not allowed together with 'beam'"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, hub]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("'hub' is a rigid body, not a beam (write 'body: hub')"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, arm]}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("beams[1]: beam 'arm' is listed twice"));
  }
  {
    const Loaded l = load_in_dir(three + "  - {name: y, mesh: parts/arm.stl, beams: [arm, arm_2]}\n"
                                         "  - {name: z, mesh: parts/arm.stl, beam: arm_2}\n");
    ASSERT_EQ(l.sink.error_count(), 1) << l.sink.format_all();
    EXPECT_THAT(l.sink.errors()[0].format(), HasSubstr("surfaces[1] 'z': beam 'arm_2' already carries surfaces[0]"));
  }
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

}  // namespace
}  // namespace rf::model
