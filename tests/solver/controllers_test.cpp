// tests/solver/controllers_test.cpp — the PID law, the sensor and the zero-order hold of solver/controllers.hpp
// sample by sample: each term against its difference equation, saturation and both anti-windup schemes, the
// sensor's delay and quantisation (on a PID's measurement and on each component of a state feedback's state),
// steps landing on the sampling instants, and a measurement that is not finite.
#include "solver/controllers.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/dynamic_solver.hpp"
#include "solver/input_names.hpp"
#include "solver/lie/se3.hpp"

using namespace rf;

namespace {

// A bob on a free hinge (no gravity) and one controller given as a flow map's keys.
solver::Model hinge_with(const std::string& controller_keys, const std::string& analysis = "") {
  const std::string yaml =
      "rigid_bodies:\n"
      "  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
      "joints:\n"
      "  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}\n"
      "controllers:\n"
      "  - {name: c, measure: {joint: hinge}, command: joint.hinge.force, " +
      controller_keys + "}\n" + (analysis.empty() ? "analysis: {type: dynamic, duration: 1, step: 0.001}\n" : analysis);
  DiagnosticSink sink;
  const model::Spec spec = model::read_spec_from_string(yaml, "hinge.yaml", sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  solver::Model m = model::compile_model(spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return m;
}

// Samples the controller at time t with the hinge at angle q (the state's other fields do not matter to it).
double sample(const solver::Model& m, solver::State& s, double t, double q) {
  s.time = t;
  s.joint_q[0] = q;
  solver::update_controllers(m, s);
  return s.inputs.joint_force[0];
}

}  // namespace

TEST(Controllers, ProportionalIntegralAndFilteredDerivativeFollowTheirDifferenceEquations) {
  const double kp = 3.0, ki = 2.0, kd = 0.5, Tf = 0.02, r = 0.4, offset = 0.25;
  const solver::Model m = hinge_with("target: 0.4, kp: 3, ki: 2, kd: 0.5, derivative_filter: 0.02, offset: 0.25");
  ASSERT_EQ(m.controllers.size(), 1u);
  solver::State s = solver::make_state(m);
  double I = 0.0, D = 0.0, e_prev = 0.0, t_prev = 0.0;
  const double times[] = {0.0, 0.01, 0.025, 0.03, 0.05};
  const double angles[] = {0.0, 0.1, 0.15, 0.3, 0.35};
  for (int k = 0; k < 5; ++k) {
    const double t = times[k], e = r - angles[k];
    if (k > 0) {
      const double dt = t - t_prev;
      I += ki * e * dt;
      D = (Tf * D + kd * (e - e_prev)) / (Tf + dt);
    }
    EXPECT_NEAR(sample(m, s, t, angles[k]), offset + kp * e + I + D, 1e-14) << "sample " << k;
    EXPECT_DOUBLE_EQ(s.controllers[0].error, e);
    EXPECT_DOUBLE_EQ(s.controllers[0].target, r);
    EXPECT_DOUBLE_EQ(s.controllers[0].measurement, angles[k]);
    EXPECT_FALSE(s.controllers[0].saturated);
    e_prev = e;
    t_prev = t;
  }
}

TEST(Controllers, DerivativeOnTheMeasurementIgnoresATargetStep) {
  const solver::Model m =
      hinge_with("target: {type: table, points: [[0, 0], [0.0099, 0], [0.01, 1]]}, kd: 2, derivative_on: measurement");
  solver::State s = solver::make_state(m);
  sample(m, s, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(sample(m, s, 0.01, 0.0), 0.0);                  // the target jumped, the angle did not
  EXPECT_DOUBLE_EQ(sample(m, s, 0.02, 0.01), -2.0 * 0.01 / 0.01);  // -kd dy/dt
}

TEST(Controllers, ClampingStopsTheIntegralWhileSaturatedInTheErrorsDirection) {
  const solver::Model m = hinge_with("target: 1, kp: 10, ki: 100, limits: [-2, 2]");
  solver::State s = solver::make_state(m);
  EXPECT_DOUBLE_EQ(sample(m, s, 0.0, 0.0), 2.0);  // kp e = 10, saturated
  EXPECT_TRUE(s.controllers[0].saturated);
  for (int k = 1; k <= 50; ++k) sample(m, s, 0.01 * k, 0.0);
  EXPECT_DOUBLE_EQ(s.controllers[0].integral, 0.0);  // never wound up
  // Past the target the error changes sign: the unsaturated law acts at once (no wound-up integral to unwind).
  EXPECT_DOUBLE_EQ(sample(m, s, 0.51, 1.05), 10.0 * -0.05 + 100.0 * -0.05 * 0.01);
  EXPECT_FALSE(s.controllers[0].saturated);
}

TEST(Controllers, BackCalculationTracksTheSaturatedCommand) {
  const double kp = 10.0, ki = 100.0, Tt = 0.05, dt = 0.01;
  const solver::Model m =
      hinge_with("target: 1, kp: 10, ki: 100, limits: [-2, 2], anti_windup: back_calculation, tracking_time: 0.05");
  solver::State s = solver::make_state(m);
  sample(m, s, 0.0, 0.0);
  double I = 0.0;
  for (int k = 1; k <= 5; ++k) {
    const double e = 1.0, Ic = I + ki * e * dt, v = kp * e + Ic, u = std::clamp(v, -2.0, 2.0);
    I = Ic + (u - v) * dt / Tt;
    EXPECT_DOUBLE_EQ(sample(m, s, dt * k, 0.0), u);
    EXPECT_NEAR(s.controllers[0].integral, I, 1e-12);
  }
  // The integral settles where the tracking balances the integration, ki e = (v - u) / Tt, instead of growing
  // with time: I = u + ki e Tt - kp e - ki e dt = -4 (it approaches it as (1 - dt / Tt)^k).
  for (int k = 6; k <= 400; ++k) sample(m, s, dt * k, 0.0);
  const double I_fixed = 2.0 + ki * Tt - kp - ki * dt;
  EXPECT_NEAR(s.controllers[0].integral, I_fixed, 1e-9);
}

TEST(Controllers, TheSensorDelaysInterpolatesAndQuantizes) {
  const solver::Model m = hinge_with("kp: -1, sensor: {delay: 0.015, quantization: 0.001}");
  solver::State s = solver::make_state(m);
  // The angle grows as 0.1 t: the controller (u = -kp e = y with target 0) sees 0.1 (t - 0.015), rounded to 1 mrad,
  // and the initial angle before t = 0.015.
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k, seen = t < 0.015 ? 0.0 : 0.1 * (t - 0.015);
    EXPECT_NEAR(sample(m, s, t, 0.1 * t), 0.001 * std::round(seen / 0.001), 1e-15) << "t = " << t;
  }
  // Memory stays bounded: only what the delay needs is kept.
  EXPECT_LE(s.controllers[0].history_size, 3);
}

TEST(Controllers, SampledControllerHoldsItsCommandAndStepsLandOnTheSamples) {
  // A step of 0.3 ms does not divide the 1 ms period: steps are shortened to end on every sampling instant.
  const solver::Model m = hinge_with("target: 1, kp: 1, sample_period: 0.001",
                                     "analysis: {type: dynamic, duration: 0.01, step: 0.0003, adaptive: false}\n");
  solver::DynamicOptions o;
  o.duration = 0.01;
  o.step = 0.0003;
  o.adaptive = false;
  std::vector<double> sampled_at;
  double held = NAN;
  int changes_between_samples = 0;
  const solver::DynamicResult r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
    const solver::ControllerMemory& c = f.state->controllers[0];
    if (sampled_at.empty() || c.last_sample != sampled_at.back()) {
      sampled_at.push_back(c.last_sample);
    } else if (f.state->inputs.joint_force[0] != held) {
      ++changes_between_samples;
    }
    held = f.state->inputs.joint_force[0];
  });
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_EQ(sampled_at.size(), 11u);  // t = 0, 1, ..., 10 ms
  for (size_t k = 0; k < sampled_at.size(); ++k) EXPECT_NEAR(sampled_at[k], 1e-3 * k, 1e-15);
  EXPECT_EQ(changes_between_samples, 0);
}

TEST(Controllers, NonFiniteMeasurementNamesTheControllerAndTheTime) {
  const solver::Model m = hinge_with("kp: 1");
  solver::State s = solver::make_state(m);
  s.time = 0.25;
  s.joint_q[0] = NAN;
  try {
    solver::update_controllers(m, s);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("controller 'c': the measurement is not finite at t = 0.25 s"),
              std::string::npos)
        << e.what();
  }
}

TEST(Controllers, InputNamesResolveToTheirSlots) {
  const solver::Model m = hinge_with("kp: 1");
  const solver::InputSlot s = solver::find_input(m, "joint.hinge.force");
  EXPECT_EQ(s.kind, solver::InputSlot::Kind::JointForce);
  EXPECT_EQ(s.index, 0);
  EXPECT_EQ(solver::input_names(m), std::vector<std::string>{"joint.hinge.force"});
  try {
    solver::find_input(m, "joint.hinge.forse");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(did you mean 'joint.hinge.force'?)"), std::string::npos) << e.what();
  }
}

namespace {

namespace fs = std::filesystem;

// The bob on its free hinge with a state feedback u = -K x, K = [k1, k2] (x = [z; z'], one dof) and the given
// sensor; the gain file sits next to the model file in a folder of the test's own.
solver::Model hinge_with_state_feedback(const std::string& sensor, double k1, double k2) {
  const fs::path dir = fs::temp_directory_path() / ("rf_controllers_sf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream k(dir / "K.mtx");
    k.precision(17);
    k << "%%MatrixMarket matrix array real general\n1 2\n" << k1 << '\n' << k2 << '\n';
  }
  {
    std::ofstream(dir / "m.yaml")
        << "rigid_bodies:\n"
           "  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
           "joints:\n"
           "  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}\n"
           "controllers:\n"
           "  - {name: c, type: state_feedback, gain: K.mtx, commands: [joint.hinge.force], sensor: "
        << sensor << "}\nanalysis: {type: dynamic, duration: 1, step: 0.001}\n";
  }
  DiagnosticSink sink;
  const model::Spec spec = model::read_spec((dir / "m.yaml").string(), sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  solver::Model m = model::compile_model(spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  fs::remove_all(dir);
  return m;
}

// Puts the hinge's state at x = [z, z'] (node poses X_0 exp(N z), twists N z', N = N^+^T / |N^+|^2 for one dof)
// and samples the controllers at time t.
void sample_state(const solver::Model& m, solver::State& s, double t, double z, double z_dot) {
  const solver::Controller& c = m.controllers[0];
  const Eigen::VectorXd N = c.N_pinv.row(0).transpose() / c.N_pinv.squaredNorm();
  for (int n = 0; n < m.n_nodes; ++n) s.X_WN[n] = m.node_X0[n], s.v[n].setZero();
  for (size_t i = 0; i < c.free_dof.size(); ++i) {
    const int node = c.free_dof[i] / 6, k = c.free_dof[i] % 6;
    s.v[node][k] = N[i] * z_dot;
  }
  std::vector<Vec6> dh(m.n_nodes, Vec6::Zero());
  for (size_t i = 0; i < c.free_dof.size(); ++i) dh[c.free_dof[i] / 6][c.free_dof[i] % 6] = N[i] * z;
  for (int n = 0; n < m.n_nodes; ++n) s.X_WN[n] = m.node_X0[n] * lie::exp_se3(dh[n]);
  s.time = t;
  solver::update_controllers(m, s);
}

}  // namespace

TEST(Controllers, StateFeedbackSensorDelaysAndQuantizesEachComponentOfTheState) {
  const double k1 = 3.0, k2 = 0.5, delay = 0.015, qz = 1e-3, qv = 1e-2;
  const solver::Model m = hinge_with_state_feedback("{delay: 0.015, quantization: [0.001, 0.01]}", k1, k2);
  ASSERT_EQ(m.controllers.size(), 1u);
  ASSERT_EQ(m.controllers[0].state_quantization.size(), 2);
  solver::State s = solver::make_state(m);
  const solver::ControllerMemory& mem = s.controllers[0];
  // z = 0.0203 + 0.1 t and z' = 0.303 - t, sampled every 10 ms: the controller sees them 15 ms late (linear
  // between the recorded instants, which is exact for these lines; the initial state before t = 15 ms), each
  // rounded to its resolution (the seen values stay 0.2 resolutions from a rounding tie), and commands
  // u = -K x_seen.
  const auto z = [](double t) { return 0.0203 + 0.1 * t; };
  const auto z_dot = [](double t) { return 0.303 - t; };
  const double* state_data = nullptr;
  const double* history_data = nullptr;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k, seen_t = std::max(0.0, t - delay);
    sample_state(m, s, t, z(t), z_dot(t));
    const double x1 = qz * std::round(z(seen_t) / qz), x2 = qv * std::round(z_dot(seen_t) / qv);
    SCOPED_TRACE("t = " + std::to_string(t));
    // The exact state to rounding of log(exp(dh)) and N^+ N; the seen one is a multiple of its resolution.
    EXPECT_NEAR(mem.raw_state[0], z(t), 1e-14);
    EXPECT_NEAR(mem.raw_state[1], z_dot(t), 1e-14);
    EXPECT_NEAR(mem.state[0], x1, 1e-15);
    EXPECT_NEAR(mem.state[1], x2, 1e-15);
    EXPECT_NEAR(s.inputs.joint_force[0], -(k1 * x1 + k2 * x2), 1e-14);
    EXPECT_DOUBLE_EQ(mem.measurement, mem.state[0]);  // tables/controllers.csv's x_1 is the seen one
    if (k == 10) state_data = mem.state.data(), history_data = mem.history_y.data();
  }
  // Sized once: sampling reallocated neither the state nor the delay's history once it held the delay.
  EXPECT_EQ(mem.state.data(), state_data);
  EXPECT_EQ(mem.history_y.data(), history_data);
  EXPECT_LE(mem.history_size, 3);
}

TEST(Controllers, StateFeedbackQuantizationOfOneNumberAppliesToEveryComponent) {
  const solver::Model m = hinge_with_state_feedback("{quantization: 0.05}", 1.0, 1.0);
  ASSERT_EQ(m.controllers.size(), 1u);
  solver::State s = solver::make_state(m);
  sample_state(m, s, 0.0, 0.123, -0.474);
  EXPECT_NEAR(s.controllers[0].state[0], 0.1, 1e-15);
  EXPECT_NEAR(s.controllers[0].state[1], -0.45, 1e-15);
  EXPECT_NEAR(s.inputs.joint_force[0], -(0.1 - 0.45), 1e-15);
}
