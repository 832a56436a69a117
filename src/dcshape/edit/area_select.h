// Area selection: the paths a box or a lasso drawn on the canvas selects.
//
// Index: paths_inside.
#pragma once

#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/model/selection.h"

namespace dcshape {

/// The paths lying wholly inside `polygon` (≥ 3 vertices, canvas pixels, closed implicitly,
/// either orientation; a box is its 4 corners), as Inkscape's and Illustrator's rubber band
/// selects: every segment's points at t = k/8, k = 0..8, inside (even-odd rule). Paths without
/// segments are never selected. Fewer than 3 vertices: nothing.
Selection paths_inside(const Document& doc, const std::vector<Vec2>& polygon);

}  // namespace dcshape
