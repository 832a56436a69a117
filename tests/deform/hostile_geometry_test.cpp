// Hostile geometry through the whole pipeline (render, bind, deform): degenerate segments, a
// path duplicated, a path far outside the canvas, 10^5 stops on one path; handles on a curve,
// on top of each other, outside the domain, more handles than the mesh has room for. Each
// gives finite output or a clear error — never NaN in a document, never a crash.
#include <gtest/gtest.h>

#include <cmath>

#include "common/shapes.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/render/renderer.h"
#include "dcshape/weights/binding.h"

namespace dcshape {
namespace {

Document hostile_document() {
  Document d;
  d.width = 200;
  d.height = 160;
  d.paths.push_back(testing::circle_path({100, 80}, 40, 4, {255, 0, 0}, {0, 0, 255}));
  d.paths.push_back(d.paths[0]);  // the same path twice
  Path point;                      // one segment, all four points equal
  point.points = {{50, 50}, {50, 50}, {50, 50}, {50, 50}};
  point.left = {{0.0, {0, 255, 0}}};
  point.right = {{0.0, {0, 255, 0}}};
  d.paths.push_back(point);
  Path mixed = testing::line_path({20, 140}, {180, 140}, {10, 10, 10}, {200, 200, 200});
  const Vec2 e = mixed.points.back();  // a degenerate second segment at its end
  for (int k = 0; k < 3; ++k) mixed.points.push_back(e);
  for (int k = 0; k < 100000; ++k) mixed.left.push_back({2.0 * k / 100000, {double(k % 256), 0, 0}});
  d.paths.push_back(mixed);
  d.paths.push_back(testing::line_path({1e6, 1e6}, {1e6 + 50, 1e6 + 20}, {0, 0, 0}, {255, 255, 255}));
  return d;
}

bool all_finite(const Document& d) {
  for (const Path& p : d.paths)
    for (Vec2 q : p.points)
      if (!is_finite(q)) return false;
  return true;
}

bool all_finite(const Image& img) {
  for (float v : img.data)
    if (!std::isfinite(v)) return false;
  return true;
}

TEST(HostileGeometry, RendersBindsAndDeformsWithFiniteResults) {
  const Document d = hostile_document();
  Renderer r(2);
  Result<Image> img = r.render(d, {});
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_TRUE(all_finite(*img));

  BindOptions o;
  o.mesh.samples_per_segment = 10;
  Rig rig = grid_handles(d, 4);  // over the box of all control points, the far path included
  Result<Binding> b = bind(d, rig, o);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_TRUE(b->vertex_weights.allFinite());
  Result<Deformer> def = Deformer::build(d, std::make_shared<const Binding>(std::move(*b)));
  ASSERT_TRUE(def.ok()) << def.error().message;
  for (PointHandle& h : rig.handles) h.translate = {7, -3}, h.rotate_deg = 10;
  Result<Document> out = def->deform(handle_transforms(rig));
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_TRUE(all_finite(*out));
  // The duplicate stays a duplicate, the point stays a point.
  double dup = 0;
  for (std::size_t i = 0; i < out->paths[0].points.size(); ++i)
    dup = std::max(dup, distance(out->paths[0].points[i], out->paths[1].points[i]));
  std::printf("duplicate paths after deformation differ by %.3g px\n", dup);
  EXPECT_LT(dup, 1e-6);
  for (Vec2 q : out->paths[2].points) EXPECT_LT(distance(q, out->paths[2].points[0]), 1e-6);
  Result<Image> img2 = r.render(*out, {});
  ASSERT_TRUE(img2.ok()) << img2.error().message;
  EXPECT_TRUE(all_finite(*img2));
}

TEST(HostileGeometry, HandlesOnACurveCoincidentOutsideOrTooManyGetAnAnswer) {
  const Document d = hostile_document();
  Document small = d;
  small.paths.resize(4);  // without the far path: the domain is near the canvas
  BindOptions o;
  o.mesh.samples_per_segment = 10;
  auto bind_with = [&](std::vector<Vec2> at) {
    Rig rig;
    for (Vec2 p : at) rig.handles.push_back(PointHandle{p, {}, 0, 1});
    return bind(small, rig, o);
  };
  // A handle exactly on the circle (a sample): it binds, its vertex has weight 1 for it.
  Result<Binding> on = bind_with({{140, 80}, {20, 20}});
  ASSERT_TRUE(on.ok()) << on.error().message;
  EXPECT_NEAR(on->vertex_weights(on->mesh.handle_vertex[0], 0), 1.0, 1e-9);
  // Two handles on top of each other: refused, naming both.
  Result<Binding> same = bind_with({{60, 60}, {60, 60}});
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.error().message.find("handles[0]"), std::string::npos) << same.error().message;
  EXPECT_NE(same.error().message.find("handles[1]"), std::string::npos) << same.error().message;
  // Outside the domain (the canvas and the paths' box, plus the margin): refused.
  Result<Binding> out = bind_with({{60, 60}, {5000, 60}});
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("outside"), std::string::npos) << out.error().message;
  // 400 handles on a 200 × 160 canvas: more than the merge tolerance leaves room for; each
  // still gets a vertex of its own and a weight function.
  Rig many = grid_handles(small, 400);
  Result<Binding> lots = bind(small, many, o);
  ASSERT_TRUE(lots.ok()) << lots.error().message;
  EXPECT_EQ(lots->handle_count(), 400);
  EXPECT_TRUE(lots->vertex_weights.allFinite());
  for (int i = 0; i < 400; ++i) EXPECT_NEAR(lots->vertex_weights(lots->mesh.handle_vertex[std::size_t(i)], i), 1.0, 1e-6) << i;
}

}  // namespace
}  // namespace dcshape
