// Frames per second while dragging in the editor, measured by replays: for each case the
// editor opens a bundled example with a rig, binds, and a replay drags one handle (or cage
// vertex) around a circle for 120 frames at 100 % zoom; the editor's --frame-stats gives every frame's time.
// Two runs of each drag: the editor's automatic choice (full resolution while a frame's render
// takes at most 25 ms, else a preview of about 256² pixels; the preview size is printed), and
// the baseline, full resolution on every frame (--preview-scale 1).
//
// --playback (issue 23): the timeline played instead — the editor opens an animation (poivron's
// bundled one, and roses' of animate_bench), a replay presses Space and leaves the editor to its
// own loop for 5 s of real time; the figure is the animation frames shown per real second
// (at most the animation's 24), automatic and at full resolution (--preview-scale 1).
//
// Usage: editor_fps_bench [--frames N] [--only NAME] [--playback] [--xvfb | --display]
// Runs under xvfb-run (Mesa's software OpenGL: the window's drawing is on the CPU too) unless
// --display is given. Needs the editor built (dcshape-editor beside this program's build).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_common.h"
#include "roses_animation.h"
#include "dcshape/edit/view.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/animation_json.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/model/rig_presets.h"

using namespace dcshape;
namespace fs = std::filesystem;

namespace {

struct Case {
  std::string name, file, rig;  // rig: a bundled rig file, or "grid:N"
  std::vector<std::string> keys = {};  // pressed before the drag (overlays)
};

struct Figures {
  bool ok = false;
  std::string error;
  int frames = 0;
  double median_ms = 0, fps = 0, render_ms = 0;
  // Medians over the drag's frames of the frame's parts: the deformation update, the render,
  // the texture upload, the rest of the editor's frame (input, overlays, ImGui), the OpenGL
  // drawing (to glFinish) and the buffer swap.
  double update_ms = 0, all_render_ms = 0, upload_ms = 0, app_rest_ms = 0, draw_ms = 0, swap_ms = 0;
  int preview_frames = 0;  // drag frames shown as a preview
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The drag: press on `at` (canvas pixels), circle of 30 px radius around it, release.
std::string drag_replay(Vec2 at, int frames, const std::vector<std::string>& keys) {
  nlohmann::json ev = nlohmann::json::array();
  // 100 % first (the targets' zoom: one canvas pixel per screen pixel), then the overlay keys.
  ev.push_back({{"frame", 1}, {"type", "key"}, {"key", "1"}});
  for (std::size_t k = 0; k < keys.size(); ++k) ev.push_back({{"frame", 2 + int(k) % 2}, {"type", "key"}, {"key", keys[k]}});
  ev.push_back({{"frame", 4}, {"type", "mouse_move"}, {"canvas", {at.x, at.y}}});
  ev.push_back({{"frame", 5}, {"type", "mouse_down"}, {"button", "left"}});
  for (int k = 1; k <= frames; ++k) {
    const double a = 2 * M_PI * k / frames;
    const Vec2 p = at + Vec2{30 * (1 - std::cos(a)), 30 * std::sin(a)};
    ev.push_back({{"frame", 5 + k}, {"type", "mouse_move"}, {"canvas", {p.x, p.y}}});
  }
  ev.push_back({{"frame", 6 + frames}, {"type", "mouse_up"}, {"button", "left"}});
  return nlohmann::json({{"version", 1}, {"window", {1280, 800}}, {"events", ev}}).dump();
}

Figures run(const std::string& editor, const std::string& doc, const std::string& rig, const std::string& replay,
            double preview, const std::string& dir, bool xvfb) {
  Figures f;
  const std::string stats = dir + "/stats.json", err = dir + "/err.txt";
  const std::string cmd = std::string(xvfb ? "xvfb-run -a -s '-screen 0 1400x900x24' " : "") + "'" + editor + "' '" + doc +
                          "' --rig '" + rig + "' --replay '" + replay + "' --frame-stats '" + stats +
                          "' --preview-scale " + std::to_string(preview) + " --autosave-interval 0 2>'" + err + "'";
  if (std::system(cmd.c_str()) != 0) {
    f.error = "the editor failed: " + slurp(err);
    return f;
  }
  const nlohmann::json j = nlohmann::json::parse(slurp(stats), nullptr, false);
  if (j.is_discarded()) {
    f.error = "no frame stats";
    return f;
  }
  std::vector<double> render, update, all_render, upload, rest, draw, swap;
  for (const auto& fr : j["frames"]) {
    if (!fr["dragging"].get<bool>()) continue;
    f.preview_frames += fr["preview"].get<bool>();
    const double r = fr["render_ms"].get<double>(), up = fr["upload_ms"].get<double>();
    if (r > 0) render.push_back(r);
    update.push_back(fr["update_ms"].get<double>());
    all_render.push_back(r);
    upload.push_back(up);
    rest.push_back(fr["app_ms"].get<double>() - r - up - fr["update_ms"].get<double>());
    draw.push_back(fr["draw_ms"].get<double>());
    swap.push_back(fr["swap_ms"].get<double>());
  }
  f.update_ms = median(update);
  f.all_render_ms = median(all_render);
  f.upload_ms = median(upload);
  f.app_rest_ms = median(rest);
  f.draw_ms = median(draw);
  f.swap_ms = median(swap);
  f.frames = j["dragging_frames"].get<int>();
  f.median_ms = j["dragging_median_ms"].get<double>();
  f.fps = j["dragging_fps"].get<double>();
  f.render_ms = median(render);
  f.ok = f.frames > 0;
  return f;
}

// Plays `animation` for `seconds` of real time in the editor: animation frames shown per second.
struct Playback {
  bool ok = false;
  std::string error;
  int frames = 0, previews = 0;
  double seconds = 0, fps = 0, render_ms = 0;
};

Playback play(const std::string& editor, const std::string& animation, double preview, double seconds,
              const std::string& dir, bool xvfb) {
  Playback p;
  const std::string replay = dir + "/play.json", stats = dir + "/play_stats.json", err = dir + "/err.txt";
  nlohmann::json ev = nlohmann::json::array();
  ev.push_back({{"frame", 3}, {"type", "key"}, {"key", "Space"}});
  ev.push_back({{"frame", 5}, {"type", "idle"}, {"seconds", seconds}});
  ev.push_back({{"frame", 6}, {"type", "key"}, {"key", "Space"}});
  if (!write_file_atomically(replay, nlohmann::json({{"version", 1}, {"window", {1280, 800}}, {"events", ev}}).dump()))
    return p;
  const std::string cmd = std::string(xvfb ? "xvfb-run -a -s '-screen 0 1400x900x24' " : "") + "'" + editor + "' '" +
                          animation + "' --replay '" + replay + "' --frame-stats '" + stats + "' --preview-scale " +
                          std::to_string(preview) + " --autosave-interval 0 2>'" + err + "'";
  if (std::system(cmd.c_str()) != 0) {
    p.error = "the editor failed: " + slurp(err);
    return p;
  }
  const nlohmann::json j = nlohmann::json::parse(slurp(stats), nullptr, false);
  if (j.is_discarded()) {
    p.error = "no frame stats";
    return p;
  }
  std::vector<double> render;
  for (const auto& fr : j["frames"])
    if (fr["playing"].get<bool>() && fr["render_ms"].get<double>() > 0) {
      render.push_back(fr["render_ms"].get<double>());
      p.previews += fr["preview"].get<bool>();
    }
  p.frames = j["played_frames"].get<int>();
  p.seconds = j["played_seconds"].get<double>();
  p.fps = j["playback_fps"].get<double>();
  p.render_ms = median(render);
  p.ok = p.frames > 0;
  return p;
}

int playback_section(const std::string& editor, const std::string& data, const fs::path& dir, bool xvfb) {
  std::printf("editor_fps_bench --playback: machine %s, %s build, window 1280x800 under %s, 5 s of real-time playback\n",
              machine_name().c_str(), kBuildType, xvfb ? "xvfb-run (Mesa llvmpipe)" : "the display");
  std::printf("%-9s %5s | %-40s | %-40s\n", "animation", "fps", "automatic: frames/s (frames, preview draws, ms)",
              "full size: frames/s (frames, render ms)");
  int failures = 0;
  for (const char* name : {"poivron", "roses"}) {
    std::string animation = data + "/examples/animations/poivron.json";
    double fps = 24;
    if (std::string(name) == "roses") {
      Result<LoadedDocument> d = load_document(data + "/examples/roses.xml");
      if (!d) return 1;
      Animation a = bench::roses_animation(d->document);
      a.document = fs::absolute(data + "/examples/roses.xml").string();
      animation = (dir / "roses_animation.json").string();
      if (!write_file_atomically(animation, write_animation(a))) return 1;
      fps = a.fps;
    }
    const Playback autom = play(editor, animation, 0.0, 5.0, dir.string(), xvfb);
    const Playback full = play(editor, animation, 1.0, 5.0, dir.string(), xvfb);
    if (!autom.ok || !full.ok) {
      std::printf("%-9s error: %s\n", name, (autom.ok ? full.error : autom.error).c_str());
      ++failures;
      continue;
    }
    std::printf("%-9s %5.0f | %8.1f (%d frames, %d preview draws, %5.1f ms)| %8.1f (%d frames, %5.1f ms)\n", name, fps,
                autom.fps, autom.frames, autom.previews, autom.render_ms, full.fps, full.frames, full.render_ms);
  }
  std::printf("Frames/s: distinct animation frames shown per real second while playing (at most the animation's\n"
              "fps; a late frame is skipped, not slowed). Target (issue 23): 24 on poivron and on roses.\n");
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 120;
  std::string only;
  bool xvfb = true, playback = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::max(10, std::atoi(argv[++i]));
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (a == "--display") xvfb = false;
    else if (a == "--playback") playback = true;
    else if (a == "--xvfb") xvfb = true;
    else {
      std::fprintf(stderr, "usage: editor_fps_bench [--frames N] [--only NAME] [--playback] [--xvfb | --display]\n");
      return 2;
    }
  }
  const std::string editor = DCSHAPE_EDITOR_PATH;
  if (!fs::exists(editor)) {
    std::fprintf(stderr, "editor_fps_bench: %s was not built\n", editor.c_str());
    return 1;
  }
  if (xvfb && std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "editor_fps_bench: xvfb-run is not installed (or pass --display)\n");
    return 1;
  }
  const std::string data = DCSHAPE_DATA_DIR;
  const std::vector<Case> cases = {
      {"poivron", "poivron.xml", "rigs/poivron_points.json"},
      {"lady_bug", "lady_bug.xml", "rigs/lady_bug_cage.json"},
      {"roses", "roses.xml", "grid:40"},
      {"roses T+W", "roses.xml", "grid:40", {"T", "W"}},  // triangulation and the dragged handle's weights on
  };
  const fs::path dir = fs::temp_directory_path() / ("dcshape_editor_fps_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  if (playback) {
    const int failed = playback_section(editor, data, dir, xvfb);
    fs::remove_all(dir);
    return failed ? 1 : 0;
  }
  std::printf("editor_fps_bench: machine %s, %s build, window 1280x800 under %s, drag of %d frames\n",
              machine_name().c_str(), kBuildType, xvfb ? "xvfb-run (Mesa llvmpipe)" : "the display", frames);
  std::printf("%-11s %9s %17s | %-26s | %-26s | %s\n", "file", "segments", "rig (drag the first)", "automatic: preview frame ms FPS",
              "full size: frame ms  FPS", "preview render ms");
  int failures = 0;
  std::vector<std::pair<std::string, Figures>> parts;
  for (const Case& c : cases) {
    if (!only.empty() && c.name.rfind(only, 0) != 0) continue;
    const std::string doc = data + "/examples/" + c.file;
    Result<LoadedDocument> d = load_document(doc);
    if (!d) {
      std::printf("%-10s error: %s\n", c.name.c_str(), d.error().message.c_str());
      ++failures;
      continue;
    }
    Rig rig;
    std::string rig_path;
    if (c.rig.rfind("grid:", 0) == 0) {
      rig = grid_handles(d->document, std::atoi(c.rig.c_str() + 5));
      rig_path = (dir / (c.name + "_rig.json")).string();
      if (!write_file_atomically(rig_path, write_rig(rig))) return 1;
    } else {
      rig_path = data + "/examples/" + c.rig;
      Result<Rig> r = read_rig(rig_path);
      if (!r) return 1;
      rig = *r;
    }
    // Drag the first point handle, else cage vertex 0, from where the rig puts it.
    const Vec2 at = !rig.handles.empty() ? rig.handles[0].rest + rig.handles[0].translate
                                         : (rig.cage.target.empty() ? rig.cage.rest[0] : rig.cage.target[0]);
    const std::string replay = (dir / (c.name + "_drag.json")).string();
    if (!write_file_atomically(replay, drag_replay(at, frames, c.keys))) return 1;
    const Figures prev = run(editor, doc, rig_path, replay, 0.0, dir.string(), xvfb);
    const Figures full = run(editor, doc, rig_path, replay, 1.0, dir.string(), xvfb);
    if (!prev.ok || !full.ok) {
      std::printf("%-10s error: %s\n", c.name.c_str(), (prev.ok ? full.error : prev.error).c_str());
      ++failures;
      continue;
    }
    const std::string what = rig.has_cage() ? std::to_string(rig.cage.rest.size()) + "-vertex cage"
                                            : std::to_string(rig.handles.size()) + " points";
    const double ps = drag_preview_scale(d->document.width, d->document.height);
    char size[32];
    std::snprintf(size, sizeof size, "%dx%d", int(d->document.width * ps), int(d->document.height * ps));
    std::printf("%-11s %9d %17s | %9s %8.1f %5.0f | %13.1f %10.0f | %.1f (frames %.2fx faster than full)\n", c.name.c_str(),
                d->document.segment_count(), what.c_str(), size, prev.median_ms, prev.fps, full.median_ms, full.fps,
                prev.render_ms, full.median_ms / prev.median_ms);
    std::printf("%-11s automatic run: %d of %d drag frames were previews\n", "", prev.preview_frames, prev.frames);
    parts.push_back({c.name, full});
  }
  std::printf("Frame ms: median wall time of the frames during the drag (input, deformation update, render,\n"
              "texture upload, overlays, OpenGL). Targets (issue 7): poivron >= 60 FPS, roses >= 30 FPS;\n"
              "issue 21: the same at full resolution (the full-size column).\n\n");
  std::printf("Full-size drag frames by part (medians, ms): update, render, texture upload, rest of the editor's frame,\n"
              "OpenGL drawing (to glFinish), buffer swap\n");
  for (const auto& [name, f] : parts)
    std::printf("%-11s update %.2f  render %.1f  upload %.2f  rest %.2f  draw %.2f  swap %.2f\n", name.c_str(), f.update_ms,
                f.all_render_ms, f.upload_ms, f.app_rest_ms, f.draw_ms, f.swap_ms);
  fs::remove_all(dir);
  return failures ? 1 : 0;
}
