// How far a deformation's curves are from where the skinning puts them.
//
// Index: PointSkinner · polyline_distance · RefitAccuracy · measure_refit_accuracy.
//
// The skinned curve of a rest segment is the image of every point of it under linear blend
// skinning, p ↦ Σ_i w_i(p) T_i p, with w(p) the binding's weights interpolated in the mesh
// (mesh/sample_location.h). A refit replaces it by one cubic. Two figures measure the gap:
//   - the refit error: the two-sided distance between the skinned curve and the refitted cubic,
//     both sampled densely (D + 1 points at t = k/D, D = 10 × the binding's n): the largest
//     distance from a sample of either curve to the polyline through the other's samples;
//   - the sample error: the largest distance from one of the fitting samples (t = k/n) to the
//     refitted cubic — one-sided, and blind to what happens between samples.
#pragma once

#include <vector>

#include "dcshape/deform/affine.h"
#include "dcshape/mesh/sample_location.h"
#include "dcshape/model/document.h"
#include "dcshape/util/thread_pool.h"
#include "dcshape/weights/binding.h"

namespace dcshape {

/// Linear blend skinning of any point by a binding: the weights are interpolated in the
/// binding's mesh at the point (or at the nearest cage-boundary point outside a cage).
class PointSkinner {
 public:
  /// `binding` must outlive the skinner.
  explicit PointSkinner(const Binding& binding);
  /// p at rest, pixels → Σ_i w_i(p) T_i p (transforms: #handles, the rig's order). `hint`
  /// (optional, in and out): the mesh triangle of the last point skinned, to try first.
  /// Thread-safe.
  Vec2 skin(Vec2 p, const std::vector<Affine2>& transforms, int* hint = nullptr) const;

 private:
  const Binding& binding_;
  MeshPointLocator locator_;
  // Each vertex's non-zero weights: [start_[v], start_[v+1]) in handle_ and weight_.
  std::vector<int> start_, handle_;
  std::vector<double> weight_;
};

/// The two-sided distance between polylines a and b (each ≥ 1 point, pixels): the largest
/// distance from a vertex of either to the other polyline (its edges included). Exact; each
/// query skips along the other polyline by arc length, so curves of a few thousand points cost
/// about linear time. (A point inside an edge of length L can be at most L/2 farther than its
/// edge's ends: dense vertices make this the Hausdorff distance within half their spacing.)
double polyline_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

struct RefitAccuracy {
  double max_refit_error_px = 0;   ///< two-sided, dense (see above), over every segment
  double max_sample_error_px = 0;  ///< one-sided, fitting samples → refitted cubic
  std::vector<double> per_segment;  ///< two-sided, one per segment, path by path
  int dense_intervals = 0;          ///< D
};

/// The accuracy of `deformed` (the refit of `rest` for `transforms`; the same paths and
/// segments) against the skinning by `binding`. `fitting` holds rest's fitting samples
/// (n + 1 per segment, placed in the binding's mesh) and `deformed_fitting` their skinned
/// positions; D = 10 n (10 × 100 for a binding at the control points, whose n is 3).
/// `skinned` (optional, one entry per segment, path by path): the skinned dense points of each
/// rest segment; empty entries are computed and filled in, others are used as they are (the
/// adaptive refit keeps them for the segments it did not split).
RefitAccuracy measure_refit_accuracy(const Document& rest, const Document& deformed, const Binding& binding,
                                     const std::vector<Affine2>& transforms, const SampleMap& fitting,
                                     const std::vector<Vec2>& deformed_fitting, ThreadPool* pool = nullptr,
                                     std::vector<std::vector<Vec2>>* skinned = nullptr);

}  // namespace dcshape
