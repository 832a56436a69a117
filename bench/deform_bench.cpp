// Deformation benchmark: the update (all handle transforms → all refitted control points) with
// the precomputed linear map, beside two baselines measured in the same run on the same frames:
//   per-frame refit   — skin every sample (p' = Σ w_i T_i p) and solve the refit with its stored
//                       factorization (what the precomputation saves);
//   from scratch      — skin every sample, assemble and factor the constrained refit, solve
//                       (the paper's per-frame work, Section III-A3).
//
// Protocol (deterministic): handles from grid_handles(doc, m) (model/rig_presets.h; poivron 8,
// roses 40, dolphin 20), the lady_bug cage from ellipse_cage(doc, 12). Bound with the default
// options (101 samples per segment, t = k/100); the binding is cached in the build folder
// (bench/cache/<file>_<m>.dcbind) so that a rerun does not bind again — delete it to time
// binding with bind_bench. Frames: F = 200; at frame f every handle i translates by
// 15 px · (sin(2π(f/F + i/7)), cos(2π(f/F + i/5))) and handle 0 also turns by 10°·sin(2πf/F)
// (cage vertices translate only). Figures are medians over the frames (the baselines over
// fewer frames: they are slower). One process per dataset, so peak memory is per dataset.
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "bench_common.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/weights/binding_cache.h"

using namespace dcshape;
using namespace dcshape::bench;

namespace {

struct Row {
  bool ok = false;
  char error[256] = {};
  int segments = 0, handles = 0, points = 0, samples = 0;
  long long blocks = 0;
  double bind_s = 0, precompute_ms = 0, update_ms = 0, refit_ms = 0, scratch_ms = 0, error_px = 0, peak_mb = 0;
  bool cached = false;
};

std::vector<Affine2> frame(const Rig& rest, int f, int F) {
  Rig r = rest;
  const double ph = double(f) / F;
  for (std::size_t i = 0; i < r.handles.size(); ++i) {
    r.handles[i].translate = {15 * std::sin(2 * M_PI * (ph + double(i) / 7)), 15 * std::cos(2 * M_PI * (ph + double(i) / 5))};
    if (i == 0) r.handles[i].rotate_deg = 10 * std::sin(2 * M_PI * ph);
  }
  for (std::size_t i = 0; i < r.cage.target.size(); ++i)
    r.cage.target[i] = r.cage.rest[i] + Vec2{15 * std::sin(2 * M_PI * (ph + double(i) / 7)),
                                            15 * std::cos(2 * M_PI * (ph + double(i) / 5))};
  return handle_transforms(r);
}

Row run(const std::string& data, const std::string& file, bool cage, int m) {
  Row row;
  auto fail = [&](const std::string& e) {
    std::snprintf(row.error, sizeof row.error, "%s", e.c_str());
    return row;
  };
  Result<LoadedDocument> doc = load_document(data + "/" + file);
  if (!doc) return fail(doc.error().message);
  const Document& d = doc->document;
  const Rig rig = cage ? ellipse_cage(d, m) : grid_handles(d, m);
  ::mkdir("bench", 0755);
  ::mkdir("bench/cache", 0755);
  const std::string cache = "bench/cache/" + file.substr(0, file.find('.')) + "_" + std::to_string(m) + ".dcbind";
  const double t0 = now_ms();
  Result<CachedBinding> cb = load_or_bind(d, rig, {}, cache);
  if (!cb) return fail(cb.error().message);
  row.bind_s = (now_ms() - t0) / 1000;
  row.cached = cb->from_cache;
  ThreadPool pool(2);
  const double t1 = now_ms();
  Result<Deformer> def = Deformer::build(d, cb->binding, {}, &pool);
  if (!def) return fail(def.error().message);
  row.precompute_ms = now_ms() - t1;
  row.segments = d.segment_count();
  row.handles = def->handle_count();
  row.points = def->point_count();
  row.samples = cb->binding->samples.size();
  row.blocks = def->stats().blocks;

  const int F = 200;
  std::vector<double> upd, refit, scratch;
  std::vector<Vec2> points;
  for (int rep = 0; rep < 3; ++rep)
    for (int f = 0; f < F; ++f) {
      const std::vector<Affine2> T = frame(rig, f, F);
      const double a = now_ms();
      if (!def->update(T, points, &pool)) return fail("update failed");
      upd.push_back(now_ms() - a);
    }
  const Topology topo = find_topology(d);
  for (int f = 0; f < F; f += 10) {
    const std::vector<Affine2> T = frame(rig, f, F);
    double a = now_ms();
    const std::vector<Vec2> q = def->deform_samples(T, &pool);
    const std::vector<Vec2> x = def->refit()->solve(q, &pool);
    refit.push_back(now_ms() - a);
    if (f % 40 == 0) {
      a = now_ms();
      const std::vector<Vec2> q2 = def->deform_samples(T, &pool);
      Result<RefitSystem> fresh = RefitSystem::build(d, topo, cb->binding->samples);
      if (!fresh) return fail(fresh.error().message);
      const std::vector<Vec2> x2 = fresh->solve(q2, &pool);
      scratch.push_back(now_ms() - a);
    }
  }
  const std::vector<Affine2> T = frame(rig, F / 4, F);
  Result<Document> out = def->deform(T, &pool);
  if (!out) return fail(out.error().message);
  row.error_px = def->accuracy(*out, T, &pool).max_refit_error_px;
  row.update_ms = median(upd);
  row.refit_ms = median(refit);
  row.scratch_ms = median(scratch);
  row.peak_mb = peak_rss_mb();
  row.ok = true;
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : std::string(DCSHAPE_DATA_DIR) + "/examples";
  std::printf("dcshape deform_bench — %s, %s build, 2 threads\n", machine_name().c_str(), kBuildType);
  std::printf("update = all handle transforms → all refitted control points (precomputed map); baselines per frame:\n"
              "skin every sample + refit solve (stored factorization), and the same with the refit built from scratch\n\n");
  std::printf("%-12s %8s %7s %7s %8s %9s %10s %11s %11s %9s %10s %9s %8s %7s\n", "file", "segments", "handles", "points",
              "samples", "bind s", "precomp ms", "update ms", "refit ms", "ratio", "scratch ms", "ratio", "err px",
              "MiB");
  struct Case {
    const char* file;
    bool cage;
    int handles;
  };
  const Case cases[] = {{"poivron.xml", false, 8}, {"lady_bug.xml", true, 12}, {"dolphin.xml", false, 20}, {"roses.xml", false, 40}};
  for (const Case& c : cases) {
    std::optional<Row> r = run_in_child<Row>([&] { return run(data, c.file, c.cage, c.handles); });
    if (!r || !r->ok) {
      std::printf("%-12s failed: %s\n", c.file, r ? r->error : "crashed");
      continue;
    }
    std::printf("%-12s %8d %7d %7d %8d %8.1f%s %10.1f %11.4f %11.3f %8.0fx %10.1f %8.0fx %8.3f %7.0f\n", c.file, r->segments,
                r->handles, r->points, r->samples, r->bind_s, r->cached ? "c" : " ", r->precompute_ms, r->update_ms,
                r->refit_ms, r->refit_ms / r->update_ms, r->scratch_ms, r->scratch_ms / r->update_ms, r->error_px,
                r->peak_mb);
    std::fflush(stdout);
  }
  std::printf("\nbind s: c = read from the cache. err px: largest distance from a deformed sample to its refitted\n"
              "segment at frame 50. Targets (issue 5): update ≤ 0.05 ms poivron, ≤ 2 ms roses.\n");
  return 0;
}
