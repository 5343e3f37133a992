// solver/sparse_lu.cpp — KLU wrapper. KLU (not Eigen's SparseLU) because its refactorisation of a fixed
// pattern is 3-4x faster on the small, banded systems of beam models (measured in bench/).
#include "solver/sparse_lu.hpp"

#include <cmath>
#include <vector>

extern "C" {
#include <klu.h>
}

namespace rf::solver {

struct SparseLU::Impl {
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

SparseLU::SparseLU() : impl_(std::make_unique<Impl>()) { klu_defaults(&impl_->common); }
SparseLU::~SparseLU() = default;
SparseLU::SparseLU(SparseLU&&) noexcept = default;
SparseLU& SparseLU::operator=(SparseLU&&) noexcept = default;

bool SparseLU::analyze(const Eigen::SparseMatrix<double>& K) {
  impl_->release();
  impl_->n = static_cast<int>(K.rows());
  if (impl_->n == 0) return true;
  impl_->symbolic = klu_analyze(impl_->n, const_cast<int*>(K.outerIndexPtr()), const_cast<int*>(K.innerIndexPtr()),
                                &impl_->common);
  return impl_->symbolic != nullptr;
}

bool SparseLU::factorize(const Eigen::SparseMatrix<double>& K) {
  Impl& s = *impl_;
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

int SparseLU::determinant_sign() const {
  // P A Q = L U with row scaling R (positive) and unit-diagonal L: sign = sign(P) sign(Q) prod sign(U_ii).
  const Impl& s = *impl_;
  if (!s.numeric) return 0;
  if (s.n == 0) return 1;
  int sign = permutation_sign(s.numeric->Pnum, s.n) * permutation_sign(s.symbolic->Q, s.n);
  const double* U = static_cast<const double*>(s.numeric->Udiag);
  for (int i = 0; i < s.n; ++i) sign = U[i] < 0.0 ? -sign : sign;
  return sign;
}

void SparseLU::solve_in_place(Eigen::VectorXd& b) {
  Impl& s = *impl_;
  if (s.n == 0 || !s.numeric) return;
  klu_solve(s.symbolic, s.numeric, s.n, 1, b.data(), &s.common);
}

}  // namespace rf::solver
