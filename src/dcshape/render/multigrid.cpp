// Index: Level (one grid of the hierarchy) · sweeps and residual · coarsening (Galerkin,
// piecewise constant) · dense coarsest solve · V-cycle · preconditioned conjugate gradients.
#include "dcshape/render/multigrid.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "dcshape/render/red_black_planes.h"
#include "dcshape/util/big_buffer.h"

namespace dcshape {

namespace {

inline f4 splat(float v) { return f4{v, v, v, v}; }
// Lane-wise |v| and max (vector selects, no scalar code); for f4 and f8.
template <class V>
inline V absv(V v) {
  return v < 0 ? -v : v;
}
template <class V>
inline V maxv(V a, V b) {
  return a > b ? a : b;
}
inline f4 abs4(f4 v) { return absv(v); }
inline f4 max4(f4 a, f4 b) { return maxv(a, b); }

// Two neighbouring pixels' four channels in one 8-lane vector (one AVX2 register): the
// full-stencil passes (A x, residuals, prolongation) do two pixels per instruction.
typedef float f8 __attribute__((vector_size(32)));

inline f8 load2(const f4* p) {
  f8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(f4* p, f8 v) { std::memcpy(p, &v, sizeof v); }
inline f4 low(f8 v) { return __builtin_shufflevector(v, v, 0, 1, 2, 3); }
inline f4 high(f8 v) { return __builtin_shufflevector(v, v, 4, 5, 6, 7); }
inline f8 twice(f4 v) { return __builtin_shufflevector(v, v, 0, 1, 2, 3, 0, 1, 2, 3); }

// {w[0] four times, w[1] four times}: the scalar weights of two neighbouring pixels.
inline f8 splat_pair(const float* w) {
#if defined(__AVX2__)
  const __m128 two = _mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(w));
  return f8(_mm256_permutevar8x32_ps(_mm256_castps128_ps256(two), _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1)));
#else
  return f8{w[0], w[0], w[0], w[0], w[1], w[1], w[1], w[1]};
#endif
}

// (A x) at the padded indices p and p + 1.
inline f8 apply_pair(const float* wx, const float* wy, const float* dir, const f4* x, std::size_t p,
                     std::size_t stride) {
  const f8 wW = splat_pair(wx + p - 1), wE = splat_pair(wx + p), wN = splat_pair(wy + p - stride),
           wS = splat_pair(wy + p), d = splat_pair(dir + p);
  return (d + wW + wE + wN + wS) * load2(x + p) - wW * load2(x + p - 1) - wE * load2(x + p + 1) -
         wN * load2(x + p - stride) - wS * load2(x + p + stride);
}

// (A x) at the padded index p.
inline f4 apply_one(const float* wx, const float* wy, const float* dir, const f4* x, std::size_t p,
                    std::size_t stride) {
  const float wW = wx[p - 1], wE = wx[p], wN = wy[p - stride], wS = wy[p];
  return (dir[p] + wW + wE + wN + wS) * x[p] - wW * x[p - 1] - wE * x[p + 1] - wN * x[p - stride] -
         wS * x[p + stride];
}

// Runs body(y0, y1) over the rows [0, ny), in parallel when the level is large enough.
template <class Body>
void for_rows(ThreadPool* pool, int nx, int ny, int min_pixels, Body&& body) {
  if (pool == nullptr || pool->size() == 1 || std::int64_t(nx) * ny < min_pixels) {
    body(0, ny);
    return;
  }
  pool->parallel_for(ny, [&](std::int64_t a, std::int64_t b) { body(int(a), int(b)); });
}

// A pair of half-sweeps, first(j, slot) on every row and then second(j, slot) on every row,
// as one pass over memory: row j's first half, then row j − 1's second half, whose neighbours
// (rows j − 2 … j) are final by then. The result is the same as two separate passes. In
// parallel, each chunk of rows (ThreadPool's split) leaves the second half of its boundary rows,
// whose neighbours across the boundary belong to another thread, to a short serial tail.
// `slot` is the chunk's index (for per-chunk sums).
template <class First, class Second>
void pipelined_pair(ThreadPool* pool, int nx, int ny, int min_pixels, First&& first, Second&& second) {
  auto run = [&](int a, int b, int slot) {
    auto deferred = [&](int j) { return (j == a && a > 0) || (j == b - 1 && b < ny); };
    for (int j = a; j < b; ++j) {
      first(j, slot);
      if (j > a && !deferred(j - 1)) second(j - 1, slot);
    }
    if (b > a && !deferred(b - 1)) second(b - 1, slot);
  };
  if (pool == nullptr || pool->size() == 1 || std::int64_t(nx) * ny < min_pixels) {
    run(0, ny, 0);
    return;
  }
  pool->parallel_for(ny, [&](std::int64_t a, std::int64_t b) { run(int(a), int(b), pool->chunk_index(ny, a)); });
  const int K = pool->size();
  for (int k = 0; k < K; ++k) {
    const int a = int(std::int64_t(ny) * k / K), b = int(std::int64_t(ny) * (k + 1) / K);
    if (a >= b) continue;
    if (a > 0) second(a, k);
    if (b < ny && !(b - 1 == a && a > 0)) second(b - 1, k);
  }
}

}  // namespace

// One grid of the hierarchy. Its operator is kept twice: as padded arrays (links, Dirichlet
// terms), which the coarsening and the dense coarsest solve read, and as red-black planes,
// which the sweeps read. Level 0 reads the caller's GridSystem in place (no copy) and uses the
// conjugate-gradient vectors; coarser levels own their arrays and vectors (planar).
struct MultigridSolver::Level {
  int nx = 0, ny = 0, stride = 0;
  const float *wx = nullptr, *wy = nullptr, *dir = nullptr;  // the operator, read access
  std::vector<float> own_wx, own_wy, own_dir;                 // storage of coarse levels
  RedBlackPlanes rb;
  std::vector<float> x, b;  // V-cycle vectors, red-black planes (coarse levels)
  std::vector<std::uint32_t> stamp;  // marks aggregates already recomputed in update_operator
  std::uint32_t stamp_generation = 0;

  std::size_t size() const { return std::size_t(stride) * (ny + 2); }
  std::size_t index(int i, int j) const { return std::size_t(j + 1) * stride + (i + 1); }

  void resize(int w, int h, bool coarse, ThreadPool* pool) {
    nx = w;
    ny = h;
    stride = w + 2;
    if (coarse) {
      assign_big(own_wx, size(), 0.0f, pool);
      assign_big(own_wy, size(), 0.0f, pool);
      assign_big(own_dir, size(), 0.0f, pool);
      wx = own_wx.data();
      wy = own_wy.data();
      dir = own_dir.data();
    }
    rb.resize(w, h, pool);
    x.clear();
    b.clear();
    if (coarse) {
      assign_big(x, rb.vector_size(), 0.0f, pool);
      assign_big(b, rb.vector_size(), 0.0f, pool);
    }
    stamp.assign(coarse ? size() : 0, 0);
    stamp_generation = 0;
  }
};

// The residual on padded f4 arrays (apply_operator, for tests).
namespace {

struct LevelOps {
  // r = b − A x on rows [j0, j1).
  static void residual(const float* wx, const float* wy, const float* dir, const f4* b, const f4* x,
                       f4* r, int nx, int stride, int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      std::size_t p = std::size_t(j + 1) * stride + 1;
      int i = 0;
      for (; i + 1 < nx; i += 2, p += 2)
        store2(r + p, load2(b + p) - apply_pair(wx, wy, dir, x, p, std::size_t(stride)));
      if (i < nx) r[p] = b[p] - apply_one(wx, wy, dir, x, p, std::size_t(stride));
    }
  }
};

// The finest grid's passes on red-black planes (red_black_planes.h). `Y` is a padded row in
// [1, ny]; vectors are 8 planes (colour, channel); every loop covers whole 8-float blocks, whose
// ghost and padding entries are 0 and stay 0.
struct PlaneOps {
  using G = RedBlackPlanes;

  static float sum_lanes(f8c v) {
    const f8c h = v + __builtin_shufflevector(v, v, 4, 5, 6, 7, 0, 1, 2, 3);
    return h[0] + h[1] + h[2] + h[3];
  }

  // One colour's half-sweep on row Y: x = (b + Σ w x_neighbour) / diagonal; with kDot, adds
  // Σ b·x of the row to dot[ch].
  template <bool kDot>
  static void sweep_row(const G& g, const float* b, float* x, int c, int Y, double* dot = nullptr) {
    const std::size_t P = g.plane;
    const int s = (Y + c) & 1, o = c ^ 1;
    const std::size_t r0 = g.row(Y), rn = g.row(Y - 1), rs = g.row(Y + 1);
    const float* wWp = g.op_plane(o, G::kEast) + r0 + s - 1;
    const float* wEp = g.op_plane(c, G::kEast) + r0;
    const float* wNp = g.op_plane(o, G::kSouth) + rn;
    const float* wSp = g.op_plane(c, G::kSouth) + r0;
    const float* ivp = g.op_plane(c, G::kInverse) + r0;
    f8c acc[4] = {};
    const int n = 8 * g.blocks;
    for (int k = 0; k < n; k += 8) {
      const f8c wW = load8(wWp + k), wE = load8(wEp + k), wN = load8(wNp + k), wS = load8(wSp + k),
                iv = load8(ivp + k);
      for (int ch = 0; ch < 4; ++ch) {
        const float* xo = x + std::size_t(4 * o + ch) * P;
        const f8c bv = load8(b + std::size_t(4 * c + ch) * P + r0 + k);
        const f8c v = (bv + wW * load8(xo + r0 + s - 1 + k) + wE * load8(xo + r0 + s + k) +
                       wN * load8(xo + rn + k) + wS * load8(xo + rs + k)) * iv;
        store8(x + std::size_t(4 * c + ch) * P + r0 + k, v);
        if constexpr (kDot) acc[ch] += bv * v;
      }
    }
    if constexpr (kDot)
      for (int ch = 0; ch < 4; ++ch) dot[ch] += sum_lanes(acc[ch]);
  }

  // The red half-sweep from a zero guess on row Y: x = b / diagonal (its neighbours are 0).
  static void red_from_zero_row(const G& g, const float* b, float* x, int Y) {
    const std::size_t P = g.plane, r0 = g.row(Y);
    const float* ivp = g.op_plane(0, G::kInverse) + r0;
    const int n = 8 * g.blocks;
    for (int k = 0; k < n; k += 8) {
      const f8c iv = load8(ivp + k);
      for (int ch = 0; ch < 4; ++ch)
        store8(x + std::size_t(ch) * P + r0 + k, load8(b + std::size_t(ch) * P + r0 + k) * iv);
    }
  }

  // Colour c's positions K = k0 … k0 + n − 1 (n a multiple of 8) on row Y, all four channels;
  // channel ch of position k0 + k is out[ch·out_stride + k]:
  //   kMode 0: out = A x, and dot[ch] += Σ x·(A x);   kMode 1: out = b − A x (out may be b);
  //   kMode 2: out += b − A x.
  // (Every pointer is a local before the loop: stores through float* could alias g's members.)
  template <int kMode>
  static void apply_row(const G& g, const float* b, const float* x, int c, int Y, int k0, int n,
                        float* out, std::size_t out_stride, double* dot = nullptr) {
    const std::size_t P = g.plane;
    const int s = (Y + c) & 1, o = c ^ 1;
    const std::size_t r0 = g.row(Y) + std::size_t(k0), rn = g.row(Y - 1) + std::size_t(k0),
                      rs = g.row(Y + 1) + std::size_t(k0);
    const float* wWp = g.op_plane(o, G::kEast) + r0 + s - 1;
    const float* wEp = g.op_plane(c, G::kEast) + r0;
    const float* wNp = g.op_plane(o, G::kSouth) + rn;
    const float* wSp = g.op_plane(c, G::kSouth) + r0;
    const float* dp = g.op_plane(c, G::kDiagonal) + r0;
    const float* xc = x + std::size_t(4 * c) * P + r0;
    const float* xo = x + std::size_t(4 * o) * P;
    const float* bc = kMode == 0 ? nullptr : b + std::size_t(4 * c) * P + r0;
    f8c acc[4] = {};
    for (int k = 0; k < n; k += 8) {
      const f8c wW = load8(wWp + k), wE = load8(wEp + k), wN = load8(wNp + k), wS = load8(wSp + k),
                d = load8(dp + k);
      for (int ch = 0; ch < 4; ++ch) {
        const std::size_t cp = std::size_t(ch) * P;
        const f8c xk = load8(xc + cp + k);
        const f8c ax = d * xk - wW * load8(xo + cp + r0 + s - 1 + k) - wE * load8(xo + cp + r0 + s + k) -
                       wN * load8(xo + cp + rn + k) - wS * load8(xo + cp + rs + k);
        float* dst = out + std::size_t(ch) * out_stride + k;
        if constexpr (kMode == 0) {
          store8(dst, ax);
          acc[ch] += xk * ax;
        } else if constexpr (kMode == 1) {
          store8(dst, load8(bc + cp + k) - ax);
        } else {
          store8(dst, load8(dst) + load8(bc + cp + k) - ax);
        }
      }
    }
    if constexpr (kMode == 0)
      for (int ch = 0; ch < 4; ++ch) dot[ch] += sum_lanes(acc[ch]);
  }

  // For coarse rows [J0, J1): the coarse b of aggregate (I, J) = Σ over its 2×2 fine pixels
  // of (b − A x), or over its two red pixels (2I, 2J) and (2I + 1, 2J + 1) only when
  // `red_only` (after a smoothing pair whose last half was black, the black pixels' equations
  // hold). Written into the coarse grid `cg`'s planes `cb`; `tmp`: scratch.
  static void restrict_rows(const G& g, const float* b, const float* x, bool red_only, const G& cg,
                            float* cb, std::vector<float>& tmp, int J0, int J1) {
    const int cnx = cg.nx;
    const int n = (cnx + 7) / 8 * 8;
    // One coarse row per channel in natural order, shifted by one: tmp[ch][X] for X = I + 1.
    const std::size_t tw = std::size_t(std::max(n + 8, 16 * cg.blocks));
    tmp.assign(4 * tw, 0.0f);
    for (int J = J0; J < J1; ++J) {
      const int Y1 = 2 * J + 1, Y2 = 2 * J + 2;  // fine rows 2J and 2J + 1
      const bool has_second = Y2 <= g.ny;
      float* acc = tmp.data() + 1;
      apply_row<1>(g, b, x, 0, Y1, 0, n, acc, tw);                  // (2I, 2J): X = 2I + 1
      if (has_second) apply_row<2>(g, b, x, 0, Y2, 1, n, acc, tw);  // (2I + 1, 2J + 1)
      if (!red_only) {
        apply_row<2>(g, b, x, 1, Y1, 1, n, acc, tw);                  // (2I + 1, 2J)
        if (has_second) apply_row<2>(g, b, x, 1, Y2, 0, n, acc, tw);  // (2I, 2J + 1)
      }
      // Past the last aggregate the fine residual is 0 (ghosts, padding): so is tmp there.
      const int Yc = J + 1;
      const std::size_t at = cg.row(Yc);
      float* even = cb + std::size_t(4 * (Yc & 1)) * cg.plane + at;
      float* odd = cb + std::size_t(4 * ((Yc + 1) & 1)) * cg.plane + at;
      for (int ch = 0; ch < 4; ++ch) {
        const float* t = tmp.data() + std::size_t(ch) * tw;
        const std::size_t cp = std::size_t(ch) * cg.plane;
        for (int k = 0; k < 8 * cg.blocks; k += 8) {
          const f8c lo = load8(t + 2 * k), hi = load8(t + 2 * k + 8);
          store8(even + cp + k, __builtin_shufflevector(lo, hi, 0, 2, 4, 6, 8, 10, 12, 14));
          store8(odd + cp + k, __builtin_shufflevector(lo, hi, 1, 3, 5, 7, 9, 11, 13, 15));
        }
      }
    }
  }

  // x += α·(coarse correction) on the fine rows of coarse rows [J0, J1): every pixel of an
  // aggregate takes its coarse value. cx: the coarse grid `cg`'s planes; `tmp` scratch.
  static void prolong_rows(const G& g, float* x, const G& cg, const float* cx, f4 alpha,
                           std::vector<float>& tmp, int J0, int J1) {
    const std::size_t P = g.plane;
    const int n = 8 * g.blocks;
    const std::size_t tw = std::size_t(std::max(n + 16, 16 * cg.blocks));
    tmp.assign(4 * tw, 0.0f);
    for (int J = J0; J < J1; ++J) {
      // The coarse row per channel in natural order: tmp[ch][X] for X = I + 1 (ghosts 0).
      const int Yc = J + 1;
      const std::size_t at = cg.row(Yc);
      const float* even = cx + std::size_t(4 * (Yc & 1)) * cg.plane + at;
      const float* odd = cx + std::size_t(4 * ((Yc + 1) & 1)) * cg.plane + at;
      for (int ch = 0; ch < 4; ++ch) {
        float* t = tmp.data() + std::size_t(ch) * tw;
        const std::size_t cp = std::size_t(ch) * cg.plane;
        for (int k = 0; k < 8 * cg.blocks; k += 8) {
          const f8c e = load8(even + cp + k), o = load8(odd + cp + k);
          store8(t + 2 * k, __builtin_shufflevector(e, o, 0, 8, 1, 9, 2, 10, 3, 11));
          store8(t + 2 * k + 8, __builtin_shufflevector(e, o, 4, 12, 5, 13, 6, 14, 7, 15));
        }
      }
      for (int Y = 2 * J + 1; Y <= std::min(2 * J + 2, g.ny); ++Y) {
        const std::size_t r0 = g.row(Y);
        for (int c = 0; c < 2; ++c) {
          // Odd rows: red K is aggregate K, black K aggregate K − 1; even rows the other way.
          // Past the east ghost the shifted row is 0; the west ghost takes aggregate −1 (0).
          const int shift = ((Y & 1) == (c == 0 ? 1 : 0)) ? 1 : 0;
          for (int ch = 0; ch < 4; ++ch) {
            float* xc = x + std::size_t(4 * c + ch) * P + r0;
            const float* t = tmp.data() + std::size_t(ch) * tw + shift;
            const float a = alpha[ch];
            for (int k = 0; k < n; k += 8) store8(xc + k, load8(xc + k) + a * load8(t + k));
          }
        }
        // The east ghost X = nx + 1 took its west neighbour's aggregate: back to 0.
        const int Xg = g.nx + 1;
        for (int ch = 0; ch < 4; ++ch) x[std::size_t(4 * ((Xg + Y) & 1) + ch) * P + r0 + std::size_t(Xg / 2)] = 0.0f;
      }
    }
  }
};

}  // namespace

MultigridSolver::MultigridSolver(MultigridOptions options) : options_(options) {}
MultigridSolver::~MultigridSolver() = default;
MultigridSolver::MultigridSolver(MultigridSolver&&) noexcept = default;
MultigridSolver& MultigridSolver::operator=(MultigridSolver&&) noexcept = default;

// Coarse values of aggregate (I, J) of C from its fine pixels 2I..2I+1 × 2J..2J+1 of F.
// Indices past the fine grid land on its ghost ring, whose links and values are all zero.
void MultigridSolver::aggregate(const Level& F, Level& C, int I, int J) {
  const std::size_t q = C.index(I, J);
  const std::size_t f00 = F.index(2 * I, 2 * J);
  const std::size_t f10 = f00 + 1, f01 = f00 + F.stride, f11 = f01 + 1;
  const bool has_x1 = 2 * I + 1 < F.nx, has_y1 = 2 * J + 1 < F.ny;
  float d = F.dir[f00];
  if (has_x1) d += F.dir[f10];
  if (has_y1) d += F.dir[f01];
  if (has_x1 && has_y1) d += F.dir[f11];
  C.own_dir[q] = d;
  // Links leaving the aggregate to the east and to the south.
  C.own_wx[q] = I + 1 < C.nx ? F.wx[f10] + (has_y1 ? F.wx[f11] : 0.0f) : 0.0f;
  C.own_wy[q] = J + 1 < C.ny ? F.wy[f01] + (has_x1 ? F.wy[f11] : 0.0f) : 0.0f;
}

void MultigridSolver::set_operator(const GridSystem& sys, ThreadPool* pool) {
  // Level 0 reads the fine operator in place; the red-black planes copy it for the sweeps.
  if (levels_.empty()) levels_.push_back(std::make_unique<Level>());
  Level& L0 = *levels_[0];
  if (L0.nx != sys.width || L0.ny != sys.height) L0.resize(sys.width, sys.height, false, pool);
  L0.wx = sys.wx.data();
  L0.wy = sys.wy.data();
  L0.dir = sys.dir.data();
  L0.rb.set_operator(L0.wx, L0.wy, L0.dir, pool, options_.parallel_min_pixels);

  // Coarsen by 2×2 aggregation until the grid is small enough for a dense factorization.
  std::size_t l = 0;
  while (std::int64_t(levels_[l]->nx) * levels_[l]->ny > options_.coarsest_unknowns &&
         (levels_[l]->nx > 1 || levels_[l]->ny > 1)) {
    const Level& F = *levels_[l];
    if (levels_.size() <= l + 1) levels_.push_back(std::make_unique<Level>());
    Level& C = *levels_[l + 1];
    const int cnx = (F.nx + 1) / 2, cny = (F.ny + 1) / 2;
    if (C.nx != cnx || C.ny != cny) C.resize(cnx, cny, true, pool);
    for_rows(pool, cnx, cny, options_.parallel_min_pixels, [&](int j0, int j1) {
      for (int J = j0; J < j1; ++J)
        for (int I = 0; I < cnx; ++I) aggregate(F, C, I, J);
    });
    C.rb.set_operator(C.wx, C.wy, C.dir, pool, options_.parallel_min_pixels);
    ++l;
  }
  levels_.resize(l + 1);
  factor_coarsest();
}

bool MultigridSolver::update_operator(const GridSystem& sys, const std::vector<std::size_t>& changed) {
  if (levels_.empty() || levels_[0]->nx != sys.width || levels_[0]->ny != sys.height) return false;
  // Level 0 reads the system in place: only the changed pixels' planes are recomputed.
  Level& L0 = *levels_[0];
  L0.wx = sys.wx.data();
  L0.wy = sys.wy.data();
  L0.dir = sys.dir.data();
  for (std::size_t p : changed) L0.rb.update_pixel(L0.wx, L0.wy, L0.dir, p);

  // Coarser levels: recompute the aggregates that hold a changed pixel; a coarse diagonal also
  // depends on its west and north neighbours' links, so the east and south neighbours of a
  // recomputed aggregate get their diagonals refreshed too.
  std::vector<std::size_t> fine = changed, coarse;
  for (std::size_t l = 0; l + 1 < levels_.size(); ++l) {
    const Level& F = *levels_[l];
    Level& C = *levels_[l + 1];
    ++C.stamp_generation;
    coarse.clear();
    for (std::size_t p : fine) {
      const int i = int(p % F.stride) - 1, j = int(p / F.stride) - 1;
      const std::size_t q = C.index(i / 2, j / 2);
      if (C.stamp[q] == C.stamp_generation) continue;
      C.stamp[q] = C.stamp_generation;
      coarse.push_back(q);
      aggregate(F, C, i / 2, j / 2);
    }
    const std::size_t cst = std::size_t(C.stride);
    for (std::size_t q : coarse)
      for (std::size_t r : {q, q + 1, q + cst}) C.rb.update_pixel(C.wx, C.wy, C.dir, r);
    fine.swap(coarse);
  }
  factor_coarsest();
  return true;
}

// Dense Cholesky of the coarsest operator (double precision). A tiny relative shift keeps it
// definite when a region has no curve at all (pure Neumann: the solution is then 0 there).
void MultigridSolver::factor_coarsest() {
  const Level& K = *levels_.back();
  const int n = K.nx * K.ny;
  coarse_n_ = n;
  coarse_factor_.assign(std::size_t(n) * n, 0.0);
  auto at = [&](int r, int c) -> double& { return coarse_factor_[std::size_t(c) * n + r]; };
  double max_diag = 0.0;
  for (int j = 0; j < K.ny; ++j)
    for (int i = 0; i < K.nx; ++i) {
      const std::size_t p = K.index(i, j);
      const int a = j * K.nx + i;
      const double diag = K.dir[p] + K.wx[p] + K.wx[p - 1] + K.wy[p] + K.wy[p - K.stride];
      at(a, a) = diag;
      max_diag = std::max(max_diag, diag);
      if (i + 1 < K.nx) at(a + 1, a) = at(a, a + 1) = -K.wx[p];
      if (j + 1 < K.ny) at(a + K.nx, a) = at(a, a + K.nx) = -K.wy[p];
    }
  const double shift = 1e-9 * std::max(max_diag, 1.0);
  for (int a = 0; a < n; ++a) at(a, a) += shift;
  for (int c = 0; c < n; ++c) {  // in-place lower Cholesky, column by column
    double d = at(c, c);
    for (int k = 0; k < c; ++k) d -= at(c, k) * at(c, k);
    d = std::sqrt(std::max(d, shift));
    at(c, c) = d;
    for (int r = c + 1; r < n; ++r) {
      double s = at(r, c);
      for (int k = 0; k < c; ++k) s -= at(r, k) * at(c, k);
      at(r, c) = s / d;
    }
  }
}

// Rows of the finest grid: body(Y0, Y1) over padded rows [1, ny], in parallel when large.
namespace {

template <class Body>
void for_plane_rows(ThreadPool* pool, const RedBlackPlanes& g, int min_pixels, Body&& body) {
  for_rows(pool, g.nx, g.ny, min_pixels, [&](int j0, int j1) { body(j0 + 1, j1 + 1); });
}

}  // namespace

void MultigridSolver::ensure_work_vectors(ThreadPool* pool, std::vector<f4>* release_after_u) {
  const std::size_t n = levels_[0]->rb.vector_size();
  // Fresh and zero: the ghost and padding entries must be 0 (nothing writes them but zeros).
  auto fresh = [&](std::vector<float>& v) {
    if (v.size() == n) return;
    std::vector<float>().swap(v);
    assign_big(v, n, 0.0f, pool);
  };
  fresh(u_);
  if (release_after_u != nullptr) {
    // The caller's guess into u_, then freed: the other vectors may take its memory.
    levels_[0]->rb.scatter(*release_after_u, u_, pool, options_.parallel_min_pixels);
    std::vector<f4>().swap(*release_after_u);
  }
  for (std::vector<float>* v : {&r_, &p_, &q_}) fresh(*v);
}

void MultigridSolver::smooth_planes(const float* b, float* x, int sweeps, ThreadPool* pool) {
  const RedBlackPlanes& g = levels_[0]->rb;
  auto half = [&](int c) { return [&g, b, x, c](int j, int) { PlaneOps::sweep_row<false>(g, b, x, c, j + 1); }; };
  for (int s = 0; s < sweeps; ++s) pipelined_pair(pool, g.nx, g.ny, options_.parallel_min_pixels, half(0), half(1));
}

void MultigridSolver::vcycle(int l, const float* b, float* x, ThreadPool* pool) {
  Level& L = *levels_[static_cast<std::size_t>(l)];
  const RedBlackPlanes& g = L.rb;
  const int minpx = options_.parallel_min_pixels;
  if (l == 0) level0_dot_valid_ = false;
  if (static_cast<std::size_t>(l) + 1 == levels_.size()) {
    // Coarsest: forward and back substitution with the dense factor, per channel (in the
    // padded f4 layout; at most coarsest_unknowns pixels).
    std::vector<f4> bn(L.size(), splat(0)), xn(L.size(), splat(0));
    std::vector<float> bp(b, b + g.vector_size()), xp(g.vector_size(), 0.0f);
    g.gather(bp, bn, nullptr, minpx);
    const int n = coarse_n_;
    std::vector<double> y(static_cast<std::size_t>(n));
    auto at = [&](int r, int c) { return coarse_factor_[std::size_t(c) * n + r]; };
    for (int ch = 0; ch < 4; ++ch) {
      for (int a = 0; a < n; ++a) {
        double s = bn[L.index(a % L.nx, a / L.nx)][ch];
        for (int k = 0; k < a; ++k) s -= at(a, k) * y[k];
        y[a] = s / at(a, a);
      }
      for (int a = n - 1; a >= 0; --a) {
        double s = y[a];
        for (int k = a + 1; k < n; ++k) s -= at(k, a) * y[k];
        y[a] = s / at(a, a);
      }
      for (int a = 0; a < n; ++a) xn[L.index(a % L.nx, a / L.nx)][ch] = float(y[a]);
    }
    g.scatter(xn, xp, nullptr, minpx);
    std::copy(xp.begin(), xp.end(), x);
    return;
  }
  auto half = [&](int c) { return [&g, b, x, c](int j, int) { PlaneOps::sweep_row<false>(g, b, x, c, j + 1); }; };
  // The guess is zero: the first red half-sweep sees only zero neighbours (x = b / diagonal on
  // red pixels; the black half then sets every black pixel).
  if (options_.pre_smooth > 0) {
    pipelined_pair(pool, g.nx, g.ny, minpx,
                   [&g, b, x](int j, int) { PlaneOps::red_from_zero_row(g, b, x, j + 1); }, half(1));
  } else {
    std::fill(x, x + g.vector_size(), 0.0f);
  }
  for (int s = 1; s < options_.pre_smooth; ++s) pipelined_pair(pool, g.nx, g.ny, minpx, half(0), half(1));
  // Residual of the smoothed guess, summed straight into the coarse right-hand side (from its
  // red pixels alone after a smoothing pair).
  Level& C = *levels_[static_cast<std::size_t>(l) + 1];
  const bool red_only = options_.pre_smooth > 0;
  for_rows(pool, C.nx, C.ny, minpx, [&](int J0, int J1) {
    std::vector<float> tmp;
    PlaneOps::restrict_rows(g, b, x, red_only, C.rb, C.b.data(), tmp, J0, J1);
  });
  vcycle(l + 1, C.b.data(), C.x.data(), pool);
  const f4 alpha = splat(options_.coarse_scale);
  for_rows(pool, C.nx, C.ny, minpx, [&](int J0, int J1) {
    std::vector<float> tmp;
    PlaneOps::prolong_rows(g, x, C.rb, C.x.data(), alpha, tmp, J0, J1);
  });
  // Post-smoothing, black first. On the finest level the last pair also forms r·z (b is r, x
  // is z): a pixel's z is final once its colour's last half-sweep has run, so the dot product
  // needs no pass of its own.
  const int plain = l == 0 ? options_.post_smooth - 1 : options_.post_smooth;
  for (int s = 0; s < plain; ++s) pipelined_pair(pool, g.nx, g.ny, minpx, half(1), half(0));
  if (l == 0 && options_.post_smooth > 0) {
    const int chunks = pool ? pool->size() : 1;
    std::vector<std::array<double, 4>> part(static_cast<std::size_t>(chunks), {0, 0, 0, 0});
    auto half_dot = [&](int c) {
      return [&g, b, x, c, &part](int j, int slot) {
        PlaneOps::sweep_row<true>(g, b, x, c, j + 1, part[std::size_t(slot)].data());
      };
    };
    pipelined_pair(pool, g.nx, g.ny, minpx, half_dot(1), half_dot(0));
    level0_dot_ = {0, 0, 0, 0};
    for (const auto& c : part)
      for (int ch = 0; ch < 4; ++ch) level0_dot_[std::size_t(ch)] += c[std::size_t(ch)];
    level0_dot_valid_ = true;
  }
}

void MultigridSolver::smooth(const GridSystem& sys, std::vector<f4>& u, int sweeps, ThreadPool* pool) {
  assert(levels_[0]->rb.nx == sys.width && levels_[0]->rb.ny == sys.height && u.size() == sys.padded_size());
  ensure_work_vectors(pool);
  const int minpx = options_.parallel_min_pixels;
  levels_[0]->rb.scatter(u, u_, pool, minpx);
  levels_[0]->rb.scatter(sys.rhs, r_, pool, minpx);
  smooth_planes(r_.data(), u_.data(), sweeps, pool);
  levels_[0]->rb.gather(u_, u, pool, minpx);
}

void MultigridSolver::release_work_vectors() {
  for (std::vector<float>* v : {&u_, &r_, &p_, &q_}) std::vector<float>().swap(*v);
}

void MultigridSolver::apply_preconditioner(const std::vector<f4>& r, std::vector<f4>& z,
                                           ThreadPool* pool) {
  std::vector<float> rr(levels_[0]->rb.vector_size(), 0.0f), zz(levels_[0]->rb.vector_size(), 0.0f);
  levels_[0]->rb.scatter(r, rr, pool, options_.parallel_min_pixels);
  vcycle(0, rr.data(), zz.data(), pool);
  z.assign(r.size(), splat(0));
  levels_[0]->rb.gather(zz, z, pool, options_.parallel_min_pixels);
}

void apply_operator(const GridSystem& s, const std::vector<f4>& x, std::vector<f4>& y) {
  std::vector<f4> zero(s.padded_size(), splat(0));
  y.assign(s.padded_size(), splat(0));
  LevelOps::residual(s.wx.data(), s.wy.data(), s.dir.data(), zero.data(), x.data(), y.data(),
                     s.width, s.stride, 0, s.height);
  for (f4& v : y) v = -v;
}

SolveStats MultigridSolver::solve(const GridSystem& sys, std::vector<f4>& u_out, ThreadPool* pool,
                                  int first_sweeps) {
  assert(!levels_.empty() && levels_[0]->nx == sys.width && levels_[0]->ny == sys.height &&
         levels_[0]->wx == sys.wx.data() && levels_[0]->rb.nx == sys.width && levels_[0]->rb.ny == sys.height);
  const RedBlackPlanes& g = levels_[0]->rb;
  const int ny = g.ny;
  const int minpx = options_.parallel_min_pixels;
  // No guess of the right size: start from 0 (fresh planes are zero).
  const bool zero_guess = u_out.size() != sys.padded_size();
  if (zero_guess) std::vector<float>().swap(u_);
  // (With release_memory the guess is read into the planes, and freed, before the other
  // vectors are allocated.)
  ensure_work_vectors(pool, options_.release_memory && !zero_guess ? &u_out : nullptr);
  const std::size_t P = g.plane, hs = std::size_t(g.hs);
  float *u = u_.data(), *r = r_.data(), *p = p_.data(), *q = q_.data();

  SolveStats stats;
  stats.levels = static_cast<int>(levels_.size());

  // Per-chunk partial sums for the dot products (double accumulation, per channel).
  const int chunks = pool ? pool->size() : 1;
  struct alignas(64) Partial {
    double v[4];
    f4 maxv;
  };
  std::vector<Partial> part(static_cast<std::size_t>(chunks));
  auto reduce = [&](auto&& row_body) {
    for (Partial& c : part) c = Partial{{0, 0, 0, 0}, splat(0)};
    if (pool == nullptr || pool->size() == 1 || std::int64_t(g.nx) * ny < minpx) {
      row_body(1, ny + 1, part[0]);
    } else {
      pool->parallel_for(ny, [&](std::int64_t a, std::int64_t b) {
        row_body(int(a) + 1, int(b) + 1, part[std::size_t(pool->chunk_index(ny, a))]);
      });
    }
    Partial total{{0, 0, 0, 0}, splat(0)};
    for (const Partial& c : part) {
      for (int ch = 0; ch < 4; ++ch) total.v[ch] += c.v[ch];
      total.maxv = max4(total.maxv, c.maxv);
    }
    return total;
  };
  // The contiguous span of rows [Y0, Y1) of plane (colour c, channel ch), margins included.
  auto span = [&](float* v, int c, int ch, int Y0) { return v + std::size_t(4 * c + ch) * P + std::size_t(Y0) * hs; };
  const auto span_length = [&](int Y0, int Y1) { return std::size_t(Y1 - Y0) * hs; };

  // Guess and right-hand side into the planes, the first relaxation, r = b − A u in place.
  if (!options_.release_memory && !zero_guess) levels_[0]->rb.scatter(u_out, u_, pool, minpx);
  levels_[0]->rb.scatter(sys.rhs, r_, pool, minpx);
  if (first_sweeps > 0) smooth_planes(r, u, first_sweeps, pool);
  for_plane_rows(pool, g, minpx, [&](int Y0, int Y1) {
    for (int Y = Y0; Y < Y1; ++Y)
      for (int c = 0; c < 2; ++c)
        PlaneOps::apply_row<1>(g, r, u, c, Y, 0, 8 * g.blocks, r + std::size_t(4 * c) * P + g.row(Y), P);
  });
  vcycle(0, r, p, pool);  // p = z0
  auto dot_from_vcycle = [&](Partial& out) {
    if (!level0_dot_valid_) return false;
    for (int ch = 0; ch < 4; ++ch) out.v[ch] = level0_dot_[std::size_t(ch)];
    out.maxv = splat(0);
    return true;
  };
  auto dot_rz = [&](const float* z) {
    return reduce([&](int Y0, int Y1, Partial& acc) {
      for (int c = 0; c < 2; ++c)
        for (int ch = 0; ch < 4; ++ch) {
          const float* a = span(r, c, ch, Y0);
          const float* bz = z + (a - r);
          f8c s = {};
          const std::size_t m = span_length(Y0, Y1);
          for (std::size_t i = 0; i < m; i += 8) s += load8(a + i) * load8(bz + i);
          acc.v[ch] += PlaneOps::sum_lanes(s);
        }
    });
  };
  Partial rz{};
  if (!dot_from_vcycle(rz)) rz = dot_rz(p);

  bool active[4] = {true, true, true, true};
  for (int it = 0; it < options_.max_iterations; ++it) {
    // q = A p and p·q
    Partial pq = reduce([&](int Y0, int Y1, Partial& acc) {
      for (int Y = Y0; Y < Y1; ++Y)
        for (int c = 0; c < 2; ++c)
          PlaneOps::apply_row<0>(g, nullptr, p, c, Y, 0, 8 * g.blocks, q + std::size_t(4 * c) * P + g.row(Y), P,
                                 acc.v);
    });
    // Per channel: a channel that has converged is frozen (α = 0), so that float round-off
    // in a finished channel cannot blow up while the others go on.
    f4 alpha = splat(0);
    for (int ch = 0; ch < 4; ++ch)
      if (active[ch] && pq.v[ch] > 0.0 && std::isfinite(pq.v[ch])) alpha[ch] = float(rz.v[ch] / pq.v[ch]);
    // u += α p, r −= α q, and the largest change.
    Partial upd = reduce([&](int Y0, int Y1, Partial& acc) {
      const std::size_t m = span_length(Y0, Y1);
      for (int c = 0; c < 2; ++c)
        for (int ch = 0; ch < 4; ++ch) {
          float *uu = span(u, c, ch, Y0), *rr = span(r, c, ch, Y0);
          const float *pp = span(p, c, ch, Y0), *qq = span(q, c, ch, Y0);
          const float a = alpha[ch];
          f8c mx = {};
          for (std::size_t i = 0; i < m; i += 8) {
            const f8c du = a * load8(pp + i);
            store8(uu + i, load8(uu + i) + du);
            store8(rr + i, load8(rr + i) - a * load8(qq + i));
            mx = maxv(mx, absv(du));
          }
          const f8c h = maxv(mx, __builtin_shufflevector(mx, mx, 4, 5, 6, 7, 0, 1, 2, 3));
          acc.maxv[ch] = std::max({acc.maxv[ch], h[0], h[1], h[2], h[3]});
        }
    });
    stats.iterations = it + 1;
    stats.max_update = upd.maxv;
    if (options_.on_iteration) options_.on_iteration(it + 1, upd.maxv);
    bool done = true;
    for (int ch = 0; ch < 4; ++ch) {
      if (upd.maxv[ch] <= options_.tolerance[ch]) active[ch] = false;
      done = done && !active[ch];
    }
    if (done) {
      stats.converged = true;
      break;
    }
    if (options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed)) {
      stats.cancelled = true;
      break;
    }
    float* z = q;  // q is free until the next A p
    vcycle(0, r, z, pool);
    Partial rz_new{};
    if (!dot_from_vcycle(rz_new)) rz_new = dot_rz(z);
    f4 beta;
    for (int ch = 0; ch < 4; ++ch) beta[ch] = active[ch] && rz.v[ch] > 0.0 ? float(rz_new.v[ch] / rz.v[ch]) : 0.0f;
    rz = rz_new;
    for_plane_rows(pool, g, minpx, [&](int Y0, int Y1) {
      const std::size_t m = span_length(Y0, Y1);
      for (int c = 0; c < 2; ++c)
        for (int ch = 0; ch < 4; ++ch) {
          float* pp = span(p, c, ch, Y0);
          const float* zz = span(z, c, ch, Y0);
          const float bt = beta[ch];
          for (std::size_t i = 0; i < m; i += 8) store8(pp + i, load8(zz + i) + bt * load8(pp + i));
        }
    });
  }
  if (options_.release_memory)
    for (std::vector<float>* v : {&r_, &p_, &q_}) std::vector<float>().swap(*v);
  if (u_out.size() != sys.padded_size()) assign_big(u_out, sys.padded_size(), splat(0), pool);
  levels_[0]->rb.gather(u_, u_out, pool, minpx);
  if (options_.release_memory) std::vector<float>().swap(u_);
  return stats;
}

}  // namespace dcshape
