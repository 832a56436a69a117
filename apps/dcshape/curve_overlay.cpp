#include "curve_overlay.h"

#include <algorithm>
#include <cmath>

namespace dcshape::cli {

namespace {

// Coverage splatted bilinearly: each sample of a stroke adds `weight` shared among the four
// pixels around it.
void splat(std::vector<float>& ink, int W, int H, Vec2 p, float weight) {
  const double fx = p.x - 0.5, fy = p.y - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const float tx = float(fx - x0), ty = float(fy - y0);
  const float w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
  const int xs[4] = {x0, x0 + 1, x0, x0 + 1}, ys[4] = {y0, y0, y0 + 1, y0 + 1};
  for (int k = 0; k < 4; ++k)
    if (xs[k] >= 0 && ys[k] >= 0 && xs[k] < W && ys[k] < H) ink[std::size_t(ys[k]) * W + xs[k]] += weight * w[k];
}

}  // namespace

Image8 curve_overlay(const Image& picture, const Document& doc) {
  const int W = picture.width, H = picture.height;
  std::vector<float> ink(std::size_t(W) * H, 0.0f), dots(std::size_t(W) * H, 0.0f);
  for (const Path& path : doc.paths)
    for (int s = 0; s < path.segment_count(); ++s) {
      const Cubic c = path.segment(s);
      const double length = c.arc_length(1e-3);
      const int n = std::max(2, int(std::ceil(length * 4)));  // a sample every quarter pixel
      for (int i = 0; i <= n; ++i) splat(ink, W, H, c.eval(double(i) / n), 0.25f);
      for (Vec2 end : {c.p[0], c.p[3]})
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) splat(dots, W, H, end + Vec2{0.6 * dx, 0.6 * dy}, 0.25f);
    }
  Image8 out{W, H, 3, std::vector<std::uint8_t>(std::size_t(W) * H * 3)};
  const float stroke[3] = {0.05f, 0.15f, 0.55f}, node[3] = {0.85f, 0.2f, 0.1f};
  for (std::size_t i = 0; i < std::size_t(W) * H; ++i) {
    const float a = std::min(1.0f, ink[i]), b = std::min(1.0f, dots[i]);
    for (int ch = 0; ch < 3; ++ch) {
      float v = 0.5f + 0.5f * std::clamp(picture.data[i * 3 + std::size_t(ch)], 0.0f, 1.0f);
      v += a * (stroke[ch] - v);
      v += b * (node[ch] - v);
      out.data[i * 3 + std::size_t(ch)] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    }
  }
  return out;
}

}  // namespace dcshape::cli
