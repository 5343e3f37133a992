// tests/validation/controller_validation_test.cpp — PID controllers in the loop of the dynamics against the exact
// response of the linear closed loop. The plant is the pendulum of samples/benchmarks/pendulum_linearize.yaml at
// small amplitude, J q'' + c q' + K q = u (Rao, Mechanical Vibrations, 5th ed. 2011, section 2.6), once rigid
// (K = m g d, c = 0) and once on a flexible, damped hinge (K = k + m g d). A sampled controller with a zero-order
// hold makes a sampled-data system whose exact solution at the sampling instants is the recursion
// x_{k+1} = Phi x_k + Gamma u_k, Phi = exp(A T), Gamma = int_0^T exp(A s) ds B (Franklin, Powell & Workman, Digital
// Control of Dynamic Systems, 3rd ed. 1998, section 4.3.3), with the controller's difference equations (backward
// rectangle integral, backward-Euler filtered derivative; Astrom & Wittenmark, Computer-Controlled Systems, 3rd ed.
// 1997, section 8.3). The integrator's error is that of generalized-alpha with a held input that steps at the
// samples: it must shrink with the time step.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/dynamic_solver.hpp"
#include "tests/test_utils/energy_balance.hpp"

using namespace rf;

// The hinge of the pendulum: a spring [N m/rad] and a damper [N m s/rad], or neither.
struct Hinge {
  double stiffness = 0.0, damping = 0.0;
};

namespace {

constexpr double kMass = 2.0, kArm = 0.5, kGravity = 9.81;
constexpr double kInertia = 0.02 + kMass * kArm * kArm;  // about the hinge, 0.52 kg m^2

struct Pid {
  double kp, ki, kd, filter, period, target;
};

std::string pendulum_yaml(const Hinge& hinge, const Pid& pid, double step, double duration) {
  auto num = [](double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  return "rigid_bodies:\n"
         "  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
         "joints:\n"
         "  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], stiffness: " +
         num(hinge.stiffness) + ", damping: " + num(hinge.damping) +
         "}\n"
         "loads:\n"
         "  - {type: gravity, value: [0, 0, -9.81]}\n"
         "controllers:\n"
         "  - {name: servo, measure: {joint: hinge}, command: joint.hinge.force, target: " +
         num(pid.target) + ", kp: " + num(pid.kp) + ", ki: " + num(pid.ki) + ", kd: " + num(pid.kd) +
         ", derivative_filter: " + num(pid.filter) + ", sample_period: " + num(pid.period) +
         "}\n"
         "analysis: {type: dynamic, duration: " +
         num(duration) + ", step: " + num(step) + ", adaptive: false, rho_inf: 0.9}\n";
}

// The hinge angle at every sampling instant k T, k = 0..n, from the dynamics with the model's controller.
std::vector<double> simulated(const Hinge& hinge, const Pid& pid, double step, int n) {
  DiagnosticSink sink;
  const model::Spec spec =
      model::read_spec_from_string(pendulum_yaml(hinge, pid, step, n * pid.period), "pendulum.yaml", sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  const solver::Model m = model::compile_model(spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  std::vector<double> q(n + 1, NAN);
  const solver::DynamicOptions o = [&] {
    solver::DynamicOptions d;
    d.duration = n * pid.period;
    d.step = step;
    d.adaptive = false;
    return d;
  }();
  const solver::DynamicResult r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
    const double k = f.time / pid.period;
    const long kk = std::lround(k);
    if (std::abs(k - kk) < 1e-6 && kk <= n) q[kk] = (*f.joint_q)[0];
  });
  EXPECT_TRUE(r.completed) << r.message;
  return q;
}

// The exact sampled-data closed loop: plant J q'' + c q' + K q = u held over each period, the controller's
// recursion as solver/controllers.cpp defines it.
std::vector<double> exact(const Hinge& hinge, const Pid& pid, int n) {
  const double K = hinge.stiffness + kMass * kGravity * kArm, c = hinge.damping, T = pid.period;
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();  // [[A, B], [0, 0]]
  aug << 0.0, 1.0, 0.0, -K / kInertia, -c / kInertia, 1.0 / kInertia, 0.0, 0.0, 0.0;
  const Eigen::Matrix3d E = (aug * T).exp();
  const Eigen::Matrix2d Phi = E.topLeftCorner<2, 2>();
  const Eigen::Vector2d Gamma = E.topRightCorner<2, 1>();
  std::vector<double> q(n + 1);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  double integral = 0.0, derivative = 0.0, e_prev = 0.0;
  for (int k = 0; k <= n; ++k) {
    q[k] = x[0];
    const double e = pid.target - x[0];
    if (k > 0) {
      integral += pid.ki * e * T;
      derivative = (pid.filter * derivative + pid.kd * (e - e_prev)) / (pid.filter + T);
    }
    e_prev = e;
    const double u = pid.kp * e + integral + derivative;
    x = Phi * x + Gamma * u;
  }
  return q;
}

// max_k |q_sim - q_exact| over the target.
double relative_error(const std::vector<double>& a, const std::vector<double>& b, double scale) {
  double worst = 0.0;
  for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst / scale;
}

}  // namespace

class PidClosedLoop : public ::testing::TestWithParam<Hinge> {};

TEST_P(PidClosedLoop, MatchesTheExactSampledDataResponseAndConvergesWithTheStep) {
  const Hinge hinge = GetParam();
  // A 1 mrad step: sin q = q to 2e-7. Sampled every 10 ms, over 3 s (the loop overshoots by 23 % and settles to
  // 0.5 % in about 2 s).
  const Pid pid{40.0, 80.0, 4.0, 0.01, 0.01, 1e-3};
  const int n = 300;
  const std::vector<double> ref = exact(hinge, pid, n);
  // The loop reaches the target: the integral removes the offset gravity and the spring would leave.
  EXPECT_NEAR(ref[n], pid.target, 0.005 * pid.target);
  double previous = INFINITY;
  for (const int sub : {10, 20, 40}) {
    const std::vector<double> q = simulated(hinge, pid, pid.period / sub, n);
    const double err = relative_error(q, ref, pid.target);
    SCOPED_TRACE("steps per sample " + std::to_string(sub) + ": error " + std::to_string(err));
    // Second order in the step: step_dynamic starts each step after a sample from the accelerations just after the
    // command's jump (correct_for_input_jump). Measured: 1.85e-6, 5.06e-7 and 1.70e-7 of the target (rigid), 2.13e-6,
    // 5.66e-7, 1.75e-7 (flexible); without that correction the jump enters generalized-alpha's accelerations over
    // the next steps, and the errors were 2.8e-3, 1.4e-3 and 6.9e-4 (first order).
    EXPECT_LT(err, 5e-4 / (sub * sub));
    if (std::isfinite(previous)) EXPECT_LT(err, 0.4 * previous);
    previous = err;
  }
}

INSTANTIATE_TEST_SUITE_P(Hinges, PidClosedLoop,
                         ::testing::Values(Hinge{0.0, 0.0},    // a rigid pendulum under gravity
                                           Hinge{3.0, 0.2}));  // on a sprung, damped hinge

// The energy balance with a controller in the loop: the hinge torque's work (tables/energy.csv's actuation_work)
// accounts for the change of kinetic and gravitational energy, to an error of second order in the step (the
// trapezoidal rule on the drive's power, generalized-alpha without numerical dissipation).
TEST(PidEnergyBalance, TheTorquesWorkIsTheChangeOfEnergy) {
  double previous = INFINITY;
  for (const double h : {2e-3, 1e-3, 5e-4}) {
    const std::string yaml =
        "rigid_bodies:\n"
        "  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
        "joints:\n"
        "  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}\n"
        "loads:\n"
        "  - {type: gravity, value: [0, 0, -9.81]}\n"
        "controllers:\n"
        "  - {name: swing, measure: {joint: hinge}, command: joint.hinge.force, kp: 30, ki: 20, kd: 3,\n"
        "     target: {type: smooth, start: 0, end: 0.5, from: 0, to: 0.8}, limits: [-12, 12]}\n";
    DiagnosticSink sink;
    const model::Spec spec = model::read_spec_from_string(yaml, "swing.yaml", sink);
    const solver::Model m = model::compile_model(spec, sink);
    ASSERT_FALSE(sink.has_errors()) << sink.format_all();
    solver::DynamicOptions o;
    o.duration = 1.5;
    o.step = h;
    o.adaptive = false;
    o.rho_inf = 1.0;  // no numerical dissipation: what the balance misses is the integration error alone
    const test::EnergyDrift e = test::energy_drift(m, o);
    ASSERT_TRUE(e.result.completed) << e.result.message;
    const double work = e.work, relative = e.drift / e.work;
    SCOPED_TRACE("h = " + std::to_string(h) + ": balance error " + std::to_string(relative) + " of the work");
    EXPECT_GT(work, 2.97);  // at least m g d (1 - cos 0.8) = 2.97 J to lift the bob (3.8 J at the most)
    // Second order in the step with every-step sampling: measured 2.9e-5, 7.2e-6 and 1.8e-6 of the work.
    EXPECT_LT(relative, 1e-4);
    if (std::isfinite(previous)) EXPECT_LT(relative, 0.3 * previous);
    previous = relative;
  }
}

// A soft finger's tip angle regulated by its actuation level (a pneumatic bending actuator's pressure): a clamped
// bar (L = 0.5 m, EI = 0.8 N m^2) whose active stress is a uniform moment of 1.6 N m at level 1, a PI controller on
// the tip's rotation about z writing actuation.bar. Under a uniform moment the bar is an exact arc, tip angle
// M L / EI (Euler's elastica under a pure end moment; the roll-up case of Simo & Vu-Quoc 1986), so holding 0.6 rad
// takes the level 0.6 EI / (1.6 L) = 0.6. The bar has no structural damping: its first bending mode (28 rad/s) keeps
// ringing about the target, so the level (the integral, smooth) and the tip angle's mean are what settle.
TEST(PidSoftFinger, TipAngleRegulatedByTheActuationLevelSettlesOnTheExactArc) {
  const std::string yaml =
      "beams:\n"
      "  - {name: bar, start: [0, 0, 0], end: [0.5, 0, 0], elements: 8,\n"
      "     section: {EA: 2.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 0.6, EI2: 0.8, EI3: 0.8, mass_per_length: 0.2,\n"
      "               rotary_inertia: [1e-4, 5e-5, 5e-5]}}\n"
      "supports:\n"
      "  - {point: bar.start, type: clamp}\n"
      "loads:\n"
      "  - {type: active_stress, beam: bar, stress: [0, 0, 0, 0, 0, 1.6], profile: {type: constant, value: 0}}\n"
      "controllers:\n"
      "  - {name: tip_angle, measure: {point: bar.end, quantity: rotation, component: z}, command: actuation.bar,\n"
      "     target: {type: smooth, start: 0, end: 1.5, from: 0, to: 0.6}, kp: 0.1, ki: 4}\n";
  DiagnosticSink sink;
  const model::Spec spec = model::read_spec_from_string(yaml, "finger.yaml", sink);
  const solver::Model m = model::compile_model(spec, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  solver::DynamicOptions o;
  o.duration = 4.0;
  o.step = 1e-3;
  o.adaptive = false;
  double level = NAN, angle_sum = 0.0;
  int samples = 0;
  const solver::DynamicResult r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
    const solver::ControllerMemory& c = f.state->controllers[0];
    level = c.command;
    if (f.time > 3.0 + 1e-9) {
      angle_sum += c.measurement;
      ++samples;
    }
  });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_NEAR(level, 0.6, 1e-3);                // measured 0.59951 (the integral still follows the ringing)
  EXPECT_NEAR(angle_sum / samples, 0.6, 1e-4);  // the mean over the last second: measured 0.600001
}
