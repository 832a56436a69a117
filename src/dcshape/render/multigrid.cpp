// Index: Level (one grid of the hierarchy) · sweeps and residual · coarsening (Galerkin,
// piecewise constant) · dense coarsest solve · V-cycle · preconditioned conjugate gradients:
// their steps (row sums, start, A p, step, preconditioning, next direction), then solve.
#include "dcshape/render/multigrid.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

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
    const int a = int(pool->chunk(k).first), b = int(pool->chunk(k).second);
    if (a >= b) continue;
    if (a > 0) second(a, k);
    if (b < ny && !(b - 1 == a && a > 0)) second(b - 1, k);
  }
}

}  // namespace

// One grid: the operator (links, diagonal) and the work vectors of the V-cycle. Level 0 reads
// the links and Dirichlet terms of the caller's GridSystem in place (no copy); coarser levels
// own theirs.
struct MultigridSolver::Level {
  int nx = 0, ny = 0, stride = 0;
  const float *wx = nullptr, *wy = nullptr, *dir = nullptr;  // the operator, read access
  std::vector<float> own_wx, own_wy, own_dir;                 // storage of coarse levels
  std::vector<float> inv_diag;
  std::vector<f4> x, b;
  std::vector<std::uint32_t> stamp;  // marks aggregates already recomputed in update_operator
  std::uint32_t stamp_generation = 0;

  std::size_t size() const { return std::size_t(stride) * (ny + 2); }
  std::size_t index(int i, int j) const { return std::size_t(j + 1) * stride + (i + 1); }

  // Level 0 has no vectors of its own: the conjugate-gradient vectors are swapped in.
  void resize(int w, int h, bool with_vectors, ThreadPool* pool) {
    nx = w;
    ny = h;
    stride = w + 2;
    if (with_vectors) {
      assign_big(own_wx, size(), 0.0f, pool);
      assign_big(own_wy, size(), 0.0f, pool);
      assign_big(own_dir, size(), 0.0f, pool);
      wx = own_wx.data();
      wy = own_wy.data();
      dir = own_dir.data();
    }
    assign_big(inv_diag, size(), 0.0f, pool);
    x.clear();
    b.clear();
    if (with_vectors) {
      assign_big(x, size(), splat(0), pool);
      assign_big(b, size(), splat(0), pool);
    }
    stamp.assign(with_vectors ? size() : 0, 0);
    stamp_generation = 0;
  }

  // The full diagonal and its inverse. A pixel with no links and no Dirichlet term (an empty
  // 1×1 region) gets a unit diagonal so that it stays at 0 instead of dividing by zero.
  // Diagonal of pixel p (padded index); ghost pixels are left alone.
  void update_diagonal(std::size_t p) {
    const int i = int(p % stride) - 1, j = int(p / stride) - 1;
    if (i < 0 || j < 0 || i >= nx || j >= ny) return;
    const float d = dir[p] + wx[p] + wx[p - 1] + wy[p] + wy[p - stride];
    inv_diag[p] = d > 0.0f ? 1.0f / d : 1.0f;
  }

  void finish_diagonal(ThreadPool* pool, int min_pixels) {
    for_rows(pool, nx, ny, min_pixels, [&](int j0, int j1) {
      for (int j = j0; j < j1; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t p = index(i, j);
          const float d = dir[p] + wx[p] + wx[p - 1] + wy[p] + wy[p - stride];
          inv_diag[p] = d > 0.0f ? 1.0f / d : 1.0f;
        }
    });
  }
};

// Sweeps and residual on raw padded arrays (shared by the levels and the CG driver).
namespace {

struct LevelOps {
  // One colour's half of a red-black Gauss–Seidel sweep on row j (red: (i + j) even); returns
  // Σ b·x over the updated pixels when kDot.
  template <bool kDot = false>
  static f4 sweep_row(const float* wx, const float* wy, const float* inv, const f4* b, f4* x,
                      int nx, int stride, int colour, int j) {
    const int i0 = (j + colour) & 1;
    std::size_t p = std::size_t(j + 1) * stride + (i0 + 1);
    f4 dot = {0, 0, 0, 0};
    for (int i = i0; i < nx; i += 2, p += 2) {
      const f4 s = b[p] + wx[p - 1] * x[p - 1] + wx[p] * x[p + 1] + wy[p - stride] * x[p - stride] +
                   wy[p] * x[p + stride];
      x[p] = s * inv[p];
      if constexpr (kDot) dot += b[p] * x[p];
    }
    return dot;
  }

  // The red half of a sweep from a zero guess on row j: x = b / diag on red pixels (their
  // neighbours are 0). Black pixels are left as they are: the black half overwrites them.
  static void red_from_zero_row(const float* inv, const f4* b, f4* x, int nx, int stride, int j) {
    const int i0 = j & 1;
    std::size_t p = std::size_t(j + 1) * stride + (i0 + 1);
    for (int i = i0; i < nx; i += 2, p += 2) x[p] = b[p] * inv[p];
  }

  // For coarse rows [J0, J1): cb(I, J) = Σ over the 2×2 fine aggregate of (b − A x).
  static void restricted_residual(const float* wx, const float* wy, const float* dir, const f4* b,
                                  const f4* x, int nx, int ny, int stride, f4* cb, int cnx,
                                  int cstride, int J0, int J1) {
    for (int J = J0; J < J1; ++J) {
      f4* out = cb + std::size_t(J + 1) * cstride + 1;
      for (int I = 0; I < cnx; ++I) out[I] = f4{0, 0, 0, 0};
      for (int j = 2 * J; j < std::min(2 * J + 2, ny); ++j) {
        std::size_t p = std::size_t(j + 1) * stride + 1;
        int i = 0;
        for (; i + 1 < nx; i += 2, p += 2) {
          const f8 r = load2(b + p) - apply_pair(wx, wy, dir, x, p, std::size_t(stride));
          out[i >> 1] += low(r) + high(r);
        }
        if (i < nx) out[i >> 1] += b[p] - apply_one(wx, wy, dir, x, p, std::size_t(stride));
      }
    }
  }

  // For coarse rows [J0, J1): cb(I, J) = red(a) + red(d) over the two red pixels of each
  // aggregate, a = (2I, 2J) and d = (2I + 1, 2J + 1) (d where it lies on the grid); red(p) is
  // the residual of the red pixel at padded index p.
  template <class Red>
  static void restrict_red(int nx, int ny, int stride, f4* cb, int cnx, int cstride, int J0, int J1,
                           Red&& red) {
    const std::size_t st = std::size_t(stride);
    for (int J = J0; J < J1; ++J) {
      f4* out = cb + std::size_t(J + 1) * cstride + 1;
      const std::size_t top = std::size_t(2 * J + 1) * st + 1;  // fine pixel (0, 2J)
      const bool has_second_row = 2 * J + 1 < ny;
      for (int I = 0; I < cnx; ++I) {
        const std::size_t p = top + std::size_t(2 * I);
        f4 r = red(p);
        if (has_second_row && 2 * I + 1 < nx) r += red(p + st + 1);
        out[I] = r;
      }
    }
  }

  // restricted_residual after a smoothing pair whose last half was black: every black pixel's
  // equation then holds (it was solved with its red neighbours final), so only the two red
  // pixels of each aggregate are summed: half the work.
  static void restricted_red_residual(const float* wx, const float* wy, const float* dir, const f4* b,
                                      const f4* x, int nx, int ny, int stride, f4* cb, int cnx,
                                      int cstride, int J0, int J1) {
    const std::size_t st = std::size_t(stride);
    restrict_red(nx, ny, stride, cb, cnx, cstride, J0, J1,
                 [=](std::size_t p) { return b[p] - apply_one(wx, wy, dir, x, p, st); });
  }

  // restricted_red_residual after the pair that starts from zero (red x = b / diag, then the
  // black half): a red pixel's b − diag · x is then 0 and its residual is the pull of its four
  // black neighbours alone, Σ w · x (the same up to round-off, with fewer loads: no b, no
  // diagonal, no value of its own).
  static void restricted_residual_after_zero_pair(const float* wx, const float* wy, const f4* x,
                                                  int nx, int ny, int stride, f4* cb, int cnx,
                                                  int cstride, int J0, int J1) {
    const std::size_t st = std::size_t(stride);
    restrict_red(nx, ny, stride, cb, cnx, cstride, J0, J1, [=](std::size_t p) {
      return wx[p - 1] * x[p - 1] + wy[p - st] * x[p - st] + wx[p] * x[p + 1] + wy[p] * x[p + st];
    });
  }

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

}  // namespace

struct MultigridSolver::RowSum {
  double v[4];  // a dot product's part, per channel
  f4 maxv;      // a largest change, per channel
};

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
  // Level 0 copies the fine operator; its vectors are the V-cycle's work vectors.
  if (levels_.empty()) levels_.push_back(std::make_unique<Level>());
  Level& L0 = *levels_[0];
  if (L0.nx != sys.width || L0.ny != sys.height) L0.resize(sys.width, sys.height, false, pool);
  L0.wx = sys.wx.data();
  L0.wy = sys.wy.data();
  L0.dir = sys.dir.data();
  L0.finish_diagonal(pool, options_.parallel_min_pixels);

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
    C.finish_diagonal(pool, options_.parallel_min_pixels);
    ++l;
  }
  levels_.resize(l + 1);
  factor_coarsest();
}

bool MultigridSolver::update_operator(const GridSystem& sys, const std::vector<std::size_t>& changed) {
  if (levels_.empty() || levels_[0]->nx != sys.width || levels_[0]->ny != sys.height) return false;
  // Level 0 reads the system in place: only the changed pixels' diagonals are recomputed.
  Level& L0 = *levels_[0];
  L0.wx = sys.wx.data();
  L0.wy = sys.wy.data();
  L0.dir = sys.dir.data();
  for (std::size_t p : changed) L0.update_diagonal(p);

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
    for (std::size_t q : coarse) {
      C.update_diagonal(q);
      C.update_diagonal(q + 1);
      C.update_diagonal(q + cst);
    }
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

void MultigridSolver::vcycle(int l, ThreadPool* pool) {
  Level& L = *levels_[static_cast<std::size_t>(l)];
  const int minpx = options_.parallel_min_pixels;
  if (static_cast<std::size_t>(l) + 1 == levels_.size()) {
    // Coarsest: forward and back substitution with the dense factor, per channel.
    const int n = coarse_n_;
    std::vector<double> y(static_cast<std::size_t>(n));
    auto at = [&](int r, int c) { return coarse_factor_[std::size_t(c) * n + r]; };
    for (int ch = 0; ch < 4; ++ch) {
      for (int a = 0; a < n; ++a) {
        double s = L.b[L.index(a % L.nx, a / L.nx)][ch];
        for (int k = 0; k < a; ++k) s -= at(a, k) * y[k];
        y[a] = s / at(a, a);
      }
      for (int a = n - 1; a >= 0; --a) {
        double s = y[a];
        for (int k = a + 1; k < n; ++k) s -= at(k, a) * y[k];
        y[a] = s / at(a, a);
      }
      for (int a = 0; a < n; ++a) L.x[L.index(a % L.nx, a / L.nx)][ch] = float(y[a]);
    }
    return;
  }

  const float *wx = L.wx, *wy = L.wy, *inv = L.inv_diag.data();
  const f4* b = L.b.data();
  f4* x = L.x.data();
  const int nx = L.nx, stride = L.stride;
  auto half = [&](int colour) {
    return [=](int j, int) { LevelOps::sweep_row(wx, wy, inv, b, x, nx, stride, colour, j); };
  };
  // The guess is zero: the first red half-sweep sees only zero neighbours (x = b / diag on red
  // pixels; the black half then sets every black pixel).
  if (options_.pre_smooth > 0) {
    pipelined_pair(pool, nx, L.ny, minpx,
                   [=](int j, int) { LevelOps::red_from_zero_row(inv, b, x, nx, stride, j); }, half(1));
  } else {
    std::fill(L.x.begin(), L.x.end(), splat(0));
  }
  for (int s = 1; s < options_.pre_smooth; ++s) pipelined_pair(pool, nx, L.ny, minpx, half(0), half(1));
  // Residual of the smoothed guess, summed straight into the coarse right-hand side (from
  // its red pixels alone after a smoothing pair).
  Level& C = *levels_[static_cast<std::size_t>(l) + 1];
  const bool smoothed = options_.pre_smooth > 0;
  for_rows(pool, C.nx, C.ny, minpx, [&](int j0, int j1) {
    if (options_.pre_smooth == 1)
      LevelOps::restricted_residual_after_zero_pair(L.wx, L.wy, L.x.data(), L.nx, L.ny, L.stride,
                                                    C.b.data(), C.nx, C.stride, j0, j1);
    else if (smoothed)
      LevelOps::restricted_red_residual(L.wx, L.wy, L.dir, L.b.data(), L.x.data(),
                                        L.nx, L.ny, L.stride, C.b.data(), C.nx, C.stride, j0, j1);
    else
      LevelOps::restricted_residual(L.wx, L.wy, L.dir, L.b.data(), L.x.data(),
                                    L.nx, L.ny, L.stride, C.b.data(), C.nx, C.stride, j0, j1);
  });
  vcycle(l + 1, pool);
  const f4 alpha = splat(options_.coarse_scale);
  for_rows(pool, L.nx, L.ny, minpx, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      std::size_t p = L.index(0, j);
      const f4* c = C.x.data() + C.index(0, j / 2);
      f4* x = L.x.data();
      const f8 alpha2 = twice(alpha);
      int i = 0;
      for (; i + 1 < L.nx; i += 2, p += 2) store2(x + p, load2(x + p) + alpha2 * twice(c[i / 2]));
      if (i < L.nx) x[p] += alpha * c[i / 2];
    }
  });
  for (int s = 0; s < options_.post_smooth; ++s) {
    if (l == 0 && s + 1 == options_.post_smooth) {
      // The last pair on the finest level also forms r·z (b is r there, x is z): a pixel's z
      // is final once its colour's last half-sweep has run, so the dot product needs no pass
      // of its own.
      // Per row (its black half, then its red half), added up in row order: the same result
      // however the rows are split between threads.
      std::vector<std::array<double, 4>>& part = row_dots_;
      part.assign(std::size_t(L.ny), {0, 0, 0, 0});
      auto half_dot = [&](int colour) {
        return [=, &part](int j, int) {
          const f4 row = LevelOps::sweep_row<true>(wx, wy, inv, b, x, nx, stride, colour, j);
          for (int ch = 0; ch < 4; ++ch) part[std::size_t(j)][std::size_t(ch)] += row[ch];
        };
      };
      pipelined_pair(pool, nx, L.ny, minpx, half_dot(1), half_dot(0));
      level0_dot_ = {0, 0, 0, 0};
      for (const auto& c : part)
        for (int ch = 0; ch < 4; ++ch) level0_dot_[std::size_t(ch)] += c[std::size_t(ch)];
      level0_dot_valid_ = true;
    } else {
      pipelined_pair(pool, nx, L.ny, minpx, half(1), half(0));
    }
  }
}

void MultigridSolver::smooth(const GridSystem& sys, std::vector<f4>& u, int sweeps, ThreadPool* pool) {
  const Level& L = *levels_[0];
  assert(L.nx == sys.width && L.ny == sys.height && u.size() == L.size());
  const float *wx = L.wx, *wy = L.wy, *inv = L.inv_diag.data();
  const f4* b = sys.rhs.data();
  f4* x = u.data();
  const int nx = L.nx, stride = L.stride;
  auto half = [&](int colour) {
    return [=](int j, int) { LevelOps::sweep_row(wx, wy, inv, b, x, nx, stride, colour, j); };
  };
  for (int s = 0; s < sweeps; ++s) pipelined_pair(pool, nx, L.ny, options_.parallel_min_pixels, half(0), half(1));
}

void MultigridSolver::release_work_vectors() {
  std::vector<f4>().swap(r_);
  std::vector<f4>().swap(p_);
  std::vector<f4>().swap(q_);
}

void MultigridSolver::apply_preconditioner(const std::vector<f4>& r, std::vector<f4>& z,
                                           ThreadPool* pool) {
  std::vector<f4> rr = r;
  z.assign(r.size(), splat(0));
  precondition_in_place(rr, z, pool);
}

// The V-cycle's level-0 vectors are swapped with the caller's (no copies on the hot path).
void MultigridSolver::precondition_in_place(std::vector<f4>& r, std::vector<f4>& z, ThreadPool* pool) {
  Level& L0 = *levels_[0];
  level0_dot_valid_ = false;
  L0.b.swap(r);
  L0.x.swap(z);
  vcycle(0, pool);
  L0.b.swap(r);
  L0.x.swap(z);
}

// Partial sums per row of level 0 (double accumulation, per channel) of `row_body(j0, j1, acc)`,
// added up in row order: the same result however the rows are split between threads.
template <class RowBody>
MultigridSolver::RowSum MultigridSolver::reduce_rows(RowBody&& row_body, ThreadPool* pool) {
  const Level& L0 = *levels_[0];
  std::vector<RowSum>& part = row_sums_;
  part.resize(std::size_t(L0.ny));
  auto rows = [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      RowSum& c = part[std::size_t(j)];
      c = RowSum{{0, 0, 0, 0}, splat(0)};
      row_body(j, j + 1, c);
    }
  };
  for_rows(pool, L0.nx, L0.ny, options_.parallel_min_pixels, rows);
  RowSum total{{0, 0, 0, 0}, splat(0)};
  for (const RowSum& c : part) {
    for (int ch = 0; ch < 4; ++ch) total.v[ch] += c.v[ch];
    total.maxv = max4(total.maxv, c.maxv);
  }
  return total;
}

// r·z as the last V-cycle's final sweeps formed it, if they did.
bool MultigridSolver::dot_from_vcycle(RowSum& out) const {
  if (!level0_dot_valid_) return false;
  for (int ch = 0; ch < 4; ++ch) out.v[ch] = level0_dot_[std::size_t(ch)];
  out.maxv = splat(0);
  return true;
}

// The conjugate gradients' start: r = b − A u, p = M⁻¹ r; returns r·p.
MultigridSolver::RowSum MultigridSolver::start_iteration(const GridSystem& sys,
                                                         const std::vector<f4>& u,
                                                         ThreadPool* pool) {
  Level& L0 = *levels_[0];
  const std::size_t n = L0.size();
  const int nx = L0.nx, ny = L0.ny, stride = L0.stride;
  std::vector<f4>& r = r_;
  std::vector<f4>& p = p_;
  if (r.size() != n) {
    assign_big(r, n, splat(0), pool);
    assign_big(p, n, splat(0), pool);
    assign_big(q_, n, splat(0), pool);
  }
  for_rows(pool, nx, ny, options_.parallel_min_pixels, [&](int j0, int j1) {
    LevelOps::residual(L0.wx, L0.wy, L0.dir, sys.rhs.data(), u.data(),
                       r.data(), nx, stride, j0, j1);
  });
  precondition_in_place(r, p, pool);  // p = z0
  RowSum rz{};
  if (!dot_from_vcycle(rz)) rz = reduce_rows([&](int j0, int j1, RowSum& acc) {
    for (int j = j0; j < j1; ++j) {
      std::size_t k = L0.index(0, j);
      for (int i = 0; i < nx; ++i, ++k)
        for (int ch = 0; ch < 4; ++ch) acc.v[ch] += double(r[k][ch]) * p[k][ch];
    }
  }, pool);
  return rz;
}

// q = A p; returns p·q.
MultigridSolver::RowSum MultigridSolver::apply_to_direction(ThreadPool* pool) {
  const Level& L0 = *levels_[0];
  const int nx = L0.nx, stride = L0.stride;
  return reduce_rows([&](int j0, int j1, RowSum& acc) {
    for (int j = j0; j < j1; ++j) {
      std::size_t k = L0.index(0, j);
      const float *wx = L0.wx, *wy = L0.wy, *dir = L0.dir;
      f4* qq = q_.data();
      const f4* pp = p_.data();
      f8 row2 = {0, 0, 0, 0, 0, 0, 0, 0};
      int i = 0;
      for (; i + 1 < nx; i += 2, k += 2) {
        const f8 a = apply_pair(wx, wy, dir, pp, k, std::size_t(stride));
        store2(qq + k, a);
        row2 += load2(pp + k) * a;
      }
      f4 row = low(row2) + high(row2);
      if (i < nx) {
        const f4 a = apply_one(wx, wy, dir, pp, k, std::size_t(stride));
        qq[k] = a;
        row += pp[k] * a;
      }
      for (int ch = 0; ch < 4; ++ch) acc.v[ch] += row[ch];
    }
  }, pool);
}

// u += α p, r −= α q; returns the largest change of u (RowSum::maxv).
MultigridSolver::RowSum MultigridSolver::step_along_direction(f4 alpha, std::vector<f4>& u,
                                                              ThreadPool* pool) {
  const Level& L0 = *levels_[0];
  const int nx = L0.nx;
  return reduce_rows([&](int j0, int j1, RowSum& acc) {
    f4 m = splat(0);
    for (int j = j0; j < j1; ++j) {
      std::size_t k = L0.index(0, j);
      f4 *uu = u.data(), *rr = r_.data();
      const f4 *pp = p_.data(), *qq = q_.data();
      const f8 alpha2 = twice(alpha);
      f8 m2 = {0, 0, 0, 0, 0, 0, 0, 0};
      int i = 0;
      for (; i + 1 < nx; i += 2, k += 2) {
        const f8 du = alpha2 * load2(pp + k);
        store2(uu + k, load2(uu + k) + du);
        store2(rr + k, load2(rr + k) - alpha2 * load2(qq + k));
        m2 = maxv(m2, absv(du));
      }
      m = max4(m, max4(low(m2), high(m2)));
      if (i < nx) {
        const f4 du = alpha * pp[k];
        uu[k] += du;
        rr[k] -= alpha * qq[k];
        m = max4(m, abs4(du));
      }
    }
    acc.maxv = max4(acc.maxv, m);
  }, pool);
}

// z = M⁻¹ r, into q (free until the next A p); returns r·z.
MultigridSolver::RowSum MultigridSolver::precondition_residual(ThreadPool* pool) {
  const Level& L0 = *levels_[0];
  const int nx = L0.nx;
  std::vector<f4>& r = r_;
  std::vector<f4>& z = q_;
  precondition_in_place(r, z, pool);
  RowSum rz_new{};
  if (!dot_from_vcycle(rz_new)) rz_new = reduce_rows([&](int j0, int j1, RowSum& acc) {
    for (int j = j0; j < j1; ++j) {
      std::size_t k = L0.index(0, j);
      f4 row = splat(0);
      for (int i = 0; i < nx; ++i, ++k) row += r[k] * z[k];
      for (int ch = 0; ch < 4; ++ch) acc.v[ch] += row[ch];
    }
  }, pool);
  return rz_new;
}

// p = z + β p, with z in q.
void MultigridSolver::next_direction(f4 beta, ThreadPool* pool) {
  const Level& L0 = *levels_[0];
  const int nx = L0.nx;
  for_rows(pool, nx, L0.ny, options_.parallel_min_pixels, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      std::size_t k = L0.index(0, j);
      f4* pp = p_.data();
      const f4* zz = q_.data();
      const f8 beta2 = twice(beta);
      int i = 0;
      for (; i + 1 < nx; i += 2, k += 2) store2(pp + k, load2(zz + k) + beta2 * load2(pp + k));
      if (i < nx) pp[k] = zz[k] + beta * pp[k];
    }
  });
}

SolveStats MultigridSolver::solve(const GridSystem& sys, std::vector<f4>& u, ThreadPool* pool) {
  assert(!levels_.empty() && levels_[0]->nx == sys.width && levels_[0]->ny == sys.height &&
         levels_[0]->wx == sys.wx.data());
  const std::size_t n = levels_[0]->size();
  if (u.size() != n) assign_big(u, n, splat(0), pool);

  SolveStats stats;
  stats.levels = static_cast<int>(levels_.size());
  RowSum rz = start_iteration(sys, u, pool);
  bool active[4] = {true, true, true, true};
  for (int it = 0; it < options_.max_iterations; ++it) {
    const RowSum pq = apply_to_direction(pool);
    // Per channel: a channel that has converged is frozen (α = 0), so that float round-off
    // in a finished channel cannot blow up while the others go on.
    f4 alpha = splat(0);
    for (int ch = 0; ch < 4; ++ch)
      if (active[ch] && pq.v[ch] > 0.0 && std::isfinite(pq.v[ch])) alpha[ch] = float(rz.v[ch] / pq.v[ch]);
    const RowSum upd = step_along_direction(alpha, u, pool);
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
    const RowSum rz_new = precondition_residual(pool);
    f4 beta;
    for (int ch = 0; ch < 4; ++ch) beta[ch] = active[ch] && rz.v[ch] > 0.0 ? float(rz_new.v[ch] / rz.v[ch]) : 0.0f;
    rz = rz_new;
    next_direction(beta, pool);
  }
  return stats;
}

}  // namespace dcshape
