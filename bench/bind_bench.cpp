// Binding benchmark: meshing and bounded biharmonic weights on the bundled examples, with the
// reference solver (textbook primal active set, Eigen SimplicialLDLT refactored each iteration)
// timed on the same problem in the same run. One forked process per dataset, so peak memory is
// per dataset.
//
// Handle protocol (deterministic, dcshape/deform/rig_presets.h): point handles from
// grid_handles(doc, m, seed 42), the cage of lady_bug from ellipse_cage(doc, 12).

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "bench_common.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/deform/rig_presets.h"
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

Row run(const std::string& file, bool cage, int handles, bool reference) {
  Row row;
  Result<LoadedDocument> doc = load_document(file);
  if (!doc) {
    std::snprintf(row.error, sizeof row.error, "%s", doc.error().message.c_str());
    return row;
  }
  const Rig rig = cage ? ellipse_cage(doc->document, handles) : grid_handles(doc->document, handles);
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
  std::printf("# Binding benchmark\n\nmachine: %s; build: %s; solver threads: 2; default options (100 samples per segment, merge 5 px, 20°, max edge diagonal/20)\n\n",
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
