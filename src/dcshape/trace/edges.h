// Edges of a picture across a Gaussian scale space (Orzan et al. 2008, Sec. 4.1: Canny edges at
// every scale, an edge's lifetime over the scales as its importance, its blur from how its
// strength falls with scale).
//
// At each scale σ_k the picture is smoothed (OpenCV's GaussianBlur), its colour gradient taken
// as the largest eigenvalue of the channels' structure tensor (Di Zenzo 1986: the direction in
// which R, G and B change together most), thinned by non-maximum suppression across that
// direction, and at the finest scale linked by hysteresis. An edge pixel's position is refined
// to a fraction of a pixel by the parabola through the strengths across the edge.
#pragma once

#include <cstdint>
#include <vector>

#include "dcshape/render/image.h"

namespace dcshape {

struct EdgeOptions {
  /// The scales, pixels: the finest finds the edges (and places them), the coarser ones give
  /// their lifetime and blur. Increasing.
  std::vector<double> scales = {1.0, 1.6, 2.5, 4.0, 6.4};
  /// Hysteresis thresholds on the finest scale's gradient (colour units per pixel: a step of
  /// contrast C, sharp, gives C / (σ·√(2π)) ≈ 0.4·C at σ = 1): pixels above `high` start an
  /// edge, pixels above `low` continue one.
  double high = 0.03;
  double low = 0.012;
};

/// Per pixel of the picture (width × height, row-major), what the edges are there.
struct EdgeMap {
  int width = 0, height = 0;
  std::vector<std::uint8_t> edge;  ///< 1: an edge pixel (non-maximum suppressed, hysteresis)
  std::vector<float> strength;     ///< the finest scale's gradient magnitude (colour units / px)
  std::vector<float> nx, ny;       ///< its unit direction (across the edge; sign arbitrary)
  /// The edge's sub-pixel position, canvas pixels (the pixel's centre is (x + 0.5, y + 0.5));
  /// meaningful where edge = 1.
  std::vector<float> px, py;
  /// Scales (1 … scales.size()) over which the edge lives: found at the finest and at each
  /// coarser one in turn within that scale's σ (rounded up) of the pixel.
  std::vector<std::uint8_t> lifetime;
  /// The edge's own blur σ, pixels: from the ratio of its strengths at the two finest scales
  /// (for a step blurred by s, strength ∝ 1 / √(s² + σ²)); 0 for a sharp edge, at most 16.
  std::vector<float> blur;

  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
};

/// The edge map of `picture` (width × height × 3, [0, 1]).
EdgeMap detect_edges(const Image& picture, const EdgeOptions& options = {});

}  // namespace dcshape
