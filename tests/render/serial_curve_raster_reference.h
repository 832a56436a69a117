// Reference for the tests: the rasterizer as first written, with its crossings merged and its
// Dirichlet terms assembled serially, link by link (dcshape/render/curve_raster.h merges and
// assembles in row bands, in parallel), and its dense edge coverage (the library's is sparse).
// Kept verbatim but for the names; not part of the library.
//
// CurveRasterizer: turns a document's paths into the cut links and Dirichlet terms of a
// GridSystem at a chosen output size, plus the per-pixel data for anti-aliased curve edges.
//
// Each segment is flattened to a polyline fine enough that its chords stay within
// `flatten_tolerance` output pixels of the curve. Every crossing of a polyline edge with a link
// between two pixel centres cuts that link; each of the two pixels takes the colour on its own
// side of the nearest crossing (left = viewer's left walking along the path on the y-down
// screen). Work is proportional to the curves' length: only links touched in the previous
// frame are reset, so a warm frame never clears the whole grid.
#pragma once

#include <cstdint>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/render/curve_raster.h"
#include "dcshape/render/grid_system.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape::testing {

/// The edge coverage as first laid out: per padded pixel, distance (+inf: no curve), far-side
/// colour and neighbour (see EdgeSample).
struct DenseEdgeCoverage {
  std::vector<float> distance;
  std::vector<f4> other;
  std::vector<std::int32_t> neighbour;
};

class SerialCurveRasterizer {
 public:
  /// Rasterizes `doc` into `system` (reset to the output size if it differs; otherwise only
  /// the previously cut links are restored first) and fills `coverage`.
  /// Channels: R, G, B in [0, 1] (file value / 255), blur σ in output pixels.
  void rasterize(const Document& doc, const RasterOptions& options, GridSystem& system,
                 DenseEdgeCoverage& coverage, ThreadPool* pool = nullptr);

  /// Number of link crossings found by the last call.
  std::size_t crossing_count() const { return crossings_.size(); }

  /// Pixels (padded indices, may repeat) whose Dirichlet term or links changed in the last call:
  /// those touched by the previous and by this call. Meaningful only if !was_reset().
  const std::vector<std::size_t>& changed_pixels() const { return changed_; }
  /// True when the last call rebuilt the whole system (first call, or a new output size).
  bool was_reset() const { return reset_; }

 private:
  struct Crossing {
    float theta_a;   // distance from side A's pixel (left / upper) to the crossing, pixel units
    float normal;    // |n · e|: cosine between the curve normal and the link direction
    bool a_is_left;  // side A lies on the curve's left
    bool has_left, has_right;
    f4 left, right;  // R, G, B, blur on each side
  };
  void add_crossing(bool horizontal_link, std::size_t link, const Crossing& c);

  struct Pending {
    bool horizontal;
    std::size_t link;
    Crossing crossing;
  };
  std::vector<std::vector<Pending>> pending_;  // per thread chunk, kept between calls

  std::vector<Crossing> crossings_;
  // Best crossing per link and side (index into crossings_, −1 if none), padded indices.
  std::vector<std::int32_t> best_xa_, best_xb_, best_ya_, best_yb_;
  std::vector<std::size_t> touched_x_, touched_y_, touched_pixels_, changed_;
  bool reset_ = true;
  int width_ = 0, height_ = 0;
};

}  // namespace dcshape::testing
