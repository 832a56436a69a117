// Cubic: one cubic Bézier segment, its evaluation and the geometric queries on it.
//
// Index: Cubic (value type) · eval/derivative/second_derivative · split · sample ·
// arc_length · bounds · closest_point.
// All points are in display coordinates (x right, y down), pixels. The parameter t is the
// Bézier parameter in [0, 1] (uniform, not arc length).
#pragma once

#include <array>
#include <vector>

#include "dcshape/model/vec2.h"

namespace dcshape {

struct Cubic {
  std::array<Vec2, 4> p{};  ///< control points c1..c4 (c1 = start, c4 = end), pixels

  /// Point at parameter t ∈ [0, 1] (de Casteljau; exact at t = 0 and t = 1).
  Vec2 eval(double t) const;
  /// First derivative dB/dt at t, pixels per unit parameter.
  Vec2 derivative(double t) const;
  /// Second derivative d²B/dt² at t.
  Vec2 second_derivative(double t) const;
  /// The two halves [0, t] and [t, 1]; they share the point eval(t) exactly.
  std::array<Cubic, 2> split(double t) const;
  /// n+1 points at t = k/n, k = 0..n (n ≥ 1). First and last are exactly p[0] and p[3].
  std::vector<Vec2> sample(int n) const;
  /// Arc length, pixels; adaptive Gauss–Legendre to absolute tolerance `tol` pixels.
  double arc_length(double tol = 1e-9) const;
  /// Arc length of the part [t0, t1], 0 ≤ t0 ≤ t1 ≤ 1.
  double arc_length(double t0, double t1, double tol = 1e-9) const;
  /// Tight bounding box of the curve (from the roots of the derivative), not of the hull.
  Box2 bounds() const;
  /// Bounding box of the four control points (contains the curve).
  Box2 hull_bounds() const;
};

/// The closest point on a segment to a query point.
struct ClosestPoint {
  double t = 0.0;         ///< parameter of the closest point, [0, 1]
  Vec2 point;             ///< the closest point, pixels
  double distance = 0.0;  ///< |point − query|, pixels
};

/// Closest point on `c` to `q`: the global minimum over t ∈ [0, 1] of |c(t) − q|, robust for
/// cusps, loops, degenerate (all points equal) and straight segments. Exact to 1e-9 px in
/// distance against a dense-sampling oracle refined by Newton's method.
ClosestPoint closest_point(const Cubic& c, Vec2 q);

}  // namespace dcshape
