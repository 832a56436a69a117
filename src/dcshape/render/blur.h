// Spatially varying Gaussian blur: the final step of diffusion curve rendering (Orzan et al.
// 2008, Sec. 4): every pixel is blurred with its own σ, the diffused blur value.
#pragma once

#include <vector>

#include "dcshape/render/image.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// Blurs `image` (RGB float, width × height × 3) in place with a Gaussian whose σ varies per
/// pixel: `sigma` has width·height entries in output pixels (row-major, unpadded).
/// Method: the image is blurred at the σ levels 0, 0.5, 1, 2, 4, … up to max(sigma) (exact
/// separable Gaussians, edges clamped), and each pixel interpolates linearly in σ between the
/// two levels that bracket its own σ (the pyramid scheme of Orzan et al. 2008). An image whose σ
/// stays below 0.05 everywhere is left unchanged.
void variable_blur(Image& image, const std::vector<float>& sigma, ThreadPool* pool = nullptr);

/// Blurs `image` in place with one separable Gaussian of standard deviation σ (pixels),
/// kernel radius ⌈3σ⌉, edges clamped. σ ≤ 0 leaves it unchanged.
void gaussian_blur(Image& image, double sigma, ThreadPool* pool = nullptr);

}  // namespace dcshape
