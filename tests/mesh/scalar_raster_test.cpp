// rasterize_scalar against two oracles: a linear function is reproduced exactly at every pixel
// centre inside the mesh (and NaN outside), and a non-linear per-vertex function equals the
// PointLocator's barycentric interpolation at the same points.
#include "dcshape/mesh/scalar_raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/mesh_test_util.h"
#include "dcshape/mesh/point_locator.h"

namespace dcshape {
namespace {

MeshResult test_mesh() { return testing::small_test_mesh(); }

TEST(RasterizeScalar, ReproducesALinearFunctionAndLeavesTheOutsideNaN) {
  const MeshResult m = test_mesh();
  const auto& V = m.mesh.V;
  Eigen::VectorXd f(V.rows());
  for (int v = 0; v < V.rows(); ++v) f(v) = 2.0 * V(v, 0) - 3.0 * V(v, 1) + 1.0;
  Box2 box;
  for (int v = 0; v < V.rows(); ++v) box.add(Vec2{V(v, 0), V(v, 1)});
  for (double scale : {1.0, 0.5, 1.7}) {
    const int w = int(std::ceil((box.max.x + 20) * scale)), h = int(std::ceil((box.max.y + 20) * scale));
    const std::vector<float> r = rasterize_scalar(V, m.mesh.F, f, w, h, scale);
    ASSERT_EQ(r.size(), std::size_t(w) * h);
    int inside = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const Vec2 c{(x + 0.5) / scale, (y + 0.5) / scale};
        const float got = r[std::size_t(y) * w + x];
        // The domain is the bounding rectangle of the vertices.
        const bool in = c.x > box.min.x && c.x < box.max.x && c.y > box.min.y && c.y < box.max.y;
        if (in) {
          ASSERT_FALSE(std::isnan(got)) << x << "," << y << " scale " << scale;
          EXPECT_NEAR(got, 2.0 * c.x - 3.0 * c.y + 1.0, 1e-3 * (1 + std::abs(got)));
          ++inside;
        } else if (c.x < box.min.x - 1e-9 || c.x > box.max.x + 1e-9 || c.y < box.min.y - 1e-9 || c.y > box.max.y + 1e-9) {
          EXPECT_TRUE(std::isnan(got)) << x << "," << y;
        }
      }
    EXPECT_GT(inside, 1000);
  }
}

TEST(RasterizeScalar, MatchesBarycentricInterpolationOfANonLinearFunction) {
  const MeshResult m = test_mesh();
  const auto& V = m.mesh.V;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::VectorXd f(V.rows());
  for (int v = 0; v < V.rows(); ++v) f(v) = u(rng);
  const int w = 200, h = 120;
  const std::vector<float> r = rasterize_scalar(V, m.mesh.F, f, w, h);
  const PointLocator loc(V, m.mesh.F);
  int checked = 0;
  for (int y = 0; y < h; y += 3)
    for (int x = 0; x < w; x += 3) {
      const float got = r[std::size_t(y) * w + x];
      if (std::isnan(got)) continue;
      const PointLocator::Location at = loc.locate({x + 0.5, y + 0.5});
      double want = 0;
      for (int c = 0; c < 3; ++c) want += at.bary[std::size_t(c)] * f(m.mesh.F(at.triangle, c));
      EXPECT_NEAR(got, want, 1e-6) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 1500);
  // Nothing to draw: an empty grid, a bad scale.
  EXPECT_TRUE(rasterize_scalar(V, m.mesh.F, f, 0, 10).empty());
  for (float v : rasterize_scalar(V, m.mesh.F, f, 4, 4, 0.0)) EXPECT_TRUE(std::isnan(v));
}

}  // namespace
}  // namespace dcshape
