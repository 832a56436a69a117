// RedBlackPlanes: the layout conversions against the padded f4 layout, and the vectorized
// operator planes against the per-pixel formula.
#include "dcshape/render/red_black_planes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace dcshape {
namespace {

const std::pair<int, int> kSizes[] = {{1, 1}, {2, 3}, {5, 4}, {14, 3}, {15, 2}, {16, 5}, {37, 20}, {64, 9}, {65, 11}};

// A padded f4 field with random pixels and zero ghosts.
std::vector<f4> random_field(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(-2.0f, 2.0f);
  std::vector<f4> u(std::size_t(w + 2) * (h + 2), f4{0, 0, 0, 0});
  for (int y = 1; y <= h; ++y)
    for (int x = 1; x <= w; ++x) u[std::size_t(y) * (w + 2) + x] = f4{d(rng), d(rng), d(rng), d(rng)};
  return u;
}

// Pixel (X, Y) of channel ch in the planes (the layout of the header, written out).
float plane_value(const RedBlackPlanes& g, const std::vector<float>& v, int X, int Y, int ch) {
  return v[std::size_t(4 * ((X + Y) & 1) + ch) * g.plane + g.row(Y) + std::size_t(X / 2)];
}

TEST(RedBlackPlanes, ScatterPutsEveryPixelInItsPlaceAndGatherBringsItBack) {
  for (auto [w, h] : kSizes)
    for (int threads : {1, 2}) {
      RedBlackPlanes g;
      g.resize(w, h);
      ThreadPool pool(threads);
      const std::vector<f4> u = random_field(w, h, unsigned(w * 100 + h));
      std::vector<float> v(g.vector_size(), 0.0f);
      g.scatter(u, v, &pool, 0);
      double sum_u = 0, sum_v = 0;
      for (int Y = 1; Y <= h; ++Y)
        for (int X = 1; X <= w; ++X)
          for (int ch = 0; ch < 4; ++ch) {
            const float expect = u[std::size_t(Y) * (w + 2) + X][ch];
            ASSERT_EQ(expect, plane_value(g, v, X, Y, ch)) << w << "×" << h << " at " << X << "," << Y;
            sum_u += std::fabs(expect);
          }
      for (float f : v) sum_v += std::fabs(f);
      EXPECT_EQ(sum_u, sum_v) << "only pixels are nonzero in the planes, " << w << "×" << h;
      std::vector<f4> back(u.size(), f4{0, 0, 0, 0});
      g.gather(v, back, &pool, 0);
      EXPECT_EQ(0, std::memcmp(u.data(), back.data(), u.size() * sizeof(f4))) << w << "×" << h;
    }
}

TEST(RedBlackPlanes, SetOperatorEqualsThePerPixelFormula) {
  for (auto [w, h] : kSizes) {
    std::mt19937 rng(unsigned(w * 7 + h));
    std::uniform_int_distribution<int> link(0, 4);  // coarse levels' links are sums of 0/1 links
    std::uniform_real_distribution<float> dir(0.0f, 3.0f);
    const std::size_t st = std::size_t(w) + 2, n = st * (h + 2);
    std::vector<float> wx(n, 0.0f), wy(n, 0.0f), d(n, 0.0f);
    for (int Y = 1; Y <= h; ++Y)
      for (int X = 1; X <= w; ++X) {
        const std::size_t p = std::size_t(Y) * st + X;
        if (X < w) wx[p] = float(link(rng));
        if (Y < h) wy[p] = float(link(rng));
        d[p] = rng() % 3 == 0 ? dir(rng) : 0.0f;
      }
    RedBlackPlanes fast, slow;
    fast.resize(w, h);
    slow.resize(w, h);
    ThreadPool pool(2);
    fast.set_operator(wx.data(), wy.data(), d.data(), &pool, 0);
    for (int Y = 1; Y <= h; ++Y)
      for (int X = 1; X <= w; ++X) slow.update_pixel(wx.data(), wy.data(), d.data(), std::size_t(Y) * st + X);
    EXPECT_EQ(0, std::memcmp(fast.op.data(), slow.op.data(), fast.op.size() * sizeof(float))) << w << "×" << h;
    // The formula itself, at one pixel: links to its four neighbours, inverse of the diagonal.
    const int X = (w + 1) / 2, Y = (h + 1) / 2;
    const std::size_t p = std::size_t(Y) * st + X;
    const float diag = d[p] + wx[p] + wx[p - 1] + wy[p] + wy[p - st];
    const std::size_t at = slow.row(Y) + std::size_t(X / 2);
    const int c = (X + Y) & 1;
    EXPECT_EQ(wx[p], slow.op_plane(c, RedBlackPlanes::kEast)[at]);
    EXPECT_EQ(wy[p], slow.op_plane(c, RedBlackPlanes::kSouth)[at]);
    EXPECT_EQ(diag, slow.op_plane(c, RedBlackPlanes::kDiagonal)[at]);
    EXPECT_EQ(diag > 0 ? 1.0f / diag : 1.0f, slow.op_plane(c, RedBlackPlanes::kInverse)[at]);
  }
}

}  // namespace
}  // namespace dcshape
