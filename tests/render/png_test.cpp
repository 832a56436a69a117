// The PNG writer (png_encode.cpp) against libpng's reader, and the float → 8-bit rounding.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "dcshape/render/image.h"

namespace dcshape {
namespace {

Image8 random_image(int w, int h, int channels, unsigned seed) {
  std::mt19937 rng(seed);
  Image8 img{w, h, channels, {}};
  img.data.resize(std::size_t(w) * h * channels);
  // Half noise, half smooth ramps: both the literal and the match paths of deflate.
  for (std::size_t i = 0; i < img.data.size(); ++i)
    img.data[i] = (i / 4096) % 2 == 0 ? std::uint8_t(rng()) : std::uint8_t(i / 7);
  return img;
}

// Decodes `bytes` with libpng (through read_png, which takes a file).
Image8 decode(const std::string& bytes) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("dcshape_png_test_" + std::to_string(::getpid()) + ".png");
  std::ofstream(file, std::ios::binary) << bytes;
  Result<Image8> back = read_png(file.string());
  std::filesystem::remove(file);
  EXPECT_TRUE(back) << (back ? "" : back.error().message);
  return back ? *back : Image8{};
}

TEST(Png, DecodesToTheSamePixelsForEveryStripCount) {
  ThreadPool two(2), three(3);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {7, 5}, {300, 257}, {1000, 130}}) {
    const Image8 img = random_image(w, h, 3, unsigned(w * 31 + h));
    for (ThreadPool* pool : {static_cast<ThreadPool*>(nullptr), &two, &three}) {
      Result<std::string> png = encode_png(img, pool);
      ASSERT_TRUE(png);
      ASSERT_EQ(png->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
      const Image8 back = decode(*png);
      EXPECT_EQ(back.width, w);
      EXPECT_EQ(back.height, h);
      EXPECT_EQ(back.data, img.data) << w << "×" << h << " threads " << (pool ? pool->size() : 1);
    }
  }
}

TEST(Png, RgbaKeepsItsColourChannels) {
  ThreadPool two(2);
  const Image8 img = random_image(200, 150, 4, 5);
  Result<std::string> png = encode_png(img, &two);
  ASSERT_TRUE(png);
  const Image8 back = decode(*png);  // read_png drops alpha
  ASSERT_EQ(back.data.size(), std::size_t(200) * 150 * 3);
  for (std::size_t i = 0; i < std::size_t(200) * 150; ++i)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(back.data[i * 3 + c], img.data[i * 4 + c]) << i;
}

TEST(Png, SmoothImagesCompress) {
  Image8 img{512, 512, 3, {}};
  img.data.resize(std::size_t(512) * 512 * 3);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      for (int c = 0; c < 3; ++c) img.data[(std::size_t(y) * 512 + x) * 3 + c] = std::uint8_t((x + y * c) / 4);
  ThreadPool two(2);
  Result<std::string> png = encode_png(img, &two);
  ASSERT_TRUE(png);
  EXPECT_LT(png->size(), img.data.size() / 20);
}

TEST(Png, RefusesEmptyAndInconsistentImages) {
  EXPECT_FALSE(encode_png(Image8{}));
  Image8 bad{10, 10, 3, std::vector<std::uint8_t>(10)};
  Result<std::string> r = encode_png(bad);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("does not match"), std::string::npos);
}

TEST(Png, FloatsRoundToNearestAndClamp) {
  Image img(5, 70, 3);
  const float values[5] = {-0.5f, 0.5f / 255.0f - 1e-4f, 127.5f / 255.0f + 1e-4f, 2.0f,
                           std::numeric_limits<float>::quiet_NaN()};
  const std::uint8_t expect[5] = {0, 0, 128, 255, 0};
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = values[x];
  ThreadPool two(2);
  const Image8 a = to_rgb8(img), b = to_rgb8(img, &two);
  EXPECT_EQ(a.data, b.data);
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(a.data[(std::size_t(y) * 5 + x) * 3 + 1], expect[x]) << x;
}

}  // namespace
}  // namespace dcshape
