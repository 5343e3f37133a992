// tests/validation/grm_control_validation_test.cpp — the GRM (samples/grm/, the SimSOFT paper's generic robotic
// mechanism) with its four actuated joints torque controlled by PID loops tracking the paper's point-to-point motions
// (samples/controllers/grm_pid_tracking.yaml), against exact references:
// - at small amplitude (targets scaled by 1e-3, no gravity) the sampled joint coordinates against the exact
//   sampled-data response of the model's linear model (rodforge::linearise about the reference state) in the loop of
//   the four PIDs: x_{k+1} = Phi x_k + Gamma u_k, Phi = exp(A T), Gamma = int_0^T exp(A s) ds B (Franklin, Powell &
//   Workman, Digital Control of Dynamic Systems, 3rd ed. 1998, section 4.3.3) with the controllers' difference
//   equations (Astrom & Wittenmark, Computer-Controlled Systems, 3rd ed. 1997, section 8.3); the error is that of
//   generalized-alpha with a held input that steps at the samples, first order in the step;
// - at full amplitude, with gravity, the energy balance: kinetic + elastic + gravitational + dissipated - the work
//   of the joint torques is constant, to second order in the step without numerical dissipation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/dynamic_solver.hpp"
#include "solver/state_space.hpp"
#include "tests/test_utils/energy_balance.hpp"
#include "tests/test_utils/paths.hpp"

using namespace rf;

namespace grm_control_validation {

model::Spec sample_spec() {
  DiagnosticSink sink;
  model::Spec spec = model::read_spec(test::source_path("samples/controllers/grm_pid_tracking.yaml").string(), sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return spec;
}

solver::Model compile(const model::Spec& spec) {
  DiagnosticSink sink;
  solver::Model m = model::compile_model(spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return m;
}

// The linear model about the reference state from the controllers' joint torques to their joint coordinates.
solver::StateSpaceModel joint_model(const solver::Model& m) {
  std::vector<solver::LinearInput> in;
  std::vector<solver::LinearOutput> out;
  for (const solver::Controller& c : m.controllers) {
    solver::LinearInput i;
    i.kind = solver::LinearInput::Kind::JointForce;
    i.index = c.joint;
    i.name = "joint " + m.joints[c.joint].name;
    in.push_back(i);
    solver::LinearOutput o;
    o.kind = solver::LinearOutput::Kind::JointCoordinate;
    o.index = c.joint;
    o.name = m.joints[c.joint].name;
    out.push_back(o);
  }
  return solver::linearise(m, solver::make_state(m), in, out);
}

// The exact sampled-data closed loop of the linear model at the samples k T, k = 0..n: each PID's recursion as
// solver/controllers.cpp defines it (error on e, no integral or derivative at the first sample), the torques held
// over each period. Row k holds the joint coordinates.
Eigen::MatrixXd exact_samples(const solver::Model& m, const solver::StateSpaceModel& lm, int n) {
  const int nx = static_cast<int>(lm.A.rows()), nu = static_cast<int>(lm.B.cols());
  const double T = m.controllers[0].sample_period;
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(nx + nu, nx + nu);  // [[A, B], [0, 0]]
  aug.topLeftCorner(nx, nx) = lm.A;
  aug.topRightCorner(nx, nu) = lm.B;
  const Eigen::MatrixXd E = (aug * T).exp();
  const Eigen::MatrixXd Phi = E.topLeftCorner(nx, nx), Gamma = E.topRightCorner(nx, nu);
  const Eigen::MatrixXd Cz(lm.Cz);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nx), integral = Eigen::VectorXd::Zero(nu),
                  derivative = Eigen::VectorXd::Zero(nu), e_prev = Eigen::VectorXd::Zero(nu), u(nu);
  Eigen::MatrixXd q(n + 1, nu);
  for (int k = 0; k <= n; ++k) {
    q.row(k) = (Cz * x.head(nx / 2)).transpose();
    for (int j = 0; j < nu; ++j) {
      const solver::Controller& c = m.controllers[j];
      const double e = c.target.value(k * T) - q(k, j);
      if (k > 0) {
        integral[j] += c.ki * e * T;
        derivative[j] = (c.derivative_filter * derivative[j] + c.kd * (e - e_prev[j])) / (c.derivative_filter + T);
      }
      e_prev[j] = e;
      u[j] = c.offset + c.kp * e + integral[j] + derivative[j];
    }
    x = Phi * x + Gamma * u;
  }
  return q;
}

// The joint coordinates of the nonlinear run at the samples k T, k = 0..n.
Eigen::MatrixXd simulated_samples(const model::Spec& spec, const solver::Model& m, double step, int n) {
  solver::DynamicOptions o = model::dynamic_options(spec.analysis.dynamics);
  const double T = m.controllers[0].sample_period;
  o.duration = n * T;
  o.step = step;
  o.adaptive = false;
  o.output_interval = 0.0;
  Eigen::MatrixXd q = Eigen::MatrixXd::Constant(n + 1, static_cast<Eigen::Index>(m.controllers.size()), NAN);
  const solver::DynamicResult r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
    const long k = std::lround(f.time / T);
    if (std::abs(f.time / T - k) > 1e-6 || k > n) return;
    for (size_t j = 0; j < m.controllers.size(); ++j) q(k, j) = (*f.joint_q)[m.controllers[j].joint];
  });
  EXPECT_TRUE(r.completed) << r.message;
  return q;
}

}  // namespace grm_control_validation

using namespace grm_control_validation;

TEST(GrmPidTracking, SmallMotionsMatchTheExactSampledDataResponseOfTheLinearModel) {
  // Targets 1e-6 of the paper's (0.52 urad, 0.75 um, 1.05 urad): the geometric nonlinearity, relative to the motion,
  // is of the order of the scale (measured 1.3e-5 of the target at 1e-3, 1.3e-6 at 1e-4, whatever the step), far
  // below the integrator's error at 1e-6. No gravity, so that the reference state is at rest.
  const double scale = 1e-6;
  model::Spec spec = sample_spec();
  spec.loads.clear();
  for (model::ControllerSpec& c : spec.controllers) c.target.to *= scale;
  const solver::Model m = compile(spec);
  ASSERT_EQ(m.controllers.size(), 4u);
  const solver::StateSpaceModel lm = joint_model(m);
  ASSERT_TRUE(lm.first_order) << lm.first_order_note;
  // The sample's gains are those of its stated design on the inertia each torque meets at rest,
  // J = 1 / (C_z M_r^-1 C_z^T)_jj: kp = J wn^2, kd = 2 zeta wn J, ki = kp wn / 5, wn = 60 rad/s, zeta = 1 (written
  // to three digits).
  {
    const Eigen::MatrixXd M(lm.M), Cz(lm.Cz);
    const Eigen::MatrixXd G = Cz * M.ldlt().solve(Cz.transpose());
    const double wn = 60.0;
    for (int j = 0; j < 4; ++j) {
      const solver::Controller& c = m.controllers[j];
      const double J = 1.0 / G(j, j);
      EXPECT_NEAR(c.kp, J * wn * wn, 5e-3 * c.kp) << c.name;
      EXPECT_NEAR(c.kd, 2.0 * wn * J, 5e-3 * c.kd) << c.name;
      EXPECT_NEAR(c.ki, c.kp * wn / 5.0, 5e-3 * c.ki) << c.name;
    }
  }

  const double T = m.controllers[0].sample_period;
  const int n = static_cast<int>(std::lround(spec.analysis.dynamics.duration / T));
  const Eigen::MatrixXd ref = exact_samples(m, lm, n);
  Eigen::VectorXd amplitude(4);
  for (int j = 0; j < 4; ++j) amplitude[j] = m.controllers[j].target.final_value();
  // The exact loop tracks: within 6 % of each target's amplitude throughout (measured 4.2, 1.9, 0.41 and 5.0 % for
  // j0, j2, j3, j5) and within 0.5 % half a second after the motions end (0.27 % at the most).
  for (int j = 0; j < 4; ++j) {
    double worst = 0.0;
    for (int k = 0; k <= n; ++k) worst = std::max(worst, std::abs(ref(k, j) - m.controllers[j].target.value(k * T)));
    EXPECT_LT(worst, 0.06 * amplitude[j]) << m.controllers[j].name;
    EXPECT_NEAR(ref(n, j), amplitude[j], 0.005 * amplitude[j]) << m.controllers[j].name;
  }

  double previous = INFINITY;
  for (const int sub : {5, 10, 20}) {
    const Eigen::MatrixXd q = simulated_samples(spec, m, T / sub, n);
    double err = 0.0;
    for (int j = 0; j < 4; ++j) err = std::max(err, (q.col(j) - ref.col(j)).lpNorm<Eigen::Infinity>() / amplitude[j]);
    SCOPED_TRACE("steps per sample " + std::to_string(sub) + ": error " + std::to_string(err) + " of the target");
    // Second order in the step: each step after a sample starts from the accelerations just after the torques'
    // jump (the solver's correct_for_input_jump). Measured 5.40e-7, 1.32e-7 and 3.71e-8 of the target at 5, 10 and
    // 20 steps per sample (without that correction: 2.53e-4, 1.26e-4, 6.44e-5, first order).
    EXPECT_LT(err, 2e-5 / (sub * sub));
    if (std::isfinite(previous)) EXPECT_LT(err, 0.35 * previous);
    previous = err;
  }
}

TEST(GrmPidTracking, TheJointTorquesWorkIsTheChangeOfEnergy) {
  // The sample at full amplitude with gravity; sampled at every step and without numerical dissipation, so that
  // what the balance misses is the integration error alone (the torque changes at every step, within none).
  model::Spec spec = sample_spec();
  for (model::ControllerSpec& c : spec.controllers) c.sample_period = 0.0;
  const solver::Model m = compile(spec);
  double previous = INFINITY;
  for (const double h : {2e-3, 1e-3, 5e-4}) {
    solver::DynamicOptions o = model::dynamic_options(spec.analysis.dynamics);
    o.step = h;
    o.adaptive = false;
    o.output_interval = 0.0;
    o.rho_inf = 1.0;
    const test::EnergyDrift e = test::energy_drift(m, o);
    ASSERT_TRUE(e.result.completed) << e.result.message;
    const double work = e.work, relative = e.drift / e.work;
    SCOPED_TRACE("h = " + std::to_string(h) + ": balance error " + std::to_string(relative) + " of the work");
    EXPECT_GT(work, 30.0);  // the torques do work (37.8 J)
    // Second order in the step: measured 2.1e-6, 5.2e-7 and 1.3e-7 of the work at 2, 1 and 0.5 ms.
    EXPECT_LT(relative, 5e-6);
    if (std::isfinite(previous)) EXPECT_LT(relative, 0.3 * previous);
    previous = relative;
  }
}
