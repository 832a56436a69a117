// Raster pictures read from PNG and JPEG files: what `dcshape trace` starts from.
//
// Index: Picture · PictureLimits · read_picture / decode_picture · flatten_alpha.
//
// The format is told by the signature bytes (PNG: 89 50 4E 47 0D 0A 1A 0A; JPEG: FF D8 FF), not
// by the file's extension. Samples are the stored values scaled to [0, 1] (value / (2^depth − 1)):
// no gamma (gAMA, sRGB), ICC profile (iCCP, APP2) or sBIT is applied, so a 16-bit sample comes
// back exactly (v / 65535 as a float). PNG is decoded with libpng, JPEG with libjpeg-turbo; no
// message of either library reaches stderr, every problem comes back as an Error that names the
// file ("photo.png: truncated PNG: ...").
//
// Untrusted files: the width and height are checked against PictureLimits from the header,
// before any buffer of pixels is allocated; a JPEG of more than kMaxJpegScans scans is refused
// (progressive files have about 10; thousands of empty scans make decoding quadratic). A JPEG
// warning (libjpeg's "Premature end of JPEG file", "Corrupt JPEG data: ...", after which it
// pads the picture with grey) is an error, as a corrupt or truncated PNG is; PNG warnings (an
// ancillary chunk's bad CRC, a known-bad sRGB profile) are not, the pixels being intact.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dcshape/util/result.h"

namespace dcshape {

/// A raster picture read from a PNG or JPEG file: what the tracer starts from. Pixel (x, y),
/// x ∈ [0, width) to the right, y ∈ [0, height) down from the top row, is at index y·width + x.
/// A default-constructed Picture is empty (0 × 0, no samples).
struct Picture {
  int width = 0;   ///< pixels, ≥ 1 for a picture that was read
  int height = 0;  ///< pixels, ≥ 1 for a picture that was read
  /// width·height·3 floats: R, G, B of each pixel in [0, 1] (stored value / max value, no gamma
  /// or ICC change; grey is repeated in R, G and B; a palette entry's 8-bit colour / 255; CMYK
  /// converted as R = (1 − C)(1 − K) …), rows from the top.
  std::vector<float> rgb;
  /// width·height floats in [0, 1] (0 transparent, 1 opaque, not premultiplied) when the file
  /// has alpha: an RGBA or grey+alpha PNG, a palette PNG with tRNS (entries past its end are
  /// opaque), a grey or RGB PNG with tRNS (0 where the stored colour equals the key exactly, 1
  /// elsewhere). Empty otherwise (every JPEG).
  std::vector<float> alpha;
  std::string format;  ///< "PNG" or "JPEG"
  /// Bits per sample as stored: PNG 1, 2, 4, 8 or 16 (a palette PNG: of its indices); JPEG 8.
  int bit_depth = 8;
  /// The stored colour type. PNG: "grey", "grey+alpha", "palette", "RGB", "RGBA". JPEG: "grey",
  /// "YCbCr" (the usual), "RGB" (Adobe transform 0), "CMYK" (also Adobe's YCCK).
  std::string colour_type;
  /// The EXIF orientation of a JPEG (1–8; 1 without EXIF, for a PNG, or for a value outside
  /// 1–8), already applied to the pixels: width, height and rgb are as the picture is meant to
  /// be seen (5–8 swap the stored width and height).
  int orientation = 1;
};

/// What a file may claim before it is refused. The defaults admit any photo a camera makes.
struct PictureLimits {
  /// width·height above this is refused from the header, before any pixel is decoded or any
  /// buffer of pixels allocated (a 16-byte PNG header can claim 10^10 pixels). Default 64 Mi
  /// pixels (the decoded picture then takes up to 1 GiB: 16 bytes a pixel).
  long long max_pixels = 64LL * 1024 * 1024;
  /// Bytes; read_picture refuses a larger file before reading it. Default 1 GiB.
  std::uintmax_t max_file_bytes = 1ULL << 30;
};

/// The most scans a JPEG may have (libjpeg-turbo's own recommendation, its TJPARAM_SCANLIMIT).
inline constexpr int kMaxJpegScans = 500;

/// Reads a PNG or JPEG, told by its signature bytes (not by the extension). Messages name `path`
/// as given. Refused, with a message naming the file and the problem: a file that cannot be
/// opened or is a folder, one over limits.max_file_bytes (before reading), an empty file, one
/// that is not a PNG or JPEG ("it starts with ..."), a truncated or corrupt one, a width or height
/// of 0, width·height over limits.max_pixels (saying both), and what libpng or libjpeg cannot
/// decode (12-bit JPEG, a JPEG of 2 components, ...).
Result<Picture> read_picture(const std::string& path, const PictureLimits& limits = {});

/// read_picture on `size` bytes at `data` (which may be null when size is 0); `name` is used in
/// messages (a path, or "<memory>"). limits.max_file_bytes is not used.
Result<Picture> decode_picture(const std::uint8_t* data, std::size_t size, const std::string& name,
                               const PictureLimits& limits = {});

/// Composites `picture` over the opaque colour `background` (R, G, B in [0, 1]): each pixel's
/// rgb becomes a·rgb + (1 − a)·background, then alpha is cleared (emptied). Nothing changes when
/// alpha is already empty.
void flatten_alpha(Picture& picture, const std::array<float, 3>& background = {1, 1, 1});

}  // namespace dcshape
