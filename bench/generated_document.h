// The generated document of the scale benchmarks (issue 8, "Load"; bind_bench and scale_bench):
// deterministic (std::mt19937 seeded with 7), a 2048 × 2048 canvas with `loops` closed 4-segment
// paths (ellipse-like loops of radius 6–18 px, random colours inside and outside, every tenth
// with a blur stop), centres on a jittered 50-column grid. 5000 loops: 20,000 segments.
#pragma once

#include <cmath>
#include <random>

#include "dcshape/model/document.h"

namespace dcshape::bench {

inline Document generated(int loops) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Document d;
  d.width = d.height = 2048;
  const int cols = 50, rows = (loops + cols - 1) / cols;
  const double cw = 2048.0 / cols, ch = 2048.0 / rows;
  for (int k = 0; k < loops; ++k) {
    const Vec2 c{(k % cols + 0.5 + 0.3 * (u01(rng) - 0.5)) * cw, (k / cols + 0.5 + 0.3 * (u01(rng) - 0.5)) * ch};
    const double rx = 6 + 12 * u01(rng), ry = 6 + 12 * u01(rng);
    const double h = 4.0 / 3.0 * std::tan(M_PI / 8.0);
    Path p;
    for (int s = 0; s < 4; ++s) {
      const double a0 = s * M_PI / 2, a1 = (s + 1) * M_PI / 2;
      const Vec2 e0{std::cos(a0), std::sin(a0)}, e1{std::cos(a1), std::sin(a1)};
      const Vec2 p0{c.x + rx * e0.x, c.y + ry * e0.y}, p3{c.x + rx * e1.x, c.y + ry * e1.y};
      const Vec2 t0{-rx * e0.y, ry * e0.x}, t1{-rx * e1.y, ry * e1.x};
      if (s == 0) p.points.push_back(p0);
      p.points.push_back(p0 + h * t0);
      p.points.push_back(p3 - h * t1);
      p.points.push_back(s == 3 ? p.points.front() : p3);
    }
    auto colour = [&] { return Rgb{255 * u01(rng), 255 * u01(rng), 255 * u01(rng)}; };
    p.left = {{0.0, colour()}, {4.0, colour()}};
    p.right = {{0.0, colour()}, {4.0, colour()}};
    if (k % 10 == 0) p.blur = {{0.0, 2.0}};
    d.paths.push_back(p);
  }
  return d;
}

}  // namespace dcshape::bench
