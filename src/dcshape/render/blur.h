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
/// The σ levels of the blur stack: 0, 0.5, 1, 2, 4, …; level k for k ≥ 1 is 0.5 · 2^(k−1).
inline double blur_level_sigma(int k) { return k == 0 ? 0.0 : 0.5 * double(1 << (k - 1)); }
/// The resolution factor of level k: 1 up to σ = 2, then 2, 4, … (level k at 1/f resolution).
inline int blur_level_factor(int k) { return k < 4 ? 1 : 1 << (k - 3); }

/// The coarse levels of the blur stack of one large image, shared by its windows (the tiles of
/// a poster), so that a window need not be solved over the coarse levels' reach around it.
/// Made in two passes: every window adds its part of the first shared level's input (the 2 × 2
/// average of the level before it, over the window's own pixels) to `input`; then finish()
/// makes the levels from it as the whole image's blur would.
struct SharedBlurLevels {
  int first = 7;                    ///< the first shared level (7: σ = 32 px, 1/16 resolution)
  int image_width = 0, image_height = 0;  ///< the whole image, pixels
  Image input;                      ///< the first level's input, at its resolution (pass 1)
  float max_sigma = 0.0f;           ///< the largest σ any window had (pass 1)
  std::vector<Image> levels;        ///< levels first, first + 1, …, whole image (after finish)
  /// Sizes `input` for an image_width × image_height image (the downsampling's sizes: each
  /// halving rounds up).
  void start(int width, int height, ThreadPool* pool = nullptr);
  /// Blurs `input` into the levels up to the first at or above max_sigma.
  void finish(ThreadPool* pool = nullptr);
};

/// What a window's blur does with shared levels: pass 1 fills `into`'s input over `tile` (whole
/// image pixels, corners on multiples of the first shared level's factor), pass 2 reads `from`.
/// The window's own pixel (0, 0) is the whole image's (x, y); x and y are multiples of that
/// factor too.
struct BlurWindow {
  int x = 0, y = 0;
  SharedBlurLevels* into = nullptr;
  PixelRect tile;
  const SharedBlurLevels* from = nullptr;
};

class VariableBlur {
 public:
  void apply(Image& image, const std::vector<float>& sigma, ThreadPool* pool = nullptr);
  /// The same for a window of a larger image whose coarse levels are shared (`window`): the
  /// levels from window.from->first on are read from it (pass 2), or, with window.into, the
  /// first shared level's input is added to it over window.tile and the image is left as it is
  /// (pass 1).
  void apply(Image& image, const std::vector<float>& sigma, ThreadPool* pool, const BlurWindow& window);
  /// The transpose of apply(image, sigma) (a whole image, no shared levels), in place: for the
  /// same σ field, ⟨apply(x), y⟩ = ⟨x, apply_transpose(y)⟩ for all images x and y (to float
  /// round-off). The blur is linear in the image for a fixed σ, so a least-squares fit of
  /// colours through the render needs it (trace/stop_operator.h). Plain loops: about 3 times
  /// the cost of apply.
  void apply_transpose(Image& image, const std::vector<float>& sigma, ThreadPool* pool = nullptr);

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
