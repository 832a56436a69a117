// The tracer: a picture in, a diffusion curve image out (docs/tracing.md).
//
// Stages, each timed in the report:
//   edges     the picture's edges over a Gaussian scale space (trace/edges.h)
//   chains    edge pixels linked into chains that meet at nodes (trace/chains.h)
//   curves    each chain fitted with cubic Bézier segments (trace/curve_fit.h); the chains that
//             matter most per segment kept within the budget
//   blur      each path's blur, from how its edge's strength falls with scale
//   colours   the colour stops fitted to the picture by least squares through the renderer
//             (trace/stop_operator.h, trace/color_fit.h), then thinned to where the colour
//             changes and fitted again
//   score     the render of the result against the picture (PSNR, SSIM)
// The same picture and options give the same document (for a given number of threads).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "dcshape/formats/picture.h"
#include "dcshape/model/document.h"
#include "dcshape/render/image.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// TraceOptions::detail unset: 0.5, or 1 under a segment budget.
inline constexpr double kAutoDetail = -1.0;

struct TraceOptions {
  /// The most cubic segments the document may have (all paths); 0: as many as `detail` finds.
  int max_segments = 0;
  /// How much of the picture to keep, 0 … 1: the edge thresholds, the fit tolerance and the
  /// colour stops' spacing follow it (docs/tracing.md has the table). Unset (kAutoDetail): 0.5,
  /// or 1 when max_segments is set (every edge found, the budget choosing among them).
  double detail = kAutoDetail;
  bool blur = true;  ///< estimate and fit each edge's blur (false: sharp curves, no blur stops)
  /// Fit the colour stops by least squares through the renderer (false: each stop is the
  /// picture's colour at the pixels next to the curve, sampled as Orzan et al. 2008 did, then
  /// thinned: the benchmark's baseline).
  bool fit_colours = true;
  int threads = 0;   ///< worker threads; 0: all cores
  /// What a transparent pixel of a Picture is composited over (R, G, B 0 … 255): white.
  Rgb background{255, 255, 255};
  /// The expert's settings: what the detail level sets otherwise, and the variants the
  /// benchmark compares (`dcshape bench trace --ablations`, docs/tracing.md). The defaults are
  /// the tracer's.
  struct Tuning {
    /// Weight of the first colour fit's smoothness along each side (trace/color_fit.h); < 0:
    /// 3 − 2·detail.
    double smoothness = -1.0;
    /// How closely the thinned stops keep the first fit's colours, levels of 255; < 0:
    /// 14 − 8·detail.
    double stop_tolerance = -1.0;
    /// Fit strong edges tighter than the detail's tolerance (false: every chain at it).
    bool contrast_tolerance = true;
    /// The first fit's LSQR rounds, each from the last one's colours clamped to [0, 1] with the
    /// knots pushed out of range held at their bound; 1: one run, clamped once at the end.
    int fit_rounds = 3;
    /// Each edge's blur from its profile across it (trace/edge_blur.h); false: from how its
    /// gradient falls between the two finest scales (EdgeMap::blur), Orzan et al.'s cue.
    bool blur_from_profile = true;
  } tuning;
  /// If set: read between stages and after every colour-fit iteration; once true, trace()
  /// returns the error "trace cancelled".
  const std::atomic<bool>* cancel = nullptr;
  /// Called as the trace goes, with the stage's name and the fraction of the whole done (0 … 1).
  std::function<void(const std::string& stage, double done)> progress;
};

struct TraceStageTime {
  std::string stage;
  double ms = 0.0;
};

struct TraceReport {
  int width = 0, height = 0;
  double detail = 0.5;  ///< the detail level used
  int paths = 0, segments = 0, closed_paths = 0, junctions = 0;
  std::size_t color_stops = 0, blur_stops = 0;
  int edge_pixels = 0;   ///< pixels on an edge (after hysteresis)
  int chains = 0;        ///< chains linked, before the budget
  int chains_kept = 0;
  int fit_iterations = 0;  ///< LSQR iterations, both fits
  double psnr = 0.0;       ///< dB, the document's render against the picture (8-bit RGB)
  double ssim = 0.0;       ///< mean SSIM over R, G, B
  std::vector<TraceStageTime> times;
  double total_ms = 0.0;
};

struct TraceResult {
  Document document;
  TraceReport report;
  Image render;  ///< the document rendered at the picture's size (what PSNR and SSIM compare)
};

/// The message of a trace stopped through TraceOptions::cancel.
inline constexpr const char* kTraceCancelled = "trace cancelled";

/// Traces `picture` (width × height × 3, R, G, B in [0, 1], values outside clamped; at least
/// 2 × 2 pixels) into a document of the picture's size (canvas pixels = picture pixels). Errors:
/// a picture too small or with a NaN, a budget or detail out of range, a cancelled trace.
Result<TraceResult> trace(const Image& picture, const TraceOptions& options = {});

/// The same for a picture read from a file: its alpha composited over options.background.
Result<TraceResult> trace(const Picture& picture, const TraceOptions& options = {});

}  // namespace dcshape
