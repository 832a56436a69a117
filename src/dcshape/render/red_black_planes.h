// RedBlackPlanes: the finest grid of the multigrid solver in a red-black, channel-planar layout.
//
// In a GridSystem a pixel's four channels sit together (f4) and the pixels of a row alternate
// red ((x + y) even) and black. A half-sweep of red-black Gauss–Seidel then reads every other
// pixel, one pixel per 4-lane instruction, and spends most of its loads on broadcasting the
// pixel's link weights. Here every colour has its own rows and every channel its own plane: a
// half-sweep reads contiguous memory and does 8 pixels per 8-lane instruction, the weights of 8
// pixels in one load (about 1.4× as fast as the f4 layout on 2 threads, roses: 0.61–0.80 →
// 0.43–0.54 ms per red-black pair).
//
// Layout. Padded coordinates X = x + 1 ∈ [0, nx + 1], Y = y + 1 ∈ [0, ny + 1] as in GridSystem.
// Pixel (X, Y) has colour c = (X + Y) & 1 (0 red, 1 black) and sits at position K = X / 2 of
// row Y of its colour's planes: float `row(Y) + K` of a plane. Its west and east neighbours are
// of the other colour at K − 1 + s and K + s with s = (Y + c) & 1; north and south at K in rows
// Y ∓ 1. A vector has 8 planes (colour-major, then channel: plane (c, ch) at (4c + ch)·plane);
// the operator has 4 per colour: east link, south link, inverse diagonal, diagonal. Ghost
// pixels, the row margins and the padding past the last pixel are 0 in every plane (an inverse
// diagonal of 0 keeps a sweep's result there 0), so row loops run over whole 8-float blocks.
#pragma once

#include <cstddef>
#include <cstring>
#include <vector>

#include "dcshape/render/grid_system.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// 8 floats: one channel of 8 neighbouring pixels of one colour.
typedef float f8c __attribute__((vector_size(32)));

inline f8c load8(const float* p) {
  f8c v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store8(float* p, f8c v) { std::memcpy(p, &v, sizeof v); }

// In place: m[i][j] ↔ m[j][i] for an 8 × 8 block of floats held in 8 vectors.
inline void transpose8(f8c m[8]) {
  f8c t[8], u[8];
  for (int i = 0; i < 8; i += 2) {
    t[i] = __builtin_shufflevector(m[i], m[i + 1], 0, 8, 1, 9, 4, 12, 5, 13);
    t[i + 1] = __builtin_shufflevector(m[i], m[i + 1], 2, 10, 3, 11, 6, 14, 7, 15);
  }
  for (int i = 0; i < 8; i += 4)
    for (int h = 0; h < 2; ++h) {
      u[i + 2 * h] = __builtin_shufflevector(t[i + h], t[i + 2 + h], 0, 1, 8, 9, 4, 5, 12, 13);
      u[i + 2 * h + 1] = __builtin_shufflevector(t[i + h], t[i + 2 + h], 2, 3, 10, 11, 6, 7, 14, 15);
    }
  for (int i = 0; i < 4; ++i) {
    m[i] = __builtin_shufflevector(u[i], u[i + 4], 0, 1, 2, 3, 8, 9, 10, 11);
    m[i + 4] = __builtin_shufflevector(u[i], u[i + 4], 4, 5, 6, 7, 12, 13, 14, 15);
  }
}

struct RedBlackPlanes {
  static constexpr int kMargin = 8;  ///< floats before position 0 of a row (K − 1 stays inside)
  enum OpPlane { kEast = 0, kSouth = 1, kInverse = 2, kDiagonal = 3 };

  int nx = 0, ny = 0;     ///< pixels (without ghosts)
  int blocks = 0;         ///< 8-float blocks a row loop covers (every pixel, ghosts included)
  int hs = 0;             ///< floats per plane row
  std::size_t plane = 0;  ///< floats per plane
  std::vector<float> op;  ///< 8 operator planes: colour c's OpPlane k at (4c + k)·plane

  /// Sets the size for a w × h grid; the operator planes become 0 (call set_operator).
  void resize(int w, int h, ThreadPool* pool = nullptr);
  /// Floats of one vector (8 planes).
  std::size_t vector_size() const { return 8 * plane; }
  /// Offset of row Y's position 0 in a plane.
  std::size_t row(int Y) const { return std::size_t(Y) * std::size_t(hs) + kMargin; }
  const float* op_plane(int c, int k) const { return op.data() + std::size_t(4 * c + k) * plane; }

  /// The operator planes from a grid's links and Dirichlet terms (GridSystem's wx, wy, dir:
  /// padded arrays of (nx + 2)·(ny + 2) floats, ghosts 0).
  void set_operator(const float* wx, const float* wy, const float* dir, ThreadPool* pool, int min_pixels);
  /// Recomputes the operator planes of pixel p (padded index) from the same arrays.
  void update_pixel(const float* wx, const float* wy, const float* dir, std::size_t p);

  /// v (vector_size() floats, planar) ← u (padded f4 layout of a width × height GridSystem);
  /// ghost and padding entries of v are left as they are (0 once written by assign).
  void scatter(const std::vector<f4>& u, std::vector<float>& v, ThreadPool* pool, int min_pixels) const;
  /// u ← v for every pixel (u's ghosts are left as they are).
  void gather(const std::vector<float>& v, std::vector<f4>& u, ThreadPool* pool, int min_pixels) const;
};

}  // namespace dcshape
