// The picture reader's refusals (formats/picture.h): a file that is not a PNG or JPEG, empty,
// truncated at every length, corrupt, of width or height 0, over the pixel or byte limit (from
// the header, with no large allocation), unreadable, a JPEG warning, an unsupported JPEG and one
// of too many scans. Each message names the file and the problem; libpng and libjpeg print
// nothing on stderr.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "dcshape/formats/picture.h"
#include "formats/format_test_util.h"
#include "formats/picture_test_util.h"

namespace dcshape {
namespace picture_errors_test {

using namespace picture_testing;  // NOLINT(google-build-using-namespace): the fixtures' helpers
using testing::expect_error;
using testing::slurp;
using testing::spit;
using testing::TempDir;
namespace fs = testing::fs;

// ------------------------------------------------------------------------------------------------
// Refusals: the message names the file and the problem, and nothing reaches stderr

class PictureRefusal : public ::testing::Test {
 protected:
  void SetUp() override { ::testing::internal::CaptureStderr(); }
  void TearDown() override {
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "printed by libpng or libjpeg";
  }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = dir_.file(name);
    spit(path, bytes);
    return path;
  }
  TempDir dir_;
};

TEST_F(PictureRefusal, NotAPngOrJpeg) {
  const std::string path = write("anim.png", std::string("GIF89a\x01\0\x01\0", 10));
  expect_error(read_picture(path), {path + ":", "is not a PNG or JPEG picture",
                                    "it starts with 47 49 46 38 39 61 01 00", "GIF89a"});
  const std::string text = write("notes.jpg", "hello");
  expect_error(read_picture(text), {text + ":", "not a PNG or JPEG", "\"hello\""});
}

TEST_F(PictureRefusal, EmptyFile) {
  const std::string path = write("empty.png", "");
  expect_error(read_picture(path), {path + ":", "empty"});
  expect_error(decode_picture(nullptr, 0, "<memory>"), {"<memory>:", "empty"});
}

// Every cut of a real PNG, from inside the signature to just before the last byte of IEND.
TEST_F(PictureRefusal, TruncatedPngAtEveryLength) {
  for (const char* name : {"rgb8.png", "palette4_trns_adam7.png"}) {
    const std::string png = fixture_bytes(name);
    for (std::size_t n = 1; n < png.size(); ++n) {
      SCOPED_TRACE(std::string(name) + " cut to " + std::to_string(n) + " bytes");
      expect_error(decode(png.substr(0, n), "cut.png"), {"cut.png:", "truncated PNG"});
    }
  }
  const std::string path = write("half.png", fixture_bytes("rgb16.png").substr(0, 100));
  expect_error(read_picture(path), {path + ":", "truncated PNG", "100 bytes"});
}

// Every cut of a real JPEG. Wherever it falls libjpeg only warns ("Premature end of JPEG file")
// and pads with grey: a warning is an error.
TEST_F(PictureRefusal, TruncatedJpegAtEveryLength) {
  for (const char* name : {"gradient_colour.jpg", "gradient_progressive.jpg"}) {
    const std::string jpeg = fixture_bytes(name);
    for (std::size_t n = 1; n < jpeg.size(); ++n) {
      SCOPED_TRACE(std::string(name) + " cut to " + std::to_string(n) + " bytes");
      expect_error(decode(jpeg.substr(0, n), "cut.jpg"), {"cut.jpg:", "truncated JPEG"});
    }
  }
  const std::string path = write("half.jpg", fixture_bytes("gradient_grey.jpg").substr(0, 300));
  expect_error(read_picture(path), {path + ":", "truncated JPEG"});
}

TEST_F(PictureRefusal, CorruptPng) {
  const std::string png = fixture_bytes("rgb8.png");
  const std::size_t idat = png.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  // A changed byte of the pixel data: zlib's check (Adler-32) fails before the chunk's CRC is
  // read; a changed byte of the IHDR CRC is found at once.
  std::string bad_pixels = png;
  bad_pixels[idat + 10] ^= 0x55;
  expect_error(decode(bad_pixels, "pixels.png"), {"pixels.png:", "corrupt PNG"});
  std::string bad_crc = png;
  bad_crc[29] ^= 0x55;
  expect_error(decode(bad_crc, "crc.png"), {"crc.png:", "corrupt PNG", "IHDR: CRC error"});
  // The pixel data wrong, with its CRC made right: zlib finds it wrong.
  std::string bad_data = png;
  bad_data[idat + 4] = '\x00';  // the zlib header's first byte (CMF) no longer says deflate
  const std::uint32_t length =
      static_cast<std::uint8_t>(png[idat - 1]) | static_cast<std::uint8_t>(png[idat - 2]) << 8;
  put_be32(bad_data, idat + 4 + length, crc32(bad_data, idat, idat + 4 + length));
  expect_error(decode(bad_data, "zlib.png"), {"zlib.png:", "corrupt PNG"});
  // A palette index past the palette's end.
  const std::string past = fixture_path("palette_index_past_end.png");
  expect_error(read_picture(past),
               {past + ":", "corrupt PNG", "palette index 3", "past the palette's 2 entries"});
  // An unknown critical chunk.
  std::string unknown = png;
  unknown.replace(idat, 4, "IDAx");
  expect_error(decode(unknown, "chunk.png"), {"chunk.png:", "corrupt PNG"});
}

TEST_F(PictureRefusal, CorruptJpeg) {
  const std::string jpeg = fixture_bytes("gradient_colour.jpg");
  const std::size_t sos = jpeg_segment(jpeg, 0xDA);
  ASSERT_GT(sos, 0u);
  const std::size_t scan =
      sos + 2 +
      (static_cast<std::uint8_t>(jpeg[sos + 2]) << 8 | static_cast<std::uint8_t>(jpeg[sos + 3]));
  // A marker in the middle of the entropy-coded data.
  std::string marker = jpeg;
  marker[scan + 20] = '\xFF';
  marker[scan + 21] = '\xC4';
  expect_error(decode(marker, "marker.jpg"), {"marker.jpg:", "corrupt"});
  // A Huffman table that is not defined.
  std::string table = jpeg;
  table[sos + 6] = '\x33';
  expect_error(decode(table, "table.jpg"), {"table.jpg:", "corrupt", "libjpeg says"});
  // Bytes that are not a marker where one must be.
  std::string junk = jpeg;
  junk[jpeg_segment(jpeg, 0xDB)] = 'x';
  expect_error(decode(junk, "junk.jpg"), {"junk.jpg:", "corrupt"});
}

TEST_F(PictureRefusal, WidthOrHeightOfZero) {
  const std::string png = fixture_bytes("rgb8.png");
  expect_error(decode(png_with_size(png, 0, 5), "wide0.png"),
               {"wide0.png:", "width or height of 0", "0 × 5"});
  expect_error(decode(png_with_size(png, 7, 0), "high0.png"),
               {"high0.png:", "width or height of 0"});
  const std::string jpeg = fixture_bytes("gradient_colour.jpg");
  expect_error(decode(jpeg_with_size(jpeg, 16, 0), "high0.jpg"),
               {"high0.jpg:", "width or height of 0"});
  expect_error(decode(jpeg_with_size(jpeg, 0, 16), "wide0.jpg"),
               {"wide0.jpg:", "width or height of 0"});
}

// A 16-byte header's claim of 10^10 pixels is refused from the header, before any buffer of
// that size (40 GB of floats) could be asked for (PictureHugeHeader below checks the memory).
TEST_F(PictureRefusal, HugeHeaderRefusedFromTheHeader) {
  const std::string png = png_with_size(fixture_bytes("rgb8.png"), 100000, 100000);
  const std::string path = write("huge.png", png);
  expect_error(read_picture(path),
               {path + ":", "100000 × 100000", "10000000000 pixels", "limit of 67108864 pixels"});
  // 60000 × 60000: within JPEG's 65500 a side.
  const std::string jpeg = jpeg_with_size(fixture_bytes("gradient_colour.jpg"), 60000, 60000);
  expect_error(decode(jpeg, "huge.jpg"),
               {"huge.jpg:", "60000 × 60000", "3600000000 pixels", "limit of 67108864"});
  // Also with libpng's own checks passed: a valid 2^31−1 × 1 strip header.
  expect_error(decode(png_with_size(fixture_bytes("grey1.png"), 0x7FFFFFFF, 1), "strip.png"),
               {"strip.png:", "2147483647 × 1", "more than the limit"});
}

// In a fresh process (the test binary run again: a death test of style "threadsafe"), those
// refusals do not raise the peak of virtual memory by 64 MiB: no buffer was sized from the header.
// (Not in the fixture above: a death test captures stderr itself.)
TEST(PictureHugeHeader, AllocatesNothingLarge) {
  const std::string png = png_with_size(fixture_bytes("rgb8.png"), 100000, 100000);
  const std::string jpeg = jpeg_with_size(fixture_bytes("gradient_colour.jpg"), 60000, 60000);
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const long before = testing::vm_peak_kib();
        const bool refused = !decode(png, "huge.png").ok() && !decode(jpeg, "huge.jpg").ok();
        const long grown = testing::vm_peak_kib() - before;
        std::_Exit(refused && before > 0 && grown < 64 * 1024 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(PictureRefusal, PixelLimitIsInclusive) {
  PictureLimits limits;
  limits.max_pixels = kW * kH;
  EXPECT_TRUE(read_picture(fixture_path("rgb8.png"), limits).ok());
  EXPECT_TRUE(read_picture(fixture_path("rgb8_adam7.png"), limits).ok());
  limits.max_pixels = kW * kH - 1;
  expect_error(read_picture(fixture_path("rgb8.png"), limits),
               {"rgb8.png:", "7 × 5 = 35 pixels", "limit of 34 pixels"});
  PictureLimits jpeg_limits;
  jpeg_limits.max_pixels = 255;
  expect_error(read_picture(fixture_path("gradient_progressive.jpg"), jpeg_limits),
               {"gradient_progressive.jpg:", "16 × 16 = 256 pixels", "limit of 255"});
}

TEST_F(PictureRefusal, FileOverTheByteLimit) {
  PictureLimits limits;
  limits.max_file_bytes = 64;
  const std::string path = fixture_path("rgb8.png");
  expect_error(read_picture(path, limits), {path, "larger than the limit of 64 bytes"});
  limits.max_file_bytes = fs::file_size(path);
  EXPECT_TRUE(read_picture(path, limits).ok());
}

TEST_F(PictureRefusal, UnreadableFile) {
  const std::string missing = dir_.file("missing.png");
  expect_error(read_picture(missing), {missing, "cannot open", "No such file"});
  expect_error(read_picture(dir_.path().string()), {dir_.path().string(), "folder"});
}

TEST_F(PictureRefusal, JpegWarningsAndUnsupportedKindsAreErrors) {
  // Bytes between two header segments: libjpeg warns of extraneous data and reads on.
  std::string jpeg = fixture_bytes("gradient_grey.jpg");
  jpeg.insert(jpeg_segment(jpeg, 0xDB), "\x01\x02\x03");
  expect_error(decode(jpeg, "extra.jpg"), {"extra.jpg:", "corrupt JPEG", "extraneous"});
  // 12-bit samples (SOF's precision byte), which this libjpeg does not decode.
  std::string twelve = fixture_bytes("gradient_grey.jpg");
  twelve[jpeg_segment(twelve, 0xC0) + 4] = 12;
  expect_error(decode(twelve, "twelve.jpg"), {"twelve.jpg:", "unsupported JPEG", "precision"});
}

// A progressive 8 × 8 grey JPEG of flat mid-grey (every coefficient 0), written by hand: the DC
// and each of the first `ac_bands` AC coefficients get a first scan at successive approximation
// `al` and `al` refinement scans, (1 + ac_bands)·(al + 1) scans in all. Both Huffman tables hold
// one code, '0' (DC: difference 0; AC: end of band), so each scan's data is the byte 0x7F.
std::string many_scans_jpeg(int ac_bands, int al) {
  std::string j = "\xFF\xD8";
  j += std::string("\xFF\xDB\x00\x43\x00", 5) + std::string(64, '\x01');         // DQT 0: all 1
  j += std::string("\xFF\xC2\x00\x0B\x08\x00\x08\x00\x08\x01\x01\x11\x00", 13);  // SOF2 8 × 8
  for (char table : {'\x00', '\x10'}) {  // DHT: DC 0, AC 0; one code of length 1, symbol 0
    j += std::string("\xFF\xC4\x00\x14", 4) + table + '\x01' + std::string(15, '\0') + '\0';
  }
  auto scan = [&](int ss, int se, int ah, int al_) {
    j += std::string("\xFF\xDA\x00\x08\x01\x01\x00", 7);
    j += static_cast<char>(ss);
    j += static_cast<char>(se);
    j += static_cast<char>(ah << 4 | al_);
    j += '\x7F';
  };
  for (int band = 0; band <= ac_bands; ++band) {
    scan(band, band, 0, al);
    for (int a = al - 1; a >= 0; --a) scan(band, band, a + 1, a);
  }
  return j + "\xFF\xD9";
}

// Up to kMaxJpegScans scans read (the file is well formed: it decodes to mid-grey); one band
// more is refused while the scans are read.
TEST_F(PictureRefusal, JpegOfTooManyScans) {
  ASSERT_EQ(kMaxJpegScans, 500);
  const Result<Picture> few = decode(many_scans_jpeg(63, 0), "few.jpg");
  ASSERT_TRUE(few.ok()) << few.error().message;
  expect_shape(*few, 8, 8, false);
  for (float v : few->rgb) EXPECT_EQ(v, 128 / 255.0f);
  const Result<Picture> most = decode(many_scans_jpeg(49, 9), "most.jpg");  // 50 · 10 = 500 scans
  ASSERT_TRUE(most.ok()) << most.error().message;
  expect_error(decode(many_scans_jpeg(50, 9), "more.jpg"),  // 510 scans
               {"more.jpg:", "unsupported JPEG", "more than 500 scans"});
  expect_error(decode(many_scans_jpeg(63, 13), "896.jpg"), {"896.jpg:", "more than 500 scans"});
}

}  // namespace picture_errors_test
}  // namespace dcshape
