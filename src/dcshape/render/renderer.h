// Renderer: a diffusion curve image to pixels — rasterize the two sides of every curve, solve
// Laplace's equation for colour and blur, anti-alias the curve edges, blur.
//
// The object keeps its buffers, its multigrid hierarchy and the previous solution between
// calls: rendering the same document again after a small change of shape starts from the
// previous frame and needs few iterations (what the editor does while a handle is dragged).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "dcshape/model/document.h"
#include "dcshape/render/blur.h"
#include "dcshape/render/curve_raster.h"
#include "dcshape/render/image.h"
#include "dcshape/render/multigrid.h"
#include "dcshape/util/result.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

class WindowRenderer;

/// What lies around a window of a larger image: the solution of a render of the same document
/// that covers the window, usually at a coarser resolution. A window render takes the colour
/// (and σ) of its outermost ring of pixels from it, as Dirichlet values, and starts its solve
/// from it (so does a large render's cascade, from its half-size render).
struct Surroundings {
  const GridSystem* system = nullptr;         ///< the covering render's grid
  const std::vector<f4>* solution = nullptr;  ///< its solution, padded layout of `system`
  /// The window grid's pixel centre (i, j) (0-based pixel indices of the window's grid) lies at
  /// (ax·i + bx, ay·j + by) in `system`'s pixel indices.
  double ax = 1, bx = 0, ay = 1, by = 0;
  float sigma_factor = 1.0f;  ///< σ in the window's pixels = σ there × this
  /// The covering solution at window pixel (i, j): bilinear, clamped to the covering grid.
  f4 at(double i, double j) const;
};

struct RenderOptions {
  int width = 0;           ///< output columns; 0: the canvas width × scale
  int height = 0;          ///< output rows; 0: the canvas height × scale (or kept aspect)
  double scale = 1.0;      ///< used where width/height are 0
  bool blur = true;        ///< apply the blur stops
  bool antialias = true;   ///< coverage-weighted curve edges
  bool warm_start = true;  ///< start from the previous frame when the size is unchanged
  /// A cold render larger than this many pixels first renders at half the size (recursively)
  /// and starts from that solution, upsampled: nested iteration, about halving the work of a
  /// large export. 0 disables it.
  long long cascade_above_pixels = 1'000'000;
  /// After the cascade's upsampled guess (bilinear, so mixing the two sides of every curve):
  /// this many Gauss–Seidel sweeps over the pixels next to a curve and their 8 neighbours, or
  /// over the whole grid in parallel when those are over 1/8 of the image. 2048² renders,
  /// full-size iterations: poivron 7 → 5, lady_bug 8 → 5, roses 7 → 6, dolphin 8 → 8.
  /// 0 disables it; the convergence test is unchanged.
  int cascade_relax_sweeps = 4;
  /// Warm start: the previous frame's solution is first relaxed by Gauss–Seidel sweeps, so that
  /// the solver needs fewer iterations. When the curves touched few pixels (under 1/8 of the
  /// image): this many sweeps over the touched pixels and their 8 neighbours, where it is most
  /// wrong (a pixel the curve swept now belongs to the other side); poivron: 4.7 → 4.4
  /// iterations from 4 to 8 sweeps. 0 disables it. The solver's convergence test is unchanged.
  int warm_relax_sweeps = 8;
  /// Warm start when the curves touched many pixels (dense files): this many sweeps over the
  /// whole grid, in parallel (roses: 5.7 → 4.6 iterations). 0 disables it.
  int warm_smooth_sweeps = 4;
  /// Convergence test of a warm-started solve (R, G, B in colour units [0, 1], σ in output
  /// pixels): no pixel changes by more than this in one iteration. The default is the issue's
  /// definition of converged, 1/255 per pixel (σ: 0.05 px); a cold solve (an export, the first
  /// frame, any size change) meets the stricter solver.tolerance. While an image is dragged each
  /// frame starts from the last, so its error does not add up (render_bench prints it).
  f4 warm_tolerance = {1.0f / 255, 1.0f / 255, 1.0f / 255, 0.05f};
  long long max_pixels = 64LL * 1024 * 1024;  ///< refuse larger outputs (memory guard)
  /// true: keep every buffer for the next frame (a live view). false: a one-shot render (an
  /// export, `dcshape render`): the rasterizer's link table is freed once the system is built
  /// and the solver's work vectors once it has converged, so that the later stages reuse that
  /// memory instead of touching fresh pages (poivron at 2048²: the peak falls by a third, and
  /// on a virtual machine fresh pages cost more than the solve). The next frame still renders
  /// correctly, from a full rebuild.
  bool keep_work_memory = true;
  /// If set: another thread may store true to stop the render. It is read before and after
  /// the rasterization, before the final image, and after every solver iteration (also in the
  /// cascade's smaller renders); the stages in between run to their end. The render then
  /// returns the error "render cancelled", and the next one starts cold. A 2048² render of
  /// poivron returned 40–280 ms after the flag was set (the longest when set while its fresh
  /// buffers were being faulted in).
  const std::atomic<bool>* cancel = nullptr;
  /// Render only this rectangle of the output image (width, height, scale above give the whole
  /// image's size; the result is window.width × window.height and equals that part of the whole
  /// render within 1/255 per channel, docs/rendering.md). Empty: the whole image. A window needs
  /// the colours around it: without `surroundings`, render() solves a coarse whole image first
  /// and finer windows nested in it (WindowRenderer, window_renderer.h).
  PixelRect window;
  /// A window's surroundings, given by WindowRenderer to each nested level; nullptr for a
  /// window: render() makes them. Must outlive the render.
  const Surroundings* surroundings = nullptr;
  /// Nested window levels: each has `window_margin` pixels of its own resolution around the
  /// level below's window (the errors of the coarser boundary fade across it), resolution
  /// ratio `window_ratio` between levels, and the coarsest level is the whole image reduced
  /// by powers of the ratio to at most `window_base_pixels` (docs/rendering.md measures them).
  int window_margin = 96;
  int window_ratio = 2;
  long long window_base_pixels = 1 << 18;
  /// The document is unchanged since the last window render of the same image size: its
  /// coarsest level is reused as it is, not solved again (the tiles of one export, a view that
  /// only pans). Every window then depends on its own place alone, whatever was rendered before.
  bool window_reuse_base = false;
  /// The tiles of a poster (render_in_tiles): the blur stack's coarse levels (σ ≥ 32 px) made
  /// once for the whole image, so that a tile holds only the finer levels' reach (about 66 px)
  /// around it. With `blur_into`, a window render only adds its part of their input (pass 1;
  /// the image it returns is not the final one); with `blur_from`, it reads them (pass 2).
  SharedBlurLevels* blur_into = nullptr;
  const SharedBlurLevels* blur_from = nullptr;
  /// Set by WindowRenderer for its finest level: what compose_image's blur does (its x, y are
  /// the grid's corner, filled in by the renderer). Leave it empty.
  BlurWindow blur_window;
  MultigridOptions solver;
  RasterOptions raster;    ///< width/height/scale/offset here are ignored (taken from above)
};

struct RenderStats {
  int width = 0, height = 0;  ///< of the grid solved (a window: its size)
  double raster_ms = 0, setup_ms = 0, solve_ms = 0, finish_ms = 0, total_ms = 0;
  std::size_t crossings = 0;  ///< cut links found
  SolveStats solve;
  bool warm = false;  ///< the solve started from the previous frame (warm_tolerance applied)
};

/// Control points farther out than this (pixels) are refused by the renderer: beyond it float
/// rasterization loses the sub-pixel precision the cuts need.
inline constexpr double kMaxRenderCoordinate = 1e9;

/// Every control point finite and within ±kMaxRenderCoordinate; else an Error naming the path
/// and point (1-based). Documents from the readers always pass (they refuse more); this guards
/// documents built or deformed in code, so that NaN never reaches the rasterizer.
Status check_renderable(const Document& doc);

/// The message of a render stopped through RenderOptions::cancel.
inline constexpr const char* kRenderCancelled = "render cancelled";

/// An Error naming the window unless `window` is non-empty and inside an image of that size.
Status check_window(PixelRect window, int image_width, int image_height);

/// The largest image side accepted (a window's whole image too): pixel indices stay in int.
inline constexpr int kMaxImageSide = 1 << 24;

/// Output size for `doc` under `options` (width, height ≥ 1; with a window, the whole image's),
/// or an Error if too large: over max_pixels (a window: its own pixels) or kMaxImageSide.
Result<std::pair<int, int>> output_size(const Document& doc, const RenderOptions& options);

/// The whole image's size for `doc` under `options` (its width, height or scale), whatever its
/// window and max_pixels: what a tiled render or a window cuts up. An Error only past
/// kMaxImageSide or for a bad scale.
Result<std::pair<int, int>> whole_image_size(const Document& doc, const RenderOptions& options);

class Renderer {
 public:
  /// threads ≤ 0: all hardware threads.
  explicit Renderer(int threads = 0);
  /// A renderer that shares another's threads.
  explicit Renderer(std::shared_ptr<ThreadPool> pool);
  ~Renderer();

  /// Renders `doc` to an RGB float image (values in [0, 1]): the whole image, or
  /// options.window of it.
  Result<Image> render(const Document& doc, const RenderOptions& options = {});

  /// The solve alone (no final image: raster, operator, solve); solution() holds the result.
  /// What a coarser level of a window render needs.
  Status solve(const Document& doc, const RenderOptions& options) { return solve_frame(doc, options); }

  /// The same into `out` (width × height × 3), reusing its storage when the size is unchanged:
  /// what a live view calls every frame, so that no frame allocates or clears a new image.
  Status render_into(const Document& doc, const RenderOptions& options, Image& out);

  /// Statistics of the last render().
  const RenderStats& stats() const { return stats_; }
  /// The discrete system of the last render (for oracle tests and the direct-solve baseline).
  const GridSystem& system() const { return system_; }
  /// The last solution, padded layout (4 channels: R, G, B, blur σ).
  const std::vector<f4>& solution() const { return solution_; }
  /// Forget the previous frame: the next render starts cold.
  void reset_warm_start() { solution_.clear(); }
  ThreadPool& pool() { return *pool_; }

 private:
  // render_into without the final image: raster, operator, solve (fills stats_ but the finish
  // and total times). The cascade's half-size renders need only the solution.
  Status solve_frame(const Document& doc, const RenderOptions& options);
  // Starts a cold solve of a large image from a half-size render (see cascade_above_pixels).
  void cascade_initial_guess(const Document& doc, const RenderOptions& options);
  // A window's starting guess: its surroundings sampled at every pixel.
  void guess_from_surroundings(const Surroundings& around);
  // Window edges inside the image: the outermost row or column of the grid on such an edge is
  // a ring of known values (the surroundings' there); it is folded into its inner neighbours'
  // Dirichlet terms and decoupled. restore_window_edges() undoes every change before the next
  // rasterization (which adds to the terms it leaves and restores only the links it cut).
  void fold_window_edges(const Surroundings& around, PixelRect window, int full_width, int full_height);
  void restore_window_edges();
  struct EdgeChange {
    enum Array { kWx, kWy, kDir, kRhs } array;
    std::size_t index;
    f4 value;  // before the change (a float array's in value[0])
  };
  std::vector<EdgeChange> edge_log_;
  // The placement of the last frame: the whole image's size and the window solved.
  int frame_full_width_ = 0, frame_full_height_ = 0;
  PixelRect frame_window_;
  std::unique_ptr<WindowRenderer> windows_;  // render()'s nested levels for a window

  std::shared_ptr<ThreadPool> pool_;
  CurveRasterizer rasterizer_;
  GridSystem system_;
  EdgeCoverage coverage_;
  MultigridSolver solver_;
  std::vector<f4> solution_;
  RenderStats stats_;
  bool operator_ready_ = false;
  std::vector<float> sigma_;     // per-pixel blur σ of the last frame (scratch)
  std::vector<std::uint32_t> relax_mark_;  // warm relaxation: pixels already in the band
  std::uint32_t relax_generation_ = 0;
  std::vector<std::size_t> relax_band_;  // the pixels relaxed, red ones first
  std::vector<float> relax_inv_;         // their inverse diagonals
  // Gauss–Seidel sweeps of solution_ over the changed pixels and their neighbours.
  void relax_changed_pixels(int sweeps);
  // Relaxes a starting guess (the previous frame, the cascade's): band_sweeps over the changed
  // pixels when they are few (serial, cheap), else grid_sweeps over the whole grid (parallel).
  void relax_guess(bool few_changed, int band_sweeps, int grid_sweeps);
  // The exit of a cancelled render: forgets the solution and the solver's hierarchy, returns
  // kRenderCancelled.
  Status stop_cancelled();
  VariableBlur blur_;  // solver_ holds the hierarchy of system_ as last rasterized
};

/// Composes the final image from a solution into `out` (resized to width × height × 3):
/// anti-aliased edges (if `coverage`), then the blur (if `blur`; `blur_window` for a window
/// whose coarse blur levels are shared). `solution` is in the padded layout of `system`;
/// `sigma` is scratch space (width·height floats when blurring).
void compose_image(const GridSystem& system, const std::vector<f4>& solution,
                   const EdgeCoverage* coverage, VariableBlur* blur, ThreadPool* pool, Image& out,
                   std::vector<float>& sigma, const BlurWindow& blur_window = {});

}  // namespace dcshape
