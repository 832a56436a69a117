// The multigrid solver against a direct sparse solve of the same discrete system.
#include "dcshape/render/multigrid.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>
#include <tuple>
#include <utility>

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

// The discrete system of `doc` rasterized at w × h.
GridSystem system_of(const Document& doc, int w, int h) {
  GridSystem sys;
  EdgeCoverage cov;
  CurveRasterizer raster;
  raster.rasterize(doc, RasterOptions{w, h}, sys, cov);
  return sys;
}

struct Case {
  int w, h, curves;
  unsigned seed;
};

class MultigridOracle : public ::testing::TestWithParam<Case> {};

// Rasterizes a random document, solves it to 1e-7 with `mo` on `threads` threads and checks the
// result against the direct solve of the same system within 1e-4.
void expect_matches_direct_solve(const Document& doc, int w, int h, MultigridOptions mo, int threads) {
  const GridSystem sys = system_of(doc, w, h);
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

// Bit for bit the same solution on one, two or three threads, and when the pool splits the rows
// unevenly (it follows the threads' measured speeds): the dot products are summed per row.
TEST(Multigrid, SameResultOnAnyNumberOfThreadsAndAnySplit) {
  const Document doc = testing::random_document(200, 180, 40, 9);
  const GridSystem sys = system_of(doc, 200, 180);
  ThreadPool skewed(2);
  for (int job = 0; job < 20; ++job)  // thread 1 slow: it gets the smaller chunks from now on
    skewed.parallel_for(1000, [&](std::int64_t a, std::int64_t b) {
      if (skewed.chunk_index(1000, a) == 1) std::this_thread::sleep_for(std::chrono::microseconds(10 * (b - a)));
    });
  ASSERT_LT(skewed.chunk(1).second - skewed.chunk(1).first, 400);
  std::vector<f4> first;
  SolveStats first_stats;
  ThreadPool one(1), two(2), three(3);
  for (ThreadPool* pool : {&one, &two, &three, &skewed}) {
    MultigridSolver mg;
    mg.set_operator(sys, pool);
    std::vector<f4> u;
    const SolveStats st = mg.solve(sys, u, pool);
    ASSERT_TRUE(st.converged);
    if (first.empty()) {
      first = u;
      first_stats = st;
      continue;
    }
    EXPECT_EQ(st.iterations, first_stats.iterations) << pool->size() << " threads";
    EXPECT_EQ(0, std::memcmp(first.data(), u.data(), u.size() * sizeof(f4))) << pool->size() << " threads";
  }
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
  const GridSystem sys = system_of(doc, 96, 96);
  MultigridSolver mg;
  mg.set_operator(sys);
  std::vector<f4> u;
  const SolveStats cold = mg.solve(sys, u);
  const SolveStats warm = mg.solve(sys, u);
  EXPECT_GT(cold.iterations, 1);
  EXPECT_EQ(warm.iterations, 1);
}

// The preconditioner's strength, not just its result: the V-cycle (red-only restricted
// residual after smoothing, pipelined sweeps) keeps the iteration count of the plain
// textbook cycle it replaced (13, 15, 16 to 1e-6 here; one more is allowed for another
// compiler's rounding); a wrong term would still converge, only more slowly.
TEST(Multigrid, ConvergesInAFewIterations) {
  for (auto [w, h, curves, seed, most] : {std::tuple{128, 96, 60, 6u, 14}, std::tuple{256, 256, 80, 3u, 16},
                                          std::tuple{300, 200, 40, 9u, 17}}) {
    const Document doc = testing::random_document(w, h, curves, seed);
    const GridSystem sys = system_of(doc, w, h);
    MultigridOptions mo;
    mo.tolerance = f4{1e-6f, 1e-6f, 1e-6f, 1e-6f};
    MultigridSolver mg(mo);
    ThreadPool pool(2);
    mg.set_operator(sys, &pool);
    std::vector<f4> u;
    const SolveStats st = mg.solve(sys, u, &pool);
    EXPECT_TRUE(st.converged);
    EXPECT_LE(st.iterations, most) << w << "×" << h;
  }
}

// The smoother runs each red-black pair as one pipelined pass (row j's red half, then row
// j − 1's black half; rows at a thread's chunk boundary finish after the others). It must do
// exactly what two plain half-sweeps do: against a textbook red-black Gauss–Seidel, on 1 to 3
// threads (bit for bit among them), on heights down to one row per thread.
TEST(Multigrid, PipelinedSmoothingEqualsPlainRedBlackSweeps) {
  for (auto [w, h] : {std::pair{60, 45}, std::pair{31, 1}, std::pair{23, 2}, std::pair{40, 3}, std::pair{17, 5}}) {
    const Document doc = testing::random_document(w, h, 8, unsigned(w * 7 + h));
    const GridSystem sys = system_of(doc, w, h);
    std::vector<f4> start(sys.padded_size(), f4{0, 0, 0, 0});
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        start[sys.index(x, y)] = f4{float(std::sin(0.3 * x + y)), float(std::cos(0.2 * x * y)), 0.5f, float(x % 3)};
    // The textbook sweeps: every red pixel ((x + y) even), then every black one.
    std::vector<f4> expect = start;
    const std::size_t st = std::size_t(sys.stride);
    for (int sweep = 0; sweep < 3; ++sweep)
      for (int colour : {0, 1})
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            if (((x + y) & 1) != colour) continue;
            const std::size_t k = sys.index(x, y);
            const float d = sys.dir[k] + sys.wx[k] + sys.wx[k - 1] + sys.wy[k] + sys.wy[k - st];
            if (d <= 0.0f) continue;
            const f4 s = sys.rhs[k] + sys.wx[k - 1] * expect[k - 1] + sys.wx[k] * expect[k + 1] +
                         sys.wy[k - st] * expect[k - st] + sys.wy[k] * expect[k + st];
            expect[k] = s * (1.0f / d);
          }
    std::vector<f4> first;
    for (int threads : {1, 2, 3}) {
      MultigridOptions mo;
      mo.parallel_min_pixels = 0;  // split even a one-row grid between the threads
      MultigridSolver mg(mo);
      ThreadPool pool(threads);
      mg.set_operator(sys, &pool);
      std::vector<f4> u = start;
      mg.smooth(sys, u, 3, &pool);
      EXPECT_LT(max_abs_difference(sys, u, expect), 1e-6) << w << "×" << h << ", threads " << threads;
      if (first.empty()) first = u;
      EXPECT_EQ(0, std::memcmp(first.data(), u.data(), u.size() * sizeof(f4))) << w << "×" << h << ", threads " << threads;
    }
  }
}

}  // namespace
}  // namespace dcshape
