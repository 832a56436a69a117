// Animation benchmark (issue 23): frames per second of an animation rendered as `dcshape
// animate` renders it — pose, deformer update, render warm from the frame before (the first of
// every 24 cold), 8-bit conversion and PNG encoding in memory (no file written) — beside the
// same frames each rendered cold, in the same run.
//
// Animations: poivron and lady_bug's cage (the bundled data/examples/animations/*.json, 512²),
// and roses (800 × 642) with 8 handles on bench table1's jittered grid swaying over 4 s (made
// here: the bundled examples have no roses rig). One forked process per animation.
//
// Usage: animate_bench [--frames N] [--threads N] [--data DIR]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "bench_common.h"
#include "roses_animation.h"
#include "dcshape/animate/animation_frames.h"
#include "dcshape/formats/animation_json.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/render/image.h"

using namespace dcshape;
using namespace dcshape::bench;

namespace {

struct Row {
  bool ok = false;
  int frames = 0, width = 0, height = 0;
  double warm_fps = 0, cold_fps = 0, render_ms = 0, encode_ms = 0, update_ms = 0, cold_render_ms = 0;
};

Row run(const std::string& data, const std::string& name, int max_frames, int threads) {
  Row row;
  Result<LoadedDocument> loaded = load_document(data + "/examples/" + name + ".xml");
  if (!loaded) return row;
  const Document& doc = loaded->document;
  Animation anim;
  if (name == "roses") {
    anim = roses_animation(doc);
  } else {
    Result<Animation> a = read_animation(data + "/examples/animations/" + (name == "lady_bug" ? "lady_bug_cage" : name) + ".json");
    if (!a) return row;
    anim = std::move(*a);
  }
  BindOptions bo;
  bo.solver.threads = threads;
  Result<Binding> b = bind(doc, anim.rig, bo);
  if (!b) return row;
  Result<AnimationFrames> frames = AnimationFrames::make(doc, anim, std::make_shared<const Binding>(std::move(*b)), {}, threads);
  if (!frames) return row;
  const int n = std::min(frames->frame_count(), max_frames);
  ThreadPool pool(threads);
  Image image;
  RenderOptions ro;
  std::vector<double> render, encode, update;
  double t0 = now_ms();
  for (int f = 0; f < n; ++f) {
    if (!frames->render(f, ro, image)) return row;
    render.push_back(frames->last_render_ms());
    update.push_back(frames->last_update_ms());
    const double te = now_ms();
    if (!encode_png(to_rgb8(image, &pool), &pool)) return row;
    encode.push_back(now_ms() - te);
  }
  row.warm_fps = n / ((now_ms() - t0) / 1000.0);
  // The baseline: every frame cold (a fresh renderer per frame), encoded the same way.
  std::vector<double> cold;
  t0 = now_ms();
  Document d;
  for (int f = 0; f < n; ++f) {
    if (!frames->document(f, d)) return row;
    Renderer r(threads);
    const double tr = now_ms();
    if (!r.render_into(d, ro, image)) return row;
    cold.push_back(now_ms() - tr);
    if (!encode_png(to_rgb8(image, &pool), &pool)) return row;
  }
  row.cold_fps = n / ((now_ms() - t0) / 1000.0);
  row.ok = true;
  row.frames = n;
  row.width = image.width;
  row.height = image.height;
  row.render_ms = median(render);
  row.encode_ms = median(encode);
  row.update_ms = median(update);
  row.cold_render_ms = median(cold);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int max_frames = 97, threads = 2;
  std::string data = DCSHAPE_DATA_DIR;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) max_frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--data" && i + 1 < argc) data = argv[++i];
    else {
      std::printf("usage: animate_bench [--frames N] [--threads N] [--data DIR]\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  std::printf("animate_bench: machine %s, %d threads, %s build\n", machine_name().c_str(), threads, kBuildType);
  std::printf("Frames 0…N−1 of each animation (24 fps, 4 s: 97 frames); frames/s over the whole run, medians per frame.\n\n");
  std::printf("| animation | size | frames | frames/s (warm, as dcshape animate) | update ms | render ms | PNG ms | "
              "baseline: every frame cold, frames/s | cold render ms |\n|---|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  for (const char* name : {"poivron", "lady_bug", "roses"}) {
    const std::optional<Row> r = run_in_child<Row>([&] { return run(data, name, max_frames, threads); });
    if (!r || !r->ok) {
      std::printf("| %s | failed |\n", name);
      ++failures;
      continue;
    }
    std::printf("| %s%s | %d × %d | %d | %.1f | %.3f | %.1f | %.1f | %.1f | %.1f |\n", name,
                std::string(name) == "lady_bug" ? " (cage)" : "", r->width, r->height, r->frames, r->warm_fps, r->update_ms,
                r->render_ms, r->encode_ms, r->cold_fps, r->cold_render_ms);
    std::fflush(stdout);
  }
  std::printf("\nTargets (issue 23): poivron >= 40 frames/s to PNG frames, roses >= 15 frames/s.\n");
  return failures ? 1 : 0;
}
