// ApngWriter: an animated PNG whose chunks are in order (acTL before the image, one fcTL per
// frame, sequence numbers 0, 1, 2, … over fcTL and fdAT) and whose frames decode to the images
// given; a file with frames missing is not written.
#include "dcshape/render/apng_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

namespace dcshape {
namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  return std::uint32_t(std::uint8_t(s[at])) << 24 | std::uint32_t(std::uint8_t(s[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(s[at + 2])) << 8 | std::uint32_t(std::uint8_t(s[at + 3]));
}

struct Chunk {
  std::string type, data;
};

std::vector<Chunk> apng_chunks(const std::string& file) {
  std::vector<Chunk> out;
  EXPECT_EQ(file.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const std::uint32_t n = be32(file, at);
    Chunk c{file.substr(at + 4, 4), file.substr(at + 8, n)};
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(file.data() + at + 4), uInt(n + 4));
    EXPECT_EQ(be32(file, at + 8 + n), std::uint32_t(crc)) << c.type;
    out.push_back(std::move(c));
    at += 12 + n;
  }
  return out;
}

// Inflates a zlib stream and undoes the "up" filter (or none) of w × h RGB rows.
std::vector<std::uint8_t> decode_rows(const std::string& zdata, int w, int h) {
  std::vector<std::uint8_t> raw(std::size_t(h) * (std::size_t(w) * 3 + 1));
  uLongf n = uLongf(raw.size());
  EXPECT_EQ(uncompress(raw.data(), &n, reinterpret_cast<const Bytef*>(zdata.data()), uLong(zdata.size())), Z_OK);
  EXPECT_EQ(n, raw.size());
  std::vector<std::uint8_t> px(std::size_t(w) * h * 3);
  const std::size_t rb = std::size_t(w) * 3;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t filter = raw[std::size_t(y) * (rb + 1)];
    EXPECT_TRUE(filter == 0 || filter == 2) << "filter " << int(filter);
    for (std::size_t i = 0; i < rb; ++i) {
      const std::uint8_t up = (filter == 2 && y > 0) ? px[std::size_t(y - 1) * rb + i] : 0;
      px[std::size_t(y) * rb + i] = std::uint8_t(raw[std::size_t(y) * (rb + 1) + 1 + i] + up);
    }
  }
  return px;
}

Image8 gradient(int w, int h, int shift) {
  Image8 im;
  im.width = w;
  im.height = h;
  im.channels = 3;
  im.data.resize(std::size_t(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) im.data[(std::size_t(y) * w + x) * 3 + c] = std::uint8_t((x * 3 + y * 5 + c * 40 + shift) & 255);
  return im;
}

TEST(ApngWriter, FramesDecodeToTheImagesInOrder) {
  const std::string path = ::testing::TempDir() + "/anim_test.png";
  const int w = 37, h = 23, frames = 3;
  Result<std::unique_ptr<ApngWriter>> a = ApngWriter::open(path, w, h, frames, 12.0);
  ASSERT_TRUE(a.ok()) << a.error().message;
  std::vector<Image8> in;
  for (int f = 0; f < frames; ++f) {
    in.push_back(gradient(w, h, 17 * f));
    ASSERT_TRUE((*a)->add_frame(in.back()).ok());
  }
  ASSERT_TRUE((*a)->finish().ok());
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), {});
  const std::vector<Chunk> chunks = apng_chunks(bytes);
  ASSERT_GE(chunks.size(), 3u);
  EXPECT_EQ(chunks[0].type, "IHDR");
  EXPECT_EQ(chunks[1].type, "acTL");
  EXPECT_EQ(be32(chunks[1].data, 0), std::uint32_t(frames));
  EXPECT_EQ(be32(chunks[1].data, 4), 0u);  // loops forever
  EXPECT_EQ(chunks.back().type, "IEND");
  std::uint32_t sequence = 0;
  std::vector<std::string> streams;
  bool idat_seen = false;
  for (const Chunk& c : chunks) {
    if (c.type == "fcTL") {
      ASSERT_EQ(c.data.size(), 26u);
      EXPECT_EQ(be32(c.data, 0), sequence++);
      EXPECT_EQ(be32(c.data, 4), std::uint32_t(w));
      EXPECT_EQ(be32(c.data, 8), std::uint32_t(h));
      EXPECT_EQ(std::uint8_t(c.data[20]) << 8 | std::uint8_t(c.data[21]), 1);   // delay 1/12 s
      EXPECT_EQ(std::uint8_t(c.data[22]) << 8 | std::uint8_t(c.data[23]), 12);
      streams.emplace_back();
    } else if (c.type == "IDAT") {
      ASSERT_EQ(streams.size(), 1u) << "the image is the first frame";
      streams.back() += c.data;
      idat_seen = true;
    } else if (c.type == "fdAT") {
      EXPECT_EQ(be32(c.data, 0), sequence++);
      streams.back() += c.data.substr(4);
    }
  }
  EXPECT_TRUE(idat_seen);
  ASSERT_EQ(streams.size(), std::size_t(frames));
  for (int f = 0; f < frames; ++f) EXPECT_EQ(decode_rows(streams[std::size_t(f)], w, h), in[std::size_t(f)].data) << "frame " << f;
}

TEST(ApngWriter, MissingFramesWriteNothing) {
  const std::string path = ::testing::TempDir() + "/anim_missing.png";
  std::filesystem::remove(path);
  Result<std::unique_ptr<ApngWriter>> a = ApngWriter::open(path, 8, 8, 2, 24.0);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE((*a)->add_frame(gradient(8, 8, 0)).ok());
  EXPECT_FALSE((*a)->add_frame(gradient(9, 8, 0)).ok());  // another size
  const Status s = (*a)->finish();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("only 1 of 2 frames"), std::string::npos);
  a->reset();
  EXPECT_FALSE(std::filesystem::exists(path));
}

// A frame lasts the 16-bit fraction nearest 1 / fps: NTSC's 29.97 is 100/2997 s.
TEST(ApngWriter, DelayIsTheNearestSixteenBitFraction) {
  for (const auto& [fps, num, den] : {std::tuple{29.97, 100, 2997}, std::tuple{24.0, 1, 24}, std::tuple{0.001, 1000, 1}}) {
    const std::string path = ::testing::TempDir() + "/anim_delay.png";
    Result<std::unique_ptr<ApngWriter>> a = ApngWriter::open(path, 4, 4, 1, fps);
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE((*a)->add_frame(gradient(4, 4, 0)).ok());
    ASSERT_TRUE((*a)->finish().ok());
    std::ifstream file(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(file)), {});
    for (const Chunk& c : apng_chunks(bytes))
      if (c.type == "fcTL") {
        EXPECT_EQ(std::uint8_t(c.data[20]) << 8 | std::uint8_t(c.data[21]), num) << fps;
        EXPECT_EQ(std::uint8_t(c.data[22]) << 8 | std::uint8_t(c.data[23]), den) << fps;
      }
  }
}

}  // namespace
}  // namespace dcshape
