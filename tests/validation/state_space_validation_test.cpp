// tests/validation/state_space_validation_test.cpp — the linear model of samples/benchmarks/pendulum_linearize.yaml
// (read, compiled and linearised about its static equilibrium as `rodforge solve` does) against the closed form of
// the viscously damped one-dof oscillator J q'' + c q' + K q = tau (Rao, Mechanical Vibrations, 5th ed. 2011,
// section 2.6): eigenvalues -zeta omega_n +- i omega_n sqrt(1 - zeta^2), omega_n^2 = K / J, zeta = c / (2 J omega_n),
// and the transfer function 1 / (J s^2 + c s + K) from the hinge torque to its angle.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "model/compile_model.hpp"
#include "model/spec.hpp"
#include "solver/state_space.hpp"
#include "solver/static_solver.hpp"
#include "tests/test_utils/paths.hpp"

using namespace rf;

TEST(StateSpaceValidation, DampedPendulumOnAFlexibleHingeHasTheClosedFormEigenvaluesAndTransferFunction) {
  DiagnosticSink sink;
  const model::Spec spec =
      model::read_spec(test::source_path("samples/benchmarks/pendulum_linearize.yaml").string(), sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  const solver::Model m = model::compile_model(spec, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  solver::State s;
  const solver::StaticResult r = solver::solve_static(m, {}, [&](const solver::StaticStep& step) { s = *step.state; });
  ASSERT_TRUE(r.converged) << r.message;
  const solver::StateSpaceModel lm =
      solver::linearise(m, s, model::linear_inputs(spec, m), model::linear_outputs(spec, m));
  ASSERT_EQ(lm.n_dof, 1);
  ASSERT_EQ(lm.rank, 5);  // the revolute joint's five rows
  // m = 2 kg, d = 0.5 m, J = 0.02 + m d^2 = 0.52 kg m^2, K = k + m g d = 3 + 9.81 = 12.81 N m/rad, c = 0.2 N m s/rad.
  const double J = 0.52, K = 12.81, c = 0.2;
  const double wn = std::sqrt(K / J), zeta = c / (2.0 * J * wn);
  EXPECT_NEAR(wn, 4.963327047920113, 1e-12);
  EXPECT_NEAR(zeta, 0.03874572246619917, 1e-14);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(lm.A, false);
  for (int k = 0; k < 2; ++k) {
    const std::complex<double> e = es.eigenvalues()[k];
    EXPECT_NEAR(e.real(), -zeta * wn, 1e-12);                                   // -0.192308 1/s
    EXPECT_NEAR(std::abs(e.imag()), wn * std::sqrt(1.0 - zeta * zeta), 1e-12);  // 4.959600 rad/s
  }
  // G(s) = C_q (sI - A)^-1 B_tau = 1 / (J s^2 + c s + K) at s = 0 (1 / K = 0.078064 rad/(N m)) and at s = i omega_n
  // (1 / (i c omega_n): the phase -90 degrees at resonance).
  const Eigen::RowVectorXd Cq = Eigen::MatrixXd(lm.C).row(3);
  const Eigen::VectorXd Bt = lm.B.col(0);
  EXPECT_NEAR(-Cq.dot(lm.A.partialPivLu().solve(Bt)), 0.078064012490242, 1e-13);
  const std::complex<double> iw(0.0, wn);
  const Eigen::MatrixXcd resolvent = (iw * Eigen::MatrixXcd::Identity(2, 2) - lm.A.cast<std::complex<double>>());
  const std::complex<double> G =
      Cq.cast<std::complex<double>>().dot(resolvent.partialPivLu().solve(Bt.cast<std::complex<double>>()));
  // dot() conjugates its left argument: Cq is real.
  const std::complex<double> expected = 1.0 / std::complex<double>(0.0, c * wn);
  EXPECT_NEAR(std::abs(G - expected) / std::abs(expected), 0.0, 1e-12);
}
