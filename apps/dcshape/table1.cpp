#include "table1.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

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

  // The drag: the middle handle moves 40 px to the right along a sine, one step per frame.
  const int dragged = row.handles / 2;
  auto frame_transforms = [&](int f) {
    const double s = double(f) / protocol.frames;
    rig.handles[std::size_t(dragged)].translate = {protocol.drag_px * s, 0.5 * protocol.drag_px * std::sin(2 * M_PI * s)};
    return handle_transforms(rig);
  };
  auto run = [&](double scale, double& render_ms, int& w, int& h, std::vector<double>* updates) -> Status {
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
      const std::vector<Affine2> T = frame_transforms(f);
      const double a = now_ms();
      if (Status s = deformer->update(T, points, &pool); !s) return s;
      const double u = now_ms() - a;
      deformer->apply(points, frame);
      const double r0 = now_ms();
      if (Status s = renderer.render_into(frame, ro, img); !s) return s;
      renders.push_back(now_ms() - r0);
      if (updates) updates->push_back(u);
    }
    render_ms = median(renders);
    return {};
  };
  std::vector<double> updates;
  if (Status s = run(1.0, row.render_ms, row.width, row.height, &updates); !s) return fail(s.error().message);
  if (Status s = run(protocol.preview_scale, row.preview_render_ms, row.preview_width, row.preview_height, nullptr); !s)
    return fail(s.error().message);
  row.update_ms = median(updates);
  row.fps = 1000.0 / (row.update_ms + row.render_ms);
  row.preview_fps = 1000.0 / (row.update_ms + row.preview_render_ms);
  const std::vector<Affine2> last = frame_transforms(protocol.frames);
  Result<Document> out = deformer->deform(last, &pool);
  if (!out) return fail(out.error().message);
  row.refit_error_px = deformer->accuracy(*out, last, &pool).max_refit_error_px;
  row.peak_rss_mb = peak_rss_mb();
  row.ok = true;
  return row;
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

std::string protocol_text(const Table1Protocol& p) {
  return "Handles: grid_handles(doc, m, seed 42) (a jittered grid over the paths' bounding box shrunk by 10 % a "
         "side). Binding: default options (100 samples per segment, merge tolerance 5 px, min angle 20°), " +
         std::to_string(p.threads) + " threads. Drag: " + std::to_string(p.frames) +
         " frames; at frame f the middle handle (index m/2) is translated by (" + fmt("%.0f", p.drag_px) +
         "·f/F, " + fmt("%.0f", p.drag_px / 2) +
         "·sin(2πf/F)) px. Each frame: update (all handle transforms → all refitted control points), then a warm "
         "render. Figures are medians over the frames; the first (cold) render is not timed. Preview: the canvas × " +
         fmt("%.2g", p.preview_scale) + ". FPS = 1000 / (update ms + render ms). One process per dataset.";
}

}  // namespace

std::string table1_markdown(const std::vector<Table1Row>& rows, const Table1Protocol& p, const std::string& machine,
                            const std::string& build) {
  std::string s;
  s += "Machine: " + machine + ". Build: " + build + ".\n\n";
  s += "| dataset | paths | segments | handles | mesh vertices | binding s/handle | update ms | render ms (size) | "
       "FPS | preview ms (size) | preview FPS | refit error px | peak MiB |\n";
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
  s += "\nThe paper (3.3 GHz Core i5, GTX 960) beside ours; ratio = how many times better we are:\n\n";
  s += "| dataset | segments | handles | binding s/handle | update ms | FPS |\n|---|---|---|---|---|---|\n";
  const PaperRow& pv = paper_table1().front();
  for (const Table1Row& r : rows) {
    if (!r.ok) continue;
    char line[512];
    if (std::string(r.dataset) == "poivron") {
      std::snprintf(line, sizeof line,
                    "| Poivron (paper) | %d | %d | %.2f | %.3g | %.0f |\n"
                    "| poivron (dcshape) | %d | %d | %.3f (%.0f×) | %.4f (%.0f×) | %.0f (%.1f×) |\n",
                    pv.curves, pv.handles, pv.seconds_per_handle, pv.update_s * 1000, pv.fps, r.segments, r.handles,
                    r.seconds_per_handle, pv.seconds_per_handle / r.seconds_per_handle, r.update_ms,
                    pv.update_s * 1000 / r.update_ms, r.fps, r.fps / pv.fps);
      s += line;
    }
  }
  for (const Table1Row& r : rows) {
    if (!r.ok || r.segments < 300) continue;  // the paper: "smooth only below ~300 curves"
    char line[256];
    std::snprintf(line, sizeof line, "| %s (dcshape; the paper could not run it live) | %d | %d | %.3f | %.4f | %.0f |\n",
                  r.dataset, r.segments, r.handles, r.seconds_per_handle, r.update_ms, r.fps);
    s += line;
  }
  s += "\nProtocol: " + protocol_text(p) + "\n";
  return s;
}

std::string table1_csv(const std::vector<Table1Row>& rows) {
  std::string s =
      "dataset,paths,segments,handles,mesh_vertices,mesh_seconds,weights_seconds,seconds_per_handle,precompute_ms,"
      "update_ms,render_ms,width,height,fps,preview_render_ms,preview_width,preview_height,preview_fps,refit_error_px,"
      "peak_rss_mb,error\n";
  for (const Table1Row& r : rows) {
    char line[1024];
    std::string err = r.error;
    std::replace(err.begin(), err.end(), ',', ';');
    std::replace(err.begin(), err.end(), '\n', ' ');
    std::snprintf(line, sizeof line, "%s,%d,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,%.6g,%.6g,%d,%d,%.6g,%.6g,%.6g,%s\n",
                  r.dataset, r.paths, r.segments, r.handles, r.mesh_vertices, r.mesh_seconds, r.weights_seconds,
                  r.seconds_per_handle, r.precompute_ms, r.update_ms, r.render_ms, r.width, r.height, r.fps,
                  r.preview_render_ms, r.preview_width, r.preview_height, r.preview_fps, r.refit_error_px,
                  r.peak_rss_mb, err.c_str());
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
                   {"threads", p.threads}};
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
                {"peak_rss_mb", r.peak_rss_mb}});
    }
    j["rows"].push_back(o);
  }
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
