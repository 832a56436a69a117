// The multigrid solver against a direct sparse solve of the same discrete system.
#include "dcshape/render/multigrid.h"

#include <gtest/gtest.h>

#include <cstring>

#include "common/shapes.h"
#include "dcshape/render/curve_raster.h"
#include "dcshape/render/direct_solver.h"

namespace dcshape {
namespace {

double max_abs_difference(const GridSystem& s, const std::vector<f4>& a, const std::vector<f4>& b) {
  double m = 0.0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 4; ++c) m = std::max(m, double(std::fabs(a[s.index(x, y)][c] - b[s.index(x, y)][c])));
  return m;
}

struct Case {
  int w, h, curves;
  unsigned seed;
};

class MultigridOracle : public ::testing::TestWithParam<Case> {};

// Rasterizes a random document, solves it to 1e-7 with `mo` on `threads` threads and checks the
// result against the direct solve of the same system within 1e-4.
void expect_matches_direct_solve(const Document& doc, int w, int h, MultigridOptions mo, int threads) {
  GridSystem sys;
  EdgeCoverage cov;
  CurveRasterizer raster;
  raster.rasterize(doc, RasterOptions{w, h}, sys, cov);
  mo.tolerance = f4{1e-7f, 1e-7f, 1e-7f, 1e-7f};
  mo.max_iterations = 500;
  MultigridSolver mg(mo);
  ThreadPool pool(threads);
  mg.set_operator(sys, &pool);
  std::vector<f4> u;
  const SolveStats st = mg.solve(sys, u, &pool);
  EXPECT_TRUE(st.converged) << st.iterations;
  // Regions that touch no curve are singular in the direct solve; a tiny shift picks 0 there
  // as the multigrid's coarsest solve does. Random curves over the whole canvas leave none.
  Result<std::vector<f4>> direct = solve_direct(sys, 0.0);
  ASSERT_TRUE(direct.ok()) << direct.error().message;
  EXPECT_LT(max_abs_difference(sys, u, *direct), 1e-4) << "iterations " << st.iterations;
}

TEST_P(MultigridOracle, MatchesDirectSolve) {
  const Case c = GetParam();
  expect_matches_direct_solve(testing::random_document(c.w, c.h, c.curves, c.seed), c.w, c.h, {}, 2);
}

INSTANTIATE_TEST_SUITE_P(SmallCanvases, MultigridOracle,
                         ::testing::Values(Case{17, 13, 6, 1}, Case{40, 30, 12, 2}, Case{64, 64, 25, 3},
                                           Case{33, 65, 10, 4}, Case{100, 7, 8, 5}, Case{128, 96, 60, 6}));

// Every level in parallel (no size threshold, so that even coarse levels split their rows
// between threads), odd and even sizes, one to three threads, and other (symmetric) smoothing
// counts, against the direct solve.
struct BandCase {
  int w, h, threads, pre, post;
};

class MultigridBands : public ::testing::TestWithParam<BandCase> {};

TEST_P(MultigridBands, MatchesDirectSolve) {
  const BandCase c = GetParam();
  MultigridOptions mo;
  mo.parallel_min_pixels = 0;
  mo.pre_smooth = c.pre;
  mo.post_smooth = c.post;
  expect_matches_direct_solve(testing::random_document(c.w, c.h, 30, unsigned(c.w * 31 + c.h)), c.w, c.h, mo,
                              c.threads);
}

INSTANTIATE_TEST_SUITE_P(Bands, MultigridBands,
                         ::testing::Values(BandCase{120, 97, 2, 1, 1}, BandCase{97, 120, 3, 1, 1},
                                           BandCase{81, 64, 2, 2, 2}, BandCase{64, 81, 3, 1, 1},
                                           BandCase{75, 29, 2, 1, 1}, BandCase{150, 33, 1, 1, 1},
                                           BandCase{90, 70, 3, 2, 2}));

TEST(Multigrid, SameResultOnOneAndTwoThreads) {
  const Document doc = testing::random_document(200, 180, 40, 9);
  GridSystem sys;
  EdgeCoverage cov;
  CurveRasterizer raster;
  RasterOptions ro{200, 180};
  raster.rasterize(doc, ro, sys, cov);
  MultigridSolver a, b;
  ThreadPool one(1), two(2);
  a.set_operator(sys, &one);
  b.set_operator(sys, &two);
  std::vector<f4> ua, ub;
  a.solve(sys, ua, &one);
  b.solve(sys, ub, &two);
  EXPECT_LT(max_abs_difference(sys, ua, ub), 1e-5);
}

// The incremental hierarchy update (only the pixels the curves touched, the finest level read
// in place from the system) builds the same levels as a full set_operator: the V-cycles agree
// bit for bit, over several frames.
TEST(Multigrid, UpdateOperatorEqualsSetOperator) {
  Document doc = testing::random_document(150, 110, 20, 13);
  GridSystem sys;
  EdgeCoverage cov;
  CurveRasterizer raster;
  const RasterOptions ro{150, 110};
  raster.rasterize(doc, ro, sys, cov);
  MultigridSolver incremental;
  incremental.set_operator(sys);
  for (int frame = 0; frame < 4; ++frame) {
    for (std::size_t i = 0; i < doc.paths.size(); i += 3)
      for (Vec2& q : doc.paths[i].points) q += Vec2{0.8, -1.3};
    raster.rasterize(doc, ro, sys, cov);
    ASSERT_FALSE(raster.was_reset());
    ASSERT_TRUE(incremental.update_operator(sys, raster.changed_pixels()));
    MultigridSolver full;
    full.set_operator(sys);
    std::vector<f4> za, zb;
    incremental.apply_preconditioner(sys.rhs, za, nullptr);
    full.apply_preconditioner(sys.rhs, zb, nullptr);
    ASSERT_EQ(za.size(), zb.size());
    EXPECT_EQ(0, std::memcmp(za.data(), zb.data(), za.size() * sizeof(f4))) << "frame " << frame;
  }
}

TEST(Multigrid, WarmStartFromTheSolutionStopsAtOnce) {
  const Document doc = testing::random_document(96, 96, 20, 11);
  GridSystem sys;
  EdgeCoverage cov;
  CurveRasterizer raster;
  raster.rasterize(doc, RasterOptions{96, 96}, sys, cov);
  MultigridSolver mg;
  mg.set_operator(sys);
  std::vector<f4> u;
  const SolveStats cold = mg.solve(sys, u);
  const SolveStats warm = mg.solve(sys, u);
  EXPECT_GT(cold.iterations, 1);
  EXPECT_EQ(warm.iterations, 1);
}

}  // namespace
}  // namespace dcshape
