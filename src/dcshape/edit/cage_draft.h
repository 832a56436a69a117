// CageDraft: the cage tool's polygon while it is being placed — click by click, closed by a
// click on its first vertex (or by close()), with the last vertex removable — before it becomes
// the session's cage (EditorSession::set_cage checks it).
//
// Index: CageDraft (click · close · remove_last · clear).
#pragma once

#include <vector>

#include "dcshape/model/vec2.h"

namespace dcshape {

class CageDraft {
 public:
  enum class Click {
    kAdded,    ///< a vertex was appended
    kClosed,   ///< the click hit the first vertex with ≥ 3 placed: take polygon()
    kIgnored,  ///< a click on the last vertex again (a double click), or a non-finite point
  };
  /// A click at `p` (canvas pixels); `radius` (canvas pixels) is how near the first or last
  /// vertex counts as on it.
  Click click(Vec2 p, double radius);
  /// Closes the polygon (Enter): true if it has ≥ 3 vertices.
  bool close();
  void remove_last();
  void clear() { vertices_.clear(), closed_ = false; }

  bool empty() const { return vertices_.empty(); }
  bool closed() const { return closed_; }
  /// The vertices placed, in order, canvas pixels.
  const std::vector<Vec2>& polygon() const { return vertices_; }

 private:
  std::vector<Vec2> vertices_;
  bool closed_ = false;
};

}  // namespace dcshape
