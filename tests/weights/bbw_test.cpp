// Bounded biharmonic weights: the constraints, the KKT conditions, the reference solver.
#include <gtest/gtest.h>

#include "dcshape/formats/document_io.h"
#include "dcshape/mesh/bind_mesh.h"
#include "dcshape/weights/bbw.h"
#include "dcshape/weights/bbw_solver.h"
#include "dcshape/weights/binding.h"

namespace dcshape {
namespace {

Document small_doc() {
  Document doc;
  doc.width = 120;
  doc.height = 80;
  Path a;
  a.points = {{20, 40}, {40, 10}, {80, 70}, {100, 40}};
  doc.paths = {a};
  return doc;
}

Rig point_rig() {
  Rig r;
  for (Vec2 p : {Vec2{30, 30}, Vec2{90, 50}, Vec2{60, 20}, Vec2{60, 65}}) r.handles.push_back(PointHandle{p, {}, 0, 1});
  return r;
}

Rig cage_rig() {
  Rig r;
  r.cage.rest = {{5, 5}, {115, 8}, {112, 75}, {60, 60}, {8, 72}};  // not convex
  r.handles.push_back(PointHandle{{60, 35}, {}, 0, 1});
  return r;
}

MeshOptions small_mesh() {
  MeshOptions o;
  o.samples_per_segment = 30;
  o.max_edge = 12;
  return o;
}

struct Solved {
  MeshResult mesh;
  BbwProblem problem;
  Eigen::MatrixXd W;
};

Solved solve(const Rig& rig, const MeshOptions& o) {
  Solved s;
  Result<MeshResult> m = build_bind_mesh(small_doc(), rig, o);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  s.mesh = *m;
  Result<BbwProblem> p = make_bbw_problem(s.mesh.mesh);
  EXPECT_TRUE(p.ok());
  s.problem = *p;
  Result<BbwSolution> w = solve_bbw(s.problem);
  EXPECT_TRUE(w.ok()) << (w.ok() ? "" : w.error().message);
  s.W = w->W;
  return s;
}

TEST(Laplacian, AnnihilatesLinearFunctionsInside) {
  Result<MeshResult> m = build_bind_mesh(small_doc(), point_rig(), small_mesh());
  ASSERT_TRUE(m.ok());
  const auto L = cotangent_laplacian(m->mesh.V, m->mesh.F);
  const Eigen::VectorXd f = 2.0 * m->mesh.V.col(0) - 3.0 * m->mesh.V.col(1);
  const Eigen::VectorXd Lf = L * f;
  for (int v = 0; v < m->mesh.V.rows(); ++v)
    if (m->mesh.kind[v] != VertexKind::kBoundary) EXPECT_NEAR(Lf[v], 0.0, 1e-9);
  EXPECT_NEAR(lumped_mass(m->mesh.V, m->mesh.F).sum(), 120.0 * 80.0, 1e-6);  // the canvas contains paths + margin
}

TEST(Bbw, PointHandlesInterpolateBoundAndAgreeWithTheReference) {
  const Solved s = solve(point_rig(), small_mesh());
  const BindMesh& mesh = s.mesh.mesh;
  ASSERT_GT(mesh.V.rows(), 100);
  ASSERT_LT(mesh.V.rows(), 1500);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) EXPECT_EQ(s.W(mesh.handle_vertex[k], i), i == k ? 1.0 : 0.0);
  EXPECT_GE(s.W.minCoeff(), -1e-12);
  EXPECT_LE(s.W.maxCoeff(), 1 + 1e-12);
  const KktReport kkt = kkt_residual(s.problem, s.W);
  EXPECT_LT(kkt.max(), kKktTolerance);
  EXPECT_LT(kkt.complementarity, 1e-9);
  Result<Eigen::MatrixXd> ref = solve_bbw_reference(s.problem);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  EXPECT_LT((*ref - s.W).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(kkt_residual(s.problem, *ref).max(), kKktTolerance);
  // The bounds are active somewhere (else this would test the unconstrained solve only).
  EXPECT_GT((s.W.array() == 0.0).count(), 10);
  Eigen::MatrixXd N = s.W;
  const double before = normalize_rows(N);
  std::printf("max row-sum deviation before normalizing: %.3g\n", before);
  EXPECT_GT(before, 0.0);
  EXPECT_LT((N.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12);
  EXPECT_GE(N.minCoeff(), 0.0);
  EXPECT_LE(N.maxCoeff(), 1.0 + 1e-12);
}

TEST(Bbw, CageWeightsAreLinearAlongCageEdges) {
  const Solved s = solve(cage_rig(), small_mesh());
  const BindMesh& mesh = s.mesh.mesh;
  const int nc = 5;
  int on_edges = 0;
  for (int v = 0; v < mesh.V.rows(); ++v) {
    if (mesh.cage_edge[v] < 0) continue;
    ++on_edges;
    const int e = mesh.cage_edge[v];
    const Vec2 a = mesh.domain.boundary[e], b = mesh.domain.boundary[(e + 1) % nc];
    const Vec2 p{mesh.V(v, 0), mesh.V(v, 1)};
    const double t = norm(p - a) / norm(b - a);
    for (int i = 0; i < 6; ++i) {
      const double expect = i == e ? 1 - t : i == (e + 1) % nc ? t : 0.0;
      EXPECT_NEAR(s.W(v, i), expect, 1e-9);
    }
  }
  EXPECT_GT(on_edges, 20);
  EXPECT_EQ(s.W(mesh.handle_vertex[5], 5), 1.0);
  EXPECT_LT(kkt_residual(s.problem, s.W).max(), kKktTolerance);
  Result<Eigen::MatrixXd> ref = solve_bbw_reference(s.problem);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  EXPECT_LT((*ref - s.W).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Bbw, PoivronWithEightHandlesMeetsTheKktTolerance) {
  Result<LoadedDocument> doc = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  ASSERT_TRUE(doc.ok());
  Rig rig;
  for (Vec2 p : {Vec2{150, 150}, Vec2{350, 150}, Vec2{150, 350}, Vec2{350, 350}, Vec2{250, 250}, Vec2{100, 250},
                 Vec2{400, 250}, Vec2{250, 100}})
    rig.handles.push_back(PointHandle{p, {}, 0, 1});
  BindOptions o;
  o.mesh.samples_per_segment = 20;
  o.mesh.merge_tolerance = 6;  // fixed (no growth): ~1400 vertices, realistic and quick under the sanitizers
  o.mesh.merge_growth = 0;
  BindReport rep;
  Result<Binding> b = bind(doc->document, rig, o, &rep);
  ASSERT_TRUE(b.ok()) << b.error().message;
  std::printf("poivron: %lld vertices, KKT %.2e, row sums within %.3g before normalizing\n",
              static_cast<long long>(b->mesh.V.rows()), rep.kkt.max(), rep.max_row_sum_error);
  EXPECT_GT(b->mesh.V.rows(), 1000);
  EXPECT_LT(rep.kkt.max(), kKktTolerance);
  EXPECT_GE(rep.min_weight, 0.0);
  EXPECT_LE(rep.max_weight, 1.0 + 1e-12);
  // Every sample has weights summing to one.
  const Eigen::VectorXd sums = b->sample_weights * Eigen::VectorXd::Ones(8);
  EXPECT_EQ(sums.size(), b->samples.size());
  EXPECT_LT((sums.array() - 1.0).abs().maxCoeff(), 1e-12);
}

TEST(Bbw, ProgressAndCancellation) {
  std::vector<std::string> stages;
  BindOptions o;
  o.mesh = small_mesh();
  Result<Binding> ok = bind(small_doc(), point_rig(), o, nullptr, [&](const BindStage& s) {
    if (stages.empty() || stages.back() != s.stage) stages.push_back(s.stage);
    return true;
  });
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(stages, (std::vector<std::string>{"meshing", "weights"}));
  Result<Binding> c = bind(small_doc(), point_rig(), o, nullptr,
                           [&](const BindStage& s) { return std::string(s.stage) != "weights" || s.index < 1; });
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, "cancelled");
}

}  // namespace
}  // namespace dcshape
