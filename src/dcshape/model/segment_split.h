// Splitting a segment of a path in two without changing the picture: the curve, the colour and
// blur at every point of it, and the document's junction structure stay what they were.
//
// Index: split_segment.
#pragma once

#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// Splits segment `segment` of path `path` of `doc` at Bézier parameter t ∈ (0, 1) (de
/// Casteljau: the two halves trace the same curve). The path gets one more segment and what
/// follows is renumbered:
///   - positions along the path are remapped (u in the split segment → its half, u beyond → u + 1),
///     so every colour and blur stop keeps its place on the curve; where the remapping bends
///     (at the split segment's ends and at t) inside an interval between two stops, a stop is
///     added with the value there, so colour and blur at every point of the curve are unchanged;
///   - doc.junctions (when present) gets the new joint, smooth, and the later joints of the path
///     renumbered.
/// Errors: path or segment out of range, t not in (0, 1).
Status split_segment(Document& doc, int path, int segment, double t = 0.5);

}  // namespace dcshape
