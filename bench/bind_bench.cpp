// Binding benchmark: meshing and bounded biharmonic weights on the bundled examples, with the
// reference solver (textbook primal active set, Eigen SimplicialLDLT refactored each iteration)
// timed on the same problem in the same run. One forked process per dataset, so peak memory is
// per dataset.
//
// Handle protocol (deterministic): point handles on a jittered grid over the bounding box of all
// control points shrunk by 10 % on each side — ⌈√m⌉ columns, ⌈m / columns⌉ rows, the first m
// cells in row order, each handle at its cell centre plus a uniform jitter of ±25 % of the cell,
// std::mt19937 seeded with 42. The cage of lady_bug: 12 vertices on an ellipse around the same
// box (radii = half-diagonal scaled so the polygon contains the box, plus 10 px).

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "bench_common.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/weights/binding.h"

using namespace dcshape;
using namespace dcshape::bench;

namespace {

struct Row {
  bool ok = false;
  char error[256] = {};
  int vertices = 0, handles = 0, segments = 0;
  double mesh_s = 0, weights_s = 0, kkt = 0, row_sum = 0, peak_mb = 0;
  double ref_s = -1, ref_diff = -1;
  int iterations = 0;
};

Rig jittered_grid(const Document& doc, int m) {
  Box2 b = doc.control_bounds();
  const Vec2 shrink{0.1 * b.width(), 0.1 * b.height()};
  b.min += shrink;
  b.max -= shrink;
  const int cols = int(std::ceil(std::sqrt(double(m)))), rows = (m + cols - 1) / cols;
  const double cw = b.width() / cols, ch = b.height() / rows;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  Rig rig;
  for (int k = 0; k < m; ++k) {
    const int r = k / cols, c = k % cols;
    const double jx = jitter(rng), jy = jitter(rng);
    rig.handles.push_back(PointHandle{{b.min.x + (c + 0.5 + jx) * cw, b.min.y + (r + 0.5 + jy) * ch}, {}, 0, 1});
  }
  return rig;
}

Rig ellipse_cage(const Document& doc, int n) {
  const Box2 b = doc.control_bounds();
  const Vec2 c = (b.min + b.max) * 0.5;
  const double k = std::sqrt(2.0) / std::cos(M_PI / n);
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    rig.cage.rest.push_back({c.x + (0.5 * b.width() * k + 10) * std::cos(a), c.y + (0.5 * b.height() * k + 10) * std::sin(a)});
  }
  rig.cage.target = rig.cage.rest;
  return rig;
}

Row run(const std::string& file, bool cage, int handles, bool reference) {
  Row row;
  Result<LoadedDocument> doc = load_document(file);
  if (!doc) {
    std::snprintf(row.error, sizeof row.error, "%s", doc.error().message.c_str());
    return row;
  }
  const Rig rig = cage ? ellipse_cage(doc->document, handles) : jittered_grid(doc->document, handles);
  BindReport rep;
  Result<Binding> b = bind(doc->document, rig, {}, &rep);
  if (!b) {
    std::snprintf(row.error, sizeof row.error, "%s", b.error().message.c_str());
    return row;
  }
  row.ok = true;
  row.vertices = int(b->mesh.V.rows());
  row.handles = b->handle_count();
  row.segments = doc->document.segment_count();
  row.mesh_s = rep.mesh_seconds;
  row.weights_s = rep.weights_seconds;
  row.kkt = rep.kkt.max();
  row.row_sum = rep.max_row_sum_error;
  for (int it : rep.iterations) row.iterations = std::max(row.iterations, it);
  row.peak_mb = peak_rss_mb();
  if (reference) {
    Result<BbwProblem> p = make_bbw_problem(b->mesh);
    Result<BbwSolution> fast = solve_bbw(*p);
    const double t0 = now_ms();
    Result<Eigen::MatrixXd> ref = solve_bbw_reference(*p);
    row.ref_s = (now_ms() - t0) / 1000.0;
    if (ref && fast) row.ref_diff = (*ref - fast->W).cwiseAbs().maxCoeff();
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = DCSHAPE_DATA_DIR "/examples";
  if (argc > 2 && std::strcmp(argv[1], "--data") == 0) data = argv[2];
  struct Case {
    const char* file;
    bool cage;
    int handles;
    bool reference;
  };
  const Case cases[] = {{"poivron.xml", false, 8, true}, {"lady_bug.xml", true, 12, true}, {"roses.xml", false, 40, false}};
  std::printf("# Binding benchmark\n\nmachine: %s; build: %s; solver threads: 2; default options (100 samples per segment, merge 3 px, 20°, max edge diagonal/20)\n\n",
              machine_name().c_str(), kBuildType);
  std::printf("| dataset | segments | handles | mesh vertices | meshing s | weights s | s per handle | max iterations | KKT residual | row-sum dev. before norm. | reference s | reference s per handle | max |fast − reference| | peak MiB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  int failures = 0;
  for (const Case& c : cases) {
    const std::optional<Row> result =
        run_in_child<Row>([&] { return run(data + "/" + c.file, c.cage, c.handles, c.reference); });
    const bool got = result.has_value();
    const Row row = got ? *result : Row{};
    if (!got || !row.ok) {
      std::printf("| %s | failed: %s |\n", c.file, got ? row.error : "benchmark process died");
      ++failures;
      continue;
    }
    char ref[64] = "not run", refh[64] = "–", diff[64] = "–";
    if (row.ref_s >= 0) {
      std::snprintf(ref, sizeof ref, "%.2f", row.ref_s);
      std::snprintf(refh, sizeof refh, "%.3f", row.ref_s / row.handles);
      std::snprintf(diff, sizeof diff, "%.1e", row.ref_diff);
    }
    std::printf("| %s%s | %d | %d | %d | %.3f | %.3f | %.4f | %d | %.1e | %.3f | %s | %s | %s | %.0f |\n", c.file,
                c.cage ? " (cage)" : "", row.segments, row.handles, row.vertices, row.mesh_s, row.weights_s,
                row.weights_s / row.handles, row.iterations, row.kkt, row.row_sum, ref, refh, diff, row.peak_mb);
    std::fflush(stdout);
  }
  std::printf("\nTargets (issue 4): ≤ 0.05 s per handle on poivron (paper: 1.66 s); roses with 40 handles bound in < 10 s.\n");
  return failures ? 1 : 0;
}
