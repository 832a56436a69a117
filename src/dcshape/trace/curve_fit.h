// Fitting a chain of points with a path of cubic Bézier segments (Schneider 1990, "An algorithm
// for automatically fitting digitized curves", Graphics Gems I): a least-squares cubic on a
// chord-length parameterization refined by Newton steps, split at its worst point with a shared
// tangent until every point lies within the tolerance. The chain is first cut at its corners,
// where the fitted path keeps a corner joint; every other joint is smooth (G1: the two handles
// collinear), so the document's junction structure reads the picture's corners and smooth turns.
#pragma once

#include <vector>

#include "dcshape/model/path.h"
#include "dcshape/model/vec2.h"

namespace dcshape {

struct CurveFitOptions {
  double tolerance = 0.8;        ///< largest distance of a point from the fitted path, pixels
  double corner_angle_deg = 55;  ///< a turn sharper than this over `corner_reach` is a corner
  double corner_reach = 3.5;     ///< pixels on either side of a point that measure its turn
  int newton_iterations = 4;     ///< reparameterizations tried before a segment is split
};

struct FittedPath {
  std::vector<Vec2> points;       ///< 3m+1 control points, canvas pixels
  std::vector<bool> smooth_joint; ///< per joint 1 … m−1 (index j−1): true where G1
};

/// Fits `chain` (≥ 2 points, canvas pixels; closed when its first and last points are equal,
/// then the path is closed too) with cubic segments. The path's ends are the chain's ends
/// exactly.
FittedPath fit_chain(const std::vector<Vec2>& chain, const CurveFitOptions& options = {});

}  // namespace dcshape
