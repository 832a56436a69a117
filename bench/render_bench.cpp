// Rendering benchmark: cold render, warm re-render while dragging, a large export, and the
// direct sparse solve of the same system as the baseline, for the bundled datasets.
//
// Usage: render_bench [--frames N] [--threads N] [--data DIR] [FILE ...]
// Without FILEs it runs poivron, lady_bug, roses and dolphin from the bundled data folder.
// Each dataset runs in a child process so that its peak memory is its own.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "bench_common.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/render/direct_solver.h"
#include "dcshape/render/renderer.h"
#include "dcshape/util/big_buffer.h"

using namespace dcshape;
using namespace dcshape::bench;

namespace {

struct Row {
  char name[64];
  int width, height, segments;
  double cold_ms;
  int cold_iterations;
  double warm_ms, warm_noblur_ms, warm_iterations;
  double direct_ms, max_error_255;
  double warm_error_255;  // last warm frame against its direct solve
  double export_ms;              // 2048² export in this process, median of 3, < 0 if not run
  double export_new_process_ms;  // the same in a new process each time, median of 3
  double export_new_process_peak_mb;
  double stage_ms[4];  // warm frames with blur, medians: raster, setup, solve, finish
  double peak_mb;
  int ok;
  char error[256];
};

// The largest difference (R, G, B, in 1/255) between the renderer's last solution and a direct
// CHOLMOD solve of the same system; −1 if the direct solve failed. *solve_ms (if given): the time
// of the direct solve alone.
double difference_from_direct_255(const Renderer& r, double* solve_ms = nullptr) {
  const double t = now_ms();
  Result<std::vector<f4>> direct = solve_direct(r.system(), 1e-9, nullptr);
  if (solve_ms != nullptr) *solve_ms = now_ms() - t;
  if (!direct) return -1;
  const GridSystem& s = r.system();
  double m = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < 3; ++c)
        m = std::max(m, double(std::fabs((*direct)[s.index(x, y)][c] - r.solution()[s.index(x, y)][c])));
  return m * 255.0;
}

// One 2048² export of `doc`: render (one-shot, as `dcshape render` and the editor's export) and
// PNG encoding, no file.
struct ExportResult {
  double ms, peak_mb;
  int ok;
};
ExportResult export_2048_once(const Document& doc, int threads) {
  ExportResult out{0, 0, 0};
  Renderer big(threads);
  RenderOptions e;
  e.width = 2048;
  e.height = 2048;
  e.keep_work_memory = false;
  const double t0 = now_ms();
  Result<Image> img = big.render(doc, e);
  if (img) {
    Result<std::string> png = encode_png(to_rgb8(*img, &big.pool()), &big.pool());
    out.ok = png ? 1 : 0;
  }
  out.ms = now_ms() - t0;
  out.peak_mb = peak_rss_mb();
  return out;
}

// The same in a new process set up as `dcshape render` is (reuse_freed_memory, fresh pages):
// what a user of the command waits for. Forked from the benchmark's main process while its
// heap is small, so that the child's buffers are new pages, not copies of the parent's.
std::optional<ExportResult> export_2048_new_process(const std::string& path, int threads) {
  return run_in_child<ExportResult>([&] {
    reuse_freed_memory();
    Result<LoadedDocument> loaded = load_document(path);
    if (!loaded) return ExportResult{0, 0, 0};
    return export_2048_once(loaded->document, threads);
  });
}

Row run(const std::string& path, int frames, int threads, bool export_2048) {
  Row row{};
  std::snprintf(row.name, sizeof row.name, "%s", path.substr(path.find_last_of('/') + 1).c_str());
  row.export_ms = -1;
  Result<LoadedDocument> loaded = load_document(path);
  if (!loaded) {
    std::snprintf(row.error, sizeof row.error, "%s", loaded.error().message.c_str());
    return row;
  }
  Document doc = loaded->document;
  row.width = doc.width;
  row.height = doc.height;
  row.segments = doc.segment_count();
  Renderer r(threads);
  RenderOptions o;

  double t = now_ms();
  Result<Image> cold = r.render(doc, o);
  row.cold_ms = now_ms() - t;
  row.cold_iterations = r.stats().solve.iterations;
  if (!cold) {
    std::snprintf(row.error, sizeof row.error, "%s", cold.error().message.c_str());
    return row;
  }

  // Baseline: the same discrete system by a sparse Cholesky factorization (CHOLMOD).
  row.max_error_255 = difference_from_direct_255(r, &row.direct_ms);

  // Warm frames: every control point takes a random step of up to 2 px per frame, the renderer
  // starts from the previous frame. With and without the blur pass (the editor's drag preview).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(0.0, 6.283185307179586), len(0.0, 2.0);
  auto step = [&] {
    for (Path& p : doc.paths)
      for (Vec2& q : p.points) {
        const double a = ang(rng), l = len(rng);
        q += Vec2{l * std::cos(a), l * std::sin(a)};
      }
  };
  std::vector<double> warm, warm_nb, iters, stages[4];
  Image frame;  // reused, as a live view does
  for (int f = 0; f < frames; ++f) {
    step();
    t = now_ms();
    Status st = r.render_into(doc, o, frame);
    warm.push_back(now_ms() - t);
    iters.push_back(r.stats().solve.iterations);
    stages[0].push_back(r.stats().raster_ms);
    stages[1].push_back(r.stats().setup_ms);
    stages[2].push_back(r.stats().solve_ms);
    stages[3].push_back(r.stats().finish_ms);
  }
  // The last warm frame against the direct solve of its own system: the error of a drag's
  // frames (each converged to RenderOptions::warm_tolerance from the one before).
  row.warm_error_255 = difference_from_direct_255(r);
  RenderOptions nb = o;
  nb.blur = false;
  for (int f = 0; f < frames; ++f) {
    step();
    t = now_ms();
    Status st = r.render_into(doc, nb, frame);
    warm_nb.push_back(now_ms() - t);
  }
  row.warm_ms = median(warm);
  row.warm_noblur_ms = median(warm_nb);
  row.warm_iterations = 0;
  for (double v : iters) row.warm_iterations += v / double(iters.size());
  for (int k = 0; k < 4; ++k) row.stage_ms[k] = median(stages[k]);

  if (export_2048) {
    // Three exports in this running process, a new renderer each: what a running editor pays.
    std::vector<double> running;
    for (int k = 0; k < 3; ++k) {
      const ExportResult e = export_2048_once(loaded->document, threads);
      if (e.ok) running.push_back(e.ms);
    }
    if (!running.empty()) row.export_ms = median(running);
  }
  row.peak_mb = peak_rss_mb();
  row.ok = 1;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 30, threads = 0;
  std::string data = DCSHAPE_DATA_DIR "/examples";
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--help" || a == "-h") {
      std::printf("usage: render_bench [--frames N] [--threads N] [--data DIR] [FILE ...]\n");
      return 0;
    } else files.push_back(a);
  }
  if (files.empty())
    for (const char* f : {"poivron.xml", "lady_bug.xml", "roses.xml", "dolphin.xml"}) files.push_back(data + "/" + f);

  std::printf("# Rendering benchmark\n\nmachine: %s; build: %s; threads: %d; warm frames: %d\n\n",
              machine_name().c_str(), kBuildType, threads, frames);
  std::printf("| dataset | size | segments | cold ms (iter) | warm ms | warm ms, no blur | warm iter (mean) | direct solve ms | direct / cold | max diff vs direct (1/255) | last warm frame vs direct (1/255) | 2048² export ms: new process (peak MiB), running process | peak MiB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  int failures = 0;
  std::vector<Row> done;
  for (const std::string& f : files) {
    const bool is_poivron = f.find("poivron") != std::string::npos;
    const std::optional<Row> result = run_in_child<Row>([&] { return run(f, frames, threads, is_poivron); });
    const bool got = result.has_value();
    Row row = got ? *result : Row{};
    if (got && row.ok && is_poivron) {
      std::vector<double> ms, peak;
      for (int k = 0; k < 3; ++k)
        if (const std::optional<ExportResult> e = export_2048_new_process(f, threads); e && e->ok) {
          ms.push_back(e->ms);
          peak.push_back(e->peak_mb);
        }
      if (!ms.empty()) {
        row.export_new_process_ms = median(ms);
        row.export_new_process_peak_mb = median(peak);
      }
    }
    if (!got || !row.ok) {
      std::printf("| %s | failed: %s |\n", f.c_str(), got ? row.error : "benchmark process died");
      ++failures;
      continue;
    }
    char exp[64] = "–";
    if (row.export_ms >= 0)
      std::snprintf(exp, sizeof exp, "%.0f (%.0f), %.0f", row.export_new_process_ms, row.export_new_process_peak_mb,
                    row.export_ms);
    std::printf("| %s | %d×%d | %d | %.1f (%d) | %.1f | %.1f | %.1f | %.0f | %.1f× | %.2f | %.2f | %s | %.0f |\n", row.name,
                row.width, row.height, row.segments, row.cold_ms, row.cold_iterations, row.warm_ms,
                row.warm_noblur_ms, row.warm_iterations, row.direct_ms, row.direct_ms / row.cold_ms,
                row.max_error_255, row.warm_error_255, exp, row.peak_mb);
    std::fflush(stdout);
    done.push_back(row);
  }
  std::printf(
      "\nWarm frames with blur by stage (medians, ms):\n\n| dataset | raster | operator update | "
      "solve | compose + blur |\n|---|---|---|---|---|\n");
  for (const Row& row : done)
    std::printf("| %s | %.1f | %.1f | %.1f | %.1f |\n", row.name, row.stage_ms[0], row.stage_ms[1],
                row.stage_ms[2], row.stage_ms[3]);
  std::printf(
      "\nCold renders converge to 0.5/255 per pixel (MultigridOptions::tolerance), warm frames to\n"
      "1/255 (RenderOptions::warm_tolerance), each from the frame before. The 2048² export\n"
      "(render and PNG encoding, no file) is the median of 3 new processes set up as `dcshape render`\n"
      "and of 3 renders in the benchmark's process.\n");
  std::printf("\nTargets (issue 3): warm ≤ 16 ms for poivron at 512², ≤ 33 ms for roses at its size, 2048² export of poivron ≤ 1500 ms.\n");
  return failures ? 1 : 0;
}
