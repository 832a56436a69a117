// dcshape bench trace: the tracer measured against the targets of docs/tracing.md.
//
// Index: peak memory by stage (/proc/self) · resampling a picture for the sizes · the three
// parts (the original software's documents, the photographs, time and memory from 256² to
// 2048²), each case in a child process of its own · Markdown and JSON.
#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "bench_trace.h"
#include "dcshape/command.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/render/image_metrics.h"
#include "dcshape/render/renderer.h"
#include "dcshape/trace/tracer.h"
#include "dcshape/util/measure.h"

namespace dcshape::cli {

namespace {

// The stages of a trace, in order (TraceReport::times).
constexpr const char* kStages[] = {"edges", "chains", "curves", "blur", "colours", "score"};
constexpr int kStageCount = 6;

// The process's peak resident memory (VmHWM), KiB; and its reset to the current size (Linux:
// "5" written to /proc/self/clear_refs), so that each stage's peak is its own.
long long peak_kib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atoll(line.c_str() + 6);
  return 0;
}
void reset_peak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
}

Image to_image(const Image8& a) {
  Image r(a.width, a.height, 3);
  for (std::size_t i = 0; i < std::size_t(a.width) * a.height; ++i)
    for (int c = 0; c < 3; ++c) r.data[i * 3 + std::size_t(c)] = a.data[i * std::size_t(a.channels) + std::size_t(c)] / 255.0f;
  return r;
}

// `a` resampled to w × h: each output pixel the mean of the input over its square (shrinking),
// bilinear between pixel centres (enlarging).
Image resample(const Image& a, int w, int h) {
  Image out(w, h, 3);
  const double sx = double(a.width) / w, sy = double(a.height) / h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* d = out.pixel(x, y);
      if (sx > 1.0 || sy > 1.0) {
        const int x0 = int(x * sx), x1 = std::max(x0 + 1, int((x + 1) * sx)), y0 = int(y * sy), y1 = std::max(y0 + 1, int((y + 1) * sy));
        double acc[3] = {0, 0, 0};
        for (int yy = y0; yy < std::min(y1, a.height); ++yy)
          for (int xx = x0; xx < std::min(x1, a.width); ++xx)
            for (int c = 0; c < 3; ++c) acc[c] += a.pixel(xx, yy)[c];
        const double n = double(std::min(y1, a.height) - y0) * (std::min(x1, a.width) - x0);
        for (int c = 0; c < 3; ++c) d[c] = float(acc[c] / n);
      } else {
        const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, a.width - 1.0), fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, a.height - 1.0);
        const int x0 = int(fx), y0 = int(fy), x1 = std::min(x0 + 1, a.width - 1), y1 = std::min(y0 + 1, a.height - 1);
        const double tx = fx - x0, ty = fy - y0;
        for (int c = 0; c < 3; ++c)
          d[c] = float((a.pixel(x0, y0)[c] * (1 - tx) + a.pixel(x1, y0)[c] * tx) * (1 - ty) +
                       (a.pixel(x0, y1)[c] * (1 - tx) + a.pixel(x1, y1)[c] * tx) * ty);
      }
    }
  return out;
}

std::vector<std::string> files_in(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > ext.size() && n.compare(n.size() - ext.size(), ext.size(), ext) == 0) out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string base_name(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  return b.substr(0, b.find_last_of('.'));
}

// A trace measured in a child process: its figures (trivially copyable, through a pipe).
struct TraceRun {
  bool ok = false;
  char error[200] = {};
  int segments = 0, paths = 0;
  long long stops = 0;
  double psnr = 0, ssim = 0, seconds = 0;
  double stage_ms[kStageCount] = {};
  double stage_peak_mib[kStageCount] = {};
  double peak_mib = 0;
};

TraceRun run_trace(const Image& picture, const TraceOptions& base) {
  TraceRun r;
  TraceOptions o = base;
  int stage = -1;
  auto close_stage = [&] {
    if (stage >= 0 && stage < kStageCount) r.stage_peak_mib[stage] = double(peak_kib()) / 1024.0;
  };
  o.progress = [&](const std::string& name, double) {
    for (int k = 0; k < kStageCount; ++k)
      if (name == kStages[k] && k != stage) {
        close_stage();
        reset_peak();
        stage = k;
      }
    if (name == "done") close_stage();
  };
  const double t0 = now_ms();
  Result<TraceResult> t = trace(picture, o);
  r.seconds = (now_ms() - t0) / 1000.0;
  r.peak_mib = peak_rss_mb();
  if (!t) {
    std::snprintf(r.error, sizeof r.error, "%s", t.error().message.c_str());
    return r;
  }
  r.ok = true;
  r.segments = t->report.segments;
  r.paths = t->report.paths;
  r.stops = (long long)t->report.color_stops;
  r.psnr = t->report.psnr;
  r.ssim = t->report.ssim;
  for (const TraceStageTime& s : t->report.times)
    for (int k = 0; k < kStageCount; ++k)
      if (s.stage == kStages[k]) r.stage_ms[k] = s.ms;
  return r;
}

TraceRun traced_in_child(const Image& picture, const TraceOptions& o) {
  std::optional<TraceRun> r = run_in_child<TraceRun>([&] { return run_trace(picture, o); });
  if (r) return *r;
  TraceRun dead;
  std::snprintf(dead.error, sizeof dead.error, "the measuring process died");
  return dead;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

nlohmann::json run_json(const TraceRun& r) {
  if (!r.ok) return {{"error", r.error}};
  nlohmann::json stages = nlohmann::json::object();
  for (int k = 0; k < kStageCount; ++k) stages[kStages[k]] = {{"ms", r.stage_ms[k]}, {"peak_mib", r.stage_peak_mib[k]}};
  return {{"segments", r.segments}, {"paths", r.paths}, {"color_stops", r.stops}, {"psnr", r.psnr},
          {"ssim", r.ssim}, {"seconds", r.seconds}, {"peak_mib", r.peak_mib}, {"stages", stages}};
}

}  // namespace

int run_bench_trace(const BenchTraceArgs& args) {
  const std::string data = DCSHAPE_DATA_DIR;
  nlohmann::json out = {{"machine", machine_name()}, {"build", kBuildType}, {"threads", args.threads}};
  std::ostringstream md;
  md << "Measured by `dcshape bench trace` on " << machine_name() << ", " << kBuildType << " build, "
     << (args.threads > 0 ? std::to_string(args.threads) : std::string("all")) << " threads.\n\n";
  bool all_ok = true;
  TraceOptions base;
  base.threads = args.threads;

  // 1. The original software's own documents: where the PNG is its render of the canvas.
  if (!args.skip_originals) {
    std::vector<std::string> docs = files_in(data + "/examples", ".xml");
    for (const std::string& d : args.data) {
      std::vector<std::string> more = files_in(d, ".xml");
      docs.insert(docs.end(), more.begin(), more.end());
    }
    md << "### The original software's documents\n\n"
       << "The PNG beside each document is the original software's render of its canvas; the document, rendered "
          "by dcshape, is the baseline. Target: at the same segment count a PSNR at least the original's, at twice "
          "the count at least 3 dB above it.\n\n"
       << "| file | original: segments | PSNR | trace at 1×: PSNR | SSIM | s | trace at 2×: segments | PSNR | SSIM "
          "| s | targets |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    nlohmann::json rows = nlohmann::json::array();
    for (const std::string& doc_path : docs) {
      const std::string png_path = doc_path.substr(0, doc_path.size() - 4) + ".png";
      Result<Image8> png = read_png(png_path);
      Result<LoadedDocument> doc = load_document(doc_path);
      if (!png || !doc) continue;
      if (png->width != doc->document.width || png->height != doc->document.height) continue;  // a cropped screenshot
      std::fprintf(stderr, "bench trace: %s...\n", base_name(doc_path).c_str());
      Renderer renderer(args.threads);
      Result<Image> own = renderer.render(doc->document);
      if (!own) continue;
      const double own_psnr = psnr_rgb(to_rgb8(*own), *png);
      const int segments = doc->document.segment_count();
      const Image picture = to_image(*png);
      TraceOptions o = base;
      o.max_segments = segments;
      const TraceRun one = traced_in_child(picture, o);
      o.max_segments = 2 * segments;
      const TraceRun two = traced_in_child(picture, o);
      const bool met = one.ok && two.ok && one.psnr >= own_psnr && two.psnr >= own_psnr + 3.0;
      all_ok = all_ok && one.ok && two.ok;
      md << "| " << base_name(doc_path) << " | " << segments << " | " << fmt("%.2f", own_psnr) << " | "
         << fmt("%.2f", one.psnr) << " | " << fmt("%.3f", one.ssim) << " | " << fmt("%.1f", one.seconds) << " | "
         << two.segments << " | " << fmt("%.2f", two.psnr) << " | " << fmt("%.3f", two.ssim) << " | "
         << fmt("%.1f", two.seconds) << " | " << (met ? "met" : "**missed**") << " |\n";
      rows.push_back({{"file", base_name(doc_path)}, {"original_segments", segments}, {"original_psnr", own_psnr},
                      {"trace_1x", run_json(one)}, {"trace_2x", run_json(two)}, {"targets_met", met}});
    }
    out["originals"] = rows;
    md << "\n";
  }

  // 2. Photographs at each budget, with the sampled-colour trace (no fit) as the baseline.
  if (!args.skip_photos) {
    const std::vector<std::string> photos = files_in(args.photos.empty() ? data + "/photos" : args.photos, ".png");
    md << "### Photographs\n\nPSNR (dB) and SSIM against the photo at each budget; the baseline is the same trace "
          "with its stops sampled next to the curves instead of fitted. Targets at 2000 segments: a mean PSNR ≥ 28 "
          "dB, no photo under 24 dB, a 512² photo traced in ≤ 10 s.\n\n| photo | size |";
    for (int b : args.budgets) md << " " << b << ": PSNR | SSIM | s |";
    md << " 2000, sampled: PSNR |\n|---|---|";
    for (std::size_t i = 0; i < args.budgets.size(); ++i) md << "---|---|---|";
    md << "---|\n";
    nlohmann::json rows = nlohmann::json::array();
    std::vector<double> at2000;
    double worst_seconds = 0;
    for (const std::string& path : photos) {
      Result<Image8> png = read_png(path);
      if (!png) continue;
      std::fprintf(stderr, "bench trace: %s...\n", base_name(path).c_str());
      const Image picture = to_image(*png);
      md << "| " << base_name(path) << " | " << png->width << "×" << png->height << " |";
      nlohmann::json row = {{"photo", base_name(path)}, {"width", png->width}, {"height", png->height}};
      nlohmann::json by = nlohmann::json::object();
      for (int b : args.budgets) {
        TraceOptions o = base;
        o.max_segments = b;
        const TraceRun r = traced_in_child(picture, o);
        all_ok = all_ok && r.ok;
        md << " " << fmt("%.2f", r.psnr) << " | " << fmt("%.3f", r.ssim) << " | " << fmt("%.1f", r.seconds) << " |";
        by[std::to_string(b)] = run_json(r);
        if (b == 2000) {
          at2000.push_back(r.psnr);
          worst_seconds = std::max(worst_seconds, r.seconds);
        }
      }
      TraceOptions o = base;
      o.max_segments = 2000;
      o.fit_colours = false;
      const TraceRun sampled = traced_in_child(picture, o);
      md << " " << fmt("%.2f", sampled.psnr) << " |\n";
      row["budgets"] = by;
      row["sampled_2000"] = run_json(sampled);
      rows.push_back(row);
    }
    out["photos"] = rows;
    if (!at2000.empty()) {
      double mean = 0, least = 1e9;
      for (double v : at2000) mean += v, least = std::min(least, v);
      mean /= double(at2000.size());
      const bool met = mean >= 28.0 && least >= 24.0 && worst_seconds <= 10.0;
      md << "\nAt 2000 segments: mean PSNR " << fmt("%.2f", mean) << " dB, the least " << fmt("%.2f", least)
         << " dB, the slowest trace " << fmt("%.1f", worst_seconds) << " s: targets " << (met ? "met" : "**missed**") << ".\n\n";
      out["photos_2000"] = {{"mean_psnr", mean}, {"min_psnr", least}, {"max_seconds", worst_seconds}, {"targets_met", met}};
    }
  }

  // 3. Time and peak memory by stage as the picture grows.
  if (!args.skip_scaling && !args.sizes.empty()) {
    Result<Image8> png = read_png((args.photos.empty() ? data + "/photos" : args.photos) + "/astronaut.png");
    if (png) {
      const Image photo = to_image(*png);
      md << "### Time and memory by size\n\nastronaut.png resampled to each size (enlarged beyond 512² by bilinear "
            "interpolation, so smoother than a photo of that size), traced with the default options (detail 0.5, no "
            "budget); each stage's time (ms) and the process's peak memory during it (MiB).\n\n| size | segments |";
      for (const char* s : kStages) md << " " << s << " ms | MiB |";
      md << " total s |\n|---|---|";
      for (int k = 0; k < kStageCount; ++k) md << "---|---|";
      md << "---|\n";
      nlohmann::json rows = nlohmann::json::array();
      for (int size : args.sizes) {
        std::fprintf(stderr, "bench trace: %d²...\n", size);
        const Image picture = size == photo.width ? photo : resample(photo, size, size);
        const TraceRun r = traced_in_child(picture, base);
        all_ok = all_ok && r.ok;
        md << "| " << size << "² | " << r.segments << " |";
        for (int k = 0; k < kStageCount; ++k) md << " " << fmt("%.0f", r.stage_ms[k]) << " | " << fmt("%.0f", r.stage_peak_mib[k]) << " |";
        md << " " << fmt("%.1f", r.seconds) << " |\n";
        nlohmann::json j = run_json(r);
        j["size"] = size;
        rows.push_back(j);
      }
      out["sizes"] = rows;
      md << "\n";
    }
  }

  // 4. The variants the design chose between, each against the tracer as it is.
  if (args.ablations) {
    struct Case {
      std::string name, path;
      int segments;
    };
    const std::string photos = args.photos.empty() ? data + "/photos" : args.photos;
    const std::vector<Case> cases = {{"poivron 109", data + "/examples/poivron.png", 109},
                                     {"lady_bug 150", data + "/examples/lady_bug.png", 150},
                                     {"flower 338", data + "/examples/flower.png", 338},
                                     {"astronaut 2000", photos + "/astronaut.png", 2000},
                                     {"coffee 2000", photos + "/coffee.png", 2000},
                                     {"hubble 2000", photos + "/hubble_deep_field.png", 2000},
                                     {"lady_bug, no budget", data + "/examples/lady_bug.png", 0}};
    struct Variant {
      const char* name;
      std::function<void(TraceOptions&)> set;
    };
    const std::vector<Variant> variants = {
        {"as traced", [](TraceOptions&) {}},
        {"colours sampled next to the curves, not fitted", [](TraceOptions& o) { o.fit_colours = false; }},
        {"fitted in one run, clamped to 0…255 once", [](TraceOptions& o) { o.tuning.fit_rounds = 1; }},
        {"no smoothness along the sides", [](TraceOptions& o) { o.tuning.smoothness = 0; }},
        {"no smoothness, one run clamped once", [](TraceOptions& o) {
           o.tuning.smoothness = 0;
           o.tuning.fit_rounds = 1;
         }},
        {"blur from two scales' gradients", [](TraceOptions& o) { o.tuning.blur_from_profile = false; }},
        {"no blur", [](TraceOptions& o) { o.blur = false; }},
        {"one tolerance for every edge", [](TraceOptions& o) { o.tuning.contrast_tolerance = false; }}};
    md << "### Variants\n\nPSNR (dB) of the trace at the segment count given, and its colour stops, for each "
          "variant of TraceOptions::tuning (the last case: as many segments as the variant draws).\n\n| variant |";
    for (const Case& c : cases) md << " " << c.name << " |";
    md << " its segments | stops (all cases) |\n|---|";
    for (std::size_t i = 0; i <= cases.size() + 1; ++i) md << "---|";
    md << "\n";
    std::vector<Image> pictures;
    for (const Case& c : cases) {
      Result<Image8> png = read_png(c.path);
      pictures.push_back(png ? to_image(*png) : Image{});
    }
    nlohmann::json rows = nlohmann::json::array();
    for (const Variant& v : variants) {
      std::fprintf(stderr, "bench trace: variant: %s...\n", v.name);
      md << "| " << v.name << " |";
      long long stops = 0;
      nlohmann::json row = {{"variant", v.name}};
      for (std::size_t i = 0; i < cases.size(); ++i) {
        TraceOptions o = base;
        o.max_segments = cases[i].segments;
        v.set(o);
        const TraceRun r = pictures[i].data.empty() ? TraceRun{} : traced_in_child(pictures[i], o);
        all_ok = all_ok && r.ok;
        stops += r.stops;
        md << " " << fmt("%.2f", r.psnr) << " |";
        if (cases[i].segments == 0) md << " " << r.segments << " |";
        row[cases[i].name] = run_json(r);
      }
      md << " " << stops << " |\n";
      rows.push_back(row);
    }
    out["variants"] = rows;
    md << "\n";
  }

  if (!args.markdown.empty())
    if (Status s = write_file_atomically(args.markdown, md.str()); !s) return fail(s.error());
  if (args.json) print_json(out);
  else std::cout << md.str();
  return all_ok ? 0 : kExitFailure;
}

}  // namespace dcshape::cli
