// solver/band_lu.cpp — band LU with partial pivoting, the steps of LAPACK's dgbtf2 and dgbtrs written out.
// Written by hand rather than calling dgbtrf because Debian's reference BLAS makes every column's pivot search,
// scaling and rank-one update a scalar library call: on a 120 x 120 chain of 6x6 blocks (band 11) one
// factorisation and solve take 0.204 M instructions with dgbtrf + dgbtrs, 0.146 M here, where each column update
// is one loop the compiler vectorises (callgrind; KLU's refactorisation and solve: 0.240 M). In step_static on
// samples/benchmarks/cantilever_tip_load.yaml this code executes 1.95 M instructions fewer than dgbtrf (of 19.34 M).
// tests/solver/band_lu_test.cpp checks the factors against dgbtrf's.
#include "solver/band_lu.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace rf::solver {

int band_lu_factor(double* ab, int ldab, int n, int kl, int ku, int* ipiv) {
  const int kv = kl + ku;
  // Along a band row, A(r, k) sits at ab[k (ldab - 1) + kv + r].
  const std::size_t row_step = static_cast<std::size_t>(ldab) - 1;
  int ju = 0, info = 0;  // ju: the last column that U's row j reaches after the pivoting so far
  for (int j = 0; j < n; ++j) {
    const int km = std::min(kl, n - 1 - j);
    double* c = ab + static_cast<std::size_t>(ldab) * j + kv;  // c[i] = A(j + i, j)
    int jp = 0;
    double big = std::abs(c[0]);
    for (int i = 1; i <= km; ++i)
      if (std::abs(c[i]) > big) big = std::abs(c[i]), jp = i;
    ipiv[j] = j + jp + 1;
    if (c[jp] == 0.0) {
      if (info == 0) info = j + 1;
      continue;
    }
    ju = std::max(ju, std::min(j + ku + jp, n - 1));
    if (jp != 0)
      for (int k = j; k <= ju; ++k) std::swap(ab[k * row_step + kv + j], ab[k * row_step + kv + j + jp]);
    if (km == 0) continue;
    const double r = 1.0 / c[0];
    for (int i = 1; i <= km; ++i) c[i] *= r;
    for (int k = j + 1; k <= ju; ++k) {
      double* ck = ab + k * row_step + kv + j;  // ck[i] = A(j + i, k)
      const double u = ck[0];
      if (u == 0.0) continue;
      for (int i = 1; i <= km; ++i) ck[i] -= c[i] * u;
    }
  }
  return info;
}

void band_lu_solve(const double* ab, int ldab, int n, int kl, int ku, const int* ipiv, double* b) {
  const int kv = kl + ku;
  // L: the row swaps and unit lower columns, in order.
  for (int j = 0; j + 1 < n; ++j) {
    const int lm = std::min(kl, n - 1 - j);
    if (const int l = ipiv[j] - 1; l != j) std::swap(b[l], b[j]);
    const double* c = ab + static_cast<std::size_t>(ldab) * j + kv;
    const double t = b[j];
    for (int i = 1; i <= lm; ++i) b[j + i] -= c[i] * t;
  }
  // U (kv super-diagonals), column by column from the last.
  for (int j = n - 1; j >= 0; --j) {
    if (b[j] == 0.0) continue;
    const double* c = ab + static_cast<std::size_t>(ldab) * j + kv - j;  // c[i] = U(i, j)
    b[j] /= c[j];
    const double t = b[j];
    for (int i = std::max(0, j - kv); i < j; ++i) b[i] -= t * c[i];
  }
}

}  // namespace rf::solver
