// The rasterizer (crossings merged and assembled in parallel row bands) against the serial
// reference it replaced (serial_curve_raster_reference.h), cold and warm, on 1 to 4 threads; its
// edge coverage against the exact area a straight edge cuts off a pixel (exact_pixel_coverage.h).
#include "dcshape/render/curve_raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "common/shapes.h"
#include "dcshape/formats/document_io.h"
#include "render/exact_pixel_coverage.h"
#include "render/serial_curve_raster_reference.h"

namespace dcshape {
namespace {

// Links and distances are identical; Dirichlet sums only differ by the order of their terms.
void expect_same(const GridSystem& a, const EdgeCoverage& ca, const GridSystem& b,
                 const testing::DenseEdgeCoverage& cb) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.wx, b.wx);
  ASSERT_EQ(a.wy, b.wy);
  ASSERT_EQ(ca.slot.size(), cb.distance.size());
  int mismatched_far_sides = 0, edge_pixels = 0;
  for (std::size_t p = 0; p < a.padded_size(); ++p) {
    const EdgeSample* e = ca.at(p);
    ASSERT_EQ(e != nullptr ? e->distance : std::numeric_limits<float>::infinity(), cb.distance[p]) << p;
    const std::int32_t neighbour = e != nullptr ? e->neighbour : -1;
    ASSERT_NEAR(a.dir[p], b.dir[p], 1e-5f * std::max(1.0f, b.dir[p])) << p;
    for (int c = 0; c < 4; ++c)
      ASSERT_NEAR(a.rhs[p][c], b.rhs[p][c], 1e-5f * std::max(1.0f, std::fabs(b.rhs[p][c]))) << p;
    // Two crossings exactly as far from a pixel (paths meeting at a junction): either far side
    // is right, and which comes first differs (west-east-north-south here, merge order there).
    if (neighbour != cb.neighbour[p]) ++mismatched_far_sides;
    if (std::isfinite(cb.distance[p])) ++edge_pixels;
  }
  EXPECT_LE(mismatched_far_sides, edge_pixels / 500) << "of " << edge_pixels;
}

void move_points(Document& doc, std::mt19937& rng, double step) {
  std::uniform_real_distribution<double> d(-step, step);
  for (Path& p : doc.paths)
    for (Vec2& q : p.points) q += Vec2{d(rng), d(rng)};
}

void compare_over_frames(Document doc, int w, int h, int frames) {
  RasterOptions ro;
  ro.width = w;
  ro.height = h;
  for (int threads : {1, 2, 3, 4}) {
    ThreadPool pool(threads);
    CurveRasterizer fast;
    testing::SerialCurveRasterizer reference;
    GridSystem sf, sr;
    EdgeCoverage cf;
    testing::DenseEdgeCoverage cr;
    Document d = doc;
    std::mt19937 rng(11);
    for (int f = 0; f < frames; ++f) {
      fast.rasterize(d, ro, sf, cf, &pool);
      reference.rasterize(d, ro, sr, cr, &pool);
      ASSERT_EQ(fast.crossing_count(), reference.crossing_count());
      ASSERT_EQ(fast.was_reset(), reference.was_reset());
      expect_same(sf, cf, sr, cr);
      {
        // The same set of changed pixels (the lists may differ in order and repeats).
        std::vector<std::size_t> a = fast.changed_pixels(), b = reference.changed_pixels();
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
        b.erase(std::unique(b.begin(), b.end()), b.end());
        EXPECT_EQ(a, b) << "frame " << f << ", threads " << threads;
      }
      move_points(d, rng, 2.0);
    }
  }
}

TEST(CurveRaster, MatchesTheSerialReferenceOnRandomCurves) {
  for (unsigned seed : {1u, 2u, 3u})
    compare_over_frames(testing::random_document(97, 71, 120, seed), 97, 71,
                        4);                                               // ≥ 64 paths: parallel
  compare_over_frames(testing::random_document(40, 5, 70, 4), 40, 5, 3);  // fewer rows than bands
}

TEST(CurveRaster, MatchesTheSerialReferenceOnRoses) {
  Result<LoadedDocument> loaded = load_document(DCSHAPE_DATA_DIR "/examples/roses.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Document& doc = loaded->document;
  compare_over_frames(doc, doc.width, doc.height, 3);
}

TEST(CurveRaster, SameSystemOnAnyNumberOfThreads) {
  const Document doc = testing::random_document(128, 90, 150, 9);
  RasterOptions ro;
  ro.width = 128;
  ro.height = 90;
  GridSystem s1;
  EdgeCoverage c1;
  CurveRasterizer r1;
  r1.rasterize(doc, ro, s1, c1, nullptr);
  for (int threads : {2, 3, 4}) {
    ThreadPool pool(threads);
    GridSystem s;
    EdgeCoverage c;
    CurveRasterizer r;
    r.rasterize(doc, ro, s, c, &pool);
    EXPECT_EQ(s.dir, s1.dir);
    ASSERT_EQ(c.samples.size(), c1.samples.size());
    for (std::size_t p = 0; p < s.padded_size(); ++p) {
      const EdgeSample *a = c.at(p), *b = c1.at(p);
      ASSERT_EQ(a != nullptr, b != nullptr) << p;
      if (a == nullptr) continue;
      ASSERT_EQ(a->distance, b->distance) << p;
      ASSERT_EQ(a->coverage, b->coverage) << p;
      ASSERT_EQ(a->neighbour, b->neighbour) << p;
      for (int ch = 0; ch < 4; ++ch) ASSERT_EQ(a->other[ch], b->other[ch]) << p;
    }
    for (std::size_t p = 0; p < s.padded_size(); ++p)
      for (int ch = 0; ch < 4; ++ch) ASSERT_EQ(s.rhs[p][ch], s1.rhs[p][ch]);
  }
}

// The angles of the straight-edge test, degrees from the x axis, and then some.
constexpr double kEdgeAnglesDeg[] = {0.0,  10.0, 22.5,  30.0,  45.0, 60.0,
                                     80.0, 90.0, 135.0, 200.0, 333.0};

TEST(CurveRaster, PixelAreaBeyondLineEqualsTheClippedSquare) {
  double worst = 0.0;
  for (double deg : kEdgeAnglesDeg) {
    const double a = deg * std::numbers::pi / 180.0;
    const Vec2 n{-std::sin(a), std::cos(a)};  // the normal of direction (cos a, sin a)
    for (int k = -90; k <= 90; ++k) {
      const double d = k / 100.0;  // signed distance from the centre to the line, −0.9 … 0.9 px
      // The line n · p = −d: the centre (0, 0) lies at signed distance d on its near side.
      const Vec2 q{-d * n.x, -d * n.y};
      double exact = testing::exact_area_beyond_line(Vec2{0, 0}, q, n);
      if (d < 0.0) exact = 1.0 - exact;  // the centre is beyond the line: the area on its side
      const double got = pixel_area_beyond_line(d, std::fabs(n.x), std::fabs(n.y));
      EXPECT_NEAR(got, exact, 1e-12) << deg << "°, distance " << d;
      EXPECT_EQ(got, pixel_area_beyond_line(d, std::fabs(n.y), std::fabs(n.x))) << "symmetric";
      worst = std::max(worst, std::fabs(got - exact));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// The rule used before, max(0, 0.5 − distance), is exact for axis-aligned edges only; at 45° it
// is off by (√2 − 1)² / 4 ≈ 0.0429 of the pixel's area (≈ 11/255 on a black–white edge), at
// distances (√2 − 1) / 2 and 0.5 px, its largest error at any angle.
TEST(CurveRaster, HalfMinusDistanceIsExactOnlyForAxisAlignedEdges) {
  auto old_rule = [](double d) { return std::max(0.0, 0.5 - d); };
  const double h = std::sqrt(0.5);
  EXPECT_EQ(pixel_area_beyond_line(0.3, 1.0, 0.0), old_rule(0.3));
  const double bound = (std::sqrt(2.0) - 1.0) * (std::sqrt(2.0) - 1.0) / 4.0;
  EXPECT_NEAR(old_rule(0.5) - pixel_area_beyond_line(0.5, h, h), -bound, 1e-12);
  EXPECT_NEAR(old_rule(0.5 * (std::sqrt(2.0) - 1.0)) - pixel_area_beyond_line(0.5 * (std::sqrt(2.0) - 1.0), h, h),
              bound, 1e-12);
  double worst = 0.0;
  for (int k = 0; k <= 90; ++k)
    for (int i = 0; i <= 1000; ++i) {
      const double a = k * std::numbers::pi / 180.0, d = i / 1000.0;
      worst = std::max(worst, std::fabs(old_rule(d) - pixel_area_beyond_line(d, std::cos(a), std::sin(a))));
    }
  EXPECT_NEAR(worst, bound, 1e-6);
}

// A straight edge across a 24 × 20 canvas at each angle and several offsets: every interior
// pixel's coverage (0 without an edge sample) is the exact area of its square beyond the edge.
TEST(CurveRaster, StraightEdgeCoverageIsTheExactAreaBeyondIt) {
  const int W = 24, H = 20;
  RasterOptions ro;
  ro.width = W;
  ro.height = H;
  ro.min_theta = 1e-9;  // the clamp of the Dirichlet weights would shift distances below 1e-3 px
  double worst = 0.0;
  int cut_pixels = 0;
  for (double deg : kEdgeAnglesDeg) {
    const double a = deg * std::numbers::pi / 180.0;
    const Vec2 t{std::cos(a), std::sin(a)}, n{-t.y, t.x};
    for (double offset : {0.0, 0.13, 0.25, 0.37, 0.5, 0.71}) {
      // Through a point `offset` px along the normal from a pixel centre, far past the canvas.
      const Vec2 q{12.5 + offset * n.x, 10.5 + offset * n.y};
      Document doc;
      doc.width = W;
      doc.height = H;
      doc.paths.push_back(testing::line_path(q - 60.0 * t, q + 60.0 * t, {255, 0, 0}, {0, 0, 255}));
      CurveRasterizer raster;
      GridSystem sys;
      EdgeCoverage cov;
      raster.rasterize(doc, ro, sys, cov);
      // Pixels on the canvas's outer ring lack the links beyond it, so the cut may miss them.
      for (int y = 1; y + 1 < H; ++y)
        for (int x = 1; x + 1 < W; ++x) {
          const double exact = testing::exact_area_beyond_line(Vec2{x + 0.5, y + 0.5}, q, n);
          const EdgeSample* e = cov.at(sys.index(x, y));
          const double got = e != nullptr ? e->coverage : 0.0;
          EXPECT_NEAR(got, exact, 2e-6) << deg << "°, offset " << offset << ", pixel " << x << "," << y;
          worst = std::max(worst, std::fabs(got - exact));
          if (exact > 0.0) ++cut_pixels;
        }
    }
  }
  EXPECT_GT(cut_pixels, 1500);
  // Single-precision crossings and distances: the closed form itself is exact to 1e-12.
  EXPECT_LT(worst, 2e-6);
}

}  // namespace
}  // namespace dcshape
