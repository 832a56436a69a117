// GridSystem: the discrete Laplace problem of a diffusion curve image on a pixel grid.
//
// Unknowns are the pixel centres of a width × height grid, 4 channels each (R, G, B in [0, 1]
// and the blur σ in output pixels). Neighbouring pixels are coupled by *links* of conductance 1;
// a link that a curve crosses is cut (conductance 0) and each of its two pixels instead gets a
// Dirichlet term toward the curve's colour on its own side, at the crossing's distance θ
// (in pixel units) from the pixel centre — the symmetric, second-order discretization of Gibou,
// Fedkiw, Cheng & Kang 2002 (J. Comput. Phys. 176). The canvas edge is a natural (Neumann)
// boundary. The matrix is symmetric positive definite wherever a region touches a curve:
//
//   (A u)_p = (dir_p + Σ_q w_pq) u_p − Σ_q w_pq u_q,      b_p = Σ_cut g_p / θ_p,
//   dir_p = Σ_cut 1 / θ_p.
//
// Storage is padded by one ghost pixel on every side (conductance 0), so stencils need no
// branches: index(x, y) = (y + 1)·stride + (x + 1) with stride = width + 2.
#pragma once

#include <cstddef>
#include <vector>

#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// Four floats: the channels R, G, B, blur of one pixel (GCC/Clang vector extension: SIMD).
typedef float f4 __attribute__((vector_size(16)));

struct GridSystem {
  int width = 0;
  int height = 0;
  int stride = 0;            ///< width + 2
  std::vector<float> wx;     ///< link (x, y)–(x+1, y) at index(x, y); 0 or 1; padded size
  std::vector<float> wy;     ///< link (x, y)–(x, y+1) at index(x, y)
  std::vector<float> dir;    ///< Dirichlet diagonal Σ 1/θ at index(x, y)
  std::vector<f4> rhs;       ///< Σ g/θ at index(x, y)

  std::size_t padded_size() const { return std::size_t(stride) * (height + 2); }
  std::size_t index(int x, int y) const { return std::size_t(y + 1) * stride + (x + 1); }

  /// Resizes to w × h with every inner link 1 (no curves), ghosts 0, no Dirichlet terms. New
  /// storage is first touched by `pool`'s threads (big_buffer.h).
  void reset(int w, int h, ThreadPool* pool = nullptr);
};

}  // namespace dcshape
