#include "dcshape/weights/bbw.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <string>

namespace dcshape {

Eigen::SparseMatrix<double> cotangent_laplacian(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(std::size_t(F.rows()) * 12);
  for (int f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      // Edge (a, b) opposite vertex o: weight ½ cot(angle at o).
      const int o = F(f, c), a = F(f, (c + 1) % 3), b = F(f, (c + 2) % 3);
      const Eigen::Vector2d u = V.row(a) - V.row(o), v = V.row(b) - V.row(o);
      const double cr = std::abs(u.x() * v.y() - u.y() * v.x());
      const double w = 0.5 * u.dot(v) / cr;
      t.emplace_back(a, b, -w);
      t.emplace_back(b, a, -w);
      t.emplace_back(a, a, w);
      t.emplace_back(b, b, w);
    }
  }
  Eigen::SparseMatrix<double> L(V.rows(), V.rows());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::VectorXd lumped_mass(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(V.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d u = V.row(F(f, 1)) - V.row(F(f, 0)), v = V.row(F(f, 2)) - V.row(F(f, 0));
    const double area = 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
    for (int c = 0; c < 3; ++c) m[F(f, c)] += area / 3.0;
  }
  return m;
}

namespace {

// L diag(d) L for a symmetric sparse L (compressed columns, sorted): Gustavson's column-by-column
// product with a dense accumulator, rows sorted. Eigen's generic product took 0.16 s for a
// 32,000-vertex mesh, this 0.01 s.
Eigen::SparseMatrix<double> symmetric_triple_product(const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& d) {
  const int n = int(L.cols());
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0), inner, mark(static_cast<std::size_t>(n), -1);
  std::vector<double> value, acc(static_cast<std::size_t>(n), 0.0);
  inner.reserve(std::size_t(L.nonZeros()) * 3);
  value.reserve(std::size_t(L.nonZeros()) * 3);
  std::vector<int> rows;
  for (int j = 0; j < n; ++j) {
    rows.clear();
    for (Eigen::SparseMatrix<double>::InnerIterator kj(L, j); kj; ++kj) {
      const int k = kj.row();
      const double s = d[k] * kj.value();  // (D L)(k, j)
      for (Eigen::SparseMatrix<double>::InnerIterator ik(L, k); ik; ++ik) {  // L(:, k) = L(k, :)
        const int i = ik.row();
        if (mark[std::size_t(i)] != j) {
          mark[std::size_t(i)] = j;
          acc[std::size_t(i)] = 0.0;
          rows.push_back(i);
        }
        acc[std::size_t(i)] += ik.value() * s;
      }
    }
    std::sort(rows.begin(), rows.end());
    for (int i : rows) {
      inner.push_back(i);
      value.push_back(acc[std::size_t(i)]);
    }
    outer[std::size_t(j) + 1] = int(inner.size());
  }
  return Eigen::Map<const Eigen::SparseMatrix<double>>(n, n, Eigen::Index(inner.size()), outer.data(), inner.data(),
                                                       value.data());
}

}  // namespace

Result<BbwProblem> make_bbw_problem(const BindMesh& mesh) {
  const int nv = int(mesh.V.rows());
  const int m = int(mesh.handle_vertex.size());
  if (mesh.F.rows() == 0 || m == 0) return Error{"weights: the mesh has no triangles or no handles"};
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector2d u = mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0));
    const Eigen::Vector2d v = mesh.V.row(mesh.F(f, 2)) - mesh.V.row(mesh.F(f, 0));
    if (!(std::abs(u.x() * v.y() - u.y() * v.x()) > 0))
      return Error{"weights: triangle " + std::to_string(f) + " is degenerate"};
  }
  // Anchors (a region's fixed neighbours): 0 for every handle, and one more weight function,
  // 1 there and 0 at the handles: the rows' share that no handle moves.
  bool anchors = false;
  for (VertexKind k : mesh.kind) anchors |= k == VertexKind::kAnchor;
  BbwProblem P;
  P.vertex_count = nv;
  P.handle_count = m + (anchors ? 1 : 0);
  P.anchored = anchors;
  const Eigen::SparseMatrix<double> L = cotangent_laplacian(mesh.V, mesh.F);
  const Eigen::VectorXd mass = lumped_mass(mesh.V, mesh.F);
  const Eigen::SparseMatrix<double> Q = symmetric_triple_product(L, mass.cwiseInverse());

  // Fixed values: δ at handle vertices, linear interpolation along cage edges.
  std::vector<int> slot(static_cast<std::size_t>(nv), -1);  // ≥ 0: row of fixed_values; else −2 − free index
  std::vector<std::vector<std::pair<int, double>>> values(static_cast<std::size_t>(nv));
  const int nc = mesh.domain.is_cage ? int(mesh.domain.boundary.size()) : 0;
  for (int v = 0; v < nv; ++v)
    if (!mesh.cage_edge.empty() && mesh.cage_edge[v] >= 0) {
      const int e = mesh.cage_edge[v];
      const double t = mesh.cage_t[v];
      values[v] = {{e, 1.0 - t}, {(e + 1) % nc, t}};
    }
  if (anchors)
    for (int v = 0; v < nv; ++v)
      if (mesh.kind[std::size_t(v)] == VertexKind::kAnchor) values[std::size_t(v)] = {{m, 1.0}};
  for (int i = 0; i < m; ++i) values[mesh.handle_vertex[i]] = {{i, 1.0}};
  for (int v = 0; v < nv; ++v) {
    if (!values[v].empty()) {
      slot[v] = int(P.fixed.size());
      P.fixed.push_back(v);
    } else {
      slot[v] = -2 - int(P.free.size());
      P.free.push_back(v);
    }
  }
  P.fixed_values = Eigen::MatrixXd::Zero(Eigen::Index(P.fixed.size()), P.handle_count);
  for (std::size_t k = 0; k < P.fixed.size(); ++k)
    for (const auto& [h, w] : values[P.fixed[k]]) P.fixed_values(Eigen::Index(k), h) += w;

  // Q_ff column by column (free indices increase with vertex indices, so rows stay sorted);
  // the coupling to fixed vertices goes straight into the linear terms.
  const int nf = int(P.free.size());
  std::vector<int> outer(static_cast<std::size_t>(nf) + 1, 0);
  std::vector<int> inner;
  std::vector<double> value;
  inner.reserve(std::size_t(Q.nonZeros()));
  value.reserve(std::size_t(Q.nonZeros()));
  P.linear = Eigen::MatrixXd::Zero(nf, P.handle_count);
  for (int k = 0; k < nf; ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(Q, P.free[std::size_t(k)]); it; ++it) {
      const int r = slot[it.row()];
      if (r < 0) {
        inner.push_back(-2 - r);
        value.push_back(it.value());
      } else {
        // Q is symmetric: entry (fixed r, free k) is entry (free k, fixed r) of Q_fb.
        P.linear.row(k) += it.value() * P.fixed_values.row(r);
      }
    }
    outer[std::size_t(k) + 1] = int(inner.size());
  }
  P.Q_ff = Eigen::Map<const Eigen::SparseMatrix<double>>(nf, nf, Eigen::Index(inner.size()), outer.data(), inner.data(),
                                                          value.data());
  P.scale = nf > 0 ? P.Q_ff.diagonal().maxCoeff() : 1.0;
  if (!(P.scale > 0)) P.scale = 1.0;
  return P;
}

Eigen::MatrixXd assemble_weights(const BbwProblem& P, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd W(P.vertex_count, P.handle_count);
  for (std::size_t k = 0; k < P.free.size(); ++k) W.row(P.free[k]) = x.row(Eigen::Index(k));
  for (std::size_t k = 0; k < P.fixed.size(); ++k) W.row(P.fixed[k]) = P.fixed_values.row(Eigen::Index(k));
  return W;
}

KktReport kkt_residual(const BbwProblem& P, const Eigen::MatrixXd& W) {
  KktReport r;
  const int nf = int(P.free.size());
  Eigen::MatrixXd x(nf, P.handle_count);
  for (int k = 0; k < nf; ++k) x.row(k) = W.row(P.free[k]);
  for (std::size_t k = 0; k < P.fixed.size(); ++k)
    r.feasibility = std::max(r.feasibility, (W.row(P.fixed[k]) - P.fixed_values.row(Eigen::Index(k))).cwiseAbs().maxCoeff());
  const Eigen::MatrixXd g = (P.Q_ff * x + P.linear) / P.scale;
  for (int i = 0; i < P.handle_count; ++i)
    for (int k = 0; k < nf; ++k) {
      const double xv = x(k, i), gv = g(k, i);
      r.feasibility = std::max({r.feasibility, -xv, xv - 1.0});
      const double gp = std::max(gv, 0.0), gm = std::max(-gv, 0.0);
      if (xv > 1e-9 && xv < 1 - 1e-9) r.stationarity = std::max(r.stationarity, std::abs(gv));
      else if (xv <= 1e-9) r.stationarity = std::max(r.stationarity, gm);
      else r.stationarity = std::max(r.stationarity, gp);
      r.complementarity = std::max(r.complementarity, gp * std::abs(xv) + gm * std::abs(1.0 - xv));
      r.natural = std::max(r.natural, std::abs(xv - std::clamp(xv - gv, 0.0, 1.0)));
    }
  return r;
}

namespace {

// Columns/rows `idx` of a symmetric matrix.
Eigen::SparseMatrix<double> principal_submatrix(const Eigen::SparseMatrix<double>& A, const std::vector<int>& idx,
                                                std::vector<int>& where) {
  where.assign(std::size_t(A.rows()), -1);
  for (std::size_t k = 0; k < idx.size(); ++k) where[idx[k]] = int(k);
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t k = 0; k < idx.size(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, idx[k]); it; ++it)
      if (where[it.row()] >= 0) t.emplace_back(where[it.row()], int(k), it.value());
  Eigen::SparseMatrix<double> S(Eigen::Index(idx.size()), Eigen::Index(idx.size()));
  S.setFromTriplets(t.begin(), t.end());
  return S;
}

}  // namespace

Result<Eigen::VectorXd> solve_bbw_primal_active_set(const BbwProblem& P, int h, Eigen::VectorXd x,
                                                    int max_iterations, int* iterations) {
  const int nf = int(P.free.size());
  const double s = P.scale;
  const Eigen::VectorXd c = P.linear.col(h);
  x = x.cwiseMax(0.0).cwiseMin(1.0);
  // state: 0 free, −1 at lower bound (in the working set), +1 at upper bound.
  std::vector<int> state(static_cast<std::size_t>(nf), 0);
  for (int j = 0; j < nf; ++j) state[j] = x[j] == 0.0 ? -1 : x[j] == 1.0 ? 1 : 0;
  for (int it = 0;; ++it) {
    if (it >= max_iterations)
      return Error{"weights (primal active set): handle " + std::to_string(h) + ": no convergence in " +
                   std::to_string(max_iterations) + " iterations"};
    if (iterations) *iterations = it + 1;
    std::vector<int> F;
    for (int j = 0; j < nf; ++j)
      if (state[j] == 0) F.push_back(j);
    Eigen::VectorXd xw = x;
    for (int j : F) xw[j] = 0.0;
    const Eigen::VectorXd rhs_full = -(c + P.Q_ff * xw);
    Eigen::VectorXd xf(Eigen::Index(F.size()));
    if (!F.empty()) {
      std::vector<int> where;
      const Eigen::SparseMatrix<double> QFF = principal_submatrix(P.Q_ff, F, where);
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(QFF);
      Eigen::VectorXd rhs(Eigen::Index(F.size()));
      for (std::size_t k = 0; k < F.size(); ++k) rhs[Eigen::Index(k)] = rhs_full[F[k]];
      xf = ldlt.solve(rhs);
    }
    // Step p = xf − x on F.
    double pmax = 0.0;
    for (std::size_t k = 0; k < F.size(); ++k) pmax = std::max(pmax, std::abs(xf[Eigen::Index(k)] - x[F[k]]));
    if (pmax <= 1e-13) {
      for (std::size_t k = 0; k < F.size(); ++k) x[F[k]] = xf[Eigen::Index(k)];
      const Eigen::VectorXd g = (P.Q_ff * x + c) / s;
      int worst = -1;
      double worst_l = -1e-13;
      for (int j = 0; j < nf; ++j) {
        const double lambda = state[j] < 0 ? g[j] : state[j] > 0 ? -g[j] : 0.0;
        if (lambda < worst_l) {
          worst_l = lambda;
          worst = j;
        }
      }
      if (worst < 0) break;
      state[worst] = 0;
      continue;
    }
    double alpha = 1.0;
    int block = -1;
    bool block_lower = true;
    for (std::size_t k = 0; k < F.size(); ++k) {
      const int j = F[k];
      const double p = xf[Eigen::Index(k)] - x[j];
      double a = 2.0;
      if (p < 0) a = (0.0 - x[j]) / p;
      else if (p > 0) a = (1.0 - x[j]) / p;
      if (a < alpha) {
        alpha = a;
        block = j;
        block_lower = p < 0;
      }
    }
    for (std::size_t k = 0; k < F.size(); ++k) {
      const int j = F[k];
      x[j] = std::clamp(x[j] + alpha * (xf[Eigen::Index(k)] - x[j]), 0.0, 1.0);
    }
    if (block >= 0) {
      state[block] = block_lower ? -1 : 1;
      x[block] = state[block] < 0 ? 0.0 : 1.0;
    }
  }
  return x;
}

Result<Eigen::MatrixXd> solve_bbw_reference(const BbwProblem& P, int max_iterations) {
  const int nf = int(P.free.size());
  Eigen::MatrixXd X(nf, P.handle_count);
  if (nf == 0) return assemble_weights(P, X);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> full(P.Q_ff);
  if (full.info() != Eigen::Success) return Error{"weights (reference): the Hessian is not positive definite"};
  for (int h = 0; h < P.handle_count; ++h) {
    const Eigen::VectorXd start = -full.solve(Eigen::VectorXd(P.linear.col(h)));
    Result<Eigen::VectorXd> x = solve_bbw_primal_active_set(P, h, start, max_iterations, nullptr);
    if (!x) return x.error();
    X.col(h) = *x;
  }
  return assemble_weights(P, X);
}

double normalize_rows(Eigen::MatrixXd& W) {
  double dev = 0.0;
  for (int r = 0; r < W.rows(); ++r) {
    const double s = W.row(r).sum();
    dev = std::max(dev, std::abs(s - 1.0));
    if (s > 0) W.row(r) /= s;
  }
  return dev;
}

}  // namespace dcshape
