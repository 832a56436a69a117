// Junction and joint detection.
//
// Index: tangent helpers · end_tangent · endpoint clustering (spatial hash + union-find) ·
// smooth-pair classification · joints · find_topology · Topology counts.
#include "dcshape/model/junctions.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <tuple>

namespace dcshape {

namespace {

// Control points closer than this are "the same point" for tangent purposes: a handle this
// short has no meaningful direction at canvas coordinates (~1e-13 px of round-off), so the
// tangent is taken from the next control point instead.
constexpr double kDegenerateHandle = 1e-9;  // pixels

// Unit direction from points[anchor] toward the first of the next three control points (in
// direction `step`, ±1) that is distinct from it, i.e. the tangent into the adjacent segment.
// (0, 0) when that whole segment is a point.
Vec2 tangent_into(const std::vector<Vec2>& points, std::size_t anchor, int step) {
  const Vec2 origin = points[anchor];
  for (int k = 1; k <= 3; ++k) {
    const auto i = static_cast<std::ptrdiff_t>(anchor) + step * k;
    assert(i >= 0 && i < static_cast<std::ptrdiff_t>(points.size()));
    const Vec2 v = points[static_cast<std::size_t>(i)] - origin;
    const double len = norm(v);
    if (len > kDegenerateHandle) return v / len;
  }
  return {0.0, 0.0};
}

// Angle in radians between unit tangents a and −b: 0 when a and b point exactly opposite, which
// is a G1 (tangent-continuous) continuation when both point away from the shared point. atan2 of |cross| and dot is
// accurate at small angles, where acos(dot) is not. π for a zero tangent (never smooth).
double opposition_angle(Vec2 a, Vec2 b) {
  if (a == Vec2{} || b == Vec2{}) return std::numbers::pi;
  return std::atan2(std::abs(cross(a, b)), -dot(a, b));
}

// Union-find over endpoint indices, with path halving. Roots are the smallest index of their
// set, so the set's representative does not depend on the order of unions.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (b < a) std::swap(a, b);
    parent_[b] = a;
  }

 private:
  std::vector<std::size_t> parent_;
};

// Endpoint e of the document: path e / 2, at its start (e even) or end (e odd). This numbering
// sorts by (path, at_end), the order Junction::ends promises.
PathEnd end_of(std::size_t e) { return PathEnd{static_cast<int>(e / 2), (e % 2) == 1}; }

// Index of a path's point at u = m. It is points.back() for a well-formed path (3m+1 points);
// using 3m keeps junctions on the curve the path draws even when stray points follow.
std::size_t last_index(const Path& path) {
  return 3 * static_cast<std::size_t>(path.segment_count());
}

Vec2 end_position(const Document& doc, PathEnd end) {
  const Path& path = doc.paths[static_cast<std::size_t>(end.path)];
  return end.at_end ? path.points[last_index(path)] : path.points.front();
}

// Cell indices are clamped to this so that coordinates far outside any canvas cannot overflow
// the integer cell index; such ends share edge cells, which costs time, not correctness
// (distances are still checked).
constexpr double kMaxCell = 1e15;

// Clusters endpoints that lie within `tol` of each other (single linkage: chains of close ends
// form one cluster). A uniform grid with cells of side `tol`, hashed into a table of chained
// buckets, so that each endpoint is compared only with those in its 3 × 3 cells: O(n) expected.
DisjointSets cluster_endpoints(const Document& doc, double tol, std::size_t end_count,
                               const std::vector<char>& usable) {
  DisjointSets sets(end_count);
  // Cells of side ≥ tol put every pair within tol in neighbouring cells; the hair of margin
  // keeps that true when v / cell rounds across a cell boundary. With tol = 0 only coincident
  // points join, and any positive cell size serves.
  const double cell = tol > 0.0 ? tol * (1.0 + 1e-9) : 1.0;
  auto cell_of = [cell](double v) {
    return static_cast<std::int64_t>(std::clamp(std::floor(v / cell), -kMaxCell, kMaxCell));
  };
  auto hash = [](std::int64_t ix, std::int64_t iy) {
    // Two large odd multipliers (as in Teschner et al. 2003, widened to 64 bits).
    return static_cast<std::uint64_t>(ix) * 0x9E3779B97F4A7C15ull ^
           static_cast<std::uint64_t>(iy) * 0xC2B2AE3D27D4EB4Full;
  };

  std::size_t buckets = 16;
  while (buckets < 2 * end_count) buckets *= 2;
  const std::uint64_t mask = buckets - 1;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> head(buckets, kNone), next(end_count, kNone);
  std::vector<std::int64_t> cx(end_count), cy(end_count);

  // Ends at exactly the same position (a path repeated, typically) join at once, and only the
  // first of them goes into the grid: otherwise n copies in one cell cost n² distance checks
  // (10^4 copies of a path took a second). Ends that are merely close are still compared.
  std::vector<char> in_grid(usable);
  {
    std::vector<std::size_t> order;
    for (std::size_t e = 0; e < end_count; ++e) {
      if (usable[e]) order.push_back(e);
    }
    auto key = [&](std::size_t e) {
      const Vec2 p = end_position(doc, end_of(e));
      return std::tuple(p.x, p.y, e);
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    for (std::size_t k = 1; k < order.size(); ++k) {
      if (end_position(doc, end_of(order[k])) == end_position(doc, end_of(order[k - 1]))) {
        sets.unite(order[k], order[k - 1]);
        in_grid[order[k]] = 0;
      }
    }
  }

  for (std::size_t e = 0; e < end_count; ++e) {
    if (!in_grid[e]) continue;
    const Vec2 p = end_position(doc, end_of(e));
    cx[e] = cell_of(p.x);
    cy[e] = cell_of(p.y);
    const std::size_t h = hash(cx[e], cy[e]) & mask;
    next[e] = head[h];
    head[h] = e;
  }
  for (std::size_t e = 0; e < end_count; ++e) {
    if (!in_grid[e]) continue;
    const Vec2 p = end_position(doc, end_of(e));
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::int64_t ix = cx[e] + dx, iy = cy[e] + dy;
        for (std::size_t o = head[hash(ix, iy) & mask]; o != kNone; o = next[o]) {
          // o > e: each pair once. The cell check skips hash collisions cheaply.
          if (o <= e || cx[o] != ix || cy[o] != iy) continue;
          if (distance(p, end_position(doc, end_of(o))) <= tol) sets.unite(e, o);
        }
      }
    }
  }
  return sets;
}

// Greedy smooth (G1) pairing: among all pairs of ends whose tangents are opposite within `tol_rad`, take
// the best angle first; ties break by index so the result is deterministic. A junction of more
// than kMaxPairedEnds ends gets no pairs (a corner): the candidates are n² pairs, and a file of
// the same closed path repeated 5000 times (885 KB) made dcshape info take 540 MB and 6 s.
void classify(Junction& junction, const std::vector<Vec2>& tangents, double tol_rad) {
  struct Candidate {
    double angle;
    int i, j;
  };
  std::vector<Candidate> candidates;
  const int n = static_cast<int>(junction.ends.size());
  if (n > kMaxPairedEnds) {
    junction.smooth = false;
    return;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double angle = opposition_angle(tangents[static_cast<std::size_t>(i)],
                                            tangents[static_cast<std::size_t>(j)]);
      if (angle <= tol_rad) candidates.push_back({angle, i, j});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.angle != b.angle) return a.angle < b.angle;
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (const Candidate& c : candidates) {
    if (used[static_cast<std::size_t>(c.i)] || used[static_cast<std::size_t>(c.j)]) continue;
    used[static_cast<std::size_t>(c.i)] = used[static_cast<std::size_t>(c.j)] = 1;
    junction.smooth_pairs.emplace_back(c.i, c.j);
  }
  junction.smooth = n > 0 && 2 * static_cast<int>(junction.smooth_pairs.size()) == n;
}

}  // namespace

Vec2 end_tangent(const Path& path, bool at_end) {
  if (path.segment_count() == 0) return {0.0, 0.0};
  // Only the end segment is looked at: its handle is what the refit's tangent tie at the junction
  // (h_e' = Q·h_f') acts on, and a degenerate end segment has no tangent of its own to constrain.
  return at_end ? tangent_into(path.points, last_index(path), -1)
                : tangent_into(path.points, 0, +1);
}

Topology find_topology(const Document& doc, const JunctionOptions& options) {
  assert(options.distance_tolerance >= 0.0 && options.angle_tolerance_deg >= 0.0);
  const double tol_rad = options.angle_tolerance_deg * std::numbers::pi / 180.0;
  Topology topo;

  // Endpoints of paths without a segment, or at a non-finite position, join nothing.
  const std::size_t end_count = 2 * doc.paths.size();
  std::vector<char> usable(end_count, 0);
  for (std::size_t e = 0; e < end_count; ++e) {
    const PathEnd end = end_of(e);
    usable[e] = doc.paths[static_cast<std::size_t>(end.path)].segment_count() > 0 &&
                is_finite(end_position(doc, end));
  }

  DisjointSets sets = cluster_endpoints(doc, options.distance_tolerance, end_count, usable);

  // Gather clusters in order of their smallest endpoint: iterating e upward creates each
  // junction at its first end and appends the others in (path, at_end) order.
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> slot(end_count, kNone);
  std::vector<Junction> clusters;
  for (std::size_t e = 0; e < end_count; ++e) {
    if (!usable[e]) continue;
    const std::size_t root = sets.find(e);
    if (slot[root] == kNone) {
      slot[root] = clusters.size();
      clusters.emplace_back();
    }
    clusters[slot[root]].ends.push_back(end_of(e));
  }

  std::vector<Vec2> tangents;
  for (Junction& j : clusters) {
    if (j.ends.size() < 2) continue;
    Vec2 sum;
    tangents.clear();
    for (const PathEnd& end : j.ends) {
      sum += end_position(doc, end);
      tangents.push_back(end_tangent(doc.paths[static_cast<std::size_t>(end.path)], end.at_end));
    }
    j.position = sum / static_cast<double>(j.ends.size());
    classify(j, tangents, tol_rad);
    topo.junctions.push_back(std::move(j));
  }

  // Joints inside each path: smooth (G1) iff the tangents into the two adjacent segments are opposite.
  for (std::size_t pi = 0; pi < doc.paths.size(); ++pi) {
    const Path& path = doc.paths[pi];
    const int m = path.segment_count();
    for (int k = 1; k < m; ++k) {
      const std::size_t at = 3 * static_cast<std::size_t>(k);
      const Vec2 back = tangent_into(path.points, at, -1);   // into segment k−1
      const Vec2 ahead = tangent_into(path.points, at, +1);  // into segment k
      topo.joints.push_back(
          Joint{static_cast<int>(pi), k, opposition_angle(back, ahead) <= tol_rad});
    }
  }
  return topo;
}

int Topology::smooth_junction_count() const {
  return static_cast<int>(std::count_if(junctions.begin(), junctions.end(),
                                        [](const Junction& j) { return j.smooth; }));
}

int Topology::corner_junction_count() const {
  return static_cast<int>(junctions.size()) - smooth_junction_count();
}

int Topology::smooth_joint_count() const {
  return static_cast<int>(
      std::count_if(joints.begin(), joints.end(), [](const Joint& j) { return j.smooth; }));
}

}  // namespace dcshape

namespace dcshape {

JunctionStructure structure_of(const Topology& topology) {
  JunctionStructure s;
  s.junctions.reserve(topology.junctions.size());
  for (const Junction& j : topology.junctions) {
    // Pairs in one canonical order (each (lower, higher), sorted), as a file reads them back.
    std::vector<std::pair<int, int>> pairs = j.smooth_pairs;
    for (auto& [a, b] : pairs)
      if (a > b) std::swap(a, b);
    std::sort(pairs.begin(), pairs.end());
    s.junctions.push_back({j.ends, std::move(pairs)});
  }
  s.joints = topology.joints;
  return s;
}

Topology topology_of(const Document& doc, const JunctionOptions& options) {
  if (!doc.junctions) return find_topology(doc, options);
  Topology t;
  t.junctions.reserve(doc.junctions->junctions.size());
  for (const JunctionStructure::Meeting& m : doc.junctions->junctions) {
    Junction j;
    j.ends = m.ends;
    j.smooth_pairs = m.smooth_pairs;
    j.smooth = !m.smooth_pairs.empty() && 2 * m.smooth_pairs.size() == m.ends.size();
    Vec2 sum{0, 0};
    for (const PathEnd& e : m.ends) sum += end_position(doc, e);
    j.position = m.ends.empty() ? sum : sum / double(m.ends.size());
    t.junctions.push_back(std::move(j));
  }
  t.joints = doc.junctions->joints;
  return t;
}

Status check_structure(const Document& doc, const JunctionStructure& s, double tolerance) {
  const int np = int(doc.paths.size());
  std::vector<char> used(2 * doc.paths.size(), 0);
  for (std::size_t k = 0; k < s.junctions.size(); ++k) {
    const JunctionStructure::Meeting& m = s.junctions[k];
    const std::string at = "junction " + std::to_string(k) + ": ";
    if (m.ends.size() < 2) return Error{at + "fewer than two ends"};
    Vec2 sum{0, 0};
    for (const PathEnd& e : m.ends) {
      if (e.path < 0 || e.path >= np || doc.paths[std::size_t(e.path)].segment_count() < 1)
        return Error{at + "names curve " + std::to_string(e.path + 1) + ", which is not a path"};
      char& u = used[2 * std::size_t(e.path) + (e.at_end ? 1 : 0)];
      if (u) return Error{at + "curve " + std::to_string(e.path + 1) + "'s " + (e.at_end ? "end" : "start") +
                          " is in two junctions"};
      u = 1;
      sum += end_position(doc, e);
    }
    const Vec2 mean = sum / double(m.ends.size());
    for (const PathEnd& e : m.ends)
      if (distance(end_position(doc, e), mean) > tolerance)
        return Error{at + "curve " + std::to_string(e.path + 1) + "'s " + (e.at_end ? "end" : "start") + " is " +
                     std::to_string(distance(end_position(doc, e), mean)) + " px from the junction"};
    std::vector<char> paired(m.ends.size(), 0);
    for (const auto& [a, b] : m.smooth_pairs) {
      if (a < 0 || b < 0 || a == b || std::size_t(a) >= m.ends.size() || std::size_t(b) >= m.ends.size() ||
          paired[std::size_t(a)] || paired[std::size_t(b)])
        return Error{at + "a smooth pair names ends it does not have"};
      paired[std::size_t(a)] = paired[std::size_t(b)] = 1;
    }
  }
  std::size_t expected = 0;
  for (const Path& p : doc.paths) expected += std::size_t(std::max(0, p.segment_count() - 1));
  if (s.joints.size() != expected)
    return Error{"the joints: " + std::to_string(s.joints.size()) + " listed, the paths have " +
                 std::to_string(expected)};
  std::size_t k = 0;
  for (int p = 0; p < np; ++p)
    for (int i = 1; i < doc.paths[std::size_t(p)].segment_count(); ++i, ++k)
      if (s.joints[k].path != p || s.joints[k].index != i)
        return Error{"the joints: entry " + std::to_string(k) + " is not curve " + std::to_string(p + 1) + "'s joint " +
                     std::to_string(i)};
  return Status::success();
}

}  // namespace dcshape
