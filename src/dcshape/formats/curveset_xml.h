// CurveSetXML: the original diffusion-curve format of Orzan et al. 2008 (see docs/FORMAT.md).
//
// File conventions, converted on read and back on write:
// - attribute x is the row (display y), attribute y is the column (display x);
// - colour attribute R holds blue and B holds red;
// - globalID is a position in tenths of a segment: u = globalID / 10;
// - nb_* counts are hints: children are counted;
// - unknown attributes (lifetime, global_len, ...) and unknown child elements of <curve> are kept.
// Extension: a colour set with boundary="Neumann" (as in SceneXML) marks a side without values,
// so that a SceneXML document survives being saved as CurveSetXML. A <curve> may carry
// dcshape_groups="stem,leaf" (Path::groups), and <curve_set> dcshape_background="#rrggbb"
// (Document::background, written when not black); the original software ignores both.
//
// Error messages read "file.xml:LINE: curve N, control point K: problem", where N and K count
// from 1 in file order (N is path N−1 of the Document).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// Limits that keep a hostile file from exhausting memory; each can be raised by the caller.
struct ReadLimits {
  long long max_canvas_pixels = 64LL * 1024 * 1024;   ///< width × height
  int max_canvas_side = 32768;                        ///< width and height, pixels
  std::size_t max_control_points = 10'000'000;        ///< over all paths
  std::size_t max_stops = 10'000'000;                 ///< colour + blur stops over all paths
  double max_abs_coordinate = 1e7;                    ///< |x|, |y| of a control point, pixels
  std::size_t max_file_bytes = std::size_t(1) << 30;  ///< load_document: size of the file read
};

/// The stored junctions' ends must lie this close (pixels) to their junction's mean to be
/// taken (check_structure): a file edited elsewhere since dcshape wrote it gets its junctions
/// found again.
inline constexpr double kStoredJunctionTolerance = 2.0;

/// The <curve_set> attribute that holds Document::background, "#rrggbb".
inline constexpr const char* kBackgroundAttribute = "dcshape_background";

/// The <curve> attribute that holds Path::groups, comma-separated.
inline constexpr const char* kGroupsAttribute = "dcshape_groups";

/// Parses CurveSetXML text (UTF-8, LF or CRLF). `name` is the file name used in messages
/// ("poivron.xml:12: ..."). Stops come back clamped to [0, m] and sorted stably by u. The
/// junction structure dcshape writes becomes Document::junctions when it fits the curves
/// (parse_document finds it from the geometry otherwise; this function leaves it empty). Elements
/// under <curve_set> other than <curve> are skipped silently (load_document reports them). An
/// attribute repeated on any element is refused, as XML requires.
Result<Document> parse_curveset_xml(std::string_view text, const std::string& name,
                                    const ReadLimits& limits = {});

/// Serializes a document as CurveSetXML (LF line endings, counts recomputed, kept attributes
/// and elements re-emitted). Numbers are printed in the shortest form that reads back to the
/// same double, so coordinates and colours round-trip exactly; globalID = 10·u is printed as an
/// integer when within 1e-9 of one. A Neumann side is written as an empty set with
/// boundary="Neumann". A kept attribute named like one the writer writes on that element
/// (image_width, image_height, nb_curves; nb_* on a curve) is left out. `doc` should be readable
/// back: canvas > 0, every path 3m+1 ≥ 4 points (save_document checks this), kept attribute
/// names unique on each element (as the reader leaves them).
std::string write_curveset_xml(const Document& doc);

namespace detail {

// The reader shared by CurveSetXML and SceneXML: both hold the same <curve> elements and
// differ only in where the curves sit and in the conventions below.

/// How a file spells a <curve>.
struct CurveConventions {
  bool x_is_row = true;             ///< CurveSetXML: attribute x is the row (display y)
  bool red_blue_swapped = true;     ///< CurveSetXML: attribute R holds blue, B holds red
  bool left_right_swapped = false;  ///< SceneXML: <left_colors_set> is the viewer's right
};

/// Where a file keeps its curves.
struct CurveFileLayout {
  const char* format = "CurveSetXML";  ///< for messages
  const char* root = "curve_set";      ///< the root element, which carries the canvas size
  /// nullptr: the <curve> elements are children of the root; otherwise they are children of the
  /// root's (single) child element of this name.
  const char* curve_set = nullptr;
  CurveConventions conventions;
};

/// An element the reader did not interpret: a child of the root (or of the curve set) that is
/// neither a <curve> nor the curve set.
struct SkippedElement {
  std::string name;          ///< element name, e.g. "mesh_set"
  int line = 0;              ///< 1-based line of its start tag
  std::size_t children = 0;  ///< number of child elements (e.g. meshes in a <mesh_set>)
};

struct CurveFile {
  Document document;
  std::vector<SkippedElement> skipped;  ///< in file order
  /// The junction structure the file stores (formats/junction_attributes.h), unchecked;
  /// junction_note says why a malformed one was left out.
  std::optional<JunctionStructure> junctions;
  std::string junction_note;
};

/// Parses a CurveSetXML-like file with the given layout and conventions.
Result<CurveFile> parse_curve_file(std::string_view text, const std::string& name,
                                   const ReadLimits& limits, const CurveFileLayout& layout);

}  // namespace detail

}  // namespace dcshape
