// The reference rasterizer of the tests (see the header).
// Index: flattening of a path into a polyline with side values · crossings of polyline edges
// with the links of the pixel grid · assembly of cuts and Dirichlet terms · incremental reset.
#include "render/serial_curve_raster_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dcshape/util/big_buffer.h"

namespace dcshape::testing {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct PolyVertex {
  double x, y;  // output pixels
  f4 left, right;
};

f4 to_f4(const Rgb& c, double blur) {
  return f4{float(c.r / 255.0), float(c.g / 255.0), float(c.b / 255.0), float(blur)};
}

// Appends the flattened polyline of `path` (scaled to output pixels) to `out`.
void flatten(const Path& path, double sx, double sy, double blur_scale, double tol,
             std::vector<PolyVertex>& out) {
  const int m = path.segment_count();
  out.clear();
  for (int s = 0; s < m; ++s) {
    Cubic c = path.segment(s);
    for (Vec2& p : c.p) p = Vec2{p.x * sx, p.y * sy};
    // Chord deviation ≤ max|B''| / (8 n²) with max|B''| ≤ 6 · max second difference.
    const double d2 = std::max(norm(c.p[0] - 2.0 * c.p[1] + c.p[2]), norm(c.p[1] - 2.0 * c.p[2] + c.p[3]));
    int n = static_cast<int>(std::ceil(std::sqrt(6.0 * d2 / (8.0 * tol))));
    // Keep chords short too, so that side values (linear in u) are sampled finely.
    const double hull = norm(c.p[1] - c.p[0]) + norm(c.p[2] - c.p[1]) + norm(c.p[3] - c.p[2]);
    n = std::clamp(std::max(n, static_cast<int>(std::ceil(hull / 4.0))), 1, 8192);
    for (int k = (s == 0 ? 0 : 1); k <= n; ++k) {
      const double t = double(k) / n;
      const double u = s + t;
      const Vec2 p = c.eval(t);
      const double blur = path.blur_at(u) * blur_scale;
      out.push_back(PolyVertex{p.x, p.y, to_f4(path.left_color(u), blur), to_f4(path.right_color(u), blur)});
    }
  }
}

}  // namespace

void SerialCurveRasterizer::add_crossing(bool horizontal_link, std::size_t link, const Crossing& c) {
  const auto idx = static_cast<std::int32_t>(crossings_.size());
  crossings_.push_back(c);
  auto& best_a = horizontal_link ? best_xa_ : best_ya_;
  auto& best_b = horizontal_link ? best_xb_ : best_yb_;
  auto& touched = horizontal_link ? touched_x_ : touched_y_;
  if (best_a[link] < 0 && best_b[link] < 0) touched.push_back(link);
  if (best_a[link] < 0 || c.theta_a < crossings_[std::size_t(best_a[link])].theta_a) best_a[link] = idx;
  if (best_b[link] < 0 || c.theta_a > crossings_[std::size_t(best_b[link])].theta_a) best_b[link] = idx;
}

void SerialCurveRasterizer::rasterize(const Document& doc, const RasterOptions& opt, GridSystem& sys,
                                DenseEdgeCoverage& cov, ThreadPool* pool) {
  const int W = opt.width, H = opt.height;
  const std::size_t n = std::size_t(W + 2) * (H + 2);
  if (sys.width != W || sys.height != H || width_ != W || height_ != H ||
      cov.distance.size() != n) {
    sys.reset(W, H);
    assign_big(best_xa_, n, std::int32_t(-1));
    assign_big(best_xb_, n, std::int32_t(-1));
    assign_big(best_ya_, n, std::int32_t(-1));
    assign_big(best_yb_, n, std::int32_t(-1));
    assign_big(cov.distance, n, kInf);
    assign_big(cov.other, n, f4{0, 0, 0, 0});
    assign_big(cov.neighbour, n, std::int32_t(-1));
    touched_x_.clear();
    touched_y_.clear();
    touched_pixels_.clear();
    changed_.clear();
    width_ = W;
    height_ = H;
    reset_ = true;
  } else {
    reset_ = false;
    // Undo the previous frame's cuts only.
    for (std::size_t k : touched_x_) {
      sys.wx[k] = 1.0f;
      best_xa_[k] = best_xb_[k] = -1;
    }
    for (std::size_t k : touched_y_) {
      sys.wy[k] = 1.0f;
      best_ya_[k] = best_yb_[k] = -1;
    }
    changed_ = touched_pixels_;
    for (std::size_t p : touched_pixels_) {
      sys.dir[p] = 0.0f;
      sys.rhs[p] = f4{0, 0, 0, 0};
      cov.distance[p] = kInf;
      cov.neighbour[p] = -1;
    }
    touched_x_.clear();
    touched_y_.clear();
    touched_pixels_.clear();
  }
  crossings_.clear();

  const double sx = doc.width > 0 ? double(W) / doc.width : 1.0;
  const double sy = doc.height > 0 ? double(H) / doc.height : 1.0;
  const double blur_scale = 0.5 * (sx + sy);
  const std::size_t stride = std::size_t(W) + 2;
  auto index = [stride](int x, int y) { return std::size_t(y + 1) * stride + std::size_t(x + 1); };

  // Crossings of paths [p0, p1), in path order, into `out`. Pure: runs on any thread.
  auto collect = [&](std::size_t p0, std::size_t p1, std::vector<Pending>& out) {
  std::vector<PolyVertex> poly;
  for (std::size_t pi = p0; pi < p1; ++pi) {
    const Path& path = doc.paths[pi];
    if (path.segment_count() == 0) continue;
    flatten(path, sx, sy, blur_scale, opt.flatten_tolerance, poly);
    const bool has_left = !path.left_neumann, has_right = !path.right_neumann;
    for (std::size_t e = 0; e + 1 < poly.size(); ++e) {
      const PolyVertex& a = poly[e];
      const PolyVertex& b = poly[e + 1];
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double len = std::hypot(dx, dy);
      if (len == 0.0) continue;
      // Crossings with the vertical lines x = i + 0.5 cut the vertical links (i, j)–(i, j+1).
      // A line counts when a and b lie strictly on different sides of it (half-open rule).
      if (dx != 0.0) {
        const double lo = std::min(a.x, b.x), hi = std::max(a.x, b.x);
        const int i0 = std::max(0, static_cast<int>(std::ceil(lo - 0.5)));
        const int i1 = std::min(W - 1, static_cast<int>(std::floor(hi - 0.5)));
        for (int i = i0; i <= i1; ++i) {
          const double X = i + 0.5;
          if ((a.x < X) == (b.x < X)) continue;
          const double t = (X - a.x) / dx;
          const double Y = a.y + t * dy;
          const int j = static_cast<int>(std::floor(Y - 0.5));
          if (j < 0 || j + 1 >= H) continue;
          Crossing c;
          c.theta_a = float(Y - (j + 0.5));
          c.normal = float(std::fabs(dx) / len);  // |n · (0, 1)| with n ⟂ (dx, dy)
          c.a_is_left = dx > 0.0;                  // the upper pixel is on the left going right
          c.has_left = has_left;
          c.has_right = has_right;
          const float tf = float(t);
          c.left = a.left + tf * (b.left - a.left);
          c.right = a.right + tf * (b.right - a.right);
          out.push_back({false, index(i, j), c});
        }
      }
      // Crossings with the horizontal lines y = j + 0.5 cut the links (i, j)–(i+1, j).
      if (dy != 0.0) {
        const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
        const int j0 = std::max(0, static_cast<int>(std::ceil(lo - 0.5)));
        const int j1 = std::min(H - 1, static_cast<int>(std::floor(hi - 0.5)));
        for (int j = j0; j <= j1; ++j) {
          const double Y = j + 0.5;
          if ((a.y < Y) == (b.y < Y)) continue;
          const double t = (Y - a.y) / dy;
          const double X = a.x + t * dx;
          const int i = static_cast<int>(std::floor(X - 0.5));
          if (i < 0 || i + 1 >= W) continue;
          Crossing c;
          c.theta_a = float(X - (i + 0.5));
          c.normal = float(std::fabs(dy) / len);
          c.a_is_left = dy < 0.0;  // the left pixel is on the left going up the screen
          c.has_left = has_left;
          c.has_right = has_right;
          const float tf = float(t);
          c.left = a.left + tf * (b.left - a.left);
          c.right = a.right + tf * (b.right - a.right);
          out.push_back({true, index(i, j), c});
        }
      }
    }
  }
  };

  // Paths are flattened and crossed in parallel; the crossings are then merged in path order,
  // so the result does not depend on the number of threads.
  const std::size_t np = doc.paths.size();
  const int chunks = (pool != nullptr && np >= 64) ? pool->size() : 1;
  if (pending_.size() < std::size_t(chunks)) pending_.resize(std::size_t(chunks));
  for (auto& v : pending_) v.clear();
  if (chunks == 1) {
    collect(0, np, pending_[0]);
  } else {
    pool->parallel_for(std::int64_t(np), [&](std::int64_t a, std::int64_t b) {
      collect(std::size_t(a), std::size_t(b), pending_[std::size_t(pool->chunk_index(std::int64_t(np), a))]);
    });
  }
  for (int k = 0; k < chunks; ++k)
    for (const Pending& c : pending_[std::size_t(k)]) add_crossing(c.horizontal, c.link, c.crossing);

  // Assemble: cut the links, add the Dirichlet terms, record edge coverage.
  const float min_theta = float(opt.min_theta);
  auto impose = [&](std::size_t pixel, std::size_t across, const Crossing& c, bool pixel_is_a) {
    const float theta = std::max(pixel_is_a ? c.theta_a : 1.0f - c.theta_a, min_theta);
    const bool pixel_left = pixel_is_a == c.a_is_left;
    const bool own_has = pixel_left ? c.has_left : c.has_right;
    const bool other_has = pixel_left ? c.has_right : c.has_left;
    if (sys.dir[pixel] == 0.0f && cov.distance[pixel] == kInf) touched_pixels_.push_back(pixel);
    if (own_has) {
      const float w = 1.0f / theta;
      sys.dir[pixel] += w;
      sys.rhs[pixel] += w * (pixel_left ? c.left : c.right);
    }
    const float dist = theta * c.normal;
    if (dist < cov.distance[pixel]) {
      cov.distance[pixel] = dist;
      if (other_has) {
        cov.other[pixel] = pixel_left ? c.right : c.left;
      } else {
        cov.other[pixel] = f4{0, 0, 0, -1};
      }
      cov.neighbour[pixel] = static_cast<std::int32_t>(across);
    }
  };
  for (std::size_t k : touched_x_) {
    sys.wx[k] = 0.0f;
    impose(k, k + 1, crossings_[std::size_t(best_xa_[k])], true);
    impose(k + 1, k, crossings_[std::size_t(best_xb_[k])], false);
  }
  for (std::size_t k : touched_y_) {
    sys.wy[k] = 0.0f;
    impose(k, k + stride, crossings_[std::size_t(best_ya_[k])], true);
    impose(k + stride, k, crossings_[std::size_t(best_yb_[k])], false);
  }
  changed_.insert(changed_.end(), touched_pixels_.begin(), touched_pixels_.end());
}

}  // namespace dcshape::testing
