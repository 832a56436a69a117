// Picture inputs found with the fuzz target fuzz/picture_fuzz.cpp, reduced to what triggered
// each failure. Each test failed before its fix.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "dcshape/formats/picture.h"
#include "formats/format_test_util.h"

namespace dcshape {
namespace picture_fuzz_regression {

// libpng allocated an ancillary chunk's declared length (here 1.2 GB: "IHDR" read as a length)
// before reading its data: its check of the length is a "benign" error, a warning when reading.
// The fuzzer's out-of-memory input, byte for byte (133 bytes).
const unsigned char kHugeChunkFromTheFuzzer[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x07, 0x00, 0x00, 0x00, 0x05, 0x04, 0x03, 0x00, 0x00, 0x01, 0x0c,
    0xb3, 0xdb, 0x7d, 0x00, 0x00, 0x00, 0x30, 0x74, 0x49, 0x4d, 0x45, 0x11, 0x03, 0xc8, 0x46,
    0x68, 0xe5, 0x7b, 0xcd, 0x02, 0xb0, 0x31, 0x1f, 0xe5, 0x97, 0x3c, 0x1a, 0xfc, 0x59, 0x4f,
    0x61, 0x76, 0x84, 0xc6, 0x93, 0xb9, 0x2b, 0xb0, 0xee, 0x90, 0xcd, 0x23, 0xf5, 0xea, 0x58,
    0x5a, 0x07, 0x8d, 0xbf, 0x24, 0xc2, 0x24, 0x41, 0xf7, 0x89, 0x5e, 0x2c, 0xee, 0x7b, 0xa1,
    0x0a, 0x92, 0xb2, 0x00, 0x00, 0x00, 0x0f, 0x74, 0x52, 0x4e, 0x53, 0x05, 0x48, 0x93, 0x13,
    0x00, 0x00, 0x00, 0x29, 0x69, 0x43, 0x43, 0x50, 0x49, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49,
    0x48, 0x44, 0x52, 0x54, 0x69, 0x54, 0x58, 0x74, 0x60, 0xbc, 0xc0, 0x60, 0x82};

// A real PNG's signature and IHDR, then the header of a 2 GiB iTXt chunk and 64 bytes of it.
std::string png_with_huge_itxt() {
  const std::string png = testing::slurp(testing::kTestData / "pictures" / "rgb8.png");
  std::string cut = png.substr(0, 33);  // signature, IHDR
  cut += std::string("\x7f\xff\xff\xf0iTXt", 8) + std::string(64, 'x');
  return cut;
}

// Each decode in a fresh process (the "threadsafe" death-test style runs the test binary again),
// so that its VmPeak starts at the process's own size: the refusal may not raise it by 64 MiB.
TEST(PictureFuzzRegression, ChunkLengthIsNotAllocatedBeforeItsDataIsRead) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string fuzzer(reinterpret_cast<const char*>(kHugeChunkFromTheFuzzer),
                           sizeof kHugeChunkFromTheFuzzer);
  for (const std::string& bytes : {fuzzer, png_with_huge_itxt()}) {
    EXPECT_EXIT(
        {
          const long before = testing::vm_peak_kib();
          const Result<Picture> r = decode_picture(
              reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "chunk.png");
          const long grown = testing::vm_peak_kib() - before;
          const bool refused = !r.ok() && r.error().message.rfind("chunk.png: ", 0) == 0;
          std::_Exit(refused && before > 0 && grown < 64 * 1024 ? 0 : 1);
        },
        ::testing::ExitedWithCode(0), "");
  }
}

// The same inputs, refused with a message (and no allocation; see above).
TEST(PictureFuzzRegression, HugeChunkIsATruncatedPng) {
  const Result<Picture> r =
      decode_picture(kHugeChunkFromTheFuzzer, sizeof kHugeChunkFromTheFuzzer, "fuzz.png");
  testing::expect_error(r, {"fuzz.png:", "truncated PNG", "133 bytes"});
  const std::string crafted = png_with_huge_itxt();
  testing::expect_error(decode_picture(reinterpret_cast<const std::uint8_t*>(crafted.data()),
                                       crafted.size(), "itxt.png"),
                        {"itxt.png:", "truncated PNG"});
}

}  // namespace picture_fuzz_regression
}  // namespace dcshape
