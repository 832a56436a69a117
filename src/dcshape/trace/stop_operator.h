// StopOperator: a document's render as a linear function of its colour stops, and the
// transpose of that function: what the tracer's least-squares colour fit runs on
// (trace/color_fit.h, docs/tracing.md).
//
// For a fixed geometry and blur, every step of the render is linear in the colours: the
// rasterizer's Dirichlet terms are weighted sums of the side colours at the crossings, which
// interpolate the stops linearly in u; the Laplace solve is linear; the anti-aliasing of the
// curve edges mixes a pixel with the colour across the curve; the blur is linear for a fixed σ
// field. So the image is M·c for a sparse-times-solve operator M and the knot colours c
// (K × 3), and Mᵀ is the same chain backwards — the solve is symmetric, so one solve each way.
//
// The terms are taken from the renderer's own rasterizer, fed a probe document whose colours
// are not colours but where they were read: R = u, G = the path's index, B = the side. So M is
// the renderer's operator, not a second implementation of it; it differs from `dcshape render`
// of the fitted document only where a knot falls inside a flattened chord (the renderer reads
// the stops at the chord's ends and interpolates between them).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/render/blur.h"
#include "dcshape/render/curve_raster.h"
#include "dcshape/render/grid_system.h"
#include "dcshape/render/image.h"
#include "dcshape/render/multigrid.h"
#include "dcshape/trace/knots.h"
#include "dcshape/util/result.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// K × 3 knot colours (R, G, B), in colour units [0, 1] (a stop's value / 255).
using KnotColors = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct StopOperatorOptions {
  /// Conjugate-gradient iterations of each solve (multigrid-preconditioned, from zero). A fixed
  /// count, not a tolerance: the operator's accuracy is then relative to its input, whatever its
  /// scale, and its cost fixed. 12 iterations reduce the error about 10⁴-fold on the bundled
  /// examples and the traced photographs (tests/trace/stop_operator_test.cpp measures it).
  int solve_iterations = 12;
  bool antialias = true;  ///< the renderer's edge coverage, as `dcshape render`
  /// Per-pixel blur σ (width·height, output pixels, row-major), the renderer's σ field of the
  /// document (blur_field()); empty: no blur.
  std::vector<float> sigma;
};

class StopOperator {
 public:
  explicit StopOperator(std::shared_ptr<ThreadPool> pool);
  ~StopOperator();

  /// Builds M for the geometry of `doc` (its colour stops are ignored; Neumann sides are kept)
  /// with the colours at `knots` (one Side per path), on the canvas's grid: doc.width ×
  /// doc.height pixels, as `dcshape render` at scale 1. An Error if the document cannot be
  /// rendered (check_renderable) or the canvas is empty.
  Status prepare(const Document& doc, const KnotSet& knots, StopOperatorOptions options = {});

  /// out = M·c: the render of the knot colours `c` (K × 3), width × height × 3.
  void apply(const KnotColors& c, Image& out);
  /// g = Mᵀ·r for an image r (width × height × 3): g is K × 3.
  void apply_transpose(const Image& r, KnotColors& g);

  /// Per knot k: sum[k] = Σ w·picture(p) and weight[k] = Σ w over the Dirichlet terms (pixel p,
  /// weight w = 1/θ times the knot's interpolation weight) that read it — what the render pins
  /// next to the curves. `picture`: width × height × 3; sum: K × 3; weight: K.
  void term_sums(const Image& picture, KnotColors& sum, std::vector<double>& weight) const;

  int width() const { return system_.width; }
  int height() const { return system_.height; }
  int knot_count() const { return knots_; }
  /// Pixels with a Dirichlet term (next to a curve), and the number of terms.
  std::size_t dirichlet_pixel_count() const { return row_pixel_.size(); }
  std::size_t term_count() const { return entries_.size(); }
  /// Solves done so far (two per apply + apply_transpose pair).
  long long solve_count() const { return solves_; }

 private:
  struct Entry {
    int knot;
    float weight;
  };
  struct EdgePixel {
    std::uint32_t padded;    // the pixel's padded index
    std::uint32_t flat;      // y·width + x
    float coverage;          // the share of its square across the curve
    std::int32_t neighbour;  // padded index of the pixel across (Neumann far side), or −1
    int k0, k1;              // else the far side's colour: w0·c[k0] + w1·c[k1]
    float w0, w1;
  };
  void solve(std::vector<f4>& rhs_in_solution_out);

  std::shared_ptr<ThreadPool> pool_;
  StopOperatorOptions options_;
  GridSystem system_;
  MultigridSolver solver_;
  int knots_ = 0;
  // Dirichlet rows: row i is padded pixel row_pixel_[i], its entries [row_start_[i], row_start_[i+1]).
  std::vector<std::uint32_t> row_pixel_;
  std::vector<std::uint32_t> row_start_;
  std::vector<Entry> entries_;
  // The same transposed: knot k's (row, weight) pairs [knot_start_[k], knot_start_[k+1]).
  std::vector<std::uint32_t> knot_start_;
  std::vector<std::pair<std::uint32_t, float>> knot_entries_;
  std::vector<EdgePixel> edges_;
  VariableBlur blur_;
  std::vector<f4> work_;  // padded, the solve's right-hand side and solution
  Image scratch_;
  long long solves_ = 0;
};

/// The blur σ the renderer would apply at each pixel of `doc` rendered at scale 1: its blur
/// stops diffused (the solution's fourth channel), width·height floats, row-major; empty when
/// the document has no blur stops. An Error when the render fails.
Result<std::vector<float>> blur_field(const Document& doc, std::shared_ptr<ThreadPool> pool);

}  // namespace dcshape
