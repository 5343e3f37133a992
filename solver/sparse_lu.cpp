// solver/sparse_lu.cpp — the Newton iterations' linear solver: a dense band LU (solver/band_lu.hpp) for
// chain-shaped patterns, KLU for the others. KLU (not Eigen's SparseLU) because its refactorisation of a fixed
// pattern is 3-4x faster on small sparse systems; the band LU because on a beam chain KLU spends most of its
// instructions on index work that dense band columns do not need (bench/bench_statics, BM_Factorize).
#include "solver/sparse_lu.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "solver/band_lu.hpp"

extern "C" {
#include <klu.h>
}

namespace rf::solver {

struct SparseLU::Impl {
  Method method = Method::automatic;
  // Band path: LAPACK's band storage, ldab = 2 kl + ku + 1 rows (kl rows above for the pivoting's fill-in).
  bool banded = false, band_factored = false;
  int kl = 0, ku = 0, ldab = 0;
  std::vector<double> ab;
  std::vector<int> ipiv;
  // KLU path.
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  int n = 0;
  double fresh_rcond = 0.0;  // reciprocal pivot ratio right after a full factorisation

  ~Impl() { release(); }
  void release_numeric() {
    if (numeric) klu_free_numeric(&numeric, &common);
    numeric = nullptr;
  }
  void release() {
    release_numeric();
    if (symbolic) klu_free_symbolic(&symbolic, &common);
    symbolic = nullptr;
  }
};

SparseLU::SparseLU(Method method) : impl_(std::make_unique<Impl>()) {
  impl_->method = method;
  klu_defaults(&impl_->common);
}
SparseLU::~SparseLU() = default;
SparseLU::SparseLU(SparseLU&&) noexcept = default;
SparseLU& SparseLU::operator=(SparseLU&&) noexcept = default;

bool SparseLU::analyze(const Eigen::SparseMatrix<double>& K) {
  Impl& s = *impl_;
  s.release();
  s.band_factored = false;
  s.n = static_cast<int>(K.rows());
  s.kl = s.ku = 0;
  const int* Ap = K.outerIndexPtr();
  const int* Ai = K.innerIndexPtr();
  for (int j = 0; j < K.cols(); ++j)
    for (int p = Ap[j]; p < Ap[j + 1]; ++p) s.kl = std::max(s.kl, Ai[p] - j), s.ku = std::max(s.ku, j - Ai[p]);
  // A band at least a quarter full: there the band LU's factorisation and solve take as long as KLU's
  // refactorisation and solve, and less the fuller the band (bench_statics BM_Factorize widens the band of the
  // 20-element chain, which fills 3/4 of it and factorises twice as fast as with KLU).
  const double band_entries = static_cast<double>(s.n) * (s.kl + s.ku + 1);
  s.banded = s.method == Method::banded ||
             (s.method == Method::automatic && 4.0 * static_cast<double>(K.nonZeros()) >= band_entries);
  if (s.banded) {
    s.ldab = 2 * s.kl + s.ku + 1;
    s.ab.assign(static_cast<std::size_t>(s.ldab) * s.n, 0.0);
    s.ipiv.assign(s.n, 0);
    return true;
  }
  s.ab.clear(), s.ab.shrink_to_fit(), s.ipiv.clear(), s.ipiv.shrink_to_fit();
  if (s.n == 0) return true;
  s.symbolic = klu_analyze(s.n, const_cast<int*>(Ap), const_cast<int*>(Ai), &s.common);
  return s.symbolic != nullptr;
}

bool SparseLU::factorize(const Eigen::SparseMatrix<double>& K) {
  Impl& s = *impl_;
  if (s.banded) {
    s.band_factored = false;
    if (s.n == 0) return s.band_factored = true;
    // Column j of K into column j of the band, row i at kl + ku + i - j, the kl fill-in rows on top zero.
    const int* Ap = K.outerIndexPtr();
    const int* Ai = K.innerIndexPtr();
    const double* Ax = K.valuePtr();
    for (int j = 0; j < s.n; ++j) {
      double* col = s.ab.data() + static_cast<std::size_t>(s.ldab) * j;
      std::fill(col, col + s.ldab, 0.0);
      col += s.kl + s.ku - j;
      for (int p = Ap[j]; p < Ap[j + 1]; ++p) col[Ai[p]] = Ax[p];
    }
    ++n_full_;
    if (band_lu_factor(s.ab.data(), s.ldab, s.n, s.kl, s.ku, s.ipiv.data()) != 0) return false;
    // The same test as KLU's after its full factorisations: the ratio of the smallest to the largest pivot.
    double lo = INFINITY, hi = 0.0;
    for (int j = 0; j < s.n; ++j) {
      const double u = std::abs(s.ab[static_cast<std::size_t>(s.ldab) * j + s.kl + s.ku]);
      lo = std::min(lo, u), hi = std::max(hi, u);
    }
    if (!std::isfinite(hi) || !(lo > 1e-15 * hi)) return false;
    return s.band_factored = true;
  }
  if (s.n == 0) return true;
  if (!s.symbolic) return false;
  int* Ap = const_cast<int*>(K.outerIndexPtr());
  int* Ai = const_cast<int*>(K.innerIndexPtr());
  double* Ax = const_cast<double*>(K.valuePtr());
  if (s.numeric) {
    // Same pivot order as the last full factorisation; accept it while the pivots stay healthy.
    if (klu_refactor(Ap, Ai, Ax, s.symbolic, s.numeric, &s.common) && klu_rcond(s.symbolic, s.numeric, &s.common) &&
        std::isfinite(s.common.rcond) && s.common.rcond > 1e-3 * s.fresh_rcond) {
      ++n_refactor_;
      return true;
    }
    s.release_numeric();
  }
  s.numeric = klu_factor(Ap, Ai, Ax, s.symbolic, &s.common);
  if (!s.numeric || s.common.status != KLU_OK) {
    s.release_numeric();
    return false;
  }
  ++n_full_;
  if (!klu_rcond(s.symbolic, s.numeric, &s.common) || !(s.common.rcond > 1e-15)) {
    s.release_numeric();
    return false;
  }
  s.fresh_rcond = s.common.rcond;
  return true;
}

namespace {
// Parity of a permutation: +1 even, -1 odd (n minus the number of cycles).
int permutation_sign(const int* perm, int n) {
  std::vector<char> seen(n, 0);
  int transpositions = 0;
  for (int i = 0; i < n; ++i) {
    if (seen[i]) continue;
    int len = 0;
    for (int j = i; !seen[j]; j = perm[j]) seen[j] = 1, ++len;
    transpositions += len - 1;
  }
  return transpositions % 2 == 0 ? 1 : -1;
}
}  // namespace

bool SparseLU::banded() const { return impl_->banded; }

int SparseLU::determinant_sign() const {
  // P A Q = L U with row scaling R (positive) and unit-diagonal L: sign = sign(P) sign(Q) prod sign(U_ii).
  const Impl& s = *impl_;
  if (s.banded) {
    // P A = L U with unit-diagonal L; ipiv[j] (1-based) is the row swapped with row j.
    if (!s.band_factored) return 0;
    int sign = 1;
    for (int j = 0; j < s.n; ++j) {
      if (s.ipiv[j] != j + 1) sign = -sign;
      if (s.ab[static_cast<std::size_t>(s.ldab) * j + s.kl + s.ku] < 0.0) sign = -sign;
    }
    return sign;
  }
  if (!s.numeric) return 0;
  if (s.n == 0) return 1;
  int sign = permutation_sign(s.numeric->Pnum, s.n) * permutation_sign(s.symbolic->Q, s.n);
  const double* U = static_cast<const double*>(s.numeric->Udiag);
  for (int i = 0; i < s.n; ++i) sign = U[i] < 0.0 ? -sign : sign;
  return sign;
}

void SparseLU::solve_in_place(Eigen::VectorXd& b) {
  Impl& s = *impl_;
  if (s.banded) {
    if (s.n == 0 || !s.band_factored) return;
    band_lu_solve(s.ab.data(), s.ldab, s.n, s.kl, s.ku, s.ipiv.data(), b.data());
    return;
  }
  if (s.n == 0 || !s.numeric) return;
  klu_solve(s.symbolic, s.numeric, s.n, 1, b.data(), &s.common);
}

}  // namespace rf::solver
