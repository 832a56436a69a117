#include "dcshape/render/image_metrics.h"

#include <gtest/gtest.h>

#include <string>

namespace dcshape {
namespace {

Image8 example(const char* name) {
  Result<Image8> r = read_png(std::string(DCSHAPE_DATA_DIR) + "/examples/" + name);
  EXPECT_TRUE(r.ok());
  return r.ok() ? *r : Image8{};
}

Image8 crop(const Image8& a, int x0, int y0, int w, int h, bool flip) {
  Image8 out{w, h, 3, std::vector<std::uint8_t>(std::size_t(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        out.data[(std::size_t(y) * w + x) * 3 + c] =
            a.data[(std::size_t(y0 + (flip ? h - 1 - y : y)) * a.width + x0 + x) * a.channels + c];
  return out;
}

// The oracle: scikit-image 0.19.3's structural_similarity(a, b, channel_axis=2,
// gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=255) on the same
// committed pictures, printed to six places (docs/tracing.md gives the command).
TEST(ImageMetrics, SsimIsScikitImages) {
  const Image8 poivron = example("poivron.png"), lady_bug = example("lady_bug.png"), flower = example("flower.png");
  EXPECT_NEAR(ssim_rgb(poivron, lady_bug), 0.663387, 2e-6);
  EXPECT_NEAR(ssim_rgb(lady_bug, flower), 0.208119, 2e-6);
  const Image8 a = crop(lady_bug, 200, 100, 31, 40, false), b = crop(lady_bug, 200, 100, 31, 40, true);
  EXPECT_NEAR(ssim_rgb(a, b), 0.526302, 2e-6);
}

TEST(ImageMetrics, SsimOfAPictureWithItselfIsOne) {
  const Image8 poivron = example("poivron.png");
  EXPECT_DOUBLE_EQ(ssim_rgb(poivron, poivron), 1.0);
  const Image8 tiny = crop(poivron, 0, 0, 5, 4, false);
  EXPECT_DOUBLE_EQ(ssim_rgb(tiny, tiny), 1.0);
}

}  // namespace
}  // namespace dcshape
