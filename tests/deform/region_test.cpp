// Regions of interest and pins: the paths outside a rig's region stay bit for bit, the region's
// border junctions keep C0 and their smooth tangents' direction, the affine refit agrees with
// the precomputed map, a pin holds its neighbourhood, and a region's mesh is smaller.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "common/shapes.h"
#include "dcshape/deform/adaptive_refit.h"
#include "dcshape/edit/area_select.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/model/junctions.h"
#include "dcshape/model/selection.h"

namespace dcshape {
namespace {

Document load_region_example(const std::string& name) {
  Result<LoadedDocument> d = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/" + name);
  EXPECT_TRUE(d.ok()) << d.error().message;
  return d ? d->document : Document{};
}

Rig region_rig(const std::string& name) {
  Result<Rig> r = read_rig(std::string(DCSHAPE_DATA_DIR) + "/examples/rigs/" + name);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r ? *r : Rig{};
}

// A region with a smooth border: the connected paths of a smooth junction pair between two
// different paths, less the second path of the pair (so the pair crosses the border).
Selection smooth_border_region(const Document& doc, int* fixed_path) {
  for (const Junction& j : topology_of(doc).junctions)
    for (auto [a, b] : j.smooth_pairs) {
      const int pa = j.ends[std::size_t(a)].path, pb = j.ends[std::size_t(b)].path;
      if (pa == pb) continue;
      Selection region;
      for (int p : connected_paths(doc, {pa}))
        if (p != pb) region.push_back(p);
      *fixed_path = pb;
      return region;
    }
  return {};
}

struct RegionRun {
  Document rest, out;
  Binding binding;
};

RegionRun deform_region(const Document& doc, Rig rig, const Selection& region) {
  RegionRun run;
  run.rest = doc;
  rig.region = region;
  BindOptions o;
  o.mesh.samples_per_segment = 20;
  Result<Binding> b = bind(doc, rig, o);
  EXPECT_TRUE(b.ok()) << b.error().message;
  if (!b) return run;
  auto shared = std::make_shared<const Binding>(*b);
  run.binding = std::move(*b);
  Result<Deformer> d = Deformer::build(doc, shared);
  EXPECT_TRUE(d.ok()) << d.error().message;
  if (!d) return run;
  Result<Document> out = d->deform(handle_transforms(rig));
  EXPECT_TRUE(out.ok()) << out.error().message;
  if (out) run.out = std::move(*out);
  return run;
}

// The facts of issue 22 for one deformation: unselected paths equal to the bit; every border
// end where it was (C0 with the fixed path it meets, to 1e-9); every smooth border pair's free
// handle along its rest direction (1e-9); and the region moved (so the test is not vacuous).
void expect_region_facts(const RegionRun& run, const Selection& region, const char* what) {
  ASSERT_EQ(run.out.paths.size(), run.rest.paths.size()) << what;
  const std::vector<unsigned char> in = region_mask(region, run.rest.paths.size());
  double moved = 0;
  for (std::size_t p = 0; p < run.rest.paths.size(); ++p) {
    const auto& a = run.rest.paths[p].points;
    const auto& b = run.out.paths[p].points;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!in[p]) {
        EXPECT_EQ(std::memcmp(&a[i], &b[i], sizeof(Vec2)), 0) << what << ": path " << p << " point " << i << " moved";
      } else {
        moved = std::max(moved, distance(a[i], b[i]));
      }
    }
  }
  EXPECT_GT(moved, 1.0) << what << ": the region did not move";
  int border_ends = 0, smooth_border = 0;
  for (const Junction& j : topology_of(run.rest).junctions) {
    bool fixed_end = false;
    for (const PathEnd& e : j.ends) fixed_end |= !in[std::size_t(e.path)];
    if (!fixed_end) continue;
    for (const PathEnd& e : j.ends) {
      const Path& r = run.rest.paths[std::size_t(e.path)];
      const Path& d = run.out.paths[std::size_t(e.path)];
      const std::size_t i = e.at_end ? r.points.size() - 1 : 0;
      EXPECT_LE(distance(r.points[i], d.points[i]), 1e-9) << what << ": border end of path " << e.path;
      ++border_ends;
    }
    for (auto [a, b] : j.smooth_pairs) {
      for (int k : {a, b}) {
        const PathEnd& e = j.ends[std::size_t(k)];
        if (!in[std::size_t(e.path)]) continue;
        const Path& r = run.rest.paths[std::size_t(e.path)];
        const Path& d = run.out.paths[std::size_t(e.path)];
        const std::size_t i = e.at_end ? r.points.size() - 1 : 0, h = e.at_end ? i - 1 : 1;
        const Vec2 u0 = r.points[h] - r.points[i], u1 = d.points[h] - d.points[i];
        const Vec2 t0 = (1.0 / norm(u0)) * u0, t1 = (1.0 / norm(u1)) * u1;
        EXPECT_LE(std::fabs(cross(t0, t1)), 1e-9) << what << ": smooth border tangent of path " << e.path;
        EXPECT_GT(dot(t0, t1), 0.0);
        ++smooth_border;
      }
    }
  }
  std::printf("%s: %zu of %zu paths in the region, region moved up to %.1f px, %d border ends, %d smooth border "
              "tangents\n",
              what, region.size(), run.rest.paths.size(), moved, border_ends, smooth_border);
}

Rig strong_points(Rig r) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-25.0, 25.0);
  for (PointHandle& h : r.handles)
    if (!h.pin) h.translate = {u(rng), u(rng)};
  if (r.handles.size() > 1) r.handles[1].rotate_deg = 15;
  return r;
}

TEST(Region, PointHandlesLeaveUnselectedPathsBitForBit) {
  const Document doc = load_region_example("lady_bug.xml");
  int fixed = -1;
  const Selection region = smooth_border_region(doc, &fixed);
  ASSERT_FALSE(region.empty());
  Rig rig;
  for (Vec2 p : {Vec2{150, 150}, Vec2{256, 110}, Vec2{360, 150}, Vec2{400, 260}, Vec2{256, 410}, Vec2{256, 260}})
    rig.handles.push_back(PointHandle{p, {}, 0, 1});
  const RegionRun run = deform_region(doc, strong_points(rig), region);
  expect_region_facts(run, region, "lady_bug, 6 point handles");
}

TEST(Region, CageLeavesUnselectedPathsBitForBit) {
  const Document doc = load_region_example("lady_bug.xml");
  int fixed = -1;
  const Selection region = smooth_border_region(doc, &fixed);
  ASSERT_FALSE(region.empty());
  const RegionRun run = deform_region(doc, region_rig("lady_bug_cage.json"), region);
  expect_region_facts(run, region, "lady_bug, its cage");
}

TEST(Region, PinsAndHandlesLeaveUnselectedPathsBitForBit) {
  const Document doc = load_region_example("poivron.xml");
  int fixed = -1;
  Selection region = smooth_border_region(doc, &fixed);
  if (region.empty()) region = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  Rig rig = region_rig("poivron_points.json");
  PointHandle pin;
  pin.rest = {256, 300};
  pin.pin = true;
  rig.handles.push_back(pin);
  const RegionRun run = deform_region(doc, strong_points(rig), region);
  expect_region_facts(run, region, "poivron, 8 handles and a pin");
}

// The refit with held points, solved from the skinned samples (its affine form, which the
// adaptive refit uses), equals the precomputed map; identity gives back the rest exactly.
TEST(Region, HeldPointsRefitEqualsTheMap) {
  const Document doc = load_region_example("lady_bug.xml");
  int fixed = -1;
  const Selection region = smooth_border_region(doc, &fixed);
  Rig rig = region_rig("lady_bug_cage.json");
  rig.region = region;
  Result<Binding> b = bind(doc, rig, BindOptions{});
  ASSERT_TRUE(b.ok()) << b.error().message;
  auto shared = std::make_shared<const Binding>(std::move(*b));
  Result<Deformer> d = Deformer::build(doc, shared);
  ASSERT_TRUE(d.ok()) << d.error().message;
  const std::vector<Affine2> T = handle_transforms(rig);
  std::vector<Vec2> fast;
  ASSERT_TRUE(d->update(T, fast).ok());
  const std::vector<Vec2> direct = d->refit()->solve(d->deform_samples(T));
  ASSERT_EQ(fast.size(), direct.size());
  double worst = 0;
  for (std::size_t v = 0; v < fast.size(); ++v) worst = std::max(worst, distance(fast[v], direct[v]));
  EXPECT_LT(worst, 1e-9);
  Rig rest = rig;
  rest.cage.target.clear();
  const std::vector<Vec2> still = d->refit()->solve(d->deform_samples(handle_transforms(rest)));
  std::vector<Vec2> points;
  for (const Path& p : doc.paths)
    if (p.segment_count() > 0) points.insert(points.end(), p.points.begin(), p.points.end());
  worst = 0;
  for (std::size_t v = 0; v < points.size(); ++v) worst = std::max(worst, distance(points[v], still[v]));
  EXPECT_LT(worst, 1e-9);
  // The refined refit (--max-refit-error) keeps the same facts.
  AdaptiveRefitOptions ao;
  ao.max_error_px = 0.25;
  Result<Document> refined = deform_adaptive(*d, T, ao);
  ASSERT_TRUE(refined.ok()) << refined.error().message;
  const std::vector<unsigned char> in = region_mask(region, doc.paths.size());
  for (std::size_t p = 0; p < doc.paths.size(); ++p)
    if (!in[p]) EXPECT_EQ(refined->paths[p].points, doc.paths[p].points) << "path " << p;
}

// A pin's neighbourhood moves less than without it: poivron's handles moved, a pin on the curve
// point farthest from them, the largest displacement of the curve samples within 20 px of the
// pin with and without it.
TEST(Region, PinHoldsItsNeighbourhood) {
  const Document doc = load_region_example("poivron.xml");
  Rig rig = strong_points(region_rig("poivron_points.json"));
  Vec2 at{0, 0};
  double farthest = -1;
  for (const Path& p : doc.paths)
    for (int s = 0; s < p.segment_count(); ++s)
      for (int k = 0; k < 8; ++k) {
        const Vec2 q = p.segment(s).eval(k / 8.0);
        if (q.x < 20 || q.y < 20 || q.x > doc.width - 20 || q.y > doc.height - 20) continue;
        double near = 1e300;
        for (const PointHandle& h : rig.handles) near = std::min(near, distance(h.rest, q));
        if (near > farthest) farthest = near, at = q;
      }
  double near_moved[2] = {0, 0};
  for (int with_pin = 0; with_pin < 2; ++with_pin) {
    Rig r = rig;
    if (with_pin) {
      PointHandle pin;
      pin.rest = at;
      pin.pin = true;
      r.handles.push_back(pin);
    }
    Result<Binding> b = bind(doc, r, BindOptions{});
    ASSERT_TRUE(b.ok()) << b.error().message;
    auto shared = std::make_shared<const Binding>(std::move(*b));
    Result<Deformer> d = Deformer::build(doc, shared);
    ASSERT_TRUE(d.ok());
    const std::vector<Vec2> moved = d->deform_samples(handle_transforms(r));
    const SampleMap& sm = shared->samples;
    for (int s = 0; s < sm.size(); ++s)
      if (distance(sm.position[std::size_t(s)], at) < 20.0)
        near_moved[with_pin] = std::max(near_moved[with_pin], distance(sm.position[std::size_t(s)], moved[std::size_t(s)]));
  }
  std::printf("poivron: curve samples within 20 px of (%.0f, %.0f), %.0f px from the nearest handle, move up to %.2f "
              "px without a pin there, %.2f px with\n",
              at.x, at.y, farthest, near_moved[0], near_moved[1]);
  EXPECT_GT(near_moved[0], 1.0);
  EXPECT_LT(near_moved[1], 0.5 * near_moved[0]);
}

TEST(Region, BindingARegionMakesASmallerMesh) {
  const Document doc = load_region_example("lady_bug.xml");
  int fixed = -1;
  const Selection region = smooth_border_region(doc, &fixed);
  Rig rig = region_rig("lady_bug_cage.json");
  BindReport whole_report, region_report;
  Result<Binding> whole = bind(doc, rig, BindOptions{}, &whole_report);
  rig.region = region;
  Result<Binding> part = bind(doc, rig, BindOptions{}, &region_report);
  ASSERT_TRUE(whole.ok() && part.ok());
  EXPECT_LT(region_report.inserted_samples, whole_report.inserted_samples);
  EXPECT_LT(part->mesh.V.rows(), whole->mesh.V.rows());
  EXPECT_EQ(part->region, region);
  EXPECT_NE(part->fingerprint, whole->fingerprint);  // a cached whole binding is not reused
}

TEST(Region, BadRegionIsRefusedNamingTheEntry) {
  const Document doc = load_region_example("poivron.xml");
  Rig rig = region_rig("poivron_points.json");
  rig.region = {0, 3, 500};
  Result<Binding> b = bind(doc, rig, BindOptions{}, nullptr, {}, "rig.json");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().message, "rig.json: region[2]: path 500 does not exist (the document has 38 paths, numbered from 0)");
}

// A binding with a region is saved and read back (the .dcbind cache), and deforms the same.
TEST(Region, BindingWithARegionSurvivesSaveAndLoad) {
  const Document doc = load_region_example("lady_bug.xml");
  Rig rig = region_rig("lady_bug_cage.json");
  const double w = doc.width, h = doc.height;
  rig.region = paths_inside(doc, {{w / 4, h / 4}, {3 * w / 4, h / 4}, {3 * w / 4, 3 * h / 4}, {w / 4, 3 * h / 4}});
  Result<Binding> b = bind(doc, rig, BindOptions{});
  ASSERT_TRUE(b.ok()) << b.error().message;
  const std::string path = ::testing::TempDir() + "/region_binding.dcbind";
  ASSERT_TRUE(save_binding(*b, path).ok());
  Result<Binding> back = load_binding(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->region, rig.region);
  EXPECT_TRUE(back->matches(doc, rig));
  Result<Deformer> d1 = Deformer::build(doc, std::make_shared<const Binding>(std::move(*b)));
  Result<Deformer> d2 = Deformer::build(doc, std::make_shared<const Binding>(std::move(*back)));
  ASSERT_TRUE(d1.ok() && d2.ok());
  Result<Document> o1 = d1->deform(handle_transforms(rig)), o2 = d2->deform(handle_transforms(rig));
  ASSERT_TRUE(o1.ok() && o2.ok());
  EXPECT_LT(testing::max_point_distance(*o1, *o2), 1e-9);
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// How the region's border follows (docs/binding.md): lady_bug's cage leaning right, the region
// the paths inside the middle of the canvas. With anchors (the fixed paths' samples near the
// junctions they share with the region: every handle's weight 0 there) the region's curves
// come to the held junctions smoothly; with the region's samples alone the held ends pull
// against curves that moved far. Anchor vertices carry no handle's weight, and rows sum to at
// most one (the anchors hold the rest).
TEST(Region, AnchorsMakeTheBorderFollowSmoothly) {
  const Document doc = load_region_example("lady_bug.xml");
  Rig rig = region_rig("lady_bug_cage.json");
  const double w = doc.width, h = doc.height;
  rig.region = paths_inside(doc, {{w / 4, h / 4}, {3 * w / 4, h / 4}, {3 * w / 4, 3 * h / 4}, {w / 4, 3 * h / 4}});
  ASSERT_GT(rig.region.size(), 5u);
  double error[2] = {0, 0};
  for (int anchors = 0; anchors < 2; ++anchors) {
    BindOptions o;
    o.mesh.region_anchors = anchors == 1;
    Result<Binding> b = bind(doc, rig, o);
    ASSERT_TRUE(b.ok()) << b.error().message;
    int anchor_vertices = 0;
    for (Eigen::Index v = 0; v < b->mesh.V.rows(); ++v) {
      EXPECT_LE(b->vertex_weights.row(v).sum(), 1.0 + 1e-12);
      if (b->mesh.kind[std::size_t(v)] != VertexKind::kAnchor) continue;
      ++anchor_vertices;
      EXPECT_EQ(b->vertex_weights.row(v).cwiseAbs().maxCoeff(), 0.0) << "anchor vertex " << v;
    }
    EXPECT_EQ(anchor_vertices > 0, anchors == 1);
    auto shared = std::make_shared<const Binding>(std::move(*b));
    Result<Deformer> d = Deformer::build(doc, shared);
    ASSERT_TRUE(d.ok());
    const std::vector<Affine2> T = handle_transforms(rig);
    Result<Document> out = d->deform(T);
    ASSERT_TRUE(out.ok());
    error[anchors] = d->accuracy(*out, T).max_refit_error_px;
  }
  std::printf("lady_bug, cage, middle region: largest refit error %.2f px with anchors, %.2f px with the region's "
              "samples alone\n",
              error[1], error[0]);
  EXPECT_LT(error[1], 2.0);
  EXPECT_GT(error[0], 10.0);
}

}  // namespace
}  // namespace dcshape
