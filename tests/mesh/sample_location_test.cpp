// Sample location in a mesh made before: locate_curve_samples places a document's own samples
// where build_bind_mesh placed them, and points outside a cage at the nearest point of the cage
// boundary (oracle: the nearest point of the cage polygon by brute force).
#include "dcshape/mesh/sample_location.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace dcshape {
namespace {

// The interpolated point Σ bary · vertex of a location.
Vec2 located_point(const BindMesh& mesh, int triangle, const std::array<double, 3>& bary) {
  Vec2 q{0, 0};
  for (int k = 0; k < 3; ++k) {
    const int v = mesh.F(triangle, k);
    q.x += bary[std::size_t(k)] * mesh.V(v, 0);
    q.y += bary[std::size_t(k)] * mesh.V(v, 1);
  }
  return q;
}

// Nearest point of the closed polygon `cage` to p, by trying every edge.
Vec2 nearest_on_polygon(const std::vector<Vec2>& cage, Vec2 p) {
  Vec2 best = cage[0];
  for (std::size_t e = 0; e < cage.size(); ++e) {
    const Vec2 a = cage[e], b = cage[(e + 1) % cage.size()];
    const Vec2 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    const Vec2 q = a + t * ab;
    if (distance(p, q) < distance(p, best)) best = q;
  }
  return best;
}

// Two crossing curves on a 200 × 120 canvas whose ends leave a pentagonal cage.
Document location_document() {
  Document d;
  d.width = 200;
  d.height = 120;
  Path s;
  s.points = {{10, 60}, {60, 0}, {140, 120}, {190, 60}};
  Path t;
  t.points = {{100, 5}, {60, 40}, {140, 80}, {100, 115}, {70, 140}, {40, 100}, {30, 80}};
  d.paths = {s, t};
  return d;
}

Rig location_rig() {
  Rig rig;
  rig.cage.rest = {{30, 20}, {170, 15}, {185, 70}, {110, 105}, {25, 95}};
  rig.handles = {PointHandle{{100, 60}, {}, 0, 1}};
  return rig;
}

TEST(SampleLocation, OwnSamplesLandWhereTheMeshPlacedThem) {
  const Document doc = location_document();
  MeshOptions o;
  o.samples_per_segment = 30;
  Result<MeshResult> m = build_bind_mesh(doc, location_rig(), o);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const SampleMap again = locate_curve_samples(doc, 30, m->mesh);
  const SampleMap& own = m->samples;
  ASSERT_EQ(again.size(), own.size());
  ASSERT_EQ(again.segment_offset, own.segment_offset);
  int outside = 0;
  for (int s = 0; s < own.size(); ++s) {
    const std::size_t i = std::size_t(s);
    EXPECT_LT(distance(again.position[i], own.position[i]), 1e-9);
    EXPECT_EQ(again.outside[i], own.outside[i]) << s;
    // The same point of the mesh (a vertex or an edge may be reached from another triangle).
    EXPECT_LT(distance(located_point(m->mesh, again.triangle[i], again.bary[i]),
                       located_point(m->mesh, own.triangle[i], own.bary[i])),
              1e-7)
        << s;
    outside += own.outside[i] ? 1 : 0;
  }
  EXPECT_GT(outside, 0);  // the test covers both kinds of sample
  // The matrices interpolate the vertex positions to the same points.
  const Eigen::MatrixX2d a = again.matrix * m->mesh.V, b = own.matrix * m->mesh.V;
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(SampleLocation, OutsideACageTheNearestBoundaryPoint) {
  const Document doc = location_document();
  const Rig rig = location_rig();
  Result<MeshResult> m = build_bind_mesh(doc, rig, MeshOptions{});
  ASSERT_TRUE(m.ok()) << m.error().message;
  const MeshPointLocator locator(m->mesh);
  int outside_seen = 0, inside_seen = 0;
  for (int y = -20; y <= 140; y += 7) {
    for (int x = -20; x <= 220; x += 9) {
      const Vec2 p{x + 0.25, y + 0.5};
      bool outside = false;
      const PointLocator::Location loc = locator.locate(p, &outside);
      ASSERT_GE(loc.triangle, 0);
      const Vec2 q = located_point(m->mesh, loc.triangle, loc.bary);
      if (outside) {
        ++outside_seen;
        EXPECT_LT(distance(q, nearest_on_polygon(rig.cage.rest, p)), 1e-9) << p.x << "," << p.y;
      } else {
        ++inside_seen;
        EXPECT_LT(distance(q, p), 1e-9) << p.x << "," << p.y;
      }
      for (double w : loc.bary) EXPECT_GE(w, -1e-12);
      EXPECT_NEAR(loc.bary[0] + loc.bary[1] + loc.bary[2], 1.0, 1e-12);
    }
  }
  EXPECT_GT(outside_seen, 50);
  EXPECT_GT(inside_seen, 150);
}

}  // namespace
}  // namespace dcshape
