// solver/band_lu.hpp — dense band LU with partial pivoting, in LAPACK's band storage: the factorisation of
// chain-shaped tangents behind SparseLU (solver/sparse_lu.hpp).
#pragma once

namespace rf::solver {

/// Factorises the n x n band matrix with kl sub- and ku super-diagonals held in ab (column-major, ldab >=
/// 2 kl + ku + 1; A(i, j) at ab[j ldab + kl + ku + i - j], the top kl rows zero: room for the pivoting's
/// fill-in) into P A = L U, in place, as LAPACK's dgbtrf: the same pivots (ipiv, 1-based) and the same factors.
/// Returns 0, or j + 1 for the first exactly zero pivot U(j, j).
int band_lu_factor(double* ab, int ldab, int n, int kl, int ku, int* ipiv);

/// Solves A x = b in place with band_lu_factor's factors, as LAPACK's dgbtrs ('N', one right-hand side).
void band_lu_solve(const double* ab, int ldab, int n, int kl, int ku, const int* ipiv, double* b);

}  // namespace rf::solver
