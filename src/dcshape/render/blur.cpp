// Index: Gaussian kernels · separable passes on interleaved rows · 2 × 2 downsampling ·
// the blur stack and its per-pixel interpolation.
#include "dcshape/render/blur.h"

#include <algorithm>
#include <cmath>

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

// Separable Gaussian, in place. The inner loops run over contiguous floats of a row (all
// channels interleaved), so they vectorize.
void separable_blur(Image& img, double sigma, ThreadPool* pool, Image& tmp) {
  if (sigma <= 0.0) return;
  const std::vector<float> k = gaussian_kernel(sigma);
  const int r = static_cast<int>(k.size() / 2);
  const int W = img.width, H = img.height, C = img.channels;
  const std::size_t rowlen = std::size_t(W) * C;
  if (tmp.width != W || tmp.height != H || tmp.channels != C) tmp = Image(W, H, C);
  // Horizontal: a row padded by r clamped pixels on each side.
  rows(pool, H, [&](int y0, int y1) {
    std::vector<float> pad(std::size_t(W + 2 * r) * C);
    for (int y = y0; y < y1; ++y) {
      const float* src = img.pixel(0, y);
      for (int x = -r; x < W + r; ++x) {
        const float* s = src + std::size_t(std::clamp(x, 0, W - 1)) * C;
        std::copy(s, s + C, &pad[std::size_t(x + r) * C]);
      }
      float* dst = tmp.pixel(0, y);
      std::fill(dst, dst + rowlen, 0.0f);
      for (int t = 0; t <= 2 * r; ++t) {
        const float w = k[std::size_t(t)];
        const float* s = &pad[std::size_t(t) * C];
        for (std::size_t i = 0; i < rowlen; ++i) dst[i] += w * s[i];
      }
    }
  });
  // Vertical, back into img.
  rows(pool, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* dst = img.pixel(0, y);
      std::fill(dst, dst + rowlen, 0.0f);
      for (int t = -r; t <= r; ++t) {
        const float w = k[std::size_t(t + r)];
        const float* s = tmp.pixel(0, std::clamp(y + t, 0, H - 1));
        for (std::size_t i = 0; i < rowlen; ++i) dst[i] += w * s[i];
      }
    }
  });
}

// out = 2 × 2 averages of in (the last row/column repeats when a size is odd).
void downsample(const Image& in, Image& out) {
  const int W = (in.width + 1) / 2, H = (in.height + 1) / 2, C = in.channels;
  if (out.width != W || out.height != H || out.channels != C) out = Image(W, H, C);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int x0 = 2 * x, y0 = 2 * y;
      const int x1 = std::min(x0 + 1, in.width - 1), y1 = std::min(y0 + 1, in.height - 1);
      float* d = out.pixel(x, y);
      const float *a = in.pixel(x0, y0), *b = in.pixel(x1, y0), *c = in.pixel(x0, y1), *e = in.pixel(x1, y1);
      for (int ch = 0; ch < C; ++ch) d[ch] = 0.25f * (a[ch] + b[ch] + c[ch] + e[ch]);
    }
}

// Bilinear read of a level stored at 1/f of full resolution, at full-resolution pixel (x, y).
inline void sample_level(const Image& L, int f, int x, int y, float* out) {
  if (f == 1) {
    const float* s = L.pixel(x, y);
    for (int c = 0; c < L.channels; ++c) out[c] = s[c];
    return;
  }
  const float fx = (x + 0.5f) / f - 0.5f, fy = (y + 0.5f) / f - 0.5f;
  const int x0 = std::clamp(int(std::floor(fx)), 0, L.width - 1), y0 = std::clamp(int(std::floor(fy)), 0, L.height - 1);
  const int x1 = std::min(x0 + 1, L.width - 1), y1 = std::min(y0 + 1, L.height - 1);
  const float tx = std::clamp(fx - x0, 0.0f, 1.0f), ty = std::clamp(fy - y0, 0.0f, 1.0f);
  const float *a = L.pixel(x0, y0), *b = L.pixel(x1, y0), *c = L.pixel(x0, y1), *d = L.pixel(x1, y1);
  for (int ch = 0; ch < L.channels; ++ch) {
    const float top = a[ch] + tx * (b[ch] - a[ch]), bottom = c[ch] + tx * (d[ch] - c[ch]);
    out[ch] = top + ty * (bottom - top);
  }
}

}  // namespace

void gaussian_blur(Image& img, double sigma, ThreadPool* pool) {
  if (sigma <= 0.0 || img.width == 0 || img.height == 0) return;
  Image tmp;
  separable_blur(img, sigma, pool, tmp);
}

void variable_blur(Image& img, const std::vector<float>& sigma, ThreadPool* pool) {
  VariableBlur().apply(img, sigma, pool);
}

void VariableBlur::apply(Image& img, const std::vector<float>& sigma, ThreadPool* pool) {
  const int W = img.width, H = img.height, C = img.channels;
  const std::size_t n = std::size_t(W) * H;
  float smax = 0.0f;
  for (std::size_t i = 0; i < n; ++i) smax = std::max(smax, sigma[i]);
  if (smax < 0.05f) return;

  // σ of each level and its resolution factor f (the level is stored at W/f × H/f).
  std::vector<float> s{0.0f, 0.5f};
  while (s.back() < smax) s.push_back(s.back() * 2.0f);
  std::vector<int> f(s.size(), 1);
  for (std::size_t k = 1; k < s.size(); ++k) f[k] = s[k] >= 4.0f ? f[k - 1] * 2 : 1;

  // Level 0 is the sharp image itself; levels_[k] is blurred from level k − 1. The last two
  // entries are scratch: the separable passes' and the output.
  levels_.resize(s.size() + 2);
  Image& tmp = levels_[s.size()];
  Image& result = levels_[s.size() + 1];
  auto level = [&](std::size_t k) -> const Image& { return k == 0 ? img : levels_[k]; };
  double variance = 0.0;  // of the current level, in full-resolution pixels²
  for (std::size_t k = 1; k < s.size(); ++k) {
    Image& L = levels_[k];
    if (f[k] == f[k - 1]) {
      if (L.width != level(k - 1).width || L.height != level(k - 1).height) L = level(k - 1);
      else std::copy(level(k - 1).data.begin(), level(k - 1).data.end(), L.data.begin());
    } else {
      downsample(level(k - 1), L);
      variance += 0.25 * double(f[k - 1]) * f[k - 1];  // the 2-tap box at the old spacing
    }
    const double step = double(s[k]) * s[k] - variance;
    if (step > 0.0) separable_blur(L, std::sqrt(step) / f[k], pool, tmp);
    variance = double(s[k]) * s[k];
  }

  // Per pixel: linear in σ between the two bracketing levels.
  if (result.width != W || result.height != H || result.channels != C) result = Image(W, H, C);
  const float top = s.back();
  rows(pool, H, [&](int y0, int y1) {
    float a[4], b[4];
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const float sp = std::clamp(sigma[std::size_t(y) * W + x], 0.0f, top);
        std::size_t k = 0;
        while (k + 1 < s.size() && s[k + 1] <= sp) ++k;
        float* out = result.pixel(x, y);
        if (k + 1 == s.size()) {
          sample_level(level(k), f[k], x, y, out);
          continue;
        }
        const float t = (sp - s[k]) / (s[k + 1] - s[k]);
        sample_level(level(k), f[k], x, y, a);
        sample_level(level(k + 1), f[k + 1], x, y, b);
        for (int c = 0; c < C; ++c) out[c] = a[c] + t * (b[c] - a[c]);
      }
  });
  img.data.swap(result.data);
}

}  // namespace dcshape
