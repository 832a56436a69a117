// VideoWriter: H.264 in MP4 and VP9 in WebM decode (libavformat, in the test) to the frames
// given — as many, of the size given rounded up to even, within codec error (PSNR ≥ 35 dB) —
// and a video not finished leaves no file.
#include "dcshape/render/video_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/video_read.h"

namespace dcshape {
namespace {

// A smooth moving picture, as diffusion curves give (odd sides, to test the padding).
Image8 smooth_frame(int w, int h, int t) {
  Image8 im;
  im.width = w;
  im.height = h;
  im.channels = 3;
  im.data.resize(std::size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = double(x) / w, v = double(y) / h;
      const double r = 0.5 + 0.4 * std::sin(6.0 * u + 0.2 * t), g = 0.5 + 0.4 * std::cos(5.0 * v - 0.1 * t),
                   b = 0.5 + 0.3 * std::sin(4.0 * (u + v));
      std::uint8_t* p = &im.data[(std::size_t(y) * w + x) * 3];
      p[0] = std::uint8_t(std::lround(255 * r));
      p[1] = std::uint8_t(std::lround(255 * g));
      p[2] = std::uint8_t(std::lround(255 * b));
    }
  return im;
}

void expect_video_round_trip(const std::string& ext) {
  const std::string path = ::testing::TempDir() + "/video_test" + ext;
  std::filesystem::remove(path);
  const int w = 97, h = 61, n = 10;
  Result<std::unique_ptr<VideoWriter>> v = VideoWriter::open(path, w, h, 24.0);
  ASSERT_TRUE(v.ok()) << v.error().message;
  EXPECT_EQ((*v)->coded_width(), 98);
  EXPECT_EQ((*v)->coded_height(), 62);
  std::vector<Image8> in;
  for (int t = 0; t < n; ++t) {
    in.push_back(smooth_frame(w, h, t));
    ASSERT_TRUE((*v)->add_frame(in.back()).ok());
  }
  ASSERT_TRUE((*v)->finish().ok());
  const testing::DecodedVideo d = testing::decode_video(path);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.width, 98);
  EXPECT_EQ(d.height, 62);
  EXPECT_NEAR(d.fps, 24.0, 1e-6);
  ASSERT_EQ(d.frames.size(), std::size_t(n));
  double worst = 99;
  for (int t = 0; t < n; ++t)
    worst = std::min(worst, testing::psnr_rgb(d.frames[std::size_t(t)].data(), d.width, in[std::size_t(t)].data.data(), w, w, h));
  std::printf("%s: %d frames of %d × %d, lowest PSNR %.1f dB\n", ext.c_str(), n, w, h, worst);
  EXPECT_GE(worst, 35.0);
}

TEST(VideoWriter, Mp4DecodesToTheFrames) { expect_video_round_trip(".mp4"); }
TEST(VideoWriter, WebmDecodesToTheFrames) { expect_video_round_trip(".webm"); }

TEST(VideoWriter, UnfinishedOrWrongVideosWriteNothing) {
  const std::string path = ::testing::TempDir() + "/video_unfinished.mp4";
  std::filesystem::remove(path);
  {
    Result<std::unique_ptr<VideoWriter>> v = VideoWriter::open(path, 16, 16, 24.0);
    ASSERT_TRUE(v.ok());
    ASSERT_TRUE((*v)->add_frame(smooth_frame(16, 16, 0)).ok());
    EXPECT_FALSE((*v)->add_frame(smooth_frame(17, 16, 0)).ok());  // another size
  }  // dropped without finish()
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& e : std::filesystem::directory_iterator(::testing::TempDir()))
    EXPECT_EQ(e.path().filename().string().find(".video_unfinished.mp4.tmp"), std::string::npos) << e.path();
  Result<std::unique_ptr<VideoWriter>> avi = VideoWriter::open(::testing::TempDir() + "/x.avi", 16, 16, 24.0);
  ASSERT_FALSE(avi.ok());
  EXPECT_NE(avi.error().message.find("must end in .mp4 (H.264) or .webm (VP9)"), std::string::npos);
}

}  // namespace
}  // namespace dcshape
