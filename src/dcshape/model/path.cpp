#include "dcshape/model/path.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dcshape {

namespace {

// Index of the last stop with stop.u <= u, or -1. Stops are sorted by u; for repeated u the
// last one wins (a step).
template <class Stop>
std::ptrdiff_t last_at_or_before(const std::vector<Stop>& stops, double u) {
  auto it = std::upper_bound(stops.begin(), stops.end(), u,
                             [](double value, const Stop& s) { return value < s.u; });
  return (it - stops.begin()) - 1;
}

template <class Stop, class Value, class Get, class Mix>
Value interpolate(const std::vector<Stop>& stops, double u, Value empty, Get get, Mix mix) {
  if (stops.empty()) return empty;
  if (u <= stops.front().u) return get(stops.front());
  if (u >= stops.back().u) return get(stops.back());
  const std::ptrdiff_t i = last_at_or_before(stops, u);
  const Stop& a = stops[static_cast<std::size_t>(i)];
  const Stop& b = stops[static_cast<std::size_t>(i) + 1];
  const double span = b.u - a.u;
  if (span <= 0.0) return get(b);
  return mix(get(a), get(b), (u - a.u) / span);
}

}  // namespace

Cubic Path::segment(int s) const {
  assert(s >= 0 && s < segment_count());
  const std::size_t i = 3 * static_cast<std::size_t>(s);
  return Cubic{{points[i], points[i + 1], points[i + 2], points[i + 3]}};
}

Vec2 Path::eval(double u) const {
  const int m = segment_count();
  assert(m > 0);
  u = std::clamp(u, 0.0, static_cast<double>(m));
  int s = std::min(static_cast<int>(std::floor(u)), m - 1);
  return segment(s).eval(u - s);
}

bool Path::is_closed(double tol) const {
  return segment_count() > 0 && distance(points.front(), points.back()) <= tol;
}

std::optional<Rgb> parse_hex_rgb(std::string_view text) {
  auto digit = [](char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  int d[6];
  for (int k = 0; k < 6; ++k)
    if ((d[k] = digit(text[std::size_t(k + 1)])) < 0) return std::nullopt;
  return Rgb{double(16 * d[0] + d[1]), double(16 * d[2] + d[3]), double(16 * d[4] + d[5])};
}

std::string hex_rgb(const Rgb& c) {
  static const char* kDigits = "0123456789abcdef";
  std::string out = "#";
  for (double v : {c.r, c.g, c.b}) {
    const int i = std::isfinite(v) ? int(std::lround(std::clamp(v, 0.0, 255.0))) : 0;
    out += kDigits[i / 16];
    out += kDigits[i % 16];
  }
  return out;
}

Rgb interpolate_color(const std::vector<ColorStop>& stops, double u) {
  return interpolate(
      stops, u, Rgb{}, [](const ColorStop& s) { return s.color; },
      [](const Rgb& a, const Rgb& b, double t) {
        return Rgb{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
      });
}

double interpolate_blur(const std::vector<BlurStop>& stops, double u) {
  return interpolate(
      stops, u, 0.0, [](const BlurStop& s) { return s.sigma; },
      [](double a, double b, double t) { return a + (b - a) * t; });
}

Rgb Path::left_color(double u) const { return interpolate_color(left, u); }
Rgb Path::right_color(double u) const { return interpolate_color(right, u); }
double Path::blur_at(double u) const { return interpolate_blur(blur, u); }

void Path::normalize_stops() {
  const double m = segment_count();
  auto fix = [m](auto& stops) {
    for (auto& s : stops) s.u = std::clamp(s.u, 0.0, m);
    std::stable_sort(stops.begin(), stops.end(), [](const auto& a, const auto& b) { return a.u < b.u; });
  };
  fix(left);
  fix(right);
  fix(blur);
}

Box2 Path::control_bounds() const {
  Box2 box;
  for (const Vec2& p : points) box.add(p);
  return box;
}

}  // namespace dcshape
