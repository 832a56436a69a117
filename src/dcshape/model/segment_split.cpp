#include "dcshape/model/segment_split.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dcshape {

namespace {

// Adds a stop at u (the value interpolated there) when u lies strictly inside the stops' range
// and no stop sits exactly at u: the colour (or blur) is then linear in u on both sides of it.
template <class Stop, class Value>
void pin(std::vector<Stop>& stops, double u, Value (*at)(const std::vector<Stop>&, double), Stop make(double, Value)) {
  if (stops.size() < 2 || !(u > stops.front().u && u < stops.back().u)) return;
  if (std::any_of(stops.begin(), stops.end(), [u](const Stop& s) { return s.u == u; })) return;
  const Stop added = make(u, at(stops, u));
  const auto pos = std::upper_bound(stops.begin(), stops.end(), u, [](double v, const Stop& s) { return v < s.u; });
  stops.insert(pos, added);
}

// The position after the split of position u before it (segment j split at t).
double remap(double u, int j, double t) {
  if (u <= j) return u;
  if (u >= j + 1) return u + 1;
  const double f = u - j;
  return f <= t ? j + f / t : j + 1 + (f - t) / (1 - t);
}

template <class Stop>
void remap_all(std::vector<Stop>& stops, int j, double t) {
  for (Stop& s : stops) s.u = remap(s.u, j, t);
}

ColorStop make_color(double u, Rgb c) { return ColorStop{u, c}; }
BlurStop make_blur(double u, double sigma) { return BlurStop{u, sigma}; }

}  // namespace

Status split_segment(Document& doc, int path, int segment, double t) {
  if (path < 0 || path >= int(doc.paths.size())) return Error{"split: path " + std::to_string(path) + " does not exist"};
  Path& p = doc.paths[std::size_t(path)];
  if (segment < 0 || segment >= p.segment_count())
    return Error{"split: path " + std::to_string(path) + " has no segment " + std::to_string(segment)};
  if (!(t > 0.0 && t < 1.0)) return Error{"split: the parameter must lie in (0, 1)"};

  const std::array<Cubic, 2> halves = p.segment(segment).split(t);
  const std::size_t i = 3 * std::size_t(segment);
  p.points.erase(p.points.begin() + std::ptrdiff_t(i), p.points.begin() + std::ptrdiff_t(i + 4));
  const Vec2 inserted[7] = {halves[0].p[0], halves[0].p[1], halves[0].p[2], halves[0].p[3],
                            halves[1].p[1], halves[1].p[2], halves[1].p[3]};
  p.points.insert(p.points.begin() + std::ptrdiff_t(i), std::begin(inserted), std::end(inserted));

  // The remapping's slope changes at the segment's ends (1 → 1/t, 1/(1−t) → 1) and at t
  // unless t = 1/2 (1/t → 1/(1−t)).
  for (double u : {double(segment), segment + t, segment + 1.0}) {
    if (u == segment + t && t == 0.5) continue;
    pin(p.left, u, &interpolate_color, &make_color);
    pin(p.right, u, &interpolate_color, &make_color);
    pin(p.blur, u, &interpolate_blur, &make_blur);
  }
  remap_all(p.left, segment, t);
  remap_all(p.right, segment, t);
  remap_all(p.blur, segment, t);

  if (doc.junctions) {
    std::vector<Joint>& joints = doc.junctions->joints;
    for (Joint& j : joints)
      if (j.path == path && j.index > segment) ++j.index;
    const Joint added{path, segment + 1, true};
    const auto pos = std::find_if(joints.begin(), joints.end(), [&](const Joint& j) {
      return j.path > path || (j.path == path && j.index > added.index);
    });
    joints.insert(pos, added);
  }
  return {};
}

}  // namespace dcshape
