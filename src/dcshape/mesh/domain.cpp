#include "dcshape/mesh/domain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace dcshape {

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * a;
}

namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segments ab and cd share a point (exact predicates would need a kernel; the cage
// vertices are user input, so the double test is what the user sees).
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

Vec2 closest_on_segment(Vec2 a, Vec2 b, Vec2 p, double* t_out) {
  const Vec2 d = b - a;
  const double l2 = squared_norm(d);
  double t = l2 > 0 ? dot(p - a, d) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  if (t_out) *t_out = t;
  return a + d * t;
}

std::string fmt(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", p.x, p.y);
  return buf;
}

}  // namespace

bool is_simple(const std::vector<Vec2>& poly, int* edge_a, int* edge_b) {
  const int n = int(poly.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    for (int j = i + 1; j < n; ++j) {
      const Vec2 c = poly[j], d = poly[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      bool bad;
      if (adjacent) {
        // Adjacent edges share one vertex; they must not overlap beyond it (a fold back).
        const Vec2 shared = j == i + 1 ? b : a;
        const Vec2 u = (j == i + 1 ? a : b) - shared, v = (j == i + 1 ? d : c) - shared;
        bad = squared_norm(u) == 0 || squared_norm(v) == 0 || (cross(u, v) == 0 && dot(u, v) > 0);
      } else {
        bad = segments_meet(a, b, c, d);
      }
      if (bad) {
        if (edge_a) *edge_a = i;
        if (edge_b) *edge_b = j;
        return false;
      }
    }
  }
  return true;
}

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  const std::size_t n = poly.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if (orient(a, b, p) == 0 && on_segment(a, b, p)) return true;
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

BoundaryPoint closest_on_boundary(const std::vector<Vec2>& poly, Vec2 p) {
  BoundaryPoint best;
  double best_d = 1e300;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    double t = 0;
    const Vec2 q = closest_on_segment(poly[i], poly[(i + 1) % n], p, &t);
    const double d = squared_norm(q - p);
    if (d < best_d) {
      best_d = d;
      best = {int(i), t, q};
    }
  }
  return best;
}

double distance_to_boundary(const std::vector<Vec2>& poly, Vec2 p) {
  return distance(closest_on_boundary(poly, p).point, p);
}

Status check_cage(const std::vector<Vec2>& c, const std::string& where) {
  if (c.size() < 3)
    return Error{where + ": a cage needs at least 3 vertices, found " + std::to_string(c.size())};
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!is_finite(c[i])) return Error{where + "[" + std::to_string(i) + "]: not finite"};
  Box2 box;
  for (Vec2 p : c) box.add(p);
  const double scale = std::max(box.width(), box.height());
  // Zero area: every vertex on one line (a crossing polygon whose lobes cancel, a bow tie, has
  // a zero signed area too, but is named for its crossing below).
  double fan = 0.0;
  for (std::size_t i = 1; i + 1 < c.size(); ++i) fan += std::abs(cross(c[i] - c[0], c[i + 1] - c[0]));
  if (!(0.5 * fan > 1e-9 * scale * scale)) return Error{where + ": the cage has zero area"};
  int ea = 0, eb = 0;
  if (!is_simple(c, &ea, &eb))
    return Error{where + ": the cage is not simple: edge " + std::to_string(ea) + " (vertex " +
                 std::to_string(ea) + " to " + std::to_string((ea + 1) % int(c.size())) + ") meets edge " +
                 std::to_string(eb) + " (vertex " + std::to_string(eb) + " to " +
                 std::to_string((eb + 1) % int(c.size())) + "); a cage must not cross itself"};
  if (!(std::abs(signed_area(c)) > 1e-9 * scale * scale)) return Error{where + ": the cage has zero area"};
  return Status::success();
}

Result<Domain> make_domain(const Document& doc, const Rig& rig, const DomainOptions& options,
                           const std::string& name) {
  if (rig.handle_count() < 1)
    return Error{name + ": no handles: give at least one point handle or a cage"};
  Domain dom;
  if (rig.has_cage()) {
    const std::vector<Vec2>& c = rig.cage.rest;
    if (Status ok = check_cage(c, name + ": cage.rest"); !ok) return ok.error();
    dom.boundary = c;
    dom.is_cage = true;
  } else {
    Box2 box;
    box.add(Vec2{0, 0});
    box.add(Vec2{double(doc.width), double(doc.height)});
    const Box2 cb = doc.control_bounds();
    if (!cb.empty()) {
      box.add(cb.min - Vec2{options.margin, options.margin});
      box.add(cb.max + Vec2{options.margin, options.margin});
    }
    dom.boundary = {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}};
  }
  for (std::size_t i = 0; i < rig.handles.size(); ++i) {
    const Vec2 p = rig.handles[i].rest;
    const std::string at = name + ": handle " + std::to_string(i) + " (handles[" + std::to_string(i) + "].rest) at " + fmt(p);
    if (!point_in_polygon(dom.boundary, p))
      return Error{at + " is outside " + (dom.is_cage ? "the cage" : "the domain (the canvas and the paths)")};
    if (dom.is_cage && distance_to_boundary(dom.boundary, p) <= options.coincident_tolerance)
      return Error{at + " is on the cage's boundary: a point handle must lie inside the cage"};
  }
  const int m = rig.handle_count();
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      if (distance(rig.handle_rest(i), rig.handle_rest(j)) <= options.coincident_tolerance) {
        const int c = int(rig.cage.rest.size());
        auto label = [&](int k) {
          return k < c ? "cage.rest[" + std::to_string(k) + "]" : "handles[" + std::to_string(k - c) + "]";
        };
        return Error{name + ": " + label(i) + " and " + label(j) + " coincide at " + fmt(rig.handle_rest(i)) +
                     " (closer than " + std::to_string(options.coincident_tolerance) + " px)"};
      }
  return dom;
}

}  // namespace dcshape
