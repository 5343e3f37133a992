// tests/solver/dynamic_solver_test.cpp — the dynamic integrator's pieces: stepping by hand with step_dynamic
// repeats solve_dynamic's trajectory bit for bit, and the entry points reject bad arguments by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "common/format_number.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/dynamic_solver.hpp"
#include "tests/test_utils/compile_yaml.hpp"

using namespace rf;
using ::testing::HasSubstr;

namespace {

// A clamped flexible rod with a rigid bob on a sprung, damped hinge at its tip, falling under gravity:
// beam elements, a rigid body, joint multipliers and a continuous joint coordinate.
constexpr char kRodAndBob[] = R"(beams:
  - name: rod
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 6
    section: {EA: 1.0e5, GA2: 1.0e5, GA3: 1.0e5, GJ: 5.0, EI2: 5.0, EI3: 5.0, mass_per_length: 0.1,
              rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
rigid_bodies:
  - {name: bob, mass: 0.2, inertia: [0.001, 0.001, 0.001], position: [1.1, 0, 0]}
supports: [{point: rod.start, type: clamp}]
joints: [{name: hinge, type: revolute, a: rod.end, b: bob, position: [1, 0, 0], axis: [0, 1, 0],
          stiffness: 0.5, damping: 0.01}]
loads: [{type: gravity, value: [0, 0, -9.81]}]
)";

using rf::test::compile;

std::string dynamic_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no std::invalid_argument";
}

// A frame as solve_dynamic reports it, copied.
struct Frame {
  double time = 0.0, kinetic = 0.0, elastic = 0.0, gravitational = 0.0, external_work = 0.0, dissipated = 0.0,
         drive_work = 0.0;
  int iterations = 0;
  solver::State state;
};

Frame copy_frame(const solver::DynamicFrame& f) {
  Frame c{f.time, f.kinetic, f.elastic, f.gravitational, f.external_work, f.dissipated, f.drive_work,
          f.iterations, *f.state};
  return c;
}

// Exact equality, entry by entry (NaN joint coordinates compare equal to NaN).
void expect_same_state(const solver::State& a, const solver::State& b) {
  ASSERT_EQ(a.X_WN.size(), b.X_WN.size());
  EXPECT_EQ(a.time, b.time);
  for (size_t n = 0; n < a.X_WN.size(); ++n) {
    EXPECT_TRUE(a.X_WN[n].R == b.X_WN[n].R && a.X_WN[n].p == b.X_WN[n].p) << "node " << n << " at t = " << a.time;
    EXPECT_TRUE(a.v[n] == b.v[n]) << "node " << n;
    EXPECT_TRUE(a.vdot[n] == b.vdot[n]) << "node " << n;
    EXPECT_TRUE(a.a[n] == b.a[n]) << "node " << n;
  }
  EXPECT_TRUE(a.lambda == b.lambda);
  ASSERT_EQ(a.joint_q.size(), b.joint_q.size());
  for (size_t j = 0; j < a.joint_q.size(); ++j)
    EXPECT_TRUE(a.joint_q[j] == b.joint_q[j] || (std::isnan(a.joint_q[j]) && std::isnan(b.joint_q[j])));
}

// Steps by hand (initial_dynamic_state and step_dynamic, landing on the output times) and checks that every
// output frame and the final counts of solve_dynamic's run r are repeated exactly.
void compare_by_hand(const solver::Model& m, const solver::DynamicOptions& o, const solver::DynamicResult& r,
                     const std::vector<Frame>& frames) {
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_GT(r.steps, 10);

  solver::Workspace ws = solver::make_workspace(m);
  solver::State s = solver::initial_dynamic_state(m, ws);
  size_t frame = 0;
  expect_same_state(s, frames[frame++].state);
  const double dt = o.output_interval;
  double next_output = dt > 0.0 ? dt : INFINITY;
  int steps = 0, rejected = 0, iterations = 0, factorizations = 0;
  while (s.time < o.duration - 1e-12 * o.duration) {
    const solver::StepReport step = solver::step_dynamic(m, s, ws, o, next_output);
    ASSERT_TRUE(step.accepted) << step.failure;
    ++steps;
    rejected += step.rejected;
    iterations += step.newton_iterations;
    factorizations += step.factorizations;
    if (!step.on_output && dt > 0.0) continue;
    ASSERT_LT(frame, frames.size());
    const Frame& f = frames[frame++];
    expect_same_state(s, f.state);
    EXPECT_EQ(step.iterations, f.iterations);
    EXPECT_EQ(s.energy.gravitational, f.gravitational);
    EXPECT_EQ(s.energy.external_work, f.external_work);
    EXPECT_EQ(s.energy.dissipated, f.dissipated);
    EXPECT_EQ(s.energy.drive_work, f.drive_work);
    EXPECT_EQ(solver::elastic_energy(m, ws) + ws.joint_energy, f.elastic);
    if (dt > 0.0) next_output = std::min(o.duration, (std::floor(s.time / dt + 0.5) + 1.0) * dt);
  }
  EXPECT_EQ(frame, frames.size());
  EXPECT_EQ(steps, r.steps);
  EXPECT_EQ(rejected, r.rejected_steps);
  EXPECT_EQ(iterations, r.newton_iterations);
  EXPECT_EQ(factorizations, r.factorizations);
}

// Runs solve_dynamic and repeats it by hand.
solver::DynamicResult expect_stepping_by_hand_repeats_solve_dynamic(const solver::Model& m,
                                                                   const solver::DynamicOptions& o) {
  std::vector<Frame> frames;
  const solver::DynamicResult r =
      solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) { frames.push_back(copy_frame(f)); });
  compare_by_hand(m, o, r, frames);
  return r;
}

}  // namespace

TEST(StepDynamic, ByHandRepeatsSolveDynamicWithErrorControlAndOutputTimes) {
  const solver::Model m = compile(kRodAndBob);
  solver::DynamicOptions o;
  o.duration = 0.2;
  o.step = 5e-3;
  o.output_interval = 0.0125;  // not a multiple of the step: steps are shortened to land on it
  o.error_tolerance = 1e-5;    // rejects and resizes steps
  const solver::DynamicResult r = expect_stepping_by_hand_repeats_solve_dynamic(m, o);
  EXPECT_GT(r.rejected_steps, 0) << r.message;  // the step control was exercised
  EXPECT_EQ(r.frames, 17);                       // t = 0 and 16 output times
}

TEST(StepDynamic, ByHandRepeatsSolveDynamicAtFixedStepEveryStepStored) {
  const solver::Model m = compile(kRodAndBob);
  solver::DynamicOptions o;
  o.duration = 0.05;
  o.step = 2e-3;
  o.adaptive = false;
  o.rho_inf = 0.6;
  expect_stepping_by_hand_repeats_solve_dynamic(m, o);
}

TEST(StepDynamic, MovesTheStateOnAndCarriesTheStepControl) {
  const solver::Model m = compile(kRodAndBob);
  solver::DynamicOptions o;
  o.duration = 1.0;
  o.step = 1e-3;
  solver::Workspace ws = solver::make_workspace(m);
  solver::State s = solver::initial_dynamic_state(m, ws);
  const solver::State s0 = s;
  const solver::StepReport step = solver::step_dynamic(m, s, ws, o);
  ASSERT_TRUE(step.accepted) << step.failure;
  EXPECT_EQ(step.h, 1e-3);
  EXPECT_EQ(s.time, 1e-3);
  EXPECT_GT(s.control.h, 0.0);
  const int tip = m.n_nodes - 1;
  EXPECT_LT(s.X_WN[tip].p.z(), s0.X_WN[tip].p.z());  // it falls
  EXPECT_FALSE(std::isnan(s.joint_q[0]));
}

TEST(DynamicChecks, InitialPoseAndVelocityMustFitTheModel) {
  const solver::Model m = compile(kRodAndBob);
  solver::DynamicOptions o;
  o.duration = 0.01;
  const std::vector<Vec6> v_short(3, Vec6::Zero());
  EXPECT_EQ(dynamic_error_of([&] { solver::solve_dynamic(m, o, {}, &v_short); }),
            "wrong argument size: expected " + std::to_string(m.n_nodes) +
                ", got 3 / hint: initial_velocity (node body twists, n_nodes)");
  std::vector<SE3> X = m.node_X0;
  X[2].p.x() = NAN;
  EXPECT_EQ(dynamic_error_of([&] { solver::solve_dynamic(m, o, {}, nullptr, &X); }), "initial_pose[2] is not finite");
  std::vector<Vec6> v(m.n_nodes, Vec6::Zero());
  v[1][4] = INFINITY;
  EXPECT_EQ(dynamic_error_of([&] { solver::solve_dynamic(m, o, {}, &v); }), "initial_velocity[1] is not finite");
  const std::vector<SE3> X_long(m.n_nodes + 1);
  EXPECT_THAT(dynamic_error_of([&] { solver::solve_dynamic(m, o, {}, nullptr, &X_long); }),
              HasSubstr("wrong argument size: expected " + std::to_string(m.n_nodes) + ", got " +
                        std::to_string(m.n_nodes + 1) + " / hint: initial_pose"));
}

TEST(DynamicChecks, OptionsOutOfRangeAreNamed) {
  const solver::Model m = compile(kRodAndBob);
  const auto message = [&](const std::function<void(solver::DynamicOptions&)>& edit) {
    solver::DynamicOptions o;
    o.duration = 0.01;
    edit(o);
    return dynamic_error_of([&] { solver::solve_dynamic(m, o); });
  };
  EXPECT_EQ(message([](auto& o) { o.step = 0.0; }), "DynamicOptions::step must be finite and > 0, got 0");
  EXPECT_EQ(message([](auto& o) { o.step = NAN; }), "DynamicOptions::step must be finite and > 0, got nan");
  EXPECT_EQ(message([](auto& o) { o.rho_inf = 1.5; }), "DynamicOptions::rho_inf must be in [0, 1], got 1.5");
  EXPECT_EQ(message([](auto& o) { o.rho_inf = -0.1; }), "DynamicOptions::rho_inf must be in [0, 1], got -0.1");
  EXPECT_EQ(message([](auto& o) { o.duration = -1.0; }), "DynamicOptions::duration must be finite and >= 0, got -1");
  EXPECT_EQ(message([](auto& o) { o.output_interval = -1.0; }),
            "DynamicOptions::output_interval must be finite and >= 0, got -1");
  EXPECT_EQ(message([](auto& o) { o.max_iterations = 0; }), "DynamicOptions::max_iterations must be at least 1, got 0");
  EXPECT_EQ(message([](auto& o) { o.tolerance = 0.0; }), "DynamicOptions::tolerance must be finite and > 0, got 0");
  EXPECT_EQ(message([](auto& o) { o.min_step = -1e-9; }),
            "DynamicOptions::min_step must be finite and > 0, got -1e-09");
  EXPECT_EQ(message([](auto& o) { o.error_tolerance = -1.0; }),
            "DynamicOptions::error_tolerance must be finite and >= 0, got -1");
  EXPECT_EQ(message([](auto&) {}), "no std::invalid_argument");
}

TEST(DynamicChecks, StepDynamicChecksTheStateAndTheTimes) {
  const solver::Model m = compile(kRodAndBob);
  solver::DynamicOptions o;
  o.duration = 0.01;
  solver::Workspace ws = solver::make_workspace(m);
  const solver::State s0 = solver::initial_dynamic_state(m, ws);
  solver::State s = s0;
  s.v.pop_back();
  EXPECT_EQ(dynamic_error_of([&] { solver::step_dynamic(m, s, ws, o); }),
            "wrong argument size: expected " + std::to_string(m.n_nodes) + ", got " + std::to_string(m.n_nodes - 1) +
                " / hint: state.v (node twists, n_nodes)");
  s = s0;
  s.lambda.resize(0);
  EXPECT_THAT(dynamic_error_of([&] { solver::step_dynamic(m, s, ws, o); }), HasSubstr("hint: state.lambda"));
  s = s0;
  s.a[3][0] = NAN;
  EXPECT_EQ(dynamic_error_of([&] { solver::step_dynamic(m, s, ws, o); }), "state.a[3] is not finite");
  s = s0;
  s.time = 0.01;
  EXPECT_THAT(dynamic_error_of([&] { solver::step_dynamic(m, s, ws, o); }),
              HasSubstr("state.time = 0.01 s has reached DynamicOptions::duration = 0.01 s"));
  s = s0;
  EXPECT_THAT(dynamic_error_of([&] { solver::step_dynamic(m, s, ws, o, 0.0); }),
              HasSubstr("t_output = 0 s must be after state.time = 0 s"));
  const solver::Model other = compile(R"(beams:
  - {name: r, start: [0, 0, 0], end: [1, 0, 0], elements: 2,
     section: {EA: 1.0, GA2: 1.0, GA3: 1.0, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1}}
supports: [{point: r.start, type: clamp}]
)");
  solver::Workspace small = solver::make_workspace(other);
  s = s0;
  EXPECT_THAT(dynamic_error_of([&] { solver::step_dynamic(m, s, small, o); }), HasSubstr("hint: ws.n_dof"));
}

// A stop flag raised at an output ends the integration after the next accepted step, before the end.
TEST(SolveDynamic, StopsAfterTheStepDuringWhichTheStopFlagWasRaised) {
  const solver::Model m = compile(kRodAndBob);
  std::atomic<bool> stop{false};
  solver::DynamicOptions o;
  o.duration = 0.2;
  o.step = 5e-3;
  o.adaptive = false;
  o.stop = &stop;
  int frames = 0;
  const solver::DynamicResult r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
    ++frames;
    if (f.step == 3) stop = true;
  });
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.steps, 3);   // every step is an output here: stopped right after the third
  EXPECT_EQ(frames, 4);    // t = 0 and three steps
  EXPECT_NEAR(r.time, 3 * o.step, 1e-15);
  EXPECT_EQ(r.message, "interrupted at t = " + rf::format_significant(r.time, 6) + " s after 3 steps");
}
