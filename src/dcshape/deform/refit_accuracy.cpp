#include "dcshape/deform/refit_accuracy.h"

#include <algorithm>
#include <cmath>

#include "dcshape/deform/refit.h"

namespace dcshape {

namespace {

double length(Vec2 a) { return std::sqrt(squared_norm(a)); }

double segment_distance2(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = squared_norm(ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return squared_norm(p - (a + t * ab));
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) { return std::sqrt(segment_distance2(p, a, b)); }

// Distance from p to the polyline pts (cumulative arc length cum), starting at vertex `hint`.
// From a vertex at distance r with the best distance d so far, every point within arc length
// r − d along the polyline is at least d away (the polyline is 1-Lipschitz in arc length), so
// the scan jumps to the edge where that arc length ends.
double distance_to_polyline(Vec2 p, const std::vector<Vec2>& pts, const std::vector<double>& cum, int hint) {
  const int m = int(pts.size());
  if (m == 1) return length(p - pts[0]);
  hint = std::clamp(hint, 0, m - 2);
  double best = segment_distance(p, pts[std::size_t(hint)], pts[std::size_t(hint) + 1]);
  // Forward: edges (i, i+1) for i > hint.
  for (int i = hint + 1; i < m - 1;) {
    const double r = length(p - pts[std::size_t(i)]);
    best = std::min(best, segment_distance(p, pts[std::size_t(i)], pts[std::size_t(i) + 1]));
    // The edge holding arc length `target` (the last vertex with cum ≤ target): a few steps
    // by walking, a long jump by bisection.
    const double target = cum[std::size_t(i)] + (r - best);
    int k = i + 1;
    for (int step = 0; step < 8 && k < m - 1 && cum[std::size_t(k) + 1] <= target; ++step) ++k;
    if (k < m - 1 && cum[std::size_t(k) + 1] <= target)
      k = int(std::upper_bound(cum.begin() + k, cum.end(), target) - cum.begin()) - 1;
    i = k;
  }
  // Backward: edges (i−1, i) for i ≤ hint.
  for (int i = hint; i > 0;) {
    const double r = length(p - pts[std::size_t(i)]);
    best = std::min(best, segment_distance(p, pts[std::size_t(i)] , pts[std::size_t(i) - 1]));
    // The edge (k−1, k) holding `target`: k the first vertex with cum ≥ target.
    const double target = cum[std::size_t(i)] - (r - best);
    int k = i - 1;
    for (int step = 0; step < 8 && k > 0 && cum[std::size_t(k) - 1] >= target; ++step) --k;
    if (k > 0 && cum[std::size_t(k) - 1] >= target)
      k = int(std::lower_bound(cum.begin(), cum.begin() + k, target) - cum.begin());
    i = k;
  }
  return best;
}

std::vector<double> arc_lengths(const std::vector<Vec2>& pts) {
  std::vector<double> cum(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) cum[i] = cum[i - 1] + length(pts[i] - pts[i - 1]);
  return cum;
}

// Distance from p to the edges of `pts` near vertex *hint: first down the slope to a local
// minimum (moving *hint there), then the edges within `window` of it. An upper bound of the
// distance to the whole polyline, and the distance itself when the nearest edge is near.
double local_distance(Vec2 p, const std::vector<Vec2>& pts, int* hint, int window = 2) {
  const int m = int(pts.size());
  if (m == 1) return length(p - pts[0]);
  auto edge2 = [&](int i) { return segment_distance2(p, pts[std::size_t(i)], pts[std::size_t(i) + 1]); };
  int h = std::clamp(*hint, 0, m - 2);
  double d = edge2(h);
  // Down the slope, in the direction it falls.
  int dir = 0;
  if (h + 1 <= m - 2) {
    const double up = edge2(h + 1);
    if (up < d) dir = 1, d = up, ++h;
  }
  if (dir == 0 && h - 1 >= 0) {
    const double down = edge2(h - 1);
    if (down < d) dir = -1, d = down, --h;
  }
  while (dir != 0 && h + dir >= 0 && h + dir <= m - 2) {
    const double next = edge2(h + dir);
    if (!(next < d)) break;
    d = next;
    h += dir;
  }
  *hint = h;
  for (int i = std::max(0, h - window); i <= std::min(m - 2, h + window); ++i) d = std::min(d, edge2(i));
  return std::sqrt(d);
}

// Largest distance from a vertex of `from` to the polyline `to`. Every vertex gets its local
// distance (an upper bound); then, from the largest bound down, vertices get their exact
// distance until the next bound is no larger than the largest exact distance found: no vertex
// left can exceed it (early break of the Hausdorff distance, Taha & Hanbury 2015).
double one_way(const std::vector<Vec2>& from, const std::vector<Vec2>& to, const std::vector<double>& to_cum) {
  const int n = int(from.size()), m = int(to.size());
  struct Bound {
    double d;
    int vertex, hint;
  };
  std::vector<Bound> bounds(static_cast<std::size_t>(n));
  int hint = 0;
  for (int i = 0; i < n; ++i) {
    // The same parameter on the other curve, or where the last vertex found its nearest edge.
    const int same = n > 1 ? int(std::lround(double(i) * (m - 1) / (n - 1))) : 0;
    int h = std::abs(same - hint) > 8 ? same : hint;
    const double d = local_distance(from[std::size_t(i)], to, &h);
    bounds[std::size_t(i)] = {d, i, h};
    hint = h;
  }
  // A heap of the bounds, largest on top: usually a few are taken before the break.
  auto smaller = [](const Bound& a, const Bound& b) { return a.d < b.d; };
  std::make_heap(bounds.begin(), bounds.end(), smaller);
  double worst = 0;
  for (auto end = bounds.end(); end != bounds.begin(); --end) {
    const Bound b = bounds.front();
    if (b.d <= worst) break;
    worst = std::max(worst, distance_to_polyline(from[std::size_t(b.vertex)], to, to_cum, b.hint));
    std::pop_heap(bounds.begin(), end, smaller);
  }
  return worst;
}

}  // namespace

PointSkinner::PointSkinner(const Binding& binding) : binding_(binding), locator_(binding.mesh) {
  const Eigen::MatrixXd& W = binding.vertex_weights;
  start_.assign(std::size_t(W.rows()) + 1, 0);
  for (Eigen::Index v = 0; v < W.rows(); ++v) {
    for (Eigen::Index i = 0; i < W.cols(); ++i)
      if (W(v, i) != 0.0) {
        handle_.push_back(int(i));
        weight_.push_back(W(v, i));
      }
    start_[std::size_t(v) + 1] = int(handle_.size());
  }
}

Vec2 PointSkinner::skin(Vec2 p, const std::vector<Affine2>& transforms, int* hint) const {
  const PointLocator::Location at = locator_.locate(p, nullptr, hint ? *hint : -1);
  if (hint) *hint = at.triangle;
  // Σ_c bary_c Σ_i W(v_c, i) T_i p: the transforms applied once per handle met.
  Vec2 q{0, 0};
  double rest = 1.0;
  for (int c = 0; c < 3; ++c) {
    const double l = at.bary[std::size_t(c)];
    if (l == 0.0) continue;
    const int v = binding_.mesh.F(at.triangle, c);
    for (int k = start_[std::size_t(v)]; k < start_[std::size_t(v) + 1]; ++k) {
      q += (l * weight_[std::size_t(k)]) * transforms[std::size_t(handle_[std::size_t(k)])].apply(p);
      rest -= l * weight_[std::size_t(k)];
    }
  }
  // A region's anchors hold the rest of the weight at rest (skin_samples).
  return binding_.region.empty() ? q : q + rest * p;
}

double polyline_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.empty() || b.empty()) return 0.0;
  return std::max(one_way(a, b, arc_lengths(b)), one_way(b, a, arc_lengths(a)));
}

RefitAccuracy measure_refit_accuracy(const Document& rest, const Document& deformed, const Binding& binding,
                                     const std::vector<Affine2>& transforms, const SampleMap& fitting,
                                     const std::vector<Vec2>& deformed_fitting, ThreadPool* pool,
                                     std::vector<std::vector<Vec2>>* skinned_cache) {
  RefitAccuracy out;
  const int n = fitting.intervals_per_segment;
  const int D = 10 * (binding.options.mesh.at_control_points ? 100 : n);
  out.dense_intervals = D;
  struct Job {
    int path, segment;
  };
  std::vector<Job> jobs;
  for (std::size_t p = 0; p < rest.paths.size(); ++p)
    for (int s = 0; s < rest.paths[p].segment_count(); ++s) jobs.push_back({int(p), s});
  out.per_segment.assign(jobs.size(), 0.0);
  if (skinned_cache) skinned_cache->resize(jobs.size());
  const PointSkinner skinner(binding);
  // Paths outside the binding's region do not move: their skinned curve is the rest curve.
  const std::vector<unsigned char> in_region = region_mask(binding.region, rest.paths.size());
  auto body = [&](std::int64_t b, std::int64_t e) {
    std::vector<Vec2> own, fitted(std::size_t(D) + 1);
    for (std::int64_t j = b; j < e; ++j) {
      const Job job = jobs[std::size_t(j)];
      std::vector<Vec2>& skinned = skinned_cache ? (*skinned_cache)[std::size_t(j)] : own;
      if (!skinned_cache || skinned.empty()) {
        const Cubic at_rest = rest.paths[std::size_t(job.path)].segment(job.segment);
        skinned.resize(std::size_t(D) + 1);
        int hint = -1;
        for (int k = 0; k <= D; ++k)
          skinned[std::size_t(k)] = in_region[std::size_t(job.path)]
                                        ? skinner.skin(at_rest.eval(double(k) / D), transforms, &hint)
                                        : at_rest.eval(double(k) / D);
      }
      const Cubic refit = deformed.paths[std::size_t(job.path)].segment(job.segment);
      for (int k = 0; k <= D; ++k) fitted[std::size_t(k)] = refit.eval(double(k) / D);
      out.per_segment[std::size_t(j)] = polyline_distance(skinned, fitted);
    }
  };
  if (pool)
    pool->parallel_for(std::int64_t(jobs.size()), body, 4);
  else
    body(0, std::int64_t(jobs.size()));
  for (double e : out.per_segment) out.max_refit_error_px = std::max(out.max_refit_error_px, e);
  // A binding at the control points fits nothing: no sample error.
  if (!binding.options.mesh.at_control_points)
    out.max_sample_error_px = refit_error(deformed, fitting, deformed_fitting, nullptr, pool);
  return out;
}

}  // namespace dcshape
