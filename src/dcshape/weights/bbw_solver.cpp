#include "dcshape/weights/bbw_solver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

#include "dcshape/util/thread_pool.h"

namespace dcshape {

namespace {

using Cholmod = Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower>;

// One AMD ordering; METIS trials cost more than they save at these sizes. Each solver object
// owns its cholmod_common, so threads never share one.
void configure(Cholmod& c) {
  c.cholmod().nmethods = 1;
  c.cholmod().method[0].ordering = CHOLMOD_AMD;
  c.cholmod().postorder = 1;
}

// The active-set systems are principal submatrices of Q_ff: ordered by one AMD ordering of the
// whole Q_ff (rows sorted by their rank in it), they factor with CHOLMOD's natural ordering, so
// no iteration pays for a fill-reducing ordering of its own (AMD was the largest part of an
// iteration on poivron), and with the simplicial method: on these systems (a few thousand rows)
// the supernodal one spent most of its time waking BLAS and OpenMP threads, and poivron's
// weights took 2.0–2.8 s against 1.3 s simplicial (same run, 2 handles in parallel).
void configure_natural(Cholmod& c) {
  c.cholmod().supernodal = CHOLMOD_SIMPLICIAL;
  c.cholmod().nmethods = 1;
  c.cholmod().method[0].ordering = CHOLMOD_NATURAL;
  c.cholmod().postorder = 1;
}

struct HandleResult {
  Eigen::VectorXd x;
  int iterations = 0;
  std::string error;
};

HandleResult solve_one(const BbwProblem& P, int h, const Eigen::VectorXd& warm, bool warm_is_unconstrained,
                       const std::vector<int>& order, int max_iterations, const std::atomic<bool>& cancel) {
  HandleResult out;
  const int n = int(P.free.size());
  const Eigen::VectorXd c = P.linear.col(h);
  Eigen::VectorXd x = warm;
  // Gradient Q x + c: zero at the unconstrained minimizer; computed for any other guess.
  Eigen::VectorXd g = warm_is_unconstrained ? Eigen::VectorXd::Zero(n) : Eigen::VectorXd(P.Q_ff * x + c);
  // HIK's constant: c·(x − l) compared with the multiplier; gradients are scaled to weights.
  const double k = 1.0 / P.scale;
  std::vector<signed char> state(std::size_t(n), 0), prev;
  std::vector<int> where(std::size_t(n), -1);
  Cholmod chol;
  configure_natural(chol);
  for (int it = 0; it < max_iterations; ++it) {
    if (cancel.load(std::memory_order_relaxed)) return out;
    // −1 lower bound active, +1 upper bound active, 0 inactive.
    for (int j = 0; j < n; ++j) {
      const double z = x[j] - k * g[j];
      state[j] = z < 0.0 ? -1 : z > 1.0 ? 1 : 0;
    }
    if (it > 0 && state == prev) {
      out.x = x.cwiseMax(0.0).cwiseMin(1.0);
      out.iterations = it;
      return out;
    }
    prev = state;
    std::vector<int> I;  // inactive, in the fill-reducing order
    for (int q = 0; q < n; ++q) {
      const int j = order[std::size_t(q)];
      if (state[j] == 0) I.push_back(j);
      else x[j] = state[j] < 0 ? 0.0 : 1.0;
    }
    Eigen::VectorXd xa = x;
    for (int j : I) xa[j] = 0.0;
    const Eigen::VectorXd rhs_full = -(c + P.Q_ff * xa);
    if (!I.empty()) {
      for (std::size_t q = 0; q < I.size(); ++q) where[I[q]] = int(q);
      std::vector<Eigen::Triplet<double>> t;
      t.reserve(I.size() * 20);
      for (std::size_t q = 0; q < I.size(); ++q)
        for (Eigen::SparseMatrix<double>::InnerIterator e(P.Q_ff, I[q]); e; ++e)
          if (where[e.row()] >= int(q)) t.emplace_back(where[e.row()], int(q), e.value());
      Eigen::SparseMatrix<double> QII(Eigen::Index(I.size()), Eigen::Index(I.size()));
      QII.setFromTriplets(t.begin(), t.end());
      Eigen::VectorXd rhs(Eigen::Index(I.size()));
      for (std::size_t q = 0; q < I.size(); ++q) rhs[Eigen::Index(q)] = rhs_full[I[q]];
      chol.compute(QII);
      if (chol.info() != Eigen::Success) {
        out.error = "the reduced Hessian could not be factored";
        return out;
      }
      const Eigen::VectorXd xi = chol.solve(rhs);
      for (std::size_t q = 0; q < I.size(); ++q) {
        x[I[q]] = xi[Eigen::Index(q)];
        where[I[q]] = -1;
      }
    }
    g = P.Q_ff * x + c;
    for (int j : I) g[j] = 0.0;  // zero by construction, up to rounding
  }
  // The primal-dual method cycles on rare meshes (Q is not an M-matrix): finish from where it
  // is with the primal active-set method, which cannot cycle.
  int more = 0;
  Result<Eigen::VectorXd> primal = solve_bbw_primal_active_set(P, h, x, 200000, &more);
  if (!primal) {
    out.error = primal.error().message;
    return out;
  }
  out.x = *primal;
  out.iterations = max_iterations + more;
  return out;
}

}  // namespace

Result<BbwSolution> solve_bbw(const BbwProblem& P, const BbwSolverOptions& options,
                              const WeightsProgress& progress, const Eigen::MatrixXd* initial) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = int(P.free.size()), m = P.handle_count;
  BbwSolution sol;
  sol.iterations.assign(std::size_t(m), 0);
  Eigen::MatrixXd X(n, m);
  if (n > 0) {
    // All handles' unconstrained minimizers from one factorization, m right-hand sides, unless
    // a guess is given.
    const bool guessed = initial && initial->rows() == n && initial->cols() == m;
    Eigen::MatrixXd unconstrained;
    if (guessed) {
      unconstrained = initial->cwiseMax(0.0).cwiseMin(1.0);
    } else {
      Cholmod chol;
      configure(chol);
      chol.compute(P.Q_ff);
      if (chol.info() != Eigen::Success) return Error{"weights: the biharmonic Hessian could not be factored"};
      const Eigen::MatrixXd rhs = -P.linear;
      unconstrained = chol.solve(rhs);
    }
    // One fill-reducing ordering of Q_ff for every active-set system.
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
    Eigen::AMDOrdering<int> amd;
    amd(P.Q_ff, perm);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) order[std::size_t(j)] = perm.indices()[j];
    sol.factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::mutex progress_mutex;
    std::atomic<bool> cancel{false};
    std::atomic<int> done{0};
    if (progress && !progress(0, m)) return Error{"cancelled"};
    std::vector<HandleResult> results(static_cast<std::size_t>(m));
    ThreadPool pool(std::max(1, std::min(options.threads, m)));
    pool.parallel_for(m, [&](std::int64_t b, std::int64_t e) {
      for (std::int64_t h = b; h < e; ++h) {
        if (cancel.load()) return;
        results[std::size_t(h)] = solve_one(P, int(h), unconstrained.col(h), !guessed, order, options.max_iterations, cancel);
        const int d = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          if (!progress(d, m)) cancel.store(true);
        }
      }
    });
    if (cancel.load()) return Error{"cancelled"};
    for (int h = 0; h < m; ++h) {
      if (!results[h].error.empty()) return Error{"weights: handle " + std::to_string(h) + ": " + results[h].error};
      X.col(h) = results[h].x;
      sol.iterations[h] = results[h].iterations;
    }
  }
  sol.W = assemble_weights(P, X);
  return sol;
}

}  // namespace dcshape
