// tests/validation/driven_joints_validation_test.cpp — driven joints against closed-form solutions: a
// four-bar linkage driven at its crank follows its loop-closure kinematics, a series elastic actuator
// (flexible joint driven through its spring and damper) follows the damped oscillator's solution, a
// prescribed torque spins a body up as tau t^2 / (2 J), the stiff limit of a series elastic actuator is
// the rigid drive, and the work of the drives balances the energy.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "solver/dynamic_solver.hpp"
#include "solver/static_solver.hpp"
#include "model/compile_model.hpp"
#include "tests/test_utils/compile_yaml.hpp"

using namespace rf;
using ::testing::HasSubstr;

namespace {

using test::Compiled;
using test::compile_yaml;
using test::Expect;

int joint_index(const solver::Model& m, const std::string& name) {
  for (size_t j = 0; j < m.joints.size(); ++j)
    if (m.joints[j].name == name) return static_cast<int>(j);
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

solver::DynamicOptions fixed_step(double duration, double step) {
  solver::DynamicOptions o;
  o.duration = duration;
  o.step = step;
  o.rho_inf = 0.9;
  o.tolerance = 1e-12;
  o.adaptive = false;
  return o;
}

// Four-bar linkage: ground pivots O2 = (0, 0) and O4 = (d, 0); crank O2-A of length a at 90 degrees,
// rocker O4-B (B0 about 100 degrees from the x axis), coupler A-B.
constexpr double kA = 0.2, kD = 0.5;
const Eigen::Vector2d kB0(0.439223, 0.344683);
const double kC = (kB0 - Eigen::Vector2d(kD, 0.0)).norm();
const double kB = (kB0 - Eigen::Vector2d(0.0, kA)).norm();
const double kTheta4_0 = std::atan2(kB0.y(), kB0.x() - kD);

// Rocker angle for crank angle theta2 by loop closure: B on the circle of radius b about A and of radius
// c about O4, on the branch nearest `near`.
double rocker_angle(double theta2, double near) {
  const Eigen::Vector2d A(kA * std::cos(theta2), kA * std::sin(theta2)), O4(kD, 0.0);
  const Eigen::Vector2d d = O4 - A;
  const double L = d.norm(), x = (kB * kB - kC * kC + L * L) / (2 * L), y = std::sqrt(kB * kB - x * x);
  const Eigen::Vector2d base = A + x * d / L, n(-d.y() / L, d.x() / L);
  double best = 0.0, gap = INFINITY;
  for (double s : {1.0, -1.0}) {
    const Eigen::Vector2d B = base + s * y * n;
    const double th = std::atan2(B.y(), B.x() - kD);
    if (std::abs(std::remainder(th - near, 2 * M_PI)) < gap) gap = std::abs(std::remainder(th - near, 2 * M_PI)), best = th;
  }
  return near + std::remainder(best - near, 2 * M_PI);
}

std::string four_bar(const std::string& crank_joint_extra, const std::string& rocker_joint_extra = "") {
  const Eigen::Vector2d A(0.0, kA), B = kB0;
  auto v = [](const Eigen::Vector2d& p) {
    return "[" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", 0]";
  };
  // std::to_string keeps 6 decimals: every point above is exact in 6 decimals.
  return "rigid_bodies:\n"
         "  - {name: crank, mass: 0.2, inertia: [1.0e-4, 1.0e-3, 1.0e-3], position: " + v(A / 2) + "}\n"
         "  - {name: coupler, mass: 0.5, inertia: [1.0e-4, 1.0e-2, 1.0e-2], position: " + v((A + B) / 2) + "}\n"
         "  - {name: rocker, mass: 0.3, inertia: [1.0e-4, 3.0e-3, 3.0e-3], position: " + v((B + Eigen::Vector2d(kD, 0)) / 2) + "}\n"
         "joints:\n"
         "  - {name: j0, type: revolute, a: ground, b: crank, position: [0, 0, 0]" + crank_joint_extra + "}\n"
         "  - {name: j1, type: revolute, a: crank, b: coupler, position: " + v(A) + "}\n"
         "  - {name: j2, type: revolute, a: coupler, b: rocker, position: " + v(B) + "}\n"
         "  - {name: j3, type: revolute, a: ground, b: rocker, position: [" + std::to_string(kD) + ", 0, 0]" +
         rocker_joint_extra + "}\n"
         "loads: [{type: gravity, value: [0, -9.81, 0]}]\n";
}

}  // namespace

TEST(DrivenJoints, FourBarDrivenAtItsCrankFollowsTheLoopClosureKinematics) {
  // Crank driven 0 -> 1 rad in 1 s (bang-bang acceleration). The rocker angle of the one-degree-of-freedom
  // loop is fixed by the geometry: theta4(theta2) from the two-circle intersection (e.g. Norton, Design of
  // Machinery, ch. 4); its rate by central differences of that closed form.
  const Compiled c = compile_yaml(four_bar(", motion: {type: bang_bang, from: 0, to: 1.0, start: 0, end: 1.0}"));
  ASSERT_TRUE(c.ok);
  const int j0 = joint_index(c.model, "j0"), j3 = joint_index(c.model, "j3");
  const double th4_0 = kTheta4_0;
  solver::TimeProfile drive = c.model.profiles[c.model.joints[j0].profile];
  double worst_q = 0.0, worst_rate = 0.0, worst_crank = 0.0, worst_accel = 0.0, peak_rate = 0.0;
  double energy_gap = 0.0, drive_work = 0.0;
  double e0 = NAN;
  const auto r = solver::solve_dynamic(c.model, fixed_step(1.2, 1e-3), [&](const solver::DynamicFrame& f) {
    const auto states = solver::compute_joint_states(c.model, *f.X_WN, *f.constraint_forces, f.v, f.vdot, {f.time});
    const double crank = M_PI / 2 + drive.value(f.time);
    worst_crank = std::max(worst_crank, std::abs(states[j0].q - drive.value(f.time)));
    const double th4 = rocker_angle(crank, th4_0 + states[j3].q);
    worst_q = std::max(worst_q, std::abs(th4_0 + states[j3].q - th4));
    const double e = 1e-6;
    const double rate = (rocker_angle(M_PI / 2 + drive.value(f.time + e), th4) -
                         rocker_angle(M_PI / 2 + drive.value(f.time - e), th4)) / (2 * e);
    peak_rate = std::max(peak_rate, std::abs(rate));
    if (f.time > 0.0) worst_rate = std::max(worst_rate, std::abs(states[j3].q_dot - rate));
    // Away from the jumps of the bang-bang acceleration (t = 0.5, 1 s): after a jump the accelerations
    // ring at the Nyquist frequency, damped by the factor rho_inf = 0.9 per step (100 steps: 3e-5).
    const auto after = [&](double jump) { return f.time >= jump && f.time < jump + 0.1; };
    if (!after(0.5) && !after(1.0))
      worst_accel = std::max(worst_accel, std::abs(states[j0].q_ddot - drive.evaluate(f.time).accel));
    const double total = f.kinetic + f.gravitational - f.drive_work;
    if (std::isnan(e0)) e0 = total;
    energy_gap = std::max(energy_gap, std::abs(total - e0));
    drive_work = f.drive_work;
  });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_LT(worst_crank, 1e-10);           // the drive row holds to the Newton tolerance
  EXPECT_LT(worst_q, 1e-9);                // the loop closes exactly at every step
  EXPECT_LT(worst_rate, 2e-3 * peak_rate); // velocities of the index-3 formulation: O(h^2)
  EXPECT_LT(worst_accel, 0.01 * 4.0);      // accelerations: within 1 % of the peak 4 rad/s^2
  // The drive lifts the links against gravity and speeds them up: its work balances kinetic plus
  // potential energy (trapezoidal rule on the drive's power, rho_inf = 0.9 dissipation).
  EXPECT_GT(std::abs(drive_work), 1e-3);
  EXPECT_LT(energy_gap, 2e-3 * std::abs(drive_work));
}

TEST(DrivenJoints, SeriesElasticActuatorFollowsTheDampedOscillator) {
  // Body of inertia J on a revolute joint whose spring K and damper D are driven at their far end by
  // q_d = r t: with e = q - q_d, J e'' + D e' + K e = 0, e(0) = 0, e'(0) = -r, so
  // q = r t - r exp(-zeta w t) sin(wd t) / wd, w = sqrt(K / J), zeta = D / (2 sqrt(K J)).
  const double J = 0.01, K = 4.0, D = 0.08, rate = 0.5;
  const Compiled c = compile_yaml("rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.01, 0.01, 0.01]}\n"
                                  "joints: [{name: sea, type: revolute, a: ground, b: disc, stiffness: 4.0, damping: 0.08, "
                                  "motion: {type: ramp, from: 0, to: 5.0, start: 0, end: 10.0}}]\n");
  ASSERT_TRUE(c.ok);
  const double w = std::sqrt(K / J), zeta = D / (2 * std::sqrt(K * J)), wd = w * std::sqrt(1 - zeta * zeta);
  for (double h : {2e-3, 1e-3}) {
    double worst = 0.0, worst_force = 0.0;
    auto o = fixed_step(1.0, h);
    o.rho_inf = 1.0;
    const auto r = solver::solve_dynamic(c.model, o, [&](const solver::DynamicFrame& f) {
      const auto s = solver::compute_joint_states(c.model, *f.X_WN, *f.constraint_forces, f.v, f.vdot, {f.time});
      const double decay = std::exp(-zeta * w * f.time);
      const double exact = rate * f.time - rate * decay * std::sin(wd * f.time) / wd;
      worst = std::max(worst, std::abs(s[0].q - exact));
      // The actuator's force K (q_d - q) + D (q_d' - q') is J q''.
      worst_force = std::max(worst_force, std::abs(s[0].drive_force - J * s[0].q_ddot));
    });
    ASSERT_TRUE(r.completed) << r.message;
    // Second order: (w h)^2 = 1.6e-3 / 4e-4 of the transient amplitude r / wd = 0.0255 rad.
    EXPECT_LT(worst, 0.5 * (w * h) * (w * h) * rate / wd) << "h = " << h;
    EXPECT_LT(worst_force, 1e-6) << "h = " << h;
  }
}

TEST(DrivenJoints, PrescribedTorqueSpinsABodyUpAsTauTSquaredOverTwoJ) {
  // Constant tau on a free revolute joint: q = tau t^2 / (2 J), exactly reproduced by generalized-alpha
  // (quadratic motion); the drive's work tau q equals the kinetic energy.
  const Compiled c = compile_yaml("rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.02, 0.02, 0.01]}\n"
                                  "joints: [{name: motor, type: revolute, a: ground, b: disc, force: {type: constant, value: 0.02}}]\n");
  ASSERT_TRUE(c.ok);
  double worst = 0.0, q_end = 0.0, kinetic = 0.0, work = 0.0;
  const auto r = solver::solve_dynamic(c.model, fixed_step(1.0, 1e-2), [&](const solver::DynamicFrame& f) {
    const auto s = solver::compute_joint_states(c.model, *f.X_WN, *f.constraint_forces, f.v, f.vdot, {f.time});
    worst = std::max(worst, std::abs(s[0].q - f.time * f.time));
    q_end = s[0].q;
    kinetic = f.kinetic;
    work = f.drive_work;
    EXPECT_NEAR(s[0].drive_force, 0.02, 1e-15);
  });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_LT(worst, 1e-10);
  EXPECT_NEAR(q_end, 1.0, 1e-10);
  EXPECT_NEAR(kinetic, 0.02, 1e-10);  // 0.5 J (2 t)^2 at t = 1
  EXPECT_NEAR(work, 0.02, 1e-10);
}

TEST(DrivenJoints, StiffSeriesElasticActuatorApproachesTheRigidDrive) {
  // A pendulum (0.5 kg at 0.3 m) driven 0 -> 1 rad in 1 s: through a spring of growing stiffness, the
  // lag behind the rigid drive falls as 1/K (the spring carries the same torque with deflection tau/K).
  auto model = [](const std::string& joint_extra) {
    return "rigid_bodies:\n  - {name: bob, mass: 0.5, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [0.3, 0, 0], "
           "reference_point: [0, 0, 0]}\n"
           "joints: [{name: shoulder, type: revolute, a: ground, b: bob, position: [0, 0, 0]" + joint_extra + "}]\n"
           "loads: [{type: gravity, value: [0, -9.81, 0]}]\n";
  };
  const std::string motion = ", motion: {type: smooth, from: 0, to: 1.0, start: 0, end: 1.0}";
  auto final_angle = [&](const std::string& extra) {
    const Compiled c = compile_yaml(model(extra));
    double q = NAN;
    const auto r = solver::solve_dynamic(c.model, fixed_step(1.0, 1e-3), [&](const solver::DynamicFrame& f) {
      q = solver::compute_joint_states(c.model, *f.X_WN, *f.constraint_forces, f.v, f.vdot, {f.time})[0].q;
    });
    EXPECT_TRUE(r.completed) << r.message;
    return q;
  };
  const double rigid = final_angle(motion);
  EXPECT_NEAR(rigid, 1.0, 1e-10);
  double previous = INFINITY;
  for (double K : {1e3, 1e4, 1e5}) {
    // Critically damped spring so that the comparison sees the quasi-static lag, not ringing.
    const double D = 2.0 * std::sqrt(K * 0.5 * 0.09);
    const double lag = std::abs(final_angle(", stiffness: " + std::to_string(K) + ", damping: " + std::to_string(D) + motion) - rigid);
    // Static lag at the end: m g l cos(1) / K.
    EXPECT_NEAR(lag, 0.5 * 9.81 * 0.3 * std::cos(1.0) / K, 0.05 * 0.5 * 9.81 * 0.3 * std::cos(1.0) / K) << K;
    EXPECT_LT(lag, previous / 5);
    previous = lag;
  }
}

TEST(DrivenJoints, StaticsDrivesJointsToTheirFinalValue) {
  // In statics a drive moves its joint to load_factor times its final value: the crank of the four-bar
  // ends at 1 rad and the rocker where loop closure puts it.
  const Compiled c = compile_yaml(four_bar(", motion: {type: bang_bang, from: 0, to: 1.0, start: 0, end: 1.0}"));
  ASSERT_TRUE(c.ok);
  const auto r = solver::solve_static(c.model, solver::StaticOptions{});
  ASSERT_TRUE(r.converged) << r.message;
  const auto s = solver::compute_joint_states(c.model, r.X_WN, r.constraint_forces, nullptr, nullptr, {NAN, 1.0});
  const int j0 = joint_index(c.model, "j0"), j3 = joint_index(c.model, "j3");
  EXPECT_NEAR(s[j0].q, 1.0, 1e-10);
  const double th4_0 = kTheta4_0;
  EXPECT_NEAR(th4_0 + s[j3].q, rocker_angle(M_PI / 2 + 1.0, th4_0), 1e-5);
}

TEST(DrivenJointsBadInput, DrivingAClosedLoopTwiceIsReportedAsOverConstrained) {
  const Compiled c = compile_yaml(four_bar(", motion: {type: bang_bang, to: 1.0, end: 1.0}",
                                           ", motion: {type: bang_bang, to: 0.5, end: 1.0}"),
                                  "inline.yaml", Expect::errors_allowed);
  EXPECT_FALSE(c.ok);
  EXPECT_THAT(c.diagnostics, HasSubstr("joint 'j3': its prescribed rotation about the joint's z is already fixed"));
  EXPECT_THAT(c.diagnostics, HasSubstr("over-constrained"));
}

TEST(DrivenJointsBadInput, ProfilesAndDrivesAreChecked) {
  const std::string body = "rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.01, 0.01, 0.01]}\n";
  auto joint = [&](const std::string& rest) { return body + "joints:\n  - {name: j, a: ground, b: disc, " + rest + "}\n"; };
  const std::string dyn = "analysis: {type: dynamic, duration: 1, step: 0.01}\n";
  struct Case {
    std::string yaml, message;
  } cases[] = {
      {joint("type: spherical, motion: {type: ramp, end: 1}"), "only revolute and prismatic joints have, not spherical"},
      {joint("type: revolute, motion: {type: ramp, end: 1}, force: {type: constant, value: 1}"), "not both"},
      {joint("type: revolute, motion: {type: table, points: [[0, 0], [0.5, 1], [0.4, 2]]}"),
       "inline.yaml:4:100: error: joints[0]: motion: points[2]: time 0.4 s is not after the previous point's 0.5 s"},
      {joint("type: revolute, motion: {type: spline, points: [[0, 0]]}"), "at least 2 [time, value] pairs"},
      {joint("type: revolute, motion: {type: bang_bang, start: 1, end: 0.5}"), "must be after start"},
      {joint("type: revolute, motion: {type: polynomial, order: 4, end: 1}"), "must be 3, 5 or 7"},
      {joint("type: revolute, motion: {type: trapezoid, accel_fraction: 0.7, end: 1}"), "at most 0.5"},
      {joint("type: revolute, motion: {type: ramp, end: 1, frequency: 2}"), "'frequency' is not allowed for a ramp profile"},
      {joint("type: revolute, motion: {type: bang_bang_, end: 1}"), "did you mean 'bang_bang'?"},
      {joint("type: revolute, motion: {type: ramp, from: 0.2, to: 1, end: 1}") + dyn,
       "the prescribed motion starts at 0.2"},
      {joint("type: revolute, motion: {type: table, file: no_such_table.csv}"), "cannot read the table"},
  };
  for (const Case& k : cases) {
    const Compiled c = compile_yaml(k.yaml, "inline.yaml", Expect::errors_allowed);
    EXPECT_FALSE(c.ok) << k.yaml;
    EXPECT_THAT(c.diagnostics, HasSubstr(k.message)) << k.yaml;
  }
}

TEST(DrivenJointsBadInput, ATableFileThatGoesBackInTimeNamesItsLine) {
  const auto dir = std::filesystem::temp_directory_path() / "rodforge_driven_joints_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "motion.csv") << "time, angle\n0, 0\n0.5, 0.2\n# a comment\n0.5, 0.3\n1.0, 0.4\n";
  }
  const std::string yaml = "rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.01, 0.01, 0.01]}\n"
                           "joints: [{name: j, type: revolute, a: ground, b: disc, motion: {type: table, file: motion.csv}}]\n";
  const Compiled bad = compile_yaml(yaml, (dir / "model.yaml").string(), Expect::errors_allowed);
  EXPECT_THAT(bad.diagnostics, HasSubstr((dir / "motion.csv").string() + ":5:1: error: time 0.5 s is not after the "
                                                                       "previous row's 0.5 s"));
  { std::ofstream(dir / "motion.csv") << "time, angle\n0, 0\n0.5, 0.2\n1.0, 0.4\n"; }
  const Compiled good = compile_yaml(yaml, (dir / "model.yaml").string());
  ASSERT_TRUE(good.ok);
  EXPECT_DOUBLE_EQ(good.model.profiles[0].value(0.75), 0.3);
  std::filesystem::remove_all(dir);
}
