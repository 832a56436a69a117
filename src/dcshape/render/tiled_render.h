// Tiled renders: an image of any size made tile by tile and handed on band of rows by band of
// rows (a poster streamed to a PNG in bounded memory), and the parts of one image rendered
// apart (`dcshape render --tiles K/N`, on other machines) put back together.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dcshape/render/image.h"
#include "dcshape/render/renderer.h"

namespace dcshape {

/// The bands of tile rows of an image `height` pixels high: band b is rows
/// [b · tile, min((b + 1) · tile, height)).
inline int tile_band_count(int height, int tile) { return (height + tile - 1) / tile; }

/// Rows [band_begin · tile, min(band_end · tile, height)) of the image that `options` describes
/// (its width, height or scale; options.window is ignored), rendered in tiles of tile × tile
/// pixels (a window render each, window_renderer.h; every pixel within 1/255 of the one-piece
/// render) and handed to `sink` one band of tile rows at a time, top to bottom, as 8-bit RGB
/// (to_rgb8's rounding), with the band's first row. Memory: one band of 8-bit rows and one
/// tile's render. Stops at the first Error (the sink's too).
Status render_in_tiles(const Document& doc, const RenderOptions& options, int tile, int band_begin,
                       int band_end, Renderer& renderer,
                       const std::function<Status(int first_row, const Image8& band)>& sink);

/// render_in_tiles streamed to a PNG at `path` (written atomically: the file appears when its
/// last row is written, and a failure leaves no file) holding those rows, with `text` as tEXt
/// chunks. `progress` (if given) is told each band's first row and height once it is written.
Status write_png_in_tiles(const Document& doc, const RenderOptions& options, int tile, int band_begin,
                          int band_end, Renderer& renderer, const std::string& path,
                          const std::vector<std::pair<std::string, std::string>>& text = {},
                          const std::function<void(int first_row, int rows)>& progress = {});

/// The tEXt key of a part PNG: its value is "first_row row_count image_width image_height".
inline constexpr const char* kPartTextKey = "dcshape-part";

/// Writes the PNG at `output` from part PNGs that each hold consecutive rows of one image (the
/// outputs of `dcshape render --tiles K/N`, in any order), streaming rows: memory stays that
/// of a few rows. An Error names the part that is missing, overlaps, or is of another image;
/// `output` is then untouched.
Status assemble_parts(const std::vector<std::string>& parts, const std::string& output, ThreadPool* pool = nullptr);

}  // namespace dcshape
