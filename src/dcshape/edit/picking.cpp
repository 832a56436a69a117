// Picking.
//
// Index: candidate evaluation (shared by the grid and the brute force) · end_junction_table ·
// pick_brute_force · Picker::rebuild (grid) · Picker::pick (grid query).
#include "dcshape/edit/picking.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <tuple>

namespace dcshape {

std::string_view to_string(PickKind kind) {
  switch (kind) {
    case PickKind::kNothing: return "nothing";
    case PickKind::kSimulationPoint: return "simulation point";
    case PickKind::kCurvePoint: return "curve point";
    case PickKind::kJoint: return "joint";
    case PickKind::kJunction: return "junction";
    case PickKind::kPathEnd: return "path end";
  }
  return "nothing";
}

namespace {

// Segment bounds are padded by this much in the grid, so that a point the tight bounds miss by
// round-off is still found (pixels; far below anything a click resolves).
constexpr double kBoundsPad = 1e-7;

// The strict order of candidates: nearer first, then the smallest (path, segment, point). Any
// visiting order then yields the same winner.
bool better(const Pick& a, const Pick& b) {
  if (!b.found()) return a.found();
  if (a.distance != b.distance) return a.distance < b.distance;
  return std::tie(a.path, a.segment, a.point) < std::tie(b.path, b.segment, b.point);
}

// The best endpoint and the best curve (or simulation) point seen so far, each within radius.
struct Candidates {
  Pick end;
  Pick curve;
  // The header's rule 2: the endpoint when as near as the curve point or within end_radius.
  Pick result(const PickOptions& o) const {
    if (!end.found()) return curve;
    if (!curve.found() || end.distance <= curve.distance || end.distance <= o.end_radius) return end;
    return curve;
  }
};

// The endpoint at point index 3k of path p, in its one canonical form (a joint is reported on
// the segment it starts, the path's last point on the last segment at t = 1).
Pick endpoint_pick(const Path& path, int p, int k, const std::vector<int>& end_junctions, Vec2 q) {
  const int m = path.segment_count();
  Pick pk;
  pk.path = p;
  pk.point = 3 * k;
  pk.position = path.points[static_cast<std::size_t>(3 * k)];
  pk.distance = distance(pk.position, q);
  if (k == 0 || k == m) {
    const int j = end_junctions[static_cast<std::size_t>(2 * p + (k == m ? 1 : 0))];
    pk.kind = j >= 0 ? PickKind::kJunction : PickKind::kPathEnd;
    pk.junction = j;
    pk.segment = k == m ? m - 1 : 0;
    pk.t = k == m ? 1.0 : 0.0;
  } else {
    pk.kind = PickKind::kJoint;
    pk.segment = k;
    pk.t = 0.0;
  }
  return pk;
}

void consider_segment(const Document& doc, const std::vector<int>& end_junctions, int p, int s,
                      Vec2 q, const PickOptions& options, Candidates& best) {
  const Path& path = doc.paths[static_cast<std::size_t>(p)];
  const Cubic c = path.segment(s);
  for (int k : {s, s + 1}) {
    const Pick e = endpoint_pick(path, p, k, end_junctions, q);
    if (e.distance <= options.radius && better(e, best.end)) best.end = e;
  }
  if (options.mode == EditMode::kPaper) {
    for (int i : {1, 2}) {
      Pick sp;
      sp.kind = PickKind::kSimulationPoint;
      sp.path = p;
      sp.segment = s;
      sp.t = i / 3.0;
      sp.point = 3 * s + i;
      sp.position = c.eval(sp.t);
      sp.distance = distance(sp.position, q);
      if (sp.distance <= options.radius && better(sp, best.curve)) best.curve = sp;
    }
  } else {
    const ClosestPoint cp = closest_point(c, q);
    Pick cu;
    cu.kind = PickKind::kCurvePoint;
    cu.path = p;
    cu.segment = s;
    cu.t = cp.t;
    cu.position = cp.point;
    cu.distance = cp.distance;
    if (cu.distance <= options.radius && better(cu, best.curve)) best.curve = cu;
  }
}

bool finite_box(const Box2& b) { return is_finite(b.min) && is_finite(b.max) && !b.empty(); }

}  // namespace

std::vector<int> end_junction_table(const Document& doc, const Topology& topology) {
  std::vector<int> table(2 * doc.paths.size(), -1);
  for (std::size_t j = 0; j < topology.junctions.size(); ++j)
    for (const PathEnd& e : topology.junctions[j].ends)
      table[2 * static_cast<std::size_t>(e.path) + (e.at_end ? 1 : 0)] = static_cast<int>(j);
  return table;
}

Pick pick_brute_force(const Document& doc, const std::vector<int>& end_junctions, Vec2 q,
                      const PickOptions& options) {
  assert(end_junctions.size() == 2 * doc.paths.size());
  Candidates best;
  for (int p = 0; p < static_cast<int>(doc.paths.size()); ++p)
    for (int s = 0; s < doc.paths[static_cast<std::size_t>(p)].segment_count(); ++s)
      consider_segment(doc, end_junctions, p, s, q, options, best);
  return best.result(options);
}

void Picker::rebuild(const Document& doc, const JunctionOptions& junctions) {
  topology_ = topology_of(doc, junctions);
  end_junction_ = end_junction_table(doc, topology_);

  seg_base_.assign(doc.paths.size() + 1, 0);
  for (std::size_t p = 0; p < doc.paths.size(); ++p)
    seg_base_[p + 1] = seg_base_[p] + static_cast<std::uint32_t>(doc.paths[p].segment_count());
  const std::size_t n = seg_base_.back();
  bounds_.assign(n, Box2{});
  Box2 all;
  for (std::size_t p = 0; p < doc.paths.size(); ++p) {
    const Path& path = doc.paths[p];
    for (int s = 0; s < path.segment_count(); ++s) {
      Box2 b = path.segment(s).bounds();
      if (!finite_box(b)) continue;  // stays empty: never a candidate
      b.min -= Vec2{kBoundsPad, kBoundsPad};
      b.max += Vec2{kBoundsPad, kBoundsPad};
      bounds_[seg_base_[p] + static_cast<std::size_t>(s)] = b;
      all.add(b);
    }
  }
  refs_.clear();
  start_.clear();
  cols_ = rows_ = 0;
  if (all.empty()) return;

  // About one cell per segment, at most kMaxSide cells a side.
  constexpr int kMaxSide = 2048;
  const double w = all.width(), h = all.height();
  cell_ = std::sqrt(std::max(w * h, 1e-12) / static_cast<double>(n));
  cell_ = std::max({cell_, w / (kMaxSide - 1), h / (kMaxSide - 1), 1e-9});
  origin_ = all.min;
  cols_ = std::min(kMaxSide, static_cast<int>(w / cell_) + 1);
  rows_ = std::min(kMaxSide, static_cast<int>(h / cell_) + 1);

  auto range = [&](const Box2& b) {
    const int x0 = std::clamp(static_cast<int>(std::floor((b.min.x - origin_.x) / cell_)), 0, cols_ - 1);
    const int x1 = std::clamp(static_cast<int>(std::floor((b.max.x - origin_.x) / cell_)), 0, cols_ - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor((b.min.y - origin_.y) / cell_)), 0, rows_ - 1);
    const int y1 = std::clamp(static_cast<int>(std::floor((b.max.y - origin_.y) / cell_)), 0, rows_ - 1);
    return std::array<int, 4>{x0, x1, y0, y1};
  };
  // Two passes (count, fill) into CSR.
  const std::size_t cells = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
  start_.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
      refs_.resize(start_[cells]);
      fill.assign(start_.begin(), start_.end() - 1);
    }
    for (std::size_t p = 0; p < doc.paths.size(); ++p) {
      for (int s = 0; s < doc.paths[p].segment_count(); ++s) {
        const Box2& b = bounds_[seg_base_[p] + static_cast<std::size_t>(s)];
        if (b.empty()) continue;
        const auto [x0, x1, y0, y1] = range(b);
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0; x <= x1; ++x) {
            const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(cols_) +
                                  static_cast<std::size_t>(x);
            if (pass == 0)
              ++start_[c + 1];
            else
              refs_[fill[c]++] = SegmentRef{static_cast<std::int32_t>(p), s};
          }
        }
      }
    }
  }
}

Pick Picker::pick(const Document& doc, Vec2 q, const PickOptions& options) const {
  assert(options.radius > 0.0);
  assert(seg_base_.size() == doc.paths.size() + 1 || cols_ == 0);
  if (cols_ == 0 || !is_finite(q)) return {};
  const Box2 query{q - Vec2{options.radius, options.radius}, q + Vec2{options.radius, options.radius}};
  auto cell_x = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v - origin_.x) / cell_)), 0, cols_ - 1);
  };
  auto cell_y = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v - origin_.y) / cell_)), 0, rows_ - 1);
  };
  const Vec2 grid_max = origin_ + Vec2{cols_ * cell_, rows_ * cell_};
  if (query.max.x < origin_.x || query.max.y < origin_.y || query.min.x > grid_max.x ||
      query.min.y > grid_max.y)
    return {};
  Candidates best;
  const int x0 = cell_x(query.min.x), x1 = cell_x(query.max.x);
  const int y0 = cell_y(query.min.y), y1 = cell_y(query.max.y);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(cols_) +
                            static_cast<std::size_t>(x);
      for (std::uint32_t r = start_[c]; r < start_[c + 1]; ++r) {
        const SegmentRef ref = refs_[r];
        const Box2& b = bounds_[seg_base_[static_cast<std::size_t>(ref.path)] +
                                static_cast<std::size_t>(ref.segment)];
        if (b.max.x < query.min.x || b.min.x > query.max.x || b.max.y < query.min.y ||
            b.min.y > query.max.y)
          continue;
        // A segment listed in several visited cells is looked at once: in the cell that holds
        // the lower corner of its overlap with the query box.
        if (cell_x(std::max(b.min.x, query.min.x)) != x || cell_y(std::max(b.min.y, query.min.y)) != y)
          continue;
        consider_segment(doc, end_junction_, ref.path, ref.segment, q, options, best);
      }
    }
  }
  return best.result(options);
}

}  // namespace dcshape
