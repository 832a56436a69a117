// Local editing: the oracles of each kind of drag, on a scene built in code and on random
// drags over the bundled poivron.
#include "dcshape/edit/local_edit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "edit/edit_test_util.h"

namespace dcshape {
namespace {

using testing::edit_scene;
using testing::load_example;
using testing::opposition;

using PointSet = std::set<std::pair<int, int>>;  // (path, point index)

PointSet changed_points(const Document& a, const Document& b) {
  PointSet s;
  for (std::size_t p = 0; p < a.paths.size(); ++p)
    for (std::size_t i = 0; i < a.paths[p].points.size(); ++i)
      if (!(a.paths[p].points[i] == b.paths[p].points[i])) s.insert({int(p), int(i)});
  return s;
}

Vec2 pt(const Document& d, int p, int i) { return d.paths[std::size_t(p)].points[std::size_t(i)]; }

TEST(LocalEdit, PaperModeMovesExactlyThePickedControlPoint) {
  Document doc = edit_scene();
  const Document before = doc;
  const Picker picker(doc);
  const Pick p = picker.pick(doc, {125, 253}, {EditMode::kPaper, 8.0});
  ASSERT_EQ(p.kind, PickKind::kSimulationPoint);
  const Vec2 delta{7.25, -3.5};
  apply_drag(doc, picker, p, delta);
  EXPECT_EQ(changed_points(before, doc), (PointSet{{3, 1}}));
  EXPECT_EQ(pt(doc, 3, 1), pt(before, 3, 1) + delta);
  // Everything but the points is untouched too.
  Document restored = doc;
  restored.paths[3].points[1] = before.paths[3].points[1];
  EXPECT_EQ(restored, before);
}

TEST(LocalEdit, FollowModePutsTheCurvePointUnderTheCursor) {
  Document doc = edit_scene();
  const Picker picker(doc);
  for (Vec2 q : {Vec2{170, 252}, Vec2{60, 72}, Vec2{290, 52}, Vec2{140, 128}}) {
    Document d = doc;
    const Pick p = picker.pick(d, q);
    ASSERT_EQ(p.kind, PickKind::kCurvePoint) << q.x;
    ASSERT_GT(p.t, kFollowMinT);
    ASSERT_LT(p.t, 1 - kFollowMinT);
    const Vec2 cursor = q + Vec2{-13.5, 21.0};
    DragSession drag(d, picker, p, q);
    drag.move(d, cursor);
    const Vec2 now = d.paths[std::size_t(p.path)].segment(p.segment).eval(p.t);
    EXPECT_LT(distance(now, p.position + (cursor - q)), 1e-9) << q.x;
    // Only c2 and c3 of that segment, and smooth neighbours, change.
    for (auto [path, i] : changed_points(doc, d)) {
      if (path == p.path && (i == 3 * p.segment + 1 || i == 3 * p.segment + 2)) continue;
      EXPECT_TRUE(i % 3 != 0) << "an endpoint moved";
    }
  }
}

TEST(LocalEdit, FollowModeNearAnEndUsesTheClampedParameter) {
  Document doc = edit_scene();
  const Picker picker(doc);
  const Pick p = picker.pick(doc, {23, 251}, {EditMode::kFollow, 2.0});  // t = 0.01
  ASSERT_EQ(p.kind, PickKind::kCurvePoint);
  const Vec2 before = doc.paths[3].segment(0).eval(kFollowMinT);
  apply_drag(doc, picker, p, {0, 10});
  EXPECT_LT(distance(doc.paths[3].segment(0).eval(kFollowMinT), before + Vec2{0, 10}), 1e-9);
  EXPECT_EQ(doc.paths[3].points[0], (Vec2{20, 250}));
}

// C0 and the angles at a dragged joint or junction: every end moved by the drag, every handle
// with it.
TEST(LocalEdit, JunctionDragKeepsC0AndAngles) {
  Document doc = edit_scene();
  const Document before = doc;
  const Picker picker(doc);
  const Pick p = picker.pick(doc, {251, 49});
  ASSERT_EQ(p.kind, PickKind::kJunction);
  const Vec2 delta{-31.5, 17.125};
  apply_drag(doc, picker, p, delta);
  const Vec2 c0 = pt(doc, 0, 9);
  EXPECT_LT(distance(c0, pt(before, 0, 9) + delta), 1e-9);
  EXPECT_LT(distance(pt(doc, 1, 0), c0), 1e-9);
  EXPECT_LT(distance(pt(doc, 2, 0), c0), 1e-9);
  const Vec2 t0 = pt(doc, 0, 8) - c0, t1 = pt(doc, 1, 1) - pt(doc, 1, 0), t2 = pt(doc, 2, 1) - pt(doc, 2, 0);
  const Vec2 b0 = pt(before, 0, 8) - pt(before, 0, 9), b1 = pt(before, 1, 1) - pt(before, 1, 0),
             b2 = pt(before, 2, 1) - pt(before, 2, 0);
  EXPECT_NEAR(testing::angle_between(t0, t1), testing::angle_between(b0, b1), 1e-9);
  EXPECT_NEAR(testing::angle_between(t0, t2), testing::angle_between(b0, b2), 1e-9);
  EXPECT_EQ(changed_points(before, doc), (PointSet{{0, 8}, {0, 9}, {1, 0}, {1, 1}, {2, 0}, {2, 1}}));
}

TEST(LocalEdit, JointDragKeepsC0AndAngle) {
  for (Vec2 q : {Vec2{101, 101}, Vec2{181, 99}}) {  // the smooth and the corner joint of path 0
    Document doc = edit_scene();
    const Document before = doc;
    const Picker picker(doc);
    const Pick p = picker.pick(doc, q);
    ASSERT_EQ(p.kind, PickKind::kJoint);
    const Vec2 delta{12.0, -9.75};
    apply_drag(doc, picker, p, delta);
    const int k = p.point;
    EXPECT_LT(distance(pt(doc, 0, k), pt(before, 0, k) + delta), 1e-9);
    const double a_before = testing::angle_between(pt(before, 0, k - 1) - pt(before, 0, k),
                                                   pt(before, 0, k + 1) - pt(before, 0, k));
    const double a_after =
        testing::angle_between(pt(doc, 0, k - 1) - pt(doc, 0, k), pt(doc, 0, k + 1) - pt(doc, 0, k));
    EXPECT_NEAR(a_after, a_before, 1e-9);
    EXPECT_EQ(changed_points(before, doc), (PointSet{{0, k - 1}, {0, k}, {0, k + 1}}));
  }
}

TEST(LocalEdit, SmoothNeighboursStaySmoothCornersStayCorners) {
  // Paper-mode drag of c2 of path 0 segment 1 (next to the smooth joint at point 3): point 2
  // turns; c3 of segment 1 (next to the corner at point 6): point 7 stays.
  for (int which : {1, 2}) {
    Document doc = edit_scene();
    const Document before = doc;
    const Picker picker(doc);
    const Cubic seg = doc.paths[0].segment(1);
    const Vec2 q = seg.eval(which / 3.0);
    const Pick p = picker.pick(doc, q, {EditMode::kPaper, 1.0});
    ASSERT_EQ(p.kind, PickKind::kSimulationPoint);
    ASSERT_EQ(p.point, 3 + which);
    apply_drag(doc, picker, p, {15, -4});
    if (which == 1) {
      EXPECT_LT(opposition(pt(doc, 0, 2) - pt(doc, 0, 3), pt(doc, 0, 4) - pt(doc, 0, 3)), 1e-9);
      EXPECT_NEAR(distance(pt(doc, 0, 2), pt(doc, 0, 3)), distance(pt(before, 0, 2), pt(before, 0, 3)), 1e-9);
      EXPECT_EQ(changed_points(before, doc), (PointSet{{0, 2}, {0, 4}}));
    } else {
      EXPECT_EQ(changed_points(before, doc), (PointSet{{0, 5}}));  // corner: point 7 untouched
    }
  }
  // Follow mode on path 0's last segment: the smooth pair across the junction (path 1's c2)
  // turns; path 2 (a corner there) does not; the corner joint at point 6 keeps point 5.
  Document doc = edit_scene();
  const Document before = doc;
  const Picker picker(doc);
  const Vec2 q = doc.paths[0].segment(2).eval(0.5);
  const Pick p = picker.pick(doc, q, {EditMode::kFollow, 1.0});
  ASSERT_EQ(p.kind, PickKind::kCurvePoint);
  apply_drag(doc, picker, p, {-6, 11});
  EXPECT_LT(opposition(pt(doc, 0, 8) - pt(doc, 0, 9), pt(doc, 1, 1) - pt(doc, 1, 0)), 1e-9);
  EXPECT_NEAR(distance(pt(doc, 1, 1), pt(doc, 1, 0)), distance(pt(before, 1, 1), pt(before, 1, 0)), 1e-9);
  EXPECT_EQ(changed_points(before, doc), (PointSet{{0, 7}, {0, 8}, {1, 1}}));
  // Asked to break it: only the segment's own handles move.
  Document broken = before;
  apply_drag(broken, picker, p, {-6, 11}, DragOptions{.keep_smooth = false});
  EXPECT_EQ(changed_points(before, broken), (PointSet{{0, 7}, {0, 8}}));
}

TEST(LocalEdit, ManyMovesGiveTheSameDocumentAsOne) {
  Document a = load_example("poivron.xml");
  Document b = a;
  const Picker picker(a);
  for (Vec2 q : {Vec2{200, 200}, Vec2{180, 300}}) {
    for (EditMode mode : {EditMode::kFollow, EditMode::kPaper}) {
      const Pick p = picker.pick(a, q, {mode, 30.0});
      ASSERT_TRUE(p.found());
      DragSession da(a, picker, p, q), db(b, picker, p, q);
      for (int i = 1; i <= 50; ++i) da.move(a, q + Vec2{0.37 * i, -0.21 * i * i / 10.0});
      da.move(a, q + Vec2{3.3, 41.7});
      db.move(b, q + Vec2{3.3, 41.7});
      EXPECT_EQ(a, b);
      da.cancel(a);
      db.cancel(b);
    }
  }
  EXPECT_EQ(a, load_example("poivron.xml"));
}

// Random drags over poivron, each checked against the oracle of what it picked.
TEST(LocalEdit, RandomDragsOnPoivronMeetTheirOracles) {
  const Document original = load_example("poivron.xml");
  const Picker picker(original);
  const Topology& topo = picker.topology();
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> ux(0, original.width), uy(0, original.height), ud(-25, 25);
  int checked[6] = {};
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec2 q{ux(rng), uy(rng)}, delta{ud(rng), ud(rng)};
    const EditMode mode = trial % 2 ? EditMode::kPaper : EditMode::kFollow;
    const Pick p = picker.pick(original, q, {mode, 8.0});
    if (!p.found()) continue;
    ++checked[int(p.kind)];
    Document doc = original;
    apply_drag(doc, picker, p, delta);
    const PointSet changed = changed_points(original, doc);
    if (p.is_endpoint()) {
      // Every end of the junction (or the joint) moved by delta, with its handles: C0 kept
      // and every angle between the handles there kept.
      std::vector<std::pair<int, int>> ends;  // (path, point index), handle next to it
      std::vector<int> handles;
      if (p.kind == PickKind::kJunction) {
        for (const PathEnd& e : topo.junctions[std::size_t(p.junction)].ends) {
          const int last = 3 * original.paths[std::size_t(e.path)].segment_count();
          ends.push_back({e.path, e.at_end ? last : 0});
          handles.push_back(e.at_end ? last - 1 : 1);
        }
      } else if (p.kind == PickKind::kJoint) {
        ends = {{p.path, p.point}, {p.path, p.point}};
        handles = {p.point - 1, p.point + 1};
      } else {
        ends = {{p.path, p.point}};
        handles = {p.point == 0 ? 1 : p.point - 1};
      }
      for (std::size_t i = 0; i < ends.size(); ++i) {
        const auto [path, k] = ends[i];
        EXPECT_LT(distance(pt(doc, path, k), pt(original, path, k) + delta), 1e-9);
        for (std::size_t j = 0; j < i; ++j) {
          const auto [path2, k2] = ends[j];
          EXPECT_NEAR(distance(pt(doc, path, k), pt(doc, path2, k2)),
                      distance(pt(original, path, k), pt(original, path2, k2)), 1e-9);
          const double before = testing::angle_between(pt(original, path, handles[i]) - pt(original, path, k),
                                                       pt(original, path2, handles[j]) - pt(original, path2, k2));
          const double after = testing::angle_between(pt(doc, path, handles[i]) - pt(doc, path, k),
                                                      pt(doc, path2, handles[j]) - pt(doc, path2, k2));
          if (norm(pt(original, path, handles[i]) - pt(original, path, k)) > 1e-6 &&
              norm(pt(original, path2, handles[j]) - pt(original, path2, k2)) > 1e-6)
            EXPECT_NEAR(std::remainder(after - before, 2 * std::numbers::pi), 0.0, 1e-9);
        }
      }
      EXPECT_LE(changed.size(), 2 * ends.size() + (p.kind == PickKind::kJoint ? -1 : 0));
      continue;
    }
    if (p.kind == PickKind::kSimulationPoint) {
      EXPECT_EQ(pt(doc, p.path, p.point), pt(original, p.path, p.point) + delta);
    } else if (p.t >= kFollowMinT && p.t <= 1 - kFollowMinT) {
      const Vec2 now = doc.paths[std::size_t(p.path)].segment(p.segment).eval(p.t);
      EXPECT_LT(distance(now, p.position + delta), 1e-9);
    }
    // The segment's own ends never move; a neighbour handle moves only across a smooth joint
    // or smooth junction pair, and then ends up exactly opposite.
    const int s = p.segment;
    for (auto [path, i] : changed) {
      if (path == p.path && (i == 3 * s + 1 || i == 3 * s + 2)) continue;
      ASSERT_NE(i % 3, 0);
    }
    const Path& before_path = original.paths[std::size_t(p.path)];
    const int m = before_path.segment_count();
    for (int end = 0; end < 2; ++end) {
      const int k = s + end, own = end == 0 ? 3 * s + 1 : 3 * s + 2;
      if (pt(doc, p.path, own) == pt(original, p.path, own)) continue;
      const Vec2 pivot = pt(doc, p.path, 3 * k);
      if (k > 0 && k < m) {
        const int other = end == 0 ? 3 * k - 1 : 3 * k + 1;
        const bool smooth = std::any_of(topo.joints.begin(), topo.joints.end(), [&](const Joint& j) {
          return j.path == p.path && j.index == k && j.smooth;
        });
        if (smooth && norm(pt(doc, p.path, other) - pivot) > 1e-6)
          EXPECT_LT(opposition(pt(doc, p.path, own) - pivot, pt(doc, p.path, other) - pivot), 1e-9);
        if (!smooth) EXPECT_EQ(pt(doc, p.path, other), pt(original, p.path, other));
      }
    }
  }
  for (int k = 1; k < 6; ++k) EXPECT_GT(checked[k], 0) << to_string(PickKind(k));
}

TEST(LocalEditor, OneDragIsOneStepAndUndoRestoresBitForBit) {
  Document doc = load_example("poivron.xml");
  const Document original = doc;
  History history;
  LocalEditor::Options options;
  options.pick.radius = 12.0;
  LocalEditor editor(doc, history, options);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0, doc.width), uy(0, doc.height), ud(-4, 4);
  int drags = 0;
  while (drags < 12) {
    const Vec2 q{ux(rng), uy(rng)};
    options.pick.mode = drags % 3 == 2 ? EditMode::kPaper : EditMode::kFollow;
    editor.set_options(options);
    if (!editor.begin_drag(q).found()) {
      EXPECT_FALSE(editor.dragging());
      continue;
    }
    Vec2 c = q;
    for (int i = 0; i < 10; ++i) editor.move_drag(c += Vec2{ud(rng), ud(rng)});
    EXPECT_TRUE(editor.end_drag());
    ++drags;
  }
  EXPECT_EQ(history.undo_count(), 12u);
  EXPECT_EQ(history.undo_label(), "drag");
  const Document edited = doc;
  EXPECT_NE(edited, original);
  while (editor.undo()) {
  }
  EXPECT_EQ(doc, original);
  EXPECT_EQ(history.redo_count(), 12u);
  while (editor.redo()) {
  }
  EXPECT_EQ(doc, edited);
  // A click without a move records nothing; a cancelled drag leaves no trace.
  ASSERT_TRUE(editor.begin_drag(doc.paths[0].segment(0).eval(0.5)).found());
  EXPECT_FALSE(editor.end_drag());
  ASSERT_TRUE(editor.begin_drag(doc.paths[0].segment(0).eval(0.5)).found());
  editor.move_drag({300, 300});
  editor.cancel_drag();
  EXPECT_EQ(doc, edited);
  EXPECT_EQ(history.undo_count(), 12u);
}

}  // namespace
}  // namespace dcshape
