#include "dcshape/edit/area_select.h"

#include "dcshape/mesh/domain.h"

namespace dcshape {

Selection paths_inside(const Document& doc, const std::vector<Vec2>& polygon) {
  Selection out;
  if (polygon.size() < 3) return out;
  Box2 box;
  for (Vec2 p : polygon) box.add(p);
  for (std::size_t p = 0; p < doc.paths.size(); ++p) {
    const Path& path = doc.paths[p];
    if (path.segment_count() == 0) continue;
    bool inside = true;
    for (int s = 0; inside && s < path.segment_count(); ++s) {
      const Cubic c = path.segment(s);
      for (int k = 0; inside && k <= 8; ++k) {
        const Vec2 q = c.eval(k / 8.0);
        inside = q.x >= box.min.x && q.x <= box.max.x && q.y >= box.min.y && q.y <= box.max.y &&
                 point_in_polygon(polygon, q);
      }
    }
    if (inside) out.push_back(int(p));
  }
  return out;
}

}  // namespace dcshape
