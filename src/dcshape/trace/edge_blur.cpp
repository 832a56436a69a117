#include "dcshape/trace/edge_blur.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dcshape {

namespace {

// What the profile's variance is for a sharp edge, pixels²: the renderer's anti-aliased ramp,
// the bilinear reading between pixel centres and the central difference over one pixel
// (0.572, the median over a rendered sharp circle: tests/trace/edge_blur_test.cpp).
constexpr double kSharpVariance = 0.57;
// The lobe is cut where the derivative falls under 5 % of its peak, ±2.45σ of a Gaussian,
// which holds this share of its variance.
constexpr double kLobeShare = 0.90;

std::array<double, 3> sample(const Image& img, Vec2 p) {
  const double fx = std::clamp(p.x - 0.5, 0.0, double(img.width - 1));
  const double fy = std::clamp(p.y - 0.5, 0.0, double(img.height - 1));
  const int x0 = std::min(int(fx), img.width - 1), y0 = std::min(int(fy), img.height - 1);
  const int x1 = std::min(x0 + 1, img.width - 1), y1 = std::min(y0 + 1, img.height - 1);
  const double tx = fx - x0, ty = fy - y0;
  std::array<double, 3> v{};
  for (int c = 0; c < 3; ++c) {
    const double a = img.pixel(x0, y0)[c], b = img.pixel(x1, y0)[c];
    const double d = img.pixel(x0, y1)[c], e = img.pixel(x1, y1)[c];
    v[std::size_t(c)] = (a + tx * (b - a)) * (1 - ty) + (d + tx * (e - d)) * ty;
  }
  return v;
}

}  // namespace

EdgeProfile edge_profile_at(const Image& picture, Vec2 at, Vec2 normal, double reach, const EdgeBlurOptions& o) {
  EdgeProfile out;
  const double step = 0.5;
  const int n = int(std::lround(2.0 * reach / step)) + 1;
  std::vector<std::array<double, 3>> s(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) s[std::size_t(k)] = sample(picture, at + normal * (-reach + k * step));
  // The colour difference between the sides (the three outermost samples of each).
  std::array<double, 3> e{};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) e[std::size_t(c)] += (s[std::size_t(n - 1 - k)][std::size_t(c)] - s[std::size_t(k)][std::size_t(c)]) / 3.0;
  const double contrast = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  out.contrast = contrast;
  if (!(contrast >= o.min_contrast)) return out;
  std::vector<double> f(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    f[std::size_t(k)] = (s[std::size_t(k)][0] * e[0] + s[std::size_t(k)][1] * e[1] + s[std::size_t(k)][2] * e[2]) / contrast;
  // The derivative (central differences over one pixel) and its central lobe.
  std::vector<double> g(std::size_t(n), 0.0);
  for (int k = 2; k + 2 < n; ++k) g[std::size_t(k)] = (f[std::size_t(k + 2)] - f[std::size_t(k - 2)]) / (4.0 * step);
  const int centre = n / 2;
  int peak = centre;
  for (int k = std::max(2, centre - 4); k <= std::min(n - 3, centre + 4); ++k)
    if (g[std::size_t(k)] > g[std::size_t(peak)]) peak = k;
  const double top = g[std::size_t(peak)];
  if (!(top > 0.0)) return out;
  int a = peak, b = peak;
  while (a > 2 && g[std::size_t(a - 1)] > 0.05 * top && g[std::size_t(a - 1)] <= g[std::size_t(a)] * 1.05) --a;
  while (b + 3 < n && g[std::size_t(b + 1)] > 0.05 * top && g[std::size_t(b + 1)] <= g[std::size_t(b)] * 1.05) ++b;
  if (a <= 2 || b + 3 >= n) return out;  // the lobe runs off the samples: not an isolated edge
  double w = 0, m1 = 0, m2 = 0;
  for (int k = a; k <= b; ++k) {
    const double t = -reach + k * step, v = g[std::size_t(k)];
    w += v, m1 += v * t, m2 += v * t * t;
  }
  const double mean = m1 / w;
  const double var = m2 / w - mean * mean;
  out.sigma = std::min(o.max_sigma, std::sqrt(std::max(0.0, (var - kSharpVariance) / kLobeShare)));
  return out;
}

EdgeProfile chain_profile(const Image& picture, const std::vector<Vec2>& chain, const EdgeBlurOptions& o) {
  std::vector<double> sigmas, contrasts;
  const int n = int(chain.size());
  for (int i = 0; i < n; i += std::max(1, o.stride)) {
    const Vec2 a = chain[std::size_t(std::max(0, i - 2))], b = chain[std::size_t(std::min(n - 1, i + 2))];
    const Vec2 t = b - a;
    const double l = norm(t);
    if (l == 0.0) continue;
    const Vec2 normal{t.y / l, -t.x / l};
    // A wide edge runs off a short reach: measured again with a longer one (the result is
    // kept when its lobe, about ±2.5σ, lies well inside the reach).
    double contrast = -1.0;
    for (double reach : {6.0, 14.0, 3.5 * o.max_sigma}) {
      const EdgeProfile p = edge_profile_at(picture, chain[std::size_t(i)], normal, reach, o);
      if (contrast < 0.0) contrast = p.contrast;  // across the edge, not the region beyond
      if (p.sigma >= 0.0 && (p.sigma <= reach / 3.0 || reach >= 3.5 * o.max_sigma)) {
        sigmas.push_back(p.sigma);
        contrast = p.contrast;
        break;
      }
      if (p.sigma < 0.0 && p.contrast < o.min_contrast) break;
    }
    contrasts.push_back(contrast);
  }
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  EdgeProfile out;
  if (!sigmas.empty()) out.sigma = median(sigmas);
  if (!contrasts.empty()) out.contrast = median(contrasts);
  return out;
}

double chain_blur(const Image& picture, const std::vector<Vec2>& chain, const EdgeBlurOptions& o) {
  return chain_profile(picture, chain, o).sigma;
}

}  // namespace dcshape
