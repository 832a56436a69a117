// split_segment: the curve, every colour and blur along it, and the junction structure are the
// same after a split; stops keep their places on the curve; bad arguments are errors.
#include "dcshape/model/segment_split.h"

#include <gtest/gtest.h>

#include <random>

#include "dcshape/model/junctions.h"

namespace dcshape {
namespace {

// Three segments with stops straddling every segment end and a step (two stops at one u).
Document striped() {
  Document d;
  d.width = d.height = 200;
  Path p;
  p.points = {{10, 10}, {40, 0}, {60, 50}, {80, 60}, {100, 70}, {120, 40}, {140, 90}, {150, 120}, {170, 130}, {190, 180}};
  p.left = {{0.3, {255, 0, 0}}, {1.6, {0, 255, 0}}, {2.2, {0, 0, 255}}, {2.2, {10, 20, 30}}, {2.9, {200, 200, 0}}};
  p.right = {{0.0, {5, 5, 5}}, {3.0, {250, 250, 250}}};
  p.blur = {{0.5, 1.0}, {2.5, 4.0}};
  Path q;
  q.points = {{190, 180}, {195, 190}, {198, 195}, {199, 199}};
  q.left = q.right = {{0.0, {1, 2, 3}}};
  d.paths = {p, q};
  d.junctions = structure_of(find_topology(d));
  return d;
}

// Position u' after splitting segment j at t of position u before (the inverse checked below).
double after(double u, int j, double t) {
  if (u <= j) return u;
  if (u >= j + 1) return u + 1;
  const double f = u - j;
  return f <= t ? j + f / t : j + 1 + (f - t) / (1 - t);
}

void expect_same_picture(const Path& before, const Path& split, int j, double t) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uu(0.0, before.segment_count());
  for (int k = 0; k < 2000; ++k) {
    const double u = k < 4 ? double(k) : uu(rng);
    const double v = after(u, j, t);
    EXPECT_LT(distance(before.eval(u), split.eval(v)), 1e-9) << "u = " << u;
    const Rgb a = before.left_color(u), b = split.left_color(v);
    EXPECT_NEAR(a.r, b.r, 1e-9) << u;
    EXPECT_NEAR(a.g, b.g, 1e-9) << u;
    EXPECT_NEAR(a.b, b.b, 1e-9) << u;
    EXPECT_NEAR(before.right_color(u).g, split.right_color(v).g, 1e-9) << u;
    EXPECT_NEAR(before.blur_at(u), split.blur_at(v), 1e-9) << u;
  }
}

TEST(SplitSegment, KeepsTheCurveColoursAndBlurAtEveryPoint) {
  for (double t : {0.5, 0.25, 0.8})
    for (int j = 0; j < 3; ++j) {
      Document d = striped();
      const Path before = d.paths[0];
      ASSERT_TRUE(split_segment(d, 0, j, t).ok());
      EXPECT_EQ(d.paths[0].segment_count(), 4);
      expect_same_picture(before, d.paths[0], j, t);
      EXPECT_EQ(d.paths[1], striped().paths[1]);
    }
}

TEST(SplitSegment, StopsKeepTheirPlacesAndTheStepStaysAStep) {
  Document d = striped();
  const Path before = d.paths[0];
  ASSERT_TRUE(split_segment(d, 0, 2, 0.5).ok());
  for (const ColorStop& s : before.left) {
    const double v = after(s.u, 2, 0.5);
    const auto it = std::find_if(d.paths[0].left.begin(), d.paths[0].left.end(),
                                 [&](const ColorStop& x) { return std::abs(x.u - v) < 1e-12 && x.color == s.color; });
    EXPECT_NE(it, d.paths[0].left.end()) << "the stop at u = " << s.u;
  }
  // The step at u = 2.2 (→ 2.4): still two stops at one place, in order.
  int at_step = 0;
  for (const ColorStop& s : d.paths[0].left) at_step += std::abs(s.u - 2.4) < 1e-12;
  EXPECT_EQ(at_step, 2);
  // Stops are added only where the remapping bends inside a stop interval: at u = 2 (a kink
  // between the stops at 1.6 and 2.2) and nowhere else on the left (t = 0.5 bends nowhere
  // inside the segment, and u = 3 is the last stop's end).
  EXPECT_EQ(d.paths[0].left.size(), before.left.size() + 1);
  EXPECT_TRUE(std::is_sorted(d.paths[0].left.begin(), d.paths[0].left.end(),
                             [](const ColorStop& a, const ColorStop& b) { return a.u < b.u; }));
}

TEST(SplitSegment, AddsTheNewJointSmoothAndRenumbersTheLaterOnes) {
  Document d = striped();
  const JunctionStructure s0 = *d.junctions;
  ASSERT_TRUE(split_segment(d, 0, 1).ok());
  ASSERT_TRUE(d.junctions);
  std::vector<Joint> expected;
  for (Joint j : s0.joints) {
    if (j.path == 0 && j.index > 1) ++j.index;
    expected.push_back(j);
  }
  expected.insert(std::find_if(expected.begin(), expected.end(), [](const Joint& j) { return j.path == 0 && j.index > 2; }),
                  Joint{0, 2, true});
  EXPECT_EQ(d.junctions->joints, expected);
  EXPECT_EQ(d.junctions->junctions, s0.junctions);
  // What the geometry says agrees: the new joint's handles are collinear.
  const Topology found = find_topology(d);
  EXPECT_EQ(structure_of(found).joints, d.junctions->joints);
  EXPECT_TRUE(check_structure(d, *d.junctions, 1e-9).ok());
}

TEST(SplitSegment, RejectsBadArguments) {
  Document d = striped();
  EXPECT_FALSE(split_segment(d, 2, 0).ok());
  EXPECT_FALSE(split_segment(d, 0, 3).ok());
  EXPECT_FALSE(split_segment(d, 0, -1).ok());
  EXPECT_FALSE(split_segment(d, 0, 0, 0.0).ok());
  EXPECT_FALSE(split_segment(d, 0, 0, 1.0).ok());
  EXPECT_FALSE(split_segment(d, 0, 0, std::nan("")).ok());
  EXPECT_EQ(d.paths[0], striped().paths[0]);
}

}  // namespace
}  // namespace dcshape
