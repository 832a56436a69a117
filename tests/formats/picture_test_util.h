// Shared by the picture reader's tests (picture_test.cpp, picture_errors_test.cpp): the fixtures
// of tests/data/pictures/, the formulas make_pictures.py wrote them with, and byte surgery on
// PNG and JPEG files (a new size, a spliced segment).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "dcshape/formats/picture.h"
#include "formats/format_test_util.h"

namespace dcshape::picture_testing {

namespace fs = testing::fs;

inline const fs::path kPictures = testing::kTestData / "pictures";
constexpr int kW = 7, kH = 5;  // the PNG fixtures' size

// --- make_pictures.py's formulas -----------------------------------------------------------------

inline unsigned sample(int x, int y, int c, int depth) {
  return (x * 12345u + y * 23457u + c * 3457u + 1u) % (1u << depth);
}
inline float scaled(unsigned v, int depth) {
  return static_cast<float>(v) / static_cast<float>((1u << depth) - 1u);
}
inline int palette_size(int depth) { return depth == 8 ? 200 : 1 << depth; }
inline int palette_index(int x, int y, int depth) {
  return (x * 3 + y * 5 + 1) % palette_size(depth);
}
inline std::array<int, 3> palette_entry(int i) {
  return {(i * 53 + 17) % 256, (i * 101 + 3) % 256, (i * 29 + 200) % 256};
}
inline int palette_trns_count(int depth) { return depth == 8 ? 150 : palette_size(depth) - 1; }
inline int palette_alpha(int i) { return (i * 67 + 5) % 256; }
inline int smooth(int x, int y, int c) {
  const int v[4] = {40 + 8 * x + 4 * y, 200 - 6 * x + 2 * y, 60 + 3 * x + 7 * y,
                    30 + 5 * x + 5 * y};
  return v[c];
}
inline int cmyk_ink(int x, int y, int c) {
  const int v[4] = {20 + 8 * x, 180 - 5 * y, 40 + 4 * x + 4 * y, 30 + 3 * x};
  return v[c];
}
inline const int kQuadrants[2][3][3] = {{{230, 30, 30}, {30, 200, 40}, {40, 50, 220}},
                                        {{240, 230, 40}, {30, 210, 220}, {120, 40, 160}}};

// --- helpers -------------------------------------------------------------------------------------

inline std::string fixture_path(const std::string& name) { return (kPictures / name).string(); }

inline Picture read_fixture(const std::string& name, const PictureLimits& limits = {}) {
  Result<Picture> r = read_picture(fixture_path(name), limits);
  EXPECT_TRUE(r.ok()) << name << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : Picture{};
}

inline std::string fixture_bytes(const std::string& name) {
  const std::string bytes = testing::slurp(kPictures / name);
  EXPECT_FALSE(bytes.empty()) << name;
  return bytes;
}

inline Result<Picture> decode(const std::string& bytes, const std::string& name,
                              const PictureLimits& limits = {}) {
  return decode_picture(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), name,
                        limits);
}

inline std::array<float, 3> rgb_at(const Picture& p, int x, int y) {
  const std::size_t i = (std::size_t(y) * p.width + x) * 3;
  return {p.rgb[i], p.rgb[i + 1], p.rgb[i + 2]};
}

inline void expect_shape(const Picture& p, int w, int h, bool alpha) {
  ASSERT_EQ(p.width, w);
  ASSERT_EQ(p.height, h);
  ASSERT_EQ(p.rgb.size(), std::size_t(w) * h * 3);
  ASSERT_EQ(p.alpha.size(), alpha ? std::size_t(w) * h : 0u);
}

// The standard CRC-32 of PNG chunks (ISO 3309), bit by bit.
inline std::uint32_t crc32(const std::string& bytes, std::size_t from, std::size_t to) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = from; i < to; ++i) {
    c ^= static_cast<std::uint8_t>(bytes[i]);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

inline void put_be32(std::string& bytes, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xFF);
}

// A PNG's IHDR with another width and height, its CRC recomputed.
inline std::string png_with_size(std::string png, std::uint32_t w, std::uint32_t h) {
  put_be32(png, 16, w);
  put_be32(png, 20, h);
  put_be32(png, 29, crc32(png, 12, 29));
  return png;
}

// The offset of the first JPEG segment of marker `marker` (FF `marker`), walking the headers.
inline std::size_t jpeg_segment(const std::string& jpeg, int marker) {
  std::size_t at = 2;
  while (at + 4 <= jpeg.size() && static_cast<std::uint8_t>(jpeg[at]) == 0xFF) {
    if (static_cast<std::uint8_t>(jpeg[at + 1]) == marker) return at;
    at += 2 +
          (static_cast<std::uint8_t>(jpeg[at + 2]) << 8 | static_cast<std::uint8_t>(jpeg[at + 3]));
  }
  ADD_FAILURE() << "no marker " << marker;
  return 0;
}

// A JPEG whose SOF0 says w × h.
inline std::string jpeg_with_size(std::string jpeg, int w, int h) {
  const std::size_t sof = jpeg_segment(jpeg, 0xC0);
  jpeg[sof + 5] = static_cast<char>(h >> 8);
  jpeg[sof + 6] = static_cast<char>(h & 0xFF);
  jpeg[sof + 7] = static_cast<char>(w >> 8);
  jpeg[sof + 8] = static_cast<char>(w & 0xFF);
  return jpeg;
}

// `jpeg` with an APP1 segment holding `payload` inserted right after its SOI.
inline std::string jpeg_with_app1(const std::string& jpeg, const std::string& payload) {
  const std::size_t length = payload.size() + 2;
  std::string segment = {'\xFF', '\xE1', static_cast<char>(length >> 8),
                         static_cast<char>(length & 0xFF)};
  return jpeg.substr(0, 2) + segment + payload + jpeg.substr(2);
}

}  // namespace dcshape::picture_testing
