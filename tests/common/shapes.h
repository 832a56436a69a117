// Documents built in code for tests: circles, lines, random curves.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "dcshape/model/document.h"

namespace dcshape::testing {

/// A closed path approximating the circle of centre c and radius r with k cubic segments,
/// walked with increasing angle (clockwise on the y-down screen: its left side is outside).
inline Path circle_path(Vec2 c, double r, int k, Rgb left, Rgb right) {
  Path p;
  const double d = 2.0 * std::numbers::pi / k;
  const double h = 4.0 / 3.0 * std::tan(d / 4.0) * r;
  for (int s = 0; s < k; ++s) {
    const double a0 = s * d, a1 = (s + 1) * d;
    const Vec2 e0{std::cos(a0), std::sin(a0)}, e1{std::cos(a1), std::sin(a1)};
    const Vec2 t0{-e0.y, e0.x}, t1{-e1.y, e1.x};
    if (s == 0) p.points.push_back(c + r * e0);
    p.points.push_back(c + r * e0 + h * t0);
    p.points.push_back(c + r * e1 - h * t1);
    p.points.push_back(s + 1 == k ? p.points.front() : c + r * e1);
  }
  p.left = {{0.0, left}};
  p.right = {{0.0, right}};
  return p;
}

/// A straight one-segment path from a to b.
inline Path line_path(Vec2 a, Vec2 b, Rgb left, Rgb right) {
  Path p;
  p.points = {a, lerp(a, b, 1.0 / 3.0), lerp(a, b, 2.0 / 3.0), b};
  p.left = {{0.0, left}};
  p.right = {{0.0, right}};
  return p;
}

/// `n` random paths of 1–3 segments over a w × h canvas with random colours and blur 0.
inline Document random_document(int w, int h, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-5.0, w + 5.0), uy(-5.0, h + 5.0), uc(0.0, 255.0);
  std::uniform_int_distribution<int> segs(1, 3);
  Document d;
  d.width = w;
  d.height = h;
  for (int i = 0; i < n; ++i) {
    Path p;
    const int m = segs(rng);
    for (int k = 0; k < 3 * m + 1; ++k) p.points.push_back({ux(rng), uy(rng)});
    p.left = {{0.0, {uc(rng), uc(rng), uc(rng)}}, {double(m), {uc(rng), uc(rng), uc(rng)}}};
    p.right = {{0.0, {uc(rng), uc(rng), uc(rng)}}, {double(m), {uc(rng), uc(rng), uc(rng)}}};
    d.paths.push_back(p);
  }
  return d;
}

/// The largest distance between corresponding control points of two documents with the same
/// structure, pixels.
inline double max_point_distance(const Document& a, const Document& b) {
  double worst = 0;
  for (std::size_t p = 0; p < a.paths.size(); ++p)
    for (std::size_t i = 0; i < a.paths[p].points.size(); ++i)
      worst = std::max(worst, distance(a.paths[p].points[i], b.paths[p].points[i]));
  return worst;
}

}  // namespace dcshape::testing
