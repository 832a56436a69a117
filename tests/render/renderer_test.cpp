// The renderer against analytic solutions, and its conventions (sides, sizes, warm start).
#include "dcshape/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <random>

#include "common/shapes.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/render/direct_solver.h"
#include "render/exact_pixel_coverage.h"

namespace dcshape {
namespace {

using testing::circle_path;
using testing::line_path;

// The largest difference between two images of the same size, any channel.
double max_difference(const Image& a, const Image& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.data.size(); ++i)
    worst = std::max(worst, double(std::fabs(a.data[i] - b.data[i])));
  return worst;
}

// The largest difference in R, G, B between two solutions of `s` (padded layout) over its
// pixels.
double max_difference(const GridSystem& s, const std::vector<f4>& u, const std::vector<f4>& v) {
  double worst = 0.0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, double(std::fabs(u[s.index(x, y)][c] - v[s.index(x, y)][c])));
  return worst;
}

// Two concentric circles on a 512² canvas: colour A on the ring side of the inner circle (r = 64),
// B on the ring side of the outer one (r = 200). In the ring the harmonic solution is
// u(r) = A + (B − A) · ln(r / 64) / ln(200 / 64).
TEST(Renderer, ConcentricCirclesMatchTheLogarithmicSolution) {
  const Vec2 c{256.0, 256.0};
  const Rgb A{230, 40, 10}, B{20, 90, 250}, inside{0, 255, 0}, outside{255, 255, 0};
  Document doc;
  doc.width = doc.height = 512;
  doc.paths.push_back(circle_path(c, 64.0, 16, /*left (outside)*/ A, /*right*/ inside));
  doc.paths.push_back(circle_path(c, 200.0, 16, /*left*/ outside, /*right (inside)*/ B));
  Renderer r(2);
  RenderOptions o;
  o.blur = false;
  Result<Image> img = r.render(doc, o);
  ASSERT_TRUE(img.ok()) << img.error().message;
  double worst = 0.0;
  int checked = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const double rad = distance(Vec2{x + 0.5, y + 0.5}, c);
      const float* px = img->pixel(x, y);
      Rgb expect;
      if (rad > 64.0 + 3.0 && rad < 200.0 - 3.0) {
        const double s = std::log(rad / 64.0) / std::log(200.0 / 64.0);
        expect = Rgb{A.r + (B.r - A.r) * s, A.g + (B.g - A.g) * s, A.b + (B.b - A.b) * s};
      } else if (rad < 64.0 - 3.0) {
        expect = inside;  // no leakage into the disk
      } else if (rad > 200.0 + 3.0) {
        expect = outside;  // nor out of the ring
      } else {
        continue;
      }
      const double e = std::max({std::fabs(px[0] * 255.0 - expect.r), std::fabs(px[1] * 255.0 - expect.g),
                                 std::fabs(px[2] * 255.0 - expect.b)});
      worst = std::max(worst, e);
      ++checked;
    }
  EXPECT_GT(checked, 200000);
  EXPECT_LT(worst, 2.0) << "max error in 1/255 units";
}

// A straight edge, white on its left and black on its right, at the angles: the solution
// is exactly white and black on the two sides, so each anti-aliased pixel is the share of its
// square on the white side, within the cold solve's tolerance, 0.5/255 (0.14/255 measured; the
// old rule, 0.5 − distance, was off by up to 11/255 at 45°).
TEST(Renderer, StraightEdgePixelsAreTheShareOfTheirSquareOnEachSide) {
  const int W = 40, H = 32;
  Renderer r(2);
  RenderOptions o;
  o.blur = false;
  o.warm_start = false;  // each case a cold render, converged to 0.5/255
  for (double deg : {0.0, 10.0, 22.5, 30.0, 45.0, 60.0, 80.0}) {
    const double a = deg * std::numbers::pi / 180.0;
    const Vec2 t{std::cos(a), std::sin(a)}, left{t.y, -t.x};  // the viewer's left on the y-down screen
    // Not through a pixel centre: a pixel on the curve takes both sides' Dirichlet terms and
    // solves to their mean, which no coverage can make right.
    for (double offset : {0.05, 0.21, 0.37}) {
      const Vec2 q{20.5 + offset * left.x, 16.5 + offset * left.y};
      Document doc;
      doc.width = W;
      doc.height = H;
      doc.paths.push_back(line_path(q - 80.0 * t, q + 80.0 * t, {255, 255, 255}, {0, 0, 0}));
      Result<Image> img = r.render(doc, o);
      ASSERT_TRUE(img.ok()) << img.error().message;
      double worst = 0.0;
      int mixed = 0;
      for (int y = 1; y + 1 < H; ++y)  // the outer ring lacks the links beyond the canvas
        for (int x = 1; x + 1 < W; ++x) {
          const double white = testing::exact_square_area_on_side(Vec2{x + 0.5, y + 0.5}, q, left);
          if (white > 0.0 && white < 1.0) ++mixed;
          for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(img->pixel(x, y)[c] - white));
        }
      EXPECT_LT(worst * 255.0, 0.5) << deg << "°, offset " << offset << ": max error in 1/255";
      EXPECT_GT(mixed, 30) << deg << "°, offset " << offset;
    }
  }
}

// Walking left to right along a horizontal line, the viewer's left is up on the y-down screen.
TEST(Renderer, LeftIsTheViewersLeftOnTheDisplayedPath) {
  Document doc;
  doc.width = 64;
  doc.height = 64;
  doc.paths.push_back(line_path({-10, 32.3}, {74, 32.3}, /*left*/ {255, 0, 0}, /*right*/ {0, 0, 255}));
  Renderer r(1);
  RenderOptions o;
  o.blur = false;
  Result<Image> img = r.render(doc, o);
  ASSERT_TRUE(img.ok());
  EXPECT_NEAR(img->pixel(30, 10)[0], 1.0f, 1e-3);  // above: left, red
  EXPECT_NEAR(img->pixel(30, 10)[2], 0.0f, 1e-3);
  EXPECT_NEAR(img->pixel(30, 50)[2], 1.0f, 1e-3);  // below: right, blue
  EXPECT_NEAR(img->pixel(30, 50)[0], 0.0f, 1e-3);
}

// Two curves 1.5 px apart with opposite colours: nothing leaks between them.
TEST(Renderer, ThinGapBetweenCurvesDoesNotLeak) {
  Document doc;
  doc.width = 80;
  doc.height = 80;
  doc.paths.push_back(line_path({-5, 39.2}, {85, 40.1}, {255, 255, 255}, {0, 0, 0}));
  doc.paths.push_back(line_path({-5, 40.7}, {85, 41.6}, {0, 0, 0}, {255, 0, 0}));
  Renderer r(1);
  RenderOptions o;
  o.blur = false;
  o.antialias = false;
  Result<Image> img = r.render(doc, o);
  ASSERT_TRUE(img.ok());
  EXPECT_NEAR(img->pixel(40, 5)[1], 1.0f, 1e-3);   // white above
  EXPECT_NEAR(img->pixel(40, 75)[0], 1.0f, 1e-3);  // red below
  EXPECT_NEAR(img->pixel(40, 75)[1], 0.0f, 1e-3);
}

TEST(Renderer, OutputSizeFollowsScaleAndAspect) {
  Document doc;
  doc.width = 200;
  doc.height = 100;
  RenderOptions o;
  o.scale = 2.5;
  EXPECT_EQ(*output_size(doc, o), (std::pair<int, int>{500, 250}));
  o.width = 300;
  EXPECT_EQ(*output_size(doc, o), (std::pair<int, int>{300, 150}));
  o.width = 0;
  o.height = 40;
  EXPECT_EQ(*output_size(doc, o), (std::pair<int, int>{80, 40}));
  o.width = 100000;
  o.height = 100000;
  Result<std::pair<int, int>> big = output_size(doc, o);
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().message.find("limit"), std::string::npos);
}

TEST(Renderer, ScaledRenderMatchesTheCanvasRenderDownsampled) {
  const Document doc = testing::random_document(64, 48, 10, 21);
  Renderer r(2);
  RenderOptions o;
  o.blur = false;
  o.antialias = false;
  Result<Image> small = r.render(doc, o);
  o.scale = 4.0;
  Result<Image> big = r.render(doc, o);
  ASSERT_TRUE(small.ok() && big.ok());
  ASSERT_EQ(big->width, 256);
  // Compare away from curves: the median pixel error is small.
  std::vector<double> err;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      double s = 0;
      for (int dy = 0; dy < 4; ++dy)
        for (int dx = 0; dx < 4; ++dx) s += big->pixel(4 * x + dx, 4 * y + dy)[1];
      err.push_back(std::fabs(s / 16.0 - small->pixel(x, y)[1]));
    }
  std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
  EXPECT_LT(err[err.size() / 2], 2.0 / 255.0);
}

TEST(Renderer, WarmRenderEqualsColdRender) {
  Document doc = testing::random_document(128, 128, 30, 5);
  Renderer r(2);
  RenderOptions o;
  o.blur = false;
  ASSERT_TRUE(r.render(doc, o).ok());
  for (Path& p : doc.paths)
    for (Vec2& q : p.points) q += Vec2{1.3, -0.7};
  Result<Image> warm = r.render(doc, o);
  const int warm_iterations = r.stats().solve.iterations;
  r.reset_warm_start();
  Result<Image> cold = r.render(doc, o);
  ASSERT_TRUE(warm.ok() && cold.ok());
  EXPECT_LT(max_difference(*warm, *cold), 3.0 / 255.0);
  EXPECT_LE(warm_iterations, r.stats().solve.iterations);
}

// keep_work_memory = false frees scratch mid-render: the image is bit-identical to a render
// that keeps it (also through the cascade of a large render), and the renderer stays usable:
// its next frames (one keeping, one not) equal a new renderer's.
TEST(Renderer, OneShotRenderFreesScratchAndChangesNothing) {
  Document doc = testing::random_document(160, 120, 25, 9);
  RenderOptions keep;
  keep.cascade_above_pixels = 10'000;  // 160 × 120 cascades once
  RenderOptions once = keep;
  once.keep_work_memory = false;
  Renderer a(2), b(2);
  Result<Image> ka = a.render(doc, keep), ob = b.render(doc, once);
  ASSERT_TRUE(ka.ok() && ob.ok());
  EXPECT_EQ(ka->data, ob->data);
  for (int frame = 0; frame < 3; ++frame) {
    for (Path& p : doc.paths)
      for (Vec2& q : p.points) q += Vec2{0.8, 0.4};
    const RenderOptions& o = frame == 1 ? once : keep;
    Result<Image> next_a = a.render(doc, o), next_b = b.render(doc, o);
    ASSERT_TRUE(next_a.ok() && next_b.ok());
    EXPECT_EQ(next_a->data, next_b->data) << "frame " << frame;
    Renderer fresh(2);
    Result<Image> c = fresh.render(doc, keep);
    ASSERT_TRUE(c.ok());
    EXPECT_LT(max_difference(*next_b, *c), 3.0 / 255.0) << "frame " << frame;
  }
}

// RenderOptions::cancel: set before the render, nothing is done; set during the solve (here by
// the solver's callback after its first iteration), the render stops there with "render
// cancelled". The next render starts cold and gives the image of a fresh renderer.
TEST(Renderer, CancelStopsTheRenderAndTheNextStartsCold) {
  const Document doc = testing::random_document(160, 120, 25, 4);
  Renderer r(2);
  std::atomic<bool> stop{true};
  RenderOptions o;
  o.cancel = &stop;
  Result<Image> before = r.render(doc, o);
  ASSERT_FALSE(before.ok());
  EXPECT_EQ(before.error().message, kRenderCancelled);
  stop = false;
  o.solver.on_iteration = [&](int, f4) { stop = true; };
  Result<Image> during = r.render(doc, o);
  ASSERT_FALSE(during.ok());
  EXPECT_EQ(during.error().message, kRenderCancelled);
  EXPECT_TRUE(r.stats().solve.cancelled);
  EXPECT_EQ(r.stats().solve.iterations, 1);
  EXPECT_TRUE(r.solution().empty());
  stop = false;
  o.solver.on_iteration = nullptr;
  Result<Image> after = r.render(doc, o);
  ASSERT_TRUE(after.ok()) << after.error().message;
  EXPECT_FALSE(r.stats().warm);
  Renderer fresh(2);
  Result<Image> expect = fresh.render(doc);
  ASSERT_TRUE(expect.ok());
  EXPECT_LT(max_difference(*after, *expect), 1e-6);
}

// The cascade's upsampled guess, relaxed next to the curves: the same converged result as the
// unrelaxed cascade and as the direct solve, in no more full-size iterations.
TEST(Renderer, CascadeRelaxationKeepsTheResultAndSavesIterations) {
  const Document doc = testing::random_document(200, 150, 30, 17);
  RenderOptions relaxed;
  relaxed.blur = false;
  relaxed.cascade_above_pixels = 10'000;  // 200 × 150 → 100 × 75 → 50 × 38
  RenderOptions plain = relaxed;
  plain.cascade_relax_sweeps = 0;
  Renderer a(2), b(2);
  ASSERT_TRUE(a.render(doc, relaxed).ok());
  ASSERT_TRUE(b.render(doc, plain).ok());
  EXPECT_LE(a.stats().solve.iterations, b.stats().solve.iterations);
  Result<std::vector<f4>> exact = solve_direct(a.system(), 0.0);
  ASSERT_TRUE(exact.ok());
  EXPECT_LT(max_difference(a.system(), a.solution(), *exact), 1.5 / 255.0);
  EXPECT_LT(max_difference(a.system(), a.solution(), b.solution()), 1.5 / 255.0);
}

// A drag: 24 warm frames, each converged to warm_tolerance (1/255 change per iteration) from
// the frame before. The error against the exact solution of each frame's system stays about
// the tolerance (0.50/255 here; render_bench prints 0.4–1.2/255 for the bundled files): it does
// not add up over the frames. Both relaxations run: few touched pixels (a small step of one
// path) and many (every control point jiggled).
TEST(Renderer, WarmFramesOfADragStayWithinTheirTolerance) {
  Document doc = testing::random_document(120, 96, 20, 21);
  Renderer r(2);
  RenderOptions o;
  o.blur = false;
  ASSERT_TRUE(r.render(doc, o).ok());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  double worst = 0.0;
  for (int frame = 0; frame < 24; ++frame) {
    const bool all = frame % 2 == 1;
    for (std::size_t i = 0; i < doc.paths.size(); ++i)
      for (Vec2& q : doc.paths[i].points)
        if (all || i == 0) q += Vec2{step(rng), step(rng)};
    Image out;
    ASSERT_TRUE(r.render_into(doc, o, out).ok());
    EXPECT_TRUE(r.stats().warm);
    Result<std::vector<f4>> exact = solve_direct(r.system(), 0.0);
    ASSERT_TRUE(exact.ok());
    worst = std::max(worst, max_difference(r.system(), r.solution(), *exact));
  }
  EXPECT_LT(worst, 1.5 / 255.0);
}

// A few curves moved on a large canvas (few touched pixels): the warm start relaxes the old
// solution around them first. The result is the cold render's, in no more iterations than
// without the relaxation.
TEST(Renderer, WarmRelaxationKeepsTheResultAndSavesIterations) {
  Document doc;
  doc.width = doc.height = 256;
  doc.paths.push_back(circle_path({128, 128}, 40.0, 8, {230, 40, 10}, {20, 90, 250}));
  doc.paths.push_back(line_path({20, 30}, {230, 60}, {255, 255, 0}, {0, 160, 60}));
  doc.paths.push_back(line_path({30, 220}, {200, 240}, {0, 0, 0}, {255, 255, 255}));
  RenderOptions o;
  o.blur = false;
  RenderOptions plain = o;
  plain.warm_relax_sweeps = 0;
  Renderer relaxed(2), unrelaxed(2);
  ASSERT_TRUE(relaxed.render(doc, o).ok());
  ASSERT_TRUE(unrelaxed.render(doc, plain).ok());
  for (int frame = 0; frame < 3; ++frame) {
    for (Path& p : doc.paths)
      for (Vec2& q : p.points) q += Vec2{1.5, -1.1};
    Result<Image> a = relaxed.render(doc, o);
    Result<Image> b = unrelaxed.render(doc, plain);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_LE(relaxed.stats().solve.iterations, unrelaxed.stats().solve.iterations);
    Renderer cold(2);
    Result<Image> c = cold.render(doc, o);
    ASSERT_TRUE(c.ok());
    EXPECT_LT(max_difference(*a, *c), 3.0 / 255.0) << "frame " << frame;
  }
}

TEST(Renderer, RefusesNonFiniteOrHugeCoordinatesAndNamesThePoint) {
  Document doc;
  doc.width = doc.height = 32;
  doc.paths.push_back(line_path({1, 1}, {30, 30}, {255, 0, 0}, {0, 0, 255}));
  doc.paths.push_back(line_path({1, 30}, {30, 1}, {255, 0, 0}, {0, 0, 255}));
  Renderer r(1);
  for (double bad : {std::nan(""), HUGE_VAL, 1e300}) {
    Document d = doc;
    d.paths[1].points[2].y = bad;
    Image out;
    Status s = r.render_into(d, {}, out);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("path 2, control point 3"), std::string::npos) << s.error().message;
  }
  EXPECT_TRUE(r.render(doc, {}).ok());
}

// The image is bit for bit the same on one, two or three threads (raster bands, solver and blur
// split their rows by the threads' measured speeds, and sums are formed per row), cold, warm,
// and through the cascade of a large render.
TEST(Renderer, SameImageOnAnyNumberOfThreads) {
  Result<LoadedDocument> loaded = load_document(DCSHAPE_DATA_DIR "/examples/poivron.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  Document doc = loaded->document;
  RenderOptions o;
  o.width = 256;
  o.height = 256;
  o.cascade_above_pixels = 30000;  // the cascade too
  std::vector<Image> first;
  for (int threads : {1, 2, 3}) {
    Renderer r(threads);
    Document d = doc;
    std::vector<Image> frames;
    for (int f = 0; f < 3; ++f) {
      Result<Image> img = r.render(d, o);
      ASSERT_TRUE(img.ok()) << img.error().message;
      frames.push_back(*img);
      for (Path& p : d.paths)
        for (Vec2& q : p.points) q += Vec2{0.9, -0.6};
    }
    if (first.empty()) {
      first = frames;
      continue;
    }
    for (int f = 0; f < 3; ++f)
      EXPECT_EQ(first[std::size_t(f)].data, frames[std::size_t(f)].data) << threads << " threads, frame " << f;
  }
}

TEST(Renderer, EmptyDocumentRendersBlack) {
  Document doc;
  doc.width = 32;
  doc.height = 16;
  Renderer r(1);
  Result<Image> img = r.render(doc, {});
  ASSERT_TRUE(img.ok()) << img.error().message;
  for (float v : img->data) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace dcshape
