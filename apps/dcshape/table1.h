// `dcshape bench table1`: the paper's Table 1 measured here, with a fixed protocol, and its
// outputs (Markdown, CSV, JSON, plot).
//
// Index: Table1Case / table1_cases (datasets and handle counts) · Table1Protocol ·
// Table1AllSamples · Table1Row · measure_table1_row · measure_table1_all_samples · paper_table1 ·
// speed_ratio_text · table1_markdown / table1_csv / table1_json.
//
// FPS here is 1000 / (update ms + render ms) of the library alone, with no display (no window,
// texture upload or drawing); the paper's FPS is its browser editor's frame rate while dragging
// (JavaScript, WebGL on a GTX 960). The editor's own frame rate is editor_fps_bench's.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dcshape::cli {

struct Table1Case {
  std::string dataset;  ///< name in the table (file stem)
  std::string path;     ///< the file
  int handles = 8;      ///< point handles, placed by grid_handles(doc, handles, 42)
};

/// The bundled datasets with their handle counts (poivron 8 as in the paper; 12–40 for the others,
/// growing with size as the paper's 2–40), then every .xml in `extra_dirs` with 20 handles.
std::vector<Table1Case> table1_cases(const std::string& data_dir, const std::vector<std::string>& extra_dirs);

struct Table1Protocol {
  int frames = 60;            ///< frames of the scripted drag
  double drag_px = 40.0;      ///< how far the dragged handle goes
  double preview_scale = 0.5; ///< preview resolution, times the canvas
  int threads = 2;            ///< binding, update and rendering threads
  /// Also bind with every sample a mesh vertex (--merge-tolerance 0: tolerance 0, growth 0; the
  /// paper's mesh as its Section III-A2 describes it) the datasets of at most this many segments
  /// (the paper's are 79–310); 0: none. It takes 10–30 s a dataset where the default takes 0.2 s.
  int all_samples_max_segments = 400;
  /// The bound of the adaptive refit measured at the drag's last frame (deform
  /// --max-refit-error), pixels; 0: not measured.
  double adaptive_max_error_px = 0.25;
};

/// The binding with every sample a mesh vertex, measured in a process of its own
/// (measure_table1_all_samples); trivially copyable.
struct Table1AllSamples {
  bool measured = false;  ///< false: the dataset is above Table1Protocol::all_samples_max_segments
  bool ok = false;
  char error[300] = {};
  int mesh_vertices = 0;
  double mesh_seconds = 0, weights_seconds = 0;
  double seconds_per_handle = 0;  ///< (mesh + weights seconds) / handles
  double update_ms = 0;           ///< median over the drag's frames, this binding, timed as Table1Row::update_ms
  double peak_rss_mb = 0;         ///< of its own process
};

/// One row, trivially copyable (it comes back from a forked child through a pipe).
struct Table1Row {
  bool ok = false;
  char error[300] = {};
  char dataset[64] = {};
  int paths = 0, segments = 0, handles = 0, mesh_vertices = 0;
  int width = 0, height = 0, preview_width = 0, preview_height = 0;
  double mesh_seconds = 0, weights_seconds = 0, precompute_ms = 0;
  double seconds_per_handle = 0;    ///< (mesh + weights seconds) / handles, the paper's Precomputation/h
  double update_ms = 0;             ///< median over the frames: all transforms → all control points
  double render_ms = 0;             ///< median warm render per frame at full resolution
  double preview_render_ms = 0;     ///< the same at the preview resolution
  /// 1000 / (update_ms + render_ms) and 1000 / (update_ms + preview_render_ms): no display.
  double fps = 0, preview_fps = 0;
  double refit_error_px = 0;        ///< at the last frame: two-sided, dense (RefitAccuracy)
  double sample_error_px = 0;       ///< at the last frame: one-sided, at the fitting samples
  /// deform_adaptive at the last frame with Table1Protocol::adaptive_max_error_px (0: not run).
  double adaptive_error_px = 0;
  int adaptive_segments = 0;        ///< the refined document's segments
  int adaptive_rounds = 0;
  double adaptive_seconds = 0;
  double peak_rss_mb = 0;
  Table1AllSamples all_samples;     ///< the same rig bound with every sample a vertex
};

/// Binds, deforms and renders one dataset by the protocol (run it in a child process for its
/// own peak memory). Leaves `all_samples` unmeasured.
Table1Row measure_table1_row(const Table1Case& c, const Table1Protocol& protocol);

/// Binds the same rig with merge tolerance 0 and growth 0 (every sample a vertex) and times the
/// drag's updates with that binding (run it in a child process of its own too).
Table1AllSamples measure_table1_all_samples(const Table1Case& c, const Table1Protocol& protocol);

/// The paper's published Table 1 rows (3.3 GHz Intel Dual Core i5 + GTX 960; FPS of its browser
/// editor): dataset, paths, curves, handles, precomputation s per handle, update s, FPS. Panda
/// (310 curves, 33 FPS) is its largest.
struct PaperRow {
  const char* dataset;
  int paths, curves, handles;
  double seconds_per_handle, update_s, fps;
};
const std::vector<PaperRow>& paper_table1();

/// "55× faster" or "4.8× slower": the paper's time over ours (both > 0), %.0f from 10 up,
/// %.1f below; never a ratio below 1.
std::string speed_ratio_text(double paper, double ours);

std::string table1_markdown(const std::vector<Table1Row>& rows, const Table1Protocol& p, const std::string& machine,
                            const std::string& build);
std::string table1_csv(const std::vector<Table1Row>& rows);
nlohmann::json table1_json(const std::vector<Table1Row>& rows, const Table1Protocol& p, const std::string& machine,
                           const std::string& build);

}  // namespace dcshape::cli
