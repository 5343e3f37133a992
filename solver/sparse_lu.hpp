// solver/sparse_lu.hpp — the sparse direct solver of the Newton iterations: SuiteSparse KLU, with the
// symbolic analysis done once per pattern and numeric refactorisation (same pivot order) reused across
// iterations; a full factorisation with fresh pivoting is redone whenever the refactored pivots degrade.
#pragma once
#include <Eigen/SparseCore>
#include <memory>

namespace rf::solver {

class SparseLU {
 public:
  SparseLU();
  ~SparseLU();
  SparseLU(const SparseLU&) = delete;
  SparseLU& operator=(const SparseLU&) = delete;
  SparseLU(SparseLU&&) noexcept;
  SparseLU& operator=(SparseLU&&) noexcept;

  /// Symbolic analysis (ordering) of K's pattern; call again only when the pattern changes.
  bool analyze(const Eigen::SparseMatrix<double>& K);
  /// Numeric factorisation; false when K is singular (or numerically so).
  bool factorize(const Eigen::SparseMatrix<double>& K);
  /// Solves K x = b in place (b becomes x).
  void solve_in_place(Eigen::VectorXd& b);
  /// Sign of det K from the last factorisation: +1, -1 (0 before any). Tracks stability of equilibria.
  int determinant_sign() const;
  /// Counters for benchmarks: full factorisations and refactorisations done.
  int full_factorizations() const { return n_full_; }
  int refactorizations() const { return n_refactor_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_full_ = 0, n_refactor_ = 0;
};

}  // namespace rf::solver
