#include "dcshape/trace/curve_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcshape/model/cubic.h"

namespace dcshape {
namespace {

// The largest distance from the points to the fitted path (closest point on any segment).
double fit_error(const std::vector<Vec2>& pts, const FittedPath& f) {
  double worst = 0;
  const int m = int(f.points.size() - 1) / 3;
  for (Vec2 q : pts) {
    double best = 1e300;
    for (int s = 0; s < m; ++s) {
      Cubic c;
      c.p = {f.points[std::size_t(3 * s)], f.points[std::size_t(3 * s + 1)], f.points[std::size_t(3 * s + 2)], f.points[std::size_t(3 * s + 3)]};
      best = std::min(best, closest_point(c, q).distance);
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// The angle between the incoming and outgoing handles at joint j (1 … m−1), degrees.
double joint_turn(const FittedPath& f, int j) {
  const Vec2 in = f.points[std::size_t(3 * j)] - f.points[std::size_t(3 * j - 1)];
  const Vec2 out = f.points[std::size_t(3 * j + 1)] - f.points[std::size_t(3 * j)];
  return std::fabs(std::atan2(cross(in, out), dot(in, out))) * 180.0 / std::numbers::pi;  // exact near 0
}

// Points on a known cubic come back as a path through them within the tolerance, from the
// first point to the last exactly.
TEST(CurveFit, PointsOfACubicFitWithinTheTolerance) {
  Cubic c;
  c.p = {Vec2{10, 10}, Vec2{60, -30}, Vec2{120, 80}, Vec2{180, 20}};
  std::vector<Vec2> pts;
  for (int i = 0; i <= 200; ++i) pts.push_back(c.eval(i / 200.0));
  for (double tol : {0.2, 0.6, 1.5}) {
    CurveFitOptions o;
    o.tolerance = tol;
    const FittedPath f = fit_chain(pts, o);
    EXPECT_EQ(f.points.front(), pts.front());
    EXPECT_EQ(f.points.back(), pts.back());
    EXPECT_LE(fit_error(pts, f), tol + 1e-9) << tol;
    EXPECT_LE(f.points.size(), 13u) << "a cubic's own points need few segments";
  }
}

// A sampled circle (closed chain): a closed path, every joint smooth and its handles collinear,
// within the tolerance of the circle.
TEST(CurveFit, AClosedSmoothChainIsAClosedSmoothPath) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * std::numbers::pi * i / 400;
    pts.push_back(Vec2{100 + 50 * std::cos(a), 80 + 50 * std::sin(a)});
  }
  pts.push_back(pts.front());
  CurveFitOptions o;
  o.tolerance = 0.3;
  const FittedPath f = fit_chain(pts, o);
  EXPECT_EQ(f.points.front(), f.points.back());
  const int m = int(f.points.size() - 1) / 3;
  EXPECT_GE(m, 2);
  ASSERT_EQ(f.smooth_joint.size(), std::size_t(m - 1));
  for (int j = 1; j < m; ++j) {
    EXPECT_TRUE(f.smooth_joint[std::size_t(j - 1)]);
    EXPECT_LT(joint_turn(f, j), 1e-9);
  }
  // The seam (the closing point) is smooth too: its two handles are opposite.
  const Vec2 out = f.points[1] - f.points[0], in = f.points[f.points.size() - 1] - f.points[f.points.size() - 2];
  EXPECT_NEAR(cross(in, out) / (norm(in) * norm(out)), 0.0, 1e-6);
  EXPECT_LE(fit_error(pts, f), 0.3 + 1e-9);
}

// A square's outline: its four corners are joints where the path turns by 90°, not smooth.
TEST(CurveFit, CornersStayCorners) {
  std::vector<Vec2> pts;
  const Vec2 corner[4] = {{20, 20}, {120, 20}, {120, 120}, {20, 120}};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 100; ++i) pts.push_back(lerp(corner[k], corner[(k + 1) % 4], i / 100.0));
  pts.push_back(pts.front());
  const FittedPath f = fit_chain(pts);
  const int m = int(f.points.size() - 1) / 3;
  ASSERT_EQ(m, 4) << "one segment a side";
  for (int j = 1; j < m; ++j) {
    EXPECT_FALSE(f.smooth_joint[std::size_t(j - 1)]);
    EXPECT_NEAR(joint_turn(f, j), 90.0, 1.0);
  }
  // The path starts at a corner, so its closing point is the fourth.
  bool at_corner = false;
  for (Vec2 c : corner) at_corner = at_corner || distance(c, f.points.front()) < 1e-9;
  EXPECT_TRUE(at_corner);
}

TEST(CurveFit, TwoPointsAreOneStraightSegment) {
  const FittedPath f = fit_chain({{0, 0}, {9, 0}});
  ASSERT_EQ(f.points.size(), 4u);
  EXPECT_EQ(f.points[0], (Vec2{0, 0}));
  EXPECT_EQ(f.points[3], (Vec2{9, 0}));
  EXPECT_NEAR(f.points[1].x, 3.0, 1e-12);
  EXPECT_NEAR(f.points[2].x, 6.0, 1e-12);
  EXPECT_TRUE(f.smooth_joint.empty());
}

// A chain that leaves a point and comes back to it (a loop through a junction) is split first.
TEST(CurveFit, AChainBackToItsStartIsTwoSegmentsAtLeast) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 60; ++i) {
    const double a = std::numbers::pi * i / 60;
    pts.push_back(Vec2{30 * std::sin(a), 40 * (1 - std::cos(a)) / 2 * std::sin(a)});
  }
  pts.back() = pts.front();
  const FittedPath f = fit_chain(pts);
  EXPECT_GE((f.points.size() - 1) / 3, 2u);
  for (std::size_t i = 1; i + 1 < f.points.size(); i += 3) EXPECT_TRUE(std::isfinite(f.points[i].x));
}

}  // namespace
}  // namespace dcshape
