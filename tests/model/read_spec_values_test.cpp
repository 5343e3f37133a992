// tests/model/read_spec_values_test.cpp — the model-file reader on bad values: the message and file:line:col of
// each wrong type, out-of-range number, malformed matrix or name, and of forms that exclude each other.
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
#include "tests/model/read_spec_test_util.hpp"

namespace rf::model {
namespace {

using namespace read_spec_testing;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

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

// outputs.formats: known names once each, in a list that is not empty; misspelt ones get the nearest.
TEST(LoadSpec, OutputFormatsAreKnownNamesOnce) {
  const std::string beam = R"(
beams:
  - {name: arm, start: [0, 0, 0], end: [1, 0, 0], elements: 1, section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, EI3: 1}}
outputs:
)";
  const Loaded good = load(beam + "  formats: [csv, stl]\n");
  EXPECT_THAT(errors(good.sink), ElementsAre());
  EXPECT_THAT(good.spec.outputs.formats, ElementsAre("csv", "stl"));
  EXPECT_EQ(good.spec.outputs.formats_src.line, 5);
  EXPECT_THAT(load(beam).spec.outputs.formats, ElementsAre());  // the default: model::kDefaultOutputFormats
  EXPECT_THAT(errors(load(beam + "  formats: [csv, vtx, csv]\n").sink),
              ElementsAre("inline.yaml:5:18: error: outputs: formats[1]: unknown output format 'vtx' (did you mean "
                          "'vtk'?); formats: csv, vtk, animation, report, png, stl, obj, ply, 3mf, gltf, glb",
                          "inline.yaml:5:23: error: outputs: formats[2]: 'csv' is listed twice"));
  EXPECT_THAT(errors(load(beam + "  formats: []\n").sink),
              ElementsAre(HasSubstr("inline.yaml:5:12: error: outputs: formats: expected a list of output formats")));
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
  EXPECT_EQ(
      single_error(yaml),
      "inline.yaml:9:9: error: analysis: unknown type 'dinamic' (did you mean 'dynamic'?); valid: static, dynamic, "
      "modal, linearize");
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

TEST(LoadSpec, ReadsModalAnalysis) {
  Loaded plain = load(std::string(kMinimal) + "analysis: {type: modal}\n");
  ASSERT_FALSE(plain.sink.has_errors()) << plain.sink.format_all();
  EXPECT_EQ(plain.spec.analysis.type, "modal");
  EXPECT_EQ(plain.spec.analysis.modal.modes, 10);
  EXPECT_EQ(plain.spec.analysis.modal.about, "reference");
  Loaded l = load(std::string(kMinimal) + R"(analysis:
  type: modal
  modes: 4
  about: static
  load_steps: 3
  max_iterations: 40
)");
  ASSERT_FALSE(l.sink.has_errors()) << l.sink.format_all();
  EXPECT_EQ(l.spec.analysis.modal.modes, 4);
  EXPECT_EQ(l.spec.analysis.modal.modes_src.line, 10);
  EXPECT_EQ(l.spec.analysis.modal.modes_src.column, 10);
  EXPECT_EQ(l.spec.analysis.modal.about, "static");
  EXPECT_EQ(l.spec.analysis.statics.load_steps, 3);
  EXPECT_EQ(l.spec.analysis.statics.max_iterations, 40);  // the static analysis's key, not the dynamic one's
}

TEST(LoadSpec, ChecksModalAnalysis) {
  const std::string head = std::string(kMinimal) + "analysis:\n  type: modal\n";
  EXPECT_EQ(single_error(head + "  modes: 0\n"), "inline.yaml:10:10: error: analysis: modes must be >= 1, got 0");
  EXPECT_THAT(single_error(head + "  modes: 2.5\n"), HasSubstr("inline.yaml:10:10: error: analysis: modes"));
  EXPECT_EQ(single_error(head + "  about: statik\n"),
            "inline.yaml:10:10: error: analysis: unknown about 'statik' (did you mean 'static'?); valid: reference, "
            "static");
  // The static settings set the equilibrium of about: static; about the reference state they would do nothing.
  EXPECT_EQ(single_error(head + "  load_steps: 4\n"),
            "inline.yaml:10:3: error: analysis: 'load_steps' is not allowed for a modal analysis about the reference "
            "state (it sets the static equilibrium of 'about: static')");
  EXPECT_EQ(single_error(head + "  rho_inf: 0.5\n"),
            "inline.yaml:10:3: error: analysis: 'rho_inf' is not allowed for a modal analysis");
  EXPECT_EQ(single_error(std::string(kMinimal) + "analysis:\n  modes: 4\n"),
            "inline.yaml:9:3: error: analysis: 'modes' is not allowed for a static analysis");
}
}  // namespace
}  // namespace rf::model
