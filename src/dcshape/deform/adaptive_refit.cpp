#include "dcshape/deform/adaptive_refit.h"

#include <chrono>
#include <cmath>

#include "dcshape/mesh/sample_location.h"
#include "dcshape/model/segment_split.h"

namespace dcshape {

namespace {

// The rest segments to split: error above the bound and long enough, as (path, segment).
std::vector<std::pair<int, int>> segments_to_split(const Document& rest, const std::vector<double>& error,
                                                   const AdaptiveRefitOptions& o) {
  std::vector<std::pair<int, int>> out;
  std::size_t j = 0;
  for (std::size_t p = 0; p < rest.paths.size(); ++p)
    for (int s = 0; s < rest.paths[p].segment_count(); ++s, ++j)
      if (error[j] > o.max_error_px && rest.paths[p].segment(s).arc_length(1e-6) >= o.min_segment_px)
        out.emplace_back(int(p), s);
  return out;
}

}  // namespace

Result<Document> deform_adaptive(const Deformer& deformer, const std::vector<Affine2>& transforms,
                                 const AdaptiveRefitOptions& options, AdaptiveRefitReport* report, ThreadPool* pool) {
  const auto t0 = std::chrono::steady_clock::now();
  const Binding& binding = deformer.binding();
  if (binding.options.mesh.at_control_points)
    return Error{"deform: a binding at the control points has no refit to refine (--max-refit-error)"};
  if (!(options.max_error_px > 0) || !std::isfinite(options.max_error_px))
    return Error{"deform: the refit error bound must be a positive number of pixels"};
  Result<Document> out = deformer.deform(transforms, pool);
  if (!out) return out;
  AdaptiveRefitReport rep;
  Document rest = deformer.rest();
  // The skinned dense points of every rest segment, kept for the segments not split.
  std::vector<std::vector<Vec2>> skinned;
  rep.accuracy = measure_refit_accuracy(rest, *out, binding, transforms, binding.samples,
                                        deformer.deform_samples(transforms, pool), pool, &skinned);
  rep.initial = rep.accuracy;
  rep.segments_before = rest.segment_count();
  const int n = binding.samples.intervals_per_segment;

  while (rep.accuracy.max_refit_error_px > options.max_error_px && rep.rounds < options.max_rounds) {
    const std::vector<std::pair<int, int>> split = segments_to_split(rest, rep.accuracy.per_segment, options);
    if (split.empty()) break;
    ++rep.rounds;
    // Last first, so that the indices still to split stay valid.
    std::vector<int> first_segment(rest.paths.size() + 1, 0);
    for (std::size_t p = 0; p < rest.paths.size(); ++p) first_segment[p + 1] = first_segment[p] + rest.paths[p].segment_count();
    for (auto it = split.rbegin(); it != split.rend(); ++it) {
      if (Status s = split_segment(rest, it->first, it->second); !s) return s.error();
      const auto j = skinned.begin() + first_segment[std::size_t(it->first)] + it->second;
      *j = {};
      skinned.insert(j, std::vector<Vec2>{});
    }

    const SampleMap samples = locate_curve_samples(rest, n, binding.mesh, pool);
    auto weights = sample_weights_of(samples, binding.vertex_weights);
    drop_fixed_rows(weights, samples, binding.region);
    const std::vector<Vec2> moved = skin_samples(samples, weights, transforms, pool, !binding.region.empty());
    const std::vector<unsigned char> fixed = binding.fixed_paths();
    Result<RefitSystem> system = RefitSystem::build(rest, topology_of(rest, deformer.options().junctions), samples,
                                                    deformer.options().refit, fixed);
    if (!system) return system.error();
    const std::vector<Vec2> points = system->solve(moved, pool);
    Document refined = rest;
    std::size_t v = 0;
    for (Path& path : refined.paths)
      if (path.segment_count() > 0)
        for (Vec2& q : path.points) {
          q = points[v++];
          if (!is_finite(q)) return Error{"deform: the refined refit is not finite (transforms too large?)"};
        }
    rep.accuracy = measure_refit_accuracy(rest, refined, binding, transforms, samples, moved, pool, &skinned);
    *out = std::move(refined);
  }
  rep.segments_after = out->segment_count();
  rep.bound_met = rep.accuracy.max_refit_error_px <= options.max_error_px;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = std::move(rep);
  return out;
}

}  // namespace dcshape
