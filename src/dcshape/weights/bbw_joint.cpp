#include "dcshape/weights/bbw_joint.h"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_set>

#include "dcshape/weights/sparse_ldl.h"

namespace dcshape {

namespace {

// Euclidean projection of y onto the simplex {y ≥ 0, Σ y = 1} (sort-based; Held, Wolfe &
// Crowder 1974), in place.
void project_to_simplex(std::vector<double>& y, std::vector<double>& sorted) {
  sorted = y;
  std::sort(sorted.begin(), sorted.end(), std::greater<double>());
  double sum = 0.0, theta = 0.0;
  for (std::size_t j = 0; j < sorted.size(); ++j) {
    sum += sorted[j];
    const double t = (sum - 1.0) / double(j + 1);
    if (sorted[j] - t > 0.0) theta = t;
  }
  for (double& v : y) v = std::max(0.0, v - theta);
}

// The natural residual of free rows X (#free by #handles) and their gradient G.
double simplex_natural_residual(const Eigen::MatrixXd& X, const Eigen::MatrixXd& G, double k) {
  const int m = int(X.cols());
  std::vector<double> y(static_cast<std::size_t>(m)), scratch;
  double r = 0.0;
  for (Eigen::Index v = 0; v < X.rows(); ++v) {
    for (int i = 0; i < m; ++i) y[std::size_t(i)] = X(v, i) - k * G(v, i);
    project_to_simplex(y, scratch);
    for (int i = 0; i < m; ++i) r = std::max(r, std::abs(X(v, i) - y[std::size_t(i)]));
  }
  return r;
}

// Rows clamped at 0 and scaled to sum to one.
Eigen::MatrixXd onto_simplex_rows(const Eigen::MatrixXd& X) {
  Eigen::MatrixXd Y = X.cwiseMax(0.0);
  for (Eigen::Index v = 0; v < Y.rows(); ++v) {
    const double s = Y.row(v).sum();
    if (s > 0) Y.row(v) /= s;
  }
  return Y;
}

}  // namespace

KktReport kkt_residual_joint(const BbwProblem& P, const Eigen::MatrixXd& W) {
  KktReport r;
  const int nf = int(P.free.size()), m = P.handle_count;
  Eigen::MatrixXd X(nf, m);
  for (int k = 0; k < nf; ++k) X.row(k) = W.row(P.free[std::size_t(k)]);
  for (std::size_t k = 0; k < P.fixed.size(); ++k)
    r.feasibility =
        std::max(r.feasibility, (W.row(P.fixed[k]) - P.fixed_values.row(Eigen::Index(k))).cwiseAbs().maxCoeff());
  for (int k = 0; k < nf; ++k)
    r.feasibility = std::max({r.feasibility, -X.row(k).minCoeff(), std::abs(X.row(k).sum() - 1.0)});
  const Eigen::MatrixXd G = P.Q_ff * X + P.linear;
  r.natural = simplex_natural_residual(X, G, 1.0 / P.scale);
  return r;
}

Result<BbwSolution> solve_bbw_joint(const BbwProblem& P, const Eigen::MatrixXd& start,
                                    const WeightsProgress& progress, int max_iterations) {
  const int n = int(P.free.size()), m = P.handle_count;
  const double k = 1.0 / P.scale, delta = 1e-8 * P.scale;
  BbwSolution sol;
  sol.iterations.assign(std::size_t(m), 0);
  sol.fallback.assign(std::size_t(m), 0);
  Eigen::MatrixXd X(n, m);
  for (int v = 0; v < n; ++v) X.row(v) = start.row(P.free[std::size_t(v)]);
  X = onto_simplex_rows(X);

  // held[v·m + i]: w_i(v) held at 0. At least one handle of each vertex stays free.
  std::vector<char> held(std::size_t(n) * std::size_t(m), 0);
  for (int v = 0; v < n; ++v) {
    int best = 0;
    for (int i = 0; i < m; ++i) {
      held[std::size_t(v) * m + i] = X(v, i) <= 0.0;
      if (X(v, i) > X(v, best)) best = i;
    }
    held[std::size_t(v) * m + best] = 0;
  }
  std::unordered_set<std::size_t> seen;
  std::vector<int> index(std::size_t(n) * std::size_t(m), -1), vertex_of, handle_of;
  PrincipalLdl ldl;
  bool converged = false;
  int it = 0;
  for (; it < max_iterations; ++it) {
    if (progress && !progress(0, m)) return Error{"cancelled"};
    if (!seen.insert(std::hash<std::string_view>{}(std::string_view(held.data(), held.size()))).second)
      return Error{"weights (partition of unity): the active-set method cycled after " + std::to_string(it) +
                   " iterations; bind without --partition-of-unity joint"};
    // Unknowns: the free w_i(v) (numbered vertex by vertex), then λ(v).
    vertex_of.clear();
    handle_of.clear();
    for (int v = 0; v < n; ++v)
      for (int i = 0; i < m; ++i) {
        const std::size_t a = std::size_t(v) * m + i;
        index[a] = held[a] ? -1 : int(vertex_of.size());
        if (!held[a]) {
          vertex_of.push_back(v);
          handle_of.push_back(i);
        }
      }
    const int nx = int(vertex_of.size()), nk = nx + n;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(std::size_t(P.Q_ff.nonZeros()) * 3 + std::size_t(nx) * 2 + std::size_t(n));
    for (int u = 0; u < n; ++u)
      for (Eigen::SparseMatrix<double>::InnerIterator e(P.Q_ff, u); e; ++e)
        for (int i = 0; i < m; ++i) {
          const int a = index[std::size_t(e.row()) * m + i], b = index[std::size_t(u) * m + i];
          if (a >= 0 && b >= 0) t.emplace_back(a, b, e.value());
        }
    for (int q = 0; q < nx; ++q) {
      t.emplace_back(q, nx + vertex_of[std::size_t(q)], 1.0);
      t.emplace_back(nx + vertex_of[std::size_t(q)], q, 1.0);
    }
    Eigen::SparseMatrix<double> K0(nk, nk);
    K0.setFromTriplets(t.begin(), t.end());
    Eigen::SparseMatrix<double> K = K0;
    for (int v = 0; v < n; ++v) K.coeffRef(nx + v, nx + v) = -delta;
    Eigen::VectorXd rhs(nk);
    for (int q = 0; q < nx; ++q) rhs[q] = -P.linear(vertex_of[std::size_t(q)], handle_of[std::size_t(q)]);
    rhs.tail(n).setOnes();

    // LDLᵀ in an AMD order of K.
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
    amd(K, perm);
    std::vector<int> rank(static_cast<std::size_t>(nk));
    for (int q = 0; q < nk; ++q) rank[std::size_t(perm.indices()[q])] = q;
    std::vector<Eigen::Triplet<double>> tp;
    tp.reserve(std::size_t(K.nonZeros()));
    for (int c = 0; c < nk; ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator e(K, c); e; ++e)
        tp.emplace_back(rank[std::size_t(e.row())], rank[std::size_t(c)], e.value());
    Eigen::SparseMatrix<double> Kp(nk, nk);
    Kp.setFromTriplets(tp.begin(), tp.end());
    std::vector<int> all(static_cast<std::size_t>(nk));
    for (int q = 0; q < nk; ++q) all[std::size_t(q)] = q;
    if (!ldl.factor(upper_triangle(Kp), all, true))
      return Error{"weights (partition of unity): the KKT system is singular"};
    auto solve = [&](const Eigen::VectorXd& r) {
      Eigen::VectorXd b(nk), out(nk);
      for (int q = 0; q < nk; ++q) b[rank[std::size_t(q)]] = r[q];
      ldl.solve(b.data());
      for (int q = 0; q < nk; ++q) out[q] = b[rank[std::size_t(q)]];
      return out;
    };
    Eigen::VectorXd s = solve(rhs);
    for (int r = 0; r < 3; ++r) s += solve(rhs - K0 * s);  // δ's perturbation refined away

    X.setZero();
    for (int q = 0; q < nx; ++q) X(vertex_of[std::size_t(q)], handle_of[std::size_t(q)]) = s[q];
    const Eigen::MatrixXd G = P.Q_ff * X + P.linear;
    // New held set: a free w_i(v) ≤ 0 is held; a held one whose multiplier μ is negative is
    // released (ties stay held, as in the per-handle method).
    bool changed = false;
    for (int v = 0; v < n; ++v) {
      const double lambda = s[nx + v];
      int keep = 0;
      double best = -1e300;
      bool any_free = false;
      for (int i = 0; i < m; ++i) {
        const std::size_t a = std::size_t(v) * m + i;
        const double z = held[a] ? -k * (G(v, i) + lambda) : X(v, i);
        const char h = z <= 0.0;
        changed |= h != held[a];
        held[a] = h;
        any_free |= !h;
        if (z > best) {
          best = z;
          keep = i;
        }
      }
      if (!any_free) held[std::size_t(v) * m + keep] = 0;
    }
    const Eigen::MatrixXd Y = onto_simplex_rows(X);
    if (!changed || simplex_natural_residual(Y, P.Q_ff * Y + P.linear, k) <= 1e-11) {
      X = Y;
      converged = true;
      ++it;
      break;
    }
  }
  if (!converged)
    return Error{"weights (partition of unity): no convergence in " + std::to_string(max_iterations) + " iterations"};
  sol.iterations.assign(std::size_t(m), it);
  sol.W = assemble_weights(P, X);
  if (progress && !progress(m, m)) return Error{"cancelled"};
  return sol;
}

}  // namespace dcshape
