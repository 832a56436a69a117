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
  if (pool == nullptr || pool->size() == 1) {
    body(0, n);
    return;
  }
  pool->parallel_for(n, [&](std::int64_t a, std::int64_t b) { body(int(a), int(b)); });
}

}  // namespace

void gaussian_blur(Image& img, double sigma, ThreadPool* pool) {
  if (sigma <= 0.0 || img.width == 0 || img.height == 0) return;
  const std::vector<float> k = gaussian_kernel(sigma);
  const int r = static_cast<int>(k.size() / 2);
  const int W = img.width, H = img.height, C = img.channels;
  Image tmp(W, H, C);
  // Horizontal pass into tmp.
  rows(pool, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        float acc[4] = {0, 0, 0, 0};
        for (int t = -r; t <= r; ++t) {
          const float* s = img.pixel(std::clamp(x + t, 0, W - 1), y);
          const float w = k[std::size_t(t + r)];
          for (int c = 0; c < C; ++c) acc[c] += w * s[c];
        }
        float* d = tmp.pixel(x, y);
        for (int c = 0; c < C; ++c) d[c] = acc[c];
      }
  });
  // Vertical pass back into img.
  rows(pool, H, [&](int y0, int y1) {
    std::vector<float> acc(std::size_t(W) * C);
    for (int y = y0; y < y1; ++y) {
      std::fill(acc.begin(), acc.end(), 0.0f);
      for (int t = -r; t <= r; ++t) {
        const float* s = tmp.pixel(0, std::clamp(y + t, 0, H - 1));
        const float w = k[std::size_t(t + r)];
        for (std::size_t i = 0; i < acc.size(); ++i) acc[i] += w * s[i];
      }
      std::copy(acc.begin(), acc.end(), img.pixel(0, y));
    }
  });
}

void variable_blur(Image& img, const std::vector<float>& sigma, ThreadPool* pool) {
  const std::size_t n = std::size_t(img.width) * img.height;
  float smax = 0.0f;
  for (std::size_t i = 0; i < n; ++i) smax = std::max(smax, sigma[i]);
  if (smax < 0.05f) return;
  // Levels 0, 0.5, 1, 2, 4, ... ≥ smax. Each level is blurred from the previous one by the
  // σ that composes to the level's σ (Gaussians compose in quadrature).
  std::vector<float> levels{0.0f, 0.5f};
  while (levels.back() < smax) levels.push_back(levels.back() * 2.0f);
  const Image sharp = img;
  Image prev = sharp, cur;
  // out = Σ over pixels of lerp between the bracketing levels, accumulated level by level.
  std::vector<float> out(img.data.size(), 0.0f);
  auto accumulate = [&](const Image& level_img, std::size_t li) {
    const float s_lo = li > 0 ? levels[li - 1] : -1.0f;
    const float s_mid = levels[li];
    const float s_hi = li + 1 < levels.size() ? levels[li + 1] : 1e30f;
    for (std::size_t i = 0; i < n; ++i) {
      const float s = std::min(sigma[i], levels.back());
      float w = 0.0f;
      if (s >= s_mid && s < s_hi) w = 1.0f - (s - s_mid) / (s_hi - s_mid);
      else if (s < s_mid && s > s_lo) w = (s - s_lo) / (s_mid - s_lo);
      if (li + 1 == levels.size() && s >= s_mid) w = 1.0f;
      if (w != 0.0f)
        for (int c = 0; c < img.channels; ++c) out[i * img.channels + c] += w * level_img.data[i * img.channels + c];
    }
  };
  accumulate(sharp, 0);
  for (std::size_t li = 1; li < levels.size(); ++li) {
    cur = prev;
    const double step = std::sqrt(double(levels[li]) * levels[li] - double(levels[li - 1]) * levels[li - 1]);
    gaussian_blur(cur, step, pool);
    accumulate(cur, li);
    prev = std::move(cur);
  }
  img.data.swap(out);
}

}  // namespace dcshape
