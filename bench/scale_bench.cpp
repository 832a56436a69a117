// Scale benchmark (issue 8, "Load"): a generated document of 20,000 segments is bound, deformed
// and rendered; prints the time and the peak memory of each stage, beside the same stages on
// poivron measured in the same run (the baseline the growth is read against).
//
// The generated document (deterministic, std::mt19937 seeded with 7): a 2048 × 2048 canvas with
// 5000 closed 4-segment paths (ellipse-like loops of radius 6–18 px, random colours inside and
// outside, every tenth with a blur stop), centres on a jittered 50 × 100 grid. Rig: 40 point
// handles from grid_handles. Drag: the middle handle moves by 30 px over 20 frames; each frame
// is an update and a warm render at full size.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "bench_common.h"
#include "generated_document.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/render/renderer.h"

using namespace dcshape;
using namespace dcshape::bench;

namespace {

struct Row {
  bool ok = false;
  char error[256] = {};
  int segments = 0, handles = 0, vertices = 0, samples = 0;
  double bind_s = 0, bind_mb = 0, precompute_s = 0, precompute_mb = 0, update_ms = 0, cold_render_ms = 0,
         render_ms = 0, peak_mb = 0;
};

Row run(const Document& doc, int m) {
  Row row;
  auto fail = [&](const std::string& e) {
    std::snprintf(row.error, sizeof row.error, "%s", e.c_str());
    return row;
  };
  row.segments = doc.segment_count();
  Rig rig = grid_handles(doc, m);
  row.handles = m;
  double t = now_ms();
  Result<Binding> b = bind(doc, rig);
  if (!b) return fail(b.error().message);
  row.bind_s = (now_ms() - t) / 1000;
  row.bind_mb = peak_rss_mb();
  row.vertices = int(b->mesh.V.rows());
  row.samples = b->samples.size();
  auto shared = std::make_shared<const Binding>(std::move(*b));
  ThreadPool pool(2);
  t = now_ms();
  Result<Deformer> def = Deformer::build(doc, shared, {}, &pool);
  if (!def) return fail(def.error().message);
  row.precompute_s = (now_ms() - t) / 1000;
  row.precompute_mb = peak_rss_mb();
  Renderer renderer(2);
  Image img;
  t = now_ms();
  if (Status s = renderer.render_into(doc, {}, img); !s) return fail(s.error().message);
  row.cold_render_ms = now_ms() - t;
  std::vector<double> upd, ren;
  Document frame = doc;
  std::vector<Vec2> points;
  for (int f = 1; f <= 20; ++f) {
    rig.handles[std::size_t(m / 2)].translate = {30.0 * f / 20, 0};
    const std::vector<Affine2> T = handle_transforms(rig);
    t = now_ms();
    if (Status s = def->update(T, points, &pool); !s) return fail(s.error().message);
    upd.push_back(now_ms() - t);
    def->apply(points, frame);
    t = now_ms();
    if (Status s = renderer.render_into(frame, {}, img); !s) return fail(s.error().message);
    ren.push_back(now_ms() - t);
  }
  row.update_ms = median(upd);
  row.render_ms = median(ren);
  row.peak_mb = peak_rss_mb();
  row.ok = true;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const int loops = argc > 1 ? std::atoi(argv[1]) : 5000;
  std::printf("dcshape scale_bench — %s, %s build, 2 threads\n\n", machine_name().c_str(), kBuildType);
  std::printf("%-22s %8s %7s %8s %9s %8s %9s %11s %9s %10s %10s %9s %9s\n", "document", "segments", "handles",
              "vertices", "samples", "bind s", "bind MiB", "precomp s", "update ms", "cold ms", "render ms",
              "frame ms", "peak MiB");
  struct Case {
    std::string name;
    int handles;
    bool generated;
  };
  for (const Case& c : {Case{"poivron.xml", 8, false}, Case{"generated", 40, true}}) {
    std::optional<Row> r = run_in_child<Row>([&] {
      if (c.generated) return run(generated(loops), c.handles);
      Result<LoadedDocument> d = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/" + c.name);
      if (!d) {
        Row e;
        std::snprintf(e.error, sizeof e.error, "%s", d.error().message.c_str());
        return e;
      }
      return run(d->document, c.handles);
    });
    const std::string name = c.generated ? "generated 2048²" : c.name;
    if (!r || !r->ok) {
      std::printf("%-22s failed: %s\n", name.c_str(), r ? r->error : "crashed (out of memory?)");
      continue;
    }
    std::printf("%-22s %8d %7d %8d %9d %8.1f %9.0f %11.2f %9.3f %10.0f %10.1f %9.1f %9.0f\n", name.c_str(), r->segments,
                r->handles, r->vertices, r->samples, r->bind_s, r->bind_mb, r->precompute_s, r->update_ms,
                r->cold_render_ms, r->render_ms, r->update_ms + r->render_ms, r->peak_mb);
    std::fflush(stdout);
  }
  std::printf("\nbind MiB / precomp: peak memory after binding / after the deformer's precomputation.\n"
              "frame ms = update + warm render at full size (median of 20 frames of a 30 px drag).\n");
  return 0;
}
