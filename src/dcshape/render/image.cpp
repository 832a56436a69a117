#include "dcshape/render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>

#include "dcshape/formats/atomic_file.h"

namespace dcshape {

void to_rgb8_into(const Image& image, std::vector<std::uint8_t>& out, ThreadPool* pool) {
  const std::size_t n = std::size_t(image.width) * image.height * 3;
  if (out.size() != n) assign_big(out, n, std::uint8_t(0), pool);
  const int C = image.channels;
  auto rows = [&](std::int64_t y0, std::int64_t y1) {
    for (std::size_t i = std::size_t(y0) * image.width; i < std::size_t(y1) * image.width; ++i)
      for (int c = 0; c < 3; ++c) {
        const float f = image.data[i * C + c];
        const float v = f > 0.0f ? std::min(f, 1.0f) : 0.0f;  // NaN → 0
        out[i * 3 + c] = static_cast<std::uint8_t>(v * 255.0f + 0.5f);  // round half up
      }
  };
  if (pool != nullptr)
    pool->parallel_for(image.height, rows, 64);
  else
    rows(0, image.height);
}

Image8 to_rgb8(const Image& image, ThreadPool* pool) {
  Image8 out;
  out.width = image.width;
  out.height = image.height;
  out.channels = 3;
  to_rgb8_into(image, out.data, pool);
  return out;
}

namespace {

struct PngReadState {
  const std::string* bytes;
  std::size_t offset;
};

void png_read_from(png_structp png, png_bytep data, png_size_t length) {
  auto* s = static_cast<PngReadState*>(png_get_io_ptr(png));
  if (s->offset + length > s->bytes->size()) png_error(png, "truncated PNG data");
  std::memcpy(data, s->bytes->data() + s->offset, length);
  s->offset += length;
}

}  // namespace

Status write_png(const Image8& image, const std::string& path, ThreadPool* pool) {
  Result<std::string> bytes = encode_png(image, pool);
  if (!bytes) return Error{path + ": " + bytes.error().message};
  return write_file_atomically(path, *bytes);
}

Result<Image8> read_png(const std::string& path) {
  Result<std::string> bytes = read_file(path, std::size_t(1) << 28);
  if (!bytes) return bytes.error();
  if (bytes->size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes->data()), 0, 8))
    return Error{path + ": not a PNG file"};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    return Error{"libpng could not be initialized"};
  }
  Image8 img;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return Error{path + ": corrupt PNG"};
  }
  PngReadState state{&*bytes, 0};
  png_set_read_fn(png, &state, png_read_from);
  png_read_info(png, info);
  png_set_strip_16(png);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.channels = 3;
  if (png_get_rowbytes(png, info) != std::size_t(img.width) * 3) png_error(png, "unexpected layout");
  img.data.resize(std::size_t(img.width) * img.height * 3);
  std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y) rows[y] = img.data.data() + std::size_t(y) * img.width * 3;
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

double psnr_rgb(const Image8& a, const Image8& b) {
  if (a.width != b.width || a.height != b.height) return std::numeric_limits<double>::quiet_NaN();
  double se = 0.0;
  const std::size_t n = std::size_t(a.width) * a.height;
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.data[i * a.channels + c]) - double(b.data[i * b.channels + c]);
      se += d * d;
    }
  if (se == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = se / double(n * 3);
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace dcshape
