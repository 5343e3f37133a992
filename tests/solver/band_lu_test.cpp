// tests/solver/band_lu_test.cpp — the hand-written band LU against LAPACK's dgbtrf and dgbtrs, whose steps it
// follows: the same pivots, the same factors and solutions (to rounding), the same zero-pivot report.
#include "solver/band_lu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs, const double* ab,
             const int* ldab, const int* ipiv, double* b, const int* ldb, int* info, std::size_t trans_len);
}

namespace {

// A random band matrix in band storage (top kl rows zero) whose small diagonal forces row swaps.
std::vector<double> random_band(int n, int kl, int ku, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int ldab = 2 * kl + ku + 1;
  std::vector<double> ab(static_cast<std::size_t>(ldab) * n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i)
      ab[static_cast<std::size_t>(ldab) * j + kl + ku + i - j] = i == j ? 1e-3 * u(rng) : u(rng);
  return ab;
}

struct Shape {
  int n, kl, ku;
};

TEST(BandLu, FactorsAndSolutionsMatchLapack) {
  for (const Shape& sh : {Shape{1, 0, 0}, Shape{5, 1, 1}, Shape{40, 3, 2}, Shape{50, 4, 1}, Shape{120, 11, 11},
                          Shape{30, 0, 5}, Shape{30, 6, 0}}) {
    SCOPED_TRACE(::testing::Message() << "n " << sh.n << " kl " << sh.kl << " ku " << sh.ku);
    const int ldab = 2 * sh.kl + sh.ku + 1, one = 1;
    std::vector<double> ours = random_band(sh.n, sh.kl, sh.ku, 7u * sh.n + sh.kl), lapack = ours;
    std::vector<int> ipiv_ours(sh.n), ipiv_lapack(sh.n);
    int info = -1;
    EXPECT_EQ(rf::solver::band_lu_factor(ours.data(), ldab, sh.n, sh.kl, sh.ku, ipiv_ours.data()), 0);
    dgbtrf_(&sh.n, &sh.n, &sh.kl, &sh.ku, lapack.data(), &ldab, ipiv_lapack.data(), &info);
    ASSERT_EQ(info, 0);
    EXPECT_EQ(ipiv_ours, ipiv_lapack);
    double scale = 0.0;
    for (double v : lapack) scale = std::max(scale, std::abs(v));
    for (std::size_t k = 0; k < ours.size(); ++k) EXPECT_NEAR(ours[k], lapack[k], 1e-13 * scale) << "entry " << k;
    std::vector<double> b(sh.n);
    for (int i = 0; i < sh.n; ++i) b[i] = std::sin(1.0 + i);
    std::vector<double> x_ours = b, x_lapack = b;
    rf::solver::band_lu_solve(ours.data(), ldab, sh.n, sh.kl, sh.ku, ipiv_ours.data(), x_ours.data());
    dgbtrs_("N", &sh.n, &sh.kl, &sh.ku, &one, lapack.data(), &ldab, ipiv_lapack.data(), x_lapack.data(), &sh.n, &info,
            1);
    ASSERT_EQ(info, 0);
    double x_scale = 0.0;
    for (double v : x_lapack) x_scale = std::max(x_scale, std::abs(v));
    for (int i = 0; i < sh.n; ++i) EXPECT_NEAR(x_ours[i], x_lapack[i], 1e-12 * x_scale) << "x " << i;
  }
}

TEST(BandLu, ReportsTheFirstZeroPivotLikeLapack) {
  const int n = 20, kl = 2, ku = 2, ldab = 2 * kl + ku + 1;
  std::vector<double> ours = random_band(n, kl, ku, 3);
  for (int r = 0; r < ldab; ++r) ours[static_cast<std::size_t>(ldab) * 7 + r] = 0.0;  // column 7 zero
  std::vector<double> lapack = ours;
  std::vector<int> ipiv_ours(n), ipiv_lapack(n);
  int info = -1;
  const int ours_info = rf::solver::band_lu_factor(ours.data(), ldab, n, kl, ku, ipiv_ours.data());
  dgbtrf_(&n, &n, &kl, &ku, lapack.data(), &ldab, ipiv_lapack.data(), &info);
  EXPECT_GT(info, 0);
  EXPECT_EQ(ours_info, info);
}

}  // namespace
