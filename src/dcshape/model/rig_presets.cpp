#include "dcshape/model/rig_presets.h"

#include <cmath>
#include <random>

namespace dcshape {

Rig grid_handles(const Document& doc, int m, unsigned seed) {
  Box2 b = doc.control_bounds();
  const Vec2 shrink{0.1 * b.width(), 0.1 * b.height()};
  b.min += shrink;
  b.max -= shrink;
  Rig rig;
  if (m <= 0) return rig;
  const int cols = int(std::ceil(std::sqrt(double(m)))), rows = (m + cols - 1) / cols;
  const double cw = b.width() / cols, ch = b.height() / rows;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  for (int k = 0; k < m; ++k) {
    const int r = k / cols, c = k % cols;
    const double jx = jitter(rng), jy = jitter(rng);
    rig.handles.push_back(PointHandle{{b.min.x + (c + 0.5 + jx) * cw, b.min.y + (r + 0.5 + jy) * ch}, {}, 0, 1});
  }
  return rig;
}

namespace {

Rig uniform_in(Box2 b, int m, unsigned seed) {
  Rig rig;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < m; ++k) {
    const double x = u(rng), y = u(rng);
    rig.handles.push_back(PointHandle{{b.min.x + x * b.width(), b.min.y + y * b.height()}, {}, 0, 1});
  }
  return rig;
}

}  // namespace

Rig random_handles(const Document& doc, int m, unsigned seed) { return uniform_in(doc.control_bounds(), m, seed); }

Rig cluster_handles(const Document& doc, int m, unsigned seed) {
  const Box2 b = doc.control_bounds();
  const Vec2 c = (b.min + b.max) * 0.5;
  const Vec2 half{0.5 * std::sqrt(0.1) * b.width(), 0.5 * std::sqrt(0.1) * b.height()};
  Box2 small;
  small.add(c - half);
  small.add(c + half);
  return uniform_in(small, m, seed);
}

Rig ellipse_cage(const Document& doc, int n, double margin) {
  const Box2 b = doc.control_bounds();
  const Vec2 c = (b.min + b.max) * 0.5;
  Rig rig;
  if (n < 3) return rig;
  const double k = std::sqrt(2.0) / std::cos(M_PI / n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    rig.cage.rest.push_back(
        {c.x + (0.5 * b.width() * k + margin) * std::cos(a), c.y + (0.5 * b.height() * k + margin) * std::sin(a)});
  }
  rig.cage.target = rig.cage.rest;
  return rig;
}

}  // namespace dcshape
