// tests/validation/grm_validation_test.cpp — the paper's generic robotic mechanism (samples/grm/):
// the three variants differ only in their joints, the drives follow the paper's bang-bang profiles, the
// loop stays closed, series elastic actuators carry K (q_d - q) + D (q_d' - q'), the energy balances,
// and the results converge with the step.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "solver/dynamic_solver.hpp"
#include "tests/test_utils/energy_balance.hpp"
#include "tests/test_utils/paths.hpp"

using namespace rf;

namespace {

struct Grm {
  model::Spec spec;
  solver::Model model;
};

Grm load(const std::string& variant) {
  Grm g;
  DiagnosticSink sink;
  g.spec = model::read_spec(test::source_path("samples/grm/grm_" + variant + ".yaml").string(), sink);
  if (!sink.has_errors()) g.model = model::compile_model(g.spec, sink);
  EXPECT_FALSE(sink.has_errors()) << sink.format_all();
  return g;
}

int joint(const solver::Model& m, const std::string& name) {
  for (size_t j = 0; j < m.joints.size(); ++j)
    if (m.joints[j].name == name) return static_cast<int>(j);
  ADD_FAILURE() << name;
  return 0;
}

Vec3 tip(const solver::Model& m, const std::vector<SE3>& X) {
  for (const auto& p : m.points)
    if (p.name == "tip_c.end") return solver::point_pose(m, X, p).p;
  ADD_FAILURE();
  return Vec3::Zero();
}

// Bang-bang 0 -> to in 1 s (the paper's point-to-point law).
double bang_bang(double to, double t) {
  if (t >= 1.0) return to;
  return t < 0.5 ? 2.0 * to * t * t : to * (1.0 - 2.0 * (1.0 - t) * (1.0 - t));
}

struct GrmRun {
  double max_drive_error = 0.0, max_loop_violation = 0.0, energy_drift = 0.0, work = 0.0, max_sea_error = 0.0;
  solver::DynamicResult result;
};

GrmRun run(const Grm& g, double step) {
  GrmRun out;
  auto o = model::dynamic_options(g.spec.analysis.dynamics);
  o.step = step;
  const int j0 = joint(g.model, "j0"), j2 = joint(g.model, "j2"), j3 = joint(g.model, "j3"), j5 = joint(g.model, "j5");
  const std::pair<int, double> drives[] = {{j0, M_PI / 6}, {j2, M_PI / 6}, {j3, 0.75}, {j5, M_PI / 3}};
  double e0 = NAN;
  out.result = solver::solve_dynamic(g.model, o, [&](const solver::DynamicFrame& f) {
    const auto s = solver::compute_joint_states(g.model, *f.X_WN, *f.constraint_forces, f.v, f.vdot, {f.time},
                                                f.joint_q);
    for (const auto& [j, to] : drives) {
      const solver::Joint& jt = g.model.joints[j];
      if (!jt.flexible()) {
        out.max_drive_error = std::max(out.max_drive_error, std::abs(s[j].q - bang_bang(to, f.time)));
      } else {
        const auto qd = g.model.profiles[jt.profile].evaluate(f.time);
        EXPECT_NEAR(qd.value, bang_bang(to, f.time), 1e-14);
        const double expected = jt.stiffness * (qd.value - s[j].q) + jt.damping * (qd.rate - s[j].q_dot);
        out.max_sea_error = std::max(out.max_sea_error, std::abs(s[j].drive_force - expected));
      }
    }
    for (int r = 0; r < f.ws->n_constraints; ++r)
      out.max_loop_violation = std::max(out.max_loop_violation, std::abs(f.ws->phi[r]));
    const double total = test::conserved_energy(f);
    if (std::isnan(e0)) e0 = total;
    out.energy_drift = std::max(out.energy_drift, std::abs(total - e0));
    out.work = std::max(out.work, std::abs(f.external_work) + std::abs(f.drive_work));
  });
  return out;
}

}  // namespace

TEST(Grm, TheThreeVariantsDifferOnlyInTheirJoints) {
  const Grm rigid = load("rigid_joints"), flex = load("flexible_joints"), damped = load("flexible_damped_joints");
  for (const Grm* g : {&flex, &damped}) {
    ASSERT_EQ(g->model.n_nodes, rigid.model.n_nodes);
    ASSERT_EQ(g->model.joints.size(), 8u);
    EXPECT_EQ(g->model.body_mass, rigid.model.body_mass);
    EXPECT_EQ(g->model.loads.size(), rigid.model.loads.size());
    for (size_t j = 0; j < 8; ++j) {
      EXPECT_EQ(g->model.joints[j].type, rigid.model.joints[j].type);
      EXPECT_EQ(g->model.joints[j].drive, rigid.model.joints[j].drive);
      EXPECT_TRUE((g->model.joints[j].X_NB_J.p - rigid.model.joints[j].X_NB_J.p).norm() < 1e-15);
      EXPECT_EQ(g->model.joints[j].stiffness, 10.0);
      EXPECT_EQ(g->model.joints[j].damping, g == &damped ? 5.0 : 0.0);
      EXPECT_FALSE(rigid.model.joints[j].flexible());
    }
  }
  // Six rigid bodies of the paper's data; the prismatic joint along 2 -> 3 (angle 1.1903 rad).
  ASSERT_EQ(rigid.model.body_mass.size(), 6u);
  for (size_t b = 0; b < 6; ++b) {
    EXPECT_EQ(rigid.model.body_mass[b], 0.15);
    EXPECT_TRUE(rigid.model.body_inertia[b].isApprox(1e-4 * Mat3::Identity()));
  }
  const solver::Joint& j3 = rigid.model.joints[joint(rigid.model, "j3")];
  const Vec3 axis = rigid.model.node_X0[j3.node_b].R * j3.X_NB_J.R.col(2);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), 1.1903, 5e-5);
}

TEST(Grm, RigidJointsFollowTheirDrivesWithTheLoopClosed) {
  const Grm g = load("rigid_joints");
  const GrmRun r = run(g, 1e-3);
  ASSERT_TRUE(r.result.completed) << r.result.message;
  EXPECT_LT(r.max_drive_error, 1e-10);
  EXPECT_LT(r.max_loop_violation, 1e-10);
  EXPECT_LT(r.energy_drift, 2e-4 * r.work) << r.work;
}

TEST(Grm, FlexibleJointsAreSeriesElasticActuatorsAndKeepTheEnergyBalance) {
  for (const char* v : {"flexible_joints", "flexible_damped_joints"}) {
    const Grm g = load(v);
    const GrmRun r = run(g, 1e-3);
    ASSERT_TRUE(r.result.completed) << v << ": " << r.result.message;
    EXPECT_LT(r.max_sea_error, 1e-9) << v;
    EXPECT_LT(r.max_loop_violation, 1e-10) << v;
    EXPECT_LT(r.energy_drift, 2e-5 * r.work) << v << " " << r.work;
  }
}

TEST(Grm, TipConvergesAtSecondOrderInTheStep) {
  // Tip at t = 1 s for h, h/2, h/4: the differences shrink by about 4 (generalized-alpha is second order).
  for (const char* v : {"rigid_joints", "flexible_damped_joints"}) {
    const Grm g = load(v);
    const Vec3 a = tip(g.model, run(g, 4e-3).result.X_WN), b = tip(g.model, run(g, 2e-3).result.X_WN),
               c = tip(g.model, run(g, 1e-3).result.X_WN);
    const double ratio = (a - b).norm() / (b - c).norm();
    EXPECT_GT(ratio, 2.5) << v;
    EXPECT_LT((b - c).norm(), 1e-3) << v;  // within 1 mm at 2 ms
  }
}
