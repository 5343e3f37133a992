// tests/validation/joints_validation_test.cpp — joints as constraints with multipliers, in statics and
// dynamics: equivalence with supports and with shared nodes, the large-amplitude pendulum on a revolute
// joint (elliptic-integral period), and a closed four-bar loop whose redundant rows are detected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/dynamic_solver.hpp"
#include "solver/static_solver.hpp"
#include "model/compile_model.hpp"
#include "tests/test_utils/compile_yaml.hpp"

using namespace rf;
using ::testing::HasSubstr;

namespace {

using test::Compiled;
using test::compile_yaml;

SE3 pose(const solver::Model& m, const std::vector<SE3>& X, const std::string& name) {
  for (const auto& p : m.points)
    if (p.name == name) return solver::point_pose(m, X, p);
  ADD_FAILURE() << "no point " << name;
  return {};
}

solver::StaticResult statics(const solver::Model& m) {
  const auto r = solver::solve_static(m, solver::StaticOptions{});
  EXPECT_TRUE(r.converged) << r.message;
  return r;
}

const std::string kArm = R"(beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 20
    section: {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0}
loads: [{type: force, point: arm.end, value: [0, 0, -10.0]}]
)";

}  // namespace

TEST(JointsStatics, FixedJointToGroundEqualsAClampAndCarriesTheReaction) {
  const Compiled clamp = compile_yaml(kArm + "supports: [{point: arm.start, type: clamp}]\n");
  const Compiled joint = compile_yaml(kArm + "joints: [{name: root, type: fixed, a: ground, b: arm.start}]\n");
  const auto r1 = statics(clamp.model), r2 = statics(joint.model);
  EXPECT_LT((pose(clamp.model, r1.X_WN, "arm.end").p - pose(joint.model, r2.X_WN, "arm.end").p).norm(), 1e-9);
  // The translation rows' multipliers are the world force the joint puts on the beam: +10 N along z.
  ASSERT_EQ(r2.constraint_forces.size(), 6);
  EXPECT_NEAR(r2.constraint_forces[2], -10.0, 1e-7);  // lambda acts on b along +axis: B^T lambda balances f
  EXPECT_NEAR(r2.constraint_forces[0], 0.0, 1e-7);
}

TEST(JointsStatics, FixedJointBetweenBeamsEqualsASharedNode) {
  const std::string sec = "{EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0}";
  const std::string two = "beams:\n  - {name: a, start: [0, 0, 0], end: [0.5, 0, 0], elements: 10, section: " + sec +
                          "}\n  - {name: b, start: [0.5, 0, 0], end: [1, 0, 0], elements: 10, section: " + sec +
                          "}\nsupports: [{point: a.start, type: clamp}]\n"
                          "joints: [{name: weld, type: fixed, a: a.end, b: b.start}]\n"
                          "loads: [{type: force, point: b.end, value: [0, 0, -10.0]}]\n";
  const Compiled joined = compile_yaml(two);
  const Compiled clamp = compile_yaml(kArm + "supports: [{point: arm.start, type: clamp}]\n");
  const auto r1 = statics(clamp.model), r2 = statics(joined.model);
  EXPECT_LT((pose(clamp.model, r1.X_WN, "arm.end").p - pose(joined.model, r2.X_WN, "b.end").p).norm(), 1e-8);
}

TEST(JointsStatics, HingeBetweenTwoCantileversCarriesNoMoment) {
  // Two clamped cantilevers of length L meeting at a revolute joint (axis y, the bending axis) under a
  // small load P at the hinge: each carries P/2 as a tip load, so the hinge deflects by (P/2) L^3 / (3 EI)
  // and each clamp carries a moment (P/2) L. A soft EA keeps the membrane force of the clamped span
  // (EA (w/L)^2 / 2) from stiffening it.
  const std::string sec = "{EA: 1.0e3, GA2: 1.0e9, GA3: 1.0e9, GJ: 10.0, EI2: 10.0, EI3: 10.0}";
  const Compiled c = compile_yaml("beams:\n  - {name: l, start: [0, 0, 0], end: [1, 0, 0], elements: 16, section: " + sec +
                                  "}\n  - {name: r, start: [2, 0, 0], end: [1, 0, 0], elements: 16, section: " + sec +
                                  "}\nsupports: [{point: l.start, type: clamp}, {point: r.start, type: clamp}]\n"
                                  "joints: [{name: hinge, type: revolute, a: l.end, b: r.end, axis: [0, 1, 0]}]\n"
                                  "loads: [{type: force, point: l.end, value: [0, 0, -0.01]}]\n");
  const auto r = statics(c.model);
  const double w = -pose(c.model, r.X_WN, "l.end").p.z(), exact = 0.005 / (3 * 10.0);
  // Discrete bending: midpoint-sampled moment, (1 - 1/(4 N^2)) (see SmallDeflectionCantilever).
  EXPECT_NEAR(w / (exact * (1 - 1.0 / (4 * 16 * 16))), 1.0, 1e-5);
  const int n0 = c.model.points[0].node;  // l.0
  const double M_root = (pose(c.model, r.X_WN, "l.start").R * r.reactions.segment<3>(6 * n0 + 3)).y();
  EXPECT_NEAR(std::abs(M_root), 0.005, 1e-7);
  // The two ends turn differently: the hinge opened.
  const double tl = pose(c.model, r.X_WN, "l.end").R.col(0).z(), tr = pose(c.model, r.X_WN, "r.end").R.col(0).z();
  EXPECT_GT(std::abs(tl + tr), 1e-4);
}

TEST(JointsDynamics, PendulumOnARevoluteJointMatchesTheEllipticPeriod) {
  // Rigid body (1 kg, J_c = 0.01 kg m^2) on a revolute joint (axis y) to the ground 0.5 m from its
  // centre of gravity, released from rest at 2 rad: T = 4 sqrt(I_p/(m g l)) K(sin(theta0/2)).
  const double l = 0.5, th0 = 2.0, Ip = 0.01 + l * l;
  const double T = 4.0 * std::sqrt(Ip / (9.81 * l)) * std::comp_ellint_1(std::sin(th0 / 2));
  const Compiled c = compile_yaml("rigid_bodies:\n  - {name: bob, mass: 1.0, inertia: [0.01, 0.01, 0.01], position: [" +
                                  std::to_string(l * std::sin(th0)) + ", 0, " + std::to_string(-l * std::cos(th0)) +
                                  "]}\njoints: [{name: pivot, type: revolute, a: ground, b: bob, position: [0, 0, 0], "
                                  "axis: [0, 1, 0]}]\nloads: [{type: gravity, value: [0, 0, -9.81]}]\n");
  std::vector<double> crossings;
  double t_prev = 0.0, x_prev = l * std::sin(th0), max_violation = 0.0;
  solver::DynamicOptions o;
  o.duration = 1.2 * T;
  o.step = 2e-4;
  o.rho_inf = 1.0;
  o.tolerance = 1e-12;
  o.adaptive = false;
  const auto r = solver::solve_dynamic(c.model, o, [&](const solver::DynamicFrame& f) {
    const SE3 X = (*f.X_WN)[0];
    const double x = X.p.x();
    max_violation = std::max(max_violation, std::abs(((X * c.model.joints[0].X_NB_J).p).norm()));
    if (f.step > 0 && (x_prev > 0) != (x > 0)) crossings.push_back(t_prev + (f.time - t_prev) * x_prev / (x_prev - x));
    t_prev = f.time;
    x_prev = x;
  });
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_GE(crossings.size(), 2u);
  EXPECT_NEAR(2.0 * (crossings[1] - crossings[0]) / T, 1.0, 1e-4);
  EXPECT_LT(max_violation, 1e-9);  // index-3: positions satisfy the joint to the Newton tolerance
}

TEST(JointsDynamics, FourBarLoopDropsRedundantRowsAndStaysAssembled) {
  // Planar four-bar of rigid links (crank 0.2 m, coupler 0.6 m, rocker 0.5 m, ground 0.6 m) with revolute
  // joints about z, swinging under gravity along -y: 4 x 5 = 20 rows on 18 dofs with mobility 1, so 3 rows
  // are redundant (out-of-plane directions) and are reported; the loop stays closed.
  const Compiled c = compile_yaml(R"(rigid_bodies:
  - {name: crank, mass: 0.2, inertia: [1.0e-4, 7.0e-4, 7.0e-4], position: [0.0, 0.1, 0]}
  - {name: coupler, mass: 0.6, inertia: [1.0e-4, 1.8e-2, 1.8e-2], position: [0.3, 0.2, 0], orientation: [1, 0, 0, 0]}
  - {name: rocker, mass: 0.5, inertia: [1.0e-4, 1.0e-2, 1.0e-2], position: [0.6, 0.1, 0]}
joints:
  - {name: j0, type: revolute, a: ground, b: crank, position: [0, 0, 0]}
  - {name: j1, type: revolute, a: crank, b: coupler, position: [0, 0.2, 0]}
  - {name: j2, type: revolute, a: coupler, b: rocker, position: [0.6, 0.2, 0]}
  - {name: j3, type: revolute, a: ground, b: rocker, position: [0.6, 0, 0]}
loads: [{type: gravity, value: [-9.81, 0, 0]}]
)");
  EXPECT_EQ(c.model.constraints.size(), 17u);
  EXPECT_THAT(c.diagnostics, HasSubstr("repeats constraints of other joints or supports; it is left out"));
  solver::DynamicOptions o;
  o.duration = 1.0;
  o.step = 1e-3;
  o.tolerance = 1e-10;
  double worst = 0.0;
  const auto r = solver::solve_dynamic(c.model, o, [&](const solver::DynamicFrame& f) {
    // Every joint's two frames coincide in position.
    for (const auto& j : c.model.joints) {
      const Vec3 pa = j.node_a >= 0 ? ((*f.X_WN)[j.node_a] * j.X_NA_J).p : j.X_NA_J.p;
      const Vec3 pb = ((*f.X_WN)[j.node_b] * j.X_NB_J).p;
      worst = std::max(worst, (pa - pb).norm());
    }
  });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_LT(worst, 1e-8);
  // It moved: the crank turned.
  EXPECT_GT(std::abs(r.X_WN[0].R(0, 1)), 0.05);
}

TEST(FlexibleJoints, SpringMassOnAPrismaticJointOscillatesAtSqrtKOverM) {
  // 2 kg on a prismatic joint along x with k = 50 N/m, launched at 0.3 m/s: x = v0/w sin(w t), w = 5 rad/s;
  // with c = 4 N s/m (zeta = c / (2 sqrt(k m)) = 0.2): x = v0/wd exp(-zeta w t) sin(wd t).
  for (double c : {0.0, 4.0}) {
    const Compiled m = compile_yaml("rigid_bodies:\n  - {name: mass, mass: 2.0, inertia: [0.01, 0.01, 0.01], velocity: [0.3, 0, 0]}\n"
                                    "joints: [{name: slider, type: prismatic, a: ground, b: mass, axis: [1, 0, 0], "
                                    "stiffness: 50.0, damping: " + std::to_string(c) + "}]\n");
    const double w = 5.0, zeta = c / (2 * std::sqrt(50.0 * 2.0)), wd = w * std::sqrt(1 - zeta * zeta);
    double worst = 0.0, energy0 = -1.0, energy_end = 0.0, dissipated = 0.0;
    solver::DynamicOptions o;
    o.duration = 2.0;
    o.step = 1e-3;
    o.rho_inf = 1.0;
    o.tolerance = 1e-12;
    o.adaptive = false;
    const auto r = solver::solve_dynamic(m.model, o, [&](const solver::DynamicFrame& f) {
      const double x = (*f.X_WN)[0].p.x();
      const double exact = 0.3 / wd * std::exp(-zeta * w * f.time) * std::sin(wd * f.time);
      worst = std::max(worst, std::abs(x - exact));
      const double E = f.kinetic + f.elastic;
      if (energy0 < 0) energy0 = E;
      energy_end = E;
      dissipated = f.dissipated;
    });
    ASSERT_TRUE(r.completed) << r.message;
    EXPECT_LT(worst, 5e-5 * 0.06) << "c = " << c;  // 5e-5 of the amplitude v0/w ((w h)^2 = 2.5e-5)
    // Energy balance: kinetic + spring + dissipated (trapezoidal rule on D q_dot^2) to 2e-5.
    EXPECT_NEAR(energy_end + dissipated, energy0, 2e-5 * energy0) << "c = " << c;
  }
}

TEST(FlexibleJoints, TorsionSpringAtTheRootApproachesTheClampAsItStiffens) {
  // Cantilever on a revolute joint (axis y) to the ground with a rotational spring K, small tip load P:
  // w = P L^3 / (3 EI) (1 - 1/(4 N^2)) + P L^2 / K; as K grows the clamp's deflection is approached.
  const std::string beam = R"(beams:
  - name: arm
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 20
    section: {EA: 1.0e9, GA2: 1.0e9, GA3: 1.0e9, GJ: 10.0, EI2: 10.0, EI3: 10.0}
loads: [{type: force, point: arm.end, value: [0, 0, -0.01]}]
)";
  const double bending = 0.01 / 30.0 * (1 - 1.0 / (4 * 20 * 20));
  for (double K : {1.0, 100.0, 1e4}) {
    const Compiled c = compile_yaml(beam + "joints: [{name: root, type: revolute, a: ground, b: arm.start, axis: [0, 1, 0], "
                                      "stiffness: " + std::to_string(K) + "}]\n");
    const auto r = statics(c.model);
    const double w = -pose(c.model, r.X_WN, "arm.end").p.z();
    EXPECT_NEAR(w / (bending + 0.01 / K), 1.0, 2e-4) << K;
  }
}

TEST(FlexibleJoints, TorsionSpringKeepsCountingTurnsPastHalfARevolution) {
  // A disc (J = 0.01) on a torsion spring K = 1 launched at 50 rad/s: q = 5 sin(10 t), swinging through
  // +-5 rad. The spring must see the continuous angle, not atan2's (-pi, pi] (which would snap its
  // torque at pi): the motion stays the harmonic one and the energy is kept (rho_inf = 1).
  const Compiled c = compile_yaml("rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.01, 0.01, 0.01], "
                                  "angular_velocity: [0, 0, 50]}\n"
                                  "joints: [{name: spring, type: revolute, a: ground, b: disc, stiffness: 1.0}]\n");
  solver::DynamicOptions o;
  o.duration = 1.0;
  o.step = 1e-3;
  o.rho_inf = 1.0;
  o.tolerance = 1e-12;
  o.adaptive = false;
  double worst = 0.0, q_max = 0.0, e0 = -1.0, drift = 0.0;
  const auto r = solver::solve_dynamic(c.model, o, [&](const solver::DynamicFrame& f) {
    const auto s = solver::compute_joint_states(c.model, *f.X_WN, *f.constraint_forces, f.v, f.vdot, {f.time},
                                                f.joint_q);
    worst = std::max(worst, std::abs(s[0].q - 5.0 * std::sin(10.0 * f.time)));
    q_max = std::max(q_max, std::abs(s[0].q));
    const double E = f.kinetic + f.elastic;
    if (e0 < 0) e0 = E;
    drift = std::max(drift, std::abs(E - e0));
  });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_GT(q_max, 4.99);
  // Phase error of the trapezoidal rule: (w h)^2 / 12 w t = 8e-5 rad per rad of amplitude at t = 1 s.
  EXPECT_LT(worst, 5.0 * 1e-4);
  EXPECT_LT(drift, 1e-9 * e0);
}

TEST(JointsDynamics, EveryJointReportsItsRelativePoseAndRates) {
  // A disc on a cylindrical joint along z, launched at 0.3 m/s and 2 rad/s along and about the axis (no
  // other load): its relative pose is (0, 0, 0.3 t) and rotation vector (0, 0, 2 t), at constant rates.
  const Compiled c = compile_yaml("rigid_bodies:\n  - {name: disc, mass: 1.0, inertia: [0.02, 0.02, 0.01], "
                                  "velocity: [0, 0, 0.3], angular_velocity: [0, 0, 2]}\n"
                                  "joints: [{name: shaft, type: cylindrical, a: ground, b: disc}]\n");
  solver::DynamicOptions o;
  o.duration = 0.5;
  o.step = 1e-2;
  o.tolerance = 1e-12;
  int frames = 0;
  const auto r = solver::solve_dynamic(c.model, o, [&](const solver::DynamicFrame& f) {
    const auto s = solver::compute_joint_states(c.model, *f.X_WN, *f.constraint_forces, f.v, f.vdot, {f.time});
    EXPECT_LT((s[0].translation - Vec3(0, 0, 0.3 * f.time)).norm(), 1e-10) << f.time;
    EXPECT_LT((s[0].rotation - Vec3(0, 0, 2.0 * f.time)).norm(), 1e-10) << f.time;
    EXPECT_LT((s[0].translation_rate - Vec3(0, 0, 0.3)).norm(), 1e-10) << f.time;
    EXPECT_LT((s[0].angular_velocity - Vec3(0, 0, 2.0)).norm(), 1e-10) << f.time;
    EXPECT_TRUE(std::isnan(s[0].q));  // two coordinates: reported through the relative pose
    ++frames;
  });
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_EQ(frames, 51);
}
