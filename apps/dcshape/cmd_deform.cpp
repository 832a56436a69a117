// dcshape deform FILE --rig RIG.json -o OUT.xml [--png OUT.png] [--json] ...: bind (or reuse the
// cached binding), skin and refit every curve for the rig's handle transforms, write the result.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "dcshape/command.h"
#include "dcshape/deform/adaptive_refit.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/render/renderer.h"
#include "dcshape/weights/binding_cache.h"

namespace dcshape::cli {

namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Runner add_deform_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("deform", "Deform a document with a rig's handles (bind, skin, refit) and write it");
  struct Args {
    std::string file, rig, output, png, binding, region, group;
    bool json = false, no_cache = false, snap = false;
    int repeat = 101;
    double png_scale = 1.0;
    double max_refit_error = 0;
    BindOptions options;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "CurveSetXML or SceneXML file")->required();
  cmd->add_option("--rig", args->rig, "Rig file (JSON): handles with their transforms and/or a cage with its target")
      ->required();
  cmd->add_option("-o,--output", args->output, "Write the deformed CurveSetXML here (atomically)")->required();
  cmd->add_option("--png", args->png, "Also render the deformed document to this PNG");
  cmd->add_option("--png-scale", args->png_scale, "Size of the PNG as a multiple of the canvas")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--binding", args->binding, "Binding cache file (default: the rig's path with .dcbind)");
  cmd->add_flag("--no-cache", args->no_cache, "Neither read nor write a cached binding");
  cmd->add_flag("--snap", args->snap,
                "Close sub-pixel junction gaps and make near-smooth joints exactly smooth (changes the input slightly)");
  cmd->add_option("--max-refit-error", args->max_refit_error,
                  "Split segments (at rest, keeping colours and junctions) and refit until every curve is within "
                  "PX pixels of its skinned image (two-sided); 0: one cubic per input segment (the default)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--repeat", args->repeat, "Updates to time (the median is reported)")
      ->capture_default_str()->check(CLI::Range(1, 1000000));
  auto* region = cmd->add_option("--region", args->region,
                                 "Deform only these paths (indices from 0, e.g. 0,3-7; replaces the rig's \"region\"); "
                                 "the others stay exactly where they are");
  cmd->add_option("--group", args->group, "Deform only the paths of this group (see `dcshape group`)")->excludes(region);
  add_bind_options(cmd, args->options);
  cmd->add_flag("--json", args->json, "Print one JSON object with the timings on stdout");
  return [args]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    const Document& doc = loaded->document;
    Result<Rig> rig = read_rig(args->rig);
    if (!rig) return fail(rig.error());
    if (Status s = set_region(*rig, args->region, doc, args->group); !s) return fail(args->file + ": " + s.error().message);
    if (args->output == args->file) return fail(args->output + ": refusing to overwrite the input; write elsewhere");

    // Bind, or read the cache.
    const std::string cache = args->no_cache ? "" : (args->binding.empty() ? default_binding_path(args->rig) : args->binding);
    const auto t_bind = std::chrono::steady_clock::now();
    Result<CachedBinding> cb = load_or_bind(doc, *rig, args->options, cache, {}, args->rig);
    if (!cb) return fail(cb.error());
    const double bind_seconds = ms_since(t_bind) / 1000.0;
    if (!cb->note.empty()) std::fprintf(stderr, "dcshape: note: %s\n", cb->note.c_str());

    // Precompute the map, then time the updates (all handle transforms → all control points).
    ThreadPool pool(args->options.solver.threads);
    DeformOptions dopt;
    dopt.refit.snap = args->snap;
    const auto t_pre = std::chrono::steady_clock::now();
    Result<Deformer> deformer = Deformer::build(doc, cb->binding, dopt, &pool);
    if (!deformer) return fail(args->file + ": " + deformer.error().message);
    const double precompute_ms = ms_since(t_pre);
    const std::vector<Affine2> transforms = handle_transforms(*rig);
    std::vector<Vec2> points;
    std::vector<double> times;
    for (int r = 0; r < args->repeat; ++r) {
      const auto t = std::chrono::steady_clock::now();
      if (Status s = deformer->update(transforms, points, &pool); !s) return fail(args->rig + ": " + s.error().message);
      times.push_back(ms_since(t));
    }
    std::nth_element(times.begin(), times.begin() + std::ptrdiff_t(times.size() / 2), times.end());
    const double update_ms = times[times.size() / 2];
    // The document written: the precomputed refit, or the refined one within the bound.
    const bool refine = args->max_refit_error > 0;
    AdaptiveRefitOptions aopt;
    aopt.max_error_px = refine ? args->max_refit_error : aopt.max_error_px;
    AdaptiveRefitReport refined;
    const auto t_err = std::chrono::steady_clock::now();
    Result<Document> out = refine ? deform_adaptive(*deformer, transforms, aopt, &refined, &pool)
                                  : deformer->deform(transforms, &pool);
    if (!out) return fail(args->rig + ": " + out.error().message);
    const RefitAccuracy accuracy = refine ? refined.accuracy : deformer->accuracy(*out, transforms, &pool);
    const double error_ms = ms_since(t_err);
    if (refine && !refined.bound_met)
      std::fprintf(stderr, "dcshape: note: %s: the refit error bound %.3g px was not met: %.3f px after %d rounds\n",
                   args->output.c_str(), args->max_refit_error, accuracy.max_refit_error_px, refined.rounds);

    if (Status s = save_and_warn(*out, args->output); !s) return fail(s.error());
    double render_ms = 0;
    if (!args->png.empty()) {
      Renderer renderer(args->options.solver.threads);
      RenderOptions ro;
      ro.scale = args->png_scale;
      ro.keep_work_memory = false;
      const auto t = std::chrono::steady_clock::now();
      Result<Image> img = renderer.render(*out, ro);
      if (!img) return fail(args->output + ": " + img.error().message);
      render_ms = ms_since(t);
      if (Status s = write_png(to_rgb8(*img, &renderer.pool()), args->png, &renderer.pool()); !s) return fail(s.error());
    }

    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const double peak_mb = double(u.ru_maxrss) / 1024.0;
    const DeformerStats& ds = deformer->stats();
    const Binding& b = *cb->binding;
    if (args->json) {
      nlohmann::json j;
      j["file"] = args->file;
      j["rig"] = args->rig;
      j["output"] = args->output;
      j["png"] = args->png.empty() ? nlohmann::json(nullptr) : nlohmann::json(args->png);
      j["binding_file"] = cache.empty() ? nlohmann::json(nullptr) : nlohmann::json(cache);
      j["binding_cached"] = cb->from_cache;
      j["bind_seconds"] = bind_seconds;
      j["mesh_seconds"] = cb->report.mesh_seconds;
      j["weights_seconds"] = cb->report.weights_seconds;
      j["mesh_vertices"] = b.mesh.V.rows();
      j["handles"] = b.handle_count();
      j["segments"] = doc.segment_count();
      j["control_points"] = ds.points;
      j["samples"] = b.samples.size();
      j["region"] = b.region;
      j["pins"] = std::count_if(rig->handles.begin(), rig->handles.end(), [](const PointHandle& h) { return h.pin; });
      j["at_control_points"] = ds.at_control_points;
      j["precompute_ms"] = precompute_ms;
      j["map_blocks"] = ds.blocks;
      j["update_ms"] = update_ms;
      j["updates_timed"] = args->repeat;
      j["max_refit_error_px"] = accuracy.max_refit_error_px;
      j["max_sample_error_px"] = accuracy.max_sample_error_px;
      j["refit_error_ms"] = error_ms;
      j["max_refit_error_bound_px"] = refine ? nlohmann::json(args->max_refit_error) : nlohmann::json(nullptr);
      j["segments_out"] = out->segment_count();
      j["segments_added"] = out->segment_count() - doc.segment_count();
      j["refine_rounds"] = refined.rounds;
      j["c0_constraints"] = ds.refit.c0_constraints;
      j["c1_constraints"] = ds.refit.c1_constraints;
      j["render_ms"] = render_ms;
      j["peak_rss_mb"] = peak_mb;
      print_json(j);
      return 0;
    }
    if (cb->from_cache)
      std::printf("binding       read from %s (%.3f s)\n", cache.c_str(), cb->load_seconds);
    else
      std::printf("binding       %.3f s (meshing %.3f s, weights %.3f s)%s%s\n", bind_seconds, cb->report.mesh_seconds,
                  cb->report.weights_seconds, cache.empty() ? "" : ", cached in ", cache.c_str());
    std::printf("mesh          %lld vertices, %d handles, %d samples\n", static_cast<long long>(b.mesh.V.rows()),
                b.handle_count(), b.samples.size());
    std::printf("precompute    %.1f ms (%d control points, %d C0 ties and %d G1 ties with the rest length ratio)\n", precompute_ms, ds.points,
                ds.refit.c0_constraints, ds.refit.c1_constraints);
    std::printf("update        %.4f ms (median of %d)\n", update_ms, args->repeat);
    if (ds.at_control_points)
      std::printf("refit         none (bound at the control points)\n");
    else
      std::printf("refit error   %.3f px two-sided (curve to skinned curve, %d points a segment), %.3f px at the "
                  "fitting samples\n",
                  accuracy.max_refit_error_px, accuracy.dense_intervals + 1, accuracy.max_sample_error_px);
    if (refine)
      std::printf("refined       %d → %d segments in %d rounds, %.1f ms (bound %.3g px%s)\n", doc.segment_count(),
                  out->segment_count(), refined.rounds, error_ms, args->max_refit_error, refined.bound_met ? "" : ", not met");
    if (!args->png.empty()) std::printf("render        %.1f ms → %s\n", render_ms, args->png.c_str());
    std::printf("wrote         %s\n", args->output.c_str());
    return 0;
  };
}

}  // namespace dcshape::cli
