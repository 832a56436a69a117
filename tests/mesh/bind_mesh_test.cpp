// Domain checks, meshing, and the sample map.
#include <gtest/gtest.h>

#include <cmath>

#include "dcshape/formats/document_io.h"
#include "dcshape/mesh/bind_mesh.h"
#include "dcshape/mesh/mesh_io.h"

namespace dcshape {
namespace {

Document two_curves() {
  Document doc;
  doc.width = 200;
  doc.height = 100;
  Path a;
  a.points = {{20, 50}, {60, 10}, {120, 90}, {180, 50}};
  Path b;
  b.points = {{30, 20}, {80, 20}, {120, 30}, {170, 80}, {175, 85}, {180, 95}, {230, 110}};  // past the canvas
  doc.paths = {a, b};
  return doc;
}

Rig points(std::initializer_list<Vec2> ps) {
  Rig r;
  for (Vec2 p : ps) r.handles.push_back(PointHandle{p, {}, 0, 1});
  return r;
}

TEST(Domain, RectangleContainsCanvasAndControlPoints) {
  Result<Domain> d = make_domain(two_curves(), points({{100, 50}}));
  ASSERT_TRUE(d.ok()) << d.error().message;
  Box2 box;
  for (Vec2 p : d->boundary) box.add(p);
  EXPECT_LE(box.min.x, 0);
  EXPECT_GE(box.max.x, 240);
  EXPECT_GE(box.max.y, 120);
  EXPECT_FALSE(d->is_cage);
}

TEST(Domain, BadRigsAreRefusedWithAReason) {
  const Document doc = two_curves();
  auto err = [&](const Rig& r) {
    Result<Domain> d = make_domain(doc, r, {}, "r.json");
    return d.ok() ? std::string("ok") : d.error().message;
  };
  EXPECT_NE(err(Rig{}).find("no handles"), std::string::npos);
  EXPECT_NE(err(points({{100, 50}, {5000, 50}})).find("handles[1].rest"), std::string::npos);
  EXPECT_NE(err(points({{100, 50}, {100, 50}})).find("coincide"), std::string::npos);
  Rig cage;
  cage.cage.rest = {{0, 0}, {100, 0}};
  EXPECT_NE(err(cage).find("at least 3"), std::string::npos);
  cage.cage.rest = {{0, 0}, {100, 0}, {200, 0}};
  EXPECT_NE(err(cage).find("zero area"), std::string::npos);
  cage.cage.rest = {{0, 0}, {100, 100}, {100, 0}, {0, 150}};  // a bow tie
  EXPECT_NE(err(cage).find("not simple"), std::string::npos);
  cage.cage.rest = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  EXPECT_EQ(err(cage), "ok");
  cage.handles.push_back(PointHandle{{300, 50}, {}, 0, 1});
  EXPECT_NE(err(cage).find("outside"), std::string::npos);
}

// check_cage: the one validation of a cage polygon (make_domain, the editor's cage tool and
// rigs loaded into the editor), each refusal with its reason and the place.
TEST(Domain, CheckCageNamesTheProblem) {
  auto message = [](const std::vector<Vec2>& c) {
    const Status s = check_cage(c, "here");
    return s ? std::string() : s.error().message;
  };
  EXPECT_EQ(message({{0, 0}, {100, 0}, {100, 100}, {0, 100}}), "");
  EXPECT_EQ(message({{0, 0}, {0, 100}, {100, 100}, {100, 0}}), "");  // the other orientation
  EXPECT_NE(message({{0, 0}, {100, 0}}).find("here: a cage needs at least 3 vertices, found 2"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {100, 0}, {std::nan(""), 5}}).find("here[2]: not finite"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {100, 0}, {300, 0}}).find("zero area"), std::string::npos);  // collinear
  // A symmetric bow tie has zero signed area, but its problem is the crossing, named by edges.
  const std::string bowtie = message({{0, 0}, {500, 500}, {500, 0}, {0, 500}});
  EXPECT_NE(bowtie.find("not simple: edge 0 (vertex 0 to 1) meets edge 2 (vertex 2 to 3)"), std::string::npos)
      << bowtie;
  EXPECT_NE(bowtie.find("must not cross itself"), std::string::npos);
  // Tiny and huge cages are judged relative to their size.
  EXPECT_EQ(message({{0, 0}, {1e-4, 0}, {1e-4, 1e-4}}), "");
  EXPECT_EQ(message({{0, 0}, {1e7, 0}, {1e7, 1e7}}), "");
}

TEST(Domain, PolygonPredicates) {
  const std::vector<Vec2> sq{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_DOUBLE_EQ(signed_area(sq), 100);
  EXPECT_TRUE(is_simple(sq));
  EXPECT_TRUE(point_in_polygon(sq, {5, 5}));
  EXPECT_TRUE(point_in_polygon(sq, {10, 5}));
  EXPECT_FALSE(point_in_polygon(sq, {11, 5}));
  EXPECT_DOUBLE_EQ(distance_to_boundary(sq, {5, 13}), 3);
  const BoundaryPoint b = closest_on_boundary(sq, {12, 4});
  EXPECT_EQ(b.edge, 1);
  EXPECT_DOUBLE_EQ(b.t, 0.4);
}

void expect_valid_map(const MeshResult& r, bool all_inside) {
  const BindMesh& m = r.mesh;
  const SampleMap& s = r.samples;
  ASSERT_GT(s.size(), 0);
  for (int k = 0; k < s.size(); ++k) {
    ASSERT_GE(s.triangle[k], 0) << k;
    double sum = 0;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(s.bary[k][c], 0.0);
      sum += s.bary[k][c];
      p += s.bary[k][c] * m.V.row(m.F(s.triangle[k], c)).transpose();
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (all_inside || !s.outside[k]) {
      EXPECT_NEAR(p.x(), s.position[k].x, 1e-9) << k;
      EXPECT_NEAR(p.y(), s.position[k].y, 1e-9) << k;
    }
  }
  // The sparse matrix reproduces the same positions.
  const Eigen::MatrixXd P = s.matrix * m.V;
  for (int k = 0; k < s.size(); ++k)
    if (!s.outside[k]) EXPECT_NEAR(P(k, 0), s.position[k].x, 1e-9);
}

TEST(BindMesh, EverySampleIsMappedAndReproduced) {
  MeshOptions o;
  o.samples_per_segment = 50;
  Result<MeshResult> r = build_bind_mesh(two_curves(), points({{100, 50}, {40, 80}}), o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->samples.size(), 3 * 51);
  EXPECT_EQ(r->samples.index(1, 1, 0), 2 * 51);
  EXPECT_GT(r->inserted_samples, 20);
  EXPECT_LT(r->inserted_samples, r->samples.size());  // merged within 1.5 px
  for (int v : r->mesh.handle_vertex) EXPECT_EQ(r->mesh.kind[v], VertexKind::kHandle);
  EXPECT_EQ(r->mesh.V(r->mesh.handle_vertex[1], 0), 40);
  // Triangles have positive orientation in numbers and a bounded minimum angle.
  double min_angle = 180;
  for (int f = 0; f < r->mesh.F.rows(); ++f) {
    Eigen::Vector2d p[3];
    for (int c = 0; c < 3; ++c) p[c] = r->mesh.V.row(r->mesh.F(f, c));
    const Eigen::Vector2d u = p[1] - p[0], v = p[2] - p[0];
    EXPECT_GT(u.x() * v.y() - u.y() * v.x(), 0);
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector2d a = p[(c + 1) % 3] - p[c], b = p[(c + 2) % 3] - p[c];
      min_angle = std::min(min_angle, std::acos(a.dot(b) / (a.norm() * b.norm())) * 180 / M_PI);
    }
  }
  EXPECT_GT(min_angle, 15.0);  // 20° asked; CGAL guarantees it away from small input angles
  expect_valid_map(*r, true);
  EXPECT_NE(mesh_to_obj(r->mesh).find("f "), std::string::npos);
  EXPECT_NE(mesh_to_svg(r->mesh).find("<svg"), std::string::npos);
}

TEST(BindMesh, CageSamplesOutsideTakeTheNearestBoundaryPoint) {
  Rig rig;
  rig.cage.rest = {{10, 10}, {150, 10}, {150, 90}, {10, 90}};  // path 1 runs out of it
  MeshOptions o;
  o.samples_per_segment = 40;
  Result<MeshResult> r = build_bind_mesh(two_curves(), rig, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  int outside = 0;
  for (int k = 0; k < r->samples.size(); ++k) outside += r->samples.outside[k];
  EXPECT_GT(outside, 0);
  expect_valid_map(*r, false);
  // Outside samples map onto the boundary point nearest them.
  const Eigen::MatrixXd P = r->samples.matrix * r->mesh.V;
  for (int k = 0; k < r->samples.size(); ++k)
    if (r->samples.outside[k]) {
      const BoundaryPoint b = closest_on_boundary(rig.cage.rest, r->samples.position[k]);
      EXPECT_NEAR(P(k, 0), b.point.x, 1e-9);
      EXPECT_NEAR(P(k, 1), b.point.y, 1e-9);
    }
  // Every boundary vertex knows its cage edge.
  for (int v = 0; v < r->mesh.V.rows(); ++v)
    if (r->mesh.kind[v] == VertexKind::kCage) EXPECT_GE(r->mesh.cage_edge[v], 0);
}

TEST(BindMesh, CancelLeavesNothing) {
  int calls = 0;
  Result<MeshResult> r = build_bind_mesh(two_curves(), points({{100, 50}}), {}, "rig", [&] { return ++calls < 2; });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "cancelled");
}

TEST(BindMesh, CancelDuringRefinement) {
  // Refinement asks whether to go on every 256 insertions: a fine mesh (max edge 1 px, tens of
  // thousands of insertions) makes many more checks than a coarse one, and a cancel among them
  // stops it.
  auto count_checks = [](const MeshOptions& o) {
    int calls = 0;
    Result<MeshResult> r = build_bind_mesh(two_curves(), points({{100, 50}}), o, "rig", [&] {
      ++calls;
      return true;
    });
    EXPECT_TRUE(r.ok());
    return calls;
  };
  MeshOptions fine;
  fine.max_edge = 1.0;
  const int coarse_checks = count_checks({}), fine_checks = count_checks(fine);
  EXPECT_GT(fine_checks, coarse_checks + 20);
  int calls = 0;
  Result<MeshResult> r = build_bind_mesh(two_curves(), points({{100, 50}}), fine, "rig", [&] {
    return ++calls < coarse_checks;
  });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "cancelled");
  EXPECT_EQ(calls, coarse_checks);
}

}  // namespace
}  // namespace dcshape
