// Picking: endpoint priority, misses, simulation points, the grid against the brute force.
#include "dcshape/edit/picking.h"
#include "dcshape/edit/area_select.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>

#include "edit/edit_test_util.h"

namespace dcshape {
namespace {

using testing::edit_scene;
using testing::load_example;

TEST(Picking, WhatIsUnderTheCursorWinsAnEndOnlyWhenNearerOrWithinItsRadius) {
  const Document doc = edit_scene();
  const Picker picker(doc);
  // 1 px from path 3's curve, 3.2 px from its free start: the curve under the cursor wins (an
  // end wins only when it is at least as near, or within the 3 px end radius).
  Pick p = picker.pick(doc, {23, 251});
  EXPECT_EQ(p.kind, PickKind::kCurvePoint);
  EXPECT_EQ(p.path, 3);
  EXPECT_NEAR(p.t, 0.01, 1e-12);
  EXPECT_NEAR(p.distance, 1.0, 1e-12);
  // A larger end radius: the end.
  PickOptions wide;
  wide.end_radius = 4.0;
  p = picker.pick(doc, {23, 251}, wide);
  EXPECT_EQ(p.kind, PickKind::kPathEnd);
  EXPECT_EQ(p.path, 3);
  EXPECT_EQ(p.point, 0);
  EXPECT_EQ(p.segment, 0);
  EXPECT_EQ(p.t, 0.0);
  // Exactly on the curve, the end of the same path 7.8 px away: the curve point (the end
  // used to win anywhere within the pick radius).
  p = picker.pick(doc, {27.8, 250});
  EXPECT_EQ(p.kind, PickKind::kCurvePoint);
  EXPECT_NEAR(p.distance, 0.0, 1e-12);
  // Beyond the curve's end the end is the nearest point of both: it wins.
  p = picker.pick(doc, {15, 250});
  EXPECT_EQ(p.kind, PickKind::kPathEnd);
  // Near the joint of path 0 at 100,100, within the end radius: the joint.
  p = picker.pick(doc, {101.5, 101});
  EXPECT_EQ(p.kind, PickKind::kJoint);
  EXPECT_EQ(p.path, 0);
  EXPECT_EQ(p.point, 3);
  EXPECT_EQ(p.segment, 1);
  // Near the 3-end junction at 250,50 (2.8 px): reported on the lowest (path, segment, point).
  p = picker.pick(doc, {252, 52});
  EXPECT_EQ(p.kind, PickKind::kJunction);
  EXPECT_EQ(p.path, 0);
  EXPECT_EQ(p.point, 9);
  EXPECT_EQ(p.segment, 2);
  EXPECT_EQ(p.t, 1.0);
  ASSERT_GE(p.junction, 0);
  EXPECT_EQ(picker.topology().junctions[static_cast<std::size_t>(p.junction)].ends.size(), 3u);
  // The same click in paper mode: the junction is nearer than any simulation point.
  EXPECT_EQ(picker.pick(doc, {252, 52}, {EditMode::kPaper, 8.0}).kind, PickKind::kJunction);
  // A smaller radius than the distance to the end: the curve point.
  p = picker.pick(doc, {23, 251}, {EditMode::kFollow, 2.0});
  EXPECT_EQ(p.kind, PickKind::kCurvePoint);
  EXPECT_EQ(p.path, 3);
}

TEST(Picking, NothingWithinRadius) {
  const Document doc = edit_scene();
  const Picker picker(doc);
  const Pick p = picker.pick(doc, {200, 200});  // 50 px from path 3, far from the rest
  EXPECT_FALSE(p.found());
  EXPECT_EQ(p.kind, PickKind::kNothing);
  EXPECT_EQ(p.path, -1);
  EXPECT_FALSE(picker.pick(doc, {1e6, -1e6}).found());    // far outside the grid
  EXPECT_TRUE(picker.pick(doc, {200, 200}, {EditMode::kFollow, 60.0}).found());
  EXPECT_FALSE(Picker().pick(doc, {20, 250}).found());  // an empty picker picks nothing
}

TEST(Picking, PaperModePicksTheNearestSimulationPoint) {
  const Document doc = edit_scene();
  const Picker picker(doc);
  const PickOptions paper{EditMode::kPaper, 8.0};
  // Path 3 is the line y = 250 from x = 20 to 320: s1 at x = 120, s2 at x = 220.
  Pick p = picker.pick(doc, {125, 253}, paper);
  EXPECT_EQ(p.kind, PickKind::kSimulationPoint);
  EXPECT_EQ(p.path, 3);
  EXPECT_EQ(p.point, 1);
  EXPECT_EQ(p.t, 1.0 / 3.0);
  p = picker.pick(doc, {216, 247}, paper);
  EXPECT_EQ(p.point, 2);
  EXPECT_EQ(p.t, 2.0 / 3.0);
  // On the curve but more than 8 px from either simulation point: nothing in paper mode.
  EXPECT_FALSE(picker.pick(doc, {170, 250}, paper).found());
  EXPECT_EQ(picker.pick(doc, {170, 250}).kind, PickKind::kCurvePoint);
}

void expect_same(const Pick& a, const Pick& b, Vec2 q) {
  EXPECT_EQ(a.kind, b.kind) << q.x << "," << q.y;
  EXPECT_EQ(a.path, b.path) << q.x << "," << q.y;
  EXPECT_EQ(a.segment, b.segment) << q.x << "," << q.y;
  EXPECT_EQ(a.point, b.point) << q.x << "," << q.y;
  EXPECT_EQ(a.t, b.t) << q.x << "," << q.y;
  EXPECT_EQ(a.distance, b.distance) << q.x << "," << q.y;
  EXPECT_EQ(a.junction, b.junction) << q.x << "," << q.y;
}

// The grid against testing every segment, on random clicks over each file's canvas (and a
// margin beyond it), in both modes and at two radii.
void check_against_brute_force(const std::string& file, int queries) {
  const Document doc = load_example(file);
  ASSERT_FALSE(doc.paths.empty());
  const Picker picker(doc);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ux(-20.0, doc.width + 20.0), uy(-20.0, doc.height + 20.0);
  int found = 0, ends = 0;
  for (int i = 0; i < queries; ++i) {
    const Vec2 q{ux(rng), uy(rng)};
    for (EditMode mode : {EditMode::kFollow, EditMode::kPaper}) {
      for (double radius : {8.0, 30.0}) {
        const PickOptions o{mode, radius};
        const Pick g = picker.pick(doc, q, o);
        expect_same(g, pick_brute_force(doc, picker.end_junctions(), q, o), q);
        found += g.found();
        ends += g.is_endpoint();
      }
    }
  }
  EXPECT_GT(found, queries);  // the test exercises hits, not only misses
  EXPECT_GT(ends, 0);
}

TEST(Picking, GridAgreesWithBruteForceOnPoivron) { check_against_brute_force("poivron.xml", 500); }
TEST(Picking, GridAgreesWithBruteForceOnRoses) { check_against_brute_force("roses.xml", 150); }

TEST(Picking, TimingOnRoses) {
  const Document doc = load_example("roses.xml");
  ASSERT_EQ(doc.segment_count(), 4437);
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  const Picker picker(doc);
  const double build_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, doc.width), uy(0.0, doc.height);
  std::vector<Vec2> qs(2000);
  for (Vec2& q : qs) q = {ux(rng), uy(rng)};
  int found = 0;
  double ms[2] = {};
  for (EditMode mode : {EditMode::kFollow, EditMode::kPaper}) {
    t0 = clock::now();
    for (Vec2 q : qs) found += picker.pick(doc, q, {mode, 8.0}).found();
    ms[mode == EditMode::kPaper] = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  }
  t0 = clock::now();
  for (int i = 0; i < 20; ++i) found += pick_brute_force(doc, picker.end_junctions(), qs[i]).found();
  const double brute_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count() / 20;
  std::printf("[ timing ] roses (4437 segments): index build %.2f ms; pick %.2f us (follow), %.2f us "
              "(paper) per click, radius 8; brute force %.2f ms per click (follow)\n",
              build_ms, 1000.0 * ms[0] / qs.size(), 1000.0 * ms[1] / qs.size(), brute_ms);
  EXPECT_GT(found, 0);
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Area selection: a path is selected when it lies wholly inside the box or lasso.
TEST(AreaSelect, PathsWhollyInsideABoxOrALasso) {
  Document d;
  d.width = d.height = 100;
  Path a, b;
  a.points = {{10, 10}, {20, 10}, {30, 10}, {40, 10}};   // a straight path at y = 10
  b.points = {{10, 50}, {30, 80}, {50, 80}, {70, 50}};   // bulges down to y = 72.5
  d.paths = {a, b, Path{}};
  const std::vector<Vec2> box{{0, 0}, {100, 0}, {100, 60}, {0, 60}};
  EXPECT_EQ(paths_inside(d, box), Selection{0});  // b's ends are inside, its bulge is not
  const std::vector<Vec2> big{{0, 0}, {100, 0}, {100, 75}, {0, 75}};
  EXPECT_EQ(paths_inside(d, big), (Selection{0, 1}));
  // A lasso (a triangle) around b alone; the even-odd rule, either orientation.
  const std::vector<Vec2> lasso{{0, 45}, {80, 45}, {40, 100}};
  EXPECT_EQ(paths_inside(d, lasso), Selection{1});
  EXPECT_EQ(paths_inside(d, {lasso.rbegin(), lasso.rend()}), Selection{1});
  EXPECT_TRUE(paths_inside(d, {{0, 0}, {100, 100}}).empty());
}

}  // namespace
}  // namespace dcshape
