// Index: one scale's colour gradient (smoothing, Sobel, structure tensor) · non-maximum
// suppression · hysteresis · lifetime over the scales · blur from two scales.
#include "dcshape/trace/edges.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace dcshape {

namespace {

// The colour gradient of the picture smoothed at σ: magnitude √λ₁ of the structure tensor and
// its unit direction, per pixel.
struct Gradient {
  cv::Mat magnitude;  // CV_32F
  cv::Mat nx, ny;     // CV_32F
};

Gradient colour_gradient(const cv::Mat& picture, double sigma) {
  cv::Mat smooth;
  cv::GaussianBlur(picture, smooth, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  cv::Mat gx, gy;
  // Sobel's 3 × 3 kernels sum to 8 times a unit central difference.
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  Gradient g;
  g.magnitude.create(picture.rows, picture.cols, CV_32F);
  g.nx.create(picture.rows, picture.cols, CV_32F);
  g.ny.create(picture.rows, picture.cols, CV_32F);
  for (int y = 0; y < picture.rows; ++y) {
    const float* ax = gx.ptr<float>(y);
    const float* ay = gy.ptr<float>(y);
    float* m = g.magnitude.ptr<float>(y);
    float* ux = g.nx.ptr<float>(y);
    float* uy = g.ny.ptr<float>(y);
    for (int x = 0; x < picture.cols; ++x) {
      double a = 0, b = 0, d = 0;
      for (int c = 0; c < 3; ++c) {
        const double u = ax[3 * x + c], v = ay[3 * x + c];
        a += u * u;
        b += u * v;
        d += v * v;
      }
      const double half = 0.5 * (a - d);
      const double root = std::sqrt(half * half + b * b);
      const double l1 = 0.5 * (a + d) + root;
      m[x] = float(std::sqrt(std::max(0.0, l1)));
      // The eigenvector of λ₁: angle ½·atan2(2b, a − d).
      const double angle = 0.5 * std::atan2(2.0 * b, a - d);
      ux[x] = float(std::cos(angle));
      uy[x] = float(std::sin(angle));
    }
  }
  return g;
}

float bilinear(const cv::Mat& m, float x, float y) {
  x = std::clamp(x, 0.0f, float(m.cols - 1));
  y = std::clamp(y, 0.0f, float(m.rows - 1));
  const int x0 = std::min(int(x), m.cols - 1), y0 = std::min(int(y), m.rows - 1);
  const int x1 = std::min(x0 + 1, m.cols - 1), y1 = std::min(y0 + 1, m.rows - 1);
  const float tx = x - float(x0), ty = y - float(y0);
  const float a = m.at<float>(y0, x0), b = m.at<float>(y0, x1);
  const float c = m.at<float>(y1, x0), d = m.at<float>(y1, x1);
  return (a + tx * (b - a)) + ty * ((c + tx * (d - c)) - (a + tx * (b - a)));
}

// Pixels that are a maximum of the magnitude across the edge (strictly above the sample ahead,
// at least the one behind: a plateau keeps one side) and above `low`. The parabola through the
// three samples places the edge: offset ∈ [−½, ½] along the direction.
void suppress(const Gradient& g, double low, cv::Mat& keep, cv::Mat* offset) {
  keep = cv::Mat::zeros(g.magnitude.rows, g.magnitude.cols, CV_8U);
  if (offset != nullptr) *offset = cv::Mat::zeros(g.magnitude.rows, g.magnitude.cols, CV_32F);
  for (int y = 0; y < g.magnitude.rows; ++y)
    for (int x = 0; x < g.magnitude.cols; ++x) {
      const float m0 = g.magnitude.at<float>(y, x);
      if (m0 <= low) continue;
      const float ux = g.nx.at<float>(y, x), uy = g.ny.at<float>(y, x);
      const float ahead = bilinear(g.magnitude, float(x) + ux, float(y) + uy);
      const float behind = bilinear(g.magnitude, float(x) - ux, float(y) - uy);
      if (!(m0 > ahead && m0 >= behind)) continue;
      keep.at<std::uint8_t>(y, x) = 1;
      if (offset != nullptr) {
        const float curvature = behind - 2.0f * m0 + ahead;
        const float t = curvature < 0.0f ? 0.5f * (behind - ahead) / curvature : 0.0f;
        offset->at<float>(y, x) = std::clamp(t, -0.5f, 0.5f);
      }
    }
}

}  // namespace

EdgeMap detect_edges(const Image& picture, const EdgeOptions& options) {
  assert(picture.channels == 3 && !options.scales.empty());
  const int W = picture.width, H = picture.height;
  EdgeMap out;
  out.width = W;
  out.height = H;
  const std::size_t n = std::size_t(W) * H;
  out.edge.assign(n, 0);
  out.strength.assign(n, 0.0f);
  out.nx.assign(n, 0.0f);
  out.ny.assign(n, 0.0f);
  out.px.assign(n, 0.0f);
  out.py.assign(n, 0.0f);
  out.lifetime.assign(n, 0);
  out.blur.assign(n, 0.0f);
  if (W == 0 || H == 0) return out;
  const cv::Mat pic(H, W, CV_32FC3, const_cast<float*>(picture.data.data()));

  const double s0 = options.scales[0];
  const Gradient fine = colour_gradient(pic, s0);
  cv::Mat candidate, offset;
  suppress(fine, options.low, candidate, &offset);

  // Hysteresis: from every candidate above `high`, through 8-connected candidates.
  std::vector<std::size_t> stack;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (candidate.at<std::uint8_t>(y, x) && fine.magnitude.at<float>(y, x) > options.high &&
          !out.edge[out.index(x, y)]) {
        out.edge[out.index(x, y)] = 1;
        stack.push_back(out.index(x, y));
        while (!stack.empty()) {
          const std::size_t p = stack.back();
          stack.pop_back();
          const int px = int(p % std::size_t(W)), py = int(p / std::size_t(W));
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int qx = px + dx, qy = py + dy;
              if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
              const std::size_t q = out.index(qx, qy);
              if (out.edge[q] || !candidate.at<std::uint8_t>(qy, qx)) continue;
              out.edge[q] = 1;
              stack.push_back(q);
            }
        }
      }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t p = out.index(x, y);
      out.strength[p] = fine.magnitude.at<float>(y, x);
      out.nx[p] = fine.nx.at<float>(y, x);
      out.ny[p] = fine.ny.at<float>(y, x);
      const float t = offset.at<float>(y, x);
      out.px[p] = float(x) + 0.5f + t * out.nx[p];
      out.py[p] = float(y) + 0.5f + t * out.ny[p];
      out.lifetime[p] = out.edge[p];
    }

  // Lifetime: the coarser scales in turn, each an edge within its σ of the pixel. Their
  // thresholds fall as a sharp step's strength does (∝ 1/σ).
  bool alive_any = true;
  cv::Mat coarse_magnitude;  // the second scale's, for the blur
  for (std::size_t k = 1; k < options.scales.size() && alive_any; ++k) {
    const double sk = options.scales[k];
    const Gradient g = colour_gradient(pic, sk);
    if (k == 1) coarse_magnitude = g.magnitude;
    cv::Mat keep;
    suppress(g, options.low * s0 / sk, keep, nullptr);
    cv::Mat background = keep == 0;  // 255 where no edge: the distance transform's input
    cv::Mat distance;
    cv::distanceTransform(background, distance, cv::DIST_L2, 3);
    const float reach = float(std::ceil(sk));
    alive_any = false;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t p = out.index(x, y);
        if (!out.edge[p] || out.lifetime[p] != k) continue;
        if (distance.at<float>(y, x) <= reach) {
          out.lifetime[p] = std::uint8_t(k + 1);
          alive_any = true;
        }
      }
  }

  // Blur: strength ratio R = m(σ₀) / m(σ₁) of a step blurred by s is √((s² + σ₁²)/(s² + σ₀²)),
  // so s² = (σ₁² − R²σ₀²)/(R² − 1). m(σ₁) is the largest within a pixel (the edge moves a little
  // between scales).
  if (options.scales.size() >= 2 && !coarse_magnitude.empty()) {
    const double s1 = options.scales[1];
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t p = out.index(x, y);
        if (!out.edge[p]) continue;
        float m1 = 0.0f;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int qx = std::clamp(x + dx, 0, W - 1), qy = std::clamp(y + dy, 0, H - 1);
            m1 = std::max(m1, coarse_magnitude.at<float>(qy, qx));
          }
        const double R = m1 > 0.0f ? out.strength[p] / m1 : 1.0;
        const double R2 = R * R;
        double s2 = R2 > 1.0 + 1e-6 ? (s1 * s1 - R2 * s0 * s0) / (R2 - 1.0) : 256.0;
        out.blur[p] = float(std::sqrt(std::clamp(s2, 0.0, 256.0)));
      }
  }
  return out;
}

}  // namespace dcshape
