// Tests for model/cubic: every routine against a plain oracle (Bernstein formula, finite
// differences, a dense polyline, dense sampling refined by golden section or Newton).
#include "dcshape/model/cubic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace dcshape {
namespace {

// ---------------------------------------------------------------------------------------------
// Reference implementations, deliberately different from the library's (Bernstein sums in long
// double instead of de Casteljau in double).

using Real = long double;

// A cubic from four points (spares the triple braces of aggregate initialization).
Cubic bez(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { return Cubic{{a, b, c, d}}; }

struct RefPoint {
  Real x, y;
};

RefPoint ref_eval(const Cubic& c, Real t) {
  const Real s = 1 - t;
  const Real w[4] = {s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
  RefPoint r{0, 0};
  for (int i = 0; i < 4; ++i) {
    r.x += w[i] * c.p[i].x;
    r.y += w[i] * c.p[i].y;
  }
  return r;
}

RefPoint ref_derivative(const Cubic& c, Real t) {
  const Real s = 1 - t;
  const Real w[3] = {3 * s * s, 6 * s * t, 3 * t * t};
  RefPoint r{0, 0};
  for (int i = 0; i < 3; ++i) {
    r.x += w[i] * (Real(c.p[i + 1].x) - c.p[i].x);
    r.y += w[i] * (Real(c.p[i + 1].y) - c.p[i].y);
  }
  return r;
}

Real ref_distance(const Cubic& c, Real t, Vec2 q) {
  const RefPoint p = ref_eval(c, t);
  return std::hypot(p.x - q.x, p.y - q.y);
}

// ---------------------------------------------------------------------------------------------
// Test curves: random ones and every degenerate family the picking index will meet.

class CurveFactory {
 public:
  explicit CurveFactory(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  Vec2 point(double lo = 0.0, double hi = 512.0) { return {uniform(lo, hi), uniform(lo, hi)}; }

  Cubic random() { return Cubic{{point(), point(), point(), point()}}; }
  Cubic all_equal() {
    const Vec2 p = point();
    return Cubic{{p, p, p, p}};
  }
  // Control points on one line in random order: the curve may run back over itself.
  Cubic collinear() {
    const Vec2 a = point(), dir = unit(point(-1, 1));
    auto on_line = [&] { return a + dir * uniform(-200, 200); };
    return Cubic{{on_line(), on_line(), on_line(), on_line()}};
  }
  // B'(tc) = 0 for a random tc: a cusp (a kink of the speed) inside the segment.
  Cubic cusp() {
    const double tc = uniform(0.2, 0.8);
    const Vec2 p0 = point(), p1 = point(), p2 = point();
    const Vec2 d0 = p1 - p0, d1 = p2 - p1;
    const double s = 1 - tc;
    const Vec2 d2 = -(d0 * (s * s) + d1 * (2 * s * tc)) / (tc * tc);
    return Cubic{{p0, p1, p2, p2 + d2}};
  }
  // A cusp perturbed slightly: a tiny loop or a very sharp turn.
  Cubic near_cusp() {
    Cubic c = cusp();
    c.p[3] += point(-1e-3, 1e-3);
    return c;
  }
  // Crossed handles: the handle of each end reaches past the other end, making a loop.
  Cubic loop() {
    const Vec2 a = point(100, 400), b = point(100, 400);
    return Cubic{{a, b + (b - a) * uniform(0.5, 2.0) + point(-50, 50),
                  a + (a - b) * uniform(0.5, 2.0) + point(-50, 50), b}};
  }
  // Zero-length handles: a straight line with B' = 0 at both ends.
  Cubic zero_handles() {
    const Vec2 a = point(), b = point();
    return Cubic{{a, a, b, b}};
  }
  Cubic tiny() {
    const Vec2 a = point();
    return Cubic{{a, a + point(-1e-3, 1e-3), a + point(-1e-3, 1e-3), a + point(-1e-3, 1e-3)}};
  }

  // Every family in turn, so a run of n curves covers all of them.
  Cubic any(int i, std::string* family = nullptr) {
    static const char* kNames[] = {"random",    "random", "all_equal",    "collinear", "cusp",
                                   "near_cusp", "loop",   "zero_handles", "tiny"};
    const int k = i % 9;
    if (family) *family = kNames[k];
    switch (k) {
      case 2:
        return all_equal();
      case 3:
        return collinear();
      case 4:
        return cusp();
      case 5:
        return near_cusp();
      case 6:
        return loop();
      case 7:
        return zero_handles();
      case 8:
        return tiny();
      default:
        return random();
    }
  }

 private:
  static Vec2 unit(Vec2 v) { return norm(v) > 0 ? v / norm(v) : Vec2{1, 0}; }
  std::mt19937_64 rng_;
};

std::string describe(const Cubic& c) {
  std::ostringstream s;
  s.precision(17);
  for (const Vec2& p : c.p) s << "(" << p.x << ", " << p.y << ") ";
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Evaluation

TEST(CubicEval, MatchesBernsteinFormula) {
  CurveFactory f(1);
  for (int i = 0; i < 500; ++i) {
    const Cubic c = f.any(i);
    for (int k = 0; k <= 100; ++k) {
      const double t = k / 100.0;
      const RefPoint r = ref_eval(c, t);
      const Vec2 p = c.eval(t);
      EXPECT_NEAR(p.x, static_cast<double>(r.x), 1e-10) << describe(c) << " t=" << t;
      EXPECT_NEAR(p.y, static_cast<double>(r.y), 1e-10) << describe(c) << " t=" << t;
    }
  }
}

TEST(CubicEval, ExactAtEndpoints) {
  // Values whose differences do not round-trip (0.1 + (0.3 − 0.1) != 0.3).
  const Cubic c = bez({0.1, 0.7}, {0.3, 1e-17}, {123.456, 1e9}, {0.3, 0.1});
  EXPECT_EQ(c.eval(0.0), c.p[0]);
  EXPECT_EQ(c.eval(1.0), c.p[3]);
  CurveFactory f(2);
  for (int i = 0; i < 200; ++i) {
    const Cubic r = f.any(i);
    EXPECT_EQ(r.eval(0.0), r.p[0]);
    EXPECT_EQ(r.eval(1.0), r.p[3]);
  }
}

TEST(CubicDerivative, MatchesFiniteDifferences) {
  // For a cubic the five-point first difference and the three-point second difference have no
  // truncation error (their error terms are 5th and 4th derivatives), so only round-off is left.
  CurveFactory f(3);
  const double h = 1e-2;
  for (int i = 0; i < 300; ++i) {
    const Cubic c = f.any(i);
    for (int k = 0; k <= 20; ++k) {
      const double t = k / 20.0;
      const Vec2 d1 =
          (c.eval(t - 2 * h) - c.eval(t - h) * 8.0 + c.eval(t + h) * 8.0 - c.eval(t + 2 * h)) /
          (12 * h);
      const Vec2 d2 = (c.eval(t + h) - c.eval(t) * 2.0 + c.eval(t - h)) / (h * h);
      EXPECT_LT(distance(c.derivative(t), d1), 1e-9) << describe(c) << " t=" << t;
      EXPECT_LT(distance(c.second_derivative(t), d2), 1e-7) << describe(c) << " t=" << t;
    }
  }
}

TEST(CubicSplit, HalvesReproduceTheCurveAndShareTheirPoint) {
  CurveFactory f(4);
  for (int i = 0; i < 300; ++i) {
    const Cubic c = f.any(i);
    const double t = f.uniform(0.0, 1.0);
    const auto [left, right] = c.split(t);
    EXPECT_EQ(left.p[0], c.p[0]);
    EXPECT_EQ(right.p[3], c.p[3]);
    EXPECT_EQ(left.p[3], right.p[0]);
    EXPECT_EQ(left.p[3], c.eval(t));
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0;
      EXPECT_LT(distance(left.eval(s), c.eval(t * s)), 1e-9) << describe(c);
      EXPECT_LT(distance(right.eval(s), c.eval(t + (1 - t) * s)), 1e-9) << describe(c);
    }
  }
}

TEST(CubicSample, EndsExactAndMatchesEval) {
  CurveFactory f(5);
  const Cubic c = f.random();
  for (int n : {1, 2, 7, 64}) {
    const std::vector<Vec2> s = c.sample(n);
    ASSERT_EQ(s.size(), static_cast<std::size_t>(n) + 1);
    EXPECT_EQ(s.front(), c.p[0]);
    EXPECT_EQ(s.back(), c.p[3]);
    for (int k = 0; k <= n; ++k) EXPECT_EQ(s[static_cast<std::size_t>(k)], c.eval(double(k) / n));
  }
}

// ---------------------------------------------------------------------------------------------
// Arc length

// Length of the inscribed polyline with n chords, summed in long double.
Real polyline_length(const Cubic& c, Real t0, Real t1, int n) {
  Real sum = 0;
  RefPoint prev = ref_eval(c, t0);
  for (int k = 1; k <= n; ++k) {
    const RefPoint p = ref_eval(c, t0 + (t1 - t0) * k / n);
    sum += std::hypot(p.x - prev.x, p.y - prev.y);
    prev = p;
  }
  return sum;
}

// Interior local minima of the speed, from dense sampling refined by golden section: the places
// where a (near-)cusp puts a kink in the polyline's error expansion.
std::vector<Real> speed_minima(const Cubic& c) {
  auto speed2 = [&](Real t) {
    const RefPoint d = ref_derivative(c, t);
    return d.x * d.x + d.y * d.y;
  };
  const int n = 20000;
  std::vector<Real> out;
  for (int k = 1; k < n; ++k) {
    const Real s = speed2(Real(k) / n);
    if (!(s < speed2(Real(k - 1) / n) && s <= speed2(Real(k + 1) / n))) continue;
    Real lo = Real(k - 1) / n, hi = Real(k + 1) / n;
    const Real g = (std::sqrt(Real(5)) - 1) / 2;
    for (int it = 0; it < 120; ++it) {
      const Real m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
      if (speed2(m1) < speed2(m2))
        hi = m2;
      else
        lo = m1;
    }
    out.push_back((lo + hi) / 2);
  }
  return out;
}

// The polyline oracle: split at the speed minima, then on each smooth piece extrapolate chords
// of n and 2n (Richardson; the error is c₂/n² + c₄/n⁴ + … there). Also returns the plain
// 100k-chord polyline of the whole curve.
struct LengthOracle {
  double extrapolated;
  double polyline;
};

LengthOracle oracle_length(const Cubic& c) {
  std::vector<Real> breaks = {0};
  for (Real t : speed_minima(c)) breaks.push_back(t);
  breaks.push_back(1);
  Real sum = 0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const Real coarse = polyline_length(c, breaks[i], breaks[i + 1], 50000);
    const Real fine = polyline_length(c, breaks[i], breaks[i + 1], 100000);
    sum += (4 * fine - coarse) / 3;
  }
  return {static_cast<double>(sum), static_cast<double>(polyline_length(c, 0, 1, 100000))};
}

TEST(CubicArcLength, MatchesDensePolyline) {
  CurveFactory f(6);
  for (int i = 0; i < 45; ++i) {
    std::string family;
    const Cubic c = f.any(i, &family);
    const LengthOracle oracle = oracle_length(c);
    const double length = c.arc_length();
    // The plain 100k polyline is within its own O(1/n²) error (and misses cusp tips between
    // samples); the extrapolation is the 1e-9-class oracle.
    EXPECT_NEAR(length, oracle.polyline, 1e-6) << family << " " << describe(c);
    EXPECT_NEAR(length, oracle.extrapolated, 2e-9) << family << " " << describe(c);
  }
}

TEST(CubicArcLength, PartsAddUpAndMatchSplitHalves) {
  CurveFactory f(7);
  for (int i = 0; i < 200; ++i) {
    const Cubic c = f.any(i);
    const double t = f.uniform(0.0, 1.0);
    const double a = c.arc_length(0.0, t), b = c.arc_length(t, 1.0);
    EXPECT_NEAR(a + b, c.arc_length(), 3e-9) << describe(c);
    const auto halves = c.split(t);
    EXPECT_NEAR(halves[0].arc_length(), a, 3e-9) << describe(c);
    EXPECT_NEAR(halves[1].arc_length(), b, 3e-9) << describe(c);
  }
}

TEST(CubicArcLength, ClosedFormCases) {
  // Evenly spaced collinear points: B(t) = a + t(b − a), length |b − a|.
  const Vec2 a{10, 20}, b{310, 420};
  const Cubic line{{a, lerp(a, b, 1.0 / 3), lerp(a, b, 2.0 / 3), b}};
  EXPECT_NEAR(line.arc_length(), 500.0, 1e-9);
  EXPECT_NEAR(line.arc_length(0.25, 0.75), 250.0, 1e-9);
  // Handles at x = 4 and x = −1 make the line overshoot both ends and run back over itself, so
  // it is longer than its chord.
  const Cubic back = bez({0, 0}, {4, 0}, {-1, 0}, {1, 0});
  EXPECT_GT(back.arc_length(), 1.0 + 1e-3);
  EXPECT_NEAR(back.arc_length(), oracle_length(back).extrapolated, 2e-9);
  const Cubic point{{a, a, a, a}};
  EXPECT_EQ(point.arc_length(), 0.0);
  EXPECT_EQ(line.arc_length(0.4, 0.4), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Bounds

// Maximum of one coordinate (sign = ±1 for max/min, axis 0 = x) of the curve: dense sampling,
// then golden-section search around the best sample. The coordinate is smooth, so the value
// (not the parameter) converges to round-off.
double extreme(const Cubic& c, int axis, double sign) {
  auto value = [&](Real t) {
    const RefPoint p = ref_eval(c, t);
    return static_cast<double>(sign * (axis == 0 ? p.x : p.y));
  };
  const int n = 20000;
  int best = 0;
  for (int k = 1; k <= n; ++k) {
    if (value(Real(k) / n) > value(Real(best) / n)) best = k;
  }
  Real lo = Real(std::max(best - 1, 0)) / n, hi = Real(std::min(best + 1, n)) / n;
  const Real g = (std::sqrt(Real(5)) - 1) / 2;
  for (int it = 0; it < 100; ++it) {
    const Real m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    if (value(m1) < value(m2))
      lo = m1;
    else
      hi = m2;
  }
  return sign * std::max({value(lo), value(hi), value(Real(best) / n)});
}

void expect_tight_bounds(const Cubic& c, const std::string& what) {
  const Box2 box = c.bounds();
  ASSERT_FALSE(box.empty()) << what;
  EXPECT_NEAR(box.max.x, extreme(c, 0, +1), 1e-9) << what << " " << describe(c);
  EXPECT_NEAR(box.min.x, extreme(c, 0, -1), 1e-9) << what << " " << describe(c);
  EXPECT_NEAR(box.max.y, extreme(c, 1, +1), 1e-9) << what << " " << describe(c);
  EXPECT_NEAR(box.min.y, extreme(c, 1, -1), 1e-9) << what << " " << describe(c);
  // Contains the curve (up to the round-off of evaluating it).
  for (const Vec2& p : c.sample(2000)) {
    EXPECT_GE(p.x, box.min.x - 1e-10);
    EXPECT_LE(p.x, box.max.x + 1e-10);
    EXPECT_GE(p.y, box.min.y - 1e-10);
    EXPECT_LE(p.y, box.max.y + 1e-10);
  }
  const Box2 hull = c.hull_bounds();
  EXPECT_TRUE(hull.contains(box.min) && hull.contains(box.max)) << what;
}

TEST(CubicBounds, TightAgainstDenseSampling) {
  CurveFactory f(8);
  for (int i = 0; i < 90; ++i) {
    std::string family;
    const Cubic c = f.any(i, &family);
    expect_tight_bounds(c, family);
  }
}

TEST(CubicBounds, DegenerateDerivatives) {
  // Degree-elevated quadratic: the quadratic term of B' vanishes, leaving a linear root.
  const Vec2 a{0, 0}, m{100, 300}, b{200, 0};
  expect_tight_bounds(Cubic{{a, a + (m - a) * (2.0 / 3), b + (m - b) * (2.0 / 3), b}}, "quadratic");
  // Evenly spaced line: constant B'. Vertical line: x' ≡ 0.
  expect_tight_bounds(bez({0, 0}, {10, 20}, {20, 40}, {30, 60}), "line");
  expect_tight_bounds(bez({5, 0}, {5, 80}, {5, -30}, {5, 10}), "vertical, overshooting");
  // x(t) = (2t − 1)³ scaled: a double root of x' at t = 1/2 that is not an extremum.
  expect_tight_bounds(bez({-1, 0}, {1, 1}, {-1, 2}, {1, 3}), "double root");
  const Cubic point = bez({7, 8}, {7, 8}, {7, 8}, {7, 8});
  expect_tight_bounds(point, "point");
  EXPECT_EQ(point.bounds().min, Vec2(7, 8));
  EXPECT_EQ(point.bounds().max, Vec2(7, 8));
}

TEST(CubicBounds, HullBoundsAreTheControlPoints) {
  const Cubic c = bez({0, 5}, {-3, 9}, {12, -4}, {6, 1});
  const Box2 hull = c.hull_bounds();
  EXPECT_EQ(hull.min, Vec2(-3, -4));
  EXPECT_EQ(hull.max, Vec2(12, 9));
}

// ---------------------------------------------------------------------------------------------
// Closest point

RefPoint ref_second_derivative(const Cubic& c, Real t) {
  RefPoint r{0, 0};
  for (int i = 0; i < 2; ++i) {
    const Real w = 6 * (i == 0 ? 1 - t : t);
    r.x += w * (Real(c.p[i + 2].x) - 2 * Real(c.p[i + 1].x) + c.p[i].x);
    r.y += w * (Real(c.p[i + 2].y) - 2 * Real(c.p[i + 1].y) + c.p[i].y);
  }
  return r;
}

// Global minimum of |B(t) − q|: every local minimum of 4096 samples (the ends included),
// refined by golden-section search on the distance between the neighbouring samples and then
// by Newton steps on the slope, each kept only if it brings the point closer. Golden section
// needs no derivative, so it also converges where the slope is zero at an end (zero handles) or
// the distance has a V (a query on the curve); everything is in long double.
struct Oracle {
  double distance;     // the refined global minimum
  double best_sample;  // the best of the raw samples (an upper bound on any correct answer)
};

Oracle oracle_closest(const Cubic& c, Vec2 q) {
  const int n = 4096;
  std::vector<Real> d(n + 1);
  for (int k = 0; k <= n; ++k) d[static_cast<std::size_t>(k)] = ref_distance(c, Real(k) / n, q);
  const Real best_sample = *std::min_element(d.begin(), d.end());
  // |B'| ≤ 3·(longest control polygon edge), so within a sample of a sample minimum the curve
  // gets at most that × 1/n closer: minima that cannot beat the best so far are skipped.
  Real lipschitz = 0;
  for (int i = 0; i < 3; ++i)
    lipschitz = std::max<Real>(lipschitz, 3 * distance(c.p[i], c.p[i + 1]));
  std::vector<int> minima;
  for (int k = 0; k <= n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (k > 0 && !(d[i] < d[i - 1])) continue;
    if (k < n && !(d[i] <= d[i + 1])) continue;
    minima.push_back(k);
  }
  std::sort(minima.begin(), minima.end(), [&](int a, int b) {
    return d[static_cast<std::size_t>(a)] < d[static_cast<std::size_t>(b)];
  });
  Real best = best_sample;
  for (int k : minima) {
    if (d[static_cast<std::size_t>(k)] - lipschitz / n > best) break;
    Real lo = Real(std::max(k - 1, 0)) / n, hi = Real(std::min(k + 1, n)) / n;
    const Real g = (std::sqrt(Real(5)) - 1) / 2;
    for (int it = 0; it < 120; ++it) {
      const Real m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
      if (ref_distance(c, m1, q) < ref_distance(c, m2, q)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    Real t = (lo + hi) / 2, dt = ref_distance(c, t, q);
    for (int it = 0; it < 5; ++it) {
      const RefPoint p = ref_eval(c, t), d1 = ref_derivative(c, t),
                     d2 = ref_second_derivative(c, t);
      const Real rx = p.x - q.x, ry = p.y - q.y;
      const Real slope = rx * d1.x + ry * d1.y;
      const Real curvature = d1.x * d1.x + d1.y * d1.y + rx * d2.x + ry * d2.y;
      if (!(curvature > 0)) break;
      const Real next = std::clamp(t - slope / curvature, Real(0), Real(1));
      const Real dn = ref_distance(c, next, q);
      if (!(dn < dt)) break;
      t = next;
      dt = dn;
    }
    best = std::min(best, dt);
  }
  return {static_cast<double>(best), static_cast<double>(best_sample)};
}

// A second, independent global search: branch and bound on sub-curves. A sub-curve lies in the
// convex hull of its control points, so the distance from q to that hull bounds the distance
// to the sub-curve from below; sub-curves whose bound cannot beat the best curve point found so
// far (within 1e-13 px) are dropped, the others halved. Unlike sampling it cannot step over a
// minimum, however narrow (folds at cusps, where two minima lie within one sample).
Real segment_distance(RefPoint a, RefPoint b, Vec2 q) {
  const Real dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  Real s = len2 > 0 ? ((q.x - a.x) * dx + (q.y - a.y) * dy) / len2 : 0;
  s = std::clamp(s, Real(0), Real(1));
  return std::hypot(a.x + s * dx - q.x, a.y + s * dy - q.y);
}

Real hull_distance(const std::array<RefPoint, 4>& p, Vec2 q) {
  // Inside the hull iff inside one of the triangles of three control points. Degenerate
  // (zero-area) triangles are skipped: their inside is a segment, which the edges below cover.
  auto side = [&](RefPoint a, RefPoint b) {
    return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
  };
  for (int skip = 0; skip < 4; ++skip) {
    RefPoint t[3];
    for (int i = 0, k = 0; i < 4; ++i) {
      if (i != skip) t[k++] = p[static_cast<std::size_t>(i)];
    }
    const Real area = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[1].y - t[0].y) * (t[2].x - t[0].x);
    if (area == 0) continue;
    const Real s0 = side(t[0], t[1]), s1 = side(t[1], t[2]), s2 = side(t[2], t[0]);
    if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0;
  }
  Real best = std::numeric_limits<Real>::max();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) best = std::min(best, segment_distance(p[i], p[j], q));
  }
  return best;
}

Real branch_and_bound_closest(const Cubic& c, Vec2 q) {
  auto dist = [&](RefPoint p) { return std::hypot(p.x - q.x, p.y - q.y); };
  std::array<RefPoint, 4> root;
  for (std::size_t i = 0; i < 4; ++i) root[i] = {c.p[i].x, c.p[i].y};
  Real best = std::min(dist(root[0]), dist(root[3]));
  struct Item {
    std::array<RefPoint, 4> p;
    int depth;
  };
  std::vector<Item> stack = {{root, 0}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (it.depth >= 60 || hull_distance(it.p, q) >= best - 1e-13L) continue;
    auto mid = [](RefPoint a, RefPoint b) { return RefPoint{(a.x + b.x) / 2, (a.y + b.y) / 2}; };
    const RefPoint a = mid(it.p[0], it.p[1]), b = mid(it.p[1], it.p[2]), e = mid(it.p[2], it.p[3]);
    const RefPoint d0 = mid(a, b), d1 = mid(b, e), m = mid(d0, d1);
    best = std::min(best, dist(m));
    stack.push_back({{it.p[0], a, d0, m}, it.depth + 1});
    stack.push_back({{m, d1, e, it.p[3]}, it.depth + 1});
  }
  return best;
}

TEST(ClosestPoint, MatchesOraclesOnRandomAndDegenerateCubics) {
  CurveFactory f(9);
  const int curves = 1800;  // 200 of each family
  int checked = 0, failures = 0;
  double worst = 0.0;
  for (int i = 0; i < curves; ++i) {
    std::string family;
    const Cubic c = f.any(i, &family);
    // Queries: anywhere near, on the curve, just off it, far away, at a control point.
    const Vec2 on = c.eval(f.uniform(0.0, 1.0));
    const Vec2 queries[] = {f.point(-100, 612),  f.point(-100, 612),   on,
                            on + f.point(-2, 2), f.point(-5000, 5000), c.p[1]};
    for (const Vec2& q : queries) {
      const ClosestPoint cp = closest_point(c, q);
      // Both searches return distances of actual curve points, so the smaller is the better
      // oracle: sampling fails only on folds narrower than a sample, which the bound catches.
      const Oracle o = oracle_closest(c, q);
      const double bound = static_cast<double>(branch_and_bound_closest(c, q));
      const double oracle = std::min(o.distance, bound);
      ++checked;
      const double err = std::abs(cp.distance - oracle);
      worst = std::max(worst, err);
      const bool ok = err <= 1e-9 && cp.distance <= o.best_sample + 1e-12 && cp.t >= 0.0 &&
                      cp.t <= 1.0 && cp.point == c.eval(cp.t) &&
                      std::abs(cp.distance - distance(cp.point, q)) <= 1e-12;
      if (!ok && ++failures <= 10) {
        ADD_FAILURE() << family << " " << describe(c) << " q=(" << q.x << ", " << q.y
                      << "): got t=" << cp.t << " d=" << cp.distance
                      << ", sampling oracle d=" << o.distance << " (best sample " << o.best_sample
                      << "), branch and bound d=" << bound;
      }
    }
  }
  EXPECT_EQ(failures, 0) << "of " << checked << " queries; worst |error| " << worst << " px";
  std::ostringstream w;
  w << worst;
  RecordProperty("worst_error_px", w.str());
}

TEST(ClosestPoint, ExactCases) {
  // All four points equal: every t is closest; the answer is the point itself at t = 0.
  const Cubic point = bez({3, 4}, {3, 4}, {3, 4}, {3, 4});
  const ClosestPoint a = closest_point(point, {0, 0});
  EXPECT_EQ(a.point, Vec2(3, 4));
  EXPECT_DOUBLE_EQ(a.distance, 5.0);
  // Straight horizontal line: the foot of the perpendicular, and the ends beyond it.
  const Cubic line = bez({0, 0}, {10, 0}, {20, 0}, {30, 0});
  const ClosestPoint b = closest_point(line, {12, 7});
  EXPECT_NEAR(b.t, 0.4, 1e-15);
  EXPECT_NEAR(b.distance, 7.0, 1e-12);
  const ClosestPoint e = closest_point(line, {40, 0});
  EXPECT_EQ(e.t, 1.0);
  EXPECT_EQ(e.point, Vec2(30, 0));
  EXPECT_EQ(closest_point(line, {-3, 4}).t, 0.0);
  // A query on the curve is at distance ~0.
  const Cubic s = bez({0, 0}, {100, 200}, {200, -200}, {300, 0});
  for (double t : {0.0, 0.1, 0.37, 0.5, 0.99, 1.0}) {
    EXPECT_LT(closest_point(s, s.eval(t)).distance, 1e-12) << t;
  }
  // Behind a cusp the cusp itself is closest. B'(1/2) = 0 for (0,0) (1,1) (0,1) (−1,0)…: take
  // P3 = P0 + P1 − P2, which makes B'(1/2) = 0.
  const Cubic cusp = bez({0, 0}, {100, 100}, {0, 100}, {100, 0});
  const Vec2 tip = cusp.eval(0.5);
  ASSERT_LT(norm(cusp.derivative(0.5)), 1e-12);
  const ClosestPoint k = closest_point(cusp, tip + Vec2{0, 10});
  EXPECT_NEAR(k.t, 0.5, 1e-9);
  EXPECT_NEAR(k.distance, 10.0, 1e-9);
}

}  // namespace
}  // namespace dcshape
