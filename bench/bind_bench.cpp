// Binding benchmark (issue 19): meshing and bounded biharmonic weights at every handle count and
// placement a user makes, with the reference solver (textbook primal active set, Eigen
// SimplicialLDLT refactored each iteration) timed on the same problems in the same run, so that
// the ratio shows the solver and not the mesh. One forked process per case, so peak memory is
// per case.
//
//   bind_bench [--data DIR] [--quick] [--accuracy] [--reference-budget N] [--section K ...]
//
// Sections: (1) handle counts 1, 2, 4, 8, 16, 40 on a jittered grid (dcshape/model/rig_presets.h
// grid_handles, seed 42: bench table1's protocol), a uniform random spread (random_handles) and a
// cluster in a tenth of the paths' box (cluster_handles), on poivron, lady_bug (and its
// 12-vertex cage), roses and the generated 20,000-segment document; (2) the paper's mesh (every
// sample a vertex, --merge-tolerance 0) with and without the multilevel start; (3) adding a
// handle to a bound rig in an EditorSession, until it can be dragged, beside binding the same
// rig cold; (4) normalized against joint partition of unity: how far the deformed curves lie
// apart and what each costs; (5, --accuracy) the default mesh and the fixed 5 px merge
// tolerance against the paper's mesh. --quick: only 1, 8 and 40 handles, no 20k document.
// (6) a region of interest (a selected object) against the whole document.
// --section K (repeatable) runs only those sections (1–6; 5 implies --accuracy).
// The reference runs where #free vertices × #handles ≤ --reference-budget (default 60,000).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bench_common.h"
#include "dcshape/edit/area_select.h"
#include "dcshape/edit/session.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/weights/binding.h"
#include "generated_document.h"

using namespace dcshape;
using namespace dcshape::bench;

namespace {

std::string g_data = DCSHAPE_DATA_DIR "/examples";
long g_reference_budget = 60000;

Result<Document> load(const std::string& name) {
  if (name == "generated") return generated(5000);
  Result<LoadedDocument> d = load_document(g_data + "/" + name);
  if (!d) return d.error();
  return d->document;
}

Rig make_rig(const Document& doc, const std::string& placement, int m) {
  if (placement == "cage") return ellipse_cage(doc, m);
  if (placement == "random") return random_handles(doc, m);
  if (placement == "cluster") return cluster_handles(doc, m);
  return grid_handles(doc, m);
}

struct SweepRow {
  bool ok = false;
  char error[300] = {};
  int vertices = 0, coarse = 0, handles = 0, max_iterations = 0, fallback = 0;
  double mesh_s = 0, weights_s = 0, kkt = 0, row_sum = 0, peak_mb = 0;
  double ref_s = -1, ref_diff = -1;
};

SweepRow sweep_case(const std::string& file, const std::string& placement, int m, const BindOptions& options) {
  SweepRow row;
  auto fail = [&](const std::string& e) {
    std::snprintf(row.error, sizeof row.error, "%s", e.c_str());
    return row;
  };
  Result<Document> doc = load(file);
  if (!doc) return fail(doc.error().message);
  const Rig rig = make_rig(*doc, placement, m);
  BindReport rep;
  Result<Binding> b = bind(*doc, rig, options, &rep);
  if (!b) return fail(b.error().message);
  row.ok = true;
  row.vertices = int(b->mesh.V.rows());
  row.coarse = rep.coarse_vertices;
  row.handles = b->handle_count();
  row.mesh_s = rep.mesh_seconds;
  row.weights_s = rep.weights_seconds;
  row.kkt = rep.kkt.max();
  row.row_sum = rep.max_row_sum_error;
  row.fallback = rep.fallback_handles;
  for (int it : rep.iterations) row.max_iterations = std::max(row.max_iterations, it);
  row.peak_mb = peak_rss_mb();
  Result<BbwProblem> p = make_bbw_problem(b->mesh);
  if (p && long(p->free.size()) * row.handles <= g_reference_budget) {
    Result<BbwSolution> fast = solve_bbw(*p, options.solver);
    const double t0 = now_ms();
    Result<Eigen::MatrixXd> ref = solve_bbw_reference(*p);
    row.ref_s = (now_ms() - t0) / 1000.0;
    if (ref && fast) row.ref_diff = (*ref - fast->W).cwiseAbs().maxCoeff();
  }
  return row;
}

// The targets: poivron ≤ 0.1 s; roses ≤ 1 s for 1–8 handles, ≤ 5 s for 40; the 20k
// document ≤ 60 s with 40 handles (and ≤ 2 GiB). None for lady_bug.
double target_s(const std::string& file, int m) {
  if (file == "poivron.xml") return 0.1;
  if (file == "roses.xml") return m <= 8 ? 1.0 : m >= 40 ? 5.0 : -1.0;
  if (file == "generated" && m >= 40) return 60.0;
  return -1.0;
}

int sweep(bool quick) {
  struct Doc {
    const char* file;
    const char* label;
  };
  std::vector<Doc> docs = {{"poivron.xml", "poivron"}, {"lady_bug.xml", "lady_bug"}, {"roses.xml", "roses"}};
  if (!quick) docs.push_back({"generated", "generated 20k"});
  const std::vector<int> counts = quick ? std::vector<int>{1, 8, 40} : std::vector<int>{1, 2, 4, 8, 16, 40};
  std::printf("## 1. Handle counts and placements\n\n");
  std::printf("| document | placement | handles | vertices | coarse | bind s (mesh + weights) | s per handle | weights s | "
              "iterations (max) | fallback | KKT | row-sum dev. | peak MiB | reference s | max \\|fast − reference\\| | "
              "target s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  int met = 0, targets = 0, failures = 0;
  double worst_diff = 0, worst_kkt = 0;
  auto one = [&](const Doc& d, const std::string& placement, int m) {
    const std::optional<SweepRow> r = run_in_child<SweepRow>([&] { return sweep_case(d.file, placement, m, {}); });
    if (!r || !r->ok) {
      std::printf("| %s | %s | %d | failed: %s |\n", d.label, placement.c_str(), m, r ? r->error : "process died");
      ++failures;
      return;
    }
    const double total = r->mesh_s + r->weights_s;
    const double target = placement == "cage" ? -1.0 : target_s(d.file, m);
    char ref[32] = "not run", diff[32] = "–", tgt[32] = "–";
    if (r->ref_s >= 0) {
      std::snprintf(ref, sizeof ref, "%.2f", r->ref_s);
      std::snprintf(diff, sizeof diff, "%.1e", r->ref_diff);
      worst_diff = std::max(worst_diff, r->ref_diff);
    }
    if (target > 0) {
      ++targets;
      const bool ok = total <= target;
      met += ok;
      std::snprintf(tgt, sizeof tgt, "%g %s", target, ok ? "met" : "**missed**");
    }
    worst_kkt = std::max(worst_kkt, r->kkt);
    char coarse[16] = "–";
    if (r->coarse > 0) std::snprintf(coarse, sizeof coarse, "%d", r->coarse);
    std::printf("| %s | %s | %d | %d | %s | %.3f | %.4f | %.3f | %d | %d | %.1e | %.3f | %.0f | %s | %s | %s |\n", d.label,
                placement.c_str(), r->handles, r->vertices, coarse, total, total / r->handles, r->weights_s,
                r->max_iterations, r->fallback, r->kkt, r->row_sum, r->peak_mb, ref, diff, tgt);
    std::fflush(stdout);
  };
  for (const Doc& d : docs) {
    for (const char* placement : {"grid", "random", "cluster"})
      for (int m : counts) one(d, placement, m);
    if (std::string(d.file) == "lady_bug.xml") one(d, "cage", 12);
  }
  std::printf("\nTargets met: %d of %d. Largest KKT residual %.1e (tolerance %.0e); largest difference to the "
              "reference solver %.1e (un-normalized weights). %d failures.\n\n",
              met, targets, worst_kkt, kKktTolerance, worst_diff, failures);
  return failures;
}

struct PaperRow {
  bool ok = false;
  char error[300] = {};
  int vertices = 0, coarse = 0, max_iterations = 0;
  double mesh_s = 0, weights_s = 0, kkt = 0, peak_mb = 0;
};

PaperRow paper_case(int m, bool multilevel) {
  PaperRow row;
  Result<Document> doc = load("poivron.xml");
  if (!doc) return row;
  BindOptions o;
  o.mesh.merge_tolerance = 0;
  o.mesh.merge_growth = 0;
  if (!multilevel) o.multilevel_above_vertices = 0;
  BindReport rep;
  Result<Binding> b = bind(*doc, grid_handles(*doc, m), o, &rep);
  if (!b) {
    std::snprintf(row.error, sizeof row.error, "%s", b.error().message.c_str());
    return row;
  }
  row.ok = true;
  row.vertices = int(b->mesh.V.rows());
  row.coarse = rep.coarse_vertices;
  row.mesh_s = rep.mesh_seconds;
  row.weights_s = rep.weights_seconds;
  row.kkt = rep.kkt.max();
  for (int it : rep.iterations) row.max_iterations = std::max(row.max_iterations, it);
  row.peak_mb = peak_rss_mb();
  return row;
}

void paper_mesh() {
  std::printf("## 2. The paper's mesh: every sample a vertex (--merge-tolerance 0), poivron, 8 handles on the grid\n\n");
  std::printf("| start | vertices | coarse | bind s | meshing s | weights s | iterations (max) | KKT | peak MiB |\n|---|---|---|---|---|---|---|---|---|\n");
  for (bool ml : {true, false}) {
    const std::optional<PaperRow> r = run_in_child<PaperRow>([&] { return paper_case(8, ml); });
    if (!r || !r->ok) {
      std::printf("| %s | failed: %s |\n", ml ? "multilevel" : "cold", r ? r->error : "process died");
      continue;
    }
    std::printf("| %s | %d | %d | %.2f | %.2f | %.2f | %d | %.1e | %.0f |\n", ml ? "multilevel (default)" : "cold (baseline)",
                r->vertices, r->coarse, r->mesh_s + r->weights_s, r->mesh_s, r->weights_s, r->max_iterations, r->kkt,
                r->peak_mb);
    std::fflush(stdout);
  }
  std::printf("\nTarget: ≤ 2 s with the multilevel start.\n\n");
}

struct AddRow {
  bool ok = false;
  char error[200] = {};
  double add_ms = 0, cold_ms = 0;
};

AddRow add_case(const std::string& file, int m) {
  AddRow row;
  Result<Document> doc = load(file);
  if (!doc) return row;
  const Rig rig = grid_handles(*doc, m + 1);
  std::vector<double> add, cold;
  for (int rep = 0; rep < 5; ++rep) {
    EditorSession s(*doc);
    for (int i = 0; i < m; ++i) s.add_handle(rig.handles[std::size_t(i)].rest);
    s.start_bind();
    s.wait_for_bind();
    if (s.bind_state() != BindState::kReady) {
      std::snprintf(row.error, sizeof row.error, "%s", s.bind_error().c_str());
      return row;
    }
    double t = now_ms();
    const int h = s.add_handle(rig.handles[std::size_t(m)].rest);
    s.start_bind();
    s.wait_for_bind();
    add.push_back(now_ms() - t);
    if (!s.can_drag_handle(h)) {
      std::snprintf(row.error, sizeof row.error, "the added handle cannot be dragged: %s", s.bind_error().c_str());
      return row;
    }
    // Baseline: the same rig bound cold, in a new session.
    EditorSession c(*doc);
    for (int i = 0; i <= m; ++i) c.add_handle(rig.handles[std::size_t(i)].rest);
    t = now_ms();
    c.start_bind();
    c.wait_for_bind();
    cold.push_back(now_ms() - t);
  }
  row.ok = true;
  row.add_ms = median(add);
  row.cold_ms = median(cold);
  return row;
}

void add_handle() {
  std::printf("## 3. Adding a handle to a bound rig in the editor (EditorSession), until it can be dragged\n\n");
  std::printf("| document | rig | add one handle: ms until draggable (median of 5) | the same rig bound cold (baseline) | target |\n|---|---|---|---|---|\n");
  for (const char* file : {"poivron.xml", "roses.xml"}) {
    const std::optional<AddRow> r = run_in_child<AddRow>([&] { return add_case(file, 8); });
    if (!r || !r->ok) {
      std::printf("| %s | failed: %s |\n", file, r ? r->error : "process died");
      continue;
    }
    const bool poivron = std::string(file) == "poivron.xml";
    std::printf("| %s | 8 grid handles + 1 | %.1f | %.1f | %s |\n", file, r->add_ms, r->cold_ms,
                poivron ? (r->add_ms <= 50 ? "≤ 50 ms met" : "≤ 50 ms **missed**") : "–");
    std::fflush(stdout);
  }
  std::printf("\nThe time covers the bind (from the previous binding's weights) and the deformer's precomputation "
              "(the refit), as the editor runs them on its worker thread.\n\n");
}

// LBS of every sample, p' = Σ_i w_i(p) T_i p, for poses of every handle (translation up to 5 %
// of the paths' box diagonal, rotation up to 15°, scale within 10 %; cage vertices translate).
std::vector<std::vector<PointHandle>> poses_of(const Document& doc, const Rig& rig, int count) {
  const Box2 b = doc.control_bounds();
  const double diag = std::hypot(b.width(), b.height());
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::vector<PointHandle>> poses;
  for (int p = 0; p < count; ++p) {
    std::vector<PointHandle> t;
    for (int i = 0; i < rig.handle_count(); ++i) {
      PointHandle h{rig.handle_rest(i), {0.05 * diag * u(g), 0.05 * diag * u(g)}, 0, 1};
      if (!rig.has_cage()) {
        h.rotate_deg = 15 * u(g);
        h.scale = std::exp(0.1 * u(g));
      }
      t.push_back(h);
    }
    poses.push_back(t);
  }
  return poses;
}

std::vector<Vec2> skin(const Binding& b, const std::vector<PointHandle>& pose) {
  std::vector<Vec2> out(std::size_t(b.samples.size()));
  for (int s = 0; s < b.samples.size(); ++s) {
    const Vec2 p = b.samples.position[std::size_t(s)];
    Vec2 q{0, 0};
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(b.sample_weights, s); it; ++it)
      q = q + it.value() * pose[std::size_t(it.col())].apply(p);
    out[std::size_t(s)] = q;
  }
  return out;
}

struct ApartRow {
  bool ok = false;
  char error[200] = {};
  int vertices_a = 0, vertices_b = 0, joint_iterations = 0;
  double a_s = 0, b_s = 0, max_px = 0, rms_px = 0, row_sum = 0;
};

// How far the curves deformed with options `a` and `b` lie apart (same rig, same poses).
ApartRow apart(const std::string& file, const std::string& placement, int m, const BindOptions& a, const BindOptions& b) {
  ApartRow row;
  Result<Document> doc = load(file);
  if (!doc) return row;
  const Rig rig = make_rig(*doc, placement, m);
  BindReport ra, rb;
  double t = now_ms();
  Result<Binding> ba = bind(*doc, rig, a, &ra);
  row.a_s = (now_ms() - t) / 1000;
  t = now_ms();
  Result<Binding> bb = bind(*doc, rig, b, &rb);
  row.b_s = (now_ms() - t) / 1000;
  if (!ba || !bb) {
    std::snprintf(row.error, sizeof row.error, "%s", (!ba ? ba.error() : bb.error()).message.c_str());
    return row;
  }
  row.vertices_a = int(ba->mesh.V.rows());
  row.vertices_b = int(bb->mesh.V.rows());
  row.joint_iterations = std::max(ra.joint_iterations, rb.joint_iterations);
  row.row_sum = ra.max_row_sum_error;
  double sum = 0;
  long count = 0;
  for (const std::vector<PointHandle>& pose : poses_of(*doc, rig, 5)) {
    const std::vector<Vec2> pa = skin(*ba, pose), pb = skin(*bb, pose);
    for (std::size_t s = 0; s < pa.size(); ++s) {
      const double d = distance(pa[s], pb[s]);
      row.max_px = std::max(row.max_px, d);
      sum += d * d;
      ++count;
    }
  }
  row.rms_px = std::sqrt(sum / std::max(1L, count));
  row.ok = true;
  return row;
}

void partition_of_unity() {
  std::printf("## 4. Partition of unity: rows normalized (default) against the joint QP with Σ w = 1\n\n");
  std::printf("| document | rig | vertices | normalize bind s | row sums before normalizing | joint bind s | joint iterations | "
              "curves apart: max px | rms px |\n|---|---|---|---|---|---|---|---|---|\n");
  BindOptions joint;
  joint.partition = PartitionOfUnity::kJoint;
  struct Case {
    const char* file;
    const char* placement;
    int m;
  };
  for (const Case& c : {Case{"poivron.xml", "grid", 8}, Case{"poivron.xml", "random", 16}, Case{"roses.xml", "grid", 8},
                        Case{"lady_bug.xml", "cage", 12}}) {
    const std::optional<ApartRow> r = run_in_child<ApartRow>([&] { return apart(c.file, c.placement, c.m, {}, joint); });
    if (!r || !r->ok) {
      std::printf("| %s | %s %d | failed: %s |\n", c.file, c.placement, c.m, r ? r->error : "process died");
      continue;
    }
    std::printf("| %s | %d %s | %d | %.3f | within %.3f of 1 | %.3f | %d | %.2f | %.3f |\n", c.file, c.m, c.placement,
                r->vertices_a, r->a_s, r->row_sum, r->b_s, r->joint_iterations, r->max_px, r->rms_px);
    std::fflush(stdout);
  }
  std::printf("\nCurves apart: linear blend skinning of every curve sample with each binding's weights, over five "
              "poses of every handle (translation up to 5 %% of the paths' diagonal, rotation up to 15°, scale "
              "within 10 %%; cage vertices translate only), seeded.\n\n");
}

void accuracy() {
  std::printf("## 5. The default mesh against the paper's mesh (every sample a vertex)\n\n");
  std::printf("| document | rig | mesh | vertices | bind s | paper's mesh: vertices | bind s | curves apart: max px | rms px |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  BindOptions paper, fixed5;
  paper.mesh.merge_tolerance = 0;
  paper.mesh.merge_growth = 0;
  fixed5.mesh.merge_tolerance = 5;
  fixed5.mesh.merge_growth = 0;
  struct Case {
    const char* file;
    const char* placement;
    int m;
  };
  for (const Case& c : {Case{"poivron.xml", "grid", 8}, Case{"poivron.xml", "random", 16}})
    for (int variant = 0; variant < 2; ++variant) {
      const BindOptions& mine = variant == 0 ? BindOptions{} : fixed5;
      const std::optional<ApartRow> r =
          run_in_child<ApartRow>([&] { return apart(c.file, c.placement, c.m, mine, paper); });
      if (!r || !r->ok) {
        std::printf("| %s | %s %d | failed: %s |\n", c.file, c.placement, c.m, r ? r->error : "process died");
        continue;
      }
      std::printf("| %s | %d %s | %s | %d | %.3f | %d | %.2f | %.2f | %.3f |\n", c.file, c.m, c.placement,
                  variant == 0 ? "default (2 px + 0.2 · distance)" : "fixed 5 px (before)", r->vertices_a, r->a_s,
                  r->vertices_b, r->b_s, r->max_px, r->rms_px);
      std::fflush(stdout);
    }
  std::printf("\n");
}

}  // namespace

// (6) A region of interest (issue 22): binding only a selected object against binding the whole
// document, same rig (8 handles on bench table1's jittered grid), same run. The object: the
// paths wholly inside the middle of the canvas (a box of half its width and height, centred,
// as a rubber band would select them: edit/area_select.h).
void region() {
  std::printf("## 6. Binding a selected object (a region of interest) against the whole document\n\n"
              "8 handles on the jittered grid; the region is every path wholly inside the centred box of half "
              "the canvas's width and height.\n\n"
              "| file | paths bound | mesh vertices | of them samples | meshing s | weights s | bind s | vs whole |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const char* file : {"lady_bug.xml", "roses.xml", "poivron.xml"}) {
    Result<Document> doc = load(file);
    if (!doc) {
      std::printf("| %s | %s |\n", file, doc.error().message.c_str());
      continue;
    }
    const double w = doc->width, h = doc->height;
    const Selection object = paths_inside(*doc, {{w / 4, h / 4}, {3 * w / 4, h / 4}, {3 * w / 4, 3 * h / 4}, {w / 4, 3 * h / 4}});
    double whole_s = 0;
    for (int pass = 0; pass < 2; ++pass) {
      Rig rig = grid_handles(*doc, 8);
      if (pass == 1) rig.region = object;
      BindReport rep;
      const double t0 = now_ms();
      Result<Binding> b = bind(*doc, rig, BindOptions{}, &rep);
      const double s = (now_ms() - t0) / 1000.0;
      if (!b) {
        std::printf("| %s | %s |\n", file, b.error().message.c_str());
        break;
      }
      if (pass == 0) whole_s = s;
      char ratio[32] = "1";
      if (pass == 1) std::snprintf(ratio, sizeof ratio, "%.2f×", whole_s / std::max(s, 1e-9));
      std::printf("| %s | %s %zu of %zu | %lld | %d | %.3f | %.3f | %.3f | %s |\n", file, pass == 0 ? "all" : "region",
                  pass == 0 ? doc->paths.size() : object.size(), doc->paths.size(), static_cast<long long>(b->mesh.V.rows()),
                  rep.inserted_samples, rep.mesh_seconds, rep.weights_seconds, s, pass == 0 ? "baseline" : ratio);
      std::fflush(stdout);
    }
  }
  // How the region's border follows: the bundled rigs (handles moved, the cage leaning) on the
  // same regions, the weights with anchors on the fixed paths near the region (the default)
  // and without (the region's samples alone; only the refit holds the border's ends).
  std::printf("\nThe region's border, deformed with the bundled rigs (poivron_points.json, lady_bug_cage.json): the "
              "largest two-sided refit error (where the held border ends pull against the skinned curves) and how far "
              "the region's control points move.\n\n"
              "| file | weights | mesh vertices | bind s | max refit error px | region moves up to px |\n|---|---|---|---|---|---|\n");
  for (const auto& [file, rig_file] : {std::pair{"poivron.xml", "poivron_points.json"}, std::pair{"lady_bug.xml", "lady_bug_cage.json"}}) {
    Result<Document> doc = load(file);
    Result<Rig> rig = read_rig(g_data + "/rigs/" + rig_file);
    if (!doc || !rig) {
      std::printf("| %s | %s |\n", file, !doc ? doc.error().message.c_str() : rig.error().message.c_str());
      continue;
    }
    const double w = doc->width, h = doc->height;
    rig->region = paths_inside(*doc, {{w / 4, h / 4}, {3 * w / 4, h / 4}, {3 * w / 4, 3 * h / 4}, {w / 4, 3 * h / 4}});
    for (bool anchors : {true, false}) {
      BindOptions o;
      o.mesh.region_anchors = anchors;
      const double t0 = now_ms();
      Result<Binding> b = bind(*doc, *rig, o);
      const double s = (now_ms() - t0) / 1000.0;
      if (!b) {
        std::printf("| %s | %s |\n", file, b.error().message.c_str());
        break;
      }
      const int vertices = int(b->mesh.V.rows());
      Result<Deformer> d = Deformer::build(*doc, std::make_shared<const Binding>(std::move(*b)));
      if (!d) continue;
      const std::vector<Affine2> T = handle_transforms(*rig);
      Result<Document> out = d->deform(T);
      if (!out) continue;
      double moved = 0;
      for (std::size_t p = 0; p < doc->paths.size(); ++p)
        for (std::size_t i = 0; i < doc->paths[p].points.size(); ++i)
          moved = std::max(moved, distance(doc->paths[p].points[i], out->paths[p].points[i]));
      std::printf("| %s | %s | %d | %.3f | %.2f | %.1f |\n", file, anchors ? "anchors on the fixed paths near it (default)" : "the region's samples alone",
                  vertices, s, d->accuracy(*out, T).max_refit_error_px, moved);
      std::fflush(stdout);
    }
  }
  std::printf("\n");
}

int main(int argc, char** argv) {
  bool quick = false, with_accuracy = false;
  std::vector<int> sections;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) g_data = argv[++i];
    else if (a == "--quick") quick = true;
    else if (a == "--accuracy") with_accuracy = true;
    else if (a == "--reference-budget" && i + 1 < argc) g_reference_budget = std::atol(argv[++i]);
    else if (a == "--section" && i + 1 < argc && std::atoi(argv[i + 1]) >= 1 && std::atoi(argv[i + 1]) <= 6)
      sections.push_back(std::atoi(argv[++i]));
    else {
      std::fprintf(stderr,
                   "usage: bind_bench [--data DIR] [--quick] [--accuracy] [--reference-budget N] [--section K ...]\n");
      return 2;
    }
  }
  auto run = [&](int k) { return sections.empty() ? (k < 5 || with_accuracy) : std::count(sections.begin(), sections.end(), k) > 0; };
  std::printf("# Binding benchmark\n\nmachine: %s; build: %s; solver threads: 2; default options (100 samples per "
              "segment; merge tolerance 2 px + 0.2 × the distance to the nearest handle, at most half the longest "
              "edge; minimum angle 20°; longest edge = the domain's diagonal / 20; rows normalized)\n\n",
              machine_name().c_str(), kBuildType);
  const int failures = run(1) ? sweep(quick) : 0;
  if (run(2)) paper_mesh();
  if (run(3)) add_handle();
  if (run(4)) partition_of_unity();
  if (run(5)) accuracy();
  if (run(6)) region();
  return failures ? 1 : 0;
}
