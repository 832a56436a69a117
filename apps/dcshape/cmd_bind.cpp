// dcshape bind FILE --rig RIG.json [-o BINDING] [--mesh-obj OUT.obj] [--mesh-svg OUT.svg] ...:
// triangulate the domain and compute the bounded biharmonic weights (the precomputation step).
#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <map>

#include "dcshape/command.h"
#include "dcshape/model/groups.h"
#include "dcshape/model/selection.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/mesh/mesh_io.h"
#include "dcshape/weights/binding.h"

namespace dcshape::cli {

void add_bind_options(CLI::App* cmd, BindOptions& options) {
  cmd->add_option("--samples", options.mesh.samples_per_segment,
                  "N: each segment is sampled at t = k/N, k = 0..N (N + 1 samples)")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  // --merge-tolerance alone fixes the tolerance everywhere (0: every sample a vertex, the
  // paper's mesh); with --merge-growth it is the tolerance at the handles. CLI11 runs the
  // callbacks in the order the options are defined, so a given --merge-growth comes last.
  cmd->add_option_function<double>(
         "--merge-tolerance",
         [&options](double v) {
           options.mesh.merge_tolerance = v;
           options.mesh.merge_growth = 0.0;
         },
         "Samples closer than this (pixels) to a mesh vertex are interpolated, not meshed; alone, it holds "
         "everywhere (0: every sample is a vertex)")
      ->default_str(std::to_string(options.mesh.merge_tolerance))->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--merge-growth", options.mesh.merge_growth,
                  "The merge tolerance grows by this many pixels per pixel of distance to the nearest handle "
                  "(0: the same tolerance everywhere)")
      ->capture_default_str()->check(CLI::Range(0.0, 1e3));
  cmd->add_option("--merge-max", options.mesh.merge_max,
                  "Largest merge tolerance, pixels (0: half the longest edge)")
      ->capture_default_str()->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--min-angle", options.mesh.min_angle_deg, "Minimum triangle angle, degrees")
      ->capture_default_str()->check(CLI::Range(0.0, 30.0));
  cmd->add_option("--max-edge", options.mesh.max_edge,
                  "Longest triangle edge, pixels (0: domain diagonal / 20)")->capture_default_str();
  cmd->add_option("--margin", options.mesh.domain.margin,
                  "Point handles: margin around the paths, pixels")->capture_default_str();
  cmd->add_option("--threads", options.solver.threads, "Handles solved in parallel")->capture_default_str();
  cmd->add_option("--partition-of-unity", options.partition,
                  "normalize: each handle's weights alone, rows scaled to sum to one (default); joint: one QP "
                  "over all handles with the sum as a constraint (slower)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, PartitionOfUnity>{{"normalize", PartitionOfUnity::kNormalize},
                                                  {"joint", PartitionOfUnity::kJoint}},
          CLI::ignore_case));
  cmd->add_flag_callback(
      "--no-region-anchors", [&options] { options.mesh.region_anchors = false; },
      "With a region: mesh its samples alone, without anchors on the fixed paths that meet it (the region's "
      "curves then follow the handles up to the held junction ends; docs/binding.md)");
  cmd->add_flag("--at-control-points", options.mesh.at_control_points,
               "Bind the control points instead of curve samples (the paper's Fig. 8 comparison; no refit)");
}

Status set_region(Rig& rig, const std::string& text, const Document& doc, const std::string& group) {
  if (!group.empty()) {
    rig.region = group_paths(doc, group);
    if (rig.region.empty()) {
      std::string known;
      for (const std::string& g : group_names(doc)) known += (known.empty() ? "" : ", ") + g;
      return Error{"--group: no path is in group '" + group + "' (" +
                   (known.empty() ? std::string("the document has no groups") : "its groups: " + known) + ")"};
    }
    return check_region(rig.region, doc, "--group " + group);
  }
  if (text.empty()) return {};
  Result<Selection> region = parse_selection(text, int(doc.paths.size()), "--region");
  if (!region) return region.error();
  rig.region = *region;
  return check_region(rig.region, doc, "--region");
}

Runner add_bind_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bind", "Mesh the domain of a rig and compute its bounded biharmonic weights");
  struct Args {
    std::string file, rig, output, obj, svg, region, group;
    bool json = false;
    BindOptions options;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("FILE", args->file, "CurveSetXML or SceneXML file")->required();
  cmd->add_option("--rig", args->rig, "Rig file (JSON: point handles and/or a cage)")->required();
  cmd->add_option("-o,--output", args->output, "Write the binding (.dcbind) here");
  cmd->add_option("--mesh-obj", args->obj, "Write the mesh as Wavefront OBJ");
  cmd->add_option("--mesh-svg", args->svg, "Write the mesh as SVG (triangles, constrained vertices, handles)");
  auto* region = cmd->add_option("--region", args->region,
                                 "Bind only these paths (indices from 0, e.g. 0,3-7; replaces the rig's \"region\")");
  cmd->add_option("--group", args->group, "Bind only the paths of this group (see `dcshape group`)")->excludes(region);
  add_bind_options(cmd, args->options);
  cmd->add_flag("--json", args->json, "Print one JSON object on stdout");
  return [args]() -> int {
    Result<LoadedDocument> loaded = load_and_warn(args->file);
    if (!loaded) return fail(loaded.error());
    Result<Rig> rig = read_rig(args->rig);
    if (!rig) return fail(rig.error());
    if (Status s = set_region(*rig, args->region, loaded->document, args->group); !s)
      return fail(args->file + ": " + s.error().message);
    BindReport rep;
    Result<Binding> b = bind(loaded->document, *rig, args->options, &rep, {}, args->rig);
    if (!b) return fail(b.error());
    if (!args->output.empty()) {
      Status s = save_binding(*b, args->output);
      if (!s) return fail(s.error());
    }
    if (!args->obj.empty()) {
      Status s = write_file_atomically(args->obj, mesh_to_obj(b->mesh));
      if (!s) return fail(s.error());
    }
    if (!args->svg.empty()) {
      Status s = write_file_atomically(args->svg, mesh_to_svg(b->mesh));
      if (!s) return fail(s.error());
    }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const double peak_mb = double(u.ru_maxrss) / 1024.0;
    const int m = b->handle_count();
    // Binding time per handle means meshing and weights together, as in `bench table1`.
    const double bind_seconds = rep.mesh_seconds + rep.weights_seconds;
    const double per_handle = bind_seconds / m;
    if (args->json) {
      nlohmann::json j;
      j["file"] = args->file;
      j["rig"] = args->rig;
      j["output"] = args->output.empty() ? nlohmann::json(nullptr) : nlohmann::json(args->output);
      j["mesh_vertices"] = b->mesh.V.rows();
      j["mesh_triangles"] = b->mesh.F.rows();
      j["samples"] = b->samples.size();
      j["sample_vertices"] = rep.inserted_samples;
      j["region"] = b->region;
      j["paths_bound"] = b->region.empty() ? loaded->document.paths.size() : b->region.size();
      j["handles"] = m;
      j["mesh_seconds"] = rep.mesh_seconds;
      j["weights_seconds"] = rep.weights_seconds;
      j["bind_seconds"] = bind_seconds;
      j["seconds_per_handle"] = per_handle;
      j["weights_seconds_per_handle"] = rep.weights_seconds / m;
      j["coarse_vertices"] = rep.coarse_vertices;
      j["fallback_handles"] = rep.fallback_handles;
      j["partition_of_unity"] = args->options.partition == PartitionOfUnity::kJoint ? "joint" : "normalize";
      j["joint_iterations"] = rep.joint_iterations;
      j["peak_rss_mb"] = peak_mb;
      j["kkt_residual"] = rep.kkt.max();
      j["kkt_tolerance"] = kKktTolerance;
      j["min_weight"] = rep.min_weight;
      j["max_weight"] = rep.max_weight;
      j["max_row_sum_error"] = rep.max_row_sum_error;
      j["active_set_iterations"] = rep.iterations;
      print_json(j);
      return 0;
    }
    std::printf("mesh          %lld vertices, %lld triangles (%d of %d samples are vertices)\n",
                static_cast<long long>(b->mesh.V.rows()), static_cast<long long>(b->mesh.F.rows()),
                rep.inserted_samples, b->samples.size());
    std::printf("handles       %d\n", m);
    std::printf("meshing       %.3f s\n", rep.mesh_seconds);
    std::printf("weights       %.3f s\n", rep.weights_seconds);
    std::printf("binding       %.3f s (%.4f s per handle)\n", bind_seconds, per_handle);
    std::printf("peak memory   %.0f MiB\n", peak_mb);
    std::printf("KKT residual  %.2e (tolerance %.0e)\n", rep.kkt.max(), kKktTolerance);
    std::printf("weights       %.3g .. %.3g; row sums within %.2e of 1 before normalizing\n", rep.min_weight,
                rep.max_weight, rep.max_row_sum_error);
    return 0;
  };
}

}  // namespace dcshape::cli
