// tests/validation/dynamics_validation_test.cpp — the Lie-group generalized-alpha integrator against exact
// solutions (torque-free precession, the large-amplitude pendulum period), published benchmarks (the
// heavy top of Bruls, Cardona & Arnold 2012) and converged references (a soft cantilever falling under
// gravity), with its temporal order and energy behaviour. Each test names its reference and tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/dynamic_solver.hpp"
#include "solver/initial_state.hpp"
#include "solver/inertia.hpp"
#include "solver/lie/se3.hpp"
#include "model/compile_model.hpp"
#include "tests/test_utils/compile_yaml.hpp"

using namespace rf;

namespace {

using test::compile;

solver::DynamicResult run(const solver::Model& m, double duration, double h, double rho = 0.9,
                          const std::function<void(const solver::DynamicFrame&)>& on_frame = {}) {
  solver::DynamicOptions o;
  o.duration = duration;
  o.step = h;
  o.rho_inf = rho;
  o.tolerance = 1e-12;
  o.adaptive = false;
  const auto r = solver::solve_dynamic(m, o, on_frame);
  EXPECT_TRUE(r.completed) << r.message;
  return r;
}

double order(double e1, double e2) { return std::log2(e1 / e2); }

}  // namespace

TEST(Inertia, ForceDerivativeMatchesFiniteDifferences) {
  Mat6 A = Mat6::Random();
  const Mat6 M = A * A.transpose() + Mat6::Identity();
  Vec6 v, acc;
  v << 0.3, -1.2, 0.5, 2.0, -0.7, 1.1;
  acc << 0.1, 0.2, -0.3, 0.4, 0.5, -0.6;
  Vec6 f, fp, fm;
  Mat6 D;
  solver::nodal_inertia_force(M, v, acc, f, &D);
  for (int j = 0; j < 6; ++j) {
    Vec6 dv = Vec6::Zero();
    dv[j] = 1e-6;
    solver::nodal_inertia_force(M, v + dv, acc, fp, nullptr);
    solver::nodal_inertia_force(M, v - dv, acc, fm, nullptr);
    EXPECT_LT(((fp - fm) / 2e-6 - D.col(j)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(Dynamics, TorqueFreeAxisymmetricBodyPrecessesExactly) {
  // J = diag(1, 1, 2), omega0 = (1, 0, 3) in body axes: Euler's equations give omega = (cos 3t, sin 3t, 3);
  // the world angular momentum R J omega is constant. Second order in the step.
  const solver::Model m = compile(R"(rigid_bodies:
  - {name: top, mass: 1.0, inertia: [1.0, 1.0, 2.0], angular_velocity: [1.0, 0, 3.0]}
)");
  std::vector<double> err;
  for (double h : {0.02, 0.01, 0.005}) {
    const auto r = run(m, 1.0, h);
    const Vec3 w = r.v[0].tail<3>();
    err.push_back((w - Vec3(std::cos(3.0), std::sin(3.0), 3.0)).norm());
    const Vec3 L = r.X_WN[0].R * (Vec3(1.0, 1.0, 2.0).asDiagonal() * w);
    EXPECT_LT((L - Vec3(1.0, 0.0, 6.0)).norm(), 10 * h * h) << h;
  }
  EXPECT_LT(err[2], 1e-3);
  EXPECT_NEAR(order(err[0], err[1]), 2.0, 0.15);
  EXPECT_NEAR(order(err[1], err[2]), 2.0, 0.15);
}

TEST(Dynamics, LargeAmplitudePendulumPeriodMatchesTheEllipticIntegral) {
  // Rigid body (m = 1 kg, J_c = 0.01 kg m^2) pinned 0.5 m from its centre of gravity, released at rest
  // from theta0 = 2 rad: T = 4 sqrt(I_p / (m g l)) K(sin(theta0 / 2)), I_p = J_c + m l^2.
  const double l = 0.5, th0 = 2.0, g = 9.81, Ip = 0.01 + l * l;
  const double T = 4.0 * std::sqrt(Ip / (g * l)) * std::comp_ellint_1(std::sin(th0 / 2));
  const std::string yaml = "rigid_bodies:\n  - {name: bob, mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [" +
                           std::to_string(l * std::sin(th0)) + ", 0, " + std::to_string(-l * std::cos(th0)) +
                           "], reference_point: [0, 0, 0]}\n"
                           "supports: [{point: bob, type: pin}]\nloads: [{type: gravity, value: [0, 0, -9.81]}]\n";
  const solver::Model m = compile(yaml);
  // Times where the centre of gravity crosses x = 0 (T/4, 3T/4, ...), interpolated in the step.
  std::vector<double> crossings;
  double t_prev = 0.0, x_prev = l * std::sin(th0);
  auto on_frame = [&](const solver::DynamicFrame& f) {
    const double x = ((*f.X_WN)[0] * m.body_X_NB[0]).p.x();
    if (f.step > 0 && (x_prev > 0) != (x > 0)) crossings.push_back(t_prev + (f.time - t_prev) * x_prev / (x_prev - x));
    t_prev = f.time;
    x_prev = x;
  };
  run(m, 1.2 * T, 2e-4, 1.0, on_frame);
  ASSERT_GE(crossings.size(), 2u);
  EXPECT_NEAR(2.0 * (crossings[1] - crossings[0]) / T, 1.0, 1e-4);
  EXPECT_NEAR(crossings[0] / (T / 4), 1.0, 1e-4);
}

TEST(Dynamics, LocalErrorControlSizesTheStepToTheTolerance) {
  // The pendulum above over one period, with the step chosen by the local error estimate from a largest
  // step of T/8: at T/4, T/2, 3T/4 and T the centre of gravity is at x = 0, -l sin(theta0), 0, l sin(theta0).
  // A 100 times tighter tolerance gives about 100^(1/3) = 4.6 times more steps (local error ~ h^3) and a
  // global error smaller by about 100^(2/3) = 22.
  const double l = 0.5, th0 = 2.0, g = 9.81, Ip = 0.01 + l * l;
  const double T = 4.0 * std::sqrt(Ip / (g * l)) * std::comp_ellint_1(std::sin(th0 / 2));
  const std::string yaml = "rigid_bodies:\n  - {name: bob, mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [" +
                           std::to_string(l * std::sin(th0)) + ", 0, " + std::to_string(-l * std::cos(th0)) +
                           "], reference_point: [0, 0, 0]}\n"
                           "supports: [{point: bob, type: pin}]\nloads: [{type: gravity, value: [0, 0, -9.81]}]\n";
  const solver::Model m = compile(yaml);
  const double x0 = ((m.node_X0[0]) * m.body_X_NB[0]).p.x();
  double error[2] = {0, 0};
  int steps[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    solver::DynamicOptions o;
    o.duration = T;
    o.step = T / 8;
    o.output_interval = T / 4;
    o.rho_inf = 0.9;
    o.tolerance = 1e-12;
    o.error_tolerance = k == 0 ? 1e-5 : 1e-7;
    const double expected[] = {x0, 0.0, -x0, 0.0, x0};
    const auto r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
      const double x = ((*f.X_WN)[0] * m.body_X_NB[0]).p.x();
      error[k] = std::max(error[k], std::abs(x - expected[f.step]));
    });
    ASSERT_TRUE(r.completed) << r.message;
    ASSERT_EQ(r.frames, 5);
    steps[k] = r.steps;
  }
  RecordProperty("steps", std::to_string(steps[0]) + " " + std::to_string(steps[1]));
  RecordProperty("errors", std::to_string(error[0]) + " " + std::to_string(error[1]));
  EXPECT_LT(error[1], 1e-3 * l);
  EXPECT_GT(error[0] / error[1], 8.0) << error[0] << " " << error[1];
  const double ratio = static_cast<double>(steps[1]) / steps[0];
  EXPECT_GT(ratio, 3.0) << steps[0] << " " << steps[1];
  EXPECT_LT(ratio, 7.0) << steps[0] << " " << steps[1];
}

TEST(Dynamics, HeavyTopConvergesAtSecondOrder) {
  // Bruls, Cardona & Arnold, Mech. Mach. Theory 48 (2012) sec. 6.1: m = 15 kg, J = diag(0.234375,
  // 0.46875, 0.234375) kg m^2 about the centre of gravity at X = (0, 1, 0) from the fixed point,
  // Omega0 = (0, 150, -4.61538) rad/s, g = 9.81 m/s^2 along -z. Configuration and velocity at
  // t = 0.2 s against a step of 1/16 ms: the error falls by 4 per halving.
  const solver::Model m = compile(R"(rigid_bodies:
  - {name: top, mass: 15.0, inertia: [0.234375, 0.46875, 0.234375], position: [0, 1, 0],
     reference_point: [0, 0, 0], angular_velocity: [0, 150, -4.61538]}
supports: [{point: top, type: pin}]
loads: [{type: gravity, value: [0, 0, -9.81]}]
)");
  const auto ref = run(m, 0.2, 6.25e-5);
  std::vector<double> eq, ev;
  for (double h : {1e-3, 5e-4, 2.5e-4}) {
    const auto r = run(m, 0.2, h);
    eq.push_back(lie::log_so3(ref.X_WN[0].R.transpose() * r.X_WN[0].R).norm());
    ev.push_back((r.v[0] - ref.v[0]).norm());
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(order(eq[i], eq[i + 1]), 2.0, 0.2) << i;
    EXPECT_NEAR(order(ev[i], ev[i + 1]), 2.0, 0.2) << i;
  }
}

namespace {
std::string soft_cantilever(int elements, const std::string& gravity_profile = "") {
  return "beams:\n  - name: rod\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: " + std::to_string(elements) +
         "\n    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1, "
         "rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}\n"
         "supports: [{point: rod.start, type: clamp}]\n"
         "loads: [{type: gravity, value: [0, 0, -9.81]" + gravity_profile + "}]\n";
}
Vec3 tip(const solver::Model& m, const solver::DynamicResult& r) {
  for (const auto& p : m.points)
    if (p.name == "rod.end") return solver::point_pose(m, r.X_WN, p).p;
  return Vec3::Zero();
}
}  // namespace

TEST(Dynamics, SoftCantileverFallingUnderGravityAgainstAFineReference) {
  // samples/dynamics/cantilever_gravity.yaml: 20 elements, step 0.01 s, 1 s of motion; reference 80
  // elements, step 1 ms. Tip within 0.5 % of the rod length.
  const solver::Model coarse = compile(soft_cantilever(20)), fine = compile(soft_cantilever(80));
  const Vec3 a = tip(coarse, run(coarse, 1.0, 0.01)), b = tip(fine, run(fine, 1.0, 1e-3));
  EXPECT_LT((a - b).norm(), 5e-3);
  EXPECT_LT(b.z(), -0.05);  // it fell (and is swinging back up at t = 1 s)
}

TEST(Dynamics, TemporalOrderIsTwoForASmoothlyAppliedLoad) {
  // Gravity switched on along a C2 S-curve over 0.2 s (a sudden load limits the order to 1.5):
  // tip at t = 0.5 s for steps 10, 5, 2.5 ms against 0.3125 ms, 12 elements.
  const solver::Model m = compile(soft_cantilever(12, ", profile: {type: smooth, start: 0, end: 0.2}"));
  const Vec3 ref = tip(m, run(m, 0.5, 3.125e-4));
  std::vector<double> e;
  for (double h : {0.01, 0.005, 0.0025}) e.push_back((tip(m, run(m, 0.5, h)) - ref).norm());
  EXPECT_NEAR(order(e[0], e[1]), 2.0, 0.25);
  EXPECT_NEAR(order(e[1], e[2]), 2.0, 0.25);
}

TEST(Dynamics, UndampedFlexiblePendulumKeepsItsEnergy) {
  // A soft rod pinned at one end, released horizontally under gravity, rho_inf = 1 (no numerical
  // dissipation): kinetic + elastic + gravitational energy stays within 0.5 % of the energy exchanged
  // over 2 s with a 5 ms step.
  const solver::Model m = compile(R"(beams:
  - name: rod
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 10
    section: {EA: 1.0e5, GA2: 1.0e5, GA3: 1.0e5, GJ: 5.0, EI2: 5.0, EI3: 5.0, mass_per_length: 0.1,
              rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}
supports: [{point: rod.start, type: pin}]
loads: [{type: gravity, value: [0, 0, -9.81]}]
)");
  double e_min = INFINITY, e_max = -INFINITY, v_min = INFINITY;
  run(m, 2.0, 5e-3, 1.0, [&](const solver::DynamicFrame& f) {
    const double E = f.kinetic + f.elastic + f.gravitational - f.external_work;
    e_min = std::min(e_min, E), e_max = std::max(e_max, E), v_min = std::min(v_min, f.gravitational);
  });
  EXPECT_LT(e_max - e_min, 5e-3 * std::abs(v_min));
}

TEST(Dynamics, StartingFromStaticEquilibriumStaysAtRest) {
  // The soft cantilever under constant gravity, started from its static equilibrium instead of the
  // straight reference: nothing moves (the consistent initial accelerations vanish), and the pose is the
  // static solution. Started straight, the same rod falls by centimetres.
  const solver::Model m = compile(
      "beams:\n  - name: rod\n    start: [0, 0, 0]\n    end: [1, 0, 0]\n    elements: 10\n"
      "    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1, "
      "rotary_inertia: [1.0e-4, 1.0e-4, 1.0e-4]}\nsupports: [{point: rod.start, type: clamp}]\n"
      "loads: [{type: gravity, value: [0, 0, -9.81]}]\n");
  const auto eq = solver::solve_equilibrium_at(m, 0.0, solver::StaticOptions{});
  ASSERT_TRUE(eq.converged) << eq.message;
  const int tip = m.n_nodes - 1;
  const double sag = eq.X_WN[tip].p.z();
  EXPECT_LT(sag, -0.1);
  solver::DynamicOptions o;
  o.duration = 0.5;
  o.step = 5e-3;
  o.tolerance = 1e-10;
  double drift = 0.0;
  const auto r = solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) {
    drift = std::max(drift, ((*f.X_WN)[tip].p - eq.X_WN[tip].p).norm());
  }, nullptr, &eq.X_WN);
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_LT(drift, 1e-8);
  double fall = 0.0;
  solver::solve_dynamic(m, o, [&](const solver::DynamicFrame& f) { fall = std::max(fall, -(*f.X_WN)[tip].p.z()); });
  EXPECT_GT(fall, 0.05);
}

TEST(Dynamics, FrozenModelHoldsLoadsAndDrivesAtTheirValueAtThatTime) {
  const solver::Model m = compile(
      "rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.01, 0.01, 0.01]}\n"
      "joints: [{name: j, type: revolute, a: ground, b: disc, stiffness: 1.0, "
      "motion: {type: ramp, from: 0, to: 2.0, start: 0, end: 1}}]\n"
      "loads: [{type: moment, point: disc, value: [0, 0, 0.5], profile: {type: ramp, start: 0, end: 2}}]\n");
  const solver::Model f = solver::frozen_at(m, 0.5);
  ASSERT_EQ(f.loads.size(), 1u);
  EXPECT_EQ(f.loads[0].profile, -1);
  EXPECT_DOUBLE_EQ(f.loads[0].moment.z(), 0.5 * 0.25);
  EXPECT_DOUBLE_EQ(f.profiles[f.joints[0].profile].final_value(), 1.0);
  // Statics of the frozen model: the series elastic spring about q_d = 1 rad balances the moment:
  // K (q - 1) = 0.125 -> q = 1.125.
  const auto eq = solver::solve_equilibrium_at(m, 0.5, solver::StaticOptions{});
  ASSERT_TRUE(eq.converged) << eq.message;
  const auto s = solver::compute_joint_states(f, eq.X_WN, eq.constraint_forces, nullptr);
  EXPECT_NEAR(s[0].q, 1.125, 1e-9);
}
