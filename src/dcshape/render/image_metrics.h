// How alike two pictures are: PSNR and SSIM over R, G and B, as image-processing tools report
// them (the tracer's report, `dcshape bench trace`).
#pragma once

#include "dcshape/render/image.h"

namespace dcshape {

/// Mean structural similarity (Wang, Bovik, Sheikh & Simoncelli 2004) of two 8-bit RGB(A)
/// images of equal size, over R, G and B: an 11 × 11 Gaussian window of σ = 1.5 px (reflected
/// at the edges), C₁ = (0.01·255)², C₂ = (0.03·255)², population (not sample) variances, the map
/// averaged without a border of 5 pixels, then over the channels: what scikit-image's
/// structural_similarity(a, b, channel_axis=2, gaussian_weights=True, sigma=1.5,
/// use_sample_covariance=False, data_range=255) gives. In [−1, 1]; 1 for equal images. Images
/// under 11 × 11 pixels are averaged over all their pixels.
double ssim_rgb(const Image8& a, const Image8& b);

}  // namespace dcshape
