// Deformer: the global deformation — handle transforms → every control point of every path —
// precomputed as one linear map so that an update costs a sparse matrix–vector product.
//
// Index: DeformOptions · DeformerStats · Deformer (build · update · deform · deform_samples · deform_vertices ·
// accuracy) · check_transforms.
//
// The paper's pipeline per frame is: move every curve sample by linear blend skinning,
// p' = Σ_i w_i(p) T_i p (Eq. 1/3), then refit all segments jointly (Eq. 4–5, deform/refit.h).
// Both steps are linear in the transforms: writing T_i p = a_i p + c_i p̄ + b_i (deform/affine.h),
// the control points are X = X_rest + Σ_i G_a,i (a_i − 1) + G_c,i c_i + G_b,i b_i with G = refit
// of the sample columns w_i p, w_i p̄, w_i. build() computes G once (one refit solve with 3·#handles
// right-hand sides) and keeps only its non-zero handle blocks per control point: a point far from
// every path a handle influences has no block for it. Starting from X_rest makes identity exact.
//
// With a binding made at the control points (MeshOptions::at_control_points, the paper's Fig. 8
// alternative) there is no refit: each control point is skinned directly.
// A binding with a region of interest (Binding::region) leaves the other paths' points, and the
// region's ends and smooth handles that meet them at junctions, exactly at rest (refit.h).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dcshape/deform/affine.h"
#include "dcshape/deform/refit.h"
#include "dcshape/deform/refit_accuracy.h"
#include "dcshape/model/junctions.h"
#include "dcshape/util/result.h"
#include "dcshape/util/thread_pool.h"
#include "dcshape/weights/binding.h"

namespace dcshape {

struct DeformOptions {
  JunctionOptions junctions;  ///< which ends form junctions and which are smooth
  RefitOptions refit;
};

struct DeformerStats {
  double refit_build_seconds = 0;  ///< constraints, factorization
  double map_seconds = 0;          ///< computing G
  int points = 0;                  ///< control points (rows)
  std::int64_t blocks = 0;         ///< non-zero (point, handle) blocks of G
  bool at_control_points = false;
  RefitStats refit;
};

class Deformer {
 public:
  /// Precomputes the map for `rest` bound by `binding` (which must match it: Binding::matches).
  /// Errors: a binding for another document, a singular refit, a non-finite map.
  static Result<Deformer> build(const Document& rest, std::shared_ptr<const Binding> binding,
                                const DeformOptions& options = {}, ThreadPool* pool = nullptr);

  int handle_count() const { return handles_; }
  int point_count() const { return int(rest_points_.size()); }
  const DeformerStats& stats() const { return stats_; }
  const Document& rest() const { return rest_; }
  const Binding& binding() const { return *binding_; }
  const std::shared_ptr<const Binding>& shared_binding() const { return binding_; }
  /// The refit (null for a binding at the control points).
  const RefitSystem* refit() const { return refit_.get(); }

  /// All control points (#points in path order: path 0's points, then path 1's, …, pixels) for
  /// `transforms` (#handles, in the rig's order). Errors: a wrong count or a non-finite transform.
  Status update(const std::vector<Affine2>& transforms, std::vector<Vec2>& points, ThreadPool* pool = nullptr) const;
  /// The rest document with its control points replaced (colours, blur, attributes unchanged).
  Result<Document> deform(const std::vector<Affine2>& transforms, ThreadPool* pool = nullptr) const;
  /// Writes `points` (as from update) into `doc`, which must have the rest document's structure.
  void apply(const std::vector<Vec2>& points, Document& doc) const;

  /// Linear blend skinning of every binding sample, p' = Σ_i w_i T_i p (#samples, pixels): the
  /// per-frame work of the direct method, and what the refit error is measured against.
  std::vector<Vec2> deform_samples(const std::vector<Affine2>& transforms, ThreadPool* pool = nullptr) const;
  /// The binding mesh's vertices skinned the same way, p' = Σ_i w_i T_i p (#V by 2, pixels): the
  /// triangulation as the handles deform it (the editor's mesh and weights overlays).
  Eigen::MatrixX2d deform_vertices(const std::vector<Affine2>& transforms) const;
  /// How far `deformed` (deform(transforms)) is from where the skinning puts the curves: the
  /// two-sided dense refit error and the one-sided sample error (deform/refit_accuracy.h).
  RefitAccuracy accuracy(const Document& deformed, const std::vector<Affine2>& transforms, ThreadPool* pool = nullptr) const;
  /// The options it was built with.
  const DeformOptions& options() const { return options_; }

  Deformer(Deformer&&) = default;
  Deformer& operator=(Deformer&&) = default;

 private:
  Deformer() = default;
  Document rest_;
  std::shared_ptr<const Binding> binding_;
  std::unique_ptr<RefitSystem> refit_;
  int handles_ = 0;
  std::vector<Vec2> rest_points_;
  // G in compressed rows: row v's blocks are [row_[v], row_[v+1]) with handle index handle_[k].
  std::vector<std::int64_t> row_;
  std::vector<int> handle_;
  std::vector<Complex> ga_, gc_, gb_;
  DeformerStats stats_;
  DeformOptions options_;
};

/// Linear blend skinning of placed samples: p'_s = Σ_i W(s, i) T_i p_s (#S points, pixels), with
/// `weights` = sample_weights_of(samples, vertex weights) (#S by #handles). A sample whose row
/// is empty (a path outside the binding's region, drop_fixed_rows) stays at p_s. `anchored`
/// (a binding with a region): a row's weights sum to less than one near the fixed paths (their
/// anchors take the rest), and that remainder stays at rest: p'_s += (1 − Σ_i W(s, i)) p_s.
std::vector<Vec2> skin_samples(const SampleMap& samples, const Eigen::SparseMatrix<double, Eigen::RowMajor>& weights,
                               const std::vector<Affine2>& transforms, ThreadPool* pool = nullptr,
                               bool anchored = false);

/// Checks transforms for an update: `count` entries, all finite. `name` prefixes messages.
Status check_transforms(const std::vector<Affine2>& transforms, int count, const std::string& name = "deform");

}  // namespace dcshape
