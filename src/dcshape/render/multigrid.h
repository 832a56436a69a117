// MultigridSolver: solves a GridSystem by conjugate gradients preconditioned with an
// aggregation multigrid V-cycle, for the four channels at once.
//
// Coarse levels are Galerkin products P^T A P of the fine operator with piecewise-constant 2×2
// aggregation (Braess 1995; Notay 2010), so every level is again a 5-point operator whose links
// are sums of fine links: a cut stays a cut on the coarse grids, and colour does not leak
// across curves through the coarse correction. The smoother is red-black Gauss–Seidel,
// symmetric (red-black before, black-red after), so the V-cycle is an SPD preconditioner.
// The solve is warm-started from the caller's previous solution: while an image is dragged
// the solution changes little and a few iterations suffice.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "dcshape/render/grid_system.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

struct MultigridOptions {
  int pre_smooth = 1;            ///< red-black sweeps before each restriction
  int post_smooth = 1;           ///< black-red sweeps after each prolongation
  int coarsest_unknowns = 64;    ///< stop coarsening below this many pixels; dense Cholesky there
  float coarse_scale = 1.6f;     ///< over-correction of the piecewise-constant coarse correction
  int max_iterations = 200;
  /// Converged when no pixel changes by more than this in one iteration, per channel:
  /// R, G, B in colour units [0, 1], blur in output pixels.
  f4 tolerance = {0.5f / 255, 0.5f / 255, 0.5f / 255, 0.01f};
  int parallel_min_pixels = 16384;  ///< levels smaller than this run on the calling thread
  /// Called after every iteration with the iteration count and the largest change (R, G, B, σ);
  /// for progress lines. May be empty.
  std::function<void(int iteration, f4 max_update)> on_iteration;
  /// If set: read after every iteration; once true, solve() stops (SolveStats::cancelled) and
  /// `u` holds the unconverged iterate. For a render another thread may cancel.
  const std::atomic<bool>* cancel = nullptr;
};

struct SolveStats {
  int iterations = 0;
  bool converged = false;
  bool cancelled = false;  ///< stopped by MultigridOptions::cancel before converging
  f4 max_update = {0, 0, 0, 0};  ///< of the last iteration, per channel
  int levels = 0;
};

class MultigridSolver {
 public:
  explicit MultigridSolver(MultigridOptions options = {});
  ~MultigridSolver();
  MultigridSolver(MultigridSolver&&) noexcept;
  MultigridSolver& operator=(MultigridSolver&&) noexcept;

  /// Builds the level hierarchy for the links and Dirichlet terms of `system` (not its rhs).
  /// Cost O(width · height); call again whenever the curves move. The finest level reads
  /// `system`'s links and Dirichlet terms in place (no copy): keep it alive, and pass the same
  /// system to update_operator and solve.
  void set_operator(const GridSystem& system, ThreadPool* pool = nullptr);

  /// Incremental set_operator: only the pixels in `changed` (padded indices: every pixel whose
  /// Dirichlet term or links differ from the system of the last set/update) are recomputed on
  /// each level. Cost O(|changed| + coarsest²). Returns false (and does nothing) if the size
  /// differs from the last set_operator; call set_operator then.
  bool update_operator(const GridSystem& system, const std::vector<std::size_t>& changed);

  /// Solves A u = system.rhs. `u` holds the initial guess on entry (resized and zeroed if its
  /// size does not match) and the solution on return; padded layout as in GridSystem.
  SolveStats solve(const GridSystem& system, std::vector<f4>& u, ThreadPool* pool = nullptr);

  /// `sweeps` red-black Gauss–Seidel sweeps of u toward A u = system.rhs on the finest grid
  /// (padded layout; the operator of the last set/update_operator), in parallel: a cheap
  /// relaxation of a warm start before solve().
  void smooth(const GridSystem& system, std::vector<f4>& u, int sweeps, ThreadPool* pool = nullptr);

  /// Frees the conjugate-gradient vectors kept between solves (three times the solution's
  /// size); the next solve allocates them again. For one-shot renders.
  void release_work_vectors();

  /// u ← M⁻¹ r: one V-cycle from a zero guess (exposed for tests of the preconditioner).
  void apply_preconditioner(const std::vector<f4>& r, std::vector<f4>& z, ThreadPool* pool);

  const MultigridOptions& options() const { return options_; }
  MultigridOptions& options() { return options_; }

 private:
  struct Level;
  static void aggregate(const Level& fine, Level& coarse, int I, int J);
  void factor_coarsest();
  void vcycle(int level, ThreadPool* pool);
  void precondition_in_place(std::vector<f4>& r, std::vector<f4>& z, ThreadPool* pool);
  struct RowSum;
  // The steps of solve()'s conjugate gradients on level 0, rows in parallel, with the work
  // vectors r_, p_ and q_ (q_ holds z = M⁻¹ r between the preconditioning and the next A p).
  template <class RowBody>
  RowSum reduce_rows(RowBody&& row_body, ThreadPool* pool);
  bool dot_from_vcycle(RowSum& out) const;
  RowSum start_iteration(const GridSystem& system, const std::vector<f4>& u, ThreadPool* pool);
  RowSum apply_to_direction(ThreadPool* pool);
  RowSum step_along_direction(f4 alpha, std::vector<f4>& u, ThreadPool* pool);
  RowSum precondition_residual(ThreadPool* pool);
  void next_direction(f4 beta, ThreadPool* pool);

  MultigridOptions options_;
  std::vector<std::unique_ptr<Level>> levels_;
  std::vector<double> coarse_factor_;  // dense Cholesky of the coarsest level, n × n column-major
  int coarse_n_ = 0;
  std::vector<f4> r_, p_, q_;  // conjugate-gradient work vectors, kept between solves
  std::array<double, 4> level0_dot_{};  // r·z formed by the last V-cycle's final sweeps
  std::vector<std::array<double, 4>> row_dots_;  // its parts, per row of level 0
  std::vector<RowSum> row_sums_;  // the conjugate-gradient dot products' parts, per row
  bool level0_dot_valid_ = false;
};

}  // namespace dcshape
