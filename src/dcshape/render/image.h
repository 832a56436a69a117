// Image: a float raster with interleaved channels, and PNG input/output.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dcshape/util/big_buffer.h"
#include "dcshape/util/result.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// A rectangle of an image's pixels: columns x … x + width − 1, rows y … y + height − 1.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

/// width × height pixels, `channels` floats each, row-major from the top-left pixel.
/// Colour values are in [0, 1].
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> data;  ///< width·height·channels

  Image() = default;
  /// All zero; large images are first touched by `pool`'s threads (big_buffer.h).
  Image(int w, int h, int c, ThreadPool* pool = nullptr) : width(w), height(h), channels(c) {
    assign_big(data, std::size_t(w) * h * c, 0.0f, pool);
  }
  float* pixel(int x, int y) { return &data[(std::size_t(y) * width + x) * channels]; }
  const float* pixel(int x, int y) const { return &data[(std::size_t(y) * width + x) * channels]; }
};

/// 8-bit RGB(A) pixels as read from or written to a PNG.
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 0;           ///< 3 (RGB) or 4 (RGBA)
  std::vector<std::uint8_t> data;
};

/// Rounds an RGB(A) float image (values clamped to [0, 1]) to 8 bits; keeps the first 3 channels.
/// Rows in parallel on `pool` when given.
Image8 to_rgb8(const Image& image, ThreadPool* pool = nullptr);
/// The same pixels into `out` (width · height · 3 bytes, RGB rows), reusing its storage when
/// the size is unchanged: what a live view uploads every frame.
void to_rgb8_into(const Image& image, std::vector<std::uint8_t>& out, ThreadPool* pool = nullptr);

/// PNG bytes of an 8-bit RGB or RGBA image: "up" filter, zlib level 3, compressed in one strip
/// of rows per thread of `pool` (png_encode.cpp; any reader decodes it the same).
Result<std::string> encode_png(const Image8& image, ThreadPool* pool = nullptr);
/// Encodes and writes atomically.
Status write_png(const Image8& image, const std::string& path, ThreadPool* pool = nullptr);
/// Reads a PNG as 8-bit RGB (alpha, palette, grey and 16-bit are converted).
Result<Image8> read_png(const std::string& path);

/// Peak signal-to-noise ratio in dB of two RGB images of equal size over the R, G, B channels.
/// Returns +inf for identical images.
double psnr_rgb(const Image8& a, const Image8& b);

}  // namespace dcshape
