#include "dcshape/render/red_black_planes.h"

#include <algorithm>

#include "dcshape/util/big_buffer.h"

namespace dcshape {

namespace {

// body(Y0, Y1) over the padded rows [1, ny], in parallel for large grids.
template <class Body>
void for_pixel_rows(ThreadPool* pool, int nx, int ny, int min_pixels, Body&& body) {
  if (pool == nullptr || pool->size() == 1 || std::int64_t(nx) * ny < min_pixels) {
    body(1, ny + 1);
    return;
  }
  pool->parallel_for(ny, [&](std::int64_t a, std::int64_t b) { body(int(a) + 1, int(b) + 1); });
}

// The even and odd entries of 16 consecutive floats.
inline f8c evens(f8c a, f8c b) { return __builtin_shufflevector(a, b, 0, 2, 4, 6, 8, 10, 12, 14); }
inline f8c odds(f8c a, f8c b) { return __builtin_shufflevector(a, b, 1, 3, 5, 7, 9, 11, 13, 15); }

}  // namespace

void RedBlackPlanes::resize(int w, int h, ThreadPool* pool) {
  nx = w;
  ny = h;
  const int positions = (nx + 2) / 2 + 1;  // K = X / 2 for X ∈ [0, nx + 1]
  blocks = (positions + 7) / 8;
  hs = kMargin + 8 * blocks + 8;  // loops read up to K = 8·blocks + 1
  plane = std::size_t(hs) * std::size_t(ny + 2) + kMargin;
  assign_big(op, 8 * plane, 0.0f, pool);
}

void RedBlackPlanes::update_pixel(const float* wx, const float* wy, const float* dir, std::size_t p) {
  const std::size_t st = std::size_t(nx) + 2;
  const int X = int(p % st), Y = int(p / st);
  if (X < 1 || Y < 1 || X > nx || Y > ny) return;
  const int c = (X + Y) & 1;
  const std::size_t at = row(Y) + std::size_t(X / 2);
  const float d = dir[p] + wx[p] + wx[p - 1] + wy[p] + wy[p - st];
  float* o = op.data() + std::size_t(4 * c) * plane + at;
  o[kEast * plane] = wx[p];
  o[kSouth * plane] = wy[p];
  o[kInverse * plane] = d > 0.0f ? 1.0f / d : 1.0f;  // an empty 1×1 region: stays at its b
  o[kDiagonal * plane] = d;
}

void RedBlackPlanes::set_operator(const float* wx, const float* wy, const float* dir, ThreadPool* pool,
                                  int min_pixels) {
  const std::size_t st = std::size_t(nx) + 2;
  for_pixel_rows(pool, nx, ny, min_pixels, [&](int Y0, int Y1) {
    for (int Y = Y0; Y < Y1; ++Y) {
      // Pixels X = 2K (colour Y & 1) and 2K + 1 of the padded row, 8 positions K at a time;
      // the ghosts X = 0 and nx + 1 get zeros (their links and terms are 0 in s).
      const std::size_t n0 = std::size_t(Y) * st;
      float* pl[2] = {op.data() + std::size_t(4 * (Y & 1)) * plane + row(Y),
                      op.data() + std::size_t(4 * ((Y + 1) & 1)) * plane + row(Y)};
      int K = 0;
      for (; 2 * K + 16 <= nx + 2; K += 8) {
        const std::size_t p = n0 + std::size_t(2 * K);
        const f8c wx0 = load8(wx + p), wx1 = load8(wx + p + 8);
        const f8c wy0 = load8(wy + p), wy1 = load8(wy + p + 8);
        // (X = 0's west link is the row above's east ghost link: 0.)
        // (The sum in update_pixel's order: the same rounding.)
        const f8c d0 = load8(dir + p) + wx0 + load8(wx + p - 1) + wy0 + load8(wy + p - st);
        const f8c d1 = load8(dir + p + 8) + wx1 + load8(wx + p + 7) + wy1 + load8(wy + p + 8 - st);
        const f8c dd[2] = {evens(d0, d1), odds(d0, d1)};
        for (int e = 0; e < 2; ++e) {
          float* o = pl[e] + K;
          store8(o + kEast * plane, e == 0 ? evens(wx0, wx1) : odds(wx0, wx1));
          store8(o + kSouth * plane, e == 0 ? evens(wy0, wy1) : odds(wy0, wy1));
          store8(o + kDiagonal * plane, dd[e]);
          store8(o + kInverse * plane, dd[e] > 0.0f ? 1.0f / dd[e] : f8c{} + 1.0f);
        }
      }
      for (int X = std::max(1, 2 * K); X <= nx; ++X) update_pixel(wx, wy, dir, n0 + std::size_t(X));
      // The ghosts X = 0 and nx + 1 (the blocks gave them an inverse diagonal of 1).
      for (int X : {0, nx + 1}) {
        float* o = pl[X & 1] + X / 2;
        o[kEast * plane] = o[kSouth * plane] = o[kInverse * plane] = o[kDiagonal * plane] = 0.0f;
      }
    }
  });
}

void RedBlackPlanes::scatter(const std::vector<f4>& u, std::vector<float>& v, ThreadPool* pool,
                             int min_pixels) const {
  const std::size_t st = std::size_t(nx) + 2;
  for_pixel_rows(pool, nx, ny, min_pixels, [&](int Y0, int Y1) {
    for (int Y = Y0; Y < Y1; ++Y) {
      const float* src = reinterpret_cast<const float*>(u.data() + std::size_t(Y) * st);
      // Even X to colour Y & 1, odd X to the other; ghosts too (they are 0 in u).
      float* d[2] = {v.data() + std::size_t(4 * (Y & 1)) * plane + row(Y),
                     v.data() + std::size_t(4 * ((Y + 1) & 1)) * plane + row(Y)};
      int K = 0;
      for (; 2 * K + 16 <= nx + 2; K += 8) {
        f8c m[8];  // m[j] = pixels 2(K + j) and 2(K + j) + 1
        for (int j = 0; j < 8; ++j) m[j] = load8(src + 8 * (K + j));
        transpose8(m);  // m[l] = lane l of the 8 pixel pairs: even channel l, or odd l − 4
        for (int ch = 0; ch < 4; ++ch) {
          store8(d[0] + std::size_t(ch) * plane + K, m[ch]);
          store8(d[1] + std::size_t(ch) * plane + K, m[4 + ch]);
        }
      }
      for (int X = 2 * K; X <= nx + 1; ++X) {
        float* o = d[X & 1] + X / 2;
        const float* x = src + 4 * X;
        for (int ch = 0; ch < 4; ++ch) o[std::size_t(ch) * plane] = x[ch];
      }
    }
  });
}

void RedBlackPlanes::gather(const std::vector<float>& v, std::vector<f4>& u, ThreadPool* pool,
                            int min_pixels) const {
  const std::size_t st = std::size_t(nx) + 2;
  for_pixel_rows(pool, nx, ny, min_pixels, [&](int Y0, int Y1) {
    for (int Y = Y0; Y < Y1; ++Y) {
      float* dst = reinterpret_cast<float*>(u.data() + std::size_t(Y) * st);
      const float* s[2] = {v.data() + std::size_t(4 * (Y & 1)) * plane + row(Y),
                           v.data() + std::size_t(4 * ((Y + 1) & 1)) * plane + row(Y)};
      // Ghosts are written too: they are 0 in the planes as in u.
      int K = 0;
      for (; 2 * K + 16 <= nx + 2; K += 8) {
        f8c m[8];
        for (int ch = 0; ch < 4; ++ch) {
          m[ch] = load8(s[0] + std::size_t(ch) * plane + K);
          m[4 + ch] = load8(s[1] + std::size_t(ch) * plane + K);
        }
        transpose8(m);
        for (int j = 0; j < 8; ++j) store8(dst + 8 * (K + j), m[j]);
      }
      for (int X = 2 * K; X <= nx + 1; ++X) {
        const float* o = s[X & 1] + X / 2;
        float* x = dst + 4 * X;
        for (int ch = 0; ch < 4; ++ch) x[ch] = o[std::size_t(ch) * plane];
      }
    }
  });
}

}  // namespace dcshape
