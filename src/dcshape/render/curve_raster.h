// CurveRasterizer: turns a document's paths into the cut links and Dirichlet terms of a
// GridSystem at a chosen output size, plus the per-pixel data for anti-aliased curve edges.
//
// Each segment is flattened to a polyline fine enough that its chords stay within
// `flatten_tolerance` output pixels of the curve. Every crossing of a polyline edge with a link
// between two pixel centres cuts that link; each of the two pixels takes the colour on its own
// side of the nearest crossing (left = viewer's left walking along the path on the y-down
// screen). Work is proportional to the curves' length: only links touched in the previous
// frame are reset, so a warm frame never clears the whole grid. Paths are crossed in parallel;
// the crossings are then merged and assembled in parallel bands of rows, each pixel's terms
// added in a fixed order (west, east, north, south link), so the result does not depend on the
// number of threads.
#pragma once

#include <cstdint>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/render/grid_system.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

struct RasterOptions {
  int width = 0;                   ///< output columns; the canvas is scaled to fill them
  int height = 0;                  ///< output rows
  /// Output pixels per canvas unit; 0: width / canvas width (height / canvas height), the
  /// canvas filling the grid. A window of a larger image sets them with the offsets below.
  double scale_x = 0.0, scale_y = 0.0;
  /// The grid is a window of the whole scaled canvas: its pixel (0, 0) is the whole image's
  /// pixel (offset_x, offset_y). A canvas point p lies at (p.x · scale_x, p.y · scale_y) in the
  /// whole image (pixel centres at integers + 0.5). Crossings are computed in the whole image's
  /// coordinates, so a window cuts exactly the links the whole image cuts, at the same
  /// distances.
  int offset_x = 0, offset_y = 0;
  double flatten_tolerance = 0.05; ///< max chord deviation, output pixels
  double min_theta = 1e-3;         ///< clamps crossing distances (pixel units) away from 0
};

/// The fraction of a pixel's unit square that lies beyond a straight line: the exact area
/// coverage of a straight edge by a box filter one pixel wide.
/// - distance: signed perpendicular distance from the pixel's centre to the line, output pixels
///   (≥ 0: the centre is on the near side; any real value).
/// - nx, ny: the absolute values of the components of the line's unit normal (nx² + ny² = 1,
///   both ≥ 0; the square's symmetry makes their order and signs irrelevant).
/// Returns the area, in [0, 1], of the part of the square on the far side of the line: 0.5 −
/// distance for an axis-aligned line, 0 from distance ≥ (nx + ny) / 2 on (the farthest corner).
double pixel_area_beyond_line(double distance, double nx, double ny);

/// A pixel next to a curve, for coverage-based anti-aliasing: the distance from its centre to
/// the nearest curve crossing one of its links, the share of its square beyond that curve, and
/// the colour there. other[3] < 0 marks a far side without a value (Neumann), where the
/// neighbour pixel's colour is used instead.
struct EdgeSample {
  /// Perpendicular distance from the pixel's centre to the curve's local straight edge (the
  /// flattened chord through the nearest crossing), output pixels, ≥ 0.
  float distance = 0.0f;
  std::int32_t neighbour = -1;  ///< padded index of the pixel across that curve
  /// pixel_area_beyond_line(distance, that chord's normal): the fraction of the pixel's square
  /// beyond the chord's line, in [0, 0.5] (the centre is on the near side); 0 when the line
  /// misses the square.
  float coverage = 0.0f;
  f4 other = {0, 0, 0, 0};
};

/// The edge samples of the pixels next to a curve, and per output pixel (padded index, as
/// GridSystem) which one is its: 4 bytes per pixel and 32 per edge pixel (a dense layout took
/// 24 per pixel: 84 MiB more at 2048²).
struct EdgeCoverage {
  std::vector<std::int32_t> slot;    ///< per padded pixel: index into samples, -1: no curve
  std::vector<EdgeSample> samples;   ///< in pixel order within each band of rows
  /// The sample of padded pixel p, or nullptr if no curve crosses its links.
  const EdgeSample* at(std::size_t p) const {
    const std::int32_t s = slot[p];
    return s < 0 ? nullptr : &samples[std::size_t(s)];
  }
};

/// One Dirichlet term of a pixel next to a cut link, as the rasterizer assembled it (recorded
/// after set_record_terms(true)): weight·value was added to the pixel's rhs and weight to its
/// dir. With colours that encode where they were taken (the position u, the path and the side,
/// as trace/stop_operator.h's probe document does), these are what the render's derivative
/// with respect to the colour stops is made of.
struct DirichletTerm {
  std::uint32_t pixel = 0;  ///< padded index (GridSystem::index)
  float weight = 0.0f;      ///< 1/θ, θ the crossing's distance from the pixel centre (≥ min_theta)
  f4 value = {0, 0, 0, 0};  ///< the side's value (R, G, B, blur) at the crossing
};

class CurveRasterizer {
 public:
  /// Rasterizes `doc` into `system` (reset to the output size if it differs; otherwise only
  /// the previously cut links are restored first) and fills `coverage`.
  /// Channels: R, G, B in [0, 1] (file value / 255), blur σ in output pixels.
  void rasterize(const Document& doc, const RasterOptions& options, GridSystem& system,
                 EdgeCoverage& coverage, ThreadPool* pool = nullptr);

  /// Record every Dirichlet term the following calls assemble (off by default: a render has
  /// no use for them). recorded_terms() returns those of the last call.
  void set_record_terms(bool on) { record_terms_ = on; }
  /// The terms of the last call, in pixel order within each band of rows, the bands in order
  /// (so in padded-index order); each pixel's terms in the order west, east, north, south link.
  std::vector<DirichletTerm> recorded_terms() const;

  /// Number of link crossings found by the last call.
  std::size_t crossing_count() const { return crossing_count_; }

  /// Pixels (padded indices, may repeat) whose Dirichlet term or links changed in the last call:
  /// those touched by the previous and by this call; after a reset (was_reset()), those next to
  /// a curve of this call.
  const std::vector<std::size_t>& changed_pixels() const { return changed_; }
  /// True when the last call rebuilt the whole system (first call, or a new output size).
  bool was_reset() const { return reset_; }
  /// Frees the per-link table and the bands kept for the next call's incremental update (16
  /// bytes per pixel and more); the next call then rebuilds the system and coverage.
  /// changed_pixels() stays as it was.
  void release_memory();

 private:
  struct Crossing {
    float theta_a;   // distance from side A's pixel (left / upper) to the crossing, pixel units
    float normal;    // |n · e|: cosine between the curve normal and the link direction
    float normal_across;  // |n · e⊥|: the normal's other component (e⊥ ⟂ the link)
    bool a_is_left;  // side A lies on the curve's left
    bool has_left, has_right;
    f4 left, right;  // R, G, B, blur on each side
  };
  struct Pending {
    bool horizontal;
    std::size_t link;
    Crossing crossing;
  };
  // A band of whole pixel rows. It owns the links stored at its pixels (a vertical link belongs
  // to the band of its upper pixel) and the Dirichlet terms of its pixels, so bands are merged
  // and assembled in parallel without sharing a write.
  struct alignas(64) Band {  // one per thread: on cache lines of its own
    std::vector<Crossing> crossings;  // of its links, in path order per link
    std::vector<std::size_t> touched_pixels;  // next to a cut link, index order
    std::vector<std::uint64_t> mark;  // bitmap of those pixels (merge to assembly), zero between calls
    std::vector<DirichletTerm> terms;  // the assembled terms, when recording
    void set_mark(std::size_t bit) { mark[bit >> 6] |= std::uint64_t(1) << (bit & 63); }
  };
  int band_of_row(int y) const { return row_band_[std::size_t(y)]; }
  void merge_band(Band& band, int b, GridSystem& sys);
  // Marks the band's first-row pixels below the band above's cut links; returns the number of
  // the band's pixels next to a cut link (each gets one edge sample).
  std::size_t count_band(Band& band, int b, const GridSystem& sys);
  // Assembles the band's pixels; their edge samples go to coverage.samples from index `first`.
  void assemble_band(Band& band, int b, const RasterOptions& options, GridSystem& sys,
                     EdgeCoverage& coverage, std::size_t first);

  // A list that threads fill side by side: on cache lines of its own (its end pointer moves with
  // every crossing).
  struct alignas(64) PendingList {
    std::vector<Pending> items;
  };
  std::vector<std::vector<PendingList>> pending_;  // [path chunk][band], kept between calls

  // The steps of rasterize, in order: restore the grid (or rebuild it at a new size), cut the
  // rows into bands, find the crossings of the paths with the links, merge and assemble.
  void reset_or_undo(int width, int height, GridSystem& sys, EdgeCoverage& coverage,
                     ThreadPool* pool);
  void plan_bands(int height, ThreadPool* pool);
  void collect_crossings(const Document& doc, const RasterOptions& options, std::size_t p0,
                         std::size_t p1, std::vector<PendingList>& out) const;
  void cross_paths(const Document& doc, const RasterOptions& options, ThreadPool* pool);
  void merge_and_assemble(const RasterOptions& options, GridSystem& sys, EdgeCoverage& coverage,
                          ThreadPool* pool);

  std::vector<Band> bands_;
  std::vector<int> band_start_;  // first row of each band, then the height
  std::vector<int> row_band_;    // per row: its band
  std::size_t crossing_count_ = 0;
  // Per pixel (padded index): the best crossing of each side of its east (x) and south (y)
  // links, as an index into the link's band's crossings, −1 if none. Side a is the pixel's own
  // (the nearest crossing to it), b the far pixel's. One record, so that a pixel's links
  // share cache lines.
  struct LinkBest {
    std::int32_t xa = -1, xb = -1, ya = -1, yb = -1;
  };
  std::vector<LinkBest> best_;
  std::vector<std::size_t> changed_;
  bool reset_ = true;
  bool record_terms_ = false;
  int width_ = 0, height_ = 0;
};

}  // namespace dcshape
