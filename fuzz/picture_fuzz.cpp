// libFuzzer target: the picture reader (decode_picture: PNG through libpng, JPEG through
// libjpeg-turbo, and the EXIF orientation). Whatever the bytes, reading returns a picture or an
// error that names the file, never prints (libpng's and libjpeg's messages are caught) and keeps
// memory bounded (a header's size is checked before any pixel buffer is allocated). A picture
// that was read has the documented shape, every sample in [0, 1], a known format, depth, colour
// type and orientation; flatten_alpha keeps samples in [0, 1]; reading again gives the same.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dcshape/formats/picture.h"
#include "fuzz_check.h"

namespace {

using namespace dcshape;

bool in_unit_range(const std::vector<float>& values) {
  for (float v : values) {
    if (!(v >= 0.0f && v <= 1.0f)) return false;  // NaN fails too
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // 4 Mi pixels: the largest picture of any input takes under 150 MB while it is decoded.
  PictureLimits limits;
  limits.max_pixels = 4LL * 1024 * 1024;
  const Result<Picture> r = decode_picture(data, size, "fuzz.pic", limits);
  if (!r) {
    fuzz::check_message(r.error(), "fuzz.pic");
    return 0;
  }
  const Picture& p = *r;
  const std::size_t n = std::size_t(p.width) * std::size_t(p.height);
  DCSHAPE_FUZZ_CHECK(p.width >= 1 && p.height >= 1, "an empty picture was read");
  DCSHAPE_FUZZ_CHECK(static_cast<long long>(n) <= limits.max_pixels, "over the pixel limit");
  DCSHAPE_FUZZ_CHECK(p.rgb.size() == n * 3, "rgb is not width·height·3");
  DCSHAPE_FUZZ_CHECK(p.alpha.empty() || p.alpha.size() == n, "alpha is not width·height");
  DCSHAPE_FUZZ_CHECK(in_unit_range(p.rgb), "an rgb sample outside [0, 1]");
  DCSHAPE_FUZZ_CHECK(in_unit_range(p.alpha), "an alpha sample outside [0, 1]");
  DCSHAPE_FUZZ_CHECK(p.orientation >= 1 && p.orientation <= 8, "orientation outside 1–8");
  if (p.format == "PNG") {
    DCSHAPE_FUZZ_CHECK(data[0] == 0x89, "a PNG without the PNG signature");
    DCSHAPE_FUZZ_CHECK(p.bit_depth == 1 || p.bit_depth == 2 || p.bit_depth == 4 ||
                           p.bit_depth == 8 || p.bit_depth == 16,
                       "PNG bit depth " + std::to_string(p.bit_depth));
    DCSHAPE_FUZZ_CHECK(p.colour_type == "grey" || p.colour_type == "grey+alpha" ||
                           p.colour_type == "palette" || p.colour_type == "RGB" ||
                           p.colour_type == "RGBA",
                       "PNG colour type " + p.colour_type);
    DCSHAPE_FUZZ_CHECK(p.orientation == 1, "a PNG with an orientation");
    DCSHAPE_FUZZ_CHECK(
        p.colour_type == "grey+alpha" || p.colour_type == "RGBA" ? !p.alpha.empty() : true,
        "an alpha channel lost");
  } else {
    DCSHAPE_FUZZ_CHECK(p.format == "JPEG", "format " + p.format);
    DCSHAPE_FUZZ_CHECK(data[0] == 0xFF, "a JPEG without SOI");
    DCSHAPE_FUZZ_CHECK(p.bit_depth == 8, "JPEG bit depth " + std::to_string(p.bit_depth));
    DCSHAPE_FUZZ_CHECK(p.colour_type == "grey" || p.colour_type == "YCbCr" ||
                           p.colour_type == "RGB" || p.colour_type == "CMYK",
                       "JPEG colour type " + p.colour_type);
    DCSHAPE_FUZZ_CHECK(p.alpha.empty(), "a JPEG with alpha");
  }

  Picture flat = p;
  flatten_alpha(flat, {0.25f, 0.5f, 1.0f});
  DCSHAPE_FUZZ_CHECK(flat.alpha.empty(), "flatten_alpha left alpha");
  DCSHAPE_FUZZ_CHECK(in_unit_range(flat.rgb), "a flattened sample outside [0, 1]");
  if (p.alpha.empty())
    DCSHAPE_FUZZ_CHECK(flat.rgb == p.rgb, "flatten_alpha changed an opaque picture");

  // Decoding is deterministic (no state survives a call). Small pictures only: the check costs
  // a second decode.
  if (n <= 4096) {
    const Result<Picture> again = decode_picture(data, size, "again.pic", limits);
    DCSHAPE_FUZZ_CHECK(again.ok(), again.ok() ? std::string() : again.error().message);
    DCSHAPE_FUZZ_CHECK(again->rgb == p.rgb && again->alpha == p.alpha && again->width == p.width &&
                           again->height == p.height,
                       "a second decode differs");
  }
  return 0;
}
