// PNG and JPEG pictures (libpng, libjpeg-turbo) read into a Picture of floats.
//
// Index: messages and limits · PNG (memory reader, callbacks, run_png, png_samples) · JPEG
// (error manager, EXIF orientation, run_jpeg, jpeg_samples) · orientation · read_picture /
// decode_picture · flatten_alpha.
//
// Both libraries report errors by longjmp (libpng from its png_error, libjpeg from our
// error_exit). A longjmp must not skip a C++ destructor, so run_png and run_jpeg, the only
// functions that call into the libraries after setjmp, hold nothing but plain values: every
// buffer lives in the decode state (PngDecode, JpegDecode) their caller owns, which cleans up
// whichever way they return. Messages are copied into fixed char arrays in the callbacks.
#include "dcshape/formats/picture.h"

#include <png.h>

#include <algorithm>
#include <cassert>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <utility>
#include <vector>

// jpeglib.h needs FILE and size_t declared before it (cstdio), jerror.h needs jpeglib.h.
// clang-format off
#include <jpeglib.h>
#include <jerror.h>
// clang-format on

#include "dcshape/formats/atomic_file.h"

namespace dcshape {

namespace {

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr std::uint8_t kJpegSignature[3] = {0xFF, 0xD8, 0xFF};

bool starts_with(const std::uint8_t* data, std::size_t size, const std::uint8_t* sig,
                 std::size_t n) {
  return size >= n && std::memcmp(data, sig, n) == 0;
}

// True when all `size` bytes are the start of `sig` (a file cut inside its signature).
bool is_prefix_of(const std::uint8_t* data, std::size_t size, const std::uint8_t* sig,
                  std::size_t n) {
  return size > 0 && size < n && std::memcmp(data, sig, size) == 0;
}

// The first bytes of a file for a message: `47 49 46 38 39 61 01 00 ("GIF89a..")`.
std::string describe_start(const std::uint8_t* data, std::size_t size) {
  const std::size_t n = std::min<std::size_t>(size, 8);
  std::string hex, text;
  for (std::size_t i = 0; i < n; ++i) {
    char b[4];
    std::snprintf(b, sizeof b, "%s%02x", i ? " " : "", data[i]);
    hex += b;
    text += (data[i] >= 0x20 && data[i] < 0x7F) ? static_cast<char>(data[i]) : '.';
  }
  return hex + " (\"" + text + "\")";
}

Error zero_size(const std::string& name, const char* format, unsigned long long w,
                unsigned long long h) {
  return Error{name + ": the " + format + " has a width or height of 0 (" + std::to_string(w) +
               " × " + std::to_string(h) + " pixels)"};
}

Error too_many_pixels(const std::string& name, const char* format, unsigned long long w,
                      unsigned long long h, const PictureLimits& limits) {
  return Error{name + ": the " + format + " is " + std::to_string(w) + " × " + std::to_string(h) +
               " = " + std::to_string(w * h) + " pixels, more than the limit of " +
               std::to_string(limits.max_pixels) + " pixels (refused from its header)"};
}

// Both < 2^32, so w·h fits in 64 bits.
bool over_limit(unsigned long long w, unsigned long long h, const PictureLimits& limits) {
  return limits.max_pixels < 0 || w * h > static_cast<unsigned long long>(limits.max_pixels);
}

// `v / max` for every v in [0, max]: the sample values of one bit depth.
std::vector<float> sample_scale(unsigned max) {
  std::vector<float> table(max + 1);
  for (unsigned v = 0; v <= max; ++v) table[v] = static_cast<float>(v) / static_cast<float>(max);
  return table;
}

// ---------------------------------------------------------------------------------------------
// PNG

struct PngInput {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t at = 0;
  bool past_end = false;  ///< libpng asked for bytes beyond the end: the file is truncated
};

enum class Stop { kNone, kLibrary, kZeroSize, kTooLarge, kNoMemory, kUnsupported };

// Everything a PNG decode owns; run_png fills it and may leave through a longjmp.
struct PngDecode {
  PngInput in;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = {};
  Stop stop = Stop::kNone;
  png_uint_32 width = 0, height = 0;
  int depth = 0, colour_type = 0;
  std::size_t rowbytes = 0;
  std::vector<png_byte> pixels;  ///< height rows of rowbytes: samples unpacked to ≥ 1 byte each
  std::vector<png_bytep> rows;
  png_color palette[256] = {};
  int palette_size = 0;
  png_byte palette_alpha[256] = {};
  int trns_count = 0;  ///< palette entries with an alpha in tRNS
  bool has_key = false;
  png_color_16 key = {};  ///< grey/RGB tRNS: the transparent colour, raw samples

  ~PngDecode() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

void png_on_error(png_structp png, png_const_charp message) {
  auto* st = static_cast<PngDecode*>(png_get_error_ptr(png));
  std::snprintf(st->message, sizeof st->message, "%s", message ? message : "unknown error");
  st->stop = Stop::kLibrary;
  png_longjmp(png, 1);
}

// Warnings (a bad ancillary chunk, a known-bad sRGB profile, …) leave the pixels intact: ignored,
// and never printed.
void png_on_warning(png_structp, png_const_charp) {}

void png_read_bytes(png_structp png, png_bytep out, std::size_t n) {
  auto* in = static_cast<PngInput*>(png_get_io_ptr(png));
  if (n > in->size - in->at) {
    in->past_end = true;
    png_error(png, "the data ends early");
  }
  std::memcpy(out, in->data + in->at, n);
  in->at += n;
}

// Decodes st.in into st.pixels. Only plain values are local here: see the file comment.
void run_png(PngDecode& st, const PictureLimits& limits) {
  st.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &st, png_on_error, png_on_warning);
  if (!st.png) {
    st.stop = Stop::kNoMemory;
    return;
  }
  st.info = png_create_info_struct(st.png);
  if (!st.info) {
    st.stop = Stop::kNoMemory;
    return;
  }
  if (setjmp(png_jmpbuf(st.png))) return;  // st.stop and st.message say why

  // libpng's own size limits (10^6 a side) would refuse what max_pixels admits (a 2·10^6 × 1
  // strip) with a less helpful message; max_pixels is checked below instead.
  png_set_user_limits(st.png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_set_benign_errors(st.png, 1);
  // Every chunk but IHDR, PLTE, tRNS, IDAT and IEND is skipped, read through a fixed buffer:
  // libpng would allocate a text, ICC or unknown chunk's declared length before reading it (its
  // check of that length is a benign error, only a warning when reading), so a 100-byte file
  // claiming a 1 GiB iTXt would cost a 1 GiB allocation. None of those chunks changes the
  // samples as this reader returns them.
  png_set_keep_unknown_chunks(st.png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
  png_set_read_fn(st.png, &st.in, png_read_bytes);
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  // The fuzz build (fuzz/CMakeLists.txt) only: mutated bytes would nearly all fail a CRC or
  // Adler-32 check, and the pixel code behind it would never be reached (as libpng's own fuzzer).
  png_set_crc_action(st.png, PNG_CRC_QUIET_USE, PNG_CRC_QUIET_USE);
  png_set_option(st.png, PNG_IGNORE_ADLER32, PNG_OPTION_ON);
#endif
  png_read_info(st.png, st.info);

  int interlace = 0;
  png_get_IHDR(st.png, st.info, &st.width, &st.height, &st.depth, &st.colour_type, &interlace,
               nullptr, nullptr);
  if (st.width == 0 || st.height == 0) {
    st.stop = Stop::kZeroSize;
    return;
  }
  if (over_limit(st.width, st.height, limits)) {
    st.stop = Stop::kTooLarge;
    return;
  }
  if (st.colour_type == PNG_COLOR_TYPE_PALETTE) {
    png_colorp palette = nullptr;
    int n = 0;
    if (png_get_PLTE(st.png, st.info, &palette, &n) & PNG_INFO_PLTE) {
      st.palette_size = std::clamp(n, 0, 256);
      std::memcpy(st.palette, palette, sizeof(png_color) * st.palette_size);
    }
  }
  png_bytep trans_alpha = nullptr;
  int trans_count = 0;
  png_color_16p trans_colour = nullptr;
  if (png_get_tRNS(st.png, st.info, &trans_alpha, &trans_count, &trans_colour) & PNG_INFO_tRNS) {
    if (st.colour_type == PNG_COLOR_TYPE_PALETTE && trans_alpha) {
      st.trns_count = std::clamp(trans_count, 0, 256);
      std::memcpy(st.palette_alpha, trans_alpha, st.trns_count);
    } else if (trans_colour) {
      st.has_key = true;
      st.key = *trans_colour;
    }
  }

  // Samples as stored: sub-byte samples unpacked to a byte each (not scaled), 16-bit ones kept
  // big-endian; palette, tRNS and gamma left to png_samples (none of libpng's expansions).
  if (st.depth < 8) png_set_packing(st.png);
  png_set_interlace_handling(st.png);
  png_read_update_info(st.png, st.info);
  st.rowbytes = png_get_rowbytes(st.png, st.info);
  const int channels = png_get_channels(st.png, st.info);
  if (st.rowbytes != std::size_t(st.width) * channels * (st.depth == 16 ? 2 : 1)) {
    st.stop = Stop::kUnsupported;
    return;
  }
  try {
    st.pixels.resize(st.rowbytes * st.height);
    st.rows.resize(st.height);
  } catch (const std::bad_alloc&) {
    st.stop = Stop::kNoMemory;
    return;
  }
  for (png_uint_32 y = 0; y < st.height; ++y) st.rows[y] = st.pixels.data() + y * st.rowbytes;
  png_read_image(st.png, st.rows.data());
  png_read_end(st.png, nullptr);  // to IEND: a file cut after its pixel data is still truncated
}

const char* png_colour_name(int colour_type) {
  switch (colour_type) {
    case PNG_COLOR_TYPE_GRAY:
      return "grey";
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "grey+alpha";
    case PNG_COLOR_TYPE_PALETTE:
      return "palette";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    default:
      return "RGBA";
  }
}

// st's samples as floats in `out`; an Error for a palette index past the palette.
Status png_samples(const PngDecode& st, const std::string& name, Picture& out) {
  const std::size_t w = st.width, h = st.height;
  const bool wide = st.depth == 16;
  const int channels = png_get_channels(st.png, st.info);
  const std::vector<float> scale =
      sample_scale(st.colour_type == PNG_COLOR_TYPE_PALETTE ? 255u : (1u << st.depth) - 1u);
  const bool has_alpha =
      st.colour_type == PNG_COLOR_TYPE_GRAY_ALPHA || st.colour_type == PNG_COLOR_TYPE_RGB_ALPHA ||
      (st.colour_type == PNG_COLOR_TYPE_PALETTE && st.trns_count > 0) || st.has_key;
  out.rgb.assign(w * h * 3, 0.0f);
  if (has_alpha) out.alpha.assign(w * h, 1.0f);

  for (std::size_t y = 0; y < h; ++y) {
    const png_byte* row = st.pixels.data() + y * st.rowbytes;
    for (std::size_t x = 0; x < w; ++x) {
      unsigned s[4] = {0, 0, 0, 0};
      for (int c = 0; c < channels; ++c) {
        const std::size_t k = x * channels + c;
        s[c] = wide ? (unsigned(row[2 * k]) << 8) | row[2 * k + 1] : row[k];
      }
      float* rgb = &out.rgb[(y * w + x) * 3];
      float* alpha = has_alpha ? &out.alpha[y * w + x] : nullptr;
      switch (st.colour_type) {
        case PNG_COLOR_TYPE_GRAY:
          rgb[0] = rgb[1] = rgb[2] = scale[s[0]];
          if (st.has_key && s[0] == st.key.gray) *alpha = 0.0f;
          break;
        case PNG_COLOR_TYPE_GRAY_ALPHA:
          rgb[0] = rgb[1] = rgb[2] = scale[s[0]];
          *alpha = scale[s[1]];
          break;
        case PNG_COLOR_TYPE_PALETTE: {
          if (int(s[0]) >= st.palette_size) {
            return Error{name + ": corrupt PNG: pixel (" + std::to_string(x) + ", " +
                         std::to_string(y) + ") has palette index " + std::to_string(s[0]) +
                         ", past the palette's " + std::to_string(st.palette_size) + " entries"};
          }
          const png_color& e = st.palette[s[0]];
          rgb[0] = scale[e.red];
          rgb[1] = scale[e.green];
          rgb[2] = scale[e.blue];
          if (alpha && int(s[0]) < st.trns_count) *alpha = scale[st.palette_alpha[s[0]]];
          break;
        }
        case PNG_COLOR_TYPE_RGB:
          for (int c = 0; c < 3; ++c) rgb[c] = scale[s[c]];
          if (st.has_key && s[0] == st.key.red && s[1] == st.key.green && s[2] == st.key.blue)
            *alpha = 0.0f;
          break;
        default:  // RGBA
          for (int c = 0; c < 3; ++c) rgb[c] = scale[s[c]];
          *alpha = scale[s[3]];
          break;
      }
    }
  }
  return Status::success();
}

// The width and height of IHDR, read before libpng starts (it allocates nothing per pixel until
// png_read_update_info, but its message for a zero width is only "Invalid IHDR data").
Status check_png_header(const std::uint8_t* data, std::size_t size, const std::string& name,
                        const PictureLimits& limits) {
  if (size < 24 || std::memcmp(data + 12, "IHDR", 4) != 0) return Status::success();
  auto be32 = [&](std::size_t at) {
    return (unsigned long long)data[at] << 24 | (unsigned long long)data[at + 1] << 16 |
           (unsigned long long)data[at + 2] << 8 | data[at + 3];
  };
  const unsigned long long w = be32(16), h = be32(20);
  if (w == 0 || h == 0) return zero_size(name, "PNG", w, h);
  if (over_limit(w, h, limits)) return too_many_pixels(name, "PNG", w, h, limits);
  return Status::success();
}

Result<Picture> decode_png(const std::uint8_t* data, std::size_t size, const std::string& name,
                           const PictureLimits& limits) {
  if (Status s = check_png_header(data, size, name, limits); !s) return s.error();
  PngDecode st;
  st.in.data = data;
  st.in.size = size;
  run_png(st, limits);
  switch (st.stop) {
    case Stop::kNone:
      break;
    case Stop::kLibrary:
      if (st.in.past_end) {
        return Error{name + ": truncated PNG: the file ends before the picture does (" +
                     std::to_string(size) + " bytes)"};
      }
      return Error{name + ": corrupt PNG: libpng says \"" + st.message + "\""};
    case Stop::kZeroSize:
      return zero_size(name, "PNG", st.width, st.height);
    case Stop::kTooLarge:
      return too_many_pixels(name, "PNG", st.width, st.height, limits);
    case Stop::kNoMemory:
      return Error{name + ": not enough memory to decode the PNG (" + std::to_string(st.width) +
                   " × " + std::to_string(st.height) + " pixels)"};
    case Stop::kUnsupported:
      return Error{name + ": unsupported PNG: an unexpected row layout (bit depth " +
                   std::to_string(st.depth) + ", colour type " + std::to_string(st.colour_type) +
                   ")"};
  }
  Picture out;
  out.width = static_cast<int>(st.width);
  out.height = static_cast<int>(st.height);
  out.format = "PNG";
  out.bit_depth = st.depth;
  out.colour_type = png_colour_name(st.colour_type);
  if (Status s = png_samples(st, name, out); !s) return s.error();
  return out;
}

// ---------------------------------------------------------------------------------------------
// JPEG

// libjpeg's error manager, extended with where to jump and what was said.
struct JpegErrors {
  jpeg_error_mgr pub{};
  std::jmp_buf jump{};
  char message[JMSG_LENGTH_MAX] = {};
  int code = 0;
  bool warning = false;
  bool too_many_scans = false;
};

struct JpegProgress {
  jpeg_progress_mgr pub{};
  JpegErrors* errors = nullptr;
};

// Everything a JPEG decode owns; run_jpeg fills it and may leave through a longjmp.
struct JpegDecode {
  jpeg_decompress_struct cinfo{};
  bool created = false;
  JpegErrors errors;
  JpegProgress progress;
  Stop stop = Stop::kNone;
  J_COLOR_SPACE space = JCS_UNKNOWN;  ///< as stored
  int components = 0;                 ///< of the output: 1 grey, 3 RGB, 4 CMYK
  bool adobe = false;                 ///< an APP14 "Adobe" marker: CMYK is stored inverted
  int orientation = 1;
  unsigned width = 0, height = 0;
  std::vector<JSAMPLE> pixels;  ///< height rows of width·components samples

  ~JpegDecode() {
    if (created) jpeg_destroy_decompress(&cinfo);
  }
};

[[noreturn]] void jpeg_stop(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  e->code = cinfo->err->msg_code;
  std::longjmp(e->jump, 1);
}

void jpeg_on_error(j_common_ptr cinfo) { jpeg_stop(cinfo); }

// A warning is an error here: after "Premature end of JPEG file" or "Corrupt JPEG data" libjpeg
// carries on and fills the rest of the picture with grey. Trace messages (level > 0) are dropped.
void jpeg_on_message(j_common_ptr cinfo, int level) {
  if (level >= 0) return;
  reinterpret_cast<JpegErrors*>(cinfo->err)->warning = true;
  jpeg_stop(cinfo);
}

void jpeg_on_output(j_common_ptr) {}  // libjpeg's default prints to stderr

void jpeg_on_progress(j_common_ptr cinfo) {
  auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (d->input_scan_number <= kMaxJpegScans) return;
  auto* e = reinterpret_cast<JpegErrors*>(cinfo->err);
  e->too_many_scans = true;
  std::longjmp(e->jump, 1);
}

// EXIF: the orientation (tag 0x0112, a SHORT in IFD0) of a TIFF structure of `n` bytes; 1 when
// there is none or the structure is malformed (every offset is checked against n).
int tiff_orientation(const std::uint8_t* t, std::size_t n) {
  if (n < 8) return 1;
  bool little;
  if (t[0] == 'I' && t[1] == 'I') {
    little = true;
  } else if (t[0] == 'M' && t[1] == 'M') {
    little = false;
  } else {
    return 1;
  }
  auto u16 = [&](std::size_t at) {
    return little ? unsigned(t[at]) | unsigned(t[at + 1]) << 8
                  : unsigned(t[at]) << 8 | unsigned(t[at + 1]);
  };
  auto u32 = [&](std::size_t at) {
    return little ? u16(at) | std::size_t(u16(at + 2)) << 16
                  : std::size_t(u16(at)) << 16 | u16(at + 2);
  };
  if (u16(2) != 42) return 1;
  const std::size_t ifd = u32(4);
  if (ifd < 8 || ifd > n - 2) return 1;
  const unsigned count = u16(ifd);
  for (unsigned i = 0; i < count; ++i) {
    const std::size_t e = ifd + 2 + 12 * std::size_t(i);
    if (e + 12 > n) break;
    if (u16(e) != 0x0112) continue;
    if (u16(e + 2) != 3 || u32(e + 4) < 1) return 1;  // SHORT, at least one value
    const unsigned v = u16(e + 8);
    return v >= 1 && v <= 8 ? int(v) : 1;
  }
  return 1;
}

// The orientation of the first APP1 "Exif\0\0" segment, 1 without one.
int exif_orientation(jpeg_saved_marker_ptr marker) {
  for (; marker; marker = marker->next) {
    if (marker->marker != JPEG_APP0 + 1 || marker->data_length < 6 ||
        std::memcmp(marker->data, "Exif\0\0", 6) != 0) {
      continue;
    }
    return tiff_orientation(marker->data + 6, marker->data_length - 6);
  }
  return 1;
}

// Decodes `size` bytes at `data` into st.pixels. Only plain values are local here: see the file
// comment.
void run_jpeg(JpegDecode& st, const std::uint8_t* data, std::size_t size,
              const PictureLimits& limits) {
  jpeg_decompress_struct& cinfo = st.cinfo;
  cinfo.err = jpeg_std_error(&st.errors.pub);
  st.errors.pub.error_exit = jpeg_on_error;
  st.errors.pub.emit_message = jpeg_on_message;
  st.errors.pub.output_message = jpeg_on_output;
  if (setjmp(st.errors.jump)) {
    st.stop = Stop::kLibrary;
    return;
  }
  st.created = true;  // safe to destroy even if creating fails half-way (cinfo.mem stays null)
  jpeg_create_decompress(&cinfo);
  st.progress.pub.progress_monitor = jpeg_on_progress;
  st.progress.errors = &st.errors;
  cinfo.progress = &st.progress.pub;
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xFFFF);
  jpeg_read_header(&cinfo, TRUE);

  st.width = cinfo.image_width;
  st.height = cinfo.image_height;
  if (st.width == 0 || st.height == 0) {
    st.stop = Stop::kZeroSize;
    return;
  }
  if (over_limit(st.width, st.height, limits)) {
    st.stop = Stop::kTooLarge;
    return;
  }
  st.space = cinfo.jpeg_color_space;
  switch (st.space) {
    case JCS_GRAYSCALE:
      cinfo.out_color_space = JCS_GRAYSCALE;
      break;
    case JCS_YCbCr:
    case JCS_RGB:
      cinfo.out_color_space = JCS_RGB;
      break;
    case JCS_CMYK:
    case JCS_YCCK:
      cinfo.out_color_space = JCS_CMYK;
      break;
    default:
      st.stop = Stop::kUnsupported;
      return;
  }
  st.adobe = cinfo.saw_Adobe_marker;
  st.orientation = exif_orientation(cinfo.marker_list);

  jpeg_start_decompress(&cinfo);
  st.components = cinfo.output_components;
  if (cinfo.output_width != st.width || cinfo.output_height != st.height ||
      (st.components != 1 && st.components != 3 && st.components != 4)) {
    st.stop = Stop::kUnsupported;
    return;
  }
  const std::size_t stride = std::size_t(st.width) * st.components;
  try {
    st.pixels.resize(stride * st.height);
  } catch (const std::bad_alloc&) {
    st.stop = Stop::kNoMemory;
    return;
  }
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = st.pixels.data() + std::size_t(cinfo.output_scanline) * stride;
    if (jpeg_read_scanlines(&cinfo, &row, 1) != 1) {
      std::snprintf(st.errors.message, sizeof st.errors.message, "no scanline was decoded");
      st.stop = Stop::kLibrary;
      return;
    }
  }
  jpeg_finish_decompress(&cinfo);  // to EOI: a file cut after its last scan is still truncated
}

const char* jpeg_colour_name(J_COLOR_SPACE space) {
  switch (space) {
    case JCS_GRAYSCALE:
      return "grey";
    case JCS_RGB:
      return "RGB";
    case JCS_YCbCr:
      return "YCbCr";
    default:
      return "CMYK";
  }
}

// st's samples as RGB floats. CMYK: R = (1 − C)(1 − K), G = (1 − M)(1 − K), B = (1 − Y)(1 − K);
// an Adobe file stores 1 − ink (and libjpeg turns YCCK into such CMYK), so there R = C'·K'.
void jpeg_samples(const JpegDecode& st, Picture& out) {
  const std::size_t n = std::size_t(st.width) * st.height;
  const std::vector<float> scale = sample_scale(255);
  out.rgb.resize(n * 3);
  for (std::size_t i = 0; i < n; ++i) {
    const JSAMPLE* s = &st.pixels[i * st.components];
    float* rgb = &out.rgb[i * 3];
    if (st.components == 1) {
      rgb[0] = rgb[1] = rgb[2] = scale[s[0]];
    } else if (st.components == 3) {
      for (int c = 0; c < 3; ++c) rgb[c] = scale[s[c]];
    } else {
      for (int c = 0; c < 3; ++c) {
        const float ink_free = st.adobe ? scale[s[c]] : 1.0f - scale[s[c]];
        const float key_free = st.adobe ? scale[s[3]] : 1.0f - scale[s[3]];
        rgb[c] = ink_free * key_free;
      }
    }
  }
}

Result<Picture> decode_jpeg(const std::uint8_t* data, std::size_t size, const std::string& name,
                            const PictureLimits& limits) {
  JpegDecode st;
  run_jpeg(st, data, size, limits);
  switch (st.stop) {
    case Stop::kNone:
      break;
    case Stop::kLibrary:
      if (st.errors.too_many_scans) {
        return Error{name + ": unsupported JPEG: more than " + std::to_string(kMaxJpegScans) +
                     " scans"};
      }
      if (st.errors.code == JWRN_JPEG_EOF) {
        return Error{name + ": truncated JPEG: the file ends before the picture does (" +
                     std::to_string(size) + " bytes)"};
      }
      if (st.errors.code == JERR_EMPTY_IMAGE) return zero_size(name, "JPEG", st.width, st.height);
      return Error{name +
                   (st.errors.warning ? ": corrupt JPEG: libjpeg says \""
                                      : ": corrupt or unsupported JPEG: libjpeg says \"") +
                   st.errors.message + "\""};
    case Stop::kZeroSize:
      return zero_size(name, "JPEG", st.width, st.height);
    case Stop::kTooLarge:
      return too_many_pixels(name, "JPEG", st.width, st.height, limits);
    case Stop::kNoMemory:
      return Error{name + ": not enough memory to decode the JPEG (" + std::to_string(st.width) +
                   " × " + std::to_string(st.height) + " pixels)"};
    case Stop::kUnsupported:
      return Error{name + ": unsupported JPEG: " + std::to_string(st.cinfo.num_components) +
                   " colour components, not grey, YCbCr, RGB or CMYK"};
  }
  Picture out;
  out.width = static_cast<int>(st.width);
  out.height = static_cast<int>(st.height);
  out.format = "JPEG";
  out.bit_depth = st.cinfo.data_precision;
  out.colour_type = jpeg_colour_name(st.space);
  jpeg_samples(st, out);
  out.orientation = st.orientation;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Orientation

// `p` as EXIF orientation `o` says it is meant to be seen. Output pixel (x, y) of the W' × H'
// result comes from stored pixel (sx, sy) of the W × H picture:
//   1 (x, y)  2 (W−1−x, y)  3 (W−1−x, H−1−y)  4 (x, H−1−y)                        W' = W
//   5 (y, x)  6 (y, H−1−x)  7 (W−1−y, H−1−x)  8 (W−1−y, x)                        W' = H
// (2 mirrors left–right, 3 turns by 180°, 4 mirrors top–bottom, 5 transposes, 6 turns 90°
// clockwise, 7 transposes across the other diagonal, 8 turns 90° anticlockwise.)
void apply_orientation(Picture& p, int o) {
  if (o <= 1 || o > 8) return;
  const std::size_t w = p.width, h = p.height;
  const bool swap = o >= 5;
  const std::size_t ow = swap ? h : w, oh = swap ? w : h;
  std::vector<float> rgb(p.rgb.size());
  for (std::size_t y = 0; y < oh; ++y) {
    for (std::size_t x = 0; x < ow; ++x) {
      std::size_t sx = x, sy = y;
      switch (o) {
        case 2:
          sx = w - 1 - x;
          break;
        case 3:
          sx = w - 1 - x, sy = h - 1 - y;
          break;
        case 4:
          sy = h - 1 - y;
          break;
        case 5:
          sx = y, sy = x;
          break;
        case 6:
          sx = y, sy = h - 1 - x;
          break;
        case 7:
          sx = w - 1 - y, sy = h - 1 - x;
          break;
        case 8:
          sx = w - 1 - y, sy = x;
          break;
      }
      const float* from = &p.rgb[(sy * w + sx) * 3];
      std::copy(from, from + 3, &rgb[(y * ow + x) * 3]);
    }
  }
  p.rgb = std::move(rgb);
  p.width = static_cast<int>(ow);
  p.height = static_cast<int>(oh);
}

}  // namespace

Result<Picture> decode_picture(const std::uint8_t* data, std::size_t size, const std::string& name,
                               const PictureLimits& limits) {
  if (size == 0) return Error{name + ": the file is empty (expected a PNG or JPEG picture)"};
  assert(data != nullptr);
  if (starts_with(data, size, kPngSignature, 8)) return decode_png(data, size, name, limits);
  if (starts_with(data, size, kJpegSignature, 3)) {
    Result<Picture> r = decode_jpeg(data, size, name, limits);
    if (r) apply_orientation(*r, r->orientation);
    return r;
  }
  if (is_prefix_of(data, size, kPngSignature, 8)) {
    return Error{name + ": truncated PNG: the file ends inside its signature (" +
                 std::to_string(size) + " bytes)"};
  }
  if (is_prefix_of(data, size, kJpegSignature, 3)) {
    return Error{name + ": truncated JPEG: the file ends inside its signature (" +
                 std::to_string(size) + " bytes)"};
  }
  return Error{name + ": the file is not a PNG or JPEG picture (it starts with " +
               describe_start(data, size) + ")"};
}

Result<Picture> read_picture(const std::string& path, const PictureLimits& limits) {
  const std::size_t max_bytes =
      static_cast<std::size_t>(std::min<std::uintmax_t>(limits.max_file_bytes, SIZE_MAX - 1));
  Result<std::string> bytes = read_file(path, max_bytes);
  if (!bytes) return bytes.error();
  return decode_picture(reinterpret_cast<const std::uint8_t*>(bytes->data()), bytes->size(), path,
                        limits);
}

void flatten_alpha(Picture& picture, const std::array<float, 3>& background) {
  if (picture.alpha.empty()) return;
  assert(picture.rgb.size() == picture.alpha.size() * 3);
  for (std::size_t i = 0; i < picture.alpha.size(); ++i) {
    const float a = picture.alpha[i];
    for (int c = 0; c < 3; ++c) {
      float& v = picture.rgb[i * 3 + c];
      v = a * v + (1.0f - a) * background[c];
    }
  }
  picture.alpha.clear();
  picture.alpha.shrink_to_fit();
}

}  // namespace dcshape
