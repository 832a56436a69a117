// Views and posters: what the editor renders at a zoom, and tiled exports.
//
// Views: a 1280 × 800 window of the image at zoom Z (the canvas at Z× resolution), centred on
// the canvas, on poivron and roses, for Z = 1, 4, 8, 16: cold (the first render at this zoom,
// in a renderer that has rendered the canvas at 1× before: what a zoom costs) and warm (the
// same view after one path moved by 0.25 px, median and worst of the frames: a drag at that zoom).
// Baseline in the same run: the whole image at that zoom in one piece (cold and warm), where
// it fits in memory (≤ 64 Mpx).
// Poster: poivron at 16384² through `dcshape render --scale 32` (tiles of 1536 px streamed to the
// PNG) in a child process: wall time and peak memory; baseline: the 2048² one-piece render.
//
// Usage: view_bench [--frames N] [--threads N] [--data DIR] [--no-poster]

#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_common.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/render/renderer.h"

using namespace dcshape;
using namespace dcshape::bench;

namespace {

struct Figures {
  double cold_ms = -1, warm_ms = -1, warm_max_ms = -1;
  int warm_iterations = 0;
};

// Renders `o` cold (after a 1× render of the same renderer) and warm over `frames` frames in
// which path 0 moves by 0.25 px each.
Figures measure(const Document& doc0, const RenderOptions& o, int frames, int threads) {
  Figures f;
  Document doc = doc0;
  Renderer r(threads);
  Image img;
  if (!r.render_into(doc, RenderOptions{}, img)) return f;
  double t = now_ms();
  if (!r.render_into(doc, o, img)) return f;
  f.cold_ms = now_ms() - t;
  std::vector<double> warm;
  double iterations = 0;
  for (int k = 0; k < frames; ++k) {
    for (Vec2& p : doc.paths[0].points) p.x += 0.25;
    t = now_ms();
    if (!r.render_into(doc, o, img)) return f;
    warm.push_back(now_ms() - t);
    iterations += r.stats().solve.iterations;
  }
  f.warm_ms = median(warm);
  f.warm_max_ms = *std::max_element(warm.begin(), warm.end());
  f.warm_iterations = int(std::lround(iterations / std::max(1, frames)));
  return f;
}

struct Row {
  double view_cold, view_warm, view_warm_max, whole_cold, whole_warm, peak_mb;
  int view_iterations;
};

}  // namespace

int main(int argc, char** argv) {
  int frames = 10, threads = 2;
  bool poster = true;
  std::string data = DCSHAPE_DATA_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--no-poster") poster = false;
    else {
      std::printf("usage: view_bench [--frames N] [--threads N] [--data DIR] [--no-poster]\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  std::printf("view_bench: machine %s, %d threads, %s build\n", machine_name().c_str(), threads, kBuildType);
  std::printf("Views of 1280 x 800 pixels centred on the canvas; warm: median and worst of %d frames, one path moved 0.25 px each.\n\n",
              frames);
  std::printf("| file | zoom | view cold ms | view warm ms (iterations) | worst warm ms | whole image | whole cold ms | whole warm ms |\n"
              "|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  for (const char* name : {"poivron", "roses"}) {
    Result<LoadedDocument> loaded = load_document(data + "/examples/" + name + ".xml");
    if (!loaded) {
      std::printf("%s: %s\n", name, loaded.error().message.c_str());
      ++failures;
      continue;
    }
    const Document& doc = loaded->document;
    for (int zoom : {1, 4, 8, 16}) {
      const int FW = doc.width * zoom, FH = doc.height * zoom;
      RenderOptions view;
      view.scale = zoom;
      const int w = std::min(1280, FW), h = std::min(800, FH);
      view.window = PixelRect{(FW - w) / 2, (FH - h) / 2, w, h};
      RenderOptions whole;
      whole.scale = zoom;
      const bool fits = double(FW) * FH <= 64.0 * 1024 * 1024;
      std::optional<Row> row = run_in_child<Row>([&] {
        Row r{};
        const Figures v = measure(doc, view, frames, threads);
        r.view_cold = v.cold_ms;
        r.view_warm = v.warm_ms;
        r.view_warm_max = v.warm_max_ms;
        r.view_iterations = v.warm_iterations;
        const Figures b = fits ? measure(doc, whole, std::min(frames, 3), threads) : Figures{};
        r.whole_cold = b.cold_ms;
        r.whole_warm = b.warm_ms;
        return r;
      });
      if (!row || row->view_cold < 0) {
        std::printf("| %s | %d× | failed |\n", name, zoom);
        ++failures;
        continue;
      }
      char wc[32] = "not run (over 64 Mpx)", ww[32] = "";
      if (fits) {
        std::snprintf(wc, sizeof wc, "%.0f", row->whole_cold);
        std::snprintf(ww, sizeof ww, "%.1f", row->whole_warm);
      }
      std::printf("| %s | %d× | %.0f | %.1f (%d) | %.1f | %d × %d | %s | %s |\n", name, zoom, row->view_cold, row->view_warm,
                  row->view_iterations, row->view_warm_max, FW, FH, wc, ww);
      std::fflush(stdout);
    }
  }
  std::printf("\nTargets (issue 21): a 1280 x 800 view at 8x on poivron <= 25 ms warm and <= 200 ms cold.\n");
  if (poster) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("dcshape_view_bench_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string cli = std::filesystem::path(argv[0]).parent_path().parent_path().string() + "/dcshape";
    const std::string doc = data + "/examples/poivron.xml";
    for (const char* scale : {"4", "32"}) {
      const std::string cmd = "'" + cli + "' render '" + doc + "' -o '" + (dir / "p.png").string() + "' --scale " + scale +
                              " --threads " + std::to_string(threads) + (std::string(scale) == "4" ? " --tile-above 100000000" : "") +
                              " 2>/dev/null";
      const double t = now_ms();
      const pid_t pid = fork();
      if (pid == 0) {
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
      }
      int status = 0;
      rusage u{};
      wait4(pid, &status, 0, &u);
      const double s = (now_ms() - t) / 1000.0;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!ok) ++failures;
      std::printf("poivron --scale %s (%s): %s %.1f s, peak %.0f MiB\n", scale,
                  std::string(scale) == "4" ? "2048², one piece: the baseline" : "16384², tiles of 1536 streamed",
                  ok ? "" : "FAILED", s, double(u.ru_maxrss) / 1024.0);
      std::fflush(stdout);
    }
    std::filesystem::remove_all(dir);
    std::printf("Target (issue 21): the 16384² poivron export <= 60 s with peak memory <= 1.5 GiB.\n");
  }
  return failures ? 1 : 0;
}
