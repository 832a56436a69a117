// `dcshape bench table1`: the paper's Table 1 measured here, with a fixed protocol, and its
// outputs (Markdown, CSV, JSON, plot).
//
// Index: Table1Case / table1_cases (datasets and handle counts) · Table1Protocol · Table1Row ·
// measure_table1_row · paper_table1 · table1_markdown / table1_csv / table1_json.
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
};

/// One row, trivially copyable (it comes back from a forked child through a pipe).
struct Table1Row {
  bool ok = false;
  char error[300] = {};
  char dataset[64] = {};
  int paths = 0, segments = 0, handles = 0, mesh_vertices = 0;
  int width = 0, height = 0, preview_width = 0, preview_height = 0;
  double mesh_seconds = 0, weights_seconds = 0, seconds_per_handle = 0, precompute_ms = 0;
  double update_ms = 0;             ///< median over the frames: all transforms → all control points
  double render_ms = 0;             ///< median warm render per frame at full resolution
  double preview_render_ms = 0;     ///< the same at the preview resolution
  double fps = 0, preview_fps = 0;  ///< 1000 / (update + render)
  double refit_error_px = 0;        ///< at the last frame
  double peak_rss_mb = 0;
};

/// Binds, deforms and renders one dataset by the protocol (run it in a child process for its
/// own peak memory).
Table1Row measure_table1_row(const Table1Case& c, const Table1Protocol& protocol);

/// The paper's published Table 1 rows (3.3 GHz Core i5 + GTX 960): dataset, paths, curves,
/// handles, precomputation s per handle, update s, FPS.
struct PaperRow {
  const char* dataset;
  int paths, curves, handles;
  double seconds_per_handle, update_s, fps;
};
const std::vector<PaperRow>& paper_table1();

std::string table1_markdown(const std::vector<Table1Row>& rows, const Table1Protocol& p, const std::string& machine,
                            const std::string& build);
std::string table1_csv(const std::vector<Table1Row>& rows);
nlohmann::json table1_json(const std::vector<Table1Row>& rows, const Table1Protocol& p, const std::string& machine,
                           const std::string& build);

}  // namespace dcshape::cli
