// tests/validation/state_feedback_validation_test.cpp — state feedback controllers (u = -K x on the linear model's
// state) against closed forms: the state measured from a configuration displaced along the linear model's
// generalised coordinates is those coordinates, and a pendulum under pole placement decays as its closed-loop linear
// response. The plant is the pendulum of samples/benchmarks/pendulum_linearize.yaml on a rigid hinge,
// J q'' + K_g q = u with J = 0.52 kg m^2 and K_g = m g d = 9.81 N m/rad; u = -k1 q - k2 q' gives the characteristic
// polynomial J s^2 + k2 s + (K_g + k1) (Ogata, Modern Control Engineering, 5th ed. 2010, section 10.2: pole placement).
// Sampled with a zero-order hold and a sensor delay of one period, the exact closed loop at the samples is the
// recursion x_{k+1} = Phi x_k - Gamma K x_{k-1} (Franklin, Powell & Workman, Digital Control of Dynamic Systems,
// 3rd ed. 1998, section 4.3: the zero-order-hold model, with a delay of one sample).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/controllers.hpp"
#include "solver/dynamic_solver.hpp"
#include "solver/lie/se3.hpp"
#include "solver/state_space.hpp"

using namespace rf;

namespace state_feedback_validation {

namespace fs = std::filesystem;

constexpr double kPendulumInertia = 0.02 + 2.0 * 0.5 * 0.5;  // J about the hinge [kg m^2]
constexpr double kGravityStiffness = 2.0 * 9.81 * 0.5;       // K_g = m g d [N m/rad]

std::string number(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// A folder of its own for the gain file.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rf_state_feedback_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

void write_gain(const fs::path& file, const Eigen::MatrixXd& K) {
  std::ofstream out(file);
  out << "%%MatrixMarket matrix array real general\n" << K.rows() << ' ' << K.cols() << '\n';
  for (Eigen::Index j = 0; j < K.cols(); ++j)
    for (Eigen::Index i = 0; i < K.rows(); ++i) out << number(K(i, j)) << '\n';
}

solver::Model compile(const std::string& yaml, const fs::path& file) {
  DiagnosticSink sink;
  { std::ofstream(file) << yaml; }
  const model::Spec spec = model::read_spec(file.string(), sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  solver::Model m = model::compile_model(spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return m;
}

// The pendulum, its bob spinning at `spin` rad/s about the hinge at t = 0 (the bob's centre then moves at
// -d spin along x), with one state feedback `K.mtx` on the hinge torque (and the `extra` keys).
std::string pendulum(double spin, const std::string& analysis, const std::string& extra = "") {
  return "rigid_bodies:\n"
         "  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5], angular_velocity: [0, " +
         number(spin) + ", 0], velocity: [" + number(-0.5 * spin) +
         ", 0, 0]}\n"
         "joints:\n"
         "  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}\n"
         "loads:\n"
         "  - {type: gravity, value: [0, 0, -9.81]}\n"
         "controllers:\n"
         "  - {name: lqr, type: state_feedback, gain: K.mtx, commands: [joint.hinge.force]" +
         extra + "}\n" + analysis;
}

// A double pendulum (two dofs, the second hinge tilted so that N mixes every free dof of both bobs).
std::string double_pendulum() {
  return "rigid_bodies:\n"
         "  - {name: upper, mass: 1.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.4]}\n"
         "  - {name: lower, mass: 0.5, inertia: [0.004, 0.005, 0.006], position: [0.1, 0, -0.9]}\n"
         "joints:\n"
         "  - {name: shoulder, type: revolute, a: ground, b: upper, position: [0, 0, 0], axis: [0, 1, 0]}\n"
         "  - {name: elbow, type: revolute, a: upper, b: lower, position: [0, 0, -0.6], axis: [0.3, 1, 0.2]}\n"
         "controllers:\n"
         "  - {name: lqr, type: state_feedback, gain: K.mtx, commands: [joint.shoulder.force, joint.elbow.force]}\n"
         "analysis: {type: dynamic, duration: 0.1, step: 0.01}\n";
}

// The linear model's hinge-angle row: q = c z.
solver::StateSpaceModel hinge_model(const solver::Model& m) {
  solver::LinearInput in;
  in.kind = solver::LinearInput::Kind::JointForce;
  in.index = 0;
  in.name = "joint hinge";
  solver::LinearOutput out;
  out.kind = solver::LinearOutput::Kind::JointCoordinate;
  out.index = 0;
  out.name = "hinge";
  return solver::linearise(m, solver::make_state(m), {in}, {out});
}

}  // namespace state_feedback_validation

using namespace state_feedback_validation;

TEST(StateFeedbackState, RecoversEachGeneralisedCoordinateAndItsRate) {
  const fs::path dir = scratch("null_space");
  write_gain(dir / "K.mtx", Eigen::MatrixXd::Zero(2, 4));
  const solver::Model m = compile(double_pendulum(), dir / "m.yaml");
  ASSERT_EQ(m.controllers.size(), 1u);
  const solver::Controller& c = m.controllers[0];
  solver::LinearInput in;
  in.kind = solver::LinearInput::Kind::JointForce;
  in.index = 0;
  in.name = "joint shoulder";
  solver::LinearOutput out;
  out.kind = solver::LinearOutput::Kind::JointCoordinate;
  out.index = 0;
  out.name = "shoulder";
  const solver::StateSpaceModel lm = solver::linearise(m, solver::make_state(m), {in}, {out});
  ASSERT_EQ(lm.n_dof, 2);
  ASSERT_EQ(c.free_dof, lm.free_dof);
  const Eigen::MatrixXd N(lm.N);
  for (int k = 0; k < lm.n_dof; ++k) {
    // Displaced by dh = N e_k (the node poses X0 exp(dh), the solvers' increment) and moving at v = 0.5 N e_k.
    const Eigen::VectorXd dh = N.col(k);
    solver::State s = solver::make_state(m);
    std::vector<Vec6> node_dh(m.n_nodes, Vec6::Zero());
    for (int i = 0; i < lm.n_free; ++i) node_dh[lm.free_dof[i] / 6][lm.free_dof[i] % 6] = dh[i];
    for (int n = 0; n < m.n_nodes; ++n) {
      s.X_WN[n] = s.X_WN[n] * lie::exp_se3(node_dh[n]);
      s.v[n] = 0.5 * node_dh[n];
    }
    const Eigen::VectorXd x = solver::feedback_state(c, s);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(2 * lm.n_dof);
    expected[k] = 1.0;
    expected[lm.n_dof + k] = 0.5;
    // log(exp(dh)) = dh to rounding for rotations below pi, and N^+ N = I to rounding.
    EXPECT_LT((x - expected).lpNorm<Eigen::Infinity>(), 1e-10) << "z = e_" << k << ": x = " << x.transpose();
  }
  fs::remove_all(dir);
}

TEST(StateFeedbackClosedLoop, PendulumDecaysAsThePlacedPolesSayAndConvergesWithTheStep) {
  // Poles placed at omega_n = 5 rad/s, zeta = 0.7: K_g + k1 = J omega_n^2, k2 = 2 zeta omega_n J.
  const double wn = 5.0, zeta = 0.7, spin = 0.01;  // q stays below 1.2 mrad: sin q = q to 2.4e-7
  const double k1 = kPendulumInertia * wn * wn - kGravityStiffness, k2 = 2.0 * zeta * wn * kPendulumInertia;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  // q(0) = 0, q'(0) = spin: q(t) = spin / wd exp(-zeta wn t) sin(wd t) (Rao, Mechanical Vibrations, 5th ed. 2011,
  // eq. 2.72).
  const auto exact = [&](double t) { return spin / wd * std::exp(-zeta * wn * t) * std::sin(wd * t); };
  const double peak = spin / wn * std::exp(-zeta / std::sqrt(1.0 - zeta * zeta) * std::acos(zeta));

  const fs::path dir = scratch("pendulum");
  write_gain(dir / "K.mtx", Eigen::MatrixXd::Zero(1, 2));
  const double duration = 2.0;
  const std::string analysis = "analysis: {type: dynamic, duration: 2.0, step: 0.001, adaptive: false}\n";
  // The gain on x = [z; z'] from the linear model's q = c z: u = -k1 q - k2 q' = -[k1 c, k2 c] x.
  const solver::StateSpaceModel lm = hinge_model(compile(pendulum(spin, analysis), dir / "m.yaml"));
  ASSERT_EQ(lm.n_dof, 1);
  const double c = lm.Cz.coeff(0, 0);
  ASSERT_NEAR(std::abs(c), 1.0 / std::sqrt(1.25), 1e-12);  // N's column: the hinge's screw (-d, 0, 0, 0, 1, 0)
  Eigen::MatrixXd K(1, 2);
  K << k1 * c, k2 * c;
  write_gain(dir / "K.mtx", K);
  const solver::Model m = compile(pendulum(spin, analysis), dir / "m.yaml");

  double previous = INFINITY;
  for (const double step : {1e-3, 5e-4, 2.5e-4}) {
    solver::DynamicOptions o;
    o.duration = duration;
    o.step = step;
    o.adaptive = false;
    double worst = 0.0;
    const solver::DynamicResult r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
      worst = std::max(worst, std::abs((*f.joint_q)[0] - exact(f.time)));
    });
    ASSERT_TRUE(r.completed) << r.message;
    const double err = worst / peak;
    SCOPED_TRACE("step " + std::to_string(step) + ": error " + std::to_string(err) + " of the peak");
    // The command is held over each step from its start (a zero-order hold of one step), and enters
    // generalized-alpha's accelerations: first order in the step. Measured: 6.98e-3, 3.49e-3 and 1.75e-3 of the peak
    // at 1, 0.5 and 0.25 ms.
    EXPECT_LT(err, 10.0 * step);
    if (std::isfinite(previous)) EXPECT_LT(err, 0.55 * previous);
    previous = err;
  }
  fs::remove_all(dir);
}

TEST(StateFeedbackClosedLoop, ASensorDelayOfOneSampleMatchesTheExactDelayedSampledDataRecursion) {
  // The poles of the continuous loop at omega_n = 5 rad/s, zeta = 0.7, sampled every 10 ms and seeing x 10 ms late.
  const double wn = 5.0, zeta = 0.7, spin = 0.01, T = 0.01;
  const double k1 = kPendulumInertia * wn * wn - kGravityStiffness, k2 = 2.0 * zeta * wn * kPendulumInertia;
  const int n = 200;  // 2 s
  const std::string extra = ", sample_period: 0.01, sensor: {delay: 0.01}";
  const std::string analysis = "analysis: {type: dynamic, duration: 2.0, step: 0.001, adaptive: false}\n";
  const fs::path dir = scratch("delay");
  write_gain(dir / "K.mtx", Eigen::MatrixXd::Zero(1, 2));
  const double c = hinge_model(compile(pendulum(spin, analysis, extra), dir / "m.yaml")).Cz.coeff(0, 0);
  Eigen::MatrixXd K(1, 2);
  K << k1 * c, k2 * c;
  write_gain(dir / "K.mtx", K);
  const solver::Model m = compile(pendulum(spin, analysis, extra), dir / "m.yaml");
  ASSERT_EQ(m.controllers.size(), 1u);

  // The exact recursion on [q, q'] (u = -k1 q - k2 q' = -K x): J q'' + K_g q = u held over each period, the
  // controller seeing the state of the previous sample (the initial state at t = 0).
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();  // [[A, B], [0, 0]]
  aug << 0.0, 1.0, 0.0, -kGravityStiffness / kPendulumInertia, 0.0, 1.0 / kPendulumInertia, 0.0, 0.0, 0.0;
  const Eigen::Matrix3d E = (aug * T).exp();
  const Eigen::Matrix2d Phi = E.topLeftCorner<2, 2>();
  const Eigen::Vector2d Gamma = E.topRightCorner<2, 1>();
  std::vector<double> exact(n + 1);
  Eigen::Vector2d x(0.0, spin), seen = x;
  double peak = 0.0;
  for (int k = 0; k <= n; ++k) {
    exact[k] = x[0];
    peak = std::max(peak, std::abs(x[0]));
    const double u = -(k1 * seen[0] + k2 * seen[1]);
    seen = x;
    x = Phi * x + Gamma * u;
  }

  double previous = INFINITY;
  for (const int sub : {10, 20, 40}) {
    solver::DynamicOptions o;
    o.duration = n * T;
    o.step = T / sub;
    o.adaptive = false;
    std::vector<double> q(n + 1, NAN);
    std::vector<Eigen::VectorXd> x_exact(n + 1);
    double worst = 0.0, worst_lag = 0.0;
    const solver::DynamicResult r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
      const long k = std::lround(f.time / T);
      if (std::abs(f.time / T - k) > 1e-6 || k > n) return;
      q[k] = (*f.joint_q)[0];
      x_exact[k] = solver::feedback_state(m.controllers[0], *f.state);
      // What the controller sampled at t_k is the state at t_{k-1} (tables/controllers.csv's measurement is x_1).
      const Eigen::VectorXd& seen_now = f.state->controllers[0].state;
      worst_lag = std::max(worst_lag, (seen_now - x_exact[k > 0 ? k - 1 : 0]).lpNorm<Eigen::Infinity>());
      EXPECT_DOUBLE_EQ(f.state->controllers[0].measurement, seen_now[0]);
    });
    ASSERT_TRUE(r.completed) << r.message;
    for (int k = 0; k <= n; ++k) worst = std::max(worst, std::abs(q[k] - exact[k]));
    const double err = worst / peak;
    SCOPED_TRACE("steps per sample " + std::to_string(sub) + ": error " + std::to_string(err) + " of the peak");
    EXPECT_LT(worst_lag, 1e-14);  // the recorded state itself, the delay landing on a step's end
    // Second order in the step: each step after a sample starts from the accelerations just after the command's
    // jump (the solver's correct_for_input_jump). Measured 1.94e-6, 5.20e-7 and 1.66e-7 of the peak at 10, 20 and
    // 40 steps per sample (without that correction: 4.03e-3, 2.02e-3, 1.01e-3, first order).
    EXPECT_LT(err, 4e-4 / (sub * sub));
    if (std::isfinite(previous)) EXPECT_LT(err, 0.4 * previous);
    previous = err;
  }
  fs::remove_all(dir);
}
