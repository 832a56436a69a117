// WindowRenderer: a window of a large image, at its full resolution, without rendering the rest.
//
// The colour at a pixel depends on every curve of the canvas, so a window cannot be solved on
// its own. The scheme (docs/rendering.md, "Windows, views and tiles"): nested levels. The
// coarsest level is the whole image reduced by powers of `window_ratio` until it has at most
// `window_base_pixels`; each finer level is solved only on the window it must cover, grown by
// `window_margin` pixels, with Dirichlet values one pixel beyond its edges taken from the level
// above (bilinear), and starts its solve from that level's solution. The finest level is the
// requested window grown by the blur's reach (3 σ of the coarsest blur level it uses, from the
// σ the base level finds there) and by the margin, its corner aligned with the blur pyramid's
// coarsest reduced grid, so that the blur takes the same steps as in the whole image; the
// window is cut from it. Errors of a coarser level's boundary fade across the margins, and a
// curve next to an edge holds its own values: the window equals the whole render within 1/255
// (tests/render/window_render_test.cpp measures the largest difference).
#pragma once

#include <memory>
#include <vector>

#include "dcshape/render/renderer.h"

namespace dcshape {

class WindowRenderer {
 public:
  explicit WindowRenderer(std::shared_ptr<ThreadPool> pool);
  ~WindowRenderer();

  /// Renders options.window (non-empty, inside the image that options' width/height/scale
  /// describe) of `doc` into `out` (window.width × window.height × 3, RGB in [0, 1]). Levels
  /// keep their solutions: the next call with the same image size and window starts warm (a
  /// drag), a moved window starts from the coarser levels.
  Status render(const Document& doc, const RenderOptions& options, Image& out);

  /// One level of the last render, coarsest first; the last is the requested window's.
  struct Level {
    int full_width = 0, full_height = 0;  ///< the level's whole image
    PixelRect window;                     ///< the part of it solved
    int iterations = 0;
    bool warm = false;
    double ms = 0;
  };
  const std::vector<Level>& levels() const { return levels_; }
  /// The finest level's statistics; total_ms covers every level and the cut.
  const RenderStats& stats() const { return stats_; }

 private:
  std::shared_ptr<ThreadPool> pool_;
  std::vector<std::unique_ptr<Renderer>> renderers_;  // coarsest first
  std::vector<Surroundings> around_;
  std::vector<Level> levels_;
  Image level_image_;
  // The last finest window, and the whole image and requested window it was made for.
  PixelRect last_finest_;
  std::pair<int, int> last_full_{0, 0};
  PixelRect last_window_;
  RenderStats stats_;
};

/// How far (pixels) the blur of a pixel whose σ is `sigma` (pixels) reaches into the image
/// around it: 3 σ of the coarsest level of VariableBlur's stack it uses, and two of that level's
/// pixels; 0 when σ < 0.05 (no blur).
/// `align` receives the resolution factor of the coarsest level used (a window's corner on a
/// multiple of it takes the same 2 × 2 steps as the whole image).
int blur_reach(double sigma, int* align);

}  // namespace dcshape
