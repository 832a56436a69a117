#include "dcshape/trace/knots.h"

#include <gtest/gtest.h>

#include <random>

namespace dcshape {
namespace {

Document two_paths() {
  Document doc;
  doc.width = doc.height = 100;
  Path a;
  a.points = {{0, 0}, {10, 0}, {20, 0}, {30, 0}, {40, 10}, {50, 20}, {60, 30}};
  Path b;
  b.points = {{5, 50}, {5, 60}, {5, 70}, {5, 80}};
  doc.paths = {a, b};
  return doc;
}

// The oracle: Path::left_color, the renderer's interpolation of stops, at the knots' colours.
TEST(Knots, WeightsInterpolateAsTheStopsDo) {
  Document doc = two_paths();
  KnotSet k;
  k.left = {{{0.0, 0.4, 1.3, 2.0}}, {{0.5}}};
  k.right = {{{0.0, 2.0}}, {{0.0, 1.0}}};
  k.renumber();
  EXPECT_EQ(k.count, 9);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0, 255);
  std::vector<double> colour(std::size_t(k.count));
  for (double& c : colour) c = unit(rng);
  for (std::size_t p = 0; p < 2; ++p) {
    Path& path = doc.paths[p];
    path.left.clear();
    for (std::size_t j = 0; j < k.left[p].u.size(); ++j)
      path.left.push_back({k.left[p].u[j], Rgb{colour[std::size_t(k.left[p].first) + j], 0, 0}});
    for (double u = -0.5; u <= path.segment_count() + 0.5; u += 0.05) {
      const KnotWeights w = knot_weights(k.left[p], u);
      const double mine = w.w0 * colour[std::size_t(w.k0)] + w.w1 * colour[std::size_t(w.k1)];
      EXPECT_NEAR(mine, path.left_color(u).r, 1e-9) << "path " << p << " u " << u;
    }
  }
}

TEST(Knots, ByArcLengthAreEvenlySpacedTenthsWithBothEnds) {
  const Document doc = two_paths();
  const KnotSet k = knots_by_arc_length(doc, 5.0);
  // Path 0: 30 px straight, then about 42 px of the second segment.
  const std::vector<double>& u = k.left[0].u;
  EXPECT_EQ(u.front(), 0.0);
  EXPECT_EQ(u.back(), 2.0);
  for (std::size_t j = 1; j < u.size(); ++j) {
    EXPECT_GT(u[j], u[j - 1]);
    EXPECT_NEAR(u[j] * 10, std::round(u[j] * 10), 1e-12) << "tenths of a segment";
  }
  EXPECT_NEAR(double(u.size()), 1 + (30 + std::hypot(30, 30)) / 5, 2.0);
  EXPECT_EQ(k.left[0].u, k.right[0].u);
  EXPECT_EQ(k.left[1].u.size(), 7u);  // 30 px: 6 pieces
  EXPECT_EQ(k.left[1].first, int(2 * k.left[0].u.size()));
}

TEST(Knots, OfStopsAreTheirDistinctPositions) {
  Document doc = two_paths();
  doc.paths[0].left = {{0, {}}, {0.5, {}}, {0.5, {}}, {2, {}}};
  const KnotSet k = knots_of_stops(doc);
  EXPECT_EQ(k.left[0].u, (std::vector<double>{0, 0.5, 2}));
  EXPECT_EQ(k.right[0].u, (std::vector<double>{0}));
  EXPECT_EQ(k.count, 3 + 1 + 1 + 1);
}

}  // namespace
}  // namespace dcshape
