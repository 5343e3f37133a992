// tests/model/compile_model_test.cpp — model files compiled and solved: the geometry forms, shared
// nodes, rigid bodies, load kinds and full section matrices give the results they must; and every
// cross-reference error points at the YAML.
#include "model/compile_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/lie/se3.hpp"
#include "solver/static_solver.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/solve_sample.hpp"

using namespace rf;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

struct Result {
  solver::Model model;
  solver::StaticResult r;
  SE3 pose(const std::string& name) const {
    for (const auto& p : model.points)
      if (p.name == name) return solver::point_pose(model, r.X_WN, p);
    ADD_FAILURE() << "no point " << name;
    return {};
  }
};

Result solve_yaml(const std::string& yaml) {
  DiagnosticSink sink;
  model::Spec spec = model::read_spec_from_string(yaml, "inline.yaml", sink);
  Result res;
  if (!sink.has_errors()) res.model = model::compile_model(spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  if (sink.has_errors()) return res;
  res.r = solver::solve_static(res.model, rf::test::static_options(spec.analysis.statics));
  EXPECT_TRUE(res.r.converged) << res.r.message;
  return res;
}

std::string compile_errors(const std::string& yaml) {
  DiagnosticSink sink;
  model::Spec spec = model::read_spec_from_string(yaml, "inline.yaml", sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  model::compile_model(spec, sink);
  EXPECT_TRUE(sink.has_errors());
  return sink.format_all();
}

constexpr char kSection[] = "{EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}";

std::string fmt(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

}  // namespace

TEST(CompileModel, FullStiffnessMatrixEqualsRotatedPrincipalAxes) {
  // Section with EI2 = 1, EI3 = 4, GJ = 0.7, shear/axial 1e4, principal axes turned by 0.4 rad about x
  // (through the z_axis hint), against the same section written as a full 6x6 matrix
  // Q C Q^T, Q = diag(R_x, R_x), in the default axes. A skew tip load bends both ways and twists.
  const double t = 0.4, c = std::cos(t), s = std::sin(t);
  Mat3 R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  Mat6 Q = Mat6::Zero();
  Q.topLeftCorner<3, 3>() = R;
  Q.bottomRightCorner<3, 3>() = R;
  const Mat6 C = Vec6(1e4, 1e4, 1e4, 0.7, 1.0, 4.0).asDiagonal();
  const Mat6 CB = Q * C * Q.transpose();
  std::string rows;
  for (int i = 0; i < 6; ++i) {
    rows += "[";
    for (int j = 0; j < 6; ++j) rows += fmt(CB(i, j)) + (j < 5 ? ", " : "");
    rows += i < 5 ? "], " : "]";
  }
  const std::string tail = R"(
supports: [{point: b.start, type: clamp}]
loads: [{type: force, point: b.end, value: [0, 0.8, -1.5]}]
)";
  const Result a = solve_yaml(R"(beams:
  - name: b
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 12
    z_axis: [0, )" + fmt(-s) + ", " + fmt(c) + R"(]
    section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 0.7, EI2: 1.0, EI3: 4.0}
)" + tail);
  const Result b = solve_yaml(R"(beams:
  - name: b
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 12
    section: {stiffness: [)" + rows + R"(]}
)" + tail);
  EXPECT_LT((a.pose("b.end").p - b.pose("b.end").p).norm(), 1e-9);
  EXPECT_GT(std::abs(a.pose("b.end").p.y()), 0.1);  // it did bend sideways
}

TEST(CompileModel, PolylineOnACircleEqualsTheArc) {
  // Points exactly on the quarter circle, one element per segment: the vertex tangents (bisectors) are
  // the exact tangents, so the model is the arc of samples/benchmarks/curved_arc_end_moment.yaml.
  std::string pts;
  const int n = 8;
  for (int i = 0; i <= n; ++i) {
    const double a = M_PI / 2 * i / n;
    pts += "[" + fmt(std::cos(a)) + ", " + fmt(std::sin(a)) + ", 0]" + (i < n ? ", " : "");
  }
  const std::string common = std::string("    elements: 8\n    section: ") + kSection + R"(
supports: [{point: arc.start, type: clamp}]
loads: [{type: moment, point: arc.end, value: [0, 0, 1.0]}]
)";
  const Result poly = solve_yaml("beams:\n  - name: arc\n    points: [" + pts + "]\n" + common);
  const Result arc = solve_yaml(
      "beams:\n  - name: arc\n    start: [1, 0, 0]\n    arc: {center: [0, 0, 0], axis: [0, 0, 1], angle_deg: 90}\n" + common);
  EXPECT_LT((poly.pose("arc.end").p - arc.pose("arc.end").p).norm(), 1e-10);
  EXPECT_LT(poly.pose("arc.end").p.norm(), 1e-9);
}

TEST(CompileModel, BeamsJoinedEndToStartEqualOneBeam) {
  const std::string loads = R"(
supports: [{point: a.start, type: clamp}]
loads: [{type: force, point: TIP, value: [0, 0, -3.0]}]
)";
  std::string one = std::string("beams:\n  - name: a\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: 10\n    section: ") +
                    kSection + loads;
  one.replace(one.find("TIP"), 3, "a.end");
  std::string two = std::string("beams:\n  - name: a\n    start: [0, 0, 0]\n    end: [0.4, 0, 0]\n    elements: 4\n    section: ") +
                    kSection + "\n  - name: b\n    start: a.end\n    end: [1, 0, 0]\n    elements: 6\n    section: " +
                    kSection + loads;
  two.replace(two.find("TIP"), 3, "b.end");
  const Result r1 = solve_yaml(one), r2 = solve_yaml(two);
  EXPECT_EQ(r2.model.n_nodes, 11);  // the joint node is shared
  EXPECT_LT((r1.pose("a.end").p - r2.pose("b.end").p).norm(), 1e-10);
  EXPECT_LT((r1.pose("a.4").p - r2.pose("b.start").p).norm(), 1e-10);
}

TEST(CompileModel, RightAngleFrameSharesANodeWithAnOffsetFrame) {
  // Two beams at 90 degrees meeting at a node; the second's section frame is offset from the node's.
  // Global equilibrium of the clamp reaction checks the offset handling.
  const Result r = solve_yaml(std::string("beams:\n  - name: a\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: 6\n    section: ") +
                              kSection + "\n  - name: b\n    start: a.end\n    end: [1, 1, 0]\n    elements: 6\n    section: " +
                              kSection + R"(
supports: [{point: a.start, type: clamp}]
loads: [{type: force, point: b.end, value: [0, 0, -0.5]}]
)");
  const int n0 = r.model.points[0].node;
  const SE3 root = r.pose("a.start"), tip = r.pose("b.end");
  const Vec3 F = root.R * r.r.reactions.segment<3>(6 * n0), M = root.R * r.r.reactions.segment<3>(6 * n0 + 3);
  const Vec3 P(0, 0, -0.5);
  EXPECT_LT((F + P).norm(), 1e-8);
  EXPECT_LT((M + (tip.p - root.p).cross(P)).norm(), 1e-8);
  EXPECT_LT(tip.p.z(), -0.1);  // bending plus torsion of the first beam
}

TEST(CompileModel, RigidBodyAtTheTipUnderGravityActsAsATipLoad) {
  // A 1.02 kg body at the tip of a massless cantilever under g = 9.81 equals a 10 N tip force.
  const std::string beam = "beams:\n  - name: arm\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: 20\n"
                           "    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0}\n";
  const Result body = solve_yaml(beam + R"(rigid_bodies:
  - {name: weight, mass: 1.0193679918450561, inertia: [1.0e-3, 1.0e-3, 1.0e-3], position: [1, 0, 0], attached_to: arm.end}
supports: [{point: arm.start, type: clamp}]
loads: [{type: gravity, value: [0, 0, -9.81]}]
)");
  const Result force = solve_yaml(beam + R"(supports: [{point: arm.start, type: clamp}]
loads: [{type: force, point: arm.end, value: [0, 0, -10.0]}]
)");
  EXPECT_LT((body.pose("weight").p - force.pose("arm.end").p).norm(), 1e-9);
}

TEST(CompileModel, LumpedDistributedLoadGivesQL4Over8EI) {
  // Small-deflection cantilever under a uniform dead load q: w = q L^4 / (8 EI) + q L^2 / (2 GA)
  // (Timoshenko). With loads lumped to element ends and constant-strain elements the tip deflection is
  // already exact at the nodes; what remains is the geometric nonlinearity, about (w/L)^2 = 1e-8.
  for (int n : {3, 10, 40}) {
    const Result r = solve_yaml("beams:\n  - name: arm\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: " +
                                std::to_string(n) + R"(
    section: {EA: 1.0e9, GA2: 1.0e9, GA3: 1.0e9, GJ: 100.0, EI2: 100.0, EI3: 100.0}
supports: [{point: arm.start, type: clamp}]
loads: [{type: distributed_force, beam: arm, value: [0, 0, -0.08]}]
)");
    const double w = -r.pose("arm.end").p.z(), exact = 0.08 / (8 * 100.0) + 0.08 / (2 * 1.0e9);
    EXPECT_NEAR(w / exact, 1.0, 2e-8) << n;
  }
}

TEST(CompileModel, GravityOnABeamEqualsItsWeightAsADistributedLoad) {
  const std::string head = "beams:\n  - name: arm\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: 16\n"
                           "    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.5}\n"
                           "supports: [{point: arm.start, type: clamp}]\n";
  const Result g = solve_yaml(head + "loads: [{type: gravity, value: [0, 0, -9.81]}]\n");
  const Result q = solve_yaml(head + "loads: [{type: distributed_force, beam: arm, value: [0, 0, -4.905]}]\n");
  EXPECT_LT((g.pose("arm.end").p - q.pose("arm.end").p).norm(), 1e-12);
  EXPECT_LT(g.pose("arm.end").p.z(), -0.1);
}

TEST(CompileModel, FollowerAndDeadMomentAgreeInPlaneRollUp) {
  const Result r = solve_yaml(std::string("beams:\n  - name: s\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: 6\n    section: ") +
                              kSection + R"(
supports: [{point: s.start, type: clamp}]
loads: [{type: moment, point: s.end, value: [0, -6.283185307179586, 0], follower: true}]
)");
  EXPECT_LT(r.pose("s.end").p.norm(), 1e-8);
}

TEST(CompileModel, ProppedCantileverPinReaction) {
  // Clamped at the root, pinned at the tip, uniform load q (small deflection): the pin carries 3 q L / 8
  // (Euler-Bernoulli; shear stiffness 1e9 makes the Timoshenko correction negligible).
  const Result r = solve_yaml(R"(beams:
  - name: b
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 40
    section: {EA: 1.0e9, GA2: 1.0e9, GA3: 1.0e9, GJ: 100.0, EI2: 100.0, EI3: 100.0}
supports: [{point: b.start, type: clamp}, {point: b.end, type: pin}]
loads: [{type: distributed_force, beam: b, value: [0, 0, -0.08]}]
)");
  const int tip = r.model.points[40].node;  // b.40
  const Vec3 F = r.pose("b.end").R * r.r.reactions.segment<3>(6 * tip);
  // The reaction also carries the load lumped onto the pin itself; the total is 3 q L / 8 (to 2e-4 at
  // 40 elements: the lumped load's discretisation error).
  EXPECT_NEAR(F.z() / (3.0 * 0.08 / 8.0), 1.0, 2e-4);
  EXPECT_NEAR(r.pose("b.end").p.z(), 0.0, 1e-15);
}

TEST(CompileModel, ReferenceErrorsPointAtTheYaml) {
  const std::string base = std::string("beams:\n  - name: arm\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: 4\n    section: ") + kSection + "\n";
  EXPECT_THAT(compile_errors(base + "supports: [{point: arm.strat, type: clamp}]\n"),
              HasSubstr("inline.yaml:7:20: error: supports[0]: unknown point 'arm.strat' (did you mean 'arm.start'?)"));
  EXPECT_THAT(compile_errors(base + "loads: [{type: distributed_force, beam: amr, value: [0, 0, 1]}]\n"),
              HasSubstr("unknown beam 'amr' (did you mean 'arm'?)"));
  EXPECT_THAT(compile_errors(base + "outputs: {points: [arm.9]}\n"), HasSubstr("unknown point 'arm.9'"));
  EXPECT_THAT(compile_errors(std::string("beams:\n  - name: a\n    start: b.end\n    end: [1, 0, 0]\n    elements: 2\n    section: ") + kSection +
                             "\n  - name: b\n    start: a.end\n    end: [2, 0, 0]\n    elements: 2\n    section: " + kSection + "\n"),
              HasSubstr("cycle"));
  EXPECT_THAT(compile_errors(base + "rigid_bodies: [{name: hub, mass: 1, inertia: [1, 1, 1], position: [1.5, 0, 0], attached_to: arm.end}]\n"
                                    "supports: [{point: hub, type: pin}]\n"),
              HasSubstr("is offset from its node"));
  EXPECT_THAT(compile_errors("beams:\n  - name: arc\n    start: [1, 0, 0]\n    arc: {center: [0, 0, 0], axis: [0, 0, 1], angle_deg: 300}\n"
                             "    elements: 1\n    section: " + std::string(kSection) + "\n"),
              HasSubstr("turns by more than 2.5 rad; use more elements"));
}

namespace rf::model {
namespace {

// A beam given station by station (as `rodforge build` writes it): one element per pair of stations, each
// taking the mean of its two stations' sections, and a station's z axis setting its frame.
TEST(CompileModelStations, ElementsAverageTheirStations) {
  constexpr char kYaml[] = R"(
beams:
  - name: taper
    stations:
      - {position: [0, 0, 0], z_axis: [0, 1, 0], section: {EA: 3.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 4.0, EI3: 2.0, mass_per_length: 2.0, rotary_inertia: [0.2, 0.1, 0.1]}}
      - {position: [1, 0, 0], z_axis: [0, 1, 0], section: {EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 2.0, EI3: 1.0, mass_per_length: 1.0, rotary_inertia: [0.1, 0.05, 0.05]}}
      - {position: [2, 0, 0], z_axis: [0, 1, 0], section: {EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 2.0, EI3: 1.0, mass_per_length: 1.0, rotary_inertia: [0.1, 0.05, 0.05]}}
supports:
  - {point: taper.start, type: clamp}
)";
  DiagnosticSink sink;
  const Spec spec = read_spec_from_string(kYaml, "inline.yaml", sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const solver::Model m = compile_model(spec, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(m.n_elements, 2);
  EXPECT_DOUBLE_EQ(m.elem_stiffness[0](0, 0), 2.0);
  EXPECT_DOUBLE_EQ(m.elem_stiffness[0](4, 4), 3.0);
  EXPECT_DOUBLE_EQ(m.elem_stiffness[1](4, 4), 2.0);
  EXPECT_DOUBLE_EQ(m.elem_mass[0](0), 1.5);
  EXPECT_DOUBLE_EQ(m.elem_length[0], 1.0);
  // z axis of the sections along world y, so the section y axis is world -z.
  const SE3 X_W0 = m.node_X0[m.elem_node_a[0]] * m.elem_X_NA[0];
  EXPECT_NEAR((X_W0.R.col(2) - Vec3::UnitY()).norm(), 0.0, 1e-12);
}

TEST(CompileModelStations, StationsExcludeOtherGeometryAndSections) {
  constexpr char kYaml[] = R"(
beams:
  - name: b
    elements: 3
    stations:
      - {position: [0, 0, 0], section: {EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 1.0, EI3: 1.0}}
      - {position: [0, 0, 0], section: {EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 1.0, EI3: 1.0}}
)";
  DiagnosticSink sink;
  read_spec_from_string(kYaml, "inline.yaml", sink);
  const std::string all = sink.format_all();
  EXPECT_THAT(all, ::testing::HasSubstr("'elements' is not allowed together with 'stations'"));
  EXPECT_THAT(all, ::testing::HasSubstr("stations[1]: same position as the previous station"));
}

}  // namespace
}  // namespace rf::model

// Two identical fixed joints closing a loop (a four-bar whose last revolute joint became two welds): the first
// weld does real work, with the loop's repeated out-of-plane rows left out; only the second is the duplicate.
// Removing the one reported leaves a model that compiles with the same number of constraints.
TEST(CompileModel, OfTwoIdenticalJointsInALoopOnlyTheLaterIsTheDuplicate) {
  // In the y-z plane, so that the first row of a weld (along x) is one of the loop's repeated rows.
  const std::string loop = R"(rigid_bodies:
  - {name: crank, mass: 0.2, inertia: [7.0e-4, 7.0e-4, 1.0e-4], position: [0, 0.1, 0]}
  - {name: coupler, mass: 0.6, inertia: [1.8e-2, 1.8e-2, 1.0e-4], position: [0, 0.2, 0.3]}
  - {name: rocker, mass: 0.5, inertia: [1.0e-2, 1.0e-2, 1.0e-4], position: [0, 0.1, 0.6]}
joints:
  - {name: j0, type: revolute, a: ground, b: crank, position: [0, 0, 0], axis: [1, 0, 0]}
  - {name: j1, type: revolute, a: crank, b: coupler, position: [0, 0.2, 0], axis: [1, 0, 0]}
  - {name: j2, type: revolute, a: coupler, b: rocker, position: [0, 0.2, 0.6], axis: [1, 0, 0]}
  - {name: weld_1, type: fixed, a: ground, b: rocker, position: [0, 0, 0.6]}
)";
  const auto both =
      test::compile_yaml(loop + "  - {name: weld_2, type: fixed, a: ground, b: rocker, position: [0, 0, 0.6]}\n",
                         "inline.yaml", test::Expect::errors_allowed);
  EXPECT_THAT(both.diagnostics, HasSubstr("joint 'weld_2' adds no constraint"));
  EXPECT_THAT(both.diagnostics, Not(HasSubstr("joint 'weld_1' adds no constraint")));
  const auto one = test::compile_yaml(loop);
  ASSERT_TRUE(one.ok) << one.diagnostics;
  EXPECT_EQ(one.model.constraints.size(), 18u);  // the three bodies held: 3 x 6 independent rows
}
