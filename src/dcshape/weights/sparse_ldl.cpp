#include "dcshape/weights/sparse_ldl.h"

#include <algorithm>
#include <cmath>

namespace dcshape {

Eigen::SparseMatrix<double> upper_triangle(const Eigen::SparseMatrix<double>& A) {
  Eigen::SparseMatrix<double> U = A.triangularView<Eigen::Upper>();
  U.makeCompressed();
  return U;
}

bool PrincipalLdl::factor(const Eigen::SparseMatrix<double>& upper, const std::vector<int>& rows, bool quasi_definite) {
  const int n = int(rows.size());
  n_ = n;
  if (where_.size() < std::size_t(upper.rows())) where_.assign(std::size_t(upper.rows()), -1);
  const int* op = upper.outerIndexPtr();
  const int* ip = upper.innerIndexPtr();
  const double* vp = upper.valuePtr();

  // A(rows, rows)'s upper triangle: column q keeps the entries of column rows[q] whose row is
  // selected (they come sorted, and are ≤ q since `rows` is increasing).
  for (int q = 0; q < n; ++q) where_[std::size_t(rows[std::size_t(q)])] = q;
  Ap_.assign(std::size_t(n) + 1, 0);
  Ai_.clear();
  Ax_.clear();
  for (int q = 0; q < n; ++q) {
    const int c = rows[std::size_t(q)];
    for (int p = op[c]; p < op[c + 1]; ++p) {
      const int r = where_[std::size_t(ip[p])];
      if (r >= 0) {
        Ai_.push_back(r);
        Ax_.push_back(vp[p]);
      }
    }
    Ap_[std::size_t(q) + 1] = int(Ai_.size());
  }
  for (int q = 0; q < n; ++q) where_[std::size_t(rows[std::size_t(q)])] = -1;

  // Symbolic: the elimination tree and the number of entries in each column of L.
  parent_.assign(std::size_t(n), -1);
  count_.assign(std::size_t(n), 0);
  flag_.assign(std::size_t(n), -1);
  for (int k = 0; k < n; ++k) {
    flag_[std::size_t(k)] = k;
    for (int p = Ap_[std::size_t(k)]; p < Ap_[std::size_t(k) + 1]; ++p) {
      for (int i = Ai_[std::size_t(p)]; i < k && flag_[std::size_t(i)] != k; i = parent_[std::size_t(i)]) {
        if (parent_[std::size_t(i)] == -1) parent_[std::size_t(i)] = k;
        ++count_[std::size_t(i)];
        flag_[std::size_t(i)] = k;
      }
    }
  }
  Lp_.assign(std::size_t(n) + 1, 0);
  for (int k = 0; k < n; ++k) Lp_[std::size_t(k) + 1] = Lp_[std::size_t(k)] + count_[std::size_t(k)];
  Li_.resize(std::size_t(Lp_[std::size_t(n)]));
  Lx_.resize(std::size_t(Lp_[std::size_t(n)]));
  D_.assign(std::size_t(n), 0.0);
  y_.assign(std::size_t(n), 0.0);
  pattern_.resize(std::size_t(n));
  std::fill(flag_.begin(), flag_.end(), -1);
  std::fill(count_.begin(), count_.end(), 0);

  // Numeric: row k of L by a sparse triangular solve L(0:k, 0:k) D y = A(0:k, k), over the
  // nodes reachable from column k's pattern in the elimination tree (in topological order).
  for (int k = 0; k < n; ++k) {
    int top = n;
    flag_[std::size_t(k)] = k;
    for (int p = Ap_[std::size_t(k)]; p < Ap_[std::size_t(k) + 1]; ++p) {
      int i = Ai_[std::size_t(p)];
      y_[std::size_t(i)] += Ax_[std::size_t(p)];
      int len = 0;
      for (; flag_[std::size_t(i)] != k; i = parent_[std::size_t(i)]) {
        pattern_[std::size_t(len++)] = i;
        flag_[std::size_t(i)] = k;
      }
      while (len > 0) pattern_[std::size_t(--top)] = pattern_[std::size_t(--len)];
    }
    double d = y_[std::size_t(k)];
    y_[std::size_t(k)] = 0.0;
    for (; top < n; ++top) {
      const int i = pattern_[std::size_t(top)];
      const double yi = y_[std::size_t(i)];
      y_[std::size_t(i)] = 0.0;
      const int end = Lp_[std::size_t(i)] + count_[std::size_t(i)];
      for (int p = Lp_[std::size_t(i)]; p < end; ++p) y_[std::size_t(Li_[std::size_t(p)])] -= Lx_[std::size_t(p)] * yi;
      const double l = yi / D_[std::size_t(i)];
      d -= l * yi;
      Li_[std::size_t(end)] = k;
      Lx_[std::size_t(end)] = l;
      ++count_[std::size_t(i)];
    }
    if (quasi_definite ? !(d != 0.0 && std::isfinite(d)) : !(d > 0.0)) {
      n_ = 0;
      return false;
    }
    D_[std::size_t(k)] = d;
  }
  return true;
}

void PrincipalLdl::solve(double* b) const {
  const int n = n_;
  for (int j = 0; j < n; ++j) {
    const double bj = b[j];
    for (int p = Lp_[std::size_t(j)]; p < Lp_[std::size_t(j) + 1]; ++p) b[Li_[std::size_t(p)]] -= Lx_[std::size_t(p)] * bj;
  }
  for (int j = 0; j < n; ++j) b[j] /= D_[std::size_t(j)];
  for (int j = n - 1; j >= 0; --j) {
    double s = b[j];
    for (int p = Lp_[std::size_t(j)]; p < Lp_[std::size_t(j) + 1]; ++p) s -= Lx_[std::size_t(p)] * b[Li_[std::size_t(p)]];
    b[j] = s;
  }
}

}  // namespace dcshape
