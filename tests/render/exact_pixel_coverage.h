// Oracle for the anti-aliasing tests: the exact area of a pixel's square beyond a straight line,
// by clipping the square with the half-plane (Sutherland–Hodgman, one plane) and the shoelace
// formula. Independent of the library's closed form (pixel_area_beyond_line).
#pragma once

#include <cmath>
#include <vector>

#include "dcshape/model/vec2.h"

namespace dcshape::testing {

/// Area (pixels², in [0, 1]) of the part of the unit square centred at `centre` where
/// n · (p − q) ≥ 0: the square's share of the half-plane beyond the line through `q` with unit
/// normal `n`. Coordinates in pixels.
inline double exact_square_area_on_side(Vec2 centre, Vec2 q, Vec2 n) {
  auto f = [&](Vec2 p) { return n.x * (p.x - q.x) + n.y * (p.y - q.y); };
  const std::vector<Vec2> square = {{centre.x - 0.5, centre.y - 0.5}, {centre.x + 0.5, centre.y - 0.5},
                                    {centre.x + 0.5, centre.y + 0.5}, {centre.x - 0.5, centre.y + 0.5}};
  std::vector<Vec2> clipped;
  for (std::size_t i = 0; i < square.size(); ++i) {
    const Vec2 a = square[i], b = square[(i + 1) % square.size()];
    const double fa = f(a), fb = f(b);
    if (fa >= 0.0) clipped.push_back(a);
    if ((fa >= 0.0) != (fb >= 0.0)) {
      const double t = fa / (fa - fb);
      clipped.push_back(Vec2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  double twice_area = 0.0;
  for (std::size_t i = 0; i < clipped.size(); ++i) {
    const Vec2 a = clipped[i], b = clipped[(i + 1) % clipped.size()];
    twice_area += a.x * b.y - a.y * b.x;
  }
  return 0.5 * std::fabs(twice_area);
}

/// The same for the side of the line away from the square's centre (the side n · (p − q) > 0 if
/// the centre lies on the line): what the anti-aliasing mixes in from beyond a curve.
inline double exact_area_beyond_line(Vec2 centre, Vec2 q, Vec2 n) {
  const double side = n.x * (centre.x - q.x) + n.y * (centre.y - q.y);
  return exact_square_area_on_side(centre, q, side > 0.0 ? Vec2{-n.x, -n.y} : n);
}

}  // namespace dcshape::testing
