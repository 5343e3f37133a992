// solver/sparse_lu.hpp — the sparse direct solver of the Newton iterations. Matrices whose pattern keeps
// close to the diagonal in natural order (a beam chain: 6x6 blocks, a band of 11 on each side) are factorised
// as dense band matrices (solver/band_lu.hpp, LAPACK's dgbtrf steps, partial pivoting afresh each time); any
// other pattern goes to SuiteSparse KLU, with the symbolic analysis done once per pattern and numeric
// refactorisation (same pivot order) reused across iterations, and a full factorisation with fresh pivoting
// whenever the refactored pivots degrade.
#pragma once
#include <Eigen/SparseCore>
#include <memory>

namespace rf::solver {

class SparseLU {
 public:
  /// automatic: band storage when the pattern fills at least a quarter of its band, KLU otherwise.
  enum class Method { automatic, klu, banded };

  explicit SparseLU(Method method = Method::automatic);
  ~SparseLU();
  SparseLU(const SparseLU&) = delete;
  SparseLU& operator=(const SparseLU&) = delete;
  SparseLU(SparseLU&&) noexcept;
  SparseLU& operator=(SparseLU&&) noexcept;

  /// Symbolic analysis of K's pattern (band widths, or KLU's ordering); call again only when the pattern
  /// changes. Sizes every buffer: factorize and solve_in_place allocate nothing.
  bool analyze(const Eigen::SparseMatrix<double>& K);
  /// Numeric factorisation; false when K is singular (or numerically so).
  bool factorize(const Eigen::SparseMatrix<double>& K);
  /// Solves K x = b in place (b becomes x).
  void solve_in_place(Eigen::VectorXd& b);
  /// Sign of det K from the last factorisation: +1, -1 (0 before any). Tracks stability of equilibria.
  int determinant_sign() const;
  /// Whether the last analysis chose band storage (solver/band_lu.hpp) rather than KLU.
  bool banded() const;
  /// Counters for benchmarks: factorisations with fresh pivoting (every banded one) and KLU's
  /// refactorisations that reused the pivot order.
  int full_factorizations() const { return n_full_; }
  int refactorizations() const { return n_refactor_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_full_ = 0, n_refactor_ = 0;
};

}  // namespace rf::solver
