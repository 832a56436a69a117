// PrincipalLdl: LDLᵀ factorizations of principal submatrices A(S, S) of one sparse symmetric
// positive definite matrix A — the linear algebra of the bounded-biharmonic-weights solver, whose
// every active-set iteration solves on another subset S of the free vertices.
//
// Index: upper_triangle · PrincipalLdl (factor · solve).
//
// The up-looking algorithm (T. A. Davis, Direct Methods for Sparse Linear Systems, SIAM 2006,
// §4.7, as in his LDL package): row k of L is found from the elimination tree by a sparse
// triangular solve with column k of A. A should already be in a fill-reducing order (an AMD
// ordering of the whole matrix): a principal submatrix in the same order has no more fill than
// the whole matrix restricted to S, so no ordering is computed per factorization. Measured on
// the binding systems (1,700–32,000 rows), it factors 2–4× faster than CHOLMOD through Eigen's
// wrapper (which analyses the pattern every time), see weights/bbw_solver.h.
#pragma once

#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

namespace dcshape {

/// The upper triangle (row ≤ column) of a symmetric #n by #n matrix in full storage, as the
/// compressed columns PrincipalLdl reads.
Eigen::SparseMatrix<double> upper_triangle(const Eigen::SparseMatrix<double>& A);

class PrincipalLdl {
 public:
  /// Factors A(rows, rows) = L D Lᵀ (L unit lower triangular, D diagonal). `upper`: A's upper
  /// triangle (upper_triangle(A)), #n by #n; `rows`: #S strictly increasing indices in [0, n).
  /// Returns false (and keeps nothing usable) when a pivot is not positive: A(rows, rows) is not
  /// positive definite. `quasi_definite`: A is symmetric quasi-definite ([H Bᵀ; B −C], H and C
  /// positive definite), whose LDLᵀ exists in every symmetric order (Vanderbei 1995) with
  /// pivots of either sign; only a zero pivot fails then. Buffers are kept between calls, so
  /// one object per thread factors many subsets without allocating.
  bool factor(const Eigen::SparseMatrix<double>& upper, const std::vector<int>& rows, bool quasi_definite = false);

  /// Solves A(rows, rows) y = b in place: b has #S entries, in the order of `rows`.
  void solve(double* b) const;

  int size() const { return n_; }
  /// Non-zeros of L below the diagonal.
  std::int64_t nonzeros() const { return n_ > 0 ? Lp_[std::size_t(n_)] : 0; }

 private:
  int n_ = 0;
  std::vector<int> where_;                  // #n: position of a row in `rows`, −1 elsewhere
  std::vector<int> Ap_, Ai_;                // A(rows, rows)'s upper triangle, compressed columns
  std::vector<double> Ax_;
  std::vector<int> parent_, count_, flag_, pattern_;
  std::vector<int> Lp_, Li_;                // L's columns (strictly below the diagonal)
  std::vector<double> Lx_, D_, y_;
};

}  // namespace dcshape
