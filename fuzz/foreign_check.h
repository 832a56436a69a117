// Shared by the fuzz targets of the foreign text formats (.dvg, .mvg): a document read is
// written in the same format and read back to the same document, within what the writer's
// printing costs (15 significant digits for .dvg, a y flip for .mvg).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "dcshape/formats/foreign_text.h"
#include "dcshape/model/document.h"
#include "fuzz_check.h"

namespace dcshape::fuzz {

/// `b` is `a` written and read again: same canvas and counts, flags equal, numbers within a
/// relative 1e-9 of the canvas and the value.
inline void check_near_document(const Document& a, const Document& b) {
  DCSHAPE_FUZZ_CHECK(a.width == b.width && a.height == b.height, "canvas changed");
  DCSHAPE_FUZZ_CHECK(a.paths.size() == b.paths.size(), "path count changed");
  const double canvas = std::max(a.width, a.height);
  auto near = [&](double u, double v, double scale) {
    return std::abs(u - v) <= 1e-9 * (scale + std::abs(u));
  };
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    const Path& p = a.paths[i];
    const Path& q = b.paths[i];
    const std::string where = "path " + std::to_string(i);
    DCSHAPE_FUZZ_CHECK(p.points.size() == q.points.size(), where + ": point count changed");
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      DCSHAPE_FUZZ_CHECK(
          near(p.points[k].x, q.points[k].x, canvas) && near(p.points[k].y, q.points[k].y, canvas),
          where + ": control point " + std::to_string(k) + " moved");
    }
    DCSHAPE_FUZZ_CHECK(p.left_neumann == q.left_neumann && p.right_neumann == q.right_neumann,
                       where + ": Neumann flags changed");
    const double m = std::max(1, p.segment_count());
    for (const auto& [sp, sq] : {std::pair{&p.left, &q.left}, std::pair{&p.right, &q.right}}) {
      DCSHAPE_FUZZ_CHECK(sp->size() == sq->size(), where + ": colour stop count changed");
      for (std::size_t k = 0; k < sp->size(); ++k) {
        const ColorStop& s = (*sp)[k];
        const ColorStop& t = (*sq)[k];
        DCSHAPE_FUZZ_CHECK(near(s.u, t.u, m) && near(s.color.r, t.color.r, 255) &&
                               near(s.color.g, t.color.g, 255) && near(s.color.b, t.color.b, 255),
                           where + ": colour stop " + std::to_string(k) + " changed");
      }
    }
    DCSHAPE_FUZZ_CHECK(p.blur.size() == q.blur.size(), where + ": blur stop count changed");
    for (std::size_t k = 0; k < p.blur.size(); ++k) {
      DCSHAPE_FUZZ_CHECK(
          near(p.blur[k].u, q.blur[k].u, m) && near(p.blur[k].sigma, q.blur[k].sigma, canvas),
          where + ": blur stop " + std::to_string(k) + " changed");
    }
  }
}

}  // namespace dcshape::fuzz
