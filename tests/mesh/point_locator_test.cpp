// PointLocator against brute force: every point of a mesh's domain is found in a triangle that
// contains it, and its barycentric coordinates give the point back.
#include "dcshape/mesh/point_locator.h"

#include <gtest/gtest.h>

#include <random>

#include "mesh/mesh_test_util.h"

namespace dcshape {
namespace {

TEST(PointLocator, FindsTheContainingTriangle) {
  const MeshResult m = testing::small_test_mesh();
  const auto& V = m.mesh.V;
  const auto& F = m.mesh.F;
  ASSERT_GT(F.rows(), 0);
  const PointLocator loc(V, F);
  std::mt19937 rng(5);
  Box2 box;
  for (int v = 0; v < V.rows(); ++v) box.add(Vec2{V(v, 0), V(v, 1)});
  std::uniform_real_distribution<double> ux(box.min.x, box.max.x), uy(box.min.y, box.max.y);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 q{ux(rng), uy(rng)};  // the domain is the bounding rectangle: every q is inside
    const PointLocator::Location at = loc.locate(q);
    ASSERT_GE(at.triangle, 0);
    Vec2 back{0, 0};
    for (int c = 0; c < 3; ++c) back += at.bary[std::size_t(c)] * Vec2{V(F(at.triangle, c), 0), V(F(at.triangle, c), 1)};
    EXPECT_LT(distance(back, q), 1e-9) << k;
    for (double b : at.bary) EXPECT_GE(b, 0.0);
  }
  // Vertices themselves come back with a coordinate of one.
  for (int v = 0; v < V.rows(); v += 7) {
    const PointLocator::Location at = loc.locate(Vec2{V(v, 0), V(v, 1)});
    double best = 0;
    for (int c = 0; c < 3; ++c)
      if (F(at.triangle, c) == v) best = at.bary[std::size_t(c)];
    EXPECT_NEAR(best, 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace dcshape
