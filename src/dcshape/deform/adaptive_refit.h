// The refit that splits segments until the curves are where the skinning puts them.
//
// Index: AdaptiveRefitOptions · AdaptiveRefitReport · deform_adaptive.
//
// One cubic per rest segment cannot always follow its skinned image: where the weights bend a
// segment (near a dragged handle, across a stretched region) the joint refit leaves a gap of up
// to a pixel or more (bench table1's refit_error_px). deform_adaptive starts from the ordinary
// refit (Deformer::deform) and, while some segment's two-sided refit error exceeds the bound,
// splits every such segment in two at its middle *at rest* (model/segment_split.h: the rest
// picture, its colours, blur and junctions unchanged) and refits the refined document jointly:
// its new fitting samples are placed in the same binding mesh and skinned with the same
// weights, its new joints are smooth (G1 with the rest length ratio, like every smooth joint).
// The result has more segments than the input where, and only where, they were needed.
#pragma once

#include <vector>

#include "dcshape/deform/deformer.h"

namespace dcshape {

struct AdaptiveRefitOptions {
  double max_error_px = 0.25;   ///< the bound on each segment's two-sided refit error, pixels, > 0
  int max_rounds = 8;           ///< splitting rounds at most (each can double a segment)
  double min_segment_px = 0.5;  ///< a rest segment shorter than this (arc length, pixels) is not split
};

struct AdaptiveRefitReport {
  int rounds = 0;           ///< splitting rounds done
  int segments_before = 0;  ///< the rest document's
  int segments_after = 0;   ///< the result's
  bool bound_met = false;   ///< every segment within max_error_px
  RefitAccuracy initial;    ///< of the refit before any split (Deformer::accuracy of deform())
  RefitAccuracy accuracy;   ///< of the result (per_segment in the result's segments)
  double seconds = 0;
};

/// The deformation of deformer.rest() for `transforms` (#handles) refined until every segment's
/// two-sided refit error is within options.max_error_px, or max_rounds are done, or every
/// segment still above it is shorter than min_segment_px. The result is the rest document's
/// structure with split segments: more segments, stops remapped (and added where needed to keep
/// every colour), junctions kept. Errors: bad transforms, a binding at the control points (it
/// has no refit to refine), max_error_px ≤ 0, a singular refit.
Result<Document> deform_adaptive(const Deformer& deformer, const std::vector<Affine2>& transforms,
                                 const AdaptiveRefitOptions& options = {}, AdaptiveRefitReport* report = nullptr,
                                 ThreadPool* pool = nullptr);

}  // namespace dcshape
