// KnotSet: where a document's colour stops sit, as the unknowns of the tracer's colour fit.
//
// Each side (left, right) of each path has its knots: strictly increasing positions u ∈ [0, m]
// (the path's parameter, as ColorStop::u). The side's colour is linear in u between knots and
// constant beyond the first and last, as Path::left_color interpolates stops; so the colours at
// the knots are the stops, and a render is linear in them (trace/stop_operator.h). Knot j of
// side s is unknown number s.first + j of the fit (a K × 3 matrix of R, G, B).
#pragma once

#include <utility>
#include <vector>

#include "dcshape/model/document.h"

namespace dcshape {

struct KnotSet {
  struct Side {
    std::vector<double> u;  ///< knot positions, strictly increasing, in [0, m]
    int first = 0;          ///< index of knot 0 among all knots
  };
  std::vector<Side> left, right;  ///< one per path of the document, in path order
  int count = 0;                  ///< K, the number of knots of all sides

  const Side& side(int path, bool right_side) const {
    return right_side ? right[std::size_t(path)] : left[std::size_t(path)];
  }
  /// Numbers the knots (Side::first, count) in path order, left side before right.
  void renumber();
};

/// The two knots around position u of `side` and their weights: the side's colour at u is
/// w0·c[k0] + w1·c[k1] (k1 = k0 and w1 = 0 beyond the first or last knot). `side` has ≥ 1
/// knot. Knot indices are global (Side::first added).
struct KnotWeights {
  int k0 = 0, k1 = 0;
  double w0 = 1.0, w1 = 0.0;
};
KnotWeights knot_weights(const KnotSet::Side& side, double u);

/// Knots about every `spacing` pixels of arc length along every path (both sides alike), at
/// positions rounded to tenths of a segment (the file format's globalID unit), always at u = 0
/// and u = m. spacing > 0, pixels.
KnotSet knots_by_arc_length(const Document& doc, double spacing);

/// The knots of `doc`'s own colour stops (distinct positions of each side; a side without stops
/// gets one knot at u = 0).
KnotSet knots_of_stops(const Document& doc);

}  // namespace dcshape
