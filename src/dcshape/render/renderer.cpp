#include "dcshape/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "dcshape/render/blur.h"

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
  if (w * h > double(o.max_pixels))
    return Error{"render size " + std::to_string(static_cast<long long>(w)) + " × " + std::to_string(static_cast<long long>(h)) +
                 " exceeds the limit of " + std::to_string(o.max_pixels) +
                 " pixels (RenderOptions::max_pixels)"};
  return std::pair<int, int>{int(w), int(h)};
}

Renderer::Renderer(int threads) : pool_(std::make_unique<ThreadPool>(threads)) {}
Renderer::~Renderer() = default;

Result<Image> Renderer::render(const Document& doc, const RenderOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Result<std::pair<int, int>> size = output_size(doc, options);
  if (!size) return size.error();
  const auto [W, H] = *size;
  stats_ = RenderStats{};
  stats_.width = W;
  stats_.height = H;

  RasterOptions ro = options.raster;
  ro.width = W;
  ro.height = H;
  const bool same_size = system_.width == W && system_.height == H;
  rasterizer_.rasterize(doc, ro, system_, coverage_);
  stats_.crossings = rasterizer_.crossing_count();
  stats_.raster_ms = ms_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  // Same hierarchy depth (coarsest size) and grid: only the pixels the curves touched in this
  // frame or the previous one are recomputed on every level.
  const bool same_depth = solver_.options().coarsest_unknowns == options.solver.coarsest_unknowns;
  solver_.options() = options.solver;
  if (rasterizer_.was_reset() || !same_depth || !operator_ready_ ||
      !solver_.update_operator(system_, rasterizer_.changed_pixels()))
    solver_.set_operator(system_, pool_.get());
  operator_ready_ = true;
  stats_.setup_ms = ms_since(t1);

  const auto t2 = std::chrono::steady_clock::now();
  if (!options.warm_start || !same_size) solution_.clear();
  stats_.solve = solver_.solve(system_, solution_, pool_.get());
  stats_.solve_ms = ms_since(t2);
  if (!stats_.solve.converged)
    return Error{"the diffusion solver did not converge in " + std::to_string(stats_.solve.iterations) +
                 " iterations (largest change per iteration " +
                 std::to_string(stats_.solve.max_update[0] * 255.0f) + "/255)"};

  const auto t3 = std::chrono::steady_clock::now();
  Image img = compose_image(system_, solution_, options.antialias ? &coverage_ : nullptr,
                            options.blur, pool_.get());
  stats_.finish_ms = ms_since(t3);
  stats_.total_ms = ms_since(t0);
  return img;
}

Image compose_image(const GridSystem& sys, const std::vector<f4>& u, const EdgeCoverage* cov,
                    bool blur, ThreadPool* pool) {
  const int W = sys.width, H = sys.height;
  Image img(W, H, 3);
  std::vector<float> sigma(blur ? std::size_t(W) * H : 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t p = sys.index(x, y);
      f4 v = u[p];
      if (cov != nullptr && cov->distance[p] < 0.5f) {
        // The curve passes through this pixel's square: the part beyond it (≈ 0.5 − distance of
        // the pixel area for a straight edge) takes the colour on the far side.
        const float c = 0.5f - cov->distance[p];
        const f4 far = cov->other[p][3] < 0.0f ? u[std::size_t(cov->neighbour[p])] : cov->other[p];
        v = v + c * (far - v);
      }
      float* d = img.pixel(x, y);
      d[0] = v[0];
      d[1] = v[1];
      d[2] = v[2];
      if (blur) sigma[std::size_t(y) * W + x] = std::max(0.0f, u[p][3]);
    }
  if (blur) variable_blur(img, sigma, pool);
  return img;
}

}  // namespace dcshape
