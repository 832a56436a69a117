// PrincipalLdl against dense factorizations (the oracle): principal submatrices of a sparse
// symmetric positive definite matrix, and a quasi-definite KKT matrix.
#include "dcshape/weights/sparse_ldl.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace dcshape {
namespace {

// A (grid Laplacian)² + I on an nx × ny grid: the stencil and conditioning of the binding's Q.
Eigen::SparseMatrix<double> squared_laplacian(int nx, int ny) {
  const int n = nx * ny;
  std::vector<Eigen::Triplet<double>> t;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const int i = y * nx + x;
      t.emplace_back(i, i, 4.0);
      if (x > 0) t.emplace_back(i, i - 1, -1.0);
      if (x + 1 < nx) t.emplace_back(i, i + 1, -1.0);
      if (y > 0) t.emplace_back(i, i - nx, -1.0);
      if (y + 1 < ny) t.emplace_back(i, i + nx, -1.0);
    }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  Eigen::SparseMatrix<double> I(n, n);
  I.setIdentity();
  Eigen::SparseMatrix<double> A = L * L + 1e-3 * I;
  A.makeCompressed();
  return A;
}

TEST(PrincipalLdl, SolvesPrincipalSubmatricesAsADenseCholesky) {
  const Eigen::SparseMatrix<double> A = squared_laplacian(17, 13);
  const Eigen::SparseMatrix<double> U = upper_triangle(A);
  const Eigen::MatrixXd D = Eigen::MatrixXd(A);
  std::mt19937 rng(3);
  PrincipalLdl ldl;  // one object for every subset: its buffers are reused
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<int> rows;
    for (int i = 0; i < A.rows(); ++i)
      if (trial == 0 || rng() % 3 != 0) rows.push_back(i);
    ASSERT_TRUE(ldl.factor(U, rows));
    EXPECT_EQ(ldl.size(), int(rows.size()));
    const int k = int(rows.size());
    Eigen::MatrixXd S(k, k);
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b) S(a, b) = D(rows[std::size_t(a)], rows[std::size_t(b)]);
    Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(k, [&](Eigen::Index) { return double(rng() % 1000) / 100.0 - 5.0; });
    const Eigen::VectorXd expected = S.llt().solve(b);
    ldl.solve(b.data());
    EXPECT_LT((b - expected).cwiseAbs().maxCoeff(), 1e-8 * expected.cwiseAbs().maxCoeff()) << "trial " << trial;
  }
}

TEST(PrincipalLdl, RefusesAnIndefiniteMatrixAndFactorsAQuasiDefiniteOne) {
  // [H Bᵀ; B −C]: H, C positive definite.
  const int h = 6, c = 3;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(h + c, h + c);
  for (int i = 0; i < h; ++i) {
    K(i, i) = 4.0 + i;
    if (i + 1 < h) K(i, i + 1) = K(i + 1, i) = -1.0;
  }
  for (int j = 0; j < c; ++j) {
    K(h + j, h + j) = -1e-3;
    K(h + j, 2 * j) = K(2 * j, h + j) = 1.0;
    K(h + j, 2 * j + 1) = K(2 * j + 1, h + j) = 1.0;
  }
  const Eigen::SparseMatrix<double> S = K.sparseView();
  const Eigen::SparseMatrix<double> U = upper_triangle(S);
  std::vector<int> all(std::size_t(h + c));
  for (int i = 0; i < h + c; ++i) all[std::size_t(i)] = i;
  PrincipalLdl ldl;
  EXPECT_FALSE(ldl.factor(U, all));  // not positive definite
  ASSERT_TRUE(ldl.factor(U, all, true));
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(h + c, -2.0, 3.0);
  const Eigen::VectorXd expected = K.fullPivLu().solve(b);
  ldl.solve(b.data());
  EXPECT_LT((b - expected).cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace dcshape
