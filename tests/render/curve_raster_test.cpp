// The rasterizer (crossings merged and assembled in parallel row bands) against the serial
// reference it replaced (serial_curve_raster_reference.h), cold and warm, on 1 to 4 threads.
#include "dcshape/render/curve_raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/shapes.h"
#include "dcshape/formats/document_io.h"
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
      ASSERT_EQ(a->neighbour, b->neighbour) << p;
      for (int ch = 0; ch < 4; ++ch) ASSERT_EQ(a->other[ch], b->other[ch]) << p;
    }
    for (std::size_t p = 0; p < s.padded_size(); ++p)
      for (int ch = 0; ch < 4; ++ch) ASSERT_EQ(s.rhs[p][ch], s1.rhs[p][ch]);
  }
}

}  // namespace
}  // namespace dcshape
