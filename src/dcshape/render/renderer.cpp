#include "dcshape/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "dcshape/render/blur.h"
#include "dcshape/render/window_renderer.h"
#include "dcshape/util/big_buffer.h"

namespace dcshape {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Result<std::pair<int, int>> output_size(const Document& doc, const RenderOptions& o) {
  double w = o.width, h = o.height;
  if (!(o.scale > 0.0) || !std::isfinite(o.scale))
    return Error{"render scale must be a positive number (got " + std::to_string(o.scale) + ")"};
  if (w <= 0 && h <= 0) {
    w = std::round(doc.width * o.scale);
    h = std::round(doc.height * o.scale);
  } else if (w <= 0) {
    w = std::round(h * doc.width / std::max(1, doc.height));
  } else if (h <= 0) {
    h = std::round(w * doc.height / std::max(1, doc.width));
  }
  if (w < 1 || h < 1) return Error{"render size must be at least 1 × 1 pixel"};
  // A window is what is held in memory: the guard applies to it; the whole image only has to
  // keep pixel indices in range.
  const double held = o.window.empty() ? w * h : double(o.window.width) * o.window.height;
  if (w > kMaxImageSide || h > kMaxImageSide)
    return Error{"render size " + std::to_string(static_cast<long long>(w)) + " × " +
                 std::to_string(static_cast<long long>(h)) + " exceeds " + std::to_string(kMaxImageSide) +
                 " pixels a side"};
  if (held > double(o.max_pixels))
    return Error{"render size " + std::to_string(static_cast<long long>(w)) + " × " + std::to_string(static_cast<long long>(h)) +
                 " exceeds the limit of " + std::to_string(o.max_pixels) +
                 " pixels; it can be raised with RenderOptions::max_pixels (dcshape render --max-pixels)"};
  return std::pair<int, int>{int(w), int(h)};
}

Result<std::pair<int, int>> whole_image_size(const Document& doc, const RenderOptions& options) {
  RenderOptions whole = options;
  whole.window = PixelRect{};
  whole.max_pixels = std::numeric_limits<long long>::max();
  return output_size(doc, whole);
}

Status check_renderable(const Document& doc) {
  for (std::size_t i = 0; i < doc.paths.size(); ++i) {
    const Path& p = doc.paths[i];
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const Vec2 q = p.points[k];
      if (!is_finite(q) || std::fabs(q.x) > kMaxRenderCoordinate || std::fabs(q.y) > kMaxRenderCoordinate)
        return Error{"path " + std::to_string(i + 1) + ", control point " + std::to_string(k + 1) +
                     ": coordinates (" + std::to_string(q.x) + ", " + std::to_string(q.y) +
                     ") are not finite or beyond ±1e9 px; nothing was rendered"};
    }
  }
  return Status::success();
}

f4 Surroundings::at(double i, double j) const {
  const GridSystem& S = *system;
  const std::vector<f4>& u = *solution;
  const double fx = std::clamp(ax * i + bx, 0.0, double(S.width - 1));
  const double fy = std::clamp(ay * j + by, 0.0, double(S.height - 1));
  const int x0 = int(fx), y0 = int(fy);
  const int x1 = std::min(x0 + 1, S.width - 1), y1 = std::min(y0 + 1, S.height - 1);
  const float tx = float(fx - x0), ty = float(fy - y0);
  const f4 top = u[S.index(x0, y0)] + tx * (u[S.index(x1, y0)] - u[S.index(x0, y0)]);
  const f4 bottom = u[S.index(x0, y1)] + tx * (u[S.index(x1, y1)] - u[S.index(x0, y1)]);
  f4 v = top + ty * (bottom - top);
  v[3] *= sigma_factor;
  return v;
}

Status check_window(PixelRect w, int image_width, int image_height) {
  if (!w.empty() && w.x >= 0 && w.y >= 0 && w.x + w.width <= image_width && w.y + w.height <= image_height)
    return Status::success();
  return Error{"render window " + std::to_string(w.width) + " × " + std::to_string(w.height) + " at (" +
               std::to_string(w.x) + ", " + std::to_string(w.y) + ") is not inside the " +
               std::to_string(image_width) + " × " + std::to_string(image_height) + " image"};
}

Renderer::Renderer(int threads) : pool_(std::make_shared<ThreadPool>(threads)) {}
Renderer::Renderer(std::shared_ptr<ThreadPool> pool) : pool_(std::move(pool)) {}

void Renderer::cascade_initial_guess(const Document& doc, const RenderOptions& options) {
  const int W = system_.width, H = system_.height;
  RenderOptions half = options;
  half.width = std::max(1, W / 2);
  half.height = std::max(1, H / 2);
  half.warm_start = false;
  half.window = PixelRect{};  // the whole image (a window covering it all has no edges)
  half.keep_work_memory = false;
  half.solver.on_iteration = nullptr;
  // The half-size renderer lives only for this guess: its memory (a quarter of this one's, and
  // its own cascade's) is free again before the fine solve allocates its work vectors.
  std::unique_ptr<Renderer> coarse = std::make_unique<Renderer>(pool_);
  if (!coarse->solve_frame(doc, half)) return;  // no guess: the fine solve starts cold
  // Bilinear upsampling of the half-size solution (a window's surroundings, covering the whole
  // image); σ is in output pixels, so it doubles with the size.
  const GridSystem& cs = coarse->system_;
  Surroundings around;
  around.system = &cs;
  around.solution = &coarse->solution_;
  around.ax = double(cs.width) / W;
  around.bx = 0.5 * around.ax - 0.5;
  around.ay = double(cs.height) / H;
  around.by = 0.5 * around.ay - 0.5;
  around.sigma_factor = float(1.0 / std::sqrt(around.ax * around.ay));
  guess_from_surroundings(around);
}
Renderer::~Renderer() = default;

void Renderer::guess_from_surroundings(const Surroundings& around) {
  const int W = system_.width, H = system_.height;
  assign_big(solution_, system_.padded_size(), f4{0, 0, 0, 0}, pool_.get());
  pool_->parallel_for(H, [&](std::int64_t ya, std::int64_t yb) {
    for (int y = int(ya); y < int(yb); ++y)
      for (int x = 0; x < W; ++x) solution_[system_.index(x, y)] = around.at(x, y);
  });
}

void Renderer::restore_window_edges() {
  // Backwards: an entry changed twice ends with its first record (the rasterizer's value).
  if (system_.dir.size() == system_.padded_size()) {
    for (auto t = edge_log_.rbegin(); t != edge_log_.rend(); ++t) {
      switch (t->array) {
        case EdgeChange::kWx: system_.wx[t->index] = t->value[0]; break;
        case EdgeChange::kWy: system_.wy[t->index] = t->value[0]; break;
        case EdgeChange::kDir: system_.dir[t->index] = t->value[0]; break;
        case EdgeChange::kRhs: system_.rhs[t->index] = t->value; break;
      }
    }
  }
  edge_log_.clear();
}

void Renderer::fold_window_edges(const Surroundings& around, PixelRect win, int FW, int FH) {
  GridSystem& S = system_;
  const int W = S.width, H = S.height;
  const std::size_t st = std::size_t(S.stride);
  const bool left = win.x > 0, right = win.x + W < FW, top = win.y > 0, bottom = win.y + H < FH;
  auto ring = [&](int x, int y) {
    return (left && x == 0) || (right && x == W - 1) || (top && y == 0) || (bottom && y == H - 1);
  };
  auto log_float = [&](EdgeChange::Array a, std::vector<float>& v, std::size_t i, float value) {
    edge_log_.push_back(EdgeChange{a, i, f4{v[i], 0, 0, 0}});
    v[i] = value;
  };
  auto log_rhs = [&](std::size_t i, f4 value) {
    edge_log_.push_back(EdgeChange{EdgeChange::kRhs, i, S.rhs[i]});
    S.rhs[i] = value;
  };
  // A ring pixel's value is known (the surroundings'): each inner neighbour linked to it takes
  // that link as a Dirichlet term (a link cut by a curve stays cut: the curve's own term holds),
  // and the ring pixel is decoupled, its equation u = value.
  auto fold = [&](int x, int y) {
    const std::size_t r = S.index(x, y);
    const f4 g = around.at(x, y);
    struct Link {
      std::vector<float>* w;
      EdgeChange::Array a;
      std::size_t at;
      int nx, ny;
    };
    const Link links[4] = {{&S.wx, EdgeChange::kWx, r, x + 1, y},
                           {&S.wx, EdgeChange::kWx, r - 1, x - 1, y},
                           {&S.wy, EdgeChange::kWy, r, x, y + 1},
                           {&S.wy, EdgeChange::kWy, r - st, x, y - 1}};
    for (const Link& l : links) {
      const float w = (*l.w)[l.at];
      if (w == 0.0f) continue;  // a ghost, or cut
      if (!ring(l.nx, l.ny)) {
        const std::size_t q = S.index(l.nx, l.ny);
        log_float(EdgeChange::kDir, S.dir, q, S.dir[q] + w);
        log_rhs(q, S.rhs[q] + w * g);
      }
      log_float(l.a, *l.w, l.at, 0.0f);
    }
    log_float(EdgeChange::kDir, S.dir, r, 1.0f);
    log_rhs(r, g);
  };
  for (int y = 0; y < H; ++y) {
    if (left) fold(0, y);
    if (right && W > 1) fold(W - 1, y);
  }
  for (int x = 0; x < W; ++x) {
    if ((left && x == 0) || (right && x == W - 1)) continue;
    if (top) fold(x, 0);
    if (bottom && H > 1) fold(x, H - 1);
  }
}

void Renderer::relax_changed_pixels(int sweeps) {
  const GridSystem& S = system_;
  const std::size_t n = S.padded_size(), st = std::size_t(S.stride);
  if (relax_mark_.size() != n || relax_generation_ == UINT32_MAX) {
    assign_big(relax_mark_, n, std::uint32_t(0), pool_.get());
    relax_generation_ = 0;
  }
  const std::uint32_t gen = ++relax_generation_;
  // Mark the changed pixels and their 8 neighbours, then list the marked pixels red first, then
  // black (checkerboard colours, each row by row): a scan of the rows they span, so the order
  // does not depend on the order of the changed list, and pixels of one colour do not depend on
  // each other (red-black Gauss–Seidel, as the solver's smoother).
  int ymin = S.height, ymax = -1;
  for (std::size_t q : rasterizer_.changed_pixels()) {
    const int x = int(q % st) - 1, y = int(q / st) - 1;
    ymin = std::min(ymin, std::max(0, y - 1));
    ymax = std::max(ymax, std::min(S.height - 1, y + 1));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx >= 0 && yy >= 0 && xx < S.width && yy < S.height) relax_mark_[S.index(xx, yy)] = gen;
      }
  }
  relax_band_.clear();
  relax_inv_.clear();
  for (int colour : {0, 1})
    for (int y = ymin; y <= ymax; ++y)
      for (int x = (y + colour) & 1; x < S.width; x += 2) {
        const std::size_t k = S.index(x, y);
        if (relax_mark_[k] != gen) continue;
        const float d = S.dir[k] + S.wx[k - 1] + S.wx[k] + S.wy[k - st] + S.wy[k];
        if (d <= 0.0f) continue;  // an isolated pixel: nothing to relax toward
        relax_band_.push_back(k);
        relax_inv_.push_back(1.0f / d);
      }
  f4* u = solution_.data();
  for (int s = 0; s < sweeps; ++s)
    for (std::size_t i = 0; i < relax_band_.size(); ++i) {
      const std::size_t k = relax_band_[i];
      u[k] = (S.rhs[k] + S.wx[k - 1] * u[k - 1] + S.wx[k] * u[k + 1] + S.wy[k - st] * u[k - st] +
              S.wy[k] * u[k + st]) *
             relax_inv_[i];
    }
}

Result<Image> Renderer::render(const Document& doc, const RenderOptions& options) {
  Image out;
  if (Status s = render_into(doc, options, out); !s) return s.error();
  return out;
}

namespace {

bool cancelled(const RenderOptions& o) {
  return o.cancel != nullptr && o.cancel->load(std::memory_order_relaxed);
}

}  // namespace

Status Renderer::stop_cancelled() {
  solution_.clear();  // unconverged or half made: the next render must not start from it
  // Stopped after rasterizing, the solver's hierarchy is that of the frame before, and the
  // next frame's list of changed pixels no longer holds that frame's: rebuild it in full.
  operator_ready_ = false;
  return Error{kRenderCancelled};
}

void Renderer::relax_guess(bool few_changed, int band_sweeps, int grid_sweeps) {
  if (few_changed) {
    if (band_sweeps > 0) relax_changed_pixels(band_sweeps);
  } else if (grid_sweeps > 0) {
    solver_.smooth(system_, solution_, grid_sweeps, pool_.get());
  }
}

Status Renderer::render_into(const Document& doc, const RenderOptions& options, Image& out) {
  if (!options.window.empty() && options.surroundings == nullptr) {
    // A window that is the whole image (a view zoomed out to the canvas) is the whole render,
    // warm from this renderer's last frame.
    const Result<std::pair<int, int>> size = output_size(doc, options);
    if (size && options.blur_into == nullptr && options.blur_from == nullptr &&
        options.window == PixelRect{0, 0, size->first, size->second}) {
      RenderOptions whole = options;
      whole.window = PixelRect{};
      return render_into(doc, whole, out);
    }
    if (!windows_) windows_ = std::make_unique<WindowRenderer>(pool_);
    Status s = windows_->render(doc, options, out);
    stats_ = windows_->stats();
    return s;
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (Status s = solve_frame(doc, options); !s) return s;
  if (cancelled(options)) return stop_cancelled();
  const auto t3 = std::chrono::steady_clock::now();
  BlurWindow bw = options.blur_window;
  bw.x = frame_window_.x;
  bw.y = frame_window_.y;
  compose_image(system_, solution_, options.antialias ? &coverage_ : nullptr,
                options.blur ? &blur_ : nullptr, pool_.get(), out, sigma_, bw);
  stats_.finish_ms = ms_since(t3);
  stats_.total_ms = ms_since(t0);
  return Status::success();
}

Status Renderer::solve_frame(const Document& doc, const RenderOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (cancelled(options)) return Error{kRenderCancelled};
  Result<std::pair<int, int>> size = output_size(doc, options);
  if (!size) return size.error();
  if (Status ok = check_renderable(doc); !ok) return ok;
  const auto [FW, FH] = *size;
  const PixelRect win = options.window.empty() ? PixelRect{0, 0, FW, FH} : options.window;
  if (Status ok = check_window(win, FW, FH); !ok) return ok;
  const bool has_edges = win.x > 0 || win.y > 0 || win.x + win.width < FW || win.y + win.height < FH;
  if (has_edges && options.surroundings == nullptr)
    return Error{"a window's solve needs the colours around it (RenderOptions::surroundings)"};
  const int W = win.width, H = win.height;
  stats_ = RenderStats{};
  stats_.width = W;
  stats_.height = H;

  RasterOptions ro = options.raster;
  ro.width = W;
  ro.height = H;
  ro.scale_x = doc.width > 0 ? double(FW) / doc.width : 1.0;
  ro.scale_y = doc.height > 0 ? double(FH) / doc.height : 1.0;
  ro.offset_x = win.x;
  ro.offset_y = win.y;
  // The same grid: the same size at the same place of the same image (a moved window changes
  // every pixel, so nothing of the last frame carries over).
  const bool same_size = system_.width == W && system_.height == H && frame_full_width_ == FW &&
                         frame_full_height_ == FH && frame_window_ == win;
  frame_full_width_ = FW;
  frame_full_height_ = FH;
  frame_window_ = win;
  restore_window_edges();
  if (!same_size) operator_ready_ = false;
  rasterizer_.rasterize(doc, ro, system_, coverage_, pool_.get());
  if (has_edges) fold_window_edges(*options.surroundings, win, FW, FH);
  stats_.crossings = rasterizer_.crossing_count();
  const bool was_reset = rasterizer_.was_reset();
  const bool many_changed = rasterizer_.changed_pixels().size() * 8 > std::size_t(W) * std::size_t(H);
  stats_.raster_ms = ms_since(t0);
  if (cancelled(options)) return stop_cancelled();
  // No curve crosses the image: there is nothing to diffuse, and the picture is the document's
  // background (a window always has its surroundings' colours instead). The solver's operator
  // is not set up for this grid: the next frame builds it afresh.
  if (stats_.crossings == 0 && options.surroundings == nullptr) {
    const f4 bg = {float(doc.background.r / 255.0), float(doc.background.g / 255.0),
                   float(doc.background.b / 255.0), 0.0f};
    assign_big(solution_, system_.padded_size(), bg, pool_.get());
    operator_ready_ = false;
    stats_.solve = SolveStats{};
    stats_.solve.converged = true;
    return Status::success();
  }

  const auto t1 = std::chrono::steady_clock::now();
  // Same hierarchy depth (coarsest size) and grid: only the pixels the curves touched in this
  // frame or the previous one are recomputed on every level.
  const bool same_depth = solver_.options().coarsest_unknowns == options.solver.coarsest_unknowns;
  solver_.options() = options.solver;
  if (options.cancel != nullptr) solver_.options().cancel = options.cancel;
  // When the curves touched a large part of the image (dense files), a full rebuild in parallel
  // is cheaper than the serial incremental update (roses: 1.8 ms against 11 ms).
  if (was_reset || many_changed || !same_depth || !operator_ready_ ||
      !solver_.update_operator(system_, rasterizer_.changed_pixels()))
    solver_.set_operator(system_, pool_.get());
  operator_ready_ = true;
  stats_.setup_ms = ms_since(t1);

  const auto t2 = std::chrono::steady_clock::now();
  if (!options.warm_start || !same_size) solution_.clear();
  stats_.warm = solution_.size() == system_.padded_size();  // before the cascade's guess
  if (stats_.warm) {
    relax_guess(!many_changed && !was_reset, options.warm_relax_sweeps, options.warm_smooth_sweeps);
    for (int ch = 0; ch < 4; ++ch)
      solver_.options().tolerance[ch] = std::max(options.solver.tolerance[ch], options.warm_tolerance[ch]);
  }
  // One-shot: the link table is no longer needed; the cascade and the solver's work vectors
  // reuse its memory (the list of changed pixels stays, for the relaxations).
  if (!options.keep_work_memory) rasterizer_.release_memory();
  if (solution_.empty() && options.surroundings != nullptr) {
    guess_from_surroundings(*options.surroundings);
    relax_guess(!many_changed, options.cascade_relax_sweeps, options.cascade_relax_sweeps);
  } else if (solution_.empty() && options.cascade_above_pixels > 0 &&
      static_cast<long long>(W) * H > options.cascade_above_pixels) {
    cascade_initial_guess(doc, options);
    if (cancelled(options)) return stop_cancelled();
    // Bilinear upsampling mixes the two sides of every curve: relax the pixels next to them.
    relax_guess(!many_changed, options.cascade_relax_sweeps, options.cascade_relax_sweeps);
  }
  stats_.solve = solver_.solve(system_, solution_, pool_.get());
  if (!options.keep_work_memory) solver_.release_work_vectors();  // compose and blur reuse it
  stats_.solve_ms = ms_since(t2);
  if (stats_.solve.cancelled) return stop_cancelled();
  if (!stats_.solve.converged)
    return Error{"the diffusion solver did not converge in " + std::to_string(stats_.solve.iterations) +
                 " iterations (largest change per iteration " +
                 std::to_string(stats_.solve.max_update[0] * 255.0f) + "/255)"};
  return Status::success();
}

void compose_image(const GridSystem& sys, const std::vector<f4>& u, const EdgeCoverage* cov,
                   VariableBlur* blurrer, ThreadPool* pool, Image& img, std::vector<float>& sigma,
                   const BlurWindow& bw) {
  const bool blur = blurrer != nullptr;
  const int W = sys.width, H = sys.height;
  if (img.width != W || img.height != H || img.channels != 3) img = Image(W, H, 3, pool);
  if (blur && sigma.size() != std::size_t(W) * H) assign_big(sigma, std::size_t(W) * H, 0.0f, pool);
  auto compose_rows = [&](std::int64_t y0, std::int64_t y1) {
    for (int y = int(y0); y < int(y1); ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t p = sys.index(x, y);
        f4 v = u[p];
        const EdgeSample* e = cov != nullptr ? cov->at(p) : nullptr;
        if (e != nullptr && e->coverage > 0.0f) {
          // The curve passes through this pixel's square: the part beyond its local straight
          // edge (EdgeSample::coverage, of the square's area) takes the colour on the far side.
          const float c = e->coverage;
          const f4 far = e->other[3] < 0.0f ? u[std::size_t(e->neighbour)] : e->other;
          v = v + c * (far - v);
        }
        float* d = img.pixel(x, y);
        d[0] = v[0];
        d[1] = v[1];
        d[2] = v[2];
        if (blur) sigma[std::size_t(y) * W + x] = std::max(0.0f, u[p][3]);
      }
  };
  if (pool != nullptr && std::int64_t(W) * H >= 16384)
    pool->parallel_for(H, compose_rows);
  else
    compose_rows(0, H);
  if (blur) blurrer->apply(img, sigma, pool, bw);
}

}  // namespace dcshape
