// Spatially varying Gaussian blur: the final step of diffusion curve rendering (Orzan et al.
// 2008, Sec. 4): every pixel is blurred with its own σ, the diffused blur value.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "dcshape/render/image.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// Blurs `image` (RGB float, width × height × 3) in place with a Gaussian whose σ varies per
/// pixel: `sigma` has width·height entries in output pixels (row-major, unpadded).
///
/// Method (the blur-stack scheme of Orzan et al. 2008): the image is blurred at the σ levels
/// 0, 0.5, 1, 2, 4, … up to max(sigma), and each pixel interpolates linearly in σ between the
/// two levels that bracket its own σ. Levels up to 2 are exact separable Gaussians at full
/// resolution, each blurred from the one before (Gaussians compose in quadrature); from 4 on,
/// every level is computed at half the previous level's resolution (2 × 2 averaging, then the
/// Gaussian that brings the variance to σ²) and read back bilinearly, so all levels together
/// cost about as much as one full-resolution pass. Edges are clamped. An image whose σ stays
/// below 0.05 everywhere is left unchanged.
class VariableBlur {
 public:
  void apply(Image& image, const std::vector<float>& sigma, ThreadPool* pool = nullptr);

 private:
  // Scratch, kept between calls: the reduced-resolution levels and the result.
  std::vector<Image> levels_;
  Image result_;
  // Per pixel: its hat position among the levels (level k weighs max(0, 1 − |k − position|));
  // per row: the lowest and highest level any of its pixels takes a weight from.
  std::vector<float> position_;
  std::vector<std::pair<int, int>> row_levels_;
};

/// One-shot form of VariableBlur::apply.
void variable_blur(Image& image, const std::vector<float>& sigma, ThreadPool* pool = nullptr);

/// Blurs `image` in place with one separable Gaussian of standard deviation σ (pixels),
/// kernel radius ⌈3σ⌉, edges clamped. σ ≤ 0 leaves it unchanged.
void gaussian_blur(Image& image, double sigma, ThreadPool* pool = nullptr);

}  // namespace dcshape
