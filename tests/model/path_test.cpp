// Tests for model/path: segment access, evaluation along u, closure, and stop interpolation.
#include "dcshape/model/path.h"

#include <gtest/gtest.h>

namespace dcshape {
namespace {

// Two segments: (0,0) … (30,0) and (30,0) … (30,30).
Path two_segment_path() {
  Path p;
  p.points = {{0, 0}, {10, 5}, {20, -5}, {30, 0}, {35, 10}, {25, 20}, {30, 30}};
  return p;
}

void expect_rgb_near(const Rgb& got, const Rgb& want, double tol = 1e-12) {
  EXPECT_NEAR(got.r, want.r, tol);
  EXPECT_NEAR(got.g, want.g, tol);
  EXPECT_NEAR(got.b, want.b, tol);
}

TEST(PathSegments, CountAndAccess) {
  const Path p = two_segment_path();
  ASSERT_EQ(p.segment_count(), 2);
  const Cubic s0 = p.segment(0), s1 = p.segment(1);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s0.p[i], p.points[static_cast<std::size_t>(i)]);
    EXPECT_EQ(s1.p[i], p.points[static_cast<std::size_t>(3 + i)]);
  }
  Path short_path;
  short_path.points = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_EQ(short_path.segment_count(), 0);
  EXPECT_EQ(Path{}.segment_count(), 0);
}

TEST(PathEval, FollowsSegmentsAndClamps) {
  const Path p = two_segment_path();
  EXPECT_EQ(p.eval(0.0), p.points.front());
  EXPECT_EQ(p.eval(1.0), p.points[3]);
  // u = m is segment m−1 at t = 1, exactly the last point.
  EXPECT_EQ(p.eval(2.0), p.points.back());
  EXPECT_EQ(p.eval(0.25), p.segment(0).eval(0.25));
  EXPECT_EQ(p.eval(1.5), p.segment(1).eval(0.5));
  EXPECT_EQ(p.eval(-3.0), p.points.front());
  EXPECT_EQ(p.eval(7.0), p.points.back());
}

TEST(PathClosure, WithinToleranceInclusive) {
  Path p = two_segment_path();
  EXPECT_FALSE(p.is_closed());
  p.points.back() = p.points.front();
  EXPECT_TRUE(p.is_closed());
  p.points.back() = {0.3, 0.4};  // 0.5 px away
  EXPECT_TRUE(p.is_closed(0.5));
  EXPECT_FALSE(p.is_closed(0.49));
  EXPECT_FALSE(Path{}.is_closed());
}

TEST(PathStops, LinearBetweenStopsConstantBeyond) {
  Path p = two_segment_path();
  const Rgb a{255, 0, 0}, b{0, 0, 255};
  p.left = {{0.5, a}, {1.5, b}};
  expect_rgb_near(p.left_color(1.0), {127.5, 0, 127.5});
  expect_rgb_near(p.left_color(0.75), {191.25, 0, 63.75});
  expect_rgb_near(p.left_color(0.0), a);  // before the first stop
  expect_rgb_near(p.left_color(0.5), a);
  expect_rgb_near(p.left_color(2.0), b);           // after the last stop
  expect_rgb_near(p.right_color(1.0), {0, 0, 0});  // empty set: black
  p.blur = {{0.0, 2.0}, {2.0, 6.0}};
  EXPECT_NEAR(p.blur_at(0.5), 3.0, 1e-12);
  EXPECT_NEAR(p.blur_at(-1.0), 2.0, 1e-12);
  EXPECT_NEAR(p.blur_at(9.0), 6.0, 1e-12);
  EXPECT_EQ(Path{}.blur_at(0.3), 0.0);
  // One stop: constant everywhere.
  p.right = {{1.0, b}};
  expect_rgb_near(p.right_color(0.0), b);
  expect_rgb_near(p.right_color(2.0), b);
}

TEST(PathStops, RepeatedPositionIsAStepAndTheLaterStopWins) {
  Path p = two_segment_path();
  const Rgb a{0, 0, 0}, b{100, 100, 100}, c{200, 0, 0}, d{0, 200, 0};
  p.left = {{0.0, a}, {1.0, b}, {1.0, c}, {2.0, d}};
  expect_rgb_near(p.left_color(0.5), {50, 50, 50});
  expect_rgb_near(p.left_color(1.0 - 1e-9), b, 1e-6);  // approaching the step from below
  expect_rgb_near(p.left_color(1.0), c);               // at and beyond it: the later stop
  expect_rgb_near(p.left_color(1.0 + 1e-9), c, 1e-6);
  expect_rgb_near(p.left_color(1.5), {100, 100, 0});
  // A step at the last position: the later stop holds beyond it.
  p.blur = {{0.0, 1.0}, {2.0, 3.0}, {2.0, 8.0}};
  EXPECT_NEAR(p.blur_at(1.0), 2.0, 1e-12);
  EXPECT_EQ(p.blur_at(2.0), 8.0);
  EXPECT_EQ(p.blur_at(5.0), 8.0);
  // A step at the first position: beyond it the later stop is the start of the ramp.
  p.blur = {{0.0, 1.0}, {0.0, 4.0}, {2.0, 8.0}};
  EXPECT_NEAR(p.blur_at(1.0), 6.0, 1e-12);
  EXPECT_NEAR(p.blur_at(1e-9), 4.0, 1e-6);
}

TEST(PathStops, NormalizeClampsAndSortsStably) {
  Path p = two_segment_path();  // m = 2
  auto tag = [](double r) { return Rgb{r, 0, 0}; };
  p.left = {{1.5, tag(1)}, {-1.0, tag(2)}, {3.0, tag(3)}, {0.5, tag(4)}, {1.5, tag(5)}};
  p.right = {{2.0, tag(6)}, {2.5, tag(7)}};
  p.blur = {{5.0, 1.0}, {-2.0, 2.0}, {-1.0, 3.0}};
  p.normalize_stops();
  const std::vector<ColorStop> want_left = {
      {0.0, tag(2)}, {0.5, tag(4)}, {1.5, tag(1)}, {1.5, tag(5)}, {2.0, tag(3)}};
  EXPECT_EQ(p.left, want_left);
  // Two stops clamped to the same end keep their file order.
  const std::vector<ColorStop> want_right = {{2.0, tag(6)}, {2.0, tag(7)}};
  EXPECT_EQ(p.right, want_right);
  const std::vector<BlurStop> want_blur = {{0.0, 2.0}, {0.0, 3.0}, {2.0, 1.0}};
  EXPECT_EQ(p.blur, want_blur);
}

TEST(PathBounds, ControlBoundsCoverEveryPoint) {
  const Box2 box = two_segment_path().control_bounds();
  EXPECT_EQ(box.min, Vec2(0, -5));
  EXPECT_EQ(box.max, Vec2(35, 30));
  EXPECT_TRUE(Path{}.control_bounds().empty());
}

}  // namespace
}  // namespace dcshape
