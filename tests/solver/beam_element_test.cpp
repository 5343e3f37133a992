// tests/solver/beam_element_test.cpp — the helicoidal beam element: internal force is the gradient of the
// energy, and the analytic tangent matches central finite differences of the internal force.
#include <gtest/gtest.h>

#include <random>

#include "solver/assembly.hpp"
#include "solver/beam_element.hpp"
#include "solver/lie/se3.hpp"

using namespace rf;
using namespace rf::solver;

namespace {

Vec6 random_vec6(std::mt19937& rng, double scale_u, double scale_w) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec6 v;
  v << scale_u * n(rng), scale_u * n(rng), scale_u * n(rng), scale_w * n(rng), scale_w * n(rng), scale_w * n(rng);
  return v;
}

Mat6 random_spd(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat6 A;
  for (int i = 0; i < 36; ++i) A.data()[i] = u(rng);
  return A * A.transpose() + Mat6::Identity();
}

}  // namespace

// Configurations: reference, small deformation, large deformation (element turning ~2.5 rad).
struct BeamElementCase {
  double deform;
};

// Outside the anonymous namespace: GoogleTest derives the test classes from it at file scope.
class BeamElementFd : public ::testing::TestWithParam<BeamElementCase> {};

TEST_P(BeamElementFd, ForceIsEnergyGradientAndTangentMatchesFiniteDifferences) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 4; ++trial) {
    const double L = 0.7;
    const SE3 X_A = lie::exp_se3(random_vec6(rng, 1.0, 1.0));
    Vec6 d0;  // a curved, twisted reference element
    d0 << L, 0.05, -0.02, 0.3 * L, -0.2 * L, 0.4 * L;
    const Vec6 strain0 = d0 / L;
    Vec6 d = d0 + GetParam().deform * random_vec6(rng, 0.3, 1.0);
    const SE3 X_B = X_A * lie::exp_se3(d);
    const Mat6 C = trial == 0 ? Mat6(Vec6(5.0, 3.0, 3.0, 1.0, 2.0, 2.5).asDiagonal()) : random_spd(rng);

    BeamElementOutput out;
    compute_beam_element(X_A, X_B, L, strain0, C, true, out);
    const double h = 1e-6;
    Mat12 K_fd;
    Vec12 g_fd;
    for (int j = 0; j < 12; ++j) {
      Vec6 dh = Vec6::Zero();
      dh[j % 6] = h;
      auto perturbed = [&](double sign, SE3& A, SE3& B) {
        A = X_A, B = X_B;
        if (j < 6) A = X_A * lie::exp_se3(sign * dh);
        else B = X_B * lie::exp_se3(sign * dh);
      };
      SE3 Ap, Bp, Am, Bm;
      perturbed(+1, Ap, Bp);
      perturbed(-1, Am, Bm);
      BeamElementOutput op, om;
      compute_beam_element(Ap, Bp, L, strain0, C, false, op);
      compute_beam_element(Am, Bm, L, strain0, C, false, om);
      K_fd.col(j) = (op.g - om.g) / (2 * h);
      g_fd[j] = (beam_element_energy(Ap, Bp, L, strain0, C) - beam_element_energy(Am, Bm, L, strain0, C)) / (2 * h);
    }
    const double gscale = std::max(1.0, out.g.cwiseAbs().maxCoeff());
    const double kscale = std::max(1.0, out.K.cwiseAbs().maxCoeff());
    EXPECT_LT((g_fd - out.g).cwiseAbs().maxCoeff() / gscale, 1e-8) << "trial " << trial;
    EXPECT_LT((K_fd - out.K).cwiseAbs().maxCoeff() / kscale, 1e-7) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Deformations, BeamElementFd,
                         ::testing::Values(BeamElementCase{0.0}, BeamElementCase{1e-3}, BeamElementCase{0.3},
                                           BeamElementCase{1.0}));

TEST(BeamElement, ReferenceStateIsStressFreeAndRigidMotionInvariant) {
  std::mt19937 rng(3);
  const SE3 X_A = lie::exp_se3(random_vec6(rng, 1.0, 1.0));
  Vec6 d0;
  d0 << 0.5, 0, 0, 0.1, 0.2, -0.3;
  const SE3 X_B = X_A * lie::exp_se3(d0);
  const Mat6 C = random_spd(rng);
  BeamElementOutput out;
  compute_beam_element(X_A, X_B, 0.5, d0 / 0.5, C, true, out);
  EXPECT_LT(out.g.cwiseAbs().maxCoeff(), 1e-13);
  // Deform, then move rigidly: forces (in body frames) and tangent are unchanged.
  const SE3 X_B2 = X_A * lie::exp_se3(d0 + random_vec6(rng, 0.1, 0.2));
  const SE3 Q = lie::exp_se3(random_vec6(rng, 2.0, 2.0));
  BeamElementOutput o1, o2;
  compute_beam_element(X_A, X_B2, 0.5, d0 / 0.5, C, true, o1);
  compute_beam_element(Q * X_A, Q * X_B2, 0.5, d0 / 0.5, C, true, o2);
  EXPECT_LT((o1.g - o2.g).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT((o1.K - o2.K).cwiseAbs().maxCoeff(), 1e-10);
  // A rigid motion of the element produces no force: the force is self-balanced (sum of wrenches).
}

TEST(Assembly, GlobalTangentMatchesFiniteDifferencesWithOffsetsAndDeadLoads) {
  // Three nodes, two elements (one with end offsets), a dead force and moment at an offset point and a
  // follower force: d(g - f)/dq against central differences of the assembled residual.
  std::mt19937 rng(9);
  Model m;
  m.n_nodes = 3;
  m.node_fixed = {0, 0, 0};
  m.node_name = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) m.node_X0.push_back(lie::exp_se3(random_vec6(rng, 1.0, 0.5)));
  m.n_elements = 2;
  m.elem_node_a = {0, 1};
  m.elem_node_b = {1, 2};
  m.elem_X_NA = {SE3::identity(), lie::exp_se3(random_vec6(rng, 0.1, 0.5))};
  m.elem_X_NB = {SE3::identity(), lie::exp_se3(random_vec6(rng, 0.1, 0.5))};
  m.elem_offsets = {0, 1};
  m.elem_length = {0.8, 1.1};
  Vec6 e0;
  e0 << 1, 0, 0, 0.1, 0, 0.2;
  m.elem_strain0 = {e0, e0};
  m.elem_stiffness = {random_spd(rng), random_spd(rng)};
  m.elem_mass = {Vec6::Zero(), Vec6::Zero()};
  m.elem_beam = {0, 0};
  NodalLoad dead;
  dead.node = 2;
  dead.X_NP = lie::exp_se3(random_vec6(rng, 0.3, 0.5));
  dead.force = Vec3(1.0, -2.0, 0.5);
  dead.moment = Vec3(0.3, 0.1, -0.4);
  NodalLoad follower = dead;
  follower.node = 1;
  follower.follower = true;
  m.loads = {dead, follower};
  Workspace ws = make_workspace(m);
  const double lambda = 0.7;
  std::vector<SE3> X = m.node_X0;
  compute_internal_forces(m, X, true, ws);
  compute_external_forces(m, X, lambda, true, ws);
  const Eigen::MatrixXd K = Eigen::MatrixXd(ws.K);
  const double h = 1e-6;
  Eigen::MatrixXd K_fd(18, 18);
  for (int j = 0; j < 18; ++j) {
    Eigen::VectorXd rp, rm;
    for (double sign : {1.0, -1.0}) {
      std::vector<SE3> Xp = X;
      Vec6 dh = Vec6::Zero();
      dh[j % 6] = sign * h;
      Xp[j / 6] = Xp[j / 6] * lie::exp_se3(dh);
      compute_internal_forces(m, Xp, false, ws);
      compute_external_forces(m, Xp, lambda, false, ws);
      (sign > 0 ? rp : rm) = ws.g - ws.f;
    }
    K_fd.col(j) = (rp - rm) / (2 * h);
  }
  EXPECT_LT((K - K_fd).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff(), 1e-7);
}
