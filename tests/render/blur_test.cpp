#include "dcshape/render/blur.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

namespace dcshape {
namespace {

TEST(Blur, GaussianOfAnImpulseIsTheSampledGaussian) {
  Image img(61, 61, 3);
  img.pixel(30, 30)[1] = 1.0f;
  const double sigma = 3.0;
  gaussian_blur(img, sigma);
  double total = 0.0;
  for (int y = 0; y < 61; ++y)
    for (int x = 0; x < 61; ++x) total += img.pixel(x, y)[1];
  EXPECT_NEAR(total, 1.0, 1e-4);
  // Against the continuous Gaussian (normalized discrete kernel ≈ it for σ = 3).
  for (int d : {0, 2, 5}) {
    const double expect = std::exp(-0.5 * d * d / (sigma * sigma)) / (2 * std::numbers::pi * sigma * sigma);
    EXPECT_NEAR(img.pixel(30 + d, 30)[1], expect, 2e-4) << d;
  }
  EXPECT_EQ(img.pixel(30, 30)[0], 0.0f);
}

// The separable blur streams each thread's chunk of rows through a ring of horizontally blurred
// rows, with halos of the neighbouring chunks' rows: against a direct 2D convolution with the
// same (normalized, clamped-edge) kernel, on 1 to 3 threads, with kernels wider than a chunk.
TEST(Blur, StreamedGaussianEqualsTheDirectConvolution) {
  for (double sigma : {0.8, 2.5, 12.0}) {
    const int W = 37, H = 70, C = 3;
    Image img(W, H, C);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        for (int c = 0; c < C; ++c) img.pixel(x, y)[c] = float(((x * 7 + y * 3 + c * 5) % 11) / 10.0);
    const int r = std::max(1, int(std::ceil(3.0 * sigma)));
    std::vector<double> k(std::size_t(2 * r + 1));
    double sum = 0.0;
    for (int i = -r; i <= r; ++i) sum += k[std::size_t(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& v : k) v /= sum;
    Image expect(W, H, C);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        for (int c = 0; c < C; ++c) {
          double v = 0.0;
          for (int j = -r; j <= r; ++j)
            for (int i = -r; i <= r; ++i)
              v += k[std::size_t(i + r)] * k[std::size_t(j + r)] *
                   img.pixel(std::clamp(x + i, 0, W - 1), std::clamp(y + j, 0, H - 1))[c];
          expect.pixel(x, y)[c] = float(v);
        }
    for (int threads : {1, 2, 3}) {
      ThreadPool pool(threads);
      Image got = img;
      gaussian_blur(got, sigma, &pool);
      double worst = 0.0;
      for (std::size_t i = 0; i < got.data.size(); ++i)
        worst = std::max(worst, double(std::fabs(got.data[i] - expect.data[i])));
      EXPECT_LT(worst, 1e-5) << "σ " << sigma << ", threads " << threads;
    }
  }
}

TEST(Blur, VariableBlurWithConstantSigmaAtALevelEqualsTheGaussian) {
  Image a(50, 40, 3);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 50; ++x) a.pixel(x, y)[0] = ((x / 7 + y / 5) % 2) ? 1.0f : 0.0f;
  Image b = a;
  variable_blur(a, std::vector<float>(50 * 40, 2.0f));
  gaussian_blur(b, 2.0);
  // Away from the clamped edges, where cascaded and single blurs pad differently.
  for (int y = 8; y < 32; ++y)
    for (int x = 8; x < 42; ++x) EXPECT_NEAR(a.pixel(x, y)[0], b.pixel(x, y)[0], 3e-3) << x << "," << y;
}

TEST(Blur, ZeroSigmaLeavesTheImage) {
  Image a(20, 20, 3);
  a.pixel(3, 4)[2] = 0.7f;
  Image b = a;
  variable_blur(a, std::vector<float>(400, 0.0f));
  EXPECT_EQ(a.data, b.data);
}

TEST(Blur, SigmaBetweenLevelsIsBetweenTheirResults) {
  Image a(41, 41, 3);
  a.pixel(20, 20)[0] = 1.0f;
  Image lo = a, hi = a;
  variable_blur(a, std::vector<float>(41 * 41, 3.0f));
  gaussian_blur(lo, 2.0);
  gaussian_blur(hi, 4.0);
  const float v = a.pixel(20, 20)[0];
  EXPECT_LT(v, lo.pixel(20, 20)[0]);
  EXPECT_GT(v, hi.pixel(20, 20)[0]);
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Levels from σ = 4 on are computed at reduced resolution: they must still match the exact
// Gaussian closely away from the edges.
TEST(Blur, ReducedResolutionLevelsMatchTheExactGaussian) {
  for (float sigma : {4.0f, 8.0f, 16.0f}) {  // the levels themselves
    Image a(160, 120, 3);
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) a.pixel(x, y)[1] = ((x / 9 + y / 13) % 2) ? 1.0f : 0.0f;
    Image b = a;
    variable_blur(a, std::vector<float>(160 * 120, sigma));
    gaussian_blur(b, sigma);
    double worst = 0.0;
    const int m = int(3 * sigma);
    for (int y = m; y < 120 - m; ++y)
      for (int x = m; x < 160 - m; ++x) worst = std::max(worst, double(std::fabs(a.pixel(x, y)[1] - b.pixel(x, y)[1])));
    EXPECT_LT(worst, 0.02) << "sigma " << sigma;
  }
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// The blur stack as first written (and as the paper describes it): every level stored side by
// side, each pixel interpolating between the two that bracket its σ. The production blur adds
// the levels into the result as they are made; it must give the same image.
Image reference_variable_blur(const Image& img, const std::vector<float>& sigma) {
  const int W = img.width, H = img.height, C = img.channels;
  float smax = 0.0f;
  for (float v : sigma) smax = std::max(smax, v);
  if (smax < 0.05f) return img;
  std::vector<float> s{0.0f, 0.5f};
  while (s.back() < smax) s.push_back(s.back() * 2.0f);
  std::vector<int> f(s.size(), 1);
  for (std::size_t k = 1; k < s.size(); ++k) f[k] = s[k] >= 4.0f ? f[k - 1] * 2 : 1;
  std::vector<Image> level(s.size());
  level[0] = img;
  double variance = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Image& prev = level[k - 1];
    Image& L = level[k];
    if (f[k] == f[k - 1]) {
      L = prev;
    } else {  // 2 × 2 averages, the last row / column repeated
      L = Image((prev.width + 1) / 2, (prev.height + 1) / 2, C);
      for (int y = 0; y < L.height; ++y)
        for (int x = 0; x < L.width; ++x)
          for (int c = 0; c < C; ++c) {
            const int x1 = std::min(2 * x + 1, prev.width - 1),
                      y1 = std::min(2 * y + 1, prev.height - 1);
            L.pixel(x, y)[c] = 0.25f * (prev.pixel(2 * x, 2 * y)[c] + prev.pixel(x1, 2 * y)[c] +
                                        prev.pixel(2 * x, y1)[c] + prev.pixel(x1, y1)[c]);
          }
      variance += 0.25 * double(f[k - 1]) * f[k - 1];
    }
    const double step = double(s[k]) * s[k] - variance;
    if (step > 0.0) gaussian_blur(L, std::sqrt(step) / f[k]);
    variance = double(s[k]) * s[k];
  }
  auto sample = [&](std::size_t k, int x, int y, int c) {
    const Image& L = level[k];
    if (f[k] == 1) return L.pixel(x, y)[c];
    const float fx = (x + 0.5f) / f[k] - 0.5f, fy = (y + 0.5f) / f[k] - 0.5f;
    const int x0 = std::clamp(int(std::floor(fx)), 0, L.width - 1),
              y0 = std::clamp(int(std::floor(fy)), 0, L.height - 1);
    const int x1 = std::min(x0 + 1, L.width - 1), y1 = std::min(y0 + 1, L.height - 1);
    const float tx = std::clamp(fx - x0, 0.0f, 1.0f), ty = std::clamp(fy - y0, 0.0f, 1.0f);
    const float top = L.pixel(x0, y0)[c] + tx * (L.pixel(x1, y0)[c] - L.pixel(x0, y0)[c]);
    const float bottom = L.pixel(x0, y1)[c] + tx * (L.pixel(x1, y1)[c] - L.pixel(x0, y1)[c]);
    return top + ty * (bottom - top);
  };
  Image out(W, H, C);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float sp = std::clamp(sigma[std::size_t(y) * W + x], 0.0f, s.back());
      std::size_t k = 0;
      while (k + 1 < s.size() && s[k + 1] <= sp) ++k;
      for (int c = 0; c < C; ++c) {
        if (k + 1 == s.size()) {
          out.pixel(x, y)[c] = sample(k, x, y, c);
        } else {
          const float t = (sp - s[k]) / (s[k + 1] - s[k]), a = sample(k, x, y, c),
                      b = sample(k + 1, x, y, c);
          out.pixel(x, y)[c] = a + t * (b - a);
        }
      }
    }
  return out;
}

// σ varying smoothly over 0 … 11 px (every level, full and reduced resolution, and values
// exactly on levels), on odd sizes, one thread and two.
TEST(Blur, VariableBlurMatchesThePlainBlurStack) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (auto [w, h] : {std::pair{97, 75}, std::pair{130, 66}}) {
      Image img(w, h, 3);
      std::vector<float> sigma(std::size_t(w) * h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          for (int c = 0; c < 3; ++c)
            img.pixel(x, y)[c] = float(((x / (5 + c) + y / 7) % 2) ? 1.0 : 0.1 * c);
          float v = 11.0f * float(x) / float(w - 1) * (0.5f + 0.5f * std::sin(0.1f * y));
          if (x % 17 == 0) v = float(1 << (y % 4));  // exactly on a level (1, 2, 4, 8)
          if (x % 23 == 0) v = -1.0f;                // negative: no blur
          sigma[std::size_t(y) * w + x] = v;
        }
      const Image expect = reference_variable_blur(img, sigma);
      VariableBlur blur;
      Image got = img;
      blur.apply(got, sigma, &pool);
      blur.apply(img, sigma, &pool);  // again with the scratch of the first call
      double worst = 0.0;
      for (std::size_t i = 0; i < got.data.size(); ++i) {
        worst = std::max(worst, double(std::fabs(got.data[i] - expect.data[i])));
        ASSERT_EQ(got.data[i], img.data[i]);
      }
      EXPECT_LT(worst, 1e-5) << w << "×" << h << ", threads " << threads;
    }
  }
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Shared coarse levels (a poster's tiles): windows of an image, each with a margin that holds the
// finer levels' reach (σ ≤ 16: blur_reach(16) = 66 px; here 80), blurred in two passes with the
// levels from σ = 32 on shared, equal the whole image's blur. The image: smooth colour plus sharp
// steps; σ rising across it from 0 to 90 px, so that every level, local and shared, is used.
TEST(Blur, WindowsWithSharedCoarseLevelsEqualTheWholeBlur) {
  const int W = 600, H = 520, tile = 192, margin = 80;
  Image img(W, H, 3);
  std::vector<float> sigma(std::size_t(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      float* p = img.pixel(x, y);
      p[0] = float(0.5 + 0.5 * std::sin(x * 0.05) * std::cos(y * 0.03));
      p[1] = ((x / 37 + y / 23) % 2) ? 0.9f : 0.1f;
      p[2] = float(x + y) / float(W + H);
      sigma[std::size_t(y) * W + x] = 90.0f * float(x) / W * float(y + H / 4) / float(H + H / 4);
    }
  Image whole = img;
  VariableBlur().apply(whole, sigma);
  auto window_of = [&](PixelRect r, Image& part, std::vector<float>& sg) {
    part = Image(r.width, r.height, 3);
    sg.assign(std::size_t(r.width) * r.height, 0.0f);
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) {
        for (int c = 0; c < 3; ++c) part.pixel(x, y)[c] = img.pixel(r.x + x, r.y + y)[c];
        sg[std::size_t(y) * r.width + x] = sigma[std::size_t(r.y + y) * W + r.x + x];
      }
  };
  SharedBlurLevels shared;
  shared.start(W, H);
  const int align = blur_level_factor(shared.first);
  auto grown = [&](PixelRect t) {
    const int x0 = std::max(0, (t.x - margin) / align * align), y0 = std::max(0, (t.y - margin) / align * align);
    const int x1 = std::min(W, t.x + t.width + margin), y1 = std::min(H, t.y + t.height + margin);
    return PixelRect{x0, y0, x1 - x0, y1 - y0};
  };
  VariableBlur blur;
  Image part;
  std::vector<float> sg;
  for (int pass = 1; pass <= 2; ++pass) {
    double worst = 0.0;
    for (int ty = 0; ty < H; ty += tile)
      for (int tx = 0; tx < W; tx += tile) {
        const PixelRect t{tx, ty, std::min(tile, W - tx), std::min(tile, H - ty)};
        const PixelRect g = grown(t);
        window_of(g, part, sg);
        BlurWindow bw{g.x, g.y, pass == 1 ? &shared : nullptr, t, pass == 2 ? &shared : nullptr};
        blur.apply(part, sg, nullptr, bw);
        if (pass == 1) continue;
        for (int y = 0; y < t.height; ++y)
          for (int x = 0; x < t.width; ++x)
            for (int c = 0; c < 3; ++c)
              worst = std::max(worst, double(std::fabs(part.pixel(t.x - g.x + x, t.y - g.y + y)[c] -
                                                       whole.pixel(t.x + x, t.y + y)[c])));
      }
    if (pass == 1) {
      EXPECT_NEAR(shared.max_sigma, 90.0f * float(W - 1) / W, 1.0f);
      shared.finish();
      ASSERT_GE(shared.levels.size(), 3u);  // σ = 32, 64, 128
    } else {
      std::printf("windows with shared levels: largest difference %.4f/255\n", worst * 255);
      EXPECT_LE(worst, 0.25 / 255);
    }
  }
}

// ⟨B x, y⟩ = ⟨x, Bᵀ y⟩ for random images and a σ field that spans every kind of level (0, the
// full-resolution ones, several reduced ones), on odd sizes (the clamped taps, the rounded-up
// halvings), with one thread and with two.
TEST(Blur, TransposeSatisfiesTheDotProductTest) {
  const int W = 97, H = 61;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  auto random_image = [&] {
    Image img(W, H, 3);
    for (float& v : img.data) v = unit(rng);
    return img;
  };
  std::vector<float> sigma(std::size_t(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      sigma[std::size_t(y) * W + x] = x < 10 ? 0.0f : 20.0f * float(x) / W * (0.5f + 0.5f * std::sin(0.2f * y));
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    for (int trial = 0; trial < 3; ++trial) {
      const Image x = random_image(), y = random_image();
      Image bx = x, bty = y;
      VariableBlur blur;
      blur.apply(bx, sigma, &pool);
      blur.apply_transpose(bty, sigma, &pool);
      double lhs = 0, rhs = 0, scale = 0;
      for (std::size_t i = 0; i < x.data.size(); ++i) {
        lhs += double(bx.data[i]) * y.data[i];
        rhs += double(x.data[i]) * bty.data[i];
        scale += std::fabs(double(bx.data[i]) * y.data[i]);
      }
      EXPECT_NEAR(lhs, rhs, 1e-5 * scale) << "threads " << threads << ", trial " << trial;
    }
  }
}

// Below the blur's threshold (σ < 0.05 everywhere) the transpose, like the blur, is the identity.
TEST(Blur, TransposeOfNoBlurIsTheIdentity) {
  Image img(9, 7, 3);
  for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = float(i % 13) / 13.0f;
  const Image before = img;
  VariableBlur().apply_transpose(img, std::vector<float>(63, 0.01f));
  EXPECT_EQ(img.data, before.data);
}

}  // namespace
}  // namespace dcshape
