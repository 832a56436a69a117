#include "dcshape/render/grid_system.h"

#include "dcshape/util/big_buffer.h"

namespace dcshape {

void GridSystem::reset(int w, int h, ThreadPool* pool) {
  width = w;
  height = h;
  stride = w + 2;
  const std::size_t n = padded_size();
  assign_big(wx, n, 0.0f, pool);
  assign_big(wy, n, 0.0f, pool);
  assign_big(dir, n, 0.0f, pool);
  assign_big(rhs, n, f4{0, 0, 0, 0}, pool);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) wx[index(x, y)] = 1.0f;
      if (y + 1 < h) wy[index(x, y)] = 1.0f;
    }
}

}  // namespace dcshape
