// CurveSetXML: the original diffusion-curve format of Orzan et al. 2008 (see docs/FORMAT.md).
//
// File conventions, converted on read and back on write:
// - attribute x is the row (display y), attribute y is the column (display x);
// - colour attribute R holds blue and B holds red;
// - globalID is a position in tenths of a segment: u = globalID / 10;
// - nb_* counts are hints: children are counted;
// - unknown attributes (lifetime, global_len, ...) and unknown child elements of <curve> are kept.
#pragma once

#include <string>
#include <string_view>

#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// Limits that keep a hostile file from exhausting memory; each can be raised by the caller.
struct ReadLimits {
  long long max_canvas_pixels = 64LL * 1024 * 1024;  ///< width × height
  int max_canvas_side = 32768;                       ///< width and height, pixels
  std::size_t max_control_points = 10'000'000;       ///< over all paths
  std::size_t max_stops = 10'000'000;                ///< colour + blur stops over all paths
  double max_abs_coordinate = 1e7;                   ///< |x|, |y| of a control point, pixels
};

/// Parses CurveSetXML text. `name` is the file name used in messages ("poivron.xml:12: ...").
Result<Document> parse_curveset_xml(std::string_view text, const std::string& name,
                                    const ReadLimits& limits = {});

/// Serializes a document as CurveSetXML (LF line endings, counts recomputed, kept attributes
/// and elements re-emitted). Coordinates are printed with 17 significant digits so that a
/// round trip is exact.
std::string write_curveset_xml(const Document& doc);

}  // namespace dcshape
