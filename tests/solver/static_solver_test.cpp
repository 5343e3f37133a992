// tests/solver/static_solver_test.cpp — the static solver's pieces: load increments by hand with step_static
// repeat solve_static bit for bit, and the entry points reject bad arguments by name.
#include "solver/static_solver.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "common/format_number.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "tests/test_utils/compile_yaml.hpp"
#include "tests/test_utils/process.hpp"

using namespace rf;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// A cantilever rolled up by a follower tip moment, with a sprung revolute joint in the middle: 1.5 rad of bending
// in each half and 3.75 rad in the joint (several increments, the secant predictor, cut-backs, multipliers and
// a joint coordinate past pi).
constexpr char kRollUp[] = R"(beams:
  - {name: a, start: [0, 0, 0], end: [0.5, 0, 0], elements: 10,
     section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}}
  - {name: b, start: [0.5, 0, 0], end: [1, 0, 0], elements: 10,
     section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}}
supports: [{point: a.start, type: clamp}]
joints: [{name: knee, type: revolute, a: a.end, b: b.start, position: [0.5, 0, 0], axis: [0, 1, 0], stiffness: 0.8}]
loads: [{type: moment, point: b.end, value: [0, -3.0, 0], follower: true}]
)";

using rf::test::compile;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no std::invalid_argument";
}

struct Increment {
  int iterations = 0;
  solver::State state;
  Eigen::VectorXd reactions;
};

void expect_identical(const solver::State& a, const solver::State& b) {
  ASSERT_EQ(a.X_WN.size(), b.X_WN.size());
  EXPECT_EQ(a.load_factor, b.load_factor);
  for (size_t n = 0; n < a.X_WN.size(); ++n)
    EXPECT_TRUE(a.X_WN[n].R == b.X_WN[n].R && a.X_WN[n].p == b.X_WN[n].p) << "node " << n;
  EXPECT_TRUE(a.lambda == b.lambda);
  ASSERT_EQ(a.joint_q.size(), b.joint_q.size());
  for (size_t j = 0; j < a.joint_q.size(); ++j)
    EXPECT_TRUE(a.joint_q[j] == b.joint_q[j] || (std::isnan(a.joint_q[j]) && std::isnan(b.joint_q[j])));
}

}  // namespace

TEST(StepStatic, ByHandRepeatsSolveStatic) {
  const solver::Model m = compile(kRollUp);
  solver::StaticOptions o;  // one increment asked for: the step control has to cut and grow it
  std::vector<Increment> steps;
  const solver::StaticResult r = solver::solve_static(m, o, [&](const solver::StaticStep& s) {
    steps.push_back({s.iterations, *s.state, s.ws->g - s.ws->f});
  });
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_GT(r.steps, 3);
  ASSERT_EQ(steps.size(), static_cast<size_t>(r.steps + 1));
  EXPECT_GT(std::abs(steps.back().state.joint_q[0]), M_PI);  // continuous past pi

  solver::Workspace ws = solver::make_workspace(m);
  solver::State s = solver::make_state(m);
  expect_identical(s, steps[0].state);
  int k = 1, rejected = 0, iterations = 0;
  while (s.load_factor < 1.0) {
    const solver::IncrementReport inc = solver::step_static(m, s, ws, o);
    ASSERT_TRUE(inc.converged) << inc.failure;
    ASSERT_LT(k, static_cast<int>(steps.size()));
    expect_identical(s, steps[k].state);
    EXPECT_EQ(inc.iterations, steps[k].iterations);
    EXPECT_TRUE((ws.g - ws.f) == steps[k].reactions);
    rejected += inc.rejected;
    iterations += inc.newton_iterations;
    ++k;
  }
  EXPECT_EQ(k, r.steps + 1);
  EXPECT_GT(r.rejected_steps, 0) << r.message;  // the cut-back was exercised
  EXPECT_EQ(rejected, r.rejected_steps);
  EXPECT_EQ(iterations, r.newton_iterations);
  EXPECT_TRUE(s.lambda == r.constraint_forces);
}

TEST(StepStatic, StopsAtFullLoad) {
  const solver::Model m = compile(kRollUp);
  solver::Workspace ws = solver::make_workspace(m);
  solver::State s = solver::make_state(m);
  s.load_factor = 1.0;
  EXPECT_EQ(error_of([&] { solver::step_static(m, s, ws, {}); }),
            "state.load_factor must be below 1 (the loads are fully applied), got 1");
}

TEST(StaticChecks, OptionsOutOfRangeAreNamed) {
  const solver::Model m = compile(kRollUp);
  const auto message = [&](const std::function<void(solver::StaticOptions&)>& edit) {
    solver::StaticOptions o;
    edit(o);
    return error_of([&] { solver::solve_static(m, o); });
  };
  EXPECT_EQ(message([](auto& o) { o.load_steps = 0; }), "StaticOptions::load_steps must be at least 1, got 0");
  EXPECT_EQ(message([](auto& o) { o.max_load_steps = -2; }),
            "StaticOptions::max_load_steps must be at least 1, got -2");
  EXPECT_EQ(message([](auto& o) { o.min_step = 0.0; }), "StaticOptions::min_step must be in (0, 1], got 0");
  EXPECT_EQ(message([](auto& o) { o.min_step = 2.0; }), "StaticOptions::min_step must be in (0, 1], got 2");
  EXPECT_EQ(message([](auto& o) { o.max_iterations = 0; }), "StaticOptions::max_iterations must be at least 1, got 0");
  EXPECT_EQ(message([](auto& o) { o.residual_tolerance = -1e-10; }),
            "StaticOptions::residual_tolerance must be positive and finite, got -1e-10");
  EXPECT_EQ(message([](auto& o) { o.increment_tolerance = INFINITY; }),
            "StaticOptions::increment_tolerance must be positive and finite, got inf");
}

TEST(StaticChecks, StepStaticChecksTheState) {
  const solver::Model m = compile(kRollUp);
  solver::Workspace ws = solver::make_workspace(m);
  const solver::State s0 = solver::make_state(m);
  solver::State s = s0;
  s.X_WN.resize(3);
  EXPECT_EQ(error_of([&] { solver::step_static(m, s, ws, {}); }),
            "wrong argument size: expected " + std::to_string(m.n_nodes) +
                ", got 3 / hint: state.X_WN (node poses, n_nodes)");
  s = s0;
  s.joint_q.clear();
  EXPECT_EQ(error_of([&] { solver::step_static(m, s, ws, {}); }),
            "wrong argument size: expected 1, got 0 / hint: state.joint_q (joint coordinates, n_joints)");
  s = s0;
  s.X_WN[4].R(1, 2) = NAN;
  EXPECT_EQ(error_of([&] { solver::step_static(m, s, ws, {}); }), "state.X_WN[4] is not finite");
  s = s0;
  s.load_factor = NAN;
  EXPECT_EQ(error_of([&] { solver::step_static(m, s, ws, {}); }), "state.load_factor must be finite, got nan");
}

// A stop flag raised during increment 2 ends the solve after it, at the state reached, as an interruption.
TEST(SolveStatic, StopsAfterTheIncrementDuringWhichTheStopFlagWasRaised) {
  const solver::Model m = compile(kRollUp);
  std::atomic<bool> stop{false};
  solver::StaticOptions o;
  o.load_steps = 10;
  o.stop = &stop;
  std::vector<double> load_factors;
  const solver::StaticResult r = solver::solve_static(m, o, [&](const solver::StaticStep& s) {
    load_factors.push_back(s.load_factor);
    if (s.step == 2) stop = true;
  });
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.steps, 2);
  ASSERT_EQ(load_factors.size(), 3u);  // the reference and two increments
  EXPECT_EQ(r.load_factor, load_factors.back());
  EXPECT_LT(r.load_factor, 1.0);
  EXPECT_EQ(r.message, "interrupted at load factor " + rf::format_significant(r.load_factor, 6) +
                           " after 2 load increments");
}

// A singular unloaded stiffness is explained by the motion that costs no energy: the joints of a mechanism it
// turns, or the parts it moves as a rigid body.
TEST(SolveStatic, ASingularStiffnessNamesTheMechanismsJointsOrTheFloatingPart) {
  // The four-bar sample (rigid links on revolute joints): one free coordinate, which turns all four joints.
  const solver::Model four_bar =
      compile(rf::test::read_text(rf::test::source_path("samples/dynamics/four_bar.yaml")), "four_bar.yaml");
  const solver::StaticResult r = solver::solve_static(four_bar, {});
  EXPECT_FALSE(r.converged);
  EXPECT_THAT(r.message, HasSubstr("turns joints 'j0', 'j1', 'j2', 'j3' and moves 'crank', 'coupler', 'rocker'"));
  EXPECT_THAT(r.message, HasSubstr("a mechanism"));

  // A clamped beam and a second beam held by nothing: only the second one floats.
  const solver::Model floating = compile(R"(beams:
  - {name: held, start: [0, 0, 0], end: [1, 0, 0], elements: 4,
     section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}}
  - {name: loose, start: [0, 1, 0], end: [1, 1, 0], elements: 4,
     section: {EA: 1.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 1.0, EI2: 1.0, EI3: 1.0}}
supports: [{point: held.start, type: clamp}]
loads: [{type: force, point: held.end, value: [0, 0, -1.0]}]
)");
  const solver::StaticResult f = solver::solve_static(floating, {});
  EXPECT_FALSE(f.converged);
  EXPECT_THAT(f.message, HasSubstr("it moves 'loose' as a rigid body"));
  EXPECT_THAT(f.message, Not(HasSubstr("'held'")));
}
