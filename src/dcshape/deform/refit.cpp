#include "dcshape/deform/refit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace dcshape {

namespace {

void add_term(std::vector<std::pair<int, Complex>>& terms, int index, Complex coef) {
  for (auto& [i, c] : terms)
    if (i == index) {
      c += coef;
      return;
    }
  terms.emplace_back(index, coef);
}

}  // namespace

Result<RefitSystem> RefitSystem::build(const Document& rest, const Topology& topology, const SampleMap& samples,
                                       const RefitOptions& options, const std::vector<unsigned char>& fixed_paths) {
  RefitSystem r;
  if (!fixed_paths.empty() && fixed_paths.size() != rest.paths.size())
    return Error{"refit: " + std::to_string(fixed_paths.size()) + " fixed-path flags for " +
                 std::to_string(rest.paths.size()) + " paths"};
  if (Status s = r.lay_out(rest, samples, options); !s) return s.error();
  r.tabulate_bernstein();
  r.substitute(r.constraints(rest, topology, samples, options, fixed_paths));
  if (Status s = r.factor(); !s) return s.error();
  return r;
}

Status RefitSystem::lay_out(const Document& rest, const SampleMap& samples, const RefitOptions& options) {
  const int n = samples.intervals_per_segment;
  if (n < 3)
    return Error{"refit: " + std::to_string(n) + " samples per segment cannot determine a cubic (bind with at least 3)"};
  if (samples.segment_offset.size() != rest.paths.size())
    return Error{"refit: the binding has " + std::to_string(samples.segment_offset.size()) +
                 " paths, the document " + std::to_string(rest.paths.size())};
  n_ = n;
  sample_count_ = samples.size();
  path_base_.assign(rest.paths.size() + 1, 0);
  path_segments_.resize(rest.paths.size());
  for (std::size_t p = 0; p < rest.paths.size(); ++p) {
    const Path& path = rest.paths[p];
    const int m = path.segment_count();
    if (int(samples.segment_offset[p].size()) != m)
      return Error{"refit: path " + std::to_string(p) + " has " + std::to_string(m) + " segments, the binding " +
                   std::to_string(samples.segment_offset[p].size())};
    path_base_[p + 1] = path_base_[p] + (m > 0 ? int(path.points.size()) : 0);
    for (int s = 0; s < m; ++s) {
      Segment seg;
      seg.first_point = path_base_[p] + 3 * s;
      seg.first_sample = samples.segment_offset[p][std::size_t(s)];
      if (seg.first_sample < 0 || seg.first_sample + n >= sample_count_ + 1)
        return Error{"refit: the binding's sample layout does not match path " + std::to_string(p)};
      const double len = path.segment(s).arc_length(1e-6);
      seg.weight = std::max(std::isfinite(len) ? len : 0.0, options.min_segment_weight) / double(n + 1);
      path_segments_[p].push_back(int(segments_.size()));
      segments_.push_back(seg);
    }
  }
  stats_.points = point_count();
  return {};
}

void RefitSystem::tabulate_bernstein() {
  const int n = n_;
  bern_.resize(std::size_t(n + 1) * 4);
  for (int k = 0; k <= n; ++k) {
    const double t = double(k) / n, u = 1.0 - t;
    double* b = &bern_[std::size_t(k) * 4];
    b[0] = u * u * u;
    b[1] = 3 * u * u * t;
    b[2] = 3 * u * t * t;
    b[3] = t * t * t;
    for (int l = 0; l < 4; ++l)
      for (int mm = 0; mm < 4; ++mm) gram_[l][mm] += b[l] * b[mm];
  }
}

std::vector<int> held_points(const Document& rest, const Topology& topology, const std::vector<unsigned char>& fixed_paths) {
  std::vector<int> held;
  if (fixed_paths.empty()) return held;
  std::vector<int> base(rest.paths.size() + 1, 0);
  for (std::size_t p = 0; p < rest.paths.size(); ++p)
    base[p + 1] = base[p] + (rest.paths[p].segment_count() > 0 ? int(rest.paths[p].points.size()) : 0);
  auto fixed_path = [&](int p) { return fixed_paths[std::size_t(p)] != 0; };
  auto row = [&](const PathEnd& e, int from_end) {
    const Path& path = rest.paths[std::size_t(e.path)];
    return base[std::size_t(e.path)] + (e.at_end ? int(path.points.size()) - 1 - from_end : from_end);
  };
  for (std::size_t p = 0; p < rest.paths.size(); ++p)
    if (fixed_paths[p] && rest.paths[p].segment_count() > 0)
      for (int v = base[p]; v < base[p + 1]; ++v) held.push_back(v);
  for (const Junction& j : topology.junctions) {
    bool touches = false;
    for (const PathEnd& e : j.ends) touches |= fixed_path(e.path);
    if (!touches) continue;
    for (const PathEnd& e : j.ends)
      if (!fixed_path(e.path) && rest.paths[std::size_t(e.path)].segment_count() > 0) held.push_back(row(e, 0));
    for (auto [a, b] : j.smooth_pairs) {
      const PathEnd& ea = j.ends[std::size_t(a)];
      const PathEnd& eb = j.ends[std::size_t(b)];
      if (fixed_path(ea.path) == fixed_path(eb.path)) continue;
      const PathEnd& free_end = fixed_path(ea.path) ? eb : ea;
      if (rest.paths[std::size_t(free_end.path)].segment_count() > 0) held.push_back(row(free_end, 1));
    }
  }
  std::sort(held.begin(), held.end());
  held.erase(std::unique(held.begin(), held.end()), held.end());
  return held;
}

std::vector<RefitSystem::Definition> RefitSystem::constraints(const Document& rest, const Topology& topology,
                                                              const SampleMap& samples, const RefitOptions& options,
                                                              const std::vector<unsigned char>& fixed_paths) {
  const int N = point_count(), n = n_;
  std::vector<Definition> def(static_cast<std::size_t>(N));
  auto end_row = [&](const PathEnd& e) {
    const Path& path = rest.paths[std::size_t(e.path)];
    return point_index(e.path, e.at_end ? int(path.points.size()) - 1 : 0);
  };
  auto handle_row = [&](const PathEnd& e) {
    const Path& path = rest.paths[std::size_t(e.path)];
    return point_index(e.path, e.at_end ? int(path.points.size()) - 2 : 1);
  };
  auto end_sample = [&](const PathEnd& e) {
    const auto& offs = samples.segment_offset[std::size_t(e.path)];
    return e.at_end ? offs.back() + n : offs.front();
  };
  std::vector<Vec2> rest_points(static_cast<std::size_t>(N));
  for (std::size_t p = 0; p < rest.paths.size(); ++p)
    if (rest.paths[p].segment_count() > 0)
      for (std::size_t i = 0; i < rest.paths[p].points.size(); ++i)
        rest_points[std::size_t(point_index(int(p), int(i)))] = rest.paths[p].points[i];

  // Fixed points (a region of interest): every point of a fixed path; at a junction with a
  // fixed end, every end; in a smooth pair with a fixed end, the other end's handle. They are
  // eliminated with no terms, so nothing below may tie them again.
  std::vector<unsigned char> fixed(static_cast<std::size_t>(N), 0);
  auto is_fixed_path = [&](int p) { return !fixed_paths.empty() && fixed_paths[std::size_t(p)] != 0; };
  auto hold = [&](int v) {
    if (fixed[std::size_t(v)]) return;
    fixed[std::size_t(v)] = 1;
    def[std::size_t(v)].eliminated = true;
    fixed_rows_.emplace_back(v, rest_points[std::size_t(v)]);
  };
  for (int v : held_points(rest, topology, fixed_paths)) hold(v);

  // C0 at junctions: every end after the first is the first's point (plus their rest offset,
  // unless snapping). A junction with a fixed end is held above.
  for (const Junction& j : topology.junctions) {
    if (j.ends.size() < 2) continue;
    bool held = false;
    for (const PathEnd& e : j.ends) held |= is_fixed_path(e.path);
    if (held) continue;
    const PathEnd& first = j.ends[0];
    if (rest.paths[std::size_t(first.path)].segment_count() == 0) continue;
    const int rep = end_row(first);
    for (std::size_t k = 1; k < j.ends.size(); ++k) {
      const PathEnd& e = j.ends[k];
      if (rest.paths[std::size_t(e.path)].segment_count() == 0) continue;
      const int v = end_row(e);
      Definition& d = def[std::size_t(v)];
      d.eliminated = true;
      add_term(d.points, rep, 1.0);
      if (!options.snap && !(rest_points[std::size_t(v)] == rest_points[std::size_t(rep)])) {
        add_term(d.samples, end_sample(e), 1.0);
        add_term(d.samples, end_sample(first), -1.0);
      }
      ++stats_.c0_constraints;
    }
  }

  // h_e' − X[pe] = Q (X[hf] − X[pf]) with Q from the rest shape; eliminates he.
  auto tie = [&](int pe, int he, int pf, int hf) {
    const Complex ve = to_complex(rest_points[std::size_t(he)] - rest_points[std::size_t(pe)]);
    const Complex vf = to_complex(rest_points[std::size_t(hf)] - rest_points[std::size_t(pf)]);
    // A zero-length handle has no direction to keep parallel (the curve's tangent there comes
    // from the next control point): leave the pair free.
    if (std::abs(ve) == 0.0 || std::abs(vf) == 0.0) return;
    Complex q = ve / vf;
    if (options.snap) q = Complex(-std::abs(ve) / std::abs(vf), 0.0);
    if (fixed[std::size_t(he)]) return;  // held at rest (a region's border)
    if (q.imag() != 0.0) stats_.complex_coupling = true;
    Definition& d = def[std::size_t(he)];
    d.eliminated = true;
    add_term(d.points, pe, 1.0);
    add_term(d.points, hf, q);
    add_term(d.points, pf, -q);
    ++stats_.c1_constraints;
  };
  for (const Joint& jt : topology.joints) {
    if (!jt.smooth) continue;
    const int piv = point_index(jt.path, 3 * jt.index);
    tie(piv, piv - 1, piv, piv + 1);
  }
  for (const Junction& j : topology.junctions)
    for (auto [a, b] : j.smooth_pairs) {
      const PathEnd& ea = j.ends[std::size_t(a)];
      const PathEnd& eb = j.ends[std::size_t(b)];
      if (rest.paths[std::size_t(ea.path)].segment_count() == 0 || rest.paths[std::size_t(eb.path)].segment_count() == 0)
        continue;
      tie(end_row(ea), handle_row(ea), end_row(eb), handle_row(eb));
    }
  return def;
}

void RefitSystem::substitute(const std::vector<Definition>& def) {
  const int N = point_count();
  std::vector<int> free_index(std::size_t(N), -1);
  int nz = 0;
  for (int v = 0; v < N; ++v)
    if (!def[std::size_t(v)].eliminated) free_index[std::size_t(v)] = nz++;
  stats_.free_points = nz;
  std::vector<Eigen::Triplet<Complex>> tt, et;
  std::vector<unsigned char> is_fixed(std::size_t(N), 0);
  std::vector<Complex> fixed_at(std::size_t(N), 0.0);
  for (const auto& [v, p] : fixed_rows_) {
    is_fixed[std::size_t(v)] = 1;
    fixed_at[std::size_t(v)] = to_complex(p);
  }
  constant_.assign(fixed_rows_.empty() ? 0 : std::size_t(N), 0.0);
  Complex constant = 0.0;
  // Expands point v into free variables, samples and the rest positions of held points
  // (definitions refer to at most two levels).
  std::function<void(int, Complex, int)> expand = [&](int v, Complex coef, int depth) {
    if (free_index[std::size_t(v)] >= 0) {
      tt.emplace_back(-1, free_index[std::size_t(v)], coef);
      return;
    }
    if (is_fixed[std::size_t(v)]) {
      constant += coef * fixed_at[std::size_t(v)];
      return;
    }
    const Definition& d = def[std::size_t(v)];
    for (auto [s, c] : d.samples) et.emplace_back(-1, s, coef * c);
    if (depth > 4) return;  // cannot happen: each handle and each end is tied once
    for (auto [u, c] : d.points) expand(u, coef * c, depth + 1);
  };
  for (int v = 0; v < N; ++v) {
    const std::size_t t0 = tt.size(), e0 = et.size();
    constant = 0.0;
    expand(v, 1.0, 0);
    if (!constant_.empty()) constant_[std::size_t(v)] = constant;
    for (std::size_t k = t0; k < tt.size(); ++k) tt[k] = Eigen::Triplet<Complex>(v, tt[k].col(), tt[k].value());
    for (std::size_t k = e0; k < et.size(); ++k) et[k] = Eigen::Triplet<Complex>(v, et[k].col(), et[k].value());
  }
  T_.resize(N, nz);
  T_.setFromTriplets(tt.begin(), tt.end());
  E_.resize(N, sample_count_);
  E_.setFromTriplets(et.begin(), et.end());
  Eigen::SparseMatrix<Complex, Eigen::RowMajor> Er = E_;
  for (int v = 0; v < N; ++v)
    if (Er.outerIndexPtr()[v + 1] > Er.outerIndexPtr()[v]) e_rows_.push_back(v);
}

Status RefitSystem::factor() {
  const int N = point_count();
  std::vector<Eigen::Triplet<Complex>> ht;
  ht.reserve(segments_.size() * 16);
  for (const Segment& s : segments_)
    for (int l = 0; l < 4; ++l)
      for (int mm = 0; mm < 4; ++mm) ht.emplace_back(s.first_point + l, s.first_point + mm, s.weight * gram_[l][mm]);
  SpC H(N, N);
  H.setFromTriplets(ht.begin(), ht.end());
  const auto t0 = std::chrono::steady_clock::now();
  SpC L = SpC(T_.adjoint()) * H * T_;
  solver_ = std::make_unique<Eigen::SimplicialLDLT<SpC>>();
  solver_->compute(L);
  stats_.factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (solver_->info() != Eigen::Success) return Error{"refit: the least-squares system could not be factored"};
  if (stats_.free_points > 0) {
    const auto D = solver_->vectorD();
    double dmax = 0, dmin = INFINITY;
    for (int i = 0; i < D.size(); ++i) {
      const double a = std::abs(D[i]);
      if (!std::isfinite(a)) return Error{"refit: the least-squares system is not finite (NaN in the document?)"};
      dmax = std::max(dmax, a);
      dmin = std::min(dmin, a);
    }
    if (!(dmin > 1e-14 * dmax)) return Error{"refit: the least-squares system is singular"};
  }
  return {};
}

Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> RefitSystem::map_columns(
    int C, const SampleRowFn& row, ThreadPool* pool) const {
  return fit_columns(C, row, pool, false);
}

Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> RefitSystem::fit_columns(
    int C, const SampleRowFn& row, ThreadPool* pool, bool with_constant) const {
  using RowMat = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const int N = point_count();
  RowMat Y = RowMat::Zero(N, C);
  // Y = Aᵀ W M, path by path (paths own disjoint rows).
  auto paths = [&](std::int64_t b, std::int64_t e) {
    SparseRow entries;
    for (std::int64_t p = b; p < e; ++p)
      for (int j : path_segments_[std::size_t(p)]) {
        const Segment& seg = segments_[std::size_t(j)];
        Complex* y = Y.data() + std::size_t(seg.first_point) * std::size_t(C);
        for (int k = 0; k <= n_; ++k) {
          entries.clear();
          row(seg.first_sample + k, entries);
          const double* bk = &bern_[std::size_t(k) * 4];
          for (auto [c, val] : entries) {
            const Complex wv = seg.weight * val;
            for (int l = 0; l < 4; ++l) y[std::size_t(l) * C + c] += bk[l] * wv;
          }
        }
      }
  };
  const std::int64_t np = std::int64_t(path_segments_.size());
  if (pool)
    pool->parallel_for(np, paths, 64);
  else
    paths(0, np);

  // Q = E M (the eliminated points' sample terms), then Y −= H Q.
  RowMat Q = RowMat::Zero(N, C);
  std::vector<unsigned char> has_q(std::size_t(N), 0);
  {
    const Eigen::SparseMatrix<Complex, Eigen::RowMajor> Er = E_;
    SparseRow entries;
    for (int v : e_rows_) {
      has_q[std::size_t(v)] = 1;
      for (Eigen::SparseMatrix<Complex, Eigen::RowMajor>::InnerIterator it(Er, v); it; ++it) {
        entries.clear();
        row(int(it.col()), entries);
        for (auto [c, val] : entries) Q(v, c) += it.value() * val;
      }
    }
  }
  // The held points' rest positions, for the affine fit (solve), in every column.
  if (with_constant && !constant_.empty())
    for (int v = 0; v < N; ++v)
      if (constant_[std::size_t(v)] != Complex(0.0)) {
        has_q[std::size_t(v)] = 1;
        for (int c = 0; c < C; ++c) Q(v, c) += constant_[std::size_t(v)];
      }
  if (!e_rows_.empty() || (with_constant && !constant_.empty()))
    for (const Segment& seg : segments_) {
      const int v0 = seg.first_point;
      if (!(has_q[v0] | has_q[v0 + 1] | has_q[v0 + 2] | has_q[v0 + 3])) continue;
      for (int l = 0; l < 4; ++l)
        for (int mm = 0; mm < 4; ++mm)
          if (has_q[std::size_t(v0 + mm)]) Y.row(v0 + l) -= (seg.weight * gram_[l][mm]) * Q.row(v0 + mm);
    }

  const Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic> R = T_.adjoint() * Y;
  const Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic> Z = solver_->solve(R);
  RowMat G = T_ * Z;
  G += Q;
  return G;
}

std::vector<Vec2> RefitSystem::solve(const std::vector<Vec2>& deformed, ThreadPool* pool) const {
  const auto G = fit_columns(
      1, [&](int s, SparseRow& row) { row.emplace_back(0, to_complex(deformed[std::size_t(s)])); }, pool, true);
  std::vector<Vec2> X(static_cast<std::size_t>(point_count()));
  for (int v = 0; v < point_count(); ++v) X[std::size_t(v)] = to_vec2(G(v, 0));
  return X;
}

double refit_error(const Document& deformed, const SampleMap& samples, const std::vector<Vec2>& deformed_samples,
                   std::vector<double>* per_segment, ThreadPool* pool) {
  struct Job {
    int path, segment;
  };
  std::vector<Job> jobs;
  for (std::size_t p = 0; p < deformed.paths.size(); ++p)
    for (int s = 0; s < deformed.paths[p].segment_count(); ++s) jobs.push_back({int(p), s});
  std::vector<double> err(jobs.size(), 0.0);
  const int n = samples.intervals_per_segment;
  auto body = [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i) {
      const Cubic c = deformed.paths[std::size_t(jobs[i].path)].segment(jobs[i].segment);
      const int first = samples.index(jobs[i].path, jobs[i].segment, 0);
      double worst = 0;
      for (int k = 0; k <= n; ++k) worst = std::max(worst, closest_point(c, deformed_samples[std::size_t(first + k)]).distance);
      err[std::size_t(i)] = worst;
    }
  };
  if (pool)
    pool->parallel_for(std::int64_t(jobs.size()), body, 16);
  else
    body(0, std::int64_t(jobs.size()));
  double worst = 0;
  for (double e : err) worst = std::max(worst, e);
  if (per_segment) *per_segment = std::move(err);
  return worst;
}

}  // namespace dcshape
