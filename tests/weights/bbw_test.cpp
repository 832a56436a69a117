// Bounded biharmonic weights: the constraints, the KKT conditions, the reference solver.
#include <gtest/gtest.h>

#include "dcshape/formats/document_io.h"
#include "dcshape/mesh/bind_mesh.h"
#include "dcshape/weights/bbw.h"
#include "dcshape/weights/bbw_joint.h"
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


// Handles crowded in one corner: large supports, many bounds active (the case that used to
// run out of primal-dual iterations).
Rig crowded_rig() {
  Rig r;
  for (Vec2 p : {Vec2{20, 20}, Vec2{28, 22}, Vec2{24, 30}, Vec2{33, 31}, Vec2{18, 36}})
    r.handles.push_back(PointHandle{p, {}, 0, 1});
  return r;
}

TEST(BbwSolver, OneHandleGivesOneEverywhereExactly) {
  Rig one;
  one.handles.push_back(PointHandle{{70, 30}, {}, 0, 1});
  const Solved s = solve(one, small_mesh());
  EXPECT_EQ(s.W.minCoeff(), 1.0);
  EXPECT_EQ(s.W.maxCoeff(), 1.0);
  EXPECT_LT(kkt_residual(s.problem, s.W).max(), kKktTolerance);
}

TEST(BbwSolver, CrowdedHandlesMeetTheKktToleranceAndTheReference) {
  const Solved s = solve(crowded_rig(), small_mesh());
  EXPECT_LT(kkt_residual(s.problem, s.W).max(), kKktTolerance);
  Result<Eigen::MatrixXd> ref = solve_bbw_reference(s.problem);
  ASSERT_TRUE(ref.ok()) << ref.error().message;
  EXPECT_LT((*ref - s.W).cwiseAbs().maxCoeff(), 1e-6);
  // One thread and two give the same weights (each handle is solved alone).
  BbwSolverOptions one;
  one.threads = 1;
  Result<BbwSolution> w1 = solve_bbw(s.problem, one);
  ASSERT_TRUE(w1.ok());
  EXPECT_EQ(w1->W, s.W);
}

TEST(BbwSolver, WarmAndColdStartsReachTheSameOptimum) {
  const Solved s = solve(point_rig(), small_mesh());
  const int nf = int(s.problem.free.size());
  // Starts far from the optimum (its complement), and no start for handle 2 (a NaN column).
  Eigen::MatrixXd guess(nf, 4);
  for (int k = 0; k < nf; ++k) guess.row(k) = Eigen::RowVector4d::Ones() - s.W.row(s.problem.free[std::size_t(k)]);
  guess.col(2).setConstant(std::nan(""));
  Result<BbwSolution> warm = solve_bbw(s.problem, {}, {}, &guess);
  ASSERT_TRUE(warm.ok()) << warm.error().message;
  EXPECT_LT(kkt_residual(s.problem, warm->W).max(), kKktTolerance);
  EXPECT_LT((warm->W - s.W).cwiseAbs().maxCoeff(), 1e-9);
  // From the optimum itself: the active set is right at once.
  Eigen::MatrixXd at(nf, 4);
  for (int k = 0; k < nf; ++k) at.row(k) = s.W.row(s.problem.free[std::size_t(k)]);
  Result<BbwSolution> exact = solve_bbw(s.problem, {}, {}, &at);
  ASSERT_TRUE(exact.ok());
  for (int it : exact->iterations) EXPECT_LE(it, 2);
  EXPECT_LT((exact->W - s.W).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BbwSolver, OutOfIterationsFinishesWithThePrimalMethod) {
  const Solved s = solve(crowded_rig(), small_mesh());
  BbwSolverOptions o;
  o.max_iterations = 2;
  Result<BbwSolution> w = solve_bbw(s.problem, o);
  ASSERT_TRUE(w.ok()) << w.error().message;
  int fell_back = 0;
  for (int f : w->fallback) fell_back += f;
  EXPECT_GT(fell_back, 0);
  EXPECT_LT(kkt_residual(s.problem, w->W).max(), kKktTolerance);
  EXPECT_LT((w->W - s.W).cwiseAbs().maxCoeff(), 1e-6);
}

// ½ Σ_i w_iᵀ Q w_i + c_iᵀ w_i over the free rows: the objective both QPs minimize.
double objective(const BbwProblem& p, const Eigen::MatrixXd& W) {
  Eigen::MatrixXd X(Eigen::Index(p.free.size()), p.handle_count);
  for (std::size_t k = 0; k < p.free.size(); ++k) X.row(Eigen::Index(k)) = W.row(p.free[k]);
  return 0.5 * (X.transpose() * (p.Q_ff * X)).trace() + (p.linear.transpose() * X).trace();
}

TEST(BbwJoint, PartitionOfUnityAsAConstraint) {
  const Solved s = solve(point_rig(), small_mesh());
  Eigen::MatrixXd normalized = s.W;
  normalize_rows(normalized);
  // The normalized weights are feasible for the joint QP but not its optimum...
  EXPECT_GT(kkt_residual_joint(s.problem, normalized).max(), 1e-4);
  Result<BbwSolution> j = solve_bbw_joint(s.problem, normalized);
  ASSERT_TRUE(j.ok()) << j.error().message;
  // ...the joint solution is (certified from the problem alone), sums to one, lies in [0, 1]
  // and interpolates the handles; and no feasible point does better, the normalized one included.
  const KktReport kkt = kkt_residual_joint(s.problem, j->W);
  EXPECT_LT(kkt.max(), kKktTolerance);
  EXPECT_LT((j->W.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12);
  EXPECT_GE(j->W.minCoeff(), 0.0);
  EXPECT_LE(j->W.maxCoeff(), 1.0 + 1e-12);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(j->W(s.mesh.mesh.handle_vertex[std::size_t(i)], i), 1.0);
  EXPECT_LT(objective(s.problem, j->W), objective(s.problem, normalized) - 1e-9);
}

TEST(BbwJoint, TwoHandlesSumToOneAlreadySoBothWaysAgree) {
  // With two handles w₁ = 1 − w₀ solves both per-handle QPs (Q 1 = 0): the rows already sum
  // to one, and the joint optimum is the same weights.
  Rig two;
  two.handles = {PointHandle{{30, 30}, {}, 0, 1}, PointHandle{{90, 50}, {}, 0, 1}};
  const Solved s = solve(two, small_mesh());
  EXPECT_LT((s.W.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-9);
  Result<BbwSolution> j = solve_bbw_joint(s.problem, s.W);
  ASSERT_TRUE(j.ok()) << j.error().message;
  EXPECT_LT((j->W - s.W).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(kkt_residual_joint(s.problem, j->W).max(), kKktTolerance);
}

}  // namespace
}  // namespace dcshape
