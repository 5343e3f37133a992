// tests/solver/sparse_lu_test.cpp — the Newton iterations' linear solver: the band path (LAPACK) and the KLU path
// against Eigen's dense LU on non-symmetric matrices that need pivoting (solutions and the sign of the
// determinant), the choice between the two paths, refactorisation with new values and singular matrices.
#include "solver/sparse_lu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <random>
#include <vector>

namespace {

using rf::solver::SparseLU;
using SpMat = Eigen::SparseMatrix<double>;

// A random non-symmetric matrix with lower band kl and upper band ku; its diagonal is small against the rest, so
// partial pivoting has to swap rows. extra: entries (row, col) added outside the band.
SpMat band_matrix(int n, int kl, int ku, unsigned seed, const std::vector<std::pair<int, int>>& extra = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i)
      t.emplace_back(i, j, i == j ? 1e-3 * u(rng) : u(rng));
  for (auto [i, j] : extra) t.emplace_back(i, j, u(rng));
  SpMat K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  K.makeCompressed();
  return K;
}

// A chain of nodes with 6 dofs each, coupled to their neighbours by dense 6x6 blocks (a beam's pattern).
SpMat block_chain(int nodes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int a = 0; a < nodes; ++a)
    for (int b = std::max(0, a - 1); b <= std::min(nodes - 1, a + 1); ++b)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) t.emplace_back(6 * a + i, 6 * b + j, u(rng) + (a == b && i == j ? 8.0 : 0.0));
  SpMat K(6 * nodes, 6 * nodes);
  K.setFromTriplets(t.begin(), t.end());
  K.makeCompressed();
  return K;
}

int dense_determinant_sign(const SpMat& K) {
  const double d = Eigen::PartialPivLU<Eigen::MatrixXd>(Eigen::MatrixXd(K)).determinant();
  return d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
}

// Factorises K with lu (analysed already), solves for a random right-hand side and compares with the dense LU.
void expect_solves_like_dense(SparseLU& lu, const SpMat& K, unsigned seed) {
  ASSERT_TRUE(lu.factorize(K));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd b(K.rows());
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = u(rng);
  const Eigen::VectorXd expected = Eigen::PartialPivLU<Eigen::MatrixXd>(Eigen::MatrixXd(K)).solve(b);
  Eigen::VectorXd x = b;
  lu.solve_in_place(x);
  // Backward stable (residual at rounding level of K x) and as close to the dense solution as the conditioning
  // allows (condition numbers up to 1e6 here: forward errors up to 1e-13).
  EXPECT_LT((K * x - b).norm(), 1e-14 * K.norm() * x.norm() * std::sqrt(double(K.rows())));
  EXPECT_LT((x - expected).norm(), 1e-10 * expected.norm());
  EXPECT_EQ(lu.determinant_sign(), dense_determinant_sign(K));
}

TEST(SparseLU, BandMatrixNeedingPivotingSolvesLikeTheDenseLU) {
  int signs[2] = {0, 0};
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const SpMat K = band_matrix(40, 3, 2, seed);
    SparseLU lu;
    ASSERT_TRUE(lu.analyze(K));
    EXPECT_TRUE(lu.banded());
    expect_solves_like_dense(lu, K, seed + 100);
    ++signs[lu.determinant_sign() > 0 ? 0 : 1];
  }
  // Both signs of the determinant occur among the seeds, so each was compared at least once.
  EXPECT_GT(signs[0], 0);
  EXPECT_GT(signs[1], 0);
}

TEST(SparseLU, DeterminantSignFollowsARowFlip) {
  SpMat K = band_matrix(30, 2, 4, 7);
  SparseLU lu;
  ASSERT_TRUE(lu.analyze(K));
  EXPECT_EQ(lu.determinant_sign(), 0);  // before any factorisation
  ASSERT_TRUE(lu.factorize(K));
  const int sign = lu.determinant_sign();
  EXPECT_EQ(sign, dense_determinant_sign(K));
  for (int j = 0; j < K.outerSize(); ++j)
    for (SpMat::InnerIterator it(K, j); it; ++it)
      if (it.row() == 11) it.valueRef() = -it.value();
  ASSERT_TRUE(lu.factorize(K));
  EXPECT_EQ(lu.determinant_sign(), -sign);
}

TEST(SparseLU, BeamChainPatternTakesTheBandPath) {
  const SpMat K = block_chain(21, 3);
  SparseLU lu;
  ASSERT_TRUE(lu.analyze(K));
  EXPECT_TRUE(lu.banded());
  expect_solves_like_dense(lu, K, 5);
}

TEST(SparseLU, WideBandFallsBackToKlu) {
  // A closed ring: the chain plus the corner entries, whose band is the whole matrix and 4 % full.
  const SpMat K = band_matrix(60, 2, 2, 9, {{0, 59}, {59, 0}});
  SparseLU lu;
  ASSERT_TRUE(lu.analyze(K));
  EXPECT_FALSE(lu.banded());
  expect_solves_like_dense(lu, K, 11);
}

TEST(SparseLU, BothPathsAgreeOnTheSameMatrix) {
  const SpMat K = band_matrix(50, 4, 1, 21);
  for (SparseLU::Method method : {SparseLU::Method::banded, SparseLU::Method::klu}) {
    SparseLU lu(method);
    ASSERT_TRUE(lu.analyze(K));
    EXPECT_EQ(lu.banded(), method == SparseLU::Method::banded);
    expect_solves_like_dense(lu, K, 23);
  }
}

TEST(SparseLU, NewValuesOnTheSamePatternAreFactorisedAgain) {
  const SpMat K1 = block_chain(10, 31);
  SpMat K2 = K1;
  for (int p = 0; p < K2.nonZeros(); ++p) K2.valuePtr()[p] *= 1.0 + 0.01 * ((p % 7) - 3);
  // Band path: each factorisation pivots afresh, and nothing of the first survives into the second.
  SparseLU band;
  ASSERT_TRUE(band.analyze(K1));
  ASSERT_TRUE(band.banded());
  expect_solves_like_dense(band, K1, 1);
  expect_solves_like_dense(band, K2, 2);
  EXPECT_EQ(band.full_factorizations(), 2);
  EXPECT_EQ(band.refactorizations(), 0);
  // KLU path: the second reuses the first's pivot order.
  SparseLU klu(SparseLU::Method::klu);
  ASSERT_TRUE(klu.analyze(K1));
  expect_solves_like_dense(klu, K1, 1);
  expect_solves_like_dense(klu, K2, 2);
  EXPECT_EQ(klu.full_factorizations(), 1);
  EXPECT_EQ(klu.refactorizations(), 1);
}

TEST(SparseLU, SingularBandMatrixIsRefused) {
  SpMat K = band_matrix(20, 2, 2, 41);
  for (SpMat::InnerIterator it(K, 7); it; ++it) it.valueRef() = 0.0;  // a zero column
  for (SparseLU::Method method : {SparseLU::Method::automatic, SparseLU::Method::klu}) {
    SparseLU lu(method);
    ASSERT_TRUE(lu.analyze(K));
    EXPECT_FALSE(lu.factorize(K));
    EXPECT_EQ(lu.determinant_sign(), 0);
  }
}

TEST(SparseLU, EmptyMatrix) {
  const SpMat K(0, 0);
  SparseLU lu;
  ASSERT_TRUE(lu.analyze(K));
  EXPECT_TRUE(lu.factorize(K));
  Eigen::VectorXd b(0);
  lu.solve_in_place(b);
  EXPECT_EQ(b.size(), 0);
}

}  // namespace
