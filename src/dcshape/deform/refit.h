// RefitSystem: the joint least-squares refit of every cubic segment to its deformed samples, with
// C0 at every joint and junction and C1 where the rest shape was smooth (the paper's Eq. 4–5).
//
// Index: RefitOptions · RefitStats · RefitSystem (build: lay_out · tabulate_bernstein · constraints ·
// substitute · factor; solve · map_columns) · refit_error.
//
// Unknowns are the control points of every path, numbered path by path (row = point_index).
// Within a path consecutive segments share their joint point, so C0 at joints is built in. The
// other constraints are linear and are eliminated (a null-space substitution, equivalent to the
// paper's Lagrange multipliers but with a smaller, positive definite system):
//   - C0 at a junction: every end other than the first equals the first plus the deformed gap
//     between their samples (zero when the ends coincide at rest, or with `snap`);
//   - C1 at a smooth joint or smooth junction pair with handle vectors h_e, h_f (from the shared
//     point toward each side's neighbour): h_e' = Q·h_f' where Q = h_e / h_f at rest, a complex
//     number, i.e. a rotation-and-scale. For tangents that are exactly collinear at rest Q is a
//     negative real, so the deformed tangents stay exactly parallel with the same length ratio;
//     a joint classified smooth within the angle tolerance but with a small kink keeps its kink
//     (with `snap`, Q = −|h_e|/|h_f| makes it exactly C1 instead).
// These choices make the refit exact on the rest shape (identity gives back the input) and
// equivariant under any similarity (moving every handle the same way moves the picture rigidly).
// Points are complex numbers x + iy (deform/affine.h): the refit is complex-linear in the samples.
//
// Energy: Σ_j η_j/(n+1) Σ_k |B(k/n)·P_j − p'_jk|², η_j the rest arc length of segment j (floored at
// `min_segment_weight` so a zero-length segment still has an energy).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <functional>
#include <memory>
#include <vector>

#include "dcshape/deform/affine.h"
#include "dcshape/mesh/bind_mesh.h"
#include "dcshape/model/junctions.h"
#include "dcshape/util/result.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

struct RefitOptions {
  /// false: keep the rest shape's sub-tolerance gaps and kinks (identity is exact). true: close
  /// every junction exactly and make every smooth joint exactly C1 (changes the rest slightly).
  bool snap = false;
  double min_segment_weight = 1e-3;  ///< η floor, pixels
};

struct RefitStats {
  int points = 0;          ///< control points (rows of the map)
  int free_points = 0;     ///< unknowns after elimination
  int c0_constraints = 0;  ///< junction ends tied to their junction's first end
  int c1_constraints = 0;  ///< handles tied to their smooth partner
  bool complex_coupling = false;  ///< some Q is not real (a kinked smooth joint): x and y couple
  double factor_seconds = 0;
};

/// A sparse list of (column, value) pairs: one row of a sample matrix.
using SparseRow = std::vector<std::pair<int, Complex>>;
/// Fills `row` (given empty) with the non-zero entries of sample s's row.
using SampleRowFn = std::function<void(int s, SparseRow& row)>;

class RefitSystem {
 public:
  /// `rest`: the document at rest; `topology` = find_topology(rest); `samples`: the sample layout
  /// (SampleMap: n + 1 samples per segment at t = k/n, path by path). Errors: a layout that does
  /// not match the document, a singular system (reported, never NaN).
  /// `fixed_paths` (#paths flags, or empty): paths outside a region of interest. Their points,
  /// and at every junction one of their ends is in, the other paths' ends there (C0 with the
  /// fixed path) and, in a smooth pair with a fixed end, the other end's handle (its tangent
  /// keeps its direction and length), are eliminated with no terms: the linear part of the
  /// refit (map_columns) is zero there, so a deformation leaves them at rest exactly. solve()
  /// gives their rest positions.
  static Result<RefitSystem> build(const Document& rest, const Topology& topology, const SampleMap& samples,
                                   const RefitOptions& options = {},
                                   const std::vector<unsigned char>& fixed_paths = {});

  int point_count() const { return int(path_base_.back()); }
  int sample_count() const { return sample_count_; }
  /// Row of control point i of path p.
  int point_index(int path, int i) const { return path_base_[std::size_t(path)] + i; }
  const RefitStats& stats() const { return stats_; }

  /// Refits deformed samples (#samples, the layout's order, pixels) → control points (#points,
  /// row order, pixels). Solves with the stored factorization. Held points (fixed_paths) are
  /// at rest whatever their samples say.
  std::vector<Vec2> solve(const std::vector<Vec2>& deformed, ThreadPool* pool = nullptr) const;

  /// The refit applied to C sample columns at once: with M the #samples × C complex matrix whose
  /// row s is given by `row(s, out)`, returns the #points × C matrix G with column c = refit of
  /// column c of M (row-major). Used to precompute the linear map handles → control points.
  /// Held points' rest positions are left out (their rows are zero): it is the linear part.
  Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> map_columns(
      int C, const SampleRowFn& row, ThreadPool* pool = nullptr) const;

  RefitSystem(RefitSystem&&) = default;
  RefitSystem& operator=(RefitSystem&&) = default;

 private:
  RefitSystem() = default;
  using SpC = Eigen::SparseMatrix<Complex>;
  struct Segment {
    int first_point = 0;   ///< row of its control point 0
    int first_sample = 0;  ///< index of its sample k = 0
    double weight = 0;     ///< η_j / (n + 1)
  };
  std::vector<int> path_base_;  ///< #paths + 1
  std::vector<Segment> segments_;
  std::vector<std::vector<int>> path_segments_;  ///< [path] → indices into segments_
  int n_ = 0;                ///< samples per segment − 1
  int sample_count_ = 0;
  std::vector<double> bern_;  ///< (n+1) × 4 Bernstein values at k/n
  double gram_[4][4] = {};     ///< Σ_k B_l B_m at k/n
  SpC T_;                      ///< #points × #free: X = T z + E p'
  SpC E_;                      ///< #points × #samples (row-major use: few rows non-empty)
  std::vector<int> e_rows_;    ///< rows of E that are not empty
  std::vector<std::pair<int, Vec2>> fixed_rows_;  ///< points held at rest, and where that is
  /// #points (empty without held points): each point's part that comes from held points' rest
  /// positions, X = T z + E p' + K; map_columns (the linear part) leaves it out, solve adds it.
  std::vector<Complex> constant_;
  Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> fit_columns(
      int C, const SampleRowFn& row, ThreadPool* pool, bool with_constant) const;
  std::unique_ptr<Eigen::SimplicialLDLT<SpC>> solver_;
  RefitStats stats_;

  // build's steps, in order (refit.cpp).
  /// A point's definition before substitution (eliminated: a combination of other points and
  /// samples; else a free variable).
  struct Definition {
    bool eliminated = false;
    std::vector<std::pair<int, Complex>> points;   ///< (row, coefficient)
    std::vector<std::pair<int, Complex>> samples;  ///< (sample, coefficient)
  };
  /// path_base_, segments_ (with their arc-length weights) from the document and the layout.
  Status lay_out(const Document& rest, const SampleMap& samples, const RefitOptions& options);
  /// bern_ and gram_ at t = k/n.
  void tabulate_bernstein();
  /// The C0 ties at junctions and the handle ties h_e' = Q h_f' at smooth joints and junction
  /// pairs, as definitions of the points they eliminate (#points).
  std::vector<Definition> constraints(const Document& rest, const Topology& topology, const SampleMap& samples,
                                      const RefitOptions& options, const std::vector<unsigned char>& fixed_paths);
  /// T_, E_ and e_rows_: every point as free variables and samples, X = T z + E p'.
  void substitute(const std::vector<Definition>& def);
  /// L = Tᴴ H T with H = blockdiag(w_j · Gram), factored; errors for a singular or NaN system.
  Status factor();
};

/// The points a region of interest holds at rest (row order: path by path, as
/// RefitSystem::point_index): every point of a path flagged in `fixed_paths` (#paths, or empty:
/// none); at every junction with an end of such a path, the other paths' ends there; in a
/// smooth pair of a fixed end with another, the other's handle. Sorted, no repeats.
std::vector<int> held_points(const Document& rest, const Topology& topology, const std::vector<unsigned char>& fixed_paths);

/// How far the refitted curves are from their deformed samples: for every segment, the largest
/// distance from one of its deformed samples to the refitted cubic (closest point, pixels).
/// `points` in RefitSystem row order; returns the maximum and fills `per_segment` if given.
double refit_error(const Document& deformed, const SampleMap& samples, const std::vector<Vec2>& deformed_samples,
                   std::vector<double>* per_segment = nullptr, ThreadPool* pool = nullptr);

}  // namespace dcshape
