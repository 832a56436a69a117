#include "dcshape/trace/edges.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dcshape {
namespace {

// A straight step edge at x = a + b·y, area-sampled (16 × 16 points per pixel), dark left of it.
Image step(int W, int H, double a, double b, double contrast) {
  Image img(W, H, 3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int right = 0;
      for (int sy = 0; sy < 16; ++sy)
        for (int sx = 0; sx < 16; ++sx) right += (x + (sx + 0.5) / 16) > a + b * (y + (sy + 0.5) / 16);
      const float v = float(0.2 + contrast * right / 256.0);
      for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = v;
    }
  return img;
}

// The edge pixels of a step lie on it: one or two per row (a slanted line is 8-connected),
// each within 0.15 px of the true line (measured along the row) after the sub-pixel refinement.
TEST(Edges, AStepIsFoundWhereItIs) {
  for (double slope : {0.0, 0.3}) {
    const Image img = step(64, 48, 25.37, slope, 0.5);
    const EdgeMap e = detect_edges(img);
    for (int y = 6; y < 42; ++y) {
      int count = 0;
      for (int x = 0; x < 64; ++x) {
        const std::size_t p = e.index(x, y);
        if (!e.edge[p]) continue;
        ++count;
        const double along = e.px[p] - (25.37 + slope * e.py[p]);
        EXPECT_LT(std::fabs(along), 0.15) << "row " << y << " slope " << slope;
        EXPECT_GT(e.strength[p], 0.1);
      }
      EXPECT_GE(count, 1) << "row " << y << " slope " << slope;
      EXPECT_LE(count, slope == 0.0 ? 1 : 2) << "row " << y << " slope " << slope;
    }
  }
}

// A flat picture has no edges; a faint step below the low threshold neither.
TEST(Edges, NothingBelowTheThresholds) {
  const EdgeMap flat = detect_edges(step(32, 32, 100, 0, 0.5));
  EXPECT_EQ(std::count(flat.edge.begin(), flat.edge.end(), 1), 0);
  EdgeOptions o;
  o.high = 0.05;
  o.low = 0.02;
  const EdgeMap faint = detect_edges(step(32, 32, 15.5, 0, 0.02), o);
  EXPECT_EQ(std::count(faint.edge.begin(), faint.edge.end(), 1), 0);
}

// A sharp step lives across every scale; its measured blur is small.
TEST(Edges, ASharpStepLivesAtEveryScale) {
  const EdgeOptions o;
  const EdgeMap e = detect_edges(step(96, 64, 47.6, 0.1, 0.6), o);
  for (int y = 20; y < 44; ++y)
    for (int x = 0; x < 96; ++x)
      if (e.edge[e.index(x, y)]) {
        EXPECT_EQ(e.lifetime[e.index(x, y)], o.scales.size());
        EXPECT_LT(e.blur[e.index(x, y)], 1.0f);
      }
}

}  // namespace
}  // namespace dcshape
