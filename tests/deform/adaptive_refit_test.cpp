// deform_adaptive: the refined refit meets its bound where one cubic per segment does not,
// checked against an oracle of its own (skinned rest points against the result's cubics by
// closest_point), adds segments only where needed, keeps the picture at rest, refuses what it
// cannot refine.
#include "dcshape/deform/adaptive_refit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "dcshape/formats/document_io.h"
#include "dcshape/model/cubic.h"

namespace dcshape {
namespace {

struct AdaptiveFixture {
  Document doc;
  Rig rig;
  std::shared_ptr<const Binding> binding;
  std::unique_ptr<Deformer> deformer;
};

// poivron with a 3 × 3 grid of handles over its canvas (as `rig init --grid 3` places them) and
// the middle one dragged 40 px to the right: the drag bench table1 makes.
AdaptiveFixture adaptive_fixture(bool at_control_points = false) {
  AdaptiveFixture f;
  Result<LoadedDocument> d = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  EXPECT_TRUE(d.ok()) << d.error().message;
  if (!d) return f;
  f.doc = d->document;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      f.rig.handles.push_back(PointHandle{{f.doc.width * (i + 0.5) / 3.0, f.doc.height * (j + 0.5) / 3.0}, {}, 0, 1});
  BindOptions o;
  o.mesh.at_control_points = at_control_points;
  Result<Binding> b = bind(f.doc, f.rig, o);
  EXPECT_TRUE(b.ok()) << b.error().message;
  if (!b) return f;
  f.binding = std::make_shared<const Binding>(std::move(*b));
  Result<Deformer> def = Deformer::build(f.doc, f.binding);
  EXPECT_TRUE(def.ok()) << def.error().message;
  if (def) f.deformer = std::make_unique<Deformer>(std::move(*def));
  return f;
}

std::vector<Affine2> dragged_middle(const AdaptiveFixture& f, Vec2 by) {
  Rig moved = f.rig;
  moved.handles[4].translate = by;
  return handle_transforms(moved);
}

// The oracle: every rest point at t = k/40 of every segment, skinned, is within `bound` of the
// same path's curves in `out` (any of its segments: splitting renumbers them).
double worst_skinned_point_distance(const AdaptiveFixture& f, const Document& out, const std::vector<Affine2>& T) {
  const PointSkinner skinner(*f.binding);
  double worst = 0;
  for (std::size_t p = 0; p < f.doc.paths.size(); ++p) {
    const Path& rest = f.doc.paths[p];
    const Path& moved = out.paths[p];
    int hint = -1;
    for (int s = 0; s < rest.segment_count(); ++s) {
      const Cubic c = rest.segment(s);
      for (int k = 0; k <= 40; ++k) {
        const Vec2 q = skinner.skin(c.eval(k / 40.0), T, &hint);
        double nearest = 1e300;
        for (int t = 0; t < moved.segment_count(); ++t)
          nearest = std::min(nearest, closest_point(moved.segment(t), q).distance);
        worst = std::max(worst, nearest);
      }
    }
  }
  return worst;
}

TEST(AdaptiveRefit, MeetsTheBoundThatOneCubicPerSegmentMisses) {
  AdaptiveFixture f = adaptive_fixture();
  ASSERT_TRUE(f.deformer);
  const std::vector<Affine2> T = dragged_middle(f, {40, 0});
  Result<Document> plain = f.deformer->deform(T);
  ASSERT_TRUE(plain.ok());
  const double plain_error = f.deformer->accuracy(*plain, T).max_refit_error_px;

  AdaptiveRefitOptions opt;
  opt.max_error_px = 0.25;
  AdaptiveRefitReport report;
  Result<Document> refined = deform_adaptive(*f.deformer, T, opt, &report);
  ASSERT_TRUE(refined.ok()) << refined.error().message;
  std::printf("poivron, middle of 9 handles dragged 40 px: %.3f px with %d segments → %.3f px with %d (%d rounds)\n",
              plain_error, report.segments_before, report.accuracy.max_refit_error_px, report.segments_after,
              report.rounds);
  EXPECT_GT(plain_error, opt.max_error_px);  // else this test shows nothing
  EXPECT_TRUE(report.bound_met);
  EXPECT_LE(report.accuracy.max_refit_error_px, opt.max_error_px);
  EXPECT_EQ(report.segments_before, f.doc.segment_count());
  EXPECT_EQ(report.segments_after, refined->segment_count());
  EXPECT_GT(report.segments_after, report.segments_before);
  EXPECT_LE(report.segments_after, report.segments_before * 5 / 4);  // only where needed
  ASSERT_EQ(refined->paths.size(), f.doc.paths.size());
  ASSERT_EQ(report.accuracy.per_segment.size(), std::size_t(refined->segment_count()));

  // The oracle, independent of the accuracy measure: skinned rest points lie on the result's
  // curves within the bound (and not on the plain refit's).
  const double oracle_refined = worst_skinned_point_distance(f, *refined, T);
  const double oracle_plain = worst_skinned_point_distance(f, *plain, T);
  std::printf("skinned rest points to the curves: %.3f px refined, %.3f px plain\n", oracle_refined, oracle_plain);
  EXPECT_LE(oracle_refined, opt.max_error_px + 1e-6);
  EXPECT_GT(oracle_plain, oracle_refined);

  // Every colour stop still lies on its path, and no path lost one.
  for (std::size_t p = 0; p < f.doc.paths.size(); ++p) {
    const Path& a = refined->paths[p];
    EXPECT_GE(a.left.size(), f.doc.paths[p].left.size());
    EXPECT_GE(a.right.size(), f.doc.paths[p].right.size());
    for (const ColorStop& s : a.left) EXPECT_LE(s.u, a.segment_count() + 1e-9);
    for (const ColorStop& s : a.right) EXPECT_LE(s.u, a.segment_count() + 1e-9);
  }
}

TEST(AdaptiveRefit, AtRestAndForARigidMotionNothingIsSplit) {
  AdaptiveFixture f = adaptive_fixture();
  ASSERT_TRUE(f.deformer);
  AdaptiveRefitReport report;
  Result<Document> same = deform_adaptive(*f.deformer, handle_transforms(f.rig), {}, &report);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(report.rounds, 0);
  EXPECT_EQ(same->segment_count(), f.doc.segment_count());
  EXPECT_LT(report.accuracy.max_refit_error_px, 1e-6);

  Rig shifted = f.rig;
  for (PointHandle& h : shifted.handles) h.translate = {12.5, -7};
  Result<Document> moved = deform_adaptive(*f.deformer, handle_transforms(shifted), {}, &report);
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(report.rounds, 0);
  EXPECT_EQ(moved->segment_count(), f.doc.segment_count());
}

TEST(AdaptiveRefit, RefusesABadBoundAndAControlPointBinding) {
  AdaptiveFixture f = adaptive_fixture();
  ASSERT_TRUE(f.deformer);
  AdaptiveRefitOptions bad;
  bad.max_error_px = 0;
  Result<Document> r = deform_adaptive(*f.deformer, handle_transforms(f.rig), bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("positive number of pixels"), std::string::npos) << r.error().message;

  AdaptiveFixture cps = adaptive_fixture(true);
  ASSERT_TRUE(cps.deformer);
  r = deform_adaptive(*cps.deformer, handle_transforms(cps.rig));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("control points"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace dcshape
