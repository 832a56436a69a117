// SVG export: the rendered picture as an embedded PNG under the paths as SVG curves, so that a
// designer can place a diffusion curve image in a layout (browsers, Inkscape) and still see and
// pick its curves.
//
// Index: SvgCurves · SvgOptions · svg_document · base64.
//
// The SVG's size is the canvas (width × height pixels) and its viewBox the canvas's pixel
// coordinates, so path coordinates are the document's own (x right, y down). The PNG covers the
// canvas whatever its resolution (a --scale 2 render embeds twice the pixels at the same size).
// Two Inkscape layers: "Diffusion image" (locked, so clicks reach the curves) and "Diffusion
// curves" (one <path> per dcshape path, id "path-K"), which browsers draw or not by its style.
#pragma once

#include <string>
#include <string_view>

#include "dcshape/model/document.h"

namespace dcshape {

/// How the curve layer is written.
enum class SvgCurves {
  kShown,   ///< drawn over the picture
  kHidden,  ///< written with display:none (Inkscape's Layers panel shows it again)
  kNone,    ///< not written: the picture only
};

struct SvgOptions {
  SvgCurves curves = SvgCurves::kHidden;
  std::string stroke = "#1a73e8";  ///< the curves' stroke colour, an SVG colour
  double stroke_width = 1.0;       ///< screen pixels (non-scaling), > 0
};

/// The SVG text of `doc` with `png` (the bytes of a PNG of any size, e.g. encode_png of a render
/// of the whole canvas) as its picture. `doc.width`, `doc.height` > 0 (the caller renders it
/// first, which checks). Pure text: no file is touched.
std::string svg_document(const Document& doc, std::string_view png, const SvgOptions& options = {});

/// RFC 4648 base64 (with '=' padding) of `bytes`.
std::string base64(std::string_view bytes);

}  // namespace dcshape
