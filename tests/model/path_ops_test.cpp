// Authoring operations (model/path_ops.h): each keeps the picture where it should (a reversal
// changes nothing seen, a split then a merge gives the curve back within the stated fit error),
// keeps the junction structure true to the geometry (check_structure), and refuses bad
// arguments naming the operation, changing nothing.
#include "dcshape/model/path_ops.h"

#include <gtest/gtest.h>

#include "dcshape/formats/document_io.h"
#include "dcshape/model/junctions.h"
#include "dcshape/model/segment_split.h"

namespace dcshape {
namespace {

// Path 0: three segments (a smooth joint at 1, a corner at 2) with stops on both sides, a step
// and blur; path 1 starts at path 0's end; path 2 is a closed triangle.
Document scene() {
  Document d;
  d.width = d.height = 200;
  Path p;
  p.points = {{10, 10}, {40, 0}, {60, 50}, {80, 60}, {100, 70}, {120, 40}, {140, 90}, {150, 120}, {170, 130}, {190, 180}};
  p.left = {{0.3, {255, 0, 0}}, {1.6, {0, 255, 0}}, {2.2, {0, 0, 255}}, {2.2, {10, 20, 30}}, {2.9, {200, 200, 0}}};
  p.right = {{0.0, {5, 5, 5}}, {3.0, {250, 250, 250}}};
  p.blur = {{0.5, 1.0}, {2.5, 4.0}};
  p.left_neumann = true;
  Path q;
  q.points = {{190, 180}, {195, 190}, {198, 195}, {199, 199}};
  q.left = q.right = {{0.0, {1, 2, 3}}};
  Path tri;
  tri.points = {{20, 150}, {30, 150}, {40, 150}, {50, 150}, {45, 160}, {40, 170}, {35, 180}, {30, 170}, {25, 160}, {20, 150}};
  tri.left = {{0.0, {9, 9, 9}}};
  tri.right = {{0.0, {90, 90, 90}}};
  d.paths = {p, q, tri};
  d.junctions = structure_of(find_topology(d));
  return d;
}

void expect_near(Rgb a, Rgb b, const std::string& where) {
  EXPECT_NEAR(a.r, b.r, 1e-9) << where;
  EXPECT_NEAR(a.g, b.g, 1e-9) << where;
  EXPECT_NEAR(a.b, b.b, 1e-9) << where;
}

void expect_valid(const Document& d) {
  ASSERT_TRUE(d.junctions.has_value());
  const Status ok = check_structure(d, *d.junctions, 1e-6);
  EXPECT_TRUE(ok) << ok.error().message;
}

TEST(PathOps, ReverseChangesNothingSeenAndTwiceIsTheIdentity) {
  const Document d0 = scene();
  Document d = d0;
  ASSERT_TRUE(reverse_path(d, 0));
  expect_valid(d);
  const Path& a = d0.paths[0];
  const Path& b = d.paths[0];
  const int m = a.segment_count();
  for (double u = 0; u <= m; u += 0.05) {
    const Vec2 pa = a.eval(u), pb = b.eval(m - u);
    EXPECT_NEAR(pa.x, pb.x, 1e-9) << u;
    EXPECT_NEAR(pa.y, pb.y, 1e-9) << u;
    // The left side seen going the other way is the right side.
    if (std::fabs(u - 2.2) > 1e-9) {
      expect_near(b.right_color(m - u), a.left_color(u), "u = " + std::to_string(u));
      expect_near(b.left_color(m - u), a.right_color(u), "u = " + std::to_string(u));
    }
    EXPECT_NEAR(b.blur_at(m - u), a.blur_at(u), 1e-12) << u;
  }
  // The step at u = 2.2: red-side and blue-side values on either side swap places.
  expect_near(b.right_color(m - 2.2 + 1e-12), a.left_color(2.2 - 1e-12), "before the step");
  expect_near(b.right_color(m - 2.2 - 1e-12), a.left_color(2.2 + 1e-12), "after the step");
  EXPECT_TRUE(b.right_neumann);
  EXPECT_FALSE(b.left_neumann);
  // Twice: the document back (positions u to a rounding: m − (m − u)).
  ASSERT_TRUE(reverse_path(d, 0));
  EXPECT_EQ(d.paths[0].points, d0.paths[0].points);
  EXPECT_EQ(d.junctions, d0.junctions);
  ASSERT_EQ(d.paths[0].left.size(), d0.paths[0].left.size());
  for (std::size_t i = 0; i < d0.paths[0].left.size(); ++i) {
    EXPECT_NEAR(d.paths[0].left[i].u, d0.paths[0].left[i].u, 1e-12);
    EXPECT_EQ(d.paths[0].left[i].color, d0.paths[0].left[i].color);
  }
  EXPECT_EQ(d.paths[0].left_neumann, d0.paths[0].left_neumann);
}

TEST(PathOps, DeleteRenumbersTheJunctions) {
  Document d = scene();
  ASSERT_EQ(d.junctions->junctions.size(), 2u);  // 0's end with 1's start, the triangle closed
  ASSERT_TRUE(delete_path(d, 1));
  expect_valid(d);
  ASSERT_EQ(d.paths.size(), 2u);
  ASSERT_EQ(d.junctions->junctions.size(), 1u);  // the meeting of 0 and 1 had two ends: gone
  EXPECT_EQ(d.junctions->junctions[0].ends[0].path, 1);  // the triangle, now path 1
  EXPECT_FALSE(delete_path(d, 5));
  EXPECT_NE(delete_path(d, 5).error().message.find("delete path: path 5 does not exist (the document has 2)"),
            std::string::npos);
}

TEST(PathOps, SplitThenMergeGivesTheCurveBack) {
  // Two halves of one cubic: their handles at the split give its parameter, so the least-squares
  // fit is the cubic itself, and every stop comes back to its place.
  for (double at : {0.5, 0.3}) {
    const Document d0 = scene();
    Document d = d0;
    ASSERT_TRUE(split_segment(d, 0, 1, at));
    ASSERT_EQ(d.paths[0].segment_count(), 4);
    Result<double> err = merge_joint(d, 0, 2);
    ASSERT_TRUE(err) << err.error().message;
    expect_valid(d);
    EXPECT_LT(*err, 1e-6) << at;
    ASSERT_EQ(d.paths[0].points.size(), d0.paths[0].points.size());
    for (std::size_t i = 0; i < d0.paths[0].points.size(); ++i)
      EXPECT_LT(distance(d.paths[0].points[i], d0.paths[0].points[i]), 1e-6) << i;
    for (double u = 0; u <= 3.0; u += 0.01) {
      expect_near(d.paths[0].left_color(u), d0.paths[0].left_color(u), "left at " + std::to_string(u));
      expect_near(d.paths[0].right_color(u), d0.paths[0].right_color(u), "right at " + std::to_string(u));
      EXPECT_NEAR(d.paths[0].blur_at(u), d0.paths[0].blur_at(u), 1e-9) << u;
    }
    EXPECT_EQ(d.junctions->joints, d0.junctions->joints);
  }
  // Two segments that are not one cubic: the fit's error is stated (the corner at joint 2 goes).
  Document d = scene();
  Result<double> err = merge_joint(d, 0, 2);
  ASSERT_TRUE(err);
  EXPECT_GT(*err, 1.0);
  EXPECT_LT(*err, 40.0);
  EXPECT_EQ(d.paths[0].segment_count(), 2);
  expect_valid(d);
  EXPECT_FALSE(merge_joint(d, 0, 0));
  EXPECT_FALSE(merge_joint(d, 0, 2));
}

TEST(PathOps, MergeKeepsTheTangentsAtTheSpansEnds) {
  // A smooth closed 4-segment circle: merging joint 2 leaves joint 1 and joint 3 (now 2) smooth
  // (their handles opposite), and the tangents there point where they pointed.
  const double k = 0.5523, r = 100;
  Document d;
  d.width = d.height = 300;
  Path c;
  c.points = {{250, 150}, {250, 150 + k * r}, {150 + k * r, 250}, {150, 250}, {150 - k * r, 250}, {50, 150 + k * r},
              {50, 150},  {50, 150 - k * r},  {150 - k * r, 50},  {150, 50},  {150 + k * r, 50}, {250, 150 - k * r},
              {250, 150}};
  c.left = c.right = {{0.0, {1, 2, 3}}};
  d.paths = {c};
  d.junctions = structure_of(find_topology(d));
  const Vec2 before1 = c.points[4] - c.points[3], before3 = c.points[8] - c.points[9];
  Result<double> err = merge_joint(d, 0, 2);
  ASSERT_TRUE(err);
  expect_valid(d);
  const Path& m = d.paths[0];
  ASSERT_EQ(m.segment_count(), 3);
  auto angle = [](Vec2 a, Vec2 b) { return std::atan2(std::fabs(cross(a, b)), dot(a, b)); };
  EXPECT_LT(angle(m.points[4] - m.points[3], before1), 1e-9);  // the handle after joint 1
  EXPECT_LT(angle(m.points[5] - m.points[6], before3), 1e-9);  // the handle before the old joint 3
  EXPECT_LT(*err, 10.0);  // a half circle as one cubic: a few pixels off
  EXPECT_GT(*err, 0.1);
}

TEST(PathOps, JoinMakesAMeetingAndAddPathIsA3mPlus1Path) {
  Document d = scene();
  Result<int> p = add_path(d, {{100, 100}, {110, 90}, {130, 90}, {140, 100}, {150, 110}, {160, 130}, {150, 150}},
                           {255, 0, 0}, {0, 0, 255});
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, 3);
  expect_valid(d);
  EXPECT_EQ(d.paths[3].left, (std::vector<ColorStop>{{0.0, {255, 0, 0}}}));
  EXPECT_EQ(d.paths[3].right, (std::vector<ColorStop>{{0.0, {0, 0, 255}}}));
  // Its joint at (140, 100) has handles (130, 90) and (150, 110): opposite, so smooth.
  EXPECT_TRUE(d.junctions->joints.back().smooth);
  Result<int> free = add_path(d, {{170, 20}, {180, 30}, {185, 50}, {190, 60}}, {}, {});
  ASSERT_TRUE(free);
  ASSERT_TRUE(join_ends(d, PathEnd{3, true}, PathEnd{*free, false}));  // its start moves to (150, 150)
  expect_valid(d);
  EXPECT_EQ(d.paths[std::size_t(*free)].points.front(), Vec2(150, 150));
  EXPECT_EQ(d.paths[std::size_t(*free)].points[1], Vec2(180 - 20, 30 + 130));  // its handle moved with it
  EXPECT_NE(join_ends(d, PathEnd{3, true}, PathEnd{*free, false}).error().message.find("already meet"),
            std::string::npos);
  EXPECT_EQ(d.junctions->junctions.size(), 3u);
  Result<int> closed = add_path(d, {{10, 10}, {20, 0}, {30, 0}, {40, 10}, {30, 20}, {20, 20}, {11, 11}}, {1, 1, 1},
                                {2, 2, 2}, true);
  ASSERT_TRUE(closed);
  EXPECT_EQ(d.paths[std::size_t(*closed)].points.back(), Vec2(10, 10));
  expect_valid(d);
  const Document before = d;
  EXPECT_NE(add_path(d, {{0, 0}, {1, 1}, {2, 2}}, {}, {}).error().message.find("3m + 1"), std::string::npos);
  EXPECT_NE(add_path(d, {{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {256, 0, 0}, {}).error().message.find("[0, 255]"),
            std::string::npos);
  EXPECT_EQ(d, before);
}

TEST(PathOps, JoinRefusesAnEndThatMeetsOthers) {
  Document d = scene();
  Result<int> p = add_path(d, {{100, 100}, {110, 90}, {130, 90}, {140, 100}}, {}, {});
  ASSERT_TRUE(p);
  const Document before = d;
  Status s = join_ends(d, PathEnd{*p, true}, PathEnd{1, false});
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("already meets other ends"), std::string::npos) << s.error().message;
  EXPECT_EQ(d, before);
  ASSERT_TRUE(join_ends(d, PathEnd{1, false}, PathEnd{*p, true}));  // the other way: joins the meeting
  expect_valid(d);
  EXPECT_EQ(d.junctions->junctions[0].ends.size(), 3u);
}

TEST(PathOps, DuplicateCopiesStopsAndJointsMeetingNothing) {
  Document d = scene();
  Result<int> c = duplicate_path(d, 0, {5, -5});
  ASSERT_TRUE(c);
  expect_valid(d);
  const Path& a = d.paths[0];
  const Path& b = d.paths[std::size_t(*c)];
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(b.points[i], a.points[i] + Vec2(5, -5));
  EXPECT_EQ(b.left, a.left);
  EXPECT_EQ(b.blur, a.blur);
  EXPECT_EQ(d.junctions->junctions.size(), 2u);
  // The closed triangle's copy is closed too: its own ends meet.
  Result<int> t = duplicate_path(d, 2, {100, 0});
  ASSERT_TRUE(t);
  expect_valid(d);
  ASSERT_EQ(d.junctions->junctions.size(), 3u);
  EXPECT_EQ(d.junctions->junctions.back().ends, (std::vector<PathEnd>{{*t, false}, {*t, true}}));
}

TEST(PathOps, StopsStaySortedAndBadOnesAreRefused) {
  Document d = scene();
  Result<int> k = add_color_stop(d, 1, Side::kBoth, 0.5, {100, 100, 100});
  ASSERT_TRUE(k);
  EXPECT_EQ(*k, 1);
  EXPECT_EQ(d.paths[1].left.size(), 2u);
  EXPECT_EQ(d.paths[1].right.size(), 2u);
  ASSERT_TRUE(set_color_stop(d, 1, Side::kLeft, 1, {7, 8, 9}));
  EXPECT_EQ(d.paths[1].left[1].color, (Rgb{7, 8, 9}));
  EXPECT_EQ(d.paths[1].right[1].color, (Rgb{100, 100, 100}));
  Result<int> moved = move_color_stop(d, 0, Side::kLeft, 0, 2.5);  // 0.3 → 2.5: after the step at 2.2
  ASSERT_TRUE(moved);
  EXPECT_EQ(*moved, 3);
  for (std::size_t i = 1; i < d.paths[0].left.size(); ++i) EXPECT_LE(d.paths[0].left[i - 1].u, d.paths[0].left[i].u);
  ASSERT_TRUE(delete_color_stop(d, 0, Side::kRight, 1));
  EXPECT_EQ(d.paths[0].right.size(), 1u);
  Result<int> b = add_blur_stop(d, 0, 1.0, 2.0);
  ASSERT_TRUE(b);
  EXPECT_EQ(*b, 1);
  ASSERT_TRUE(set_blur_stop(d, 0, 1, 3.0));
  Result<int> bm = move_blur_stop(d, 0, 1, 2.9);
  ASSERT_TRUE(bm);
  EXPECT_EQ(*bm, 2);
  ASSERT_TRUE(delete_blur_stop(d, 0, 2));
  const Document before = d;
  EXPECT_NE(add_color_stop(d, 1, Side::kLeft, 1.5, {}).error().message.find("outside [0, 1]"), std::string::npos);
  EXPECT_NE(set_color_stop(d, 1, Side::kBoth, 0, {}).error().message.find("one side"), std::string::npos);
  EXPECT_NE(delete_color_stop(d, 1, Side::kLeft, 9).error().message.find("stop 9 does not exist (there are 2)"),
            std::string::npos);
  EXPECT_NE(add_blur_stop(d, 0, 1.0, -1).error().message.find("σ must be"), std::string::npos);
  EXPECT_EQ(d, before);
}

}  // namespace
}  // namespace dcshape
