// Index: rendering band by band · reading a part's rows · assembling the parts.
#include "dcshape/render/tiled_render.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <limits>
#include <cstring>
#include <memory>

#include "dcshape/render/png_stream.h"

namespace dcshape {

namespace {

// Tiles of at least 16 pixels, and bands [band_begin, band_end) of an image `height` rows high.
Status check_bands(int height, int tile, int band_begin, int band_end) {
  if (tile < 16) return Error{"tiles must be at least 16 pixels wide (got " + std::to_string(tile) + ")"};
  const int bands = tile_band_count(height, tile);
  if (band_begin < 0 || band_end > bands || band_begin >= band_end)
    return Error{"no bands " + std::to_string(band_begin) + "…" + std::to_string(band_end) + " in an image of " +
                 std::to_string(bands)};
  return Status::success();
}

}  // namespace

Status render_in_tiles(const Document& doc, const RenderOptions& options, int tile, int band_begin, int band_end,
                       Renderer& renderer, const std::function<Status(int, const Image8&)>& sink) {
  Result<std::pair<int, int>> size = whole_image_size(doc, options);
  if (!size) return size.error();
  const auto [W, H] = *size;
  if (Status ok = check_bands(H, tile, band_begin, band_end); !ok) return ok;
  const int bands = tile_band_count(H, tile);
  // Blur levels above σ = 16 px reach far (3 σ): when the image has them, they are made once
  // for the whole image from every tile's level 16 (pass 1), and each tile then reads them
  // (pass 2), so that a tile holds only the finer levels' reach. The largest σ of the image is
  // at most its largest blur stop's (the diffused σ keeps within its boundary values).
  double max_stop = 0.0;
  for (const Path& p : doc.paths)
    for (const BlurStop& s : p.blur) max_stop = std::max(max_stop, s.sigma);
  const double blur_scale = 0.5 * (double(W) / std::max(1, doc.width) + double(H) / std::max(1, doc.height));
  SharedBlurLevels shared;
  const bool share = options.blur && max_stop * blur_scale > blur_level_sigma(shared.first - 1);
  Image part;
  bool base_solved = false;  // the coarsest level is solved for the first tile, then kept
  auto each_tile = [&](int b0, int b1, const std::function<Status(int x0, int y0, const Image& part)>& done) -> Status {
    for (int b = b0; b < b1; ++b) {
      const int y0 = b * tile, h = std::min(tile, H - y0);
      for (int x0 = 0; x0 < W; x0 += tile) {
        RenderOptions o = options;
        o.window = PixelRect{x0, y0, std::min(tile, W - x0), h};
        o.window_reuse_base = base_solved;
        o.blur_into = share && !shared.input.data.empty() ? &shared : nullptr;
        o.blur_from = share && !shared.levels.empty() ? &shared : nullptr;
        if (Status s = renderer.render_into(doc, o, part); !s) return s;
        base_solved = true;
        if (Status s = done(x0, y0, part); !s) return s;
      }
    }
    return Status::success();
  };
  if (share) {
    shared.start(W, H, &renderer.pool());
    if (Status s = each_tile(0, bands, [](int, int, const Image&) { return Status::success(); }); !s) return s;
    shared.finish(&renderer.pool());
  }
  Image8 band;
  band.width = W;
  band.channels = 3;
  for (int b = band_begin; b < band_end; ++b) {
    const int y0 = b * tile, h = std::min(tile, H - y0);
    band.height = h;
    band.data.assign(std::size_t(W) * h * 3, 0);
    Status st = each_tile(b, b + 1, [&](int x0, int, const Image& img) {
      const Image8 rgb = to_rgb8(img, &renderer.pool());
      for (int y = 0; y < h; ++y)
        std::memcpy(&band.data[(std::size_t(y) * W + x0) * 3], &rgb.data[std::size_t(y) * rgb.width * 3],
                    std::size_t(rgb.width) * 3);
      return Status::success();
    });
    if (!st) return st;
    if (Status s = sink(y0, band); !s) return s;
  }
  return Status::success();
}

Status write_png_in_tiles(const Document& doc, const RenderOptions& options, int tile, int band_begin, int band_end,
                          Renderer& renderer, const std::string& path,
                          const std::vector<std::pair<std::string, std::string>>& text,
                          const std::function<void(int, int)>& progress) {
  Result<std::pair<int, int>> size = whole_image_size(doc, options);
  if (!size) return size.error();
  const auto [W, H] = *size;
  if (Status ok = check_bands(H, tile, band_begin, band_end); !ok) return ok;
  const int y0 = band_begin * tile, y1 = std::min(H, band_end * tile);
  Result<std::unique_ptr<PngStreamWriter>> png = PngStreamWriter::open(path, W, y1 - y0, text);
  if (!png) return png.error();
  Status st = render_in_tiles(doc, options, tile, band_begin, band_end, renderer, [&](int first, const Image8& band) {
    Status s = (*png)->write_rows(band, &renderer.pool());
    if (s && progress) progress(first, band.height);
    return s;
  });
  if (!st) return st;
  return (*png)->finish();
}

namespace {

// A part PNG opened for reading row by row (libpng), with its place in the image.
struct PartReader {
  std::string path;
  FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  int first_row = 0, rows = 0, image_width = 0, image_height = 0;
  ~PartReader() {
    if (png != nullptr) png_destroy_read_struct(&png, &info, nullptr);
    if (file != nullptr) std::fclose(file);
  }
};

// Opens `path` and reads its header and dcshape-part text; an Error names what is wrong.
Status open_part(const std::string& path, PartReader& r) {
  r.path = path;
  r.file = std::fopen(path.c_str(), "rb");
  if (r.file == nullptr) return Error{path + ": cannot open: " + std::strerror(errno)};
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  r.info = r.png != nullptr ? png_create_info_struct(r.png) : nullptr;
  if (r.png == nullptr || r.info == nullptr) return Error{"libpng could not be initialized"};
  if (setjmp(png_jmpbuf(r.png))) return Error{path + ": not a PNG, or a corrupt one"};
  png_init_io(r.png, r.file);
  png_read_info(r.png, r.info);
  png_textp text = nullptr;
  int count = 0;
  png_get_text(r.png, r.info, &text, &count);
  bool found = false;
  for (int i = 0; i < count && !found; ++i)
    if (std::strcmp(text[i].key, kPartTextKey) == 0)
      found = std::sscanf(text[i].text, "%d %d %d %d", &r.first_row, &r.rows, &r.image_width, &r.image_height) == 4;
  if (!found) return Error{path + ": not a part made by dcshape render --tiles (no " + std::string(kPartTextKey) + " text)"};
  const int w = int(png_get_image_width(r.png, r.info)), h = int(png_get_image_height(r.png, r.info));
  if (png_get_bit_depth(r.png, r.info) != 8 || png_get_color_type(r.png, r.info) != PNG_COLOR_TYPE_RGB ||
      png_get_interlace_type(r.png, r.info) != PNG_INTERLACE_NONE || w != r.image_width || h != r.rows ||
      r.first_row < 0 || r.first_row + r.rows > r.image_height)
    return Error{path + ": its rows do not match its " + std::string(kPartTextKey) + " text"};
  return Status::success();
}

}  // namespace

Status assemble_parts(const std::vector<std::string>& paths, const std::string& output, ThreadPool* pool) {
  if (paths.empty()) return Error{"no parts to assemble"};
  std::vector<std::unique_ptr<PartReader>> parts;
  for (const std::string& p : paths) {
    parts.push_back(std::make_unique<PartReader>());
    if (Status s = open_part(p, *parts.back()); !s) return s;
  }
  std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a->first_row < b->first_row; });
  const int W = parts[0]->image_width, H = parts[0]->image_height;
  int next = 0;
  for (const auto& p : parts) {
    if (p->image_width != W || p->image_height != H)
      return Error{p->path + ": a part of a " + std::to_string(p->image_width) + " × " + std::to_string(p->image_height) +
                   " image, not of the " + std::to_string(W) + " × " + std::to_string(H) + " image of " + parts[0]->path};
    if (p->first_row != next)
      return Error{p->first_row > next ? "rows " + std::to_string(next) + "–" + std::to_string(p->first_row - 1) +
                                             " are in no part (before " + p->path + ")"
                                       : p->path + ": its rows overlap the part before"};
    next = p->first_row + p->rows;
  }
  if (next != H) return Error{"rows " + std::to_string(next) + "–" + std::to_string(H - 1) + " are in no part"};
  Result<std::unique_ptr<PngStreamWriter>> out = PngStreamWriter::open(output, W, H);
  if (!out) return out.error();
  Image8 band;
  band.width = W;
  band.channels = 3;
  constexpr int kBand = 256;
  for (const auto& p : parts) {
    PartReader& r = *p;
    if (setjmp(png_jmpbuf(r.png))) return Error{r.path + ": corrupt PNG data"};
    for (int y = 0; y < r.rows; y += kBand) {
      band.height = std::min(kBand, r.rows - y);
      band.data.resize(std::size_t(W) * band.height * 3);
      for (int k = 0; k < band.height; ++k) png_read_row(r.png, &band.data[std::size_t(k) * W * 3], nullptr);
      if (Status s = (*out)->write_rows(band, pool); !s) return s;
    }
  }
  return (*out)->finish();
}

}  // namespace dcshape
