#include "dcshape/render/direct_solver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <chrono>

namespace dcshape {

Result<std::vector<f4>> solve_direct(const GridSystem& s, double reg, DirectSolveStats* stats) {
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a) {
    return std::chrono::duration<double, std::milli>(clock::now() - a).count();
  };
  const auto t0 = clock::now();
  const int W = s.width, H = s.height, n = W * H;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(std::size_t(n) * 3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t p = s.index(x, y);
      const int a = y * W + x;
      const double diag = double(s.dir[p]) + s.wx[p] + s.wx[p - 1] + s.wy[p] + s.wy[p - s.stride] + reg;
      trip.emplace_back(a, a, diag);
      // Lower triangle only: CHOLMOD reads the lower part of a symmetric matrix.
      if (x + 1 < W && s.wx[p] != 0.0f) trip.emplace_back(a + 1, a, -double(s.wx[p]));
      if (y + 1 < H && s.wy[p] != 0.0f) trip.emplace_back(a + W, a, -double(s.wy[p]));
    }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::MatrixXd b(n, 4);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 4; ++c) b(y * W + x, c) = s.rhs[s.index(x, y)][c];
  if (stats) {
    stats->assemble_ms = ms(t0);
    stats->nonzeros = A.nonZeros();
  }
  const auto t1 = clock::now();
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
  llt.compute(A);
  if (llt.info() != Eigen::Success)
    return Error{"direct solve: the matrix is not positive definite (a region of the image touches no curve)"};
  if (stats) stats->factor_ms = ms(t1);
  const auto t2 = clock::now();
  Eigen::MatrixXd u = llt.solve(b);
  if (stats) stats->solve_ms = ms(t2);
  std::vector<f4> out(s.padded_size(), f4{0, 0, 0, 0});
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 4; ++c) out[s.index(x, y)][c] = float(u(y * W + x, c));
  return out;
}

}  // namespace dcshape
