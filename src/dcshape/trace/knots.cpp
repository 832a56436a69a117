#include "dcshape/trace/knots.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dcshape {

void KnotSet::renumber() {
  count = 0;
  for (std::size_t p = 0; p < left.size(); ++p) {
    left[p].first = count;
    count += int(left[p].u.size());
    right[p].first = count;
    count += int(right[p].u.size());
  }
}

KnotWeights knot_weights(const KnotSet::Side& side, double u) {
  const std::vector<double>& k = side.u;
  assert(!k.empty());
  const int n = int(k.size());
  if (u <= k.front() || n == 1) return {side.first, side.first, 1.0, 0.0};
  if (u >= k.back()) return {side.first + n - 1, side.first + n - 1, 1.0, 0.0};
  const int j = int(std::upper_bound(k.begin(), k.end(), u) - k.begin()) - 1;  // k[j] ≤ u < k[j+1]
  const double t = (u - k[std::size_t(j)]) / (k[std::size_t(j) + 1] - k[std::size_t(j)]);
  return {side.first + j, side.first + j + 1, 1.0 - t, t};
}

KnotSet knots_by_arc_length(const Document& doc, double spacing) {
  assert(spacing > 0.0);
  KnotSet out;
  out.left.resize(doc.paths.size());
  out.right.resize(doc.paths.size());
  for (std::size_t pi = 0; pi < doc.paths.size(); ++pi) {
    const Path& path = doc.paths[pi];
    const int m = path.segment_count();
    std::vector<double> u{0.0};
    if (m > 0) {
      // Arc length at tenths of each segment: the knots are placed on that table.
      std::vector<double> at{0.0};
      for (int s = 0; s < m; ++s) {
        const Cubic c = path.segment(s);
        for (int k = 1; k <= 10; ++k) at.push_back(at.back() + c.arc_length((k - 1) / 10.0, k / 10.0, 1e-6));
      }
      const double total = at.back();
      const int pieces = std::max(1, int(std::lround(total / spacing)));
      for (int i = 1; i < pieces; ++i) {
        const double target = total * i / pieces;
        const std::size_t j = std::size_t(std::lower_bound(at.begin(), at.end(), target) - at.begin());
        const double tenth = double(std::min<std::size_t>(j, at.size() - 1));
        const double v = tenth / 10.0;
        if (v > u.back() && v < m) u.push_back(v);
      }
      if (m > u.back()) u.push_back(double(m));
    }
    out.left[pi].u = u;
    out.right[pi].u = std::move(u);
  }
  out.renumber();
  return out;
}

KnotSet knots_of_stops(const Document& doc) {
  KnotSet out;
  out.left.resize(doc.paths.size());
  out.right.resize(doc.paths.size());
  auto distinct = [](const std::vector<ColorStop>& stops) {
    std::vector<double> u;
    for (const ColorStop& s : stops)
      if (u.empty() || s.u > u.back()) u.push_back(s.u);
    if (u.empty()) u.push_back(0.0);
    return u;
  };
  for (std::size_t pi = 0; pi < doc.paths.size(); ++pi) {
    out.left[pi].u = distinct(doc.paths[pi].left);
    out.right[pi].u = distinct(doc.paths[pi].right);
  }
  out.renumber();
  return out;
}

}  // namespace dcshape
