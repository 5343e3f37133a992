// tests/validation/actuation_validation_test.cpp — active stress in beams (loads: type active_stress) against
// closed-form solutions. A uniform active moment M and tension N make a free-ended clamped bar take the strain
// C^-1 [N, 0, 0, 0, 0, M] everywhere: an arc of curvature kappa = M / EI per unit reference length, stretched
// by N / EA (Euler's elastica under a pure end moment, the roll-up case of Simo & Vu-Quoc 1986). The
// helicoidal element interpolates constant strain exactly, so the tip_pose is exact for any element count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/dynamic_solver.hpp"
#include "solver/static_solver.hpp"
#include "model/analysis_options.hpp"
#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "tests/test_utils/compile_yaml.hpp"

namespace {

using rf::DiagnosticSink;
using ::testing::HasSubstr;

constexpr double kL = 0.5, kEA = 2.0e4, kGA = 1.0e4, kGJ = 0.6, kEI = 0.8;

std::string exact(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string bar_model(double N, double M, const std::string& stations, const std::string& extra = "",
                      int elements = 8) {
  return "beams:\n  - name: bar\n    start: [0, 0, 0]\n    end: [" + std::to_string(kL) +
         ", 0, 0]\n    elements: " + std::to_string(elements) +
         "\n    section: {EA: 2.0e4, GA2: 1.0e4, GA3: 1.0e4, GJ: 0.6, EI2: 0.8, EI3: 0.8, mass_per_length: 0.2, "
         "rotary_inertia: [1e-4, 5e-5, 5e-5]}\n"
         "supports:\n  - {point: bar.start, type: clamp}\n"
         "loads:\n  - {type: active_stress, beam: bar" + stations + ", stress: [" + exact(N) + ", 0, 0, 0, 0, " + exact(M) + "]" + extra + "}\n";
}

using rf::test::compile;

rf::SE3 tip_pose(const rf::solver::Model& m, const std::vector<rf::SE3>& X) {
  for (const auto& p : m.points)
    if (p.name == "bar.end") return X[p.node] * p.X_NP;
  ADD_FAILURE() << "no bar.end";
  return {};
}

// Every element count gives the exact arc: x = (1 + e) sin(k L) / k, y = (1 + e)(1 - cos(k L)) / k, with the
// tip_pose section turned by k L about z. Half a turn and more, so that nothing small-angle could pass.
TEST(ActiveStressValidation, UniformMomentAndTensionGiveTheExactStretchedArc) {
  const double N = 40.0, M = 1.6 * M_PI * kEI / kL;  // 0.8 of a full circle; axial strain 0.2 %
  const double kappa = M / kEI, e = N / kEA;
  for (int elements : {3, 8, 16}) {
    const rf::solver::Model m = compile(bar_model(N, M, "", "", elements));
    rf::solver::StaticOptions opt;
    opt.load_steps = 4;
    const rf::solver::StaticResult r = rf::solver::solve_static(m, opt);
    ASSERT_TRUE(r.converged) << r.message;
    const rf::SE3 X = tip_pose(m, r.X_WN);
    const double theta = kappa * kL;
    EXPECT_NEAR(X.p.x(), (1 + e) * std::sin(theta) / kappa, 1e-10 * kL) << elements << " elements";
    EXPECT_NEAR(X.p.y(), (1 + e) * (1 - std::cos(theta)) / kappa, 1e-10 * kL) << elements << " elements";
    EXPECT_NEAR(X.p.z(), 0.0, 1e-12);
    EXPECT_NEAR(std::atan2(X.R(1, 0), X.R(0, 0)), std::remainder(theta, 2 * M_PI), 1e-10);
    // No support reaction: an internal stress is self-equilibrated.
    EXPECT_LT(r.reactions.head<3>().norm(), 1e-8 * N);
    EXPECT_LT(r.reactions.segment<3>(3).norm(), 1e-8 * M);
  }
}

// Actuating stations [2, 6] of 8 elements: the bar bends only there, straight before and after; the tip_pose turns by
// kappa times the actuated length.
TEST(ActiveStressValidation, ActuatedStretchBendsAndTheRestStaysStraight) {
  const double M = 0.4 * kEI / kL;
  const rf::solver::Model m = compile(bar_model(0.0, M, ", stations: [2, 6]"));
  std::vector<rf::Vec6> strain, stress;
  const rf::solver::StaticResult r = rf::solver::solve_static(m, {}, [&](const rf::solver::StaticStep& s) {
    strain = s.ws->elem_strain;
    stress = s.ws->elem_stress;
  });
  ASSERT_TRUE(r.converged) << r.message;
  const double kappa = M / kEI, h = kL / 8, theta = kappa * 4 * h;
  // The strains are the deformation from the reference shape (what tables and plots show): the actuated
  // elements curve by kappa, the others not at all; the section forces of this free bar vanish.
  ASSERT_EQ(strain.size(), 8u);
  for (int e = 0; e < 8; ++e) {
    EXPECT_NEAR(strain[e][5], e >= 2 && e < 6 ? kappa : 0.0, 1e-12 * kappa) << "element " << e;
    EXPECT_NEAR(strain[e].head<5>().norm(), 0.0, 1e-12 * kappa) << "element " << e;
    EXPECT_LT(stress[e].tail<3>().norm(), 1e-10 * M) << "element " << e;
  }
  const rf::SE3 X = tip_pose(m, r.X_WN);
  // Straight to x = 2h, an arc of 4h, then straight 2h along the turned tangent.
  const double x = 2 * h + std::sin(theta) / kappa + 2 * h * std::cos(theta);
  const double y = (1 - std::cos(theta)) / kappa + 2 * h * std::sin(theta);
  EXPECT_NEAR(X.p.x(), x, 1e-10 * kL);
  EXPECT_NEAR(X.p.y(), y, 1e-10 * kL);
  EXPECT_NEAR(std::atan2(X.R(1, 0), X.R(0, 0)), theta, 1e-10);
}

// In dynamics the level follows the profile; started from rest with a slow smooth ramp and held, the bar
// settles (with damping from rho_inf < 1 only) around the static arc.
TEST(ActiveStressValidation, ProfileDrivesTheActuationInTime) {
  const double M = 0.5 * kEI / kL;
  DiagnosticSink sink;
  const std::string yaml =
      bar_model(0.0, M, "", ", profile: {type: smooth, start: 0, end: 0.5}") +
      "analysis: {type: dynamic, duration: 0.5, step: 0.005, rho_inf: 0.5}\n";
  const rf::model::Spec spec = rf::model::read_spec_from_string(yaml, "actuation.yaml", sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const rf::solver::Model m = rf::model::compile_model(spec, sink);
  bool seen_half = false;
  rf::SE3 X_half;
  const rf::solver::DynamicResult r = rf::solver::solve_dynamic(
      m, rf::model::dynamic_options(spec.analysis.dynamics), [&](const rf::solver::DynamicFrame& f) {
        if (std::abs(f.time - 0.25) < 1e-9) {
          seen_half = true;
          X_half = tip_pose(m, *f.X_WN);
        }
      });
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_TRUE(seen_half);
  // At t = 0.5 the smooth ramp is complete: the tip_pose is near the full arc (slow ramp: quasi-static).
  const double theta = M / kEI * kL;
  const rf::SE3 X = tip_pose(m, r.X_WN);
  EXPECT_NEAR(std::atan2(X.R(1, 0), X.R(0, 0)), theta, 0.02 * theta);
  // Half way the smooth ramp stands at half its value: the tip_pose has turned about half as far.
  EXPECT_NEAR(std::atan2(X_half.R(1, 0), X_half.R(0, 0)), 0.5 * theta, 0.05 * theta);
}

// Energy: the actuation's work (integral of -L sigma . s lambda_dot over the elements) is what the bar holds as
// kinetic and elastic energy; with rho_inf = 1 the integrator dissipates nothing, so the balance closes to its
// second-order error.
TEST(ActiveStressValidation, ActuationWorkBalancesTheEnergy) {
  const double M = 0.5 * kEI / kL;
  DiagnosticSink sink;
  const std::string yaml = bar_model(40.0, M, "", ", profile: {type: smooth, start: 0, end: 0.2}") +
                           "analysis: {type: dynamic, duration: 0.4, step: 0.0005, rho_inf: 1.0}\n";
  const rf::model::Spec spec = rf::model::read_spec_from_string(yaml, "actuation.yaml", sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const rf::solver::Model m = rf::model::compile_model(spec, sink);
  double worst = 0.0, final_work = 0.0;
  const rf::solver::DynamicResult r = rf::solver::solve_dynamic(
      m, rf::model::dynamic_options(spec.analysis.dynamics), [&](const rf::solver::DynamicFrame& f) {
        worst = std::max(worst, std::abs(f.kinetic + f.elastic - f.drive_work));
        final_work = f.drive_work;
      });
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_GT(final_work, 0.0);
  EXPECT_LT(worst, 1e-3 * final_work);
}

TEST(ActiveStressValidation, BadInputIsReportedAtItsPlace) {
  DiagnosticSink sink;
  rf::model::read_spec_from_string(bar_model(1, 1, ", stations: [3, 3]"), "a.yaml", sink);
  EXPECT_THAT(sink.format_all(), HasSubstr("a.yaml:10:"));
  EXPECT_THAT(sink.format_all(), HasSubstr("first < last"));
  DiagnosticSink sink2;
  const auto spec = rf::model::read_spec_from_string(bar_model(1, 1, ", stations: [2, 9]"), "b.yaml", sink2);
  ASSERT_FALSE(sink2.has_errors()) << sink2.format_all();
  rf::model::compile_model(spec, sink2);
  EXPECT_THAT(sink2.format_all(), HasSubstr("beam 'bar' has stations 0 to 8"));
  DiagnosticSink sink3;
  rf::model::read_spec_from_string(
      "beams: [{name: b, start: [0,0,0], end: [1,0,0], elements: 1, section: {EA: 1, GA2: 1, GA3: 1, GJ: 1, EI2: 1, "
      "EI3: 1}}]\nloads: [{type: active_stress, beam: b, value: [1, 0, 0]}]\n",
      "c.yaml", sink3);
  EXPECT_THAT(sink3.format_all(), HasSubstr("'value' is not allowed for an active_stress load"));
}

}  // namespace
