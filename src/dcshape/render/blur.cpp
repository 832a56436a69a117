// Index: Gaussian kernels · separable passes on interleaved rows · 2 × 2 downsampling ·
// level weights · the blur stack, added up level by level · its transpose (apply_transpose:
// the same chain backwards, plain loops).
#include "dcshape/render/blur.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <type_traits>

namespace dcshape {

namespace {

std::vector<float> gaussian_kernel(double sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> k(std::size_t(2 * r + 1));
  double sum = 0.0;
  for (int i = -r; i <= r; ++i) sum += k[std::size_t(i + r)] = float(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (float& v : k) v = float(v / sum);
  return k;
}

template <class Body>
void rows(ThreadPool* pool, int n, Body&& body) {
  if (pool == nullptr || pool->size() == 1 || n < 64) {
    body(0, n);
    return;
  }
  pool->parallel_for(n, [&](std::int64_t a, std::int64_t b) { body(int(a), int(b)); });
}

// out[i] = Σ_t w[t] · src[t][i] for i < n, in the order of t. Blocks of 16 floats stay in
// registers across the taps (one store per output, not one per tap).
inline void weighted_sum(const float* const* src, const float* w, int taps, std::size_t n,
                         float* out) {
  typedef float f8 __attribute__((vector_size(32)));
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    f8 a0 = {}, a1 = {};
    for (int t = 0; t < taps; ++t) {
      f8 v0, v1;
      std::memcpy(&v0, src[t] + i, sizeof v0);
      std::memcpy(&v1, src[t] + i + 8, sizeof v1);
      a0 += w[t] * v0;
      a1 += w[t] * v1;
    }
    std::memcpy(out + i, &a0, sizeof a0);
    std::memcpy(out + i + 8, &a1, sizeof a1);
  }
  for (; i < n; ++i) {
    float a = 0.0f;
    for (int t = 0; t < taps; ++t) a += w[t] * src[t][i];
    out[i] = a;
  }
}

// Separable Gaussian, in place, in one streaming pass per chunk of rows: each output row is the
// vertical sum of 2r + 1 horizontally blurred rows kept in a ring (in cache), so the image is
// read once and written once, with no scratch image. Rows are contiguous floats (all channels
// interleaved), so both passes are sums of shifted rows. In parallel, each thread takes one chunk
// of rows; the r rows beyond each end of its chunk, which the neighbouring threads overwrite,
// are blurred horizontally into halo buffers first. `row_done(y, row)`, if given, is called with
// each finished row of the blurred image (on the thread that made it).
template <class RowDone>
void separable_blur(Image& img, double sigma, ThreadPool* pool, RowDone&& row_done) {
  if (sigma <= 0.0) return;
  const std::vector<float> k = gaussian_kernel(sigma);
  const int r = static_cast<int>(k.size() / 2), taps = 2 * r + 1;
  const int W = img.width, H = img.height, C = img.channels;
  const std::size_t rowlen = std::size_t(W) * C;
  // Horizontal blur of image row y into out, through a row padded by r clamped pixels.
  auto horizontal = [&](int y, float* out, std::vector<float>& pad, std::vector<const float*>& src) {
    const float* row = img.pixel(0, y);
    std::memcpy(&pad[std::size_t(r) * C], row, rowlen * sizeof(float));
    for (int x = 0; x < r; ++x)
      for (int c = 0; c < C; ++c) {
        pad[std::size_t(x) * C + c] = row[c];
        pad[std::size_t(W + r + x) * C + c] = row[std::size_t(W - 1) * C + c];
      }
    weighted_sum(src.data(), k.data(), taps, rowlen, out);
  };
  const int chunks = (pool == nullptr || pool->size() == 1 || H < 64) ? 1 : pool->size();
  struct Scratch {
    std::vector<float> pad, ring, halo;  // halo: rows y0 − r … y0 − 1, then y1 … y1 + r − 1
    std::vector<const float*> src, vsrc;
  };
  std::vector<Scratch> scratch(static_cast<std::size_t>(chunks));
  // Chunk c of the rows runs on thread c: as many rows as the pool would give it now (it follows
  // the threads' measured speeds).
  std::vector<int> first_row(static_cast<std::size_t>(chunks) + 1, H);
  for (int c = 0; c < chunks; ++c) first_row[std::size_t(c)] = chunks == 1 ? 0 : int(pool->planned_begin(H, c));
  auto bounds = [&](int c) { return std::pair<int, int>{first_row[std::size_t(c)], first_row[std::size_t(c) + 1]}; };
  auto setup = [&](int c) {
    Scratch& sc = scratch[std::size_t(c)];
    sc.pad.resize(std::size_t(W + 2 * r) * C);
    sc.src.resize(std::size_t(taps));
    sc.vsrc.resize(std::size_t(taps));
    for (int t = 0; t < taps; ++t) sc.src[std::size_t(t)] = &sc.pad[std::size_t(t) * C];
    sc.ring.resize(std::size_t(taps) * rowlen);
    sc.halo.resize(std::size_t(2 * r) * rowlen);
    const auto [y0, y1] = bounds(c);
    for (int i = 0; i < r; ++i) {
      horizontal(std::clamp(y0 - r + i, 0, H - 1), &sc.halo[std::size_t(i) * rowlen], sc.pad, sc.src);
      horizontal(std::clamp(y1 + i, 0, H - 1), &sc.halo[std::size_t(r + i) * rowlen], sc.pad, sc.src);
    }
  };
  auto stream = [&](int c) {
    Scratch& sc = scratch[std::size_t(c)];
    const auto [y0, y1] = bounds(c);
    auto ring_row = [&](int a) { return &sc.ring[std::size_t(a % taps) * rowlen]; };
    auto row_of = [&](int a) -> const float* {  // horizontally blurred row a, a in [y0 − r, y1 + r)
      if (a < y0) return &sc.halo[std::size_t(a - (y0 - r)) * rowlen];
      if (a >= y1) return &sc.halo[std::size_t(r + a - y1) * rowlen];
      return ring_row(a);
    };
    for (int a = y0; a < std::min(y1, y0 + r); ++a) horizontal(a, ring_row(a), sc.pad, sc.src);
    for (int y = y0; y < y1; ++y) {
      // Row y + r enters the window (read before any row at or past it is overwritten).
      if (y + r < y1) horizontal(y + r, ring_row(y + r), sc.pad, sc.src);
      for (int t = -r; t <= r; ++t) sc.vsrc[std::size_t(t + r)] = row_of(y + t);
      float* dst = img.pixel(0, y);
      weighted_sum(sc.vsrc.data(), k.data(), taps, rowlen, dst);
      if constexpr (!std::is_same_v<std::decay_t<RowDone>, std::nullptr_t>) row_done(y, dst);
    }
  };
  if (chunks == 1) {
    setup(0);
    stream(0);
    return;
  }
  // The halos first, all of them before any thread writes a row.
  pool->parallel_for(chunks, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t c = a; c < b; ++c) setup(int(c));
  });
  pool->parallel_for(chunks, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t c = a; c < b; ++c) stream(int(c));
  });
}

// out = 2 × 2 averages of in (the last row/column repeats when a size is odd).
void downsample(const Image& in, Image& out, ThreadPool* pool) {
  const int W = (in.width + 1) / 2, H = (in.height + 1) / 2, C = in.channels;
  if (out.width != W || out.height != H || out.channels != C) out = Image(W, H, C, pool);
  rows(pool, H, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y)
      for (int x = 0; x < W; ++x) {
        const int x0 = 2 * x, y0 = 2 * y;
        const int x1 = std::min(x0 + 1, in.width - 1), y1 = std::min(y0 + 1, in.height - 1);
        float* d = out.pixel(x, y);
        const float *a = in.pixel(x0, y0), *b = in.pixel(x1, y0), *c = in.pixel(x0, y1),
                    *e = in.pixel(x1, y1);
        for (int ch = 0; ch < C; ++ch) d[ch] = 0.25f * (a[ch] + b[ch] + c[ch] + e[ch]);
      }
  });
}

// Where a pixel's σ falls among the levels s = {0, 0.5, 1, 2, 4, …}: its hat position, so that
// level k takes the weight max(0, 1 − |k − position|) (linear interpolation in σ between the
// two levels that bracket it). σ ≤ 0 (or NaN): 0; σ < 0.5: 2σ; else, with 2σ = m · 2^e and
// m in [1, 2): e + m (level e + 1 is σ = 2^e / 2). Read from the float's bits, branch-light.
inline float hat_position(float sigma) {
  if (!(sigma > 0.0f)) return 0.0f;
  const float v = 2.0f * sigma;
  if (v < 1.0f) return v;
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const int e = int(bits >> 23) - 127;
  bits = (bits & 0x7fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &bits, sizeof m);
  return float(e) + m;
}

inline float hat_weight(float position, float level) {
  return std::max(0.0f, 1.0f - std::fabs(level - position));
}

// out[x·C + c] (+)= hat_weight(position[x], level) · row[x·C + c] for x < W; kAdd: add, else
// set. RGB rows take 8 pixels (24 floats) per step, the weights spread over the channels by
// shuffles.
template <bool kAdd>
void weighted_row(float* out, const float* row, const float* position, int level, int W, int C) {
  int x = 0;
  const float lv = float(level);
  if (C == 3) {
    typedef float v8 __attribute__((vector_size(32)));
    const v8 zero = {}, one = zero + 1.0f;
    for (; x + 8 <= W; x += 8) {
      v8 p;
      std::memcpy(&p, position + x, sizeof p);
      v8 d = p - lv;
      d = d < zero ? -d : d;
      v8 w = one - d;
      w = w > zero ? w : zero;
      const v8 spread[3] = {__builtin_shufflevector(w, w, 0, 0, 0, 1, 1, 1, 2, 2),
                            __builtin_shufflevector(w, w, 2, 3, 3, 3, 4, 4, 4, 5),
                            __builtin_shufflevector(w, w, 5, 5, 6, 6, 6, 7, 7, 7)};
      for (int k = 0; k < 3; ++k) {
        const std::size_t at = std::size_t(x) * 3 + std::size_t(k) * 8;
        v8 r, o;
        std::memcpy(&r, row + at, sizeof r);
        o = spread[k] * r;
        if constexpr (kAdd) {
          v8 prev;
          std::memcpy(&prev, out + at, sizeof prev);
          o += prev;
        }
        std::memcpy(out + at, &o, sizeof o);
      }
    }
  }
  for (; x < W; ++x) {
    const float w = hat_weight(position[x], lv);
    for (int c = 0; c < C; ++c) {
      const float v = w * row[std::size_t(x) * C + c];
      if constexpr (kAdd) out[std::size_t(x) * C + c] += v;
      else out[std::size_t(x) * C + c] = v;
    }
  }
}

// Level k (reduced: f(k) ≥ 2) from the 2 × 2 averages of level k − 1 already in L: blurred so
// that its variance (full-resolution pixels², `variance` on entry: level k − 1's) reaches σ_k²,
// counting the averaging's own (a 2-tap box at the old spacing).
void blur_reduced_level(Image& L, int k, double& variance, ThreadPool* pool) {
  const double fp = blur_level_factor(k - 1), sk = blur_level_sigma(k);
  variance += 0.25 * fp * fp;
  const double step = sk * sk - variance;
  if (step > 0.0) separable_blur(L, std::sqrt(step) / blur_level_factor(k), pool, nullptr);
  variance = sk * sk;
}

// The transpose of separable_blur(img, sigma): each clamped 1-D pass backwards, vertical first.
// A forward pass reads sample clamp(i + t) with weight k[t]; its transpose adds k[t]·in[i] to
// sample clamp(i + t). Every output sums its inputs in a fixed order (i, then t), whatever the
// number of threads.
void separable_blur_transpose(Image& img, double sigma, ThreadPool* pool) {
  if (sigma <= 0.0) return;
  const std::vector<float> k = gaussian_kernel(sigma);
  const int r = static_cast<int>(k.size() / 2);
  const int W = img.width, H = img.height, C = img.channels;
  const int rowlen = W * C;
  Image mid(W, H, C, pool);
  // Vertical: threads take ranges of the row's floats, so that each writes its own columns.
  rows(pool, rowlen, [&](int a, int b) {
    for (int y = 0; y < H; ++y) {
      const float* src = img.pixel(0, y);
      for (int t = -r; t <= r; ++t) {
        float* dst = mid.pixel(0, std::clamp(y + t, 0, H - 1));
        const float kt = k[std::size_t(t + r)];
        for (int i = a; i < b; ++i) dst[i] += kt * src[i];
      }
    }
  });
  rows(pool, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = mid.pixel(0, y);
      float* dst = img.pixel(0, y);
      std::fill(dst, dst + rowlen, 0.0f);
      for (int x = 0; x < W; ++x)
        for (int t = -r; t <= r; ++t) {
          const float kt = k[std::size_t(t + r)];
          float* d = dst + std::size_t(std::clamp(x + t, 0, W - 1)) * C;
          for (int c = 0; c < C; ++c) d[c] += kt * src[std::size_t(x) * C + c];
        }
    }
  });
}

// The transpose of downsample(in, out): each average's quarter back to its four samples (the
// clamped ones twice). `fine` is resized to fine_w × fine_h and overwritten.
void downsample_transpose(const Image& coarse, int fine_w, int fine_h, Image& fine, ThreadPool* pool) {
  const int C = coarse.channels;
  fine = Image(fine_w, fine_h, C, pool);
  // Coarse row y writes fine rows 2y and 2y + 1 only: rows in parallel without sharing a write.
  rows(pool, coarse.height, [&](int ya, int yb) {
    for (int y = ya; y < yb; ++y)
      for (int x = 0; x < coarse.width; ++x) {
        const int x0 = 2 * x, y0 = 2 * y;
        const int x1 = std::min(x0 + 1, fine_w - 1), y1 = std::min(y0 + 1, fine_h - 1);
        const float* s = coarse.pixel(x, y);
        for (const auto& [fx, fy] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x0, y1}, std::pair{x1, y1}}) {
          float* d = fine.pixel(fx, fy);
          for (int c = 0; c < C; ++c) d[c] += 0.25f * s[c];
        }
      }
  });
}

}  // namespace

void gaussian_blur(Image& img, double sigma, ThreadPool* pool) {
  if (sigma <= 0.0 || img.width == 0 || img.height == 0) return;
  separable_blur(img, sigma, pool, nullptr);
}

void variable_blur(Image& img, const std::vector<float>& sigma, ThreadPool* pool) {
  VariableBlur().apply(img, sigma, pool);
}

// The levels are not kept side by side: every pixel's result is the sum of its hat weights
// times the levels, so each level is added into the result as soon as it is made (in the
// vertical pass, while its rows are in cache), and the full-resolution levels are blurred one
// from the other in place. Memory: the result and one scratch image besides the input.
void SharedBlurLevels::start(int width, int height, ThreadPool* pool) {
  image_width = width;
  image_height = height;
  int w = width, h = height;
  for (int k = 4; k <= first; ++k) {  // levels 4, 5, … halve the size, rounding up
    w = (w + 1) / 2;
    h = (h + 1) / 2;
  }
  input = Image(w, h, 3, pool);
  max_sigma = 0.0f;
  levels.clear();
}

void SharedBlurLevels::finish(ThreadPool* pool) {
  levels.clear();
  levels.push_back(std::move(input));
  input = Image();
  const double s_prev = blur_level_sigma(first - 1);
  double variance = s_prev * s_prev;
  blur_reduced_level(levels.back(), first, variance, pool);
  for (int k = first + 1; blur_level_sigma(k - 1) < max_sigma; ++k) {
    Image next;
    downsample(levels.back(), next, pool);
    blur_reduced_level(next, k, variance, pool);
    levels.push_back(std::move(next));
  }
}

void VariableBlur::apply(Image& img, const std::vector<float>& sigma, ThreadPool* pool) {
  apply(img, sigma, pool, BlurWindow{});
}

void VariableBlur::apply(Image& img, const std::vector<float>& sigma, ThreadPool* pool, const BlurWindow& win) {
  const int W = img.width, H = img.height, C = img.channels;
  const std::size_t n = std::size_t(W) * H;
  // Every pixel's hat position once, and per row the range of levels it takes a weight from
  // (so that a level's pass skips the rows that take nothing from it) and its largest σ.
  if (position_.size() != n) assign_big(position_, n, 0.0f, pool);
  row_levels_.assign(std::size_t(H), {0, 0});
  std::vector<float> row_max(std::size_t(H), 0.0f);
  rows(pool, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* sg = &sigma[std::size_t(y) * W];
      float* pos = &position_[std::size_t(y) * W];
      float lo = 1e30f, hi = 0.0f, m = 0.0f;
      for (int x = 0; x < W; ++x) {
        pos[x] = hat_position(sg[x]);
        lo = std::min(lo, pos[x]);
        hi = std::max(hi, pos[x]);
        m = std::max(m, sg[x]);
      }
      row_levels_[std::size_t(y)] = {int(std::floor(lo)), int(std::ceil(hi))};
      row_max[std::size_t(y)] = m;
    }
  });
  float smax = 0.0f;
  for (float m : row_max) smax = std::max(smax, m);
  // Shared levels (a window of a larger image): from `first` on they are the whole image's.
  const int first = win.from != nullptr ? win.from->first : win.into != nullptr ? win.into->first : 1 << 30;
  if (win.into != nullptr) win.into->max_sigma = std::max(win.into->max_sigma, smax);
  if (smax < 0.05f && win.into == nullptr) return;

  // σ of each level and its resolution factor f (the level is stored at W/f × H/f). Pass 1 of
  // shared levels needs the level before the first whatever this window's σ.
  std::vector<float> s{0.0f, 0.5f};
  while (s.back() < smax || (win.into != nullptr && int(s.size()) < first)) s.push_back(s.back() * 2.0f);
  if (win.into != nullptr) s.resize(std::size_t(first));
  std::vector<int> f(s.size(), 1);
  for (std::size_t k = 1; k < s.size(); ++k) f[k] = blur_level_factor(int(k));

  // levels_[k] holds reduced-resolution level k; full-resolution levels live in `img` itself,
  // one after the other.
  if (levels_.size() < s.size()) levels_.resize(s.size());
  Image& result = result_;
  if (result.width != W || result.height != H || result.channels != C) result = Image(W, H, C, pool);
  auto row_uses = [&](int y, int level) {
    return row_levels_[std::size_t(y)].first <= level && level <= row_levels_[std::size_t(y)].second;
  };
  // Level 0 (the sharp image) starts the result.
  rows(pool, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = img.pixel(0, y);
      float* out = result.pixel(0, y);
      weighted_row<false>(out, src, &position_[std::size_t(y) * W], 0, W, C);
    }
  });

  double variance = 0.0;  // of the current level, in full-resolution pixels²
  for (std::size_t k = 1; k < s.size() && int(k) < first; ++k) {
    if (f[k] == 1) {
      // Full resolution: blur the previous level in place and add this one as its rows are done.
      const double step = double(s[k]) * s[k] - variance;
      auto add_row = [&](int y, const float* row) {
        if (!row_uses(y, int(k))) return;
        float* out = result.pixel(0, y);
        weighted_row<true>(out, row, &position_[std::size_t(y) * W], int(k), W, C);
      };
      if (step > 0.0) {
        separable_blur(img, std::sqrt(step), pool, add_row);
      } else {
        rows(pool, H, [&](int y0, int y1) {
          for (int y = y0; y < y1; ++y) add_row(y, img.pixel(0, y));
        });
      }
      variance = double(s[k]) * s[k];
      continue;
    }
    // Reduced resolution: 2 × 2 averages of the previous level, blurred to σ (added below).
    const Image& prev = f[k - 1] == 1 ? img : levels_[k - 1];
    downsample(prev, levels_[k], pool);
    blur_reduced_level(levels_[k], int(k), variance, pool);
  }

  if (win.into != nullptr) {
    // Pass 1 of shared levels: the first shared level's input over the tile, the 2 × 2 averages
    // of level first − 1 (this window's own, exact where the window holds the level's reach).
    const Image& prev = levels_[std::size_t(first - 1)];
    const int fp = f[std::size_t(first - 1)], fs = 2 * fp;
    SharedBlurLevels& sh = *win.into;
    const int ox = win.x / fp, oy = win.y / fp;  // the window's corner in that level's pixels
    const int gx0 = win.tile.x / fs, gy0 = win.tile.y / fs;
    const int gx1 = std::min(sh.input.width, (win.tile.x + win.tile.width + fs - 1) / fs);
    const int gy1 = std::min(sh.input.height, (win.tile.y + win.tile.height + fs - 1) / fs);
    for (int gy = gy0; gy < gy1; ++gy)
      for (int gx = gx0; gx < gx1; ++gx) {
        const int x0 = std::clamp(2 * gx - ox, 0, prev.width - 1), y0 = std::clamp(2 * gy - oy, 0, prev.height - 1);
        const int x1 = std::min(x0 + 1, prev.width - 1), y1 = std::min(y0 + 1, prev.height - 1);
        const float *a = prev.pixel(x0, y0), *b = prev.pixel(x1, y0), *c = prev.pixel(x0, y1), *e = prev.pixel(x1, y1);
        float* d = sh.input.pixel(gx, gy);
        for (int ch = 0; ch < C; ++ch) d[ch] = 0.25f * (a[ch] + b[ch] + c[ch] + e[ch]);
      }
    return;
  }

  // The reduced-resolution levels, read bilinearly, in one pass: only pixels whose σ lies
  // above the last full-resolution level take part.
  std::size_t first_reduced = 1;
  while (first_reduced < s.size() && f[first_reduced] == 1) ++first_reduced;
  if (first_reduced < s.size()) {
    // Bilinear taps of every reduced level stored at 1/f of full resolution, per full-resolution
    // column and row (pixel centres aligned, edges clamped).
    struct Tap {
      int i0, i1;
      float t;
    };
    // `offset`: the window's corner in the image the level was made for (shared levels).
    auto taps_of = [](int full, int f, int size, int offset) {
      std::vector<Tap> taps(static_cast<std::size_t>(full));
      for (int x = 0; x < full; ++x) {
        const float fx = (float(offset + x) + 0.5f) / f - 0.5f;
        const int x0 = std::clamp(int(std::floor(fx)), 0, size - 1);
        taps[std::size_t(x)] = Tap{x0, std::min(x0 + 1, size - 1), std::clamp(fx - x0, 0.0f, 1.0f)};
      }
      return taps;
    };
    std::vector<std::vector<Tap>> xtaps(s.size()), ytaps(s.size());
    // Level j: this image's own, or from `first` on the shared one (it may end before s does
    // only if a window's σ exceeds every σ of pass 1: those pixels then stop at its last level).
    auto level = [&](std::size_t j) -> const Image* {
      if (int(j) < first) return &levels_[j];
      const std::size_t i = j - std::size_t(first);
      return i < win.from->levels.size() ? &win.from->levels[i] : nullptr;
    };
    for (std::size_t j = first_reduced; j < s.size(); ++j) {
      const Image* L = level(j);
      if (L == nullptr) continue;
      const bool shared = int(j) >= first;
      xtaps[j] = taps_of(W, f[j], L->width, shared ? win.x : 0);
      ytaps[j] = taps_of(H, f[j], L->height, shared ? win.y : 0);
    }
    rows(pool, H, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        if (row_levels_[std::size_t(y)].second < int(first_reduced)) continue;
        float* out = result.pixel(0, y);
        const float* pos = &position_[std::size_t(y) * W];
        for (int x = 0; x < W; ++x) {
          const std::size_t k = std::size_t(pos[x]);  // the lower bracketing level
          if (k + 1 < first_reduced) continue;
          for (std::size_t j : {k, k + 1}) {
            if (j < first_reduced || j >= s.size()) continue;
            const float w = hat_weight(pos[x], float(j));
            if (w == 0.0f) continue;
            const Image* Lp = level(j);
            if (Lp == nullptr) continue;
            const Image& L = *Lp;
            const Tap tx = xtaps[j][std::size_t(x)], ty = ytaps[j][std::size_t(y)];
            const float *a = L.pixel(tx.i0, ty.i0), *b = L.pixel(tx.i1, ty.i0);
            const float *c = L.pixel(tx.i0, ty.i1), *d = L.pixel(tx.i1, ty.i1);
            for (int ch = 0; ch < C; ++ch) {
              const float top_v = a[ch] + tx.t * (b[ch] - a[ch]),
                          bottom_v = c[ch] + tx.t * (d[ch] - c[ch]);
              out[std::size_t(x) * C + ch] += w * (top_v + ty.t * (bottom_v - top_v));
            }
          }
        }
      }
    });
  }
  img.data.swap(result.data);
}

}  // namespace dcshape

namespace dcshape {

// The stack of apply() backwards. Forward, level 0 is the image, each full-resolution level k
// is level k − 1 blurred by the step σ that brings its variance to σ_k², each reduced level the
// 2 × 2 averages of the level before blurred likewise at its resolution; the result is Σ_k W_k ·
// U_k(level k), with W_k the pixels' hat weights and U_k the bilinear read-back of a reduced
// level. Backwards: each reduced level's share U_kᵀ(W_k r), carried down the reduced chain
// (blurᵀ, then averagingᵀ) into the last full-resolution level, then down the full-resolution
// chain, each level adding W_k r.
void VariableBlur::apply_transpose(Image& img, const std::vector<float>& sigma, ThreadPool* pool) {
  const int W = img.width, H = img.height, C = img.channels;
  const std::size_t n = std::size_t(W) * H;
  std::vector<float> pos(n);
  float smax = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    pos[i] = hat_position(sigma[i]);
    smax = std::max(smax, sigma[i]);
  }
  if (smax < 0.05f) return;
  std::vector<float> s{0.0f, 0.5f};
  while (s.back() < smax) s.push_back(s.back() * 2.0f);
  const std::size_t levels = s.size();
  std::vector<int> f(levels, 1), lw(levels, W), lh(levels, H);
  std::vector<double> step(levels, 0.0);  // the Gaussian that makes level k from level k − 1
  double variance = 0.0;
  for (std::size_t k = 1; k < levels; ++k) {
    f[k] = blur_level_factor(int(k));
    double v = variance;
    if (f[k] > 1) {
      const double fp = f[k - 1];
      v += 0.25 * fp * fp;
      lw[k] = (lw[k - 1] + 1) / 2;
      lh[k] = (lh[k - 1] + 1) / 2;
    }
    const double d = double(s[k]) * s[k] - v;
    step[k] = d > 0.0 ? std::sqrt(d) / f[k] : 0.0;
    variance = double(s[k]) * s[k];
  }
  std::size_t first_reduced = 1;
  while (first_reduced < levels && f[first_reduced] == 1) ++first_reduced;

  const Image r = img;
  auto add_weighted = [&](Image& out, std::size_t k) {
    rows(pool, H, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        weighted_row<true>(out.pixel(0, y), r.pixel(0, y), &pos[std::size_t(y) * W], int(k), W, C);
    });
  };

  // The reduced chain, from the coarsest level down: its adjoint arrives at level
  // first_reduced − 1 (full resolution) in `carried`.
  Image carried;
  bool have_carried = false;
  for (std::size_t j = levels; j-- > first_reduced;) {
    Image a(lw[j], lh[j], C);
    if (have_carried) a.data.swap(carried.data);  // carried is this level's size
    // U_jᵀ(W_j r): the bilinear taps of apply, scattered (serially: taps of neighbouring rows
    // meet).
    auto tap = [&](int x, int size) {
      const float fx = (float(x) + 0.5f) / f[j] - 0.5f;
      const int x0 = std::clamp(int(std::floor(fx)), 0, size - 1);
      return std::tuple{x0, std::min(x0 + 1, size - 1), std::clamp(fx - x0, 0.0f, 1.0f)};
    };
    for (int y = 0; y < H; ++y) {
      const auto [j0, j1, ty] = tap(y, lh[j]);
      for (int x = 0; x < W; ++x) {
        const float w = hat_weight(pos[std::size_t(y) * W + x], float(j));
        if (w == 0.0f) continue;
        const auto [i0, i1, tx] = tap(x, lw[j]);
        const float* v = r.pixel(x, y);
        float *d00 = a.pixel(i0, j0), *d10 = a.pixel(i1, j0), *d01 = a.pixel(i0, j1), *d11 = a.pixel(i1, j1);
        for (int c = 0; c < C; ++c) {
          const float wv = w * v[c];
          d00[c] += wv * (1 - tx) * (1 - ty);
          d10[c] += wv * tx * (1 - ty);
          d01[c] += wv * (1 - tx) * ty;
          d11[c] += wv * tx * ty;
        }
      }
    }
    separable_blur_transpose(a, step[j], pool);
    downsample_transpose(a, lw[j - 1], lh[j - 1], carried, pool);
    have_carried = true;
  }

  // The full-resolution chain: levels 0 … last.
  const std::size_t last = std::min(first_reduced, levels) - 1;
  Image acc(W, H, C, pool);
  if (have_carried) acc.data.swap(carried.data);
  add_weighted(acc, last);
  for (std::size_t k = last; k >= 1; --k) {
    separable_blur_transpose(acc, step[k], pool);
    add_weighted(acc, k - 1);
  }
  img.data.swap(acc.data);
}

}  // namespace dcshape
