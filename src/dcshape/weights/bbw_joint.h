// Bounded biharmonic weights with partition of unity as a constraint: all handles in one QP,
//   min Σ_i ½ w_iᵀ Q w_i   subject to   w_i(H_k) = δ_ik (and the cage edges), w ≥ 0, Σ_i w_i = 1,
// the upper bound w ≤ 1 following from the other two. The alternative to solving each handle's
// QP alone and normalizing the rows afterwards (weights/bbw_solver.h; Jacobson et al. 2011 do
// that, as bind does by default): see the README (binding) for how far the two deform apart
// and what the joint solve costs.
//
// Index: kkt_residual_joint · solve_bbw_joint.
//
// The method is the primal-dual active-set method over the pairs (vertex v, handle i) held at
// w_i(v) = 0. For a guess of that set the equality-constrained QP is one symmetric KKT system
//   [ blkdiag_i Q(I_i, I_i)   Eᵀ ] [w]   [ −c ]
//   [ E                      −δI ] [λ] = [  1 ]
// (E sums the free w_i(v) of each vertex, λ the multipliers of Σ w = 1), quasi-definite with
// δ = 1e-8 · scale and solved exactly by LDLᵀ (weights/sparse_ldl.h) in an AMD order plus three
// steps of iterative refinement against δ = 0. The multipliers of the held pairs,
// μ_i(v) = (Q w_i + c_i)(v) + λ(v), say which to release. The handles are coupled at every
// vertex where several are free, so the system is much larger and fills in much more than the
// per-handle ones: the joint solve costs tens of times the independent one.
#pragma once

#include <Eigen/Core>

#include "dcshape/util/result.h"
#include "dcshape/weights/bbw.h"
#include "dcshape/weights/bbw_solver.h"

namespace dcshape {

/// How far W (#V by #handles) is from the joint QP's optimum, in weight units: feasibility
/// (the equalities, w ≥ 0, |Σ_i w_i(v) − 1|) and the natural residual max |w(v) − Π(w(v) −
/// g(v))| with Π the projection onto the simplex {w ≥ 0, Σ w = 1} and g = (Q_ff w + c) / scale
/// the gradient per vertex: zero exactly at a KKT point. Computed from the problem alone.
KktReport kkt_residual_joint(const BbwProblem& problem, const Eigen::MatrixXd& W);

/// Solves the joint QP to kkt_residual_joint ≤ 1e-11. `start`: #V by #handles weights with rows
/// summing to one (the normalized per-handle solution: its zero pattern is the first guess of
/// the held pairs). Returns W (#V by #handles, rows summing to one, in [0, 1]) and the
/// iterations in `iterations[0]`. Errors: "cancelled", a singular KKT system, a cycle of the
/// active-set method (not seen on the bundled examples; bind's normalized weights remain).
Result<BbwSolution> solve_bbw_joint(const BbwProblem& problem, const Eigen::MatrixXd& start,
                                    const WeightsProgress& progress = {}, int max_iterations = 200);

}  // namespace dcshape
