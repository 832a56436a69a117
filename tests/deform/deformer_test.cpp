// Deformer: the precomputed map against the per-frame method, exactness for identity and rigid
// motions, continuity after any deformation, refit error on poivron, the control-point option.
#include "dcshape/deform/deformer.h"

#include <gtest/gtest.h>

#include "common/shapes.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "dcshape/formats/document_io.h"

namespace dcshape {
namespace {

Document poivron() {
  Result<LoadedDocument> d = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  EXPECT_TRUE(d.ok()) << d.error().message;
  return d ? d->document : Document{};
}

// Eight handles spread over poivron (the paper's handle count for it).
Rig poivron_rig() {
  Rig r;
  for (Vec2 p : {Vec2{150, 150}, Vec2{256, 110}, Vec2{360, 150}, Vec2{400, 260}, Vec2{360, 370}, Vec2{256, 410},
                 Vec2{150, 370}, Vec2{256, 260}})
    r.handles.push_back(PointHandle{p, {}, 0, 1});
  return r;
}

struct Fixture {
  Document doc;
  Rig rig;
  std::shared_ptr<const Binding> binding;
  std::unique_ptr<Deformer> deformer;
};

Fixture make(int samples, bool at_control_points = false, Rig rig = poivron_rig()) {
  Fixture f;
  f.doc = poivron();
  f.rig = std::move(rig);
  BindOptions o;
  o.mesh.samples_per_segment = samples;
  o.mesh.at_control_points = at_control_points;
  Result<Binding> b = bind(f.doc, f.rig, o);
  EXPECT_TRUE(b.ok()) << b.error().message;
  if (!b) return f;
  f.binding = std::make_shared<const Binding>(std::move(*b));
  Result<Deformer> d = Deformer::build(f.doc, f.binding);
  EXPECT_TRUE(d.ok()) << d.error().message;
  if (d) f.deformer = std::make_unique<Deformer>(std::move(*d));
  return f;
}

// A strong deformation: every handle moved by up to 25 px, one turned by 15°, one scaled by 1.2.
Rig strong(Rig r) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-25.0, 25.0);
  for (PointHandle& h : r.handles) h.translate = {u(rng), u(rng)};
  r.handles[1].rotate_deg = 15;
  r.handles[4].scale = 1.2;
  return r;
}

// A moderate one, like a user's edit: two handles dragged by about 20 px (4 % of the canvas) in
// opposite directions, one turned by 5°, one scaled by 1.05.
Rig moderate(Rig r) {
  r.handles[2].translate = {20, -10};
  r.handles[5].translate = {-14, 6};
  r.handles[3].rotate_deg = 5;
  r.handles[6].scale = 1.05;
  return r;
}

double max_distance(const Document& a, const Document& b) { return testing::max_point_distance(a, b); }

TEST(Deformer, IdentityGivesBackTheInput) {
  Fixture f = make(20);
  ASSERT_TRUE(f.deformer);
  Result<Document> out = f.deformer->deform(handle_transforms(f.rig));
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_LT(max_distance(*out, f.doc), 1e-9);
  EXPECT_EQ(out->paths[3].left, f.doc.paths[3].left);  // colours ride along untouched
}

TEST(Deformer, SameMotionForEveryHandleMovesThePictureRigidly) {
  Fixture f = make(20);
  ASSERT_TRUE(f.deformer);
  // Translation.
  Rig t = f.rig;
  for (PointHandle& h : t.handles) h.translate = {13.25, -7.5};
  Result<Document> moved = f.deformer->deform(handle_transforms(t));
  ASSERT_TRUE(moved.ok());
  double worst = 0;
  for (std::size_t p = 0; p < f.doc.paths.size(); ++p)
    for (std::size_t i = 0; i < f.doc.paths[p].points.size(); ++i)
      worst = std::max(worst, distance(moved->paths[p].points[i], f.doc.paths[p].points[i] + Vec2{13.25, -7.5}));
  EXPECT_LT(worst, 1e-9);
  // Rotation by 30° and scale 0.8 about (200, 300): each handle turns about its own rest point
  // and translates by where the global motion takes that point.
  const Affine2 global = Affine2::similarity({200, 300}, 30, 0.8, {});
  Rig r = f.rig;
  for (PointHandle& h : r.handles) {
    h.rotate_deg = 30;
    h.scale = 0.8;
    h.translate = global.apply(h.rest) - h.rest;
  }
  Result<Document> turned = f.deformer->deform(handle_transforms(r));
  ASSERT_TRUE(turned.ok());
  worst = 0;
  for (std::size_t p = 0; p < f.doc.paths.size(); ++p)
    for (std::size_t i = 0; i < f.doc.paths[p].points.size(); ++i)
      worst = std::max(worst, distance(turned->paths[p].points[i], global.apply(f.doc.paths[p].points[i])));
  EXPECT_LT(worst, 1e-9);
}

TEST(Deformer, PrecomputedMapEqualsSkinningAndRefittingEachFrame) {
  Fixture f = make(20);
  ASSERT_TRUE(f.deformer);
  const std::vector<Affine2> T = handle_transforms(strong(f.rig));
  std::vector<Vec2> fast;
  ASSERT_TRUE(f.deformer->update(T, fast).ok());
  const std::vector<Vec2> direct = f.deformer->refit()->solve(f.deformer->deform_samples(T));
  ASSERT_EQ(fast.size(), direct.size());
  for (std::size_t v = 0; v < fast.size(); ++v) EXPECT_NEAR(distance(fast[v], direct[v]), 0.0, 1e-9) << v;
  // With a general affine transform (shear) too.
  std::vector<Affine2> S = T;
  S[2] = Affine2::from_matrix(1.1, 0.3, -0.1, 0.9, 5, -3);
  ASSERT_TRUE(f.deformer->update(S, fast).ok());
  const std::vector<Vec2> direct2 = f.deformer->refit()->solve(f.deformer->deform_samples(S));
  for (std::size_t v = 0; v < fast.size(); ++v) EXPECT_NEAR(distance(fast[v], direct2[v]), 0.0, 1e-9) << v;
}

TEST(Deformer, DeformVerticesSkinsTheMesh) {
  Fixture f = make(20);
  ASSERT_TRUE(f.deformer);
  const Eigen::MatrixX2d& V = f.deformer->binding().mesh.V;
  // One motion for every handle moves every vertex by it (partition of unity).
  const Affine2 global = Affine2::similarity({200, 300}, -20, 1.3, {7, -4});
  const std::vector<Affine2> same(std::size_t(f.deformer->handle_count()), global);
  const Eigen::MatrixX2d moved = f.deformer->deform_vertices(same);
  ASSERT_EQ(moved.rows(), V.rows());
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    EXPECT_LT(distance(Vec2{moved(v, 0), moved(v, 1)}, global.apply(Vec2{V(v, 0), V(v, 1)})), 1e-9) << v;
  // Each handle's vertex (weight one for it, zero for the others) follows its own transform.
  const std::vector<Affine2> T = handle_transforms(strong(f.rig));
  const Eigen::MatrixX2d bent = f.deformer->deform_vertices(T);
  const auto& hv = f.deformer->binding().mesh.handle_vertex;
  for (std::size_t i = 0; i < hv.size(); ++i) {
    const int v = hv[i];
    EXPECT_LT(distance(Vec2{bent(v, 0), bent(v, 1)}, T[i].apply(Vec2{V(v, 0), V(v, 1)})), 1e-9) << i;
  }
}

TEST(Deformer, ContinuityAfterDeformation) {
  Fixture f = make(20);
  ASSERT_TRUE(f.deformer);
  Result<Document> out = f.deformer->deform(handle_transforms(strong(f.rig)));
  ASSERT_TRUE(out.ok());
  const Topology topo = find_topology(f.doc);
  int parallel = 0, kinked = 0, corners = 0;
  double worst_corner_change = 0;
  auto angle = [](Vec2 a, Vec2 b) { return std::atan2(cross(a, b), dot(a, b)); };
  for (const Joint& j : topo.joints) {
    const auto& rp = f.doc.paths[j.path].points;
    const auto& dp = out->paths[j.path].points;
    const int v = 3 * j.index;
    const double rest_angle = angle(rp[v] - rp[v - 1], rp[v + 1] - rp[v]);
    const double new_angle = angle(dp[v] - dp[v - 1], dp[v + 1] - dp[v]);
    if (j.smooth) {
      if (std::abs(rest_angle) < 1e-12) {
        // Exactly smooth at rest: the deformed tangents are parallel (and point the same way).
        const Vec2 a = dp[v] - dp[v - 1], b = dp[v + 1] - dp[v];
        EXPECT_LT(std::abs(cross(a, b)) / (norm(a) * norm(b)), 1e-9) << "path " << j.path << " joint " << j.index;
        EXPECT_GT(dot(a, b), 0.0);
        ++parallel;
      } else {
        EXPECT_NEAR(new_angle, rest_angle, 1e-9) << "kink kept";
        ++kinked;
      }
    } else {
      // Corners stay corners: the refit imposes nothing there, so a corner turns only as much
      // as the deformation turns the curve locally.
      if (std::abs(rest_angle) > 15.0 * M_PI / 180.0)
        EXPECT_LT(std::abs(new_angle - rest_angle), std::abs(rest_angle) / 2) << "path " << j.path << " joint " << j.index;
      worst_corner_change = std::max(worst_corner_change, std::abs(new_angle - rest_angle) * 180 / M_PI);
      ++corners;
    }
  }
  EXPECT_GT(parallel, 10);
  EXPECT_GT(corners, 5);
  for (const Junction& j : topo.junctions) {
    const PathEnd& e0 = j.ends[0];
    const Vec2 r0 = e0.at_end ? f.doc.paths[e0.path].points.back() : f.doc.paths[e0.path].points.front();
    const Vec2 d0 = e0.at_end ? out->paths[e0.path].points.back() : out->paths[e0.path].points.front();
    for (const PathEnd& e : j.ends) {
      const Vec2 r = e.at_end ? f.doc.paths[e.path].points.back() : f.doc.paths[e.path].points.front();
      const Vec2 d = e.at_end ? out->paths[e.path].points.back() : out->paths[e.path].points.front();
      if (r == r0) EXPECT_LT(distance(d, d0), 1e-9) << "C0 at a junction";
    }
  }
  std::printf("joints: %d exactly smooth, %d smooth with a kink, %d corners (angles changed by up to %.1f°); %zu junctions\n",
              parallel, kinked, corners, worst_corner_change, topo.junctions.size());
}

TEST(Deformer, RefitErrorOnPoivronIsBelowHalfAPixel) {
  Fixture f = make(100);  // the paper's sample count
  ASSERT_TRUE(f.deformer);
  const std::vector<Affine2> T = handle_transforms(moderate(f.rig));
  Result<Document> out = f.deformer->deform(T);
  ASSERT_TRUE(out.ok());
  const RefitAccuracy a = f.deformer->accuracy(*out, T);
  std::printf("poivron, moderate deformation: refit error %.4f px two-sided, %.4f px at the samples\n",
              a.max_refit_error_px, a.max_sample_error_px);
  EXPECT_LT(a.max_refit_error_px, 0.5);
  EXPECT_GT(a.max_sample_error_px, 0.0);
  // The two-sided figure sees everything the one-sided one sees (the fitting samples are among
  // the dense points, up to the polyline's chord error).
  EXPECT_GE(a.max_refit_error_px, a.max_sample_error_px - 1e-3);
}

TEST(Deformer, UnmovedHandleKeepsItsNeighbourhood) {
  Document doc = poivron();
  Rig rig = poivron_rig();
  // Put handle 7 exactly on the start point of path 5 and move every other handle.
  const Vec2 anchor = doc.paths[5].points.front();
  rig.handles[7].rest = anchor;
  Fixture f = make(20, false, rig);
  ASSERT_TRUE(f.deformer);
  Rig moved = f.rig;
  for (int i = 0; i < 7; ++i) moved.handles[std::size_t(i)].translate = {20, 10};
  Result<Document> out = f.deformer->deform(handle_transforms(moved));
  ASSERT_TRUE(out.ok());
  // The sample on the handle does not move (its weights are δ); the refitted end point stays
  // within a small fraction of the handle moves.
  const std::vector<Vec2> q = f.deformer->deform_samples(handle_transforms(moved));
  const int s = f.binding->samples.index(5, 0, 0);
  EXPECT_LT(distance(q[std::size_t(s)], anchor), 1e-9);
  EXPECT_LT(distance(out->paths[5].points.front(), anchor), 0.5);
}

TEST(Deformer, ControlPointBindingSkinsControlPointsAndBreaksSmoothness) {
  Fixture samples = make(20);
  Fixture cps = make(20, true);
  ASSERT_TRUE(samples.deformer && cps.deformer);
  EXPECT_TRUE(cps.deformer->stats().at_control_points);
  EXPECT_EQ(cps.deformer->refit(), nullptr);
  const std::vector<Affine2> T = handle_transforms(strong(samples.rig));
  Result<Document> a = samples.deformer->deform(T);
  Result<Document> b = cps.deformer->deform(T);
  ASSERT_TRUE(a.ok() && b.ok());
  // Identity still exact.
  Result<Document> id = cps.deformer->deform(handle_transforms(cps.rig));
  EXPECT_LT(max_distance(*id, cps.doc), 1e-9);
  // The smooth joints: parallel with samples, broken with control points (the paper's Fig. 8).
  const Topology topo = find_topology(samples.doc);
  double worst_samples = 0, worst_cps = 0;
  for (const Joint& j : topo.joints) {
    if (!j.smooth) continue;
    const auto& rp = samples.doc.paths[j.path].points;
    const int v = 3 * j.index;
    if (std::abs(cross(rp[v] - rp[v - 1], rp[v + 1] - rp[v])) > 1e-9) continue;
    auto turn = [&](const Document& d) {
      const auto& p = d.paths[j.path].points;
      const Vec2 x = p[v] - p[v - 1], y = p[v + 1] - p[v];
      return std::abs(std::atan2(cross(x, y), dot(x, y))) * 180 / M_PI;
    };
    worst_samples = std::max(worst_samples, turn(*a));
    worst_cps = std::max(worst_cps, turn(*b));
  }
  const double diff = max_distance(*a, *b);
  std::printf("smooth joints after the same deformation: worst kink %.2g° (samples + refit) vs %.2f° (control points);"
              " control points differ by up to %.2f px\n",
              worst_samples, worst_cps, diff);
  EXPECT_LT(worst_samples, 1e-6);
  EXPECT_GT(worst_cps, 0.5);
  EXPECT_GT(diff, 0.5);
}

TEST(Deformer, BadTransformsAndMismatchedBindingAreRefused) {
  Fixture f = make(10);
  ASSERT_TRUE(f.deformer);
  std::vector<Affine2> T = handle_transforms(f.rig);
  T.pop_back();
  std::vector<Vec2> out;
  Status s = f.deformer->update(T, out);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("7 transforms for 8 handles"), std::string::npos);
  T = handle_transforms(f.rig);
  T[3].b = Complex(NAN, 0);
  s = f.deformer->update(T, out);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("handle 3"), std::string::npos);
  Document other = f.doc;
  other.paths.pop_back();
  Result<Deformer> bad = Deformer::build(other, f.binding);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("another document"), std::string::npos);
  // Transforms so large the result overflows: refused, not written as inf.
  T = handle_transforms(f.rig);
  for (Affine2& t : T) t.a = Complex(1e308, 0);
  Result<Document> huge = f.deformer->deform(T);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message.find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace dcshape
