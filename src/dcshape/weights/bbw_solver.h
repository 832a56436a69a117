// The fast bounded-biharmonic-weights solver: one CHOLMOD factorization of Q_ff for every
// handle's unconstrained minimizer (many right-hand sides), then per handle a primal-dual
// active-set method (Hintermüller, Ito & Kunisch 2003: semismooth Newton for box constraints)
// warm-started from it, handles in parallel.
//
// Each active-set iteration solves exactly on the inactive set I: Q_II x_I = −c_I − Q_IA x_A,
// with a fresh CHOLMOD (AMD) factorization of the principal submatrix Q_II. Measured on poivron
// against factoring the full pattern with identity rows on the active set (shared symbolic
// analysis): the weights of a handle are zero over most of the domain, so |I| is a small part of
// #free and the submatrix is several times cheaper to factor than the full pattern.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "dcshape/util/result.h"
#include "dcshape/weights/bbw.h"

namespace dcshape {

struct BbwSolverOptions {
  int threads = 2;            ///< handles solved in parallel (ThreadPool); 1: inline
  /// primal-dual iterations per handle before finishing with the primal active-set method
  int max_iterations = 40;
};

/// Called after the shared factorization (done = 0) and after each handle: return false to
/// cancel. May be called from worker threads, never two calls at once.
using WeightsProgress = std::function<bool(int done, int total)>;

struct BbwSolution {
  Eigen::MatrixXd W;              ///< #V by #handles, un-normalized, exactly in [0, 1]
  std::vector<int> iterations;    ///< #handles active-set iterations
  double factor_seconds = 0;      ///< the shared factorization and unconstrained solves
};

/// Solves every handle's QP to optimality (see kkt_residual). Errors: "cancelled", a
/// factorization failure, no convergence (names the handle). `initial` (optional, #free by
/// #handles): a guess to start the active-set iterations from instead of the unconstrained
/// minimizer, e.g. a coarser mesh's weights interpolated (the optimum reached is the same).
Result<BbwSolution> solve_bbw(const BbwProblem& problem, const BbwSolverOptions& options = {},
                              const WeightsProgress& progress = {}, const Eigen::MatrixXd* initial = nullptr);

}  // namespace dcshape
