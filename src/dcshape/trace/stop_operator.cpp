// Index: the probe document · prepare (terms into rows, rows transposed, edge pixels) · the
// solve · apply · apply_transpose · blur_field.
#include "dcshape/trace/stop_operator.h"

#include <algorithm>
#include <cmath>

#include "dcshape/render/renderer.h"

namespace dcshape {

namespace {

// The geometry of `doc` with colours that say where they were read: R = u (the position along
// the path), G = the path's index, B = 0 on the left side and 1 on the right (each / 255, as
// the rasterizer divides). Linear in u between the stops at u = 0 and u = m, as the rasterizer
// interpolates along every chord, so a crossing's R is its own u.
Document probe_document(const Document& doc) {
  Document probe;
  probe.width = doc.width;
  probe.height = doc.height;
  probe.paths.resize(doc.paths.size());
  for (std::size_t i = 0; i < doc.paths.size(); ++i) {
    const Path& src = doc.paths[i];
    Path& p = probe.paths[i];
    p.points = src.points;
    p.left_neumann = src.left_neumann;
    p.right_neumann = src.right_neumann;
    const double m = src.segment_count();
    const double id = double(i) * 255.0;
    p.left = {ColorStop{0.0, Rgb{0.0, id, 0.0}}, ColorStop{m, Rgb{m * 255.0, id, 0.0}}};
    p.right = {ColorStop{0.0, Rgb{0.0, id, 255.0}}, ColorStop{m, Rgb{m * 255.0, id, 255.0}}};
  }
  return probe;
}

template <class Body>
void parallel(ThreadPool& pool, std::size_t n, Body&& body) {
  pool.parallel_for(std::int64_t(n), [&](std::int64_t a, std::int64_t b) { body(std::size_t(a), std::size_t(b)); },
                    4096);
}

}  // namespace

StopOperator::StopOperator(std::shared_ptr<ThreadPool> pool) : pool_(std::move(pool)) {}
StopOperator::~StopOperator() = default;

Status StopOperator::prepare(const Document& doc, const KnotSet& knots, StopOperatorOptions options) {
  if (doc.width <= 0 || doc.height <= 0) return Error{"the canvas is empty (" + std::to_string(doc.width) + " × " + std::to_string(doc.height) + ")"};
  if (Status ok = check_renderable(doc); !ok) return ok;
  if (knots.left.size() != doc.paths.size() || knots.right.size() != doc.paths.size())
    return Error{"the knots are for " + std::to_string(knots.left.size()) + " paths, the document has " +
                 std::to_string(doc.paths.size())};
  options_ = std::move(options);
  const int W = doc.width, H = doc.height;
  if (!options_.sigma.empty() && options_.sigma.size() != std::size_t(W) * H)
    return Error{"the blur field has " + std::to_string(options_.sigma.size()) + " values for " +
                 std::to_string(W) + " × " + std::to_string(H) + " pixels"};
  knots_ = knots.count;

  const Document probe = probe_document(doc);
  RasterOptions ro;
  ro.width = W;
  ro.height = H;
  ro.scale_x = ro.scale_y = 1.0;
  CurveRasterizer rasterizer;
  rasterizer.set_record_terms(true);
  EdgeCoverage coverage;
  rasterizer.rasterize(probe, ro, system_, coverage, pool_.get());
  const std::vector<DirichletTerm> terms = rasterizer.recorded_terms();

  // Where a probe value was read: the side's knots and their weights there.
  const int npaths = int(doc.paths.size());
  auto weights_of = [&](const f4& v) {
    const int path = std::clamp(int(std::lround(v[1])), 0, std::max(0, npaths - 1));
    return knot_weights(knots.side(path, v[2] > 0.5f), double(v[0]));
  };

  row_pixel_.clear();
  row_start_.assign(1, 0);
  entries_.clear();
  entries_.reserve(terms.size() * 2);
  for (std::size_t i = 0; i < terms.size();) {
    const std::uint32_t pixel = terms[i].pixel;
    const std::size_t row_begin = entries_.size();
    for (; i < terms.size() && terms[i].pixel == pixel; ++i) {
      const KnotWeights kw = weights_of(terms[i].value);
      const float w = terms[i].weight;
      // One entry per knot of the row: a pixel's terms often read the same knots.
      auto add = [&](int k, double weight) {
        if (weight == 0.0) return;
        for (std::size_t e = row_begin; e < entries_.size(); ++e)
          if (entries_[e].knot == k) {
            entries_[e].weight += float(weight) * w;
            return;
          }
        entries_.push_back(Entry{k, float(weight) * w});
      };
      add(kw.k0, kw.w0);
      if (kw.k1 != kw.k0) add(kw.k1, kw.w1);
    }
    row_pixel_.push_back(pixel);
    row_start_.push_back(std::uint32_t(entries_.size()));
  }

  // The rows transposed: per knot, the rows (and weights) that read it.
  knot_start_.assign(std::size_t(knots_) + 1, 0);
  for (const Entry& e : entries_) ++knot_start_[std::size_t(e.knot) + 1];
  for (std::size_t k = 0; k < std::size_t(knots_); ++k) knot_start_[k + 1] += knot_start_[k];
  knot_entries_.resize(entries_.size());
  {
    std::vector<std::uint32_t> fill(knot_start_.begin(), knot_start_.end() - 1);
    for (std::size_t r = 0; r < row_pixel_.size(); ++r)
      for (std::uint32_t e = row_start_[r]; e < row_start_[r + 1]; ++e)
        knot_entries_[fill[std::size_t(entries_[e].knot)]++] = {std::uint32_t(r), entries_[e].weight};
  }

  edges_.clear();
  if (options_.antialias) {
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t p = system_.index(x, y);
        const EdgeSample* e = coverage.at(p);
        if (e == nullptr || !(e->coverage > 0.0f)) continue;
        EdgePixel ep{std::uint32_t(p), std::uint32_t(std::size_t(y) * W + x), e->coverage, -1, 0, 0, 0.0f, 0.0f};
        if (e->other[3] < 0.0f) {
          ep.neighbour = e->neighbour;
        } else {
          const KnotWeights kw = weights_of(e->other);
          ep.k0 = kw.k0;
          ep.k1 = kw.k1;
          ep.w0 = float(kw.w0);
          ep.w1 = float(kw.w1);
        }
        edges_.push_back(ep);
      }
  }

  solver_.set_operator(system_, pool_.get());
  solves_ = 0;
  return Status::success();
}

// A fixed number of preconditioned conjugate-gradient iterations from zero on A x = v; v holds
// x on return. The fourth channel (blur) is zero and stays so.
void StopOperator::solve(std::vector<f4>& v) {
  MultigridOptions& so = solver_.options();
  so.tolerance = f4{0, 0, 0, 0};
  so.max_iterations = options_.solve_iterations;
  so.on_iteration = nullptr;
  so.cancel = nullptr;
  system_.rhs.swap(v);
  std::vector<f4> x;
  x.swap(v);  // reuse the old right-hand side's storage
  std::fill(x.begin(), x.end(), f4{0, 0, 0, 0});
  x.resize(system_.padded_size(), f4{0, 0, 0, 0});
  (void)solver_.solve(system_, x, pool_.get());
  v.swap(x);
  ++solves_;
}

void StopOperator::apply(const KnotColors& c, Image& out) {
  const int W = system_.width, H = system_.height;
  work_.assign(system_.padded_size(), f4{0, 0, 0, 0});
  parallel(*pool_, row_pixel_.size(), [&](std::size_t a, std::size_t b) {
    for (std::size_t r = a; r < b; ++r) {
      f4 acc = {0, 0, 0, 0};
      for (std::uint32_t e = row_start_[r]; e < row_start_[r + 1]; ++e) {
        const Entry& en = entries_[e];
        const double* ck = &c(en.knot, 0);
        acc += en.weight * f4{float(ck[0]), float(ck[1]), float(ck[2]), 0.0f};
      }
      work_[row_pixel_[r]] = acc;
    }
  });
  solve(work_);
  if (out.width != W || out.height != H || out.channels != 3) out = Image(W, H, 3);
  parallel(*pool_, std::size_t(H), [&](std::size_t y0, std::size_t y1) {
    for (std::size_t y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const f4 v = work_[system_.index(x, int(y))];
        float* d = out.pixel(x, int(y));
        d[0] = v[0], d[1] = v[1], d[2] = v[2];
      }
  });
  for (const EdgePixel& e : edges_) {
    float* d = &out.data[std::size_t(e.flat) * 3];
    const f4 v = work_[e.padded];
    for (int ch = 0; ch < 3; ++ch) {
      const float far = e.neighbour >= 0 ? work_[std::size_t(e.neighbour)][ch]
                                         : float(e.w0 * c(e.k0, ch) + e.w1 * c(e.k1, ch));
      d[ch] = v[ch] + e.coverage * (far - v[ch]);
    }
  }
  if (!options_.sigma.empty()) blur_.apply(out, options_.sigma, pool_.get());
}

void StopOperator::apply_transpose(const Image& r, KnotColors& g) {
  const int W = system_.width, H = system_.height;
  const Image* src = &r;
  if (!options_.sigma.empty()) {
    scratch_ = r;
    blur_.apply_transpose(scratch_, options_.sigma, pool_.get());
    src = &scratch_;
  }
  g.setZero(knots_, 3);
  work_.assign(system_.padded_size(), f4{0, 0, 0, 0});
  parallel(*pool_, std::size_t(H), [&](std::size_t y0, std::size_t y1) {
    for (std::size_t y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const float* s = src->pixel(x, int(y));
        work_[system_.index(x, int(y))] = f4{s[0], s[1], s[2], 0.0f};
      }
  });
  // The edge mix backwards: the pixel keeps (1 − coverage) of its share, the far side takes the
  // rest (a neighbour's solution, or the knots).
  for (const EdgePixel& e : edges_) {
    const float* s = &src->data[std::size_t(e.flat) * 3];
    const f4 share = e.coverage * f4{s[0], s[1], s[2], 0.0f};
    work_[e.padded] -= share;
    if (e.neighbour >= 0) {
      work_[std::size_t(e.neighbour)] += share;
    } else {
      for (int ch = 0; ch < 3; ++ch) {
        g(e.k0, ch) += double(e.w0) * share[ch];
        g(e.k1, ch) += double(e.w1) * share[ch];
      }
    }
  }
  solve(work_);
  parallel(*pool_, std::size_t(knots_), [&](std::size_t a, std::size_t b) {
    for (std::size_t k = a; k < b; ++k) {
      double acc[3] = {0, 0, 0};
      for (std::uint32_t e = knot_start_[k]; e < knot_start_[k + 1]; ++e) {
        const f4 y = work_[row_pixel_[knot_entries_[e].first]];
        const double w = knot_entries_[e].second;
        acc[0] += w * y[0], acc[1] += w * y[1], acc[2] += w * y[2];
      }
      g(Eigen::Index(k), 0) += acc[0];
      g(Eigen::Index(k), 1) += acc[1];
      g(Eigen::Index(k), 2) += acc[2];
    }
  });
}

void StopOperator::term_sums(const Image& picture, KnotColors& sum, std::vector<double>& weight) const {
  const int W = system_.width, stride = system_.stride;
  sum.setZero(knots_, 3);
  weight.assign(std::size_t(knots_), 0.0);
  for (std::size_t k = 0; k < std::size_t(knots_); ++k)
    for (std::uint32_t e = knot_start_[k]; e < knot_start_[k + 1]; ++e) {
      const std::uint32_t p = row_pixel_[knot_entries_[e].first];
      const int x = int(p % std::uint32_t(stride)) - 1, y = int(p / std::uint32_t(stride)) - 1;
      const float* v = &picture.data[(std::size_t(y) * W + x) * 3];
      const double w = knot_entries_[e].second;
      weight[k] += w;
      for (int ch = 0; ch < 3; ++ch) sum(Eigen::Index(k), ch) += w * v[ch];
    }
}

Result<std::vector<float>> blur_field(const Document& doc, std::shared_ptr<ThreadPool> pool) {
  if (doc.blur_stop_count() == 0) return std::vector<float>{};
  Renderer renderer(std::move(pool));
  RenderOptions ro;
  ro.keep_work_memory = false;
  Result<Image> img = renderer.render(doc, ro);
  if (!img) return img.error();
  const GridSystem& sys = renderer.system();
  const std::vector<f4>& sol = renderer.solution();
  std::vector<float> sigma(std::size_t(sys.width) * sys.height);
  for (int y = 0; y < sys.height; ++y)
    for (int x = 0; x < sys.width; ++x)
      sigma[std::size_t(y) * sys.width + x] = std::max(0.0f, sol[sys.index(x, y)][3]);
  return sigma;
}

}  // namespace dcshape
