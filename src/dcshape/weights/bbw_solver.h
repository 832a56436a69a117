// The fast bounded-biharmonic-weights solver: one fill-reducing (AMD) ordering of Q_ff shared
// by every handle and every iteration, one factorization of Q_ff for all handles'
// unconstrained minimizers, then per handle the primal-dual active-set method (Hintermüller,
// Ito & Kunisch 2003: semismooth Newton for box constraints) from that minimizer or from a
// given guess, handles spread over the threads as they finish.
//
// Each active-set iteration solves exactly on the inactive set I: Q_II x_I = −c_I − Q_IU 1 (U:
// the vertices held at the upper bound), with an up-looking LDLᵀ of the principal submatrix in
// the shared order (weights/sparse_ldl.h). It stops when the clamped iterate is a KKT point to
// 1e-11 (weight units, see kkt_residual), or when the active set no longer changes. Ties
// (a multiplier or a value exactly at 0) count as active: in the zero region of a weight, far
// from its handle, both the value and the multiplier are zero, and counting them as free made
// the iterations flip hundreds of such vertices on rounding noise (poivron, 1 handle: 48
// iterations to find the constant 1). A state seen before (a cycle: Q is not an M-matrix, so
// the method is not monotone) or max_iterations hands the handle to the primal active-set
// method (weights/bbw.h), which cannot cycle.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "dcshape/util/result.h"
#include "dcshape/weights/bbw.h"

namespace dcshape {

struct BbwSolverOptions {
  int threads = 2;  ///< handles solved in parallel (ThreadPool); 1: inline
  /// primal-dual iterations per handle before finishing with the primal active-set method
  int max_iterations = 400;
};

/// Called after the shared factorization (done = 0) and after each handle: return false to
/// cancel. May be called from worker threads, never two calls at once.
using WeightsProgress = std::function<bool(int done, int total)>;

struct BbwSolution {
  Eigen::MatrixXd W;              ///< #V by #handles, un-normalized, exactly in [0, 1]
  std::vector<int> iterations;    ///< #handles active-set iterations (factorizations)
  /// #handles: 1 where the primal-dual method cycled or ran out of iterations and the primal
  /// active-set method finished the handle.
  std::vector<int> fallback;
  /// The ordering, the factorization of Q_ff and the unconstrained solves (0 with a guess),
  /// seconds.
  double factor_seconds = 0;
};

/// Solves every handle's QP to optimality (see kkt_residual). Errors: "cancelled", a
/// factorization failure, no convergence (names the handle). `initial` (optional, #free by
/// #handles): a guess to start the active-set iterations from instead of the unconstrained
/// minimizer, e.g. a coarser mesh's weights interpolated or an earlier binding's (the optimum
/// reached is the same); a column holding a NaN has no guess (a handle added since that
/// binding) and starts from its unconstrained minimizer. A problem with one weight function and no cage (one point handle)
/// has the constant 1 as its exact optimum (Q 1 = 0): it is returned without solving.
Result<BbwSolution> solve_bbw(const BbwProblem& problem, const BbwSolverOptions& options = {},
                              const WeightsProgress& progress = {}, const Eigen::MatrixXd* initial = nullptr);

}  // namespace dcshape
