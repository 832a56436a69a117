// MVG: the text format of Vitelotte (the Patate library's diffusion-curve module, Boyé et al.
// 2012, "A vectorial solver for free-form vector gradients"), see docs/formats.md.
//
// A .mvg file is a triangle mesh with diffusion-curve constraints on it:
//   mvg 1.0 / dim 2 / coefficients 4 / attributes none / colorSpace srgb / vertices N / ...
//   v x y                          a mesh vertex
//   f a b c                        a mesh face
//   c v0 t0 v1 t1 ...              curve k (k-th c line): a chain of mesh vertices, t ∈ [0, 1]
//   bp k M x y C x1 y1 x2 y2 x3 y3 ...   curve k's Bézier path (L and Q segments too)
//   dcv|dcvLeft|dcvRight k t r g b a ... colour constraints along curve k (t ∈ [0, 1], 0..1)
//   dcvTear k / dcgTear k          the curve tears values / gradients
//   dcg|dcgLeft|dcgRight k ...     gradient constraints; pvc / pgc point constraints
// dcshape reads the curves that have a Bézier path and colour values, as paths; the mesh, the
// curves without a path, the gradient and point constraints are skipped, one warning per kind.
//
// Mapping (checked on the six Vitelotte samples, docs/formats.md):
// - the curve parameter t ∈ [0, 1] is uniform over the path's m segments: u = t·m (the c lines'
//   vertices lie on the Bézier path at u = t·m, to 0.002 px);
// - coordinates are pixels with y up (neko.mvg is an upright cat so, upside down read as y
//   down), so y is flipped: a point (x, y) of the file is (x − left, top − y) in dcshape;
// - the canvas is the Bézier paths' tight bounding box, its ends rounded outward to whole
//   pixels (a value within 0.01 px of a whole number is taken as it): left, top are its left
//   and top edges; Vitelotte's samples mesh that box grown by 1000 px on every side. A file
//   dcshape wrote names its canvas in a comment, `# dcshape canvas W H`: then left = 0, top = H.
// - left and right are the viewer's, in both (Vitelotte's left is a halfedge's face side in its
//   counter-clockwise y-up mesh), so flipping y keeps them;
// - a curve without tear has the dcv colours on both sides; a torn curve (dcvTear, dcvLeft,
//   dcvRight) has dcvLeft (or dcv) on the left and dcvRight on the right, a side without values
//   being free: a Neumann side (Path::left_neumann). Colours are sRGB 0..1, read as 0..255; the
//   alpha is dropped (a warning when it is not 1).
//
// Error messages read "file.mvg:LINE: problem".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/foreign_text.h"
#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// The `# dcshape canvas W H` comment the writers put in the files, so that dcshape reads them
/// back on the canvas they were written from.
inline constexpr std::string_view kMvgCanvasComment = "# dcshape canvas";

/// Parses Vitelotte MVG text (UTF-8/ASCII, LF or CRLF). `name` is used in messages. Paths come
/// in the order of their curves; stops clamped to [0, m] and sorted. Limits as for CurveSetXML
/// (the canvas limits apply to the canvas computed from the paths).
Result<ForeignDocument> parse_mvg(std::string_view text, const std::string& name,
                                  const ReadLimits& limits = {});

/// Writes `doc` as MVG: the header (no mesh: one vertex per path, at its start, so that each
/// `c k` line names an existing vertex), the canvas comment, and per path `c`, `bp` (cubic
/// segments, pixels) and its colours (dcv when both sides are equal, else dcvLeft/dcvRight;
/// t = u/m; sRGB 0..1, alpha 1). `lost` names what MVG cannot hold: blur, groups, kept
/// attributes and elements, the junction structure, a Neumann side on both sides, an empty
/// (black) side. `doc` should pass save_document's checks.
ForeignText write_mvg(const Document& doc);

}  // namespace dcshape
