// tests/solver/state_space_test.cpp — the linear model about a state at rest: eig(A) against the modal analysis,
// K_r, D_r, B_u, C and A against finite differences of the nonlinear residual and outputs on a jointed, pre-stressed
// model, the step response against the nonlinear dynamics at small amplitude, and the argument checks.
#include "solver/state_space.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "solver/assembly.hpp"
#include "solver/dynamic_solver.hpp"
#include "solver/lie/se3.hpp"
#include "solver/modal_analysis.hpp"
#include "solver/static_solver.hpp"
#include "tests/test_utils/compile_yaml.hpp"

using namespace rf;
using solver::LinearInput;
using solver::LinearOutput;
using solver::StateSpaceModel;
using ::testing::HasSubstr;

namespace {

using rf::test::compile;

solver::State ss_equilibrium(const solver::Model& m) {
  solver::State s;
  const solver::StaticResult r = solver::solve_static(m, {}, [&](const solver::StaticStep& step) { s = *step.state; });
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_EQ(s.load_factor, 1.0);
  return s;
}

std::string ss_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no std::invalid_argument";
}

int ss_point(const solver::Model& m, const std::string& name) {
  for (size_t p = 0; p < m.points.size(); ++p)
    if (m.points[p].name == name) return static_cast<int>(p);
  ADD_FAILURE() << "no point " << name;
  return 0;
}

LinearInput load_input(const solver::Model& m, int source) {
  LinearInput in;
  in.kind = LinearInput::Kind::Load;
  in.name = "load " + std::to_string(source);
  for (size_t l = 0; l < m.loads.size(); ++l)
    if (m.loads[l].source == source) in.loads.push_back(static_cast<int>(l));
  return in;
}

LinearOutput output(LinearOutput::Kind kind, int index, const std::string& name) {
  LinearOutput o;
  o.kind = kind;
  o.index = index;
  o.name = name;
  return o;
}

// A 1 m cantilever of 3 elements carrying a 2 kg bob on a sprung, damped hinge about y at its tip, under gravity, a
// dead tip force and an active bending moment along the rod (pre-stressed and deflected at the equilibrium).
std::string jointed_model(double damping) {
  return "beams:\n  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: 3,\n     section: {EA: 5000.0, GA2: "
         "4000.0, "
         "GA3: 3000.0, GJ: 20.0, EI2: 60.0, EI3: 40.0, mass_per_length: 1.0, rotary_inertia: [0.02, 0.01, 0.01]}}\n"
         "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [1.2, 0.1, -0.3]}\n"
         "supports: [{point: rod.start, type: clamp}]\n"
         "joints: [{name: hinge, type: revolute, a: rod.end, b: bob, position: [1, 0, 0], axis: [0, 1, 0], "
         "stiffness: 3.0, damping: " +
         std::to_string(damping) +
         "}]\n"
         "loads:\n  - {type: gravity, value: [0, 0, -9.81]}\n  - {type: force, point: rod.end, value: [1, 2, 3]}\n"
         "  - {type: active_stress, beam: rod, stress: [0, 0, 0, 1.0, 3.0, -2.0]}\n";
}

std::vector<LinearInput> jointed_inputs(const solver::Model& m) {
  LinearInput hinge;
  hinge.kind = LinearInput::Kind::JointForce;
  hinge.index = 0;
  hinge.name = "joint hinge";
  LinearInput act;
  act.kind = LinearInput::Kind::Actuation;
  act.index = 0;
  act.name = "actuation rod";
  return {hinge, load_input(m, 1), load_input(m, 0), act};
}

std::vector<LinearOutput> jointed_outputs(const solver::Model& m) {
  return {output(LinearOutput::Kind::PointPosition, ss_point(m, "bob"), "bob position"),
          output(LinearOutput::Kind::PointRotation, ss_point(m, "bob"), "bob rotation"),
          output(LinearOutput::Kind::PointPosition, ss_point(m, "rod.2"), "rod.2 position"),
          output(LinearOutput::Kind::JointCoordinate, 0, "hinge q"),
          output(LinearOutput::Kind::JointRate, 0, "hinge q_dot"),
          output(LinearOutput::Kind::ElementStrain, 1, "rod element 1 strain")};
}

// The eigenvalues' imaginary parts above zero, sorted.
std::vector<double> positive_frequencies(const Eigen::MatrixXd& A, double* largest_real) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<double> w;
  *largest_real = 0.0;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    *largest_real = std::max(*largest_real, std::abs(es.eigenvalues()[i].real()));
    if (es.eigenvalues()[i].imag() > 0.0) w.push_back(es.eigenvalues()[i].imag());
  }
  std::sort(w.begin(), w.end());
  return w;
}

void expect_eigenvalues_are_the_modes(const solver::Model& m, const solver::State& s) {
  LinearInput in = load_input(m, 0);
  const std::vector<LinearOutput> outs = {output(LinearOutput::Kind::PointPosition, 0, "p")};
  const StateSpaceModel lm = solver::linearise(m, s, {in}, outs);
  ASSERT_TRUE(lm.first_order);
  solver::ModalOptions o;
  o.n_modes = lm.n_dof;
  o.method = solver::ModalOptions::Method::Dense;
  const solver::ModalResult modes = solver::modal_analysis(m, s, o);
  ASSERT_EQ(lm.n_dof, modes.n_dof);
  double largest_real;
  const std::vector<double> w = positive_frequencies(lm.A, &largest_real);
  ASSERT_EQ(static_cast<int>(w.size()), lm.n_dof);
  // The dense nonsymmetric eigensolver on A (whose norm is the largest omega^2, an axial mode's) leaves the lowest
  // frequencies to rounding of that norm: measured within 4.0e-9 of the symmetric solver's; and every modal shape
  // phi, as x = [N^T phi; i omega N^T phi], is an eigenvector of A to rounding of A's norm.
  const double norm_A = lm.A.cwiseAbs().rowwise().sum().maxCoeff();
  const Eigen::MatrixXd N = lm.N;
  const Eigen::MatrixXcd A = lm.A.cast<std::complex<double>>();
  for (int k = 0; k < lm.n_dof; ++k) {
    const double w_modal = std::sqrt(modes.modes[k].eigenvalue);
    EXPECT_NEAR(w[k] / w_modal, 1.0, 1e-8) << "mode " << k;
    Eigen::VectorXd phi(lm.n_free);
    for (int i = 0; i < lm.n_free; ++i) phi[i] = modes.modes[k].shape[lm.free_dof[i] / 6][lm.free_dof[i] % 6];
    Eigen::VectorXcd x(2 * lm.n_dof);
    const std::complex<double> iw(0.0, w_modal);
    x << (N.transpose() * phi).cast<std::complex<double>>(), iw * (N.transpose() * phi).cast<std::complex<double>>();
    EXPECT_LT((A * x - iw * x).cwiseAbs().maxCoeff() / (norm_A * x.cwiseAbs().maxCoeff()), 1e-13) << "mode " << k;
  }
  EXPECT_LT(largest_real, 1e-7 * w.back());
}

}  // namespace

TEST(StateSpace, EigenvaluesOfAAreTheModalFrequenciesOnACantileverAndAJointedModel) {
  // Undamped: eig(A) = +-i omega_k with omega_k^2 the modal analysis's eigenvalues (K_r phi = omega^2 M_r phi). The
  // cantilever (6 elements, 36 dofs) about its tip-loaded equilibrium; the rod with the bob on its hinge (19 dofs:
  // the hinge's 5 rows eliminated) about the gravity-loaded, actuated equilibrium.
  const solver::Model cantilever = compile(
      "beams:\n  - {name: rod, start: [0, 0, 0], end: [1, 0, 0], elements: 6,\n     section: {EA: 1.0e4, GA2: 1.0e4, "
      "GA3: 1.0e4, GJ: 1.0, EI2: 2.0, EI3: 1.0, mass_per_length: 1.0, rotary_inertia: [2.0e-3, 1.0e-3, 1.0e-3]}}\n"
      "supports: [{point: rod.start, type: clamp}]\nloads: [{type: force, point: rod.end, value: [0, 0, -0.5]}]\n");
  expect_eigenvalues_are_the_modes(cantilever, ss_equilibrium(cantilever));
  const solver::Model jointed = compile(jointed_model(0.0));
  const solver::State s = ss_equilibrium(jointed);
  expect_eigenvalues_are_the_modes(jointed, s);
  EXPECT_EQ(
      solver::linearise(jointed, s, {load_input(jointed, 0)}, {output(LinearOutput::Kind::JointRate, 0, "q")}).n_dof,
      19);
}

TEST(StateSpace, MatricesAreFiniteDifferencesOfTheNonlinearModelWithJointsDampingAndPreStress) {
  // About the equilibrium of the damped, jointed, pre-stressed model: K_r, D_r, B_u, C_z, C_v and the lower half of A
  // against central differences of the nonlinear residual r = g + B^T lambda - f (+ the dampers' forces at twists
  // N z') along H exp(N z), of the inputs' forces and of the nonlinear outputs.
  const solver::Model m = compile(jointed_model(0.4));
  const solver::State s = ss_equilibrium(m);
  const std::vector<LinearInput> ins = jointed_inputs(m);
  const std::vector<LinearOutput> outs = jointed_outputs(m);
  const StateSpaceModel lm = solver::linearise(m, s, ins, outs);
  ASSERT_TRUE(lm.first_order);
  const int n = lm.n_dof, nf = lm.n_free;
  const Eigen::MatrixXd N = lm.N;
  solver::Workspace ws = solver::make_workspace(m);
  auto poses = [&](const Eigen::VectorXd& dh) {
    std::vector<SE3> X = s.X_WN;
    for (int i = 0; i < nf; ++i) {
      Vec6 d = Vec6::Zero();
      d[lm.free_dof[i] % 6] = dh[i];
      X[lm.free_dof[i] / 6] = X[lm.free_dof[i] / 6] * lie::exp_se3(d);
    }
    return X;
  };
  auto residual = [&](const std::vector<SE3>& X, const std::vector<Vec6>& v, double load_factor) {
    const solver::DriveTime when{NAN, load_factor};
    solver::compute_internal_forces(m, X, false, ws, when);
    solver::compute_constraints(m, X, s.lambda, false, ws, when);
    solver::compute_joint_springs(m, X, s.joint_q, &v, false, 0.0, ws, when);
    solver::compute_external_forces(m, X, load_factor, false, ws);
    Eigen::VectorXd r(nf);
    for (int i = 0; i < nf; ++i) r[i] = ws.g[lm.free_dof[i]] - ws.f[lm.free_dof[i]];
    return r;
  };
  const std::vector<Vec6> rest(m.n_nodes, Vec6::Zero());
  auto twists = [&](const Eigen::VectorXd& v_free) {
    std::vector<Vec6> v = rest;
    for (int i = 0; i < nf; ++i) v[lm.free_dof[i] / 6][lm.free_dof[i] % 6] = v_free[i];
    return v;
  };
  const double h = 1e-6;
  Eigen::MatrixXd K_fd(n, n), D_fd(n, n), Cz_fd(lm.Cz.rows(), n);
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd dz = h * N.col(j);
    K_fd.col(j) = N.transpose() * (residual(poses(dz), rest, 1.0) - residual(poses(-dz), rest, 1.0)) / (2 * h);
    D_fd.col(j) = N.transpose() * (residual(s.X_WN, twists(dz), 1.0) - residual(s.X_WN, twists(-dz), 1.0)) / (2 * h);
    Eigen::Index row = 0;
    for (const LinearOutput& o : outs) {
      const int rows = solver::output_rows(o);
      if (o.kind != LinearOutput::Kind::JointRate)
        Cz_fd.block(row, j, rows, 1) =
            (solver::output_increment(m, s, o, poses(dz)) - solver::output_increment(m, s, o, poses(-dz))) / (2 * h);
      else
        Cz_fd.block(row, j, rows, 1).setZero();
      row += rows;
    }
  }
  const Eigen::MatrixXd K = lm.K, D = lm.D, Cz = lm.Cz, Cv = lm.Cv;
  EXPECT_LT((K - K_fd).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_GT(D.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT((D - D_fd).cwiseAbs().maxCoeff() / D.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((Cz - Cz_fd).cwiseAbs().maxCoeff() / Cz.cwiseAbs().maxCoeff(), 1e-7);
  // The rate output: q_dot at the twists N z' (linear in them), and nothing else depends on the rates.
  Eigen::Index rate_row = 0;
  for (size_t k = 0; k < 4; ++k) rate_row += solver::output_rows(outs[k]);
  for (int j = 0; j < n; ++j) {
    const std::vector<Vec6> v = twists(N.col(j));
    EXPECT_NEAR(Cv(rate_row, j), solver::output_increment(m, s, outs[4], s.X_WN, &v)[0], 1e-12);
  }
  EXPECT_EQ(Cv.cwiseAbs().sum(), Cv.row(rate_row).cwiseAbs().sum());
  // Inputs: the hinge torque's generalized force is the gradient of the work tau q (differences of q); the loads'
  // are the derivatives of f with respect to their multiplier (a model with the load scaled); the actuation's is
  // minus the derivative of g with respect to the level (the only internal force depending on the load factor).
  const Eigen::MatrixXd Bu = lm.Bu;
  {
    const LinearOutput q = output(LinearOutput::Kind::JointCoordinate, 0, "q");
    Eigen::VectorXd col(n);
    for (int j = 0; j < n; ++j) {
      const Eigen::VectorXd dz = h * N.col(j);
      col[j] = (solver::output_increment(m, s, q, poses(dz))[0] - solver::output_increment(m, s, q, poses(-dz))[0]) /
               (2 * h);
    }
    EXPECT_LT((Bu.col(0) - col).cwiseAbs().maxCoeff(), 1e-8);
  }
  for (int k : {1, 2}) {
    solver::Model scaled = m;
    for (int l : ins[k].loads) scaled.loads[l].force *= 1.0 + h;
    solver::Workspace wsl = solver::make_workspace(m);
    solver::compute_external_forces(scaled, s.X_WN, 1.0, false, wsl);
    Eigen::VectorXd fp = wsl.f;
    for (int l : ins[k].loads) scaled.loads[l].force = m.loads[l].force * (1.0 - h);
    solver::compute_external_forces(scaled, s.X_WN, 1.0, false, wsl);
    Eigen::VectorXd df(nf);
    for (int i = 0; i < nf; ++i) df[i] = (fp[lm.free_dof[i]] - wsl.f[lm.free_dof[i]]) / (2 * h);
    const Eigen::VectorXd col = N.transpose() * df;
    EXPECT_LT((Bu.col(k) - col).cwiseAbs().maxCoeff() / col.cwiseAbs().maxCoeff(), 1e-8) << ins[k].name;
  }
  {
    solver::Model actuated_only = m;
    actuated_only.loads.clear();
    solver::Workspace wsa = solver::make_workspace(actuated_only);
    solver::compute_internal_forces(actuated_only, s.X_WN, false, wsa, {NAN, 1.0 + h});
    const Eigen::VectorXd gp = wsa.g;
    solver::compute_internal_forces(actuated_only, s.X_WN, false, wsa, {NAN, 1.0 - h});
    Eigen::VectorXd dg(nf);
    for (int i = 0; i < nf; ++i) dg[i] = -(gp[lm.free_dof[i]] - wsa.g[lm.free_dof[i]]) / (2 * h);
    const Eigen::VectorXd col = N.transpose() * dg;
    EXPECT_GT(col.cwiseAbs().maxCoeff(), 0.05);
    EXPECT_LT((Bu.col(3) - col).cwiseAbs().maxCoeff() / col.cwiseAbs().maxCoeff(), 1e-8);
  }
  // A's lower half is -M_r^-1 times the differences of the residual in z and z', B's is M_r^-1 B_u.
  const Eigen::MatrixXd Mr = lm.M;
  const Eigen::MatrixXd lower = Mr * lm.A.bottomRows(n);
  EXPECT_LT((lower.leftCols(n) + K_fd).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((lower.rightCols(n) + D_fd).cwiseAbs().maxCoeff() / D.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((Mr * lm.B.bottomRows(n) - Bu).cwiseAbs().maxCoeff(), 1e-10 * Bu.cwiseAbs().maxCoeff());
  EXPECT_EQ(lm.A.topLeftCorner(n, n).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(lm.A.topRightCorner(n, n), Eigen::MatrixXd::Identity(n, n));
  EXPECT_EQ(lm.B.topRows(n).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(Eigen::MatrixXd(lm.C), (Eigen::MatrixXd(lm.C.rows(), 2 * n) << Cz, Cv).finished());
  EXPECT_EQ(lm.Dff.nonZeros(), 0);
}

namespace {

// The largest difference over [0, duration] between the nonlinear response of output `o` to the load 1 multiplier
// stepped by `a` at t = 0 (solve_dynamic from the equilibrium, steps of 1e-4 s) and the linear model's (RK4 on
// x' = A x + B u, the same steps), and the largest linear response.
void step_response_error(const solver::Model& m, const solver::State& s, const StateSpaceModel& lm,
                         const LinearOutput& o, int out_row, double a, double& error, double& peak) {
  solver::Model stepped = m;
  for (solver::NodalLoad& l : stepped.loads)
    if (l.source == 1) l.force *= 1.0 + a;
  solver::DynamicOptions opt;
  opt.duration = 1.0;
  opt.step = 1e-4;
  opt.adaptive = false;
  opt.tolerance = 1e-12;
  std::vector<double> t_nl, y_nl;
  const solver::DynamicResult r = solver::solve_dynamic(
      stepped, opt,
      [&](const solver::DynamicFrame& f) {
        t_nl.push_back(f.time);
        y_nl.push_back(solver::output_increment(m, s, o, *f.X_WN, f.v)[0]);
      },
      nullptr, &s.X_WN);
  ASSERT_TRUE(r.completed) << r.message;
  const Eigen::Index nx = lm.A.rows();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nx);
  const Eigen::VectorXd Bu = lm.B.col(0) * a;
  const Eigen::MatrixXd C = lm.C;
  auto rate = [&](const Eigen::VectorXd& y) { return Eigen::VectorXd(lm.A * y + Bu); };
  error = 0.0;
  peak = 0.0;
  double t = 0.0;
  for (size_t k = 0; k < t_nl.size(); ++k) {
    while (t < t_nl[k] - 1e-12) {
      const double dt = std::min(1e-4, t_nl[k] - t);
      const Eigen::VectorXd k1 = rate(x), k2 = rate(x + 0.5 * dt * k1), k3 = rate(x + 0.5 * dt * k2),
                            k4 = rate(x + dt * k3);
      x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += dt;
    }
    const double y_lin = C.row(out_row).dot(x);
    error = std::max(error, std::abs(y_nl[k] - y_lin));
    peak = std::max(peak, std::abs(y_lin));
  }
}

}  // namespace

TEST(StateSpace, StepResponseIsTheNonlinearDynamicsToSecondOrderInTheAmplitude) {
  // A pendulum on a sprung, damped hinge (k = 3 N m/rad, c = 0.1 N m s/rad) hanging under gravity with a dead side
  // force of 1 N on the bob: the tip force multiplier stepped by a at t = 0. The nonlinear response (generalized-alpha,
  // 1e-4 s steps) differs from the linear model's by terms of order a^2 (the force's lever arm and gravity's moment
  // are not linear in the angle): halving a quarters the difference, leaving the linear model's error / amplitude
  // shrinking linearly; the integrators' own errors are far below (omega h = 5e-4).
  const solver::Model m = compile(
      "rigid_bodies:\n  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}\n"
      "joints: [{name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], stiffness: 3.0, "
      "damping: 0.1}]\nloads:\n  - {type: gravity, value: [0, 0, -9.81]}\n"
      "  - {type: force, point: bob, value: [1, 0, 0]}\n");
  const solver::State s = ss_equilibrium(m);
  const std::vector<LinearOutput> outs = {output(LinearOutput::Kind::JointCoordinate, 0, "hinge q"),
                                          output(LinearOutput::Kind::PointPosition, 0, "bob position")};
  const StateSpaceModel lm = solver::linearise(m, s, {load_input(m, 1)}, outs);
  ASSERT_EQ(lm.n_dof, 1);
  double e1, p1, e2, p2;
  step_response_error(m, s, lm, outs[0], 0, 0.1, e1, p1);
  step_response_error(m, s, lm, outs[0], 0, 0.05, e2, p2);
  // The linear response peaks at 1 + exp(-pi zeta / sqrt(1 - zeta^2)) times its static value -C A^-1 B a at
  // t = pi / omega_d (a second-order system's step response, Ogata, Modern Control Engineering, 5th ed. 2010, 5-3),
  // zeta = 0.1 / (2 sqrt(K J)) = 0.019 from A's eigenvalues.
  const std::complex<double> lambda = Eigen::EigenSolver<Eigen::MatrixXd>(lm.A, false).eigenvalues()[0];
  const double zeta = -lambda.real() / std::abs(lambda);
  EXPECT_NEAR(zeta, 0.0193, 1e-4);
  const double q_static = -Eigen::MatrixXd(lm.C).row(0).dot(lm.A.partialPivLu().solve(lm.B.col(0))) * 0.1;
  EXPECT_NEAR(p1 / std::abs(q_static), 1.0 + std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta)), 1e-6);
  EXPECT_NEAR(p1 / p2, 2.0, 1e-12);
  EXPECT_LT(e1 / p1, 0.01);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2) << e1 << " " << e2;
  // The bob's horizontal position as well (row 1 of the outputs: x).
  step_response_error(m, s, lm, outs[1], 1, 0.1, e1, p1);
  step_response_error(m, s, lm, outs[1], 1, 0.05, e2, p2);
  EXPECT_LT(e1 / p1, 0.01);
  EXPECT_NEAR(e1 / e2, 4.0, 0.2) << e1 << " " << e2;
}

TEST(StateSpace, RejectsMissingInputsAndOutputsBadIndicesFollowerLoadsAndStatesOffEquilibrium) {
  const solver::Model m = compile(jointed_model(0.0));
  const solver::State s = ss_equilibrium(m);
  const std::vector<LinearInput> ins = jointed_inputs(m);
  const std::vector<LinearOutput> outs = jointed_outputs(m);
  EXPECT_THAT(ss_error_of([&] { solver::linearise(m, s, {}, outs); }), HasSubstr("no inputs"));
  EXPECT_THAT(ss_error_of([&] { solver::linearise(m, s, ins, {}); }), HasSubstr("no outputs"));
  LinearInput bad = ins[0];
  bad.index = 3;
  EXPECT_THAT(ss_error_of([&] { solver::linearise(m, s, {bad}, outs); }), HasSubstr("revolute or prismatic"));
  LinearOutput bad_out = outs[5];
  bad_out.index = 3;
  EXPECT_THAT(ss_error_of([&] { solver::linearise(m, s, ins, {bad_out}); }), HasSubstr("element index 3"));
  // Off equilibrium: the reference state under the loads.
  solver::State off = solver::make_state(m);
  off.load_factor = 1.0;
  EXPECT_THAT(ss_error_of([&] { solver::linearise(m, off, ins, outs); }), HasSubstr("not an equilibrium"));
  solver::Model follower = m;
  follower.loads.back().follower = true;
  EXPECT_THAT(ss_error_of([&] { solver::linearise(follower, s, ins, outs); }), HasSubstr("follower load"));
}
