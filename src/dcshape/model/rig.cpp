#include "dcshape/model/rig.h"

#include <cassert>
#include <cmath>

namespace dcshape {

Vec2 PointHandle::apply(Vec2 p) const {
  const double a = rotate_deg * M_PI / 180.0;
  const double c = std::cos(a) * scale, s = std::sin(a) * scale;
  const Vec2 d = p - rest;
  return Vec2{c * d.x - s * d.y, s * d.x + c * d.y} + rest + translate;
}

Vec2 Rig::handle_rest(int i) const {
  assert(i >= 0 && i < handle_count());
  const int c = int(cage.rest.size());
  return i < c ? cage.rest[std::size_t(i)] : handles[std::size_t(i - c)].rest;
}

}  // namespace dcshape
