// Bounded biharmonic weights (Jacobson, Baran, Popović, Sorkine 2011; the paper's Eq. 1–2):
// the quadratic programme, its KKT check, and a plain reference solver.
//
// Index: cotangent_laplacian · lumped_mass · BbwProblem / make_bbw_problem · KktReport /
// kkt_residual · solve_bbw_reference (textbook primal active set, the oracle of the fast
// solver in bbw_solver.h).
//
// For handle i the weights w_i (one value per mesh vertex) minimize ½ wᵀ Q w, Q = L M⁻¹ L, with
// L the cotangent Laplacian and M the lumped (barycentric) mass, subject to w_i(H_k) = δ_ik at
// every handle vertex, w_i linear along every cage edge (equalities on the vertices there), and
// 0 ≤ w_i ≤ 1. The equalities fix a set of vertices; the QP is over the others ("free"):
//   min ½ xᵀ Q_ff x + c_iᵀ x,  0 ≤ x ≤ 1,  c_i = Q_fb · (fixed values of handle i).
// Partition of unity is not a constraint: the QPs are solved independently and rows are
// normalized afterwards (Jacobson et al. do the same; bind reports the deviation before).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "dcshape/mesh/bind_mesh.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// #V by #V cotangent Laplacian, symmetric positive semi-definite (the negative of libigl's
/// cotmatrix): (L w)_i = Σ_j ½(cot α_ij + cot β_ij)(w_i − w_j). V: #V by 2, F: #F by 3.
Eigen::SparseMatrix<double> cotangent_laplacian(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);
/// #V lumped (barycentric) mass: a third of the area of every incident triangle, pixels².
Eigen::VectorXd lumped_mass(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

struct BbwProblem {
  int vertex_count = 0;
  /// Weight functions: the mesh's handles, and one more when `anchored` (the last).
  int handle_count = 0;
  /// The mesh has anchors (VertexKind::kAnchor: 0 for every handle there). The last function
  /// is then the anchors' own (1 there, 0 at the handles): it takes the share of each row that
  /// no handle moves, and bind drops it after normalizing.
  bool anchored = false;
  std::vector<int> free;             ///< #free vertex indices (the unknowns), increasing
  std::vector<int> fixed;            ///< #fixed vertex indices (equality-constrained), increasing
  Eigen::MatrixXd fixed_values;      ///< #fixed by #handles: the δ / linear values there
  Eigen::SparseMatrix<double> Q_ff;  ///< #free by #free, symmetric positive definite, full storage
  Eigen::MatrixXd linear;            ///< #free by #handles: column i is c_i
  /// max diagonal entry of Q_ff: the scale that turns gradients into weight units.
  double scale = 1.0;

  // Moves Q_ff by swapping (Eigen 3.4's SparseMatrix would be copied; see SampleMap).
  BbwProblem() = default;
  BbwProblem(const BbwProblem&) = default;
  BbwProblem& operator=(const BbwProblem&) = default;
  BbwProblem(BbwProblem&& o) noexcept { *this = std::move(o); }
  BbwProblem& operator=(BbwProblem&& o) noexcept {
    vertex_count = o.vertex_count;
    handle_count = o.handle_count;
    anchored = o.anchored;
    free = std::move(o.free);
    fixed = std::move(o.fixed);
    fixed_values = std::move(o.fixed_values);
    Q_ff.swap(o.Q_ff);
    o.Q_ff.resize(0, 0);
    linear = std::move(o.linear);
    scale = o.scale;
    return *this;
  }
};

/// The QP of `mesh` (handles, cage-edge vertices and anchors fixed). Errors: a mesh without
/// triangles or handles, a degenerate triangle.
Result<BbwProblem> make_bbw_problem(const BindMesh& mesh);

/// Full #V by #handles weights from free values (#free by #handles) and the fixed values.
Eigen::MatrixXd assemble_weights(const BbwProblem& problem, const Eigen::MatrixXd& x_free);

/// How far weights are from the QP's optimum, in weight units (gradients divided by
/// BbwProblem::scale), computed from the problem alone (not from any solver's state).
struct KktReport {
  double feasibility = 0;      ///< max violation of 0 ≤ w ≤ 1 and of the equalities
  /// max |g_j| over free vertices strictly inside the bounds (1e-9 < x < 1 − 1e-9), and the
  /// wrong-signed part of g at the bounds (a bound multiplier must be ≥ 0).
  double stationarity = 0;
  /// max of g⁺·x + g⁻·(1 − x): the multipliers g⁺ (lower), g⁻ (upper) times their slack.
  double complementarity = 0;
  /// max |x − clamp(x − g, 0, 1)|: zero exactly at a KKT point; together with feasibility the
  /// figure `bind` reports as kkt_residual.
  double natural = 0;
  double max() const { return std::max(feasibility, natural); }
};
/// W: #V by #handles un-normalized weights. The tolerance the fast solver meets: kKktTolerance.
KktReport kkt_residual(const BbwProblem& problem, const Eigen::MatrixXd& W);
inline constexpr double kKktTolerance = 1e-9;

/// The textbook primal active-set method (Nocedal & Wright, Algorithm 16.3) for every handle:
/// start from the clamped unconstrained minimizer, solve the equality QP on the free set with a
/// fresh Eigen::SimplicialLDLT each iteration, step to the first blocking bound or drop the bound
/// with the most negative multiplier. Slow but plain: the oracle for solve_bbw. Returns #V by
/// #handles un-normalized weights; an Error if it exceeds `max_iterations` per handle.
Result<Eigen::MatrixXd> solve_bbw_reference(const BbwProblem& problem, int max_iterations = 200000);

/// The primal active-set method for handle h from `start` (clamped to [0, 1]), returning the
/// #free optimal values. Used by solve_bbw_reference and as solve_bbw's fallback when the
/// primal-dual method cycles. *iterations (if given) receives the iteration count.
Result<Eigen::VectorXd> solve_bbw_primal_active_set(const BbwProblem& problem, int h, Eigen::VectorXd start,
                                                    int max_iterations, int* iterations);

/// Rows scaled to sum to one (partition of unity). Returns the largest |row sum − 1| before.
/// A row that sums to zero (no handle reaches the vertex; not seen in practice) is left as is.
double normalize_rows(Eigen::MatrixXd& W);

}  // namespace dcshape
