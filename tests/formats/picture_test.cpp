// The picture reader (formats/picture.h), what it reads: every PNG colour type and bit depth to
// the exact values its fixture was written with, Adam7 equal to the plain file, JPEG within a
// JPEG's tolerance of its source (grey, YCbCr, progressive, CMYK both ways), the eight EXIF
// orientations in both byte orders, flatten_alpha's formula, and the fixtures themselves. The
// refusals are in picture_errors_test.cpp. The fixtures are committed in tests/data/pictures/
// (its README.md says how make_pictures.py made each); the formulas are the script's
// (picture_test_util.h).
#include "dcshape/formats/picture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "formats/format_test_util.h"
#include "formats/picture_test_util.h"

namespace dcshape {
namespace picture_test {

using namespace picture_testing;  // NOLINT(google-build-using-namespace): the fixtures' helpers
using testing::expect_error;
using testing::slurp;
using testing::spit;
using testing::TempDir;
namespace fs = testing::fs;

// The TIFF structure of an EXIF block: IFD0 with a Make entry, then Orientation = `orientation`.
std::string exif_tiff(int orientation, bool little) {
  std::string t;
  auto u16 = [&](unsigned v) {
    t += little ? static_cast<char>(v & 0xFF) : static_cast<char>(v >> 8);
    t += little ? static_cast<char>(v >> 8) : static_cast<char>(v & 0xFF);
  };
  auto u32 = [&](std::uint32_t v) {
    if (little) {
      u16(v & 0xFFFF);
      u16(v >> 16);
    } else {
      u16(v >> 16);
      u16(v & 0xFFFF);
    }
  };
  t += little ? "II" : "MM";
  u16(42);
  u32(8);                                                     // IFD0 right after the header
  u16(2);                                                     // two entries
  u16(0x010F), u16(2), u32(4), t += std::string("dcs\0", 4);  // Make, ASCII, inline
  u16(0x0112), u16(3), u32(1), u16(static_cast<unsigned>(orientation)), u16(0);
  u32(0);  // no IFD1
  return t;
}

std::string exif_app1(int orientation, bool little) {
  return std::string("Exif\0\0", 6) + exif_tiff(orientation, little);
}

// Pictures turned and mirrored by the test's own hand, composed as the EXIF specification says
// of the orientations (5 = mirror of 6, 7 = 6 upside down, ...).
Picture turned_clockwise(const Picture& p) {
  Picture q = p;
  q.width = p.height;
  q.height = p.width;
  for (int y = 0; y < q.height; ++y)
    for (int x = 0; x < q.width; ++x)
      for (int c = 0; c < 3; ++c)
        q.rgb[(std::size_t(y) * q.width + x) * 3 + c] =
            p.rgb[(std::size_t(p.height - 1 - x) * p.width + y) * 3 + c];
  return q;
}
Picture mirrored(const Picture& p, bool left_right) {
  Picture q = p;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const int sx = left_right ? p.width - 1 - x : x, sy = left_right ? y : p.height - 1 - y;
      for (int c = 0; c < 3; ++c)
        q.rgb[(std::size_t(y) * q.width + x) * 3 + c] =
            p.rgb[(std::size_t(sy) * p.width + sx) * 3 + c];
    }
  return q;
}
Picture as_seen(const Picture& stored, int orientation) {
  const Picture& p = stored;
  switch (orientation) {
    case 2:
      return mirrored(p, true);
    case 3:
      return turned_clockwise(turned_clockwise(p));
    case 4:
      return mirrored(p, false);
    case 5:
      return mirrored(turned_clockwise(p), true);
    case 6:
      return turned_clockwise(p);
    case 7:
      return mirrored(turned_clockwise(p), false);
    case 8:
      return turned_clockwise(turned_clockwise(turned_clockwise(p)));
    default:
      return p;
  }
}

void expect_colour(const std::array<float, 3>& got, const int (&want)[3], float tol,
                   const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(got[c], want[c] / 255.0f, tol) << what << ", channel " << c;
}

// ------------------------------------------------------------------------------------------------
// PNG: every colour type and depth, exact values

TEST(PicturePng, GreyAtEveryDepthIsExact) {
  for (int depth : {1, 2, 4, 8, 16}) {
    SCOPED_TRACE("grey" + std::to_string(depth));
    const Picture p = read_fixture("grey" + std::to_string(depth) + ".png");
    expect_shape(p, kW, kH, false);
    EXPECT_EQ(p.format, "PNG");
    EXPECT_EQ(p.colour_type, "grey");
    EXPECT_EQ(p.bit_depth, depth);
    EXPECT_EQ(p.orientation, 1);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const float v = scaled(sample(x, y, 0, depth), depth);
        EXPECT_EQ(rgb_at(p, x, y), (std::array<float, 3>{v, v, v})) << x << "," << y;
      }
  }
}

TEST(PicturePng, GreyAlphaRgbAndRgbaAreExact) {
  struct Case {
    const char* file;
    const char* colour_type;
    int channels;
  };
  for (int depth : {8, 16}) {
    for (const Case& k :
         {Case{"grey_alpha", "grey+alpha", 2}, Case{"rgb", "RGB", 3}, Case{"rgba", "RGBA", 4}}) {
      const std::string name = k.file + std::to_string(depth) + ".png";
      SCOPED_TRACE(name);
      const Picture p = read_fixture(name);
      const bool alpha = k.channels % 2 == 0;
      expect_shape(p, kW, kH, alpha);
      EXPECT_EQ(p.colour_type, k.colour_type);
      EXPECT_EQ(p.bit_depth, depth);
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const std::array<float, 3> want =
              k.channels >= 3 ? std::array<float, 3>{scaled(sample(x, y, 0, depth), depth),
                                                     scaled(sample(x, y, 1, depth), depth),
                                                     scaled(sample(x, y, 2, depth), depth)}
                              : std::array<float, 3>{scaled(sample(x, y, 0, depth), depth),
                                                     scaled(sample(x, y, 0, depth), depth),
                                                     scaled(sample(x, y, 0, depth), depth)};
          EXPECT_EQ(rgb_at(p, x, y), want) << x << "," << y;
          if (alpha) {
            EXPECT_EQ(p.alpha[y * kW + x], scaled(sample(x, y, k.channels - 1, depth), depth))
                << x << "," << y;
          }
        }
    }
  }
}

// 16-bit samples come back as v / 65535 exactly: every value of the fixture is recovered, and the
// fixture holds values an 8-bit reduction would lose (not multiples of 257).
TEST(PicturePng, SixteenBitSamplesAreKeptExactly) {
  const Picture p = read_fixture("rgba16.png");
  expect_shape(p, kW, kH, true);
  int not_8_bit = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int c = 0; c < 4; ++c) {
        const unsigned v = sample(x, y, c, 16);
        const float got = c < 3 ? p.rgb[(y * kW + x) * 3 + c] : p.alpha[y * kW + x];
        EXPECT_EQ(got, static_cast<float>(v) / 65535.0f);
        EXPECT_EQ(static_cast<unsigned>(std::lround(double(got) * 65535.0)), v);
        not_8_bit += v % 257 != 0;
      }
  EXPECT_GT(not_8_bit, 100);
}

TEST(PicturePng, PaletteAtEveryDepthWithAndWithoutTrns) {
  for (int depth : {1, 2, 4, 8}) {
    for (bool trns : {false, true}) {
      const std::string name = "palette" + std::to_string(depth) + (trns ? "_trns" : "") + ".png";
      SCOPED_TRACE(name);
      const Picture p = read_fixture(name);
      expect_shape(p, kW, kH, trns);
      EXPECT_EQ(p.colour_type, "palette");
      EXPECT_EQ(p.bit_depth, depth);
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const int i = palette_index(x, y, depth);
          const std::array<int, 3> e = palette_entry(i);
          EXPECT_EQ(rgb_at(p, x, y),
                    (std::array<float, 3>{e[0] / 255.0f, e[1] / 255.0f, e[2] / 255.0f}))
              << x << "," << y;
          if (trns) {
            // Entries past the end of tRNS are opaque.
            const float a = i < palette_trns_count(depth) ? palette_alpha(i) / 255.0f : 1.0f;
            EXPECT_EQ(p.alpha[y * kW + x], a) << x << "," << y << ", index " << i;
          }
        }
    }
  }
}

// Alpha from a palette's tRNS: the fixture's opaque index (past tRNS) and transparent ones occur.
TEST(PicturePng, PaletteTrnsGivesBothOpaqueAndTranslucentPixels) {
  const Picture p = read_fixture("palette2_trns.png");
  std::set<float> alphas(p.alpha.begin(), p.alpha.end());
  EXPECT_TRUE(alphas.count(1.0f));
  EXPECT_TRUE(alphas.count(palette_alpha(0) / 255.0f));
  EXPECT_TRUE(alphas.count(palette_alpha(1) / 255.0f));
}

TEST(PicturePng, GreyAndRgbTrnsKeyIsTransparentWhereTheColourMatchesExactly) {
  for (int depth : {2, 8, 16}) {
    const std::string name = "grey" + std::to_string(depth) + "_trns.png";
    SCOPED_TRACE(name);
    const Picture p = read_fixture(name);
    expect_shape(p, kW, kH, true);
    EXPECT_EQ(p.colour_type, "grey");
    const unsigned key = sample(3, 2, 0, depth);
    int transparent = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const bool hit = sample(x, y, 0, depth) == key;
        EXPECT_EQ(p.alpha[y * kW + x], hit ? 0.0f : 1.0f) << x << "," << y;
        EXPECT_EQ(rgb_at(p, x, y)[0], scaled(sample(x, y, 0, depth), depth));
        transparent += hit;
      }
    EXPECT_GE(transparent, 1);
    EXPECT_LT(transparent, kW * kH);
  }
  for (int depth : {8, 16}) {
    const std::string name = "rgb" + std::to_string(depth) + "_trns.png";
    SCOPED_TRACE(name);
    const Picture p = read_fixture(name);
    expect_shape(p, kW, kH, true);
    EXPECT_EQ(p.colour_type, "RGB");
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        bool hit = true;
        for (int c = 0; c < 3; ++c) hit = hit && sample(x, y, c, depth) == sample(3, 2, c, depth);
        EXPECT_EQ(p.alpha[y * kW + x], hit ? 0.0f : 1.0f) << x << "," << y;
      }
    EXPECT_EQ(p.alpha[2 * kW + 3], 0.0f);
  }
}

TEST(PicturePng, InterlacedEqualsNonInterlaced) {
  for (const char* base : {"grey1", "grey16", "grey_alpha8", "rgb8", "rgba16", "palette4_trns"}) {
    SCOPED_TRACE(base);
    const Picture plain = read_fixture(std::string(base) + ".png");
    const Picture adam7 = read_fixture(std::string(base) + "_adam7.png");
    ASSERT_FALSE(plain.rgb.empty());
    EXPECT_EQ(adam7.width, plain.width);
    EXPECT_EQ(adam7.height, plain.height);
    EXPECT_EQ(adam7.rgb, plain.rgb);
    EXPECT_EQ(adam7.alpha, plain.alpha);
    EXPECT_EQ(adam7.bit_depth, plain.bit_depth);
    EXPECT_EQ(adam7.colour_type, plain.colour_type);
  }
}

TEST(PicturePng, OnePixelReads) {
  const Picture p = read_fixture("one_pixel.png");
  expect_shape(p, 1, 1, false);
  EXPECT_EQ(rgb_at(p, 0, 0), (std::array<float, 3>{200 / 255.0f, 100 / 255.0f, 50 / 255.0f}));
}

// The same bytes from memory, told by the signature: a PNG named .jpg is still a PNG.
TEST(PicturePng, DecodedFromMemoryByItsSignatureNotItsName) {
  const std::string bytes = fixture_bytes("rgb8.png");
  Result<Picture> p = decode(bytes, "looks_like.jpg");
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->format, "PNG");
  EXPECT_EQ(p->rgb, read_fixture("rgb8.png").rgb);
}

// ------------------------------------------------------------------------------------------------
// JPEG

// Within `tol` of the source gradient `want(x, y, c)` (0..255) everywhere.
template <class F>
void expect_near_source(const Picture& p, int w, int h, F want, float tol) {
  expect_shape(p, w, h, false);
  float worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(rgb_at(p, x, y)[c] - want(x, y, c) / 255.0f));
  EXPECT_LE(worst, tol) << "largest difference from the source";
}

TEST(PictureJpeg, GreyBaseline) {
  const Picture p = read_fixture("gradient_grey.jpg");
  EXPECT_EQ(p.format, "JPEG");
  EXPECT_EQ(p.colour_type, "grey");
  EXPECT_EQ(p.bit_depth, 8);
  EXPECT_EQ(p.orientation, 1);
  expect_near_source(
      p, 16, 16, [](int x, int y, int) { return float(smooth(x, y, 0)); }, 3.0f / 255);
  for (int i = 0; i < 16 * 16; ++i) {
    EXPECT_EQ(p.rgb[i * 3], p.rgb[i * 3 + 1]);
    EXPECT_EQ(p.rgb[i * 3], p.rgb[i * 3 + 2]);
  }
}

TEST(PictureJpeg, ColourBaselineAndProgressive) {
  const auto want = [](int x, int y, int c) { return float(smooth(x, y, c)); };
  const Picture baseline = read_fixture("gradient_colour.jpg");
  EXPECT_EQ(baseline.colour_type, "YCbCr");
  expect_near_source(baseline, 16, 16, want, 4.0f / 255);
  const Picture progressive = read_fixture("gradient_progressive.jpg");
  EXPECT_EQ(progressive.colour_type, "YCbCr");
  expect_near_source(progressive, 16, 16, want, 6.0f / 255);
}

// CMYK to RGB as R = (1 − C)(1 − K): the Adobe file stores 255 − ink (and says so with its APP14
// marker), the plain one the ink itself; both give the same colours.
TEST(PictureJpeg, CmykAdobeInvertedAndPlain) {
  const auto want = [](int x, int y, int c) {
    return 255.0f * (1 - cmyk_ink(x, y, c) / 255.0f) * (1 - cmyk_ink(x, y, 3) / 255.0f);
  };
  for (const char* name : {"gradient_cmyk_adobe.jpg", "gradient_cmyk_plain.jpg"}) {
    SCOPED_TRACE(name);
    const Picture p = read_fixture(name);
    EXPECT_EQ(p.colour_type, "CMYK");
    expect_near_source(p, 16, 16, want, 5.0f / 255);
  }
}

TEST(PictureJpeg, OnePixelReads) {
  const Picture p = read_fixture("one_pixel.jpg");
  expect_shape(p, 1, 1, false);
  expect_colour(rgb_at(p, 0, 0), {200, 100, 50}, 3.0f / 255, "the pixel");
}

TEST(PictureJpeg, QuadrantsReadAsDrawn) {
  const Picture p = read_fixture("quadrants.jpg");
  for (int by = 0; by < 2; ++by)
    for (int bx = 0; bx < 3; ++bx)
      expect_colour(rgb_at(p, bx * 8 + 4, by * 8 + 4), kQuadrants[by][bx], 3.0f / 255,
                    "block " + std::to_string(bx) + "," + std::to_string(by));
}

// ------------------------------------------------------------------------------------------------
// EXIF orientation

// Each orientation, in both byte orders: the size as seen, the colours of the top corners as the
// specification places them (hand-written), and every pixel as the test's own turns and mirrors
// of the orientation-1 picture.
TEST(PictureExif, EveryOrientationInBothByteOrders) {
  const std::string jpeg = fixture_bytes("quadrants.jpg");
  const Picture stored = read_fixture("quadrants.jpg");
  ASSERT_EQ(stored.width, 24);
  // The stored picture's corner blocks: top-left red, top-right blue, bottom-left yellow,
  // bottom-right purple; where each orientation shows them at the top-left and top-right.
  const int(&red)[3] = kQuadrants[0][0];
  const int(&blue)[3] = kQuadrants[0][2];
  const int(&yellow)[3] = kQuadrants[1][0];
  const int(&purple)[3] = kQuadrants[1][2];
  const int(*corners[9][2])[3] = {{},
                                  {&red, &blue},
                                  {&blue, &red},
                                  {&purple, &yellow},
                                  {&yellow, &purple},
                                  {&red, &yellow},
                                  {&yellow, &red},
                                  {&purple, &blue},
                                  {&blue, &purple}};
  for (bool little : {true, false}) {
    for (int o = 1; o <= 8; ++o) {
      SCOPED_TRACE(std::string(little ? "II" : "MM") + ", orientation " + std::to_string(o));
      Result<Picture> p = decode(jpeg_with_app1(jpeg, exif_app1(o, little)), "exif.jpg");
      ASSERT_TRUE(p.ok()) << p.error().message;
      EXPECT_EQ(p->orientation, o);
      EXPECT_EQ(p->width, o >= 5 ? 16 : 24);
      EXPECT_EQ(p->height, o >= 5 ? 24 : 16);
      expect_colour(rgb_at(*p, 1, 1), *corners[o][0], 3.0f / 255, "top left");
      expect_colour(rgb_at(*p, p->width - 2, 1), *corners[o][1], 3.0f / 255, "top right");
      const Picture want = as_seen(stored, o);
      EXPECT_EQ(p->rgb, want.rgb);
    }
  }
}

TEST(PictureExif, ThePilWrittenFileIsTurned) {
  const Picture p = read_fixture("quadrants_exif6.jpg");
  EXPECT_EQ(p.orientation, 6);
  EXPECT_EQ(p.width, 16);
  EXPECT_EQ(p.height, 24);
  EXPECT_EQ(p.rgb, as_seen(read_fixture("quadrants.jpg"), 6).rgb);
}

// Malformed or foreign APP1 segments are ignored (orientation 1), never a crash or a refusal.
TEST(PictureExif, MalformedExifIsIgnored) {
  const std::string jpeg = fixture_bytes("quadrants.jpg");
  const std::string good = exif_tiff(6, true);
  std::string bad_offset = good;
  bad_offset[4] = '\x7F';  // IFD0 far past the end
  std::string many_entries = good;
  many_entries[8] = '\xFF', many_entries[9] = '\xFF';  // 65535 entries, two present
  std::string wrong_type = good;
  wrong_type[8 + 2 + 12 + 2] = 4;  // Orientation as a LONG
  std::string out_of_range = exif_tiff(9, false);
  const std::vector<std::string> payloads = {
      std::string("Exif\0\0", 6),
      std::string("Exif\0\0", 6) + "II*",
      std::string("Exif\0\0", 6) + good.substr(0, 20),  // cut inside the Orientation entry
      std::string("Exif\0\0", 6) + bad_offset,
      std::string("Exif\0\0", 6) + many_entries.substr(0, 8 + 2 + 12),
      std::string("Exif\0\0", 6) + wrong_type,
      std::string("Exif\0\0", 6) + out_of_range,
      std::string("Exif\0\0", 6) + "XX*\0\x08\0\0\0",
      "http://ns.adobe.com/xap/1.0/" + std::string(1, '\0') + "<x:xmpmeta/>",
  };
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    SCOPED_TRACE("payload " + std::to_string(i));
    Result<Picture> p = decode(jpeg_with_app1(jpeg, payloads[i]), "odd_exif.jpg");
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(p->orientation, 1);
    EXPECT_EQ(p->width, 24);
  }
  // The first Exif segment decides; an XMP segment before it does not hide it.
  Result<Picture> p =
      decode(jpeg_with_app1(jpeg_with_app1(jpeg, exif_app1(3, true)), payloads.back()), "two.jpg");
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->orientation, 3);
}

// ------------------------------------------------------------------------------------------------
// flatten_alpha

TEST(PictureFlatten, CompositesOverTheBackgroundAndClearsAlpha) {
  Picture p = read_fixture("rgba8.png");
  const Picture before = p;
  const std::array<float, 3> bg = {0.2f, 0.4f, 0.6f};
  flatten_alpha(p, bg);
  EXPECT_TRUE(p.alpha.empty());
  ASSERT_EQ(p.rgb.size(), before.rgb.size());
  for (std::size_t i = 0; i < before.alpha.size(); ++i) {
    const float a = before.alpha[i];
    for (int c = 0; c < 3; ++c)
      EXPECT_FLOAT_EQ(p.rgb[i * 3 + c], a * before.rgb[i * 3 + c] + (1 - a) * bg[c]);
  }
  // Transparent key pixels become the background (white by default); others keep their colour.
  Picture keyed = read_fixture("rgb8_trns.png");
  const Picture keyed_before = keyed;
  flatten_alpha(keyed);
  EXPECT_EQ(rgb_at(keyed, 3, 2), (std::array<float, 3>{1, 1, 1}));
  EXPECT_EQ(rgb_at(keyed, 0, 0), rgb_at(keyed_before, 0, 0));
  // Without alpha nothing changes.
  Picture opaque = read_fixture("rgb8.png");
  const Picture opaque_before = opaque;
  flatten_alpha(opaque, bg);
  EXPECT_EQ(opaque.rgb, opaque_before.rgb);
}

// ------------------------------------------------------------------------------------------------
// The fixtures

// Every test reads only the committed files of tests/data/pictures/ (no scikit-image data, no
// system folder): each is listed in its README.md, small, and reads (or, for the one made to be
// refused, is refused).
TEST(PictureFixtures, AreCommittedSmallAndListed) {
  const std::string readme = slurp(kPictures / "README.md");
  ASSERT_FALSE(readme.empty());
  int pictures = 0;
  for (const auto& entry : fs::directory_iterator(kPictures)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md" || name == "make_pictures.py") continue;
    SCOPED_TRACE(name);
    ++pictures;
    EXPECT_LT(fs::file_size(entry.path()), 2048u);
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << "not in README.md";
    const Result<Picture> p = read_picture(entry.path().string());
    EXPECT_EQ(p.ok(), name != "palette_index_past_end.png")
        << (p.ok() ? "read" : p.error().message);
  }
  EXPECT_EQ(pictures, 40);
}

}  // namespace picture_test
}  // namespace dcshape
