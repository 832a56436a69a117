// Index: the levels' sizes · the blur's reach · the levels' windows · solving coarse to fine ·
// the cut.
#include "dcshape/render/window_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

namespace dcshape {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int floor_to(int v, int a) { return v >= 0 ? v / a * a : -((-v + a - 1) / a) * a; }

// The pixels of a level's window that cover `child` (a window of the finer level whose whole
// image is child_w × child_h), grown by `grow` pixels, inside this level's w × h image.
PixelRect covering(PixelRect child, int child_w, int child_h, int w, int h, int grow) {
  const double qx = double(w) / child_w, qy = double(h) / child_h;
  const int x0 = std::max(0, int(std::floor(child.x * qx)) - grow);
  const int y0 = std::max(0, int(std::floor(child.y * qy)) - grow);
  const int x1 = std::min(w, int(std::ceil((child.x + child.width) * qx)) + grow);
  const int y1 = std::min(h, int(std::ceil((child.y + child.height) * qy)) + grow);
  return PixelRect{x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

int blur_reach(double sigma, int* align) {
  *align = 1;
  if (!(sigma >= 0.05)) return 0;
  // The levels σ = 0.5, 1, 2, 4, … up to the first at or above σ; from 4 on they are stored at
  // 1/2, 1/4, … resolution (f pixels each, blur.h). Composed, a level is a Gaussian of its σ:
  // beyond 3 σ its weight is 0.3 %, and the clamped edge repeats a pixel near the right value.
  // Windows cut with this reach are within 0.25/255 of the whole render (window_renderer_test);
  // the kernels' truncated supports added up reach about 5 σ, which costs twice the pixels.
  double top = 0.5;
  while (top < sigma) top *= 2.0;
  *align = top >= 4.0 ? int(top / 2.0) : 1;
  return int(std::ceil(3.0 * top)) + 2 * *align + 2;
}

WindowRenderer::WindowRenderer(std::shared_ptr<ThreadPool> pool) : pool_(std::move(pool)) {}
WindowRenderer::~WindowRenderer() = default;

Status WindowRenderer::render(const Document& doc, const RenderOptions& options, Image& out) {
  const auto t0 = std::chrono::steady_clock::now();
  Result<std::pair<int, int>> size = output_size(doc, options);
  if (!size) return size.error();
  const auto [FW, FH] = *size;
  const PixelRect T = options.window;
  if (Status ok = check_window(T, FW, FH); !ok) return ok;
  const int ratio = std::max(2, options.window_ratio);
  const int margin = std::max(2, options.window_margin);

  // The levels' whole images, finest first: the image reduced by powers of the ratio until it
  // has at most window_base_pixels.
  std::vector<std::pair<int, int>> sizes{{FW, FH}};
  for (double f = ratio; double(sizes.back().first) * sizes.back().second > double(options.window_base_pixels) &&
                         sizes.back().first > 1 && sizes.back().second > 1;
       f *= ratio)
    sizes.push_back({std::max(1, int(std::lround(FW / f))), std::max(1, int(std::lround(FH / f)))});
  const int n = int(sizes.size());
  std::reverse(sizes.begin(), sizes.end());  // coarsest first, as the levels are solved
  while (int(renderers_.size()) < n) renderers_.push_back(std::make_unique<Renderer>(pool_));
  levels_.assign(std::size_t(n), Level{});
  around_.assign(std::size_t(n), Surroundings{});
  auto level_options = [&](int k) {
    RenderOptions o = options;
    o.width = sizes[std::size_t(k)].first;
    o.height = sizes[std::size_t(k)].second;
    o.window = PixelRect{};
    o.surroundings = nullptr;
    o.blur_into = nullptr;
    o.blur_from = nullptr;
    // The level that makes the image: its blur shares the coarse levels, if given.
    o.blur_window = k + 1 == n ? BlurWindow{0, 0, options.blur_into, T, options.blur_from} : BlurWindow{};
    if (k + 1 < n) o.solver.on_iteration = nullptr;  // progress lines follow the finest level
    return o;
  };
  auto finish = [&](Renderer& r, int k, std::chrono::steady_clock::time_point t) {
    Level& L = levels_[std::size_t(k)];
    L.full_width = sizes[std::size_t(k)].first;
    L.full_height = sizes[std::size_t(k)].second;
    L.iterations = r.stats().solve.iterations;
    L.warm = r.stats().warm;
    L.ms = ms_since(t);
  };

  // The coarsest level: the whole (reduced) image. When it is the requested image itself, the
  // window is cut from the whole render.
  const auto tb = std::chrono::steady_clock::now();
  RenderOptions base = level_options(0);
  Renderer& coarse = *renderers_[0];
  const bool reuse = options.window_reuse_base && (n > 1 || options.blur_into == nullptr) && coarse.system().width == sizes[0].first &&
                     coarse.system().height == sizes[0].second &&
                     coarse.solution().size() == coarse.system().padded_size() &&
                     (n > 1 || (level_image_.width == sizes[0].first && level_image_.height == sizes[0].second));
  if (!reuse) {
    const Status s = n == 1 ? coarse.render_into(doc, base, level_image_) : coarse.solve(doc, base);
    if (!s) return s;
  }
  levels_[0].window = PixelRect{0, 0, sizes[0].first, sizes[0].second};
  finish(coarse, 0, tb);
  PixelRect cut = T;  // the window within the finest level's grid
  if (n > 1) {
    // The blur's reach on each side: a pixel of σ uses the blur stack's levels up to the first
    // at or above σ, and that level depends on the image within blur_reach pixels of it. Over
    // the base level's pixels under the window (σ the largest of each pixel and its 8
    // neighbours, converted to the finest level's pixels, × 1.1 + 0.5), each side takes the
    // most any pixel needs beyond its distance to that side.
    const auto [bw, bh] = sizes[0];
    const PixelRect tb_window = covering(T, FW, FH, bw, bh, 1);
    const double qx = double(FW) / bw, qy = double(FH) / bh, to_fine = double(FW + FH) / double(bw + bh);
    const GridSystem& bs = coarse.system();
    const std::vector<f4>& bu = coarse.solution();
    // Shared coarse blur levels (a poster's tiles): this window holds only the finer levels'
    // reach, and its corner sits on the first shared level's grid.
    const bool shared = options.blur_into != nullptr || options.blur_from != nullptr;
    const int shared_first = options.blur_into != nullptr ? options.blur_into->first
                             : shared                     ? options.blur_from->first
                                                          : 0;
    int reach_l = 0, reach_r = 0, reach_t = 0, reach_b = 0;
    int align = shared ? blur_level_factor(shared_first) : 1;
    for (int y = tb_window.y; options.blur && y < tb_window.y + tb_window.height; ++y)
      for (int x = tb_window.x; x < tb_window.x + tb_window.width; ++x) {
        float sg = 0.0f;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            sg = std::max(sg, bu[bs.index(std::clamp(x + dx, 0, bw - 1), std::clamp(y + dy, 0, bh - 1))][3]);
        int a = 1;
        double sigma = 1.1 * sg * to_fine + 0.5;
        if (shared) sigma = std::min(sigma, blur_level_sigma(shared_first - 1));  // the rest is shared
        const int need = blur_reach(sigma, &a);
        if (need == 0) continue;
        align = std::max(align, a);
        const double fx0 = x * qx, fx1 = (x + 1) * qx, fy0 = y * qy, fy1 = (y + 1) * qy;
        reach_l = std::max(reach_l, need - int(std::max(0.0, std::floor(fx0 - T.x))));
        reach_r = std::max(reach_r, need - int(std::max(0.0, std::floor(T.x + T.width - fx1))));
        reach_t = std::max(reach_t, need - int(std::max(0.0, std::floor(fy0 - T.y))));
        reach_b = std::max(reach_b, need - int(std::max(0.0, std::floor(T.y + T.height - fy1))));
      }
    // The levels' windows, finest first: the finest grows by the blur's reach and the margin,
    // its corner on the blur pyramid's coarsest grid; each coarser one covers the finer.
    std::vector<PixelRect> win(static_cast<std::size_t>(n));
    {
      int x0 = std::max(0, floor_to(T.x - margin - reach_l, align));
      int y0 = std::max(0, floor_to(T.y - margin - reach_t, align));
      int x1 = std::min(FW, T.x + T.width + margin + reach_r);
      int y1 = std::min(FH, T.y + T.height + margin + reach_b);
      // A drag (the same window again, warm): the blur's reach moves with the curves, and a
      // finest window that moved would start cold (poivron 8×: 267 ms against 183). The last
      // window is kept while it holds the one needed now on its pyramid grid; a larger one
      // grows by one step of that grid per side more than needed, so that creeping growth
      // does not move it every frame.
      const PixelRect& last = last_finest_;
      const bool same_view = options.warm_start && !shared && last_full_ == std::make_pair(FW, FH) && last_window_ == T &&
                             !last.empty();
      if (same_view && last.x <= x0 && last.y <= y0 && last.x + last.width >= x1 && last.y + last.height >= y1 &&
          last.x % align == 0 && last.y % align == 0) {
        x0 = last.x, y0 = last.y, x1 = last.x + last.width, y1 = last.y + last.height;
      } else if (same_view) {
        x0 = std::max(0, x0 - align), y0 = std::max(0, y0 - align);
        x1 = std::min(FW, x1 + align), y1 = std::min(FH, y1 + align);
      }
      win[std::size_t(n - 1)] = PixelRect{x0, y0, x1 - x0, y1 - y0};
      cut = PixelRect{T.x - x0, T.y - y0, T.width, T.height};
      last_finest_ = win[std::size_t(n - 1)];
      last_full_ = {FW, FH};
      last_window_ = T;
    }
    for (int k = n - 2; k >= 1; --k)
      win[std::size_t(k)] = covering(win[std::size_t(k + 1)], sizes[std::size_t(k + 1)].first,
                                     sizes[std::size_t(k + 1)].second, sizes[std::size_t(k)].first,
                                     sizes[std::size_t(k)].second, margin + 2);
    win[0] = levels_[0].window;
    for (int k = 1; k < n; ++k) {
      const auto tk = std::chrono::steady_clock::now();
      const auto [pw, ph] = sizes[std::size_t(k - 1)];
      const auto [cw, ch] = sizes[std::size_t(k)];
      const PixelRect& pwin = win[std::size_t(k - 1)];
      const PixelRect& cwin = win[std::size_t(k)];
      Renderer& parent = *renderers_[std::size_t(k - 1)];
      Surroundings& a = around_[std::size_t(k)];
      a.system = &parent.system();
      a.solution = &parent.solution();
      // Pixel centre i of this window: (cwin.x + i + 0.5) in this image, × pw / cw in the
      // parent's, less 0.5 and the parent window's corner as the parent grid's index.
      a.ax = double(pw) / cw;
      a.bx = (cwin.x + 0.5) * a.ax - 0.5 - pwin.x;
      a.ay = double(ph) / ch;
      a.by = (cwin.y + 0.5) * a.ay - 0.5 - pwin.y;
      a.sigma_factor = float(double(cw + ch) / double(pw + ph));
      RenderOptions o = level_options(k);
      o.window = cwin;
      o.surroundings = &a;
      Renderer& r = *renderers_[std::size_t(k)];
      const Status s = k + 1 < n ? r.solve(doc, o) : r.render_into(doc, o, level_image_);
      if (!s) return s;
      levels_[std::size_t(k)].window = cwin;
      finish(r, k, tk);
    }
  }
  // The cut.
  if (out.width != T.width || out.height != T.height || out.channels != 3) out = Image(T.width, T.height, 3, pool_.get());
  for (int y = 0; y < T.height; ++y)
    std::memcpy(out.pixel(0, y), level_image_.pixel(cut.x, cut.y + y), std::size_t(T.width) * 3 * sizeof(float));
  stats_ = renderers_[std::size_t(n - 1)]->stats();
  stats_.total_ms = ms_since(t0);
  return Status::success();
}

}  // namespace dcshape
