#include "dcshape/deform/deformer.h"

#include <chrono>
#include <cmath>
#include <string>

namespace dcshape {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

bool finite(Complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

// X_v = X_rest,v + Σ_blocks ga (a − 1) + gc c + gb b, for rows [b, e).
template <bool kUseA, bool kUseC>
void apply_rows(std::int64_t b, std::int64_t e, const std::int64_t* row, const int* handle, const Complex* ga,
                const Complex* gc, const Complex* gb, const Complex* da, const Complex* tc, const Complex* tb,
                const Vec2* rest, Vec2* out) {
  for (std::int64_t v = b; v < e; ++v) {
    double x = 0, y = 0;
    for (std::int64_t k = row[v]; k < row[v + 1]; ++k) {
      const int i = handle[k];
      Complex s = gb[k] * tb[i];
      if constexpr (kUseA) s += ga[k] * da[i];
      if constexpr (kUseC) s += gc[k] * tc[i];
      x += s.real();
      y += s.imag();
    }
    out[v] = Vec2{rest[v].x + x, rest[v].y + y};
  }
}

}  // namespace

Status check_transforms(const std::vector<Affine2>& transforms, int count, const std::string& name) {
  if (int(transforms.size()) != count)
    return Error{name + ": " + std::to_string(transforms.size()) + " transforms for " + std::to_string(count) + " handles"};
  for (std::size_t i = 0; i < transforms.size(); ++i) {
    const Affine2& t = transforms[i];
    if (!finite(t.a) || !finite(t.b) || !finite(t.c))
      return Error{name + ": handle " + std::to_string(i) + ": the transform is not finite"};
  }
  return {};
}

Result<Deformer> Deformer::build(const Document& rest, std::shared_ptr<const Binding> binding,
                                 const DeformOptions& options, ThreadPool* pool) {
  if (!binding) return Error{"deform: no binding"};
  const Binding& b = *binding;
  const SampleMap& sm = b.samples;
  if (sm.segment_offset.size() != rest.paths.size())
    return Error{"deform: the binding was made for another document (" + std::to_string(sm.segment_offset.size()) +
                 " paths, the document has " + std::to_string(rest.paths.size()) + ")"};
  for (std::size_t p = 0; p < rest.paths.size(); ++p)
    if (int(sm.segment_offset[p].size()) != rest.paths[p].segment_count())
      return Error{"deform: the binding was made for another document (path " + std::to_string(p) + ")"};
  if (b.sample_weights.rows() != sm.size()) return Error{"deform: the binding's sample weights are incomplete"};

  Deformer d;
  d.rest_ = rest;
  d.binding_ = binding;
  d.handles_ = b.handle_count();
  d.options_ = options;
  const int H = d.handles_;
  for (const Path& p : rest.paths)
    if (p.segment_count() > 0)
      for (Vec2 q : p.points) d.rest_points_.push_back(q);
  const int N = int(d.rest_points_.size());
  d.stats_.points = N;
  d.stats_.at_control_points = b.options.mesh.at_control_points;

  using RowMat = Eigen::Matrix<Complex, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMat G;
  const auto& W = b.sample_weights;
  // Row s of the sample matrix: w_i p, w_i p̄, w_i for every handle i with w_i ≠ 0.
  auto sample_row = [&](int s, SparseRow& row) {
    const Complex p = to_complex(sm.position[std::size_t(s)]);
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(W, s); it; ++it) {
      const int i = int(it.col());
      const double w = it.value();
      row.emplace_back(3 * i, w * p);
      row.emplace_back(3 * i + 1, w * std::conj(p));
      row.emplace_back(3 * i + 2, Complex(w, 0.0));
    }
  };
  // A region of interest: the other paths, and the region's ends that meet them, stay at rest.
  const std::vector<unsigned char> fixed = b.fixed_paths();
  const auto t0 = std::chrono::steady_clock::now();
  if (b.options.mesh.at_control_points) {
    // The samples are the control points themselves: skin them, no refit.
    if (sm.intervals_per_segment != 3) return Error{"deform: a control-point binding must have 4 samples per segment"};
    G = RowMat::Zero(N, 3 * H);
    int v = 0;
    SparseRow row;
    for (std::size_t p = 0; p < rest.paths.size(); ++p) {
      const int m = rest.paths[p].segment_count();
      for (int i = 0; m > 0 && i <= 3 * m; ++i, ++v) {
        const int s = std::min(i / 3, m - 1);
        row.clear();
        sample_row(sm.index(int(p), s, i - 3 * s), row);
        for (auto [c, val] : row) G(v, c) += val;
      }
    }
    // The region's ends (and smooth handles) that meet fixed paths stay too.
    if (!fixed.empty())
      for (int v : held_points(rest, topology_of(rest, options.junctions), fixed)) G.row(v).setZero();
  } else {
    const Topology topo = topology_of(rest, options.junctions);
    Result<RefitSystem> r = RefitSystem::build(rest, topo, sm, options.refit, fixed);
    if (!r) return r.error();
    d.stats_.refit_build_seconds = seconds_since(t0);
    d.stats_.refit = r->stats();
    d.refit_ = std::make_unique<RefitSystem>(std::move(*r));
    const auto t1 = std::chrono::steady_clock::now();
    G = d.refit_->map_columns(3 * H, sample_row, pool);
    d.stats_.map_seconds = seconds_since(t1);
  }

  // Compress: keep the (point, handle) blocks that are not exactly zero.
  d.row_.assign(std::size_t(N) + 1, 0);
  for (int v = 0; v < N; ++v) {
    for (int i = 0; i < H; ++i) {
      const Complex a = G(v, 3 * i), c = G(v, 3 * i + 1), t = G(v, 3 * i + 2);
      if (!finite(a) || !finite(c) || !finite(t))
        return Error{"deform: the deformation map is not finite at control point " + std::to_string(v) +
                     " (a degenerate binding or refit)"};
      if (a == Complex(0.0) && c == Complex(0.0) && t == Complex(0.0)) continue;
      d.handle_.push_back(i);
      d.ga_.push_back(a);
      d.gc_.push_back(c);
      d.gb_.push_back(t);
    }
    d.row_[std::size_t(v) + 1] = std::int64_t(d.handle_.size());
  }
  d.stats_.blocks = std::int64_t(d.handle_.size());
  if (b.options.mesh.at_control_points) d.stats_.map_seconds = seconds_since(t0);
  return d;
}

Status Deformer::update(const std::vector<Affine2>& transforms, std::vector<Vec2>& points, ThreadPool* pool) const {
  if (Status s = check_transforms(transforms, handles_); !s) return s;
  thread_local std::vector<Complex> da, tc, tb;
  da.resize(std::size_t(handles_));
  tc.resize(std::size_t(handles_));
  tb.resize(std::size_t(handles_));
  bool use_a = false, use_c = false;
  for (int i = 0; i < handles_; ++i) {
    da[i] = transforms[i].a - Complex(1.0, 0.0);
    tc[i] = transforms[i].c;
    tb[i] = transforms[i].b;
    use_a |= da[i] != Complex(0.0);
    use_c |= tc[i] != Complex(0.0);
  }
  points.resize(rest_points_.size());
  const Complex* pa = da.data();
  const Complex* pc = tc.data();
  const Complex* pb = tb.data();
  auto body = [&](std::int64_t b, std::int64_t e) {
    if (use_c)
      apply_rows<true, true>(b, e, row_.data(), handle_.data(), ga_.data(), gc_.data(), gb_.data(), pa, pc, pb,
                             rest_points_.data(), points.data());
    else if (use_a)
      apply_rows<true, false>(b, e, row_.data(), handle_.data(), ga_.data(), gc_.data(), gb_.data(), pa, pc, pb,
                              rest_points_.data(), points.data());
    else
      apply_rows<false, false>(b, e, row_.data(), handle_.data(), ga_.data(), gc_.data(), gb_.data(), pa, pc, pb,
                               rest_points_.data(), points.data());
  };
  const std::int64_t n = std::int64_t(rest_points_.size());
  // Parallel only when the work outweighs waking a worker (~10 µs).
  if (pool && stats_.blocks > 20000)
    pool->parallel_for(n, body, 2);
  else
    body(0, n);
  return {};
}

void Deformer::apply(const std::vector<Vec2>& points, Document& doc) const {
  std::size_t v = 0;
  for (Path& p : doc.paths)
    if (p.segment_count() > 0)
      for (Vec2& q : p.points) q = points[v++];
}

Result<Document> Deformer::deform(const std::vector<Affine2>& transforms, ThreadPool* pool) const {
  std::vector<Vec2> points;
  if (Status s = update(transforms, points, pool); !s) return s.error();
  for (Vec2 p : points)
    if (!is_finite(p)) return Error{"deform: the deformed shape is not finite (transforms too large?)"};
  Document doc = rest_;
  apply(points, doc);
  return doc;
}

std::vector<Vec2> skin_samples(const SampleMap& sm, const Eigen::SparseMatrix<double, Eigen::RowMajor>& W,
                               const std::vector<Affine2>& transforms, ThreadPool* pool, bool anchored) {
  std::vector<Vec2> out(std::size_t(sm.size()));
  auto body = [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t s = b; s < e; ++s) {
      const Vec2 p = sm.position[std::size_t(s)];
      // An empty row is a fixed sample (outside the binding's region): it stays at rest.
      if (W.outerIndexPtr()[s + 1] == W.outerIndexPtr()[s]) {
        out[std::size_t(s)] = p;
        continue;
      }
      // Σ_i w_i T_i p, and the row's remainder 1 − Σ_i w_i at rest: a region's anchors hold
      // that share (it is zero to rounding without a region).
      Vec2 q{0, 0};
      double rest = 1.0;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(W, s); it; ++it) {
        q += it.value() * transforms[std::size_t(it.col())].apply(p);
        rest -= it.value();
      }
      out[std::size_t(s)] = anchored ? q + rest * p : q;
    }
  };
  if (pool)
    pool->parallel_for(std::int64_t(out.size()), body, 4096);
  else
    body(0, std::int64_t(out.size()));
  return out;
}

std::vector<Vec2> Deformer::deform_samples(const std::vector<Affine2>& transforms, ThreadPool* pool) const {
  return skin_samples(binding_->samples, binding_->sample_weights, transforms, pool, !binding_->region.empty());
}

Eigen::MatrixX2d Deformer::deform_vertices(const std::vector<Affine2>& transforms) const {
  const Eigen::MatrixX2d& V = binding_->mesh.V;
  const Eigen::MatrixXd& W = binding_->vertex_weights;
  Eigen::MatrixX2d out(V.rows(), 2);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const Vec2 p{V(v, 0), V(v, 1)};
    Vec2 q{0, 0};
    double rest = 1.0;
    for (Eigen::Index i = 0; i < W.cols(); ++i)
      if (W(v, i) != 0.0) {
        q += W(v, i) * transforms[std::size_t(i)].apply(p);
        rest -= W(v, i);
      }
    if (!binding_->region.empty()) q += rest * p;  // the anchors' share stays at rest
    out(v, 0) = q.x;
    out(v, 1) = q.y;
  }
  return out;
}

RefitAccuracy Deformer::accuracy(const Document& deformed, const std::vector<Affine2>& transforms,
                                ThreadPool* pool) const {
  return measure_refit_accuracy(rest_, deformed, *binding_, transforms, binding_->samples,
                                deform_samples(transforms, pool), pool);
}

}  // namespace dcshape
