// How blurred an edge is, from the picture's profile across it.
//
// Across a step of colour blurred by a Gaussian of σ, the picture's derivative is that
// Gaussian: its second moment is σ² (plus what the pixels' own sampling adds, a fixed amount
// measured on sharp edges and taken off). The profile is read along the chain's normal at
// every point (bilinear, half-pixel steps), projected on the colour difference between the two
// sides, and the derivative's central lobe measured; a chain's blur is the median over its
// points whose contrast is large enough to tell.
#pragma once

#include <vector>

#include "dcshape/model/vec2.h"
#include "dcshape/render/image.h"

namespace dcshape {

struct EdgeBlurOptions {
  double min_contrast = 0.06;  ///< colour distance (0 … √3) between the sides below which a point is not measured
  double max_sigma = 8.0;      ///< pixels
  int stride = 2;              ///< measure every stride-th point of the chain
};

/// What an edge is like across it.
struct EdgeProfile {
  double sigma = -1.0;     ///< blur σ, pixels (≥ 0), or −1 where it cannot be told
  double contrast = 0.0;   ///< colour distance between its two sides (R, G, B in [0, 1])
};

/// The edge along `chain` (canvas pixels, ≥ 2 points) in `picture` (width × height × 3,
/// [0, 1]): the medians over its points of the σ (over the points where it can be told; −1 if
/// none) and of the contrast.
EdgeProfile chain_profile(const Image& picture, const std::vector<Vec2>& chain, const EdgeBlurOptions& options = {});

/// The σ of `chain_profile`.
double chain_blur(const Image& picture, const std::vector<Vec2>& chain, const EdgeBlurOptions& options = {});

/// The edge through `at` with unit normal `normal`, sampled `reach` pixels either side: its σ
/// (−1 where its contrast is under options.min_contrast or its derivative's lobe runs off the
/// samples) and its contrast.
EdgeProfile edge_profile_at(const Image& picture, Vec2 at, Vec2 normal, double reach, const EdgeBlurOptions& options = {});

}  // namespace dcshape
