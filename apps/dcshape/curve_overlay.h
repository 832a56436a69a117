// The traced curves drawn over the picture they were traced from: `dcshape trace --overlay`,
// a look at where the curves lie (the README's figure).
#pragma once

#include "dcshape/model/document.h"
#include "dcshape/render/image.h"

namespace dcshape::cli {

/// `picture` (width × height × 3, [0, 1], the document's canvas size) faded halfway to white,
/// with every path of `doc` stroked over it: anti-aliased, about one pixel wide, dark blue, and
/// a dot at each segment's ends (the nodes).
Image8 curve_overlay(const Image& picture, const Document& doc);

}  // namespace dcshape::cli
