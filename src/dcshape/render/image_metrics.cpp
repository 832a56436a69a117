#include "dcshape/render/image_metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace dcshape {

namespace {

// Separable Gaussian (σ = 1.5, radius 5, normalized) of a W × H plane, reflected at the edges
// as scipy.ndimage's mode 'reflect' (d c b a | a b c d).
void gauss(const std::vector<double>& in, std::vector<double>& out, int W, int H) {
  static const std::vector<double> k = [] {
    std::vector<double> w(11);
    double s = 0;
    for (int i = -5; i <= 5; ++i) s += w[std::size_t(i + 5)] = std::exp(-0.5 * i * i / (1.5 * 1.5));
    for (double& v : w) v /= s;
    return w;
  }();
  auto reflect = [](int i, int n) {
    if (n == 1) return 0;
    const int period = 2 * n;
    i %= period;
    if (i < 0) i += period;
    return i < n ? i : period - 1 - i;
  };
  std::vector<double> tmp(in.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double a = 0;
      for (int t = -5; t <= 5; ++t) a += k[std::size_t(t + 5)] * in[std::size_t(y) * W + reflect(x + t, W)];
      tmp[std::size_t(y) * W + x] = a;
    }
  out.resize(in.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double a = 0;
      for (int t = -5; t <= 5; ++t) a += k[std::size_t(t + 5)] * tmp[std::size_t(reflect(y + t, H)) * W + x];
      out[std::size_t(y) * W + x] = a;
    }
}

}  // namespace

double ssim_rgb(const Image8& a, const Image8& b) {
  assert(a.width == b.width && a.height == b.height);
  const int W = a.width, H = a.height;
  if (W <= 0 || H <= 0) return 1.0;
  const std::size_t n = std::size_t(W) * H;
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  const int pad = (W >= 11 && H >= 11) ? 5 : 0;
  double total = 0;
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n), mx, my, sxx, syy, sxy;
  for (int ch = 0; ch < 3; ++ch) {
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = a.data[i * std::size_t(a.channels) + std::size_t(ch)];
      y[i] = b.data[i * std::size_t(b.channels) + std::size_t(ch)];
      xx[i] = x[i] * x[i], yy[i] = y[i] * y[i], xy[i] = x[i] * y[i];
    }
    gauss(x, mx, W, H);
    gauss(y, my, W, H);
    gauss(xx, sxx, W, H);
    gauss(yy, syy, W, H);
    gauss(xy, sxy, W, H);
    double sum = 0;
    for (int py = pad; py < H - pad; ++py)
      for (int px = pad; px < W - pad; ++px) {
        const std::size_t i = std::size_t(py) * W + px;
        const double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i], cov = sxy[i] - mx[i] * my[i];
        sum += ((2 * mx[i] * my[i] + c1) * (2 * cov + c2)) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
      }
    total += sum / double(std::size_t(W - 2 * pad) * std::size_t(H - 2 * pad));
  }
  return total / 3.0;
}

}  // namespace dcshape
