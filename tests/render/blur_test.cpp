#include "dcshape/render/blur.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
