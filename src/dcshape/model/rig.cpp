#include "dcshape/model/rig.h"

#include <cassert>
#include <cmath>

#include "dcshape/model/document.h"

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

std::vector<unsigned char> region_mask(const std::vector<int>& region, std::size_t path_count) {
  std::vector<unsigned char> in(path_count, region.empty() ? 1 : 0);
  for (int p : region)
    if (p >= 0 && std::size_t(p) < path_count) in[std::size_t(p)] = 1;
  return in;
}

Status check_region(const std::vector<int>& region, const Document& doc, const std::string& name) {
  for (std::size_t i = 0; i < region.size(); ++i) {
    const int p = region[i];
    const std::string at = name + ": region[" + std::to_string(i) + "]: path " + std::to_string(p);
    if (p < 0 || std::size_t(p) >= doc.paths.size())
      return Error{at + " does not exist (the document has " + std::to_string(doc.paths.size()) +
                   " paths, numbered from 0)"};
    if (doc.paths[std::size_t(p)].segment_count() == 0) return Error{at + " has no segments: there is nothing to deform"};
  }
  return {};
}

}  // namespace dcshape
