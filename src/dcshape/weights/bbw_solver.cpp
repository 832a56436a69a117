#include "dcshape/weights/bbw_solver.h"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_set>

#include "dcshape/util/thread_pool.h"
#include "dcshape/weights/sparse_ldl.h"

namespace dcshape {

namespace {

// Q_ff in one AMD order: position q holds free vertex order[q]. Every handle's iterations work
// in this order, so that the principal submatrices factor without an ordering of their own.
struct OrderedQp {
  int n = 0;
  std::vector<int> order;             // #n: free index at each position
  Eigen::SparseMatrix<double> full;   // #n by #n, both triangles (matrix–vector products)
  Eigen::SparseMatrix<double> upper;  // its upper triangle (factorizations)
};

OrderedQp order_problem(const BbwProblem& P) {
  OrderedQp o;
  o.n = int(P.free.size());
  Eigen::AMDOrdering<int> amd;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
  amd(P.Q_ff, perm);
  o.order.assign(perm.indices().data(), perm.indices().data() + o.n);
  std::vector<int> rank(std::size_t(o.n));
  for (int q = 0; q < o.n; ++q) rank[std::size_t(o.order[std::size_t(q)])] = q;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(std::size_t(P.Q_ff.nonZeros()));
  for (int c = 0; c < o.n; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator e(P.Q_ff, c); e; ++e)
      t.emplace_back(rank[std::size_t(e.row())], rank[std::size_t(c)], e.value());
  o.full.resize(o.n, o.n);
  o.full.setFromTriplets(t.begin(), t.end());
  o.upper = upper_triangle(o.full);
  return o;
}

struct HandleResult {
  Eigen::VectorXd x;  // #free, in the problem's order (not the AMD order)
  int iterations = 0;
  bool fallback = false;
  std::string error;
};

// Stop when the clamped iterate satisfies the KKT conditions to this (weight units): two
// orders of magnitude inside kKktTolerance, for the rounding of an independent check.
constexpr double kStopResidual = 1e-11;

// max |x − clamp(x − k g, 0, 1)| with g = Q x + c: zero exactly at a KKT point.
double natural_residual(const Eigen::VectorXd& x, const Eigen::VectorXd& g, double k) {
  double r = 0.0;
  for (Eigen::Index j = 0; j < x.size(); ++j) r = std::max(r, std::abs(x[j] - std::clamp(x[j] - k * g[j], 0.0, 1.0)));
  return r;
}

std::size_t hash_state(const std::vector<signed char>& state) {
  return std::hash<std::string_view>{}(std::string_view(reinterpret_cast<const char*>(state.data()), state.size()));
}

// One handle's QP in the AMD order: c, x (the start) are #n in that order. x is overwritten
// with the optimum (in [0, 1]).
HandleResult solve_one(const BbwProblem& P, const OrderedQp& O, int h, Eigen::VectorXd x, int max_iterations,
                       const std::atomic<bool>& cancel) {
  HandleResult out;
  const int n = O.n;
  const double k = 1.0 / P.scale;  // gradients in weight units
  Eigen::VectorXd c(n);
  for (int q = 0; q < n; ++q) c[q] = P.linear(O.order[std::size_t(q)], h);

  std::vector<signed char> state(std::size_t(n), 0);  // −1 at 0, +1 at 1, 0 inactive
  std::unordered_set<std::size_t> seen;
  std::vector<int> I;
  PrincipalLdl ldl;
  // The first active set is where x is at or beyond a bound, its gradient taken as 0: exact for
  // the unconstrained minimizer (g = 0 there, up to rounding); for a guess (a coarser mesh's or an earlier binding's weights, in [0, 1]),
  // where it is at a bound. The gradient of an interpolated guess is noise that the
  // iterations would follow: released far in the zero region, its vertices flipped back and
  // forth for tens of iterations (poivron, 9,700 vertices: 87 → 30 iterations for one handle).
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n), xc(n), gc(n), rhs, upper_pull(n);
  bool done = false;
  int it = 0;
  for (; it < max_iterations && !done; ++it) {
    if (cancel.load(std::memory_order_relaxed)) return out;
    for (int j = 0; j < n; ++j) {
      const double z = x[j] - k * g[j];
      state[std::size_t(j)] = z <= 0.0 ? -1 : z >= 1.0 ? 1 : 0;
    }
    if (!seen.insert(hash_state(state)).second) break;  // a cycle: finish with the primal method
    I.clear();
    upper_pull.setZero();
    for (int j = 0; j < n; ++j) {
      if (state[std::size_t(j)] == 0) {
        I.push_back(j);
        continue;
      }
      x[j] = state[std::size_t(j)] < 0 ? 0.0 : 1.0;
      if (state[std::size_t(j)] > 0)
        for (Eigen::SparseMatrix<double>::InnerIterator e(O.full, j); e; ++e) upper_pull[e.row()] += e.value();
    }
    if (!I.empty()) {
      // A principal submatrix of a positive definite matrix is positive definite, and its
      // pivots in the shared order are no smaller than the full matrix's; on very fine meshes
      // (flower with every sample a vertex: 50,000 vertices) rounding can still cancel one to
      // ≤ 0. Such a factorization is still the system's LDLᵀ up to that rounding: it is kept
      // (pivots of either sign, only a zero one fails), and the stopping test below, on the
      // exact gradient, decides whether its solution is the optimum.
      if (!ldl.factor(O.upper, I) && !ldl.factor(O.upper, I, /*quasi_definite=*/true)) {
        out.error = "the reduced Hessian is singular";
        return out;
      }
      rhs.resize(Eigen::Index(I.size()));
      for (std::size_t q = 0; q < I.size(); ++q) rhs[Eigen::Index(q)] = -c[I[q]] - upper_pull[I[q]];
      ldl.solve(rhs.data());
      for (std::size_t q = 0; q < I.size(); ++q) x[I[q]] = rhs[Eigen::Index(q)];
    }
    g = O.full * x + c;
    for (int j : I) g[j] = 0.0;  // zero by construction, up to rounding
    xc = x.cwiseMax(0.0).cwiseMin(1.0);
    gc = O.full * xc + c;
    if (natural_residual(xc, gc, k) <= kStopResidual) done = true;
  }
  out.iterations = it;
  if (!done) {
    // Cycled or out of iterations: the primal active-set method from the clamped iterate.
    Eigen::VectorXd start(n);
    for (int q = 0; q < n; ++q) start[O.order[std::size_t(q)]] = x[q];
    int more = 0;
    Result<Eigen::VectorXd> primal = solve_bbw_primal_active_set(P, h, start, 200000, &more);
    if (!primal) {
      out.error = primal.error().message;
      return out;
    }
    out.x = *primal;
    out.iterations += more;
    out.fallback = true;
    return out;
  }
  out.x.resize(n);
  for (int q = 0; q < n; ++q) out.x[O.order[std::size_t(q)]] = xc[q];
  return out;
}

}  // namespace

Result<BbwSolution> solve_bbw(const BbwProblem& P, const BbwSolverOptions& options, const WeightsProgress& progress,
                              const Eigen::MatrixXd* initial) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = int(P.free.size()), m = P.handle_count;
  BbwSolution sol;
  sol.iterations.assign(std::size_t(m), 0);
  sol.fallback.assign(std::size_t(m), 0);
  Eigen::MatrixXd X(n, m);
  if (n > 0 && m == 1) {
    // One point handle: the constant 1 (Q 1 = 0 since L 1 = 0), exactly.
    X.setOnes();
    if (progress && (!progress(0, 1) || !progress(1, 1))) return Error{"cancelled"};
  } else if (n > 0) {
    const OrderedQp O = order_problem(P);
    // Starts, in the AMD order: the guess where there is one (a column without NaN), else the
    // unconstrained minimizer, all of them from one factorization of Q_ff.
    const bool sized = initial && initial->rows() == n && initial->cols() == m;
    Eigen::MatrixXd start(n, m);
    std::vector<int> unguessed;
    for (int h = 0; h < m; ++h) {
      if (sized && !initial->col(h).hasNaN()) {
        for (int q = 0; q < n; ++q) start(q, h) = std::clamp((*initial)(O.order[std::size_t(q)], h), 0.0, 1.0);
      } else {
        unguessed.push_back(h);
      }
    }
    if (!unguessed.empty()) {
      std::vector<int> all(static_cast<std::size_t>(n));
      for (int q = 0; q < n; ++q) all[std::size_t(q)] = q;
      PrincipalLdl full;
      if (!full.factor(O.upper, all)) return Error{"weights: the biharmonic Hessian is not positive definite"};
      for (int h : unguessed) {
        for (int q = 0; q < n; ++q) start(q, h) = -P.linear(O.order[std::size_t(q)], h);
        full.solve(start.col(h).data());
      }
    }
    sol.factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::mutex progress_mutex;
    std::atomic<bool> cancel{false};
    std::atomic<int> next{0}, done{0};
    if (progress && !progress(0, m)) return Error{"cancelled"};
    std::vector<HandleResult> results(static_cast<std::size_t>(m));
    // Handles differ in cost by an order of magnitude (their supports, their iterations): each
    // thread takes the next unsolved handle when it finishes one.
    ThreadPool pool(std::max(1, std::min(options.threads, m)));
    pool.parallel_for(pool.size(), [&](std::int64_t, std::int64_t) {
      for (int h = next++; h < m && !cancel.load(); h = next++) {
        results[std::size_t(h)] = solve_one(P, O, h, start.col(h), options.max_iterations, cancel);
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
      sol.fallback[h] = results[h].fallback ? 1 : 0;
    }
  }
  sol.W = assemble_weights(P, X);
  return sol;
}

}  // namespace dcshape
