// Cubic segment geometry.
//
// Index: de Casteljau helpers · eval/derivative/second_derivative · split · sample ·
// MinimumFinder (Bernstein root isolation + safeguarded Newton, shared by the two below) ·
// arc_length (adaptive Gauss–Legendre, split at speed minima) · bounds (derivative roots) ·
// closest_point (minima of the squared distance).
#include "dcshape/model/cubic.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dcshape {

namespace {

// (1−t)·a + t·b rather than a + t·(b − a): the former is exact at both t = 0 and t = 1, which
// is what makes eval(1) == p[3] and the shared point of split() bitwise reproducible.
constexpr Vec2 mix(Vec2 a, Vec2 b, double t) { return a * (1.0 - t) + b * t; }

// The full de Casteljau triangle at t; eval and split share it so that split(t)'s common point
// is bitwise equal to eval(t). It is kept out of line because the compiler may fuse a·b + c into
// one FMA differently in each place it inlines it (the build enables -mfma), which would make
// eval(t) differ by an ulp between call sites and from split(t); one compiled copy gives one
// answer.
struct Casteljau {
  Vec2 a, b, c;  // first level
  Vec2 d, e;     // second level
  Vec2 f;        // the point
};

[[gnu::noinline]] Casteljau casteljau(const std::array<Vec2, 4>& p, double t) {
  Casteljau k;
  k.a = mix(p[0], p[1], t);
  k.b = mix(p[1], p[2], t);
  k.c = mix(p[2], p[3], t);
  k.d = mix(k.a, k.b, t);
  k.e = mix(k.b, k.c, t);
  k.f = mix(k.d, k.e, t);
  return k;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Evaluation

Vec2 Cubic::eval(double t) const { return casteljau(p, t).f; }

Vec2 Cubic::derivative(double t) const {
  // The derivative is the quadratic Bézier on the control-point differences, times 3.
  const Vec2 d0 = p[1] - p[0], d1 = p[2] - p[1], d2 = p[3] - p[2];
  return mix(mix(d0, d1, t), mix(d1, d2, t), t) * 3.0;
}

Vec2 Cubic::second_derivative(double t) const {
  const Vec2 e0 = p[2] - p[1] * 2.0 + p[0];
  const Vec2 e1 = p[3] - p[2] * 2.0 + p[1];
  return mix(e0, e1, t) * 6.0;
}

std::array<Cubic, 2> Cubic::split(double t) const {
  const Casteljau k = casteljau(p, t);
  return {Cubic{{p[0], k.a, k.d, k.f}}, Cubic{{k.f, k.e, k.c, p[3]}}};
}

std::vector<Vec2> Cubic::sample(int n) const {
  assert(n >= 1);
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  // k / n is exactly 0 and 1 at the ends, and eval is exact there.
  for (int k = 0; k <= n; ++k) out.push_back(eval(static_cast<double>(k) / n));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Minima of the distance and of the speed
//
// Both the arc length (it splits at speed minima) and the closest point need every t ∈ [0, 1]
// where a polynomial of degree ≤ 5 crosses from negative to positive: f = (B − q)·B' (half the
// derivative of the squared distance) or g = B'·B'' (half that of the squared speed). A fixed
// sampling grid can step over two roots that lie close together (tiny loops, near-cusps).
// Instead, Descartes' rule of signs on Bernstein coefficients bounds the number of roots in an
// interval by the number of sign changes, with equal parity; bisecting until each interval
// shows zero or one change isolates every simple root (Lane & Riesenfeld 1981; Mourrain,
// Rouillier & Roy 2005 for the Bernstein form of the rule). Each isolated rising root is
// polished by Newton's method, safeguarded by bisection.
//
// The coefficients of each interval are computed from the control points of the sub-curve
// over it (by de Casteljau), not by subdividing the coefficients of the whole segment: those
// carry an absolute round-off of ~1e-16 × |P|² (~1e-11 for a 500 px segment), which swamps f
// near a cusp or a fold, where f is tiny, and left roots ~1e-8 px off in testing. The
// sub-curve's differences P_{i+1} − P_i are accurate relative to their own small size. For the
// same reason Newton evaluates f from the curve, not from a power basis.

namespace {

// Point and derivatives at t from one de Casteljau triangle.
struct Jet {
  Vec2 p, d1, d2;
};

// Inline (unlike casteljau): Newton's steps need no bitwise agreement with eval.
Jet jet(const Cubic& c, double t) {
  const Vec2 a = mix(c.p[0], c.p[1], t), b = mix(c.p[1], c.p[2], t), e = mix(c.p[2], c.p[3], t);
  const Vec2 d0 = mix(a, b, t), d1 = mix(b, e, t);
  return {mix(d0, d1, t), (d1 - d0) * 3.0, (a - b * 2.0 + e) * 6.0};
}

enum class Objective {
  kDistance,  // minima of |B(t) − q|²: rising roots of f = (B − q)·B', degree 5
  kSpeed,     // minima of |B'(t)|²: rising roots of g = B'·B'', degree 3
};

constexpr int kMaxDegree = 5;
// Bisection depth 48 (intervals of 3.6e-15 in t) is reached only around a cluster of roots (a
// minimum and a maximum about to merge), where any t of the interval is as good as the exact
// root to within |B'|·3.6e-15 px. The budget bounds the work when the polynomial is pure
// round-off (control points equal to within ~1e-13 px), where every t is equally good.
constexpr int kMaxIsolationDepth = 48;
constexpr int kIsolationBudget = 256;
// Only leaves report, at most two roots each, and fewer than `budget` splits make at most
// `budget` leaves, so this cannot overflow.
constexpr int kMaxRoots = 2 * kIsolationBudget;

struct RootList {
  int count = 0;
  double t[kMaxRoots];  // nondecreasing

  void add(double v) {
    assert(count < kMaxRoots);
    t[count++] = v;
  }
};

// Finds the minima of one objective on one segment (a small solver: construct, then find()).
class MinimumFinder {
 public:
  MinimumFinder(const Cubic& c, Objective objective, Vec2 q = {})
      : c_(c),
        objective_(objective),
        q_(q),
        third_((c.p[3] - c.p[2] * 3.0 + c.p[1] * 3.0 - c.p[0]) * 6.0) {}

  // Every rising root in [0, 1), in nondecreasing order. Where a cluster of roots cannot be
  // separated, its centre is reported instead.
  RootList find() const;

 private:
  int degree() const { return objective_ == Objective::kDistance ? 5 : 3; }
  // Bernstein coefficients, up to a positive factor, of the objective's derivative on the part
  // of the curve that `sub` covers. Reparametrizing a part [a, b] to [0, 1] scales f by b − a
  // and g by (b − a)³, which does not change signs.
  void coefficients(const Cubic& sub, double* b) const;
  // The objective's derivative and its own derivative at t, on the whole curve.
  void eval(double t, double& f, double& df) const;
  double refine(double lo, double hi) const;

  const Cubic& c_;
  Objective objective_;
  Vec2 q_;
  Vec2 third_;  // the third derivative (constant)
};

void MinimumFinder::coefficients(const Cubic& sub, double* b) const {
  const Vec2 e[3] = {sub.p[1] - sub.p[0], sub.p[2] - sub.p[1], sub.p[3] - sub.p[2]};
  if (objective_ == Objective::kDistance) {
    // (B − q)·(B'/3), a Bernstein product of degrees 3 and 2:
    // b_k = Σ_{i+j=k} C(3,i)·C(2,j)/C(5,k) · Q_i·E_j.
    const Vec2 Q[4] = {sub.p[0] - q_, sub.p[1] - q_, sub.p[2] - q_, sub.p[3] - q_};
    b[0] = dot(Q[0], e[0]);
    b[1] = (3.0 * dot(Q[1], e[0]) + 2.0 * dot(Q[0], e[1])) / 5.0;
    b[2] = (3.0 * dot(Q[2], e[0]) + 6.0 * dot(Q[1], e[1]) + dot(Q[0], e[2])) / 10.0;
    b[3] = (dot(Q[3], e[0]) + 6.0 * dot(Q[2], e[1]) + 3.0 * dot(Q[1], e[2])) / 10.0;
    b[4] = (2.0 * dot(Q[3], e[1]) + 3.0 * dot(Q[2], e[2])) / 5.0;
    b[5] = dot(Q[3], e[2]);
  } else {
    // (B'/3)·(B''/6), degrees 2 and 1: b_k = Σ_{i+j=k} C(2,i)·C(1,j)/C(3,k) · E_i·F_j.
    const Vec2 f[2] = {e[1] - e[0], e[2] - e[1]};
    b[0] = dot(e[0], f[0]);
    b[1] = (2.0 * dot(e[1], f[0]) + dot(e[0], f[1])) / 3.0;
    b[2] = (dot(e[2], f[0]) + 2.0 * dot(e[1], f[1])) / 3.0;
    b[3] = dot(e[2], f[1]);
  }
}

void MinimumFinder::eval(double t, double& f, double& df) const {
  const Jet j = jet(c_, t);
  if (objective_ == Objective::kDistance) {
    const Vec2 r = j.p - q_;
    f = dot(r, j.d1);
    df = dot(j.d1, j.d1) + dot(r, j.d2);
  } else {
    f = dot(j.d1, j.d2);
    df = dot(j.d2, j.d2) + dot(j.d1, third_);
  }
}

// The root in [lo, hi], where isolation found exactly one, rising. Newton steps that leave the
// bracket are replaced by bisection, so this converges to machine precision in at most ~60
// steps, and usually in 3–6.
double MinimumFinder::refine(double lo, double hi) const {
  double t = 0.5 * (lo + hi);
  for (int iter = 0; iter < 64; ++iter) {
    double f, df;
    eval(t, f, df);
    if (f == 0.0) return t;
    if (f < 0.0) {
      lo = t;
    } else {
      hi = t;
    }
    double next = t - f / df;
    // Also catches df == 0 and NaN: the comparisons are false.
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) <= 0x1p-53 || next == lo || next == hi) return next;
    t = next;
  }
  return t;
}

RootList MinimumFinder::find() const {
  // The curve over [lo, lo + width] is kept as plain doubles: Cubic and Vec2 zero-initialize,
  // and zeroing the whole stack on every call would cost more than a typical search.
  struct Interval {
    double xy[8];
    double lo, width;
    int depth;

    static Interval make(const Cubic& sub, double lo, double width, int depth) {
      Interval iv;
      for (int i = 0; i < 4; ++i) {
        iv.xy[2 * i] = sub.p[static_cast<std::size_t>(i)].x;
        iv.xy[2 * i + 1] = sub.p[static_cast<std::size_t>(i)].y;
      }
      iv.lo = lo;
      iv.width = width;
      iv.depth = depth;
      return iv;
    }
    Cubic curve() const {
      return Cubic{
          {Vec2{xy[0], xy[1]}, Vec2{xy[2], xy[3]}, Vec2{xy[4], xy[5]}, Vec2{xy[6], xy[7]}}};
    }
  };
  const int n = degree();
  RootList roots;
  // Depth-first, left half first, so leaves come in increasing t; the stack holds at most one
  // pending sibling per level.
  Interval stack[kMaxIsolationDepth + 2];
  int top = 0;
  stack[top++] = Interval::make(c_, 0.0, 1.0, 0);
  int budget = kIsolationBudget;
  // Sign of the last nonzero coefficient of the previous leaf. Neighbouring leaves compute the
  // value at their shared end separately, so a root right there can show up only as a sign
  // change from one leaf to the next.
  double previous = 0.0;
  while (top > 0) {
    const Interval iv = stack[--top];
    const Cubic sub = iv.curve();
    double b[kMaxDegree + 1];
    coefficients(sub, b);
    int changes = 0;
    double first = 0.0, last = 0.0;
    for (int i = 0; i <= n; ++i) {
      if (b[i] == 0.0) continue;
      if (first == 0.0) first = b[i];
      if (last != 0.0 && (b[i] < 0.0) != (last < 0.0)) ++changes;
      last = b[i];
    }
    if (changes >= 2 && iv.depth < kMaxIsolationDepth && --budget > 0) {
      const std::array<Cubic, 2> halves = sub.split(0.5);
      const double half = 0.5 * iv.width;
      stack[top++] = Interval::make(halves[1], iv.lo + half, half, iv.depth + 1);
      stack[top++] = Interval::make(halves[0], iv.lo, half, iv.depth + 1);
      continue;
    }
    // A leaf. A zero first coefficient is a root at lo; whether it rises is not worth checking
    // (a spurious candidate costs one evaluation).
    if (b[0] == 0.0 || (previous < 0.0 && first > 0.0)) roots.add(iv.lo);
    if (changes == 1 && first < 0.0) roots.add(refine(iv.lo, iv.lo + iv.width));
    if (changes >= 2) roots.add(iv.lo + 0.5 * iv.width);  // an unseparated cluster
    if (last != 0.0) previous = last;
  }
  return roots;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Arc length

namespace {

// 8-point Gauss–Legendre on [−1, 1]: nodes ±x[i], weights w[i]. Exact for degree ≤ 15.
constexpr double kGaussX[4] = {0.18343464249564980495, 0.52553240991632898583,
                               0.79666647741362673962, 0.96028985649753623166};
constexpr double kGaussW[4] = {0.36268378337836198295, 0.31370664587788728728,
                               0.22238103445337447053, 0.10122853629037625922};

double gauss_speed(const Cubic& c, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double dx = half * kGaussX[i];
    sum += kGaussW[i] * (norm(c.derivative(mid - dx)) + norm(c.derivative(mid + dx)));
  }
  return sum * half;
}

// Classic adaptive bisection: accept a panel when its two halves agree with the whole. The
// speed is smooth on each piece between speed minima (see arc_length), so the estimate is
// honest there. Depth is capped so a tolerance below round-off cannot run away.
constexpr int kMinDepth = 2;   // never trust one panel: a symmetric curve can fool the estimate
constexpr int kMaxDepth = 40;  // panels of 2^-40 in t: far below any pixel tolerance

double adaptive_length(const Cubic& c, double a, double b, double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss_speed(c, a, m);
  const double right = gauss_speed(c, m, b);
  const double both = left + right;
  const double diff = std::abs(both - whole);
  // Non-finite control points: bisecting would not converge, only recurse 2^40 times.
  if (!std::isfinite(both)) return both;
  // The second test is a round-off floor: two estimates of a smooth panel cannot agree better
  // than a few ulps of the value, so asking for more only burns depth.
  if (depth >= kMinDepth && (diff <= tol || diff <= 1e-14 * both)) return both;
  if (depth >= kMaxDepth) return both;
  return adaptive_length(c, a, m, left, 0.5 * tol, depth + 1) +
         adaptive_length(c, m, b, right, 0.5 * tol, depth + 1);
}

}  // namespace

double Cubic::arc_length(double tol) const { return arc_length(0.0, 1.0, tol); }

double Cubic::arc_length(double t0, double t1, double tol) const {
  assert(0.0 <= t0 && t0 <= t1 && t1 <= 1.0);
  if (!(t1 > t0)) return 0.0;
  tol = std::max(tol, 0.0);
  // Near a (near-)cusp the speed |B'| has a sharp V. A panel with the V close to one of its ends
  // fools the adaptive test: the whole and both halves miss the same sliver under the V and
  // agree, off by up to |B''|·δ² px for a V at distance δ from the panel end. Splitting at the
  // speed minima puts every V at a panel end, where the speed is smooth on each side.
  const RootList minima = MinimumFinder(*this, Objective::kSpeed).find();

  double breaks[kMaxRoots + 2];
  int count = 0;
  breaks[count++] = t0;
  for (int i = 0; i < minima.count; ++i) {
    if (minima.t[i] > breaks[count - 1] && minima.t[i] < t1) breaks[count++] = minima.t[i];
  }
  breaks[count++] = t1;
  const double piece_tol = tol / (count - 1);
  double length = 0.0;
  for (int i = 0; i + 1 < count; ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    length += adaptive_length(*this, a, b, gauss_speed(*this, a, b), piece_tol, 0);
  }
  return length;
}

// ---------------------------------------------------------------------------------------------
// Bounds

namespace {

// Adds the curve's points at the roots in (0, 1) of a·t² + b·t + c (one coordinate of B'/3).
// The cancellation-free form q = −(b + sign(b)·√disc)/2, roots q/a and c/q, needs no threshold
// for "a is almost zero": then q/a is huge (outside [0, 1]) and c/q is the accurate linear root.
// Adding a point of the curve can never make the box wrong, only less tight, so borderline cases
// (a slightly negative discriminant from round-off) simply add the vertex −b/2a as well.
void add_derivative_roots(const Cubic& cubic, double a, double b, double c, Box2& box) {
  auto add = [&](double t) {
    if (t > 0.0 && t < 1.0) box.add(cubic.eval(t));
  };
  if (a == 0.0) {
    if (b != 0.0) add(-c / b);
    return;
  }
  const double disc = std::max(b * b - 4.0 * a * c, 0.0);
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  add(q / a);
  if (q != 0.0) add(c / q);
}

}  // namespace

Box2 Cubic::bounds() const {
  Box2 box;
  box.add(p[0]);
  box.add(p[3]);
  // B'(t)/3 = (1−t)²·d0 + 2(1−t)t·d1 + t²·d2 = a·t² + b·t + c, per coordinate.
  const Vec2 d0 = p[1] - p[0], d1 = p[2] - p[1], d2 = p[3] - p[2];
  const Vec2 a = d0 - d1 * 2.0 + d2;
  const Vec2 b = (d1 - d0) * 2.0;
  add_derivative_roots(*this, a.x, b.x, d0.x, box);
  add_derivative_roots(*this, a.y, b.y, d0.y, box);
  return box;
}

Box2 Cubic::hull_bounds() const {
  Box2 box;
  for (const Vec2& q : p) box.add(q);
  return box;
}

// ---------------------------------------------------------------------------------------------
// Closest point
//
// The interior minima of |B(t) − q| are the rising roots of f = (B − q)·B' (see above).
// Candidates are those and both ends; the best is chosen by evaluating the curve itself, so the
// answer is the distance of an actual curve point.

ClosestPoint closest_point(const Cubic& c, Vec2 q) {
  ClosestPoint best;
  best.t = 0.0;
  best.point = c.p[0];
  double best_d2 = squared_norm(c.p[0] - q);
  // Strict comparison: among equally close candidates the smallest t wins.
  auto consider = [&](double t) {
    const Vec2 pt = c.eval(t);
    const double d2 = squared_norm(pt - q);
    if (d2 < best_d2) {
      best_d2 = d2;
      best.t = t;
      best.point = pt;
    }
  };
  const RootList minima = MinimumFinder(c, Objective::kDistance, q).find();
  for (int i = 0; i < minima.count; ++i) consider(minima.t[i]);
  consider(1.0);
  best.distance = std::sqrt(best_d2);
  return best;
}

}  // namespace dcshape
