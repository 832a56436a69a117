#include "dcshape/model/document.h"

namespace dcshape {

int Document::segment_count() const {
  int n = 0;
  for (const Path& p : paths) n += p.segment_count();
  return n;
}

int Document::closed_path_count(double tol) const {
  int n = 0;
  for (const Path& p : paths) n += p.is_closed(tol) ? 1 : 0;
  return n;
}

std::size_t Document::color_stop_count() const {
  std::size_t n = 0;
  for (const Path& p : paths) n += p.left.size() + p.right.size();
  return n;
}

std::size_t Document::blur_stop_count() const {
  std::size_t n = 0;
  for (const Path& p : paths) n += p.blur.size();
  return n;
}

Box2 Document::control_bounds() const {
  Box2 box;
  for (const Path& p : paths) box.add(p.control_bounds());
  return box;
}

}  // namespace dcshape
