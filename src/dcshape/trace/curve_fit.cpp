// Index: corners of a chain · tangents at a run's ends · Schneider's recursive fit (chord-length
// parameters, the least-squares handles, Newton reparameterization, the split) · closed chains.
#include "dcshape/trace/curve_fit.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <tuple>

namespace dcshape {

namespace {

Vec2 unit(Vec2 v) {
  const double l = norm(v);
  return l > 0.0 ? v / l : Vec2{1.0, 0.0};
}

double bernstein(int i, double t) {
  const double s = 1.0 - t;
  switch (i) {
    case 0: return s * s * s;
    case 1: return 3.0 * t * s * s;
    case 2: return 3.0 * t * t * s;
    default: return t * t * t;
  }
}

class Fitter {
 public:
  Fitter(const std::vector<Vec2>& d, const CurveFitOptions& o) : d_(d), o_(o) {}

  FittedPath out;

  // Fits points [first, last] with end tangents t1 (at first, pointing along the run) and t2 (at
  // last, pointing back), appending the control points after d[first] (already in `out`).
  void fit(int first, int last, Vec2 t1, Vec2 t2) {
    const int n = last - first + 1;
    const double span = distance(d_[std::size_t(first)], d_[std::size_t(last)]);
    if (span == 0.0 && n >= 4) {
      // A run that comes back to its start (a loop): split at its farthest point first.
      int far = first + 1;
      for (int i = first + 1; i < last; ++i)
        if (distance(d_[std::size_t(i)], d_[std::size_t(first)]) > distance(d_[std::size_t(far)], d_[std::size_t(first)])) far = i;
      const Vec2 centre = unit(d_[std::size_t(far - 1)] - d_[std::size_t(far + 1)]);
      fit(first, far, t1, centre);
      out.smooth_joint.push_back(true);
      fit(far, last, -centre, t2);
      return;
    }
    if (n == 2 || span == 0.0) {
      const double third = span / 3.0;
      emit({d_[std::size_t(first)], d_[std::size_t(first)] + t1 * third, d_[std::size_t(last)] + t2 * third, d_[std::size_t(last)]});
      return;
    }
    std::vector<double> u = chord_lengths(first, last);
    Cubic bez = handles(first, last, u, t1, t2);
    auto [err, split] = worst(first, last, bez, u);
    if (err <= o_.tolerance) {
      emit(bez);
      return;
    }
    if (err <= 4.0 * o_.tolerance) {
      for (int i = 0; i < o_.newton_iterations; ++i) {
        reparameterize(first, last, bez, u);
        bez = handles(first, last, u, t1, t2);
        std::tie(err, split) = worst(first, last, bez, u);
        if (err <= o_.tolerance) {
          emit(bez);
          return;
        }
      }
    }
    const Vec2 centre = unit(d_[std::size_t(split - 1)] - d_[std::size_t(split + 1)]);
    fit(first, split, t1, centre);
    out.smooth_joint.push_back(true);
    fit(split, last, -centre, t2);
  }

  void emit(const Cubic& c) {
    out.points.push_back(c.p[1]);
    out.points.push_back(c.p[2]);
    out.points.push_back(c.p[3]);
  }

 private:
  std::vector<double> chord_lengths(int first, int last) const {
    std::vector<double> u{0.0};
    for (int i = first + 1; i <= last; ++i) u.push_back(u.back() + distance(d_[std::size_t(i)], d_[std::size_t(i - 1)]));
    const double total = u.back();
    for (double& v : u) v = total > 0.0 ? v / total : 0.0;
    return u;
  }

  // The handles' lengths along t1 and t2 that fit the points best (Schneider's 2 × 2 system);
  // a third of the span when it is singular or gives a handle too short (or backwards).
  Cubic handles(int first, int last, const std::vector<double>& u, Vec2 t1, Vec2 t2) const {
    const Vec2 a = d_[std::size_t(first)], b = d_[std::size_t(last)];
    double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
    for (int i = first; i <= last; ++i) {
      const double t = u[std::size_t(i - first)];
      const Vec2 a0 = t1 * bernstein(1, t), a1 = t2 * bernstein(2, t);
      c00 += dot(a0, a0);
      c01 += dot(a0, a1);
      c11 += dot(a1, a1);
      const Vec2 rest = d_[std::size_t(i)] - (a * (bernstein(0, t) + bernstein(1, t)) + b * (bernstein(2, t) + bernstein(3, t)));
      x0 += dot(a0, rest);
      x1 += dot(a1, rest);
    }
    const double det = c00 * c11 - c01 * c01;
    const double span = distance(a, b);
    double l1 = 0, l2 = 0;
    if (std::fabs(det) > 1e-12 * std::max(1.0, c00 * c11)) {
      l1 = (x0 * c11 - x1 * c01) / det;
      l2 = (c00 * x1 - c01 * x0) / det;
    }
    const double eps = 1e-6 * span;
    if (!(l1 > eps) || !(l2 > eps) || l1 > 2.0 * span + 10.0 || l2 > 2.0 * span + 10.0) l1 = l2 = span / 3.0;
    return Cubic{{a, a + t1 * l1, b + t2 * l2, b}};
  }

  std::pair<double, int> worst(int first, int last, const Cubic& c, const std::vector<double>& u) const {
    double err = 0.0;
    int split = (first + last) / 2;
    for (int i = first + 1; i < last; ++i) {
      const double e = distance(c.eval(u[std::size_t(i - first)]), d_[std::size_t(i)]);
      if (e > err) err = e, split = i;
    }
    return {err, split};
  }

  void reparameterize(int first, int last, const Cubic& c, std::vector<double>& u) const {
    for (int i = first; i <= last; ++i) {
      double& t = u[std::size_t(i - first)];
      const Vec2 q = c.eval(t) - d_[std::size_t(i)], q1 = c.derivative(t), q2 = c.second_derivative(t);
      const double den = dot(q1, q1) + dot(q, q2);
      if (den != 0.0) t = std::clamp(t - dot(q, q1) / den, 0.0, 1.0);
    }
  }

  const std::vector<Vec2>& d_;
  const CurveFitOptions& o_;
};

// The point at least `reach` pixels of polyline before (step −1) or after (+1) point i, or the
// chain's end; wraps around a closed chain (first == last point).
int reach_index(const std::vector<Vec2>& d, int i, int step, double reach, bool closed) {
  const int n = int(d.size()) - (closed ? 1 : 0);
  double walked = 0.0;
  int j = i;
  for (int k = 0; k < n - 1; ++k) {
    int next = j + step;
    if (closed) next = (next % n + n) % n;
    else if (next < 0 || next >= int(d.size())) return j;
    walked += distance(d[std::size_t(j)], d[std::size_t(next)]);
    j = next;
    if (walked >= reach) break;
  }
  return j;
}

// The turn at each point (radians, 0 straight) over `reach` pixels either side.
std::vector<double> turns(const std::vector<Vec2>& d, double reach, bool closed) {
  std::vector<double> a(d.size(), 0.0);
  const int n = int(d.size()) - (closed ? 1 : 0);
  for (int i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const Vec2 p = d[std::size_t(i)];
    const Vec2 back = p - d[std::size_t(reach_index(d, i, -1, reach, closed))];
    const Vec2 ahead = d[std::size_t(reach_index(d, i, +1, reach, closed))] - p;
    if (norm(back) == 0.0 || norm(ahead) == 0.0) continue;
    a[std::size_t(i)] = std::acos(std::clamp(dot(unit(back), unit(ahead)), -1.0, 1.0));
  }
  return a;
}

// Corners: local maxima of the turn above the threshold, at least `reach` apart (the sharper
// first).
std::vector<int> corners(const std::vector<Vec2>& d, const CurveFitOptions& o, bool closed) {
  const std::vector<double> a = turns(d, o.corner_reach, closed);
  const double limit = o.corner_angle_deg * std::numbers::pi / 180.0;
  std::vector<int> order;
  const int n = int(d.size()) - (closed ? 1 : 0);
  for (int i = 0; i < n; ++i)
    if (a[std::size_t(i)] > limit) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return a[std::size_t(x)] > a[std::size_t(y)] || (a[std::size_t(x)] == a[std::size_t(y)] && x < y); });
  std::vector<int> kept;
  for (int i : order) {
    bool near = false;
    for (int k : kept) {
      const int gap = std::abs(i - k);
      const int wrapped = closed ? std::min(gap, n - gap) : gap;
      if (wrapped < 3) near = true;
    }
    if (!near) kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// The unit tangent leaving point `at` toward the run's inside (step +1 forward, −1 back), from
// the point about 2.5 px along: a point's neighbours alone are noisy.
Vec2 end_tangent(const std::vector<Vec2>& d, int at, int step, int limit) {
  double walked = 0.0;
  int j = at;
  while (j != limit && walked < 2.5) {
    walked += distance(d[std::size_t(j)], d[std::size_t(j + step)]);
    j += step;
  }
  return unit(d[std::size_t(j)] - d[std::size_t(at)]);
}

// Fits the runs between the cut points of an open polyline (cuts: increasing, including both
// ends); joints at cuts are corners.
void fit_runs(const std::vector<Vec2>& d, const std::vector<int>& cuts, const CurveFitOptions& o, FittedPath& out) {
  Fitter f(d, o);
  f.out.points.push_back(d[std::size_t(cuts.front())]);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const int a = cuts[k], b = cuts[k + 1];
    if (k > 0) f.out.smooth_joint.push_back(false);
    f.fit(a, b, end_tangent(d, a, +1, b), end_tangent(d, b, -1, a));
  }
  out = std::move(f.out);
}

}  // namespace

FittedPath fit_chain(const std::vector<Vec2>& chain, const CurveFitOptions& options) {
  assert(chain.size() >= 2);
  FittedPath out;
  const bool closed = chain.size() >= 4 && chain.front() == chain.back();
  if (!closed) {
    std::vector<int> cuts{0};
    for (int c : corners(chain, options, false))
      if (c > 0 && c + 1 < int(chain.size())) cuts.push_back(c);
    cuts.push_back(int(chain.size()) - 1);
    fit_runs(chain, cuts, options, out);
    return out;
  }
  // A closed chain starts at its sharpest corner, or, smooth all round, at its sharpest turn;
  // the seam is then a corner joint, or a smooth one whose tangent both ends share.
  const int n = int(chain.size()) - 1;
  std::vector<int> cs = corners(chain, options, true);
  int start = 0;
  if (!cs.empty()) {
    start = cs.front();
  } else {
    const std::vector<double> a = turns(chain, options.corner_reach, true);
    start = int(std::max_element(a.begin(), a.begin() + n) - a.begin());
  }
  std::vector<Vec2> d;
  for (int k = 0; k <= n; ++k) d.push_back(chain[std::size_t((start + k) % n)]);
  if (!cs.empty()) {
    std::vector<int> cuts{0};
    for (int c : cs) {
      const int at = ((c - start) % n + n) % n;
      if (at > 0) cuts.push_back(at);
    }
    cuts.push_back(n);
    std::sort(cuts.begin() + 1, cuts.end() - 1);
    fit_runs(d, cuts, options, out);
    return out;
  }
  // Smooth all round: one run whose end tangents are the seam's, shared.
  const Vec2 seam = unit(d[1] - d[std::size_t(n - 1)]);
  Fitter f(d, options);
  f.out.points.push_back(d.front());
  f.fit(0, n, seam, -seam);
  out = std::move(f.out);
  return out;
}

}  // namespace dcshape
