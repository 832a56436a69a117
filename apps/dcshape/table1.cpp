#include "table1.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "dcshape/deform/adaptive_refit.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/render/renderer.h"
#include "dcshape/util/measure.h"

namespace dcshape::cli {

std::vector<Table1Case> table1_cases(const std::string& data_dir, const std::vector<std::string>& extra_dirs) {
  std::vector<Table1Case> out;
  const std::pair<const char*, int> bundled[] = {{"poivron", 8},  {"lady_bug", 12},     {"flower", 16},
                                                 {"dolphin", 20}, {"pink_flowers", 40}, {"roses", 40}};
  for (auto [name, m] : bundled) out.push_back({name, data_dir + "/" + name + ".xml", m});
  for (const std::string& dir : extra_dirs) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
      if (e.path().extension() == ".xml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) out.push_back({std::filesystem::path(f).stem().string(), f, 20});
  }
  return out;
}

namespace {

// The drag: the middle handle moves drag_px to the right along a sine, one step per frame; the
// transforms of frame f (1..frames).
std::vector<Affine2> drag_transforms(Rig& rig, const Table1Protocol& protocol, int f) {
  const double s = double(f) / protocol.frames;
  rig.handles[std::size_t(rig.handle_count() / 2)].translate = {protocol.drag_px * s,
                                                                0.5 * protocol.drag_px * std::sin(2 * M_PI * s)};
  return handle_transforms(rig);
}

// The drag at `scale` of the canvas: a cold render (not timed), then per frame the update (timed
// into `updates` if given) and a warm render (timed; their median into render_ms).
Status timed_drag(const Document& doc, Rig& rig, Deformer& deformer, ThreadPool& pool, const Table1Protocol& protocol,
                  double scale, double& render_ms, int& w, int& h, std::vector<double>* updates) {
  Renderer renderer(protocol.threads);
  RenderOptions ro;
  ro.scale = scale;
  Image img;
  if (Status s = renderer.render_into(doc, ro, img); !s) return s;  // the cold first frame, not timed
  w = img.width;
  h = img.height;
  Document frame = doc;
  std::vector<Vec2> points;
  std::vector<double> renders;
  for (int f = 1; f <= protocol.frames; ++f) {
    const std::vector<Affine2> T = drag_transforms(rig, protocol, f);
    const double a = now_ms();
    if (Status s = deformer.update(T, points, &pool); !s) return s;
    const double u = now_ms() - a;
    deformer.apply(points, frame);
    const double r0 = now_ms();
    if (Status s = renderer.render_into(frame, ro, img); !s) return s;
    renders.push_back(now_ms() - r0);
    if (updates) updates->push_back(u);
  }
  render_ms = median(renders);
  return {};
}

}  // namespace

Table1Row measure_table1_row(const Table1Case& c, const Table1Protocol& protocol) {
  Table1Row row;
  std::snprintf(row.dataset, sizeof row.dataset, "%s", c.dataset.c_str());
  auto fail = [&](const std::string& e) {
    std::snprintf(row.error, sizeof row.error, "%s", e.c_str());
    return row;
  };
  Result<LoadedDocument> loaded = load_document(c.path);
  if (!loaded) return fail(loaded.error().message);
  const Document& doc = loaded->document;
  row.paths = int(doc.paths.size());
  row.segments = doc.segment_count();
  Rig rig = grid_handles(doc, c.handles);
  row.handles = rig.handle_count();

  BindOptions bo;
  bo.solver.threads = protocol.threads;
  BindReport rep;
  Result<Binding> b = bind(doc, rig, bo, &rep, {}, c.dataset);
  if (!b) return fail(b.error().message);
  row.mesh_vertices = int(b->mesh.V.rows());
  row.mesh_seconds = rep.mesh_seconds;
  row.weights_seconds = rep.weights_seconds;
  row.seconds_per_handle = (rep.mesh_seconds + rep.weights_seconds) / row.handles;
  auto shared = std::make_shared<const Binding>(std::move(*b));
  ThreadPool pool(protocol.threads);
  const double t0 = now_ms();
  Result<Deformer> deformer = Deformer::build(doc, shared, {}, &pool);
  if (!deformer) return fail(deformer.error().message);
  row.precompute_ms = now_ms() - t0;

  std::vector<double> updates;
  if (Status s = timed_drag(doc, rig, *deformer, pool, protocol, 1.0, row.render_ms, row.width, row.height, &updates);
      !s)
    return fail(s.error().message);
  if (Status s = timed_drag(doc, rig, *deformer, pool, protocol, protocol.preview_scale, row.preview_render_ms,
                            row.preview_width, row.preview_height, nullptr);
      !s)
    return fail(s.error().message);
  row.update_ms = median(updates);
  row.fps = 1000.0 / (row.update_ms + row.render_ms);
  row.preview_fps = 1000.0 / (row.update_ms + row.preview_render_ms);
  // The refit error at the last frame: the adaptive refit measures the plain refit first (its
  // report's `initial`), so it is measured once either way.
  const std::vector<Affine2> last = drag_transforms(rig, protocol, protocol.frames);
  RefitAccuracy accuracy;
  if (protocol.adaptive_max_error_px > 0 && !deformer->stats().at_control_points) {
    AdaptiveRefitOptions ao;
    ao.max_error_px = protocol.adaptive_max_error_px;
    AdaptiveRefitReport ar;
    Result<Document> refined = deform_adaptive(*deformer, last, ao, &ar, &pool);
    if (!refined) return fail(refined.error().message);
    accuracy = ar.initial;
    row.adaptive_error_px = ar.accuracy.max_refit_error_px;
    row.adaptive_segments = ar.segments_after;
    row.adaptive_rounds = ar.rounds;
    row.adaptive_seconds = ar.seconds;
  } else {
    Result<Document> out = deformer->deform(last, &pool);
    if (!out) return fail(out.error().message);
    accuracy = deformer->accuracy(*out, last, &pool);
  }
  row.refit_error_px = accuracy.max_refit_error_px;
  row.sample_error_px = accuracy.max_sample_error_px;
  row.peak_rss_mb = peak_rss_mb();
  row.ok = true;
  return row;
}

Table1AllSamples measure_table1_all_samples(const Table1Case& c, const Table1Protocol& protocol) {
  Table1AllSamples out;
  out.measured = true;
  auto fail = [&](const std::string& e) {
    std::snprintf(out.error, sizeof out.error, "%s", e.c_str());
    return out;
  };
  Result<LoadedDocument> loaded = load_document(c.path);
  if (!loaded) return fail(loaded.error().message);
  const Document& doc = loaded->document;
  Rig rig = grid_handles(doc, c.handles);
  BindOptions bo;
  bo.solver.threads = protocol.threads;
  bo.mesh.merge_tolerance = 0.0;  // as `--merge-tolerance 0` sets them
  bo.mesh.merge_growth = 0.0;
  BindReport rep;
  Result<Binding> b = bind(doc, rig, bo, &rep, {}, c.dataset);
  if (!b) return fail(b.error().message);
  out.mesh_vertices = int(b->mesh.V.rows());
  out.mesh_seconds = rep.mesh_seconds;
  out.weights_seconds = rep.weights_seconds;
  out.seconds_per_handle = (rep.mesh_seconds + rep.weights_seconds) / rig.handle_count();
  ThreadPool pool(protocol.threads);
  Result<Deformer> deformer = Deformer::build(doc, std::make_shared<const Binding>(std::move(*b)), {}, &pool);
  if (!deformer) return fail(deformer.error().message);
  // The update timed as the default binding's: each frame followed by a warm full-size render
  // (timed back to back, without the renders, it took about half as long: warm caches).
  std::vector<double> updates;
  double render_ms = 0;
  int w = 0, h = 0;
  if (Status s = timed_drag(doc, rig, *deformer, pool, protocol, 1.0, render_ms, w, h, &updates); !s)
    return fail(s.error().message);
  out.update_ms = median(updates);
  out.peak_rss_mb = peak_rss_mb();
  out.ok = true;
  return out;
}

const std::vector<PaperRow>& paper_table1() {
  static const std::vector<PaperRow> rows = {
      {"Poivron", 38, 109, 8, 1.66, 3e-3, 60},   {"Lotus", 22, 113, 40, 1.64, 1.6e-2, 52},
      {"Butterfly", 89, 176, 23, 1.65, 1.7e-2, 55}, {"Leaf", 39, 197, 13, 3.01, 5e-3, 49},
      {"Cup", 99, 132, 18, 1.72, 1.9e-2, 58},     {"Dolphin", 39, 171, 5, 3.61, 2.5e-3, 53},
      {"Armchair", 48, 117, 2, 4.51, 1.9e-3, 60}, {"Frog", 32, 79, 2, 3.63, 1.2e-4, 60},
      {"Panda", 34, 310, 8, 3.07, 3.3e-3, 33}};
  return rows;
}

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The default mesh options, in words, from MeshOptions itself.
std::string default_mesh_text() {
  const MeshOptions m;
  const int n = m.samples_per_segment;
  return std::to_string(n + 1) + " samples per segment at t = k/" + std::to_string(n) + ", merge tolerance " +
         fmt("%g", m.merge_tolerance) + " px + " + fmt("%g", m.merge_growth) +
         " × the distance to the nearest handle, at most " +
         (m.merge_max > 0 ? fmt("%g px", m.merge_max) : std::string("half the longest edge")) + ", min angle " +
         fmt("%g", m.min_angle_deg) + "°";
}

std::string protocol_text(const Table1Protocol& p) {
  return "Handles: grid_handles(doc, m, seed 42) (a jittered grid over the paths' bounding box shrunk by 10 % a "
         "side). Binding: default options (" + default_mesh_text() + "), " + std::to_string(p.threads) +
         " threads; for datasets of at most " + std::to_string(p.all_samples_max_segments) +
         " segments also with every sample a vertex (merge tolerance 0 and growth 0, as --merge-tolerance 0), in a "
         "process of its own. Drag: " + std::to_string(p.frames) +
         " frames; at frame f the middle handle (index m/2) is translated by (" + fmt("%.0f", p.drag_px) +
         "·f/F, " + fmt("%.0f", p.drag_px / 2) +
         "·sin(2πf/F)) px. Each frame: update (all handle transforms → all refitted control points), then a warm "
         "render. Figures are medians over the frames; the first (cold) render is not timed. Preview: the canvas × " +
         fmt("%.2g", p.preview_scale) +
         ". FPS = 1000 / (update ms + render ms), with no display (no window, texture upload or drawing); the "
         "paper's FPS is its browser editor's frame rate (JavaScript, WebGL on a GTX 960). One process per dataset.";
}

const char* kPaperMachine =
    "3.3 GHz Intel Dual Core i5, NVIDIA GTX 960; FPS is the frame rate of its browser editor while dragging: "
    "JavaScript, WebGL rendering";

// "0.030 (55× faster)": our figure, then the paper's time over ours.
std::string versus(const char* f, double ours, double paper) {
  return fmt(f, ours) + " (" + speed_ratio_text(paper, ours) + ")";
}

}  // namespace

std::string speed_ratio_text(double paper, double ours) {
  const double r = paper / ours;
  const double x = r >= 1 ? r : 1 / r;
  return fmt(x >= 10 ? "%.0f" : "%.1f", x) + (r >= 1 ? "× faster" : "× slower");
}

std::string table1_markdown(const std::vector<Table1Row>& rows, const Table1Protocol& p, const std::string& machine,
                            const std::string& build) {
  std::string s;
  s += "Machine: " + machine + ". Build: " + build + ". FPS = 1000 / (update + render ms), no display.\n\n";
  s += "| dataset | paths | segments | handles | mesh vertices | binding s/handle | update ms | render ms (size) | "
       "FPS, no display | preview ms (size) | preview FPS, no display | refit error px | peak MiB |\n";
  s += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Table1Row& r : rows) {
    if (!r.ok) {
      s += std::string("| ") + r.dataset + " | failed: " + r.error + " |||||||||||\n";
      continue;
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "| %s | %d | %d | %d | %d | %.3f | %.4f | %.1f (%d×%d) | %.0f | %.1f (%d×%d) | %.0f | %.2f | %.0f |\n",
                  r.dataset, r.paths, r.segments, r.handles, r.mesh_vertices, r.seconds_per_handle, r.update_ms,
                  r.render_ms, r.width, r.height, r.fps, r.preview_render_ms, r.preview_width, r.preview_height,
                  r.preview_fps, r.refit_error_px, r.peak_rss_mb);
    s += line;
  }

  const bool any_all_samples =
      std::any_of(rows.begin(), rows.end(), [](const Table1Row& r) { return r.ok && r.all_samples.measured; });
  if (any_all_samples) s += "\nBinding with every sample a mesh vertex (`--merge-tolerance 0`: the paper's mesh as its Section III-A2 "
       "describes it) beside the default mesh, same rig and threads (datasets of at most " +
       std::to_string(p.all_samples_max_segments) + " segments; the update with that binding is timed over the "
       "same drag, each frame followed by a full-size render, as the default's):\n\n";
  if (any_all_samples)
    s += "| dataset | segments | handles | mesh vertices: default · all samples | binding s/handle: default · all "
         "samples | update ms: default · all samples | peak MiB, all samples |\n|---|---|---|---|---|---|---|\n";
  for (const Table1Row& r : rows) {
    if (!r.ok || !r.all_samples.measured) continue;
    const Table1AllSamples& a = r.all_samples;
    char line[512];
    if (!a.ok)
      std::snprintf(line, sizeof line, "| %s | %d | %d | failed: %s ||||\n", r.dataset, r.segments, r.handles, a.error);
    else
      std::snprintf(line, sizeof line, "| %s | %d | %d | %d · %d | %.3f · %.3f | %.4f · %.4f | %.0f |\n", r.dataset,
                    r.segments, r.handles, r.mesh_vertices, a.mesh_vertices, r.seconds_per_handle,
                    a.seconds_per_handle, r.update_ms, a.update_ms, a.peak_rss_mb);
    s += line;
  }

  if (p.adaptive_max_error_px > 0) {
    s += "\nRefit error at the drag's last frame: two-sided (each refitted segment against its skinned rest curve at "
         "10n points, both ways), at the fitting samples only, and with `--max-refit-error " +
         fmt("%.3g", p.adaptive_max_error_px) + "` (segments split at rest until every one is within it):\n\n";
    s += "| dataset | segments | refit error px | at the samples px | adaptive: error px | segments added | rounds | "
         "seconds |\n|---|---|---|---|---|---|---|---|\n";
    for (const Table1Row& r : rows) {
      if (!r.ok) continue;
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %d | %.3f | %.3f | %.3f | %d (%.1f %%) | %d | %.2f |\n", r.dataset,
                    r.segments, r.refit_error_px, r.sample_error_px, r.adaptive_error_px,
                    r.adaptive_segments - r.segments, 100.0 * (r.adaptive_segments - r.segments) / r.segments,
                    r.adaptive_rounds, r.adaptive_seconds);
      s += line;
    }
  }

  s += std::string("\nThe paper's Table 1 as published (") + kPaperMachine + "):\n\n";
  s += "| dataset | paths | curves | handles | precomputation s/handle | update ms | FPS (browser) |\n"
       "|---|---|---|---|---|---|---|\n";
  int paper_max_curves = 0;
  for (const PaperRow& q : paper_table1()) {
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %d | %d | %d | %.2f | %.3g | %.0f |\n", q.dataset, q.paths, q.curves,
                  q.handles, q.seconds_per_handle, q.update_s * 1000, q.fps);
    s += line;
    paper_max_curves = std::max(paper_max_curves, q.curves);
  }

  const PaperRow& pv = paper_table1().front();
  const PaperRow* largest = &pv;
  for (const PaperRow& q : paper_table1())
    if (q.curves > largest->curves) largest = &q;
  s += std::string("\nBeside the paper: poivron is the only file in both tables. Below ") + largest->dataset +
       ", the paper's largest (" + std::to_string(largest->curves) + " curves, " + fmt("%.0f", largest->fps) +
       " FPS in its browser editor), come our files with more segments than it (not files of the paper). In "
       "brackets: the paper's time over ours (× faster, or × slower), and our FPS over the paper's, though the two "
       "measure different things (ours without a display).\n\n";
  s += "| dataset | segments | handles | binding s/handle | update ms | FPS |\n|---|---|---|---|---|---|\n";
  for (const Table1Row& r : rows) {
    if (!r.ok || std::string(r.dataset) != "poivron") continue;
    char line[256];
    std::snprintf(line, sizeof line, "| %s (paper) | %d | %d | %.2f | %.3g | %.0f (browser) |\n", pv.dataset, pv.curves,
                  pv.handles, pv.seconds_per_handle, pv.update_s * 1000, pv.fps);
    s += line;
    s += std::string("| ") + r.dataset + " (dcshape, default mesh: " + std::to_string(r.mesh_vertices) +
         " vertices) | " + std::to_string(r.segments) + " | " + std::to_string(r.handles) + " | " +
         versus("%.3f", r.seconds_per_handle, pv.seconds_per_handle) + " | " +
         versus("%.4f", r.update_ms, pv.update_s * 1000) + " | " + fmt("%.0f", r.fps) + ", no display (" +
         fmt("%.2f", r.fps / pv.fps) + "× the paper's) |\n";
    const Table1AllSamples& a = r.all_samples;
    if (a.measured && a.ok)
      s += std::string("| ") + r.dataset + " (dcshape, every sample a vertex: " + std::to_string(a.mesh_vertices) +
           " vertices) | " + std::to_string(r.segments) + " | " + std::to_string(r.handles) + " | " +
           versus("%.3f", a.seconds_per_handle, pv.seconds_per_handle) + " | " +
           versus("%.4f", a.update_ms, pv.update_s * 1000) + " | not measured |\n";
  }
  bool header = false;
  for (const Table1Row& r : rows) {
    if (!r.ok || r.segments <= paper_max_curves) continue;
    char line[256];
    if (!header) {
      std::snprintf(line, sizeof line, "| %s (paper, its largest) | %d | %d | %.2f | %.3g | %.0f (browser) |\n",
                    largest->dataset, largest->curves, largest->handles, largest->seconds_per_handle,
                    largest->update_s * 1000, largest->fps);
      s += line;
      header = true;
    }
    std::snprintf(line, sizeof line, "| %s (dcshape, default mesh) | %d | %d | %.3f | %.4f | %.0f, no display |\n",
                  r.dataset, r.segments, r.handles, r.seconds_per_handle, r.update_ms, r.fps);
    s += line;
    if (r.all_samples.measured && r.all_samples.ok) {
      std::snprintf(line, sizeof line,
                    "| %s (dcshape, every sample a vertex) | %d | %d | %.3f | %.4f | not measured |\n", r.dataset,
                    r.segments, r.handles, r.all_samples.seconds_per_handle, r.all_samples.update_ms);
      s += line;
    }
  }
  s += "\nProtocol: " + protocol_text(p) + "\n";
  return s;
}

std::string table1_csv(const std::vector<Table1Row>& rows) {
  // New columns go at the end: scripts read these by position too.
  std::string s =
      "dataset,paths,segments,handles,mesh_vertices,mesh_seconds,weights_seconds,seconds_per_handle,precompute_ms,"
      "update_ms,render_ms,width,height,fps,preview_render_ms,preview_width,preview_height,preview_fps,refit_error_px,"
      "peak_rss_mb,error,all_samples_mesh_vertices,all_samples_mesh_seconds,all_samples_weights_seconds,"
      "all_samples_seconds_per_handle,all_samples_update_ms,all_samples_peak_rss_mb,all_samples_error,"
      "max_sample_error_px,adaptive_refit_error_px,adaptive_segments_added,adaptive_rounds,adaptive_seconds\n";
  auto clean = [](std::string e) {
    std::replace(e.begin(), e.end(), ',', ';');
    std::replace(e.begin(), e.end(), '\n', ' ');
    return e;
  };
  for (const Table1Row& r : rows) {
    char line[1024];
    std::snprintf(line, sizeof line, "%s,%d,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,%.6g,%.6g,%d,%d,%.6g,%.6g,%.6g,%s",
                  r.dataset, r.paths, r.segments, r.handles, r.mesh_vertices, r.mesh_seconds, r.weights_seconds,
                  r.seconds_per_handle, r.precompute_ms, r.update_ms, r.render_ms, r.width, r.height, r.fps,
                  r.preview_render_ms, r.preview_width, r.preview_height, r.preview_fps, r.refit_error_px,
                  r.peak_rss_mb, clean(r.error).c_str());
    s += line;
    const Table1AllSamples& a = r.all_samples;
    if (a.measured && a.ok) {
      std::snprintf(line, sizeof line, ",%d,%.6g,%.6g,%.6g,%.6g,%.6g,", a.mesh_vertices, a.mesh_seconds,
                    a.weights_seconds, a.seconds_per_handle, a.update_ms, a.peak_rss_mb);
      s += line;
    } else {
      s += ",,,,,,," + (a.measured ? clean(a.error) : std::string());
    }
    if (r.ok && r.adaptive_segments > 0)
      std::snprintf(line, sizeof line, ",%.6g,%.6g,%d,%d,%.6g\n", r.sample_error_px, r.adaptive_error_px,
                    r.adaptive_segments - r.segments, r.adaptive_rounds, r.adaptive_seconds);
    else if (r.ok)
      std::snprintf(line, sizeof line, ",%.6g,,,,\n", r.sample_error_px);
    else
      std::snprintf(line, sizeof line, ",,,,,\n");
    s += line;
  }
  return s;
}

nlohmann::json table1_json(const std::vector<Table1Row>& rows, const Table1Protocol& p, const std::string& machine,
                           const std::string& build) {
  nlohmann::json j;
  j["machine"] = machine;
  j["build"] = build;
  j["protocol"] = {{"text", protocol_text(p)},
                   {"frames", p.frames},
                   {"drag_px", p.drag_px},
                   {"preview_scale", p.preview_scale},
                   {"threads", p.threads},
                   {"all_samples_max_segments", p.all_samples_max_segments},
                   {"adaptive_max_error_px", p.adaptive_max_error_px}};
  j["fps_definition"] = "1000 / (update_ms + render_ms), no display";
  j["rows"] = nlohmann::json::array();
  for (const Table1Row& r : rows) {
    nlohmann::json o = {{"dataset", r.dataset}, {"ok", r.ok}};
    if (!r.ok) {
      o["error"] = r.error;
    } else {
      o.update({{"paths", r.paths},
                {"segments", r.segments},
                {"handles", r.handles},
                {"mesh_vertices", r.mesh_vertices},
                {"mesh_seconds", r.mesh_seconds},
                {"weights_seconds", r.weights_seconds},
                {"seconds_per_handle", r.seconds_per_handle},
                {"precompute_ms", r.precompute_ms},
                {"update_ms", r.update_ms},
                {"render_ms", r.render_ms},
                {"width", r.width},
                {"height", r.height},
                {"fps", r.fps},
                {"preview_render_ms", r.preview_render_ms},
                {"preview_width", r.preview_width},
                {"preview_height", r.preview_height},
                {"preview_fps", r.preview_fps},
                {"refit_error_px", r.refit_error_px},
                {"max_sample_error_px", r.sample_error_px},
                {"peak_rss_mb", r.peak_rss_mb}});
      // The adaptive refit at the last frame: null where not measured.
      const bool adaptive = r.adaptive_segments > 0;
      auto measured = [&](auto v) { return adaptive ? nlohmann::json(v) : nlohmann::json(nullptr); };
      o.update({{"adaptive_refit_error_px", measured(r.adaptive_error_px)},
                {"adaptive_segments_added", measured(r.adaptive_segments - r.segments)},
                {"adaptive_rounds", measured(r.adaptive_rounds)},
                {"adaptive_seconds", measured(r.adaptive_seconds)}});
      // Every sample a vertex: null where not measured (above all_samples_max_segments) or failed.
      const Table1AllSamples& a = r.all_samples;
      const bool have = a.measured && a.ok;
      auto value = [&](double v) { return have ? nlohmann::json(v) : nlohmann::json(nullptr); };
      o.update({{"all_samples_measured", a.measured},
                {"all_samples_mesh_vertices", have ? nlohmann::json(a.mesh_vertices) : nlohmann::json(nullptr)},
                {"all_samples_mesh_seconds", value(a.mesh_seconds)},
                {"all_samples_weights_seconds", value(a.weights_seconds)},
                {"all_samples_seconds_per_handle", value(a.seconds_per_handle)},
                {"all_samples_update_ms", value(a.update_ms)},
                {"all_samples_peak_rss_mb", value(a.peak_rss_mb)}});
      if (a.measured && !a.ok) o["all_samples_error"] = a.error;
    }
    j["rows"].push_back(o);
  }
  j["paper_machine"] = kPaperMachine;
  j["paper"] = nlohmann::json::array();
  for (const PaperRow& r : paper_table1())
    j["paper"].push_back({{"dataset", r.dataset},
                          {"paths", r.paths},
                          {"segments", r.curves},
                          {"handles", r.handles},
                          {"seconds_per_handle", r.seconds_per_handle},
                          {"update_ms", r.update_s * 1000},
                          {"fps", r.fps}});
  return j;
}

}  // namespace dcshape::cli
