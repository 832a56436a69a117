#include "dcshape/model/path_ops.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace dcshape {

namespace {

std::string n(int i) { return std::to_string(i); }

Status check_path(const Document& doc, int path, const char* op) {
  if (path < 0 || path >= int(doc.paths.size()))
    return Error{std::string(op) + ": path " + n(path) + " does not exist (the document has " + n(int(doc.paths.size())) +
                 ")"};
  return {};
}

Status check_segments(const Document& doc, int path, const char* op) {
  if (Status ok = check_path(doc, path, op); !ok) return ok;
  if (doc.paths[std::size_t(path)].segment_count() == 0)
    return Error{std::string(op) + ": path " + n(path) + " has no segments"};
  return {};
}

Status check_color(Rgb c, const char* op) {
  for (double v : {c.r, c.g, c.b})
    if (!(v >= 0.0 && v <= 255.0)) return Error{std::string(op) + ": a colour channel outside [0, 255]"};
  return {};
}

Status check_u(const Path& p, double u, const char* op) {
  if (!(u >= 0.0 && u <= double(p.segment_count())))
    return Error{std::string(op) + ": u = " + std::to_string(u) + " is outside [0, " + n(p.segment_count()) + "]"};
  return {};
}

// Sorts a meeting's ends by (path, at_end) and keeps its smooth pairs on the same ends.
void sort_meeting(JunctionStructure::Meeting& m) {
  std::vector<int> order(m.ends.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const PathEnd& x = m.ends[std::size_t(a)];
    const PathEnd& y = m.ends[std::size_t(b)];
    return x.path != y.path ? x.path < y.path : x.at_end < y.at_end;
  });
  std::vector<int> where(order.size());
  std::vector<PathEnd> ends;
  for (std::size_t k = 0; k < order.size(); ++k) {
    where[std::size_t(order[k])] = int(k);
    ends.push_back(m.ends[std::size_t(order[k])]);
  }
  m.ends = std::move(ends);
  for (auto& [a, b] : m.smooth_pairs) {
    a = where[std::size_t(a)];
    b = where[std::size_t(b)];
    if (a > b) std::swap(a, b);
  }
}

void sort_joints(std::vector<Joint>& joints) {
  std::stable_sort(joints.begin(), joints.end(),
                   [](const Joint& a, const Joint& b) { return a.path != b.path ? a.path < b.path : a.index < b.index; });
}

// Whether the joint at point index 3k of `p` is smooth: its two handles opposite within 1°
// (a zero-length handle counts as smooth).
bool collinear_joint(const Path& p, int k) {
  const Vec2 c = p.points[std::size_t(3 * k)];
  const Vec2 a = p.points[std::size_t(3 * k - 1)] - c, b = p.points[std::size_t(3 * k + 1)] - c;
  if (norm(a) < 1e-9 || norm(b) < 1e-9) return true;
  return std::atan2(std::fabs(cross(a, b)), -dot(a, b)) <= M_PI / 180.0;
}

// Adds a stop with the value there at u when u lies strictly inside the stops' range (colour
// then stays what it was at u whatever the remapping of positions does on either side).
template <class Stop, class At, class Make>
void pin_stop(std::vector<Stop>& stops, double u, At&& at, Make&& make) {
  if (stops.size() < 2 || !(u > stops.front().u && u < stops.back().u)) return;
  if (std::any_of(stops.begin(), stops.end(), [u](const Stop& s) { return s.u == u; })) return;
  const Stop added = make(u, at(stops, u));
  stops.insert(std::upper_bound(stops.begin(), stops.end(), u, [](double v, const Stop& s) { return v < s.u; }), added);
}

template <class Stop>
int insert_sorted(std::vector<Stop>& stops, Stop s) {
  const auto at = std::upper_bound(stops.begin(), stops.end(), s.u, [](double v, const Stop& x) { return v < x.u; });
  const int index = int(at - stops.begin());
  stops.insert(at, s);
  return index;
}

std::vector<ColorStop>& side_of(Path& p, Side side) { return side == Side::kRight ? p.right : p.left; }

template <class Stop>
Status check_index(const std::vector<Stop>& stops, int index, const std::string& what) {
  if (index < 0 || index >= int(stops.size()))
    return Error{what + ": stop " + n(index) + " does not exist (there are " + n(int(stops.size())) + ")"};
  return {};
}

}  // namespace

const char* to_string(Side side) {
  switch (side) {
    case Side::kLeft: return "left";
    case Side::kRight: return "right";
    case Side::kBoth: return "both";
  }
  return "left";
}

Result<int> add_path(Document& doc, std::vector<Vec2> points, Rgb left, Rgb right, bool closed, bool smooth_close) {
  if (points.size() < 4 || (points.size() - 1) % 3 != 0)
    return Error{"add path: " + n(int(points.size())) + " control points; a path has 3m + 1 (m ≥ 1)"};
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!is_finite(points[i])) return Error{"add path: points[" + n(int(i)) + "] is not finite"};
  if (Status ok = check_color(left, "add path: left"); !ok) return ok.error();
  if (Status ok = check_color(right, "add path: right"); !ok) return ok.error();
  Path p;
  p.points = std::move(points);
  if (closed) p.points.back() = p.points.front();
  p.left = {ColorStop{0.0, left}};
  p.right = {ColorStop{0.0, right}};
  const int index = int(doc.paths.size());
  if (doc.junctions) {
    for (int k = 1; k < p.segment_count(); ++k) doc.junctions->joints.push_back(Joint{index, k, collinear_joint(p, k)});
    if (closed) {
      JunctionStructure::Meeting m;
      m.ends = {PathEnd{index, false}, PathEnd{index, true}};
      if (smooth_close) m.smooth_pairs = {{0, 1}};
      doc.junctions->junctions.push_back(m);
    }
  }
  doc.paths.push_back(std::move(p));
  return index;
}

Status delete_path(Document& doc, int path) {
  if (Status ok = check_path(doc, path, "delete path"); !ok) return ok;
  doc.paths.erase(doc.paths.begin() + path);
  if (!doc.junctions) return {};
  std::vector<JunctionStructure::Meeting> kept;
  for (JunctionStructure::Meeting& m : doc.junctions->junctions) {
    std::vector<int> where(m.ends.size(), -1);
    JunctionStructure::Meeting out;
    for (std::size_t k = 0; k < m.ends.size(); ++k) {
      PathEnd e = m.ends[k];
      if (e.path == path) continue;
      if (e.path > path) --e.path;
      where[k] = int(out.ends.size());
      out.ends.push_back(e);
    }
    for (auto [a, b] : m.smooth_pairs)
      if (where[std::size_t(a)] >= 0 && where[std::size_t(b)] >= 0)
        out.smooth_pairs.push_back({where[std::size_t(a)], where[std::size_t(b)]});
    if (out.ends.size() >= 2) kept.push_back(std::move(out));
  }
  doc.junctions->junctions = std::move(kept);
  std::vector<Joint>& joints = doc.junctions->joints;
  joints.erase(std::remove_if(joints.begin(), joints.end(), [path](const Joint& j) { return j.path == path; }),
               joints.end());
  for (Joint& j : joints)
    if (j.path > path) --j.path;
  return {};
}

Status reverse_path(Document& doc, int path) {
  if (Status ok = check_path(doc, path, "reverse path"); !ok) return ok;
  Path& p = doc.paths[std::size_t(path)];
  const int m = p.segment_count();
  std::reverse(p.points.begin(), p.points.end());
  // u → m − u; stops at one u keep their order of precedence reversed too (a step seen from the
  // other way), so the reversed lists are sorted again stably.
  auto mirror = [m](auto& stops) {
    std::reverse(stops.begin(), stops.end());
    for (auto& s : stops) s.u = double(m) - s.u;
  };
  mirror(p.left);
  mirror(p.right);
  mirror(p.blur);
  std::swap(p.left, p.right);
  std::swap(p.left_neumann, p.right_neumann);
  if (!doc.junctions) return {};
  for (JunctionStructure::Meeting& meeting : doc.junctions->junctions) {
    bool touched = false;
    for (PathEnd& e : meeting.ends)
      if (e.path == path) {
        e.at_end = !e.at_end;
        touched = true;
      }
    if (touched) sort_meeting(meeting);
  }
  for (Joint& j : doc.junctions->joints)
    if (j.path == path) j.index = m - j.index;
  sort_joints(doc.junctions->joints);
  return {};
}

Result<int> duplicate_path(Document& doc, int path, Vec2 offset) {
  if (Status ok = check_path(doc, path, "duplicate path"); !ok) return ok.error();
  if (!is_finite(offset)) return Error{"duplicate path: the offset is not finite"};
  Path copy = doc.paths[std::size_t(path)];
  for (Vec2& q : copy.points) q += offset;
  const int index = int(doc.paths.size());
  if (doc.junctions) {
    std::vector<Joint> added;
    for (const Joint& j : doc.junctions->joints)
      if (j.path == path) added.push_back(Joint{index, j.index, j.smooth});
    doc.junctions->joints.insert(doc.junctions->joints.end(), added.begin(), added.end());
    // A closed path (its two ends meeting each other only) stays closed in the copy.
    std::vector<JunctionStructure::Meeting> closed;
    for (const JunctionStructure::Meeting& m : doc.junctions->junctions)
      if (m.ends.size() == 2 && m.ends[0] == PathEnd{path, false} && m.ends[1] == PathEnd{path, true}) {
        JunctionStructure::Meeting c = m;
        c.ends = {PathEnd{index, false}, PathEnd{index, true}};
        closed.push_back(c);
      }
    doc.junctions->junctions.insert(doc.junctions->junctions.end(), closed.begin(), closed.end());
  }
  doc.paths.push_back(std::move(copy));
  return index;
}

Result<double> merge_joint(Document& doc, int path, int joint) {
  if (Status ok = check_segments(doc, path, "merge joint"); !ok) return ok.error();
  Path& p = doc.paths[std::size_t(path)];
  const int m = p.segment_count();
  if (joint < 1 || joint >= m)
    return Error{"merge joint: path " + n(path) + " has joints 1 to " + n(m - 1) + ", not " + n(joint)};
  // Samples of the two segments and their parameters on the merged cubic: segment j − 1 on
  // [0, τ], segment j on [τ, 1], τ = |h0| / (|h0| + |h1|) from the joint's two handles h0, h1
  // (for two halves of one cubic split at τ, that τ exactly: the halves' handles at the split
  // are τ and 1 − τ times its tangent), else the chord-length fraction.
  constexpr int kPerSegment = 32;
  const Cubic s0 = p.segment(joint - 1), s1 = p.segment(joint);
  const double h0 = norm(s0.p[3] - s0.p[2]), h1 = norm(s1.p[1] - s1.p[0]);
  std::vector<Vec2> q{s0.p[0]};
  for (const Cubic& c : {s0, s1})
    for (int k = 1; k <= kPerSegment; ++k) q.push_back(c.eval(double(k) / kPerSegment));
  double chord0 = 0, chord = 0;
  for (std::size_t k = 1; k < q.size(); ++k) {
    chord += distance(q[k - 1], q[k]);
    if (k == std::size_t(kPerSegment)) chord0 = chord;
  }
  const double tau = h0 + h1 > 1e-9 ? h0 / (h0 + h1) : chord > 0 ? chord0 / chord : 0.5;
  std::vector<double> t(q.size(), 0.0);
  for (int k = 1; k <= kPerSegment; ++k) {
    t[std::size_t(k)] = tau * k / kPerSegment;
    t[std::size_t(kPerSegment + k)] = tau + (1 - tau) * k / kPerSegment;
  }
  // Least squares for the inner control points with the ends fixed and their tangents kept:
  // p1 = p0 + α1·d0, p2 = p3 + α2·d1 with d0, d1 the directions of the span's outer handles
  // (so a smooth joint or junction at either end stays smooth), the 2 × 2 normal equations in
  // α1, α2 (Schneider's fit; where a handle has no length, that point is free), then each
  // sample's parameter moved to its nearest point on the fit (a Newton step) and fitted again,
  // 12 times.
  const Vec2 p0 = q.front(), p3 = q.back();
  const Vec2 h_start = s0.p[1] - s0.p[0], h_end = s1.p[2] - s1.p[3];
  const bool keep0 = norm(h_start) > 1e-9, keep1 = norm(h_end) > 1e-9;
  const Vec2 d0 = keep0 ? h_start / norm(h_start) : Vec2{}, d1 = keep1 ? h_end / norm(h_end) : Vec2{};
  Cubic fit{{p0, p0, p3, p3}};
  for (int round = 0; round < 12; ++round) {
    // Unknowns: α1 (or p1's x, y) and α2 (or p2's x, y); solved as a small dense system.
    const int n0 = keep0 ? 1 : 2, n1 = keep1 ? 1 : 2, n = n0 + n1;
    double A[4][4] = {}, r[4] = {};
    for (std::size_t k = 0; k < q.size(); ++k) {
      const double s = t[k], w = 1 - s;
      const double b0 = w * w * w, b1 = 3 * s * w * w, b2 = 3 * s * s * w, b3 = s * s * s;
      Vec2 rest = q[k] - p0 * b0 - p3 * b3;
      if (keep0) rest -= p0 * b1;
      if (keep1) rest -= p3 * b2;
      // Columns: each unknown's contribution to the point (a Vec2).
      Vec2 col[4];
      int c = 0;
      if (keep0) col[c++] = d0 * b1;
      else {
        col[c++] = {b1, 0};
        col[c++] = {0, b1};
      }
      if (keep1) col[c++] = d1 * b2;
      else {
        col[c++] = {b2, 0};
        col[c++] = {0, b2};
      }
      for (int i = 0; i < n; ++i) {
        r[i] += dot(col[i], rest);
        for (int j = 0; j < n; ++j) A[i][j] += dot(col[i], col[j]);
      }
    }
    // Gaussian elimination with partial pivoting (n ≤ 4).
    double x[4] = {};
    for (int i = 0; i < n; ++i) {
      int piv = i;
      for (int j = i + 1; j < n; ++j)
        if (std::fabs(A[j][i]) > std::fabs(A[piv][i])) piv = j;
      if (!(std::fabs(A[piv][i]) > 1e-12)) return Error{"merge joint: the two segments are degenerate (no fit)"};
      std::swap(A[i], A[piv]);
      std::swap(r[i], r[piv]);
      for (int j = i + 1; j < n; ++j) {
        const double f = A[j][i] / A[i][i];
        for (int k2 = i; k2 < n; ++k2) A[j][k2] -= f * A[i][k2];
        r[j] -= f * r[i];
      }
    }
    for (int i = n - 1; i >= 0; --i) {
      double v = r[i];
      for (int j = i + 1; j < n; ++j) v -= A[i][j] * x[j];
      x[i] = v / A[i][i];
    }
    const Vec2 p1 = keep0 ? p0 + d0 * x[0] : Vec2{x[0], x[1]};
    const Vec2 p2 = keep1 ? p3 + d1 * x[n0] : Vec2{x[n0], x[n0 + 1]};
    fit = Cubic{{p0, p1, p2, p3}};
    for (std::size_t k = 1; k + 1 < q.size(); ++k) {
      const Vec2 d = fit.eval(t[k]) - q[k], e1 = fit.derivative(t[k]), e2 = fit.second_derivative(t[k]);
      const double den = dot(e1, e1) + dot(d, e2);
      if (den > 1e-12) t[k] = std::clamp(t[k] - dot(d, e1) / den, 0.0, 1.0);
    }
  }
  const Vec2 p1 = fit.p[1], p2 = fit.p[2];
  if (!is_finite(p1) || !is_finite(p2)) return Error{"merge joint: the fit is not finite (degenerate segments)"};
  double worst = 0;
  for (std::size_t k = 0; k < q.size(); ++k) worst = std::max(worst, distance(fit.eval(t[k]), q[k]));
  const double at_joint_fit = t[std::size_t(kPerSegment)];

  // Stops: values pinned at the ends of the merged span and at the joint, then positions remapped.
  for (double u : {double(joint - 1), double(joint), double(joint + 1)}) {
    pin_stop(p.left, u, &interpolate_color, [](double v, Rgb c) { return ColorStop{v, c}; });
    pin_stop(p.right, u, &interpolate_color, [](double v, Rgb c) { return ColorStop{v, c}; });
    pin_stop(p.blur, u, &interpolate_blur, [](double v, double s) { return BlurStop{v, s}; });
  }
  auto remap = [&](double u) {
    if (u <= joint - 1) return u;
    if (u >= joint + 1) return u - 1;
    if (u <= joint) return joint - 1 + (u - (joint - 1)) * at_joint_fit;
    return joint - 1 + at_joint_fit + (u - joint) * (1 - at_joint_fit);
  };
  for (ColorStop& s : p.left) s.u = remap(s.u);
  for (ColorStop& s : p.right) s.u = remap(s.u);
  for (BlurStop& s : p.blur) s.u = remap(s.u);
  const std::size_t i = 3 * std::size_t(joint - 1);
  p.points.erase(p.points.begin() + std::ptrdiff_t(i + 1), p.points.begin() + std::ptrdiff_t(i + 6));
  p.points.insert(p.points.begin() + std::ptrdiff_t(i + 1), {p1, p2});
  if (doc.junctions) {
    std::vector<Joint>& joints = doc.junctions->joints;
    joints.erase(std::remove_if(joints.begin(), joints.end(),
                                [&](const Joint& j) { return j.path == path && j.index == joint; }),
                 joints.end());
    for (Joint& j : joints)
      if (j.path == path && j.index > joint) --j.index;
  }
  return worst;
}

Status join_ends(Document& doc, PathEnd a, PathEnd b) {
  if (Status ok = check_segments(doc, a.path, "join"); !ok) return ok;
  if (Status ok = check_segments(doc, b.path, "join"); !ok) return ok;
  if (a == b) return Error{"join: an end cannot be joined to itself"};
  const auto meeting_of = [&](PathEnd e) -> int {
    if (!doc.junctions) return -1;
    for (std::size_t k = 0; k < doc.junctions->junctions.size(); ++k) {
      const auto& ends = doc.junctions->junctions[k].ends;
      if (std::find(ends.begin(), ends.end(), e) != ends.end()) return int(k);
    }
    return -1;
  };
  const int ma = meeting_of(a), mb = meeting_of(b);
  if (ma >= 0 && ma == mb) return Error{"join: the two ends already meet"};
  if (mb >= 0)
    return Error{"join: path " + n(b.path) + "'s " + (b.at_end ? "end" : "start") +
                 " already meets other ends (it would leave them): join them to it instead"};
  Path& pa = doc.paths[std::size_t(a.path)];
  Path& pb = doc.paths[std::size_t(b.path)];
  const Vec2 target = a.at_end ? pa.points.back() : pa.points.front();
  const std::size_t end = b.at_end ? pb.points.size() - 1 : 0, handle = b.at_end ? end - 1 : 1;
  const Vec2 delta = target - pb.points[end];
  pb.points[end] += delta;
  // The handle moves with its end, unless the path is one segment joined end to end (it is then
  // the other end's handle too: left where it is).
  if (!(a.path == b.path && pb.segment_count() == 1)) pb.points[handle] += delta;
  if (!doc.junctions) return {};
  if (ma >= 0) {
    doc.junctions->junctions[std::size_t(ma)].ends.push_back(b);
    sort_meeting(doc.junctions->junctions[std::size_t(ma)]);
  } else {
    JunctionStructure::Meeting m;
    m.ends = {a, b};
    sort_meeting(m);
    doc.junctions->junctions.push_back(m);
  }
  return {};
}

Result<int> add_color_stop(Document& doc, int path, Side side, double u, Rgb color) {
  if (Status ok = check_path(doc, path, "add colour stop"); !ok) return ok.error();
  Path& p = doc.paths[std::size_t(path)];
  if (Status ok = check_u(p, u, "add colour stop"); !ok) return ok.error();
  if (Status ok = check_color(color, "add colour stop"); !ok) return ok.error();
  int index = 0;
  if (side != Side::kRight) index = insert_sorted(p.left, ColorStop{u, color});
  if (side != Side::kLeft) {
    const int r = insert_sorted(p.right, ColorStop{u, color});
    if (side == Side::kRight) index = r;
  }
  return index;
}

Status set_color_stop(Document& doc, int path, Side side, int index, Rgb color) {
  if (Status ok = check_path(doc, path, "set colour stop"); !ok) return ok;
  if (side == Side::kBoth) return Error{"set colour stop: give one side, left or right"};
  std::vector<ColorStop>& stops = side_of(doc.paths[std::size_t(path)], side);
  if (Status ok = check_index(stops, index, std::string("set colour stop: ") + to_string(side)); !ok) return ok;
  if (Status ok = check_color(color, "set colour stop"); !ok) return ok;
  stops[std::size_t(index)].color = color;
  return {};
}

Result<int> move_color_stop(Document& doc, int path, Side side, int index, double u) {
  if (Status ok = check_path(doc, path, "move colour stop"); !ok) return ok.error();
  if (side == Side::kBoth) return Error{"move colour stop: give one side, left or right"};
  Path& p = doc.paths[std::size_t(path)];
  std::vector<ColorStop>& stops = side_of(p, side);
  if (Status ok = check_index(stops, index, std::string("move colour stop: ") + to_string(side)); !ok) return ok.error();
  if (Status ok = check_u(p, u, "move colour stop"); !ok) return ok.error();
  ColorStop s = stops[std::size_t(index)];
  stops.erase(stops.begin() + index);
  s.u = u;
  return insert_sorted(stops, s);
}

Status delete_color_stop(Document& doc, int path, Side side, int index) {
  if (Status ok = check_path(doc, path, "delete colour stop"); !ok) return ok;
  if (side == Side::kBoth) return Error{"delete colour stop: give one side, left or right"};
  std::vector<ColorStop>& stops = side_of(doc.paths[std::size_t(path)], side);
  if (Status ok = check_index(stops, index, std::string("delete colour stop: ") + to_string(side)); !ok) return ok;
  stops.erase(stops.begin() + index);
  return {};
}

namespace {

Status check_sigma(double sigma, const char* op) {
  if (!(sigma >= 0.0 && sigma <= 1e4)) return Error{std::string(op) + ": σ must be in [0, 10^4] pixels"};
  return {};
}

}  // namespace

Result<int> add_blur_stop(Document& doc, int path, double u, double sigma) {
  if (Status ok = check_path(doc, path, "add blur stop"); !ok) return ok.error();
  Path& p = doc.paths[std::size_t(path)];
  if (Status ok = check_u(p, u, "add blur stop"); !ok) return ok.error();
  if (Status ok = check_sigma(sigma, "add blur stop"); !ok) return ok.error();
  return insert_sorted(p.blur, BlurStop{u, sigma});
}

Status set_blur_stop(Document& doc, int path, int index, double sigma) {
  if (Status ok = check_path(doc, path, "set blur stop"); !ok) return ok;
  std::vector<BlurStop>& stops = doc.paths[std::size_t(path)].blur;
  if (Status ok = check_index(stops, index, "set blur stop"); !ok) return ok;
  if (Status ok = check_sigma(sigma, "set blur stop"); !ok) return ok;
  stops[std::size_t(index)].sigma = sigma;
  return {};
}

Result<int> move_blur_stop(Document& doc, int path, int index, double u) {
  if (Status ok = check_path(doc, path, "move blur stop"); !ok) return ok.error();
  Path& p = doc.paths[std::size_t(path)];
  if (Status ok = check_index(p.blur, index, "move blur stop"); !ok) return ok.error();
  if (Status ok = check_u(p, u, "move blur stop"); !ok) return ok.error();
  BlurStop s = p.blur[std::size_t(index)];
  p.blur.erase(p.blur.begin() + index);
  s.u = u;
  return insert_sorted(p.blur, s);
}

Status delete_blur_stop(Document& doc, int path, int index) {
  if (Status ok = check_path(doc, path, "delete blur stop"); !ok) return ok;
  std::vector<BlurStop>& stops = doc.paths[std::size_t(path)].blur;
  if (Status ok = check_index(stops, index, "delete blur stop"); !ok) return ok;
  stops.erase(stops.begin() + index);
  return {};
}

}  // namespace dcshape
