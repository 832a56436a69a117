// Index: flattening of a path into a polyline with side values · the area of a pixel beyond a
// line · merging a band's crossings · assembling a band's Dirichlet terms and edge samples ·
// rasterize in four steps: incremental reset (reset_or_undo) · row bands (plan_bands) ·
// crossings of polyline edges with the links of the pixel grid (collect_crossings, in parallel
// over paths by cross_paths) · merge and assembly (merge_and_assemble, in parallel over row
// bands).
#include "dcshape/render/curve_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dcshape/util/big_buffer.h"

namespace dcshape {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct PolyVertex {
  double x, y;  // output pixels
  f4 left, right;
};

f4 to_f4(const Rgb& c, double blur) {
  return f4{float(c.r / 255.0), float(c.g / 255.0), float(c.b / 255.0), float(blur)};
}

// Appends the flattened polyline of `path` (scaled to output pixels of the whole image) to
// `out`. A segment whose control points all lie more than a pixel outside the grid's columns
// [x0, x1) and rows [y0, y1) is one chord: its hull, and so the chord, misses every link (a
// window of a large image flattens only the curves it shows finely).
void flatten(const Path& path, double sx, double sy, int gx0, int gy0, int gx1, int gy1,
             double blur_scale, double tol, std::vector<PolyVertex>& out) {
  const int m = path.segment_count();
  out.clear();
  // Plain roots: the coordinates are bounded (check_renderable), so squares cannot overflow,
  // and std::hypot costs 3× as much.
  auto length = [](Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); };
  for (int s = 0; s < m; ++s) {
    Cubic c = path.segment(s);
    for (Vec2& p : c.p) p = Vec2{p.x * sx, p.y * sy};
    double x0 = c.p[0].x, x1 = x0, y0 = c.p[0].y, y1 = y0;
    for (const Vec2& p : c.p) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    const bool outside = x1 < gx0 - 1.0 || x0 > gx1 + 1.0 || y1 < gy0 - 1.0 || y0 > gy1 + 1.0;
    // Chord deviation ≤ max|B''| / (8 n²) with max|B''| ≤ 6 · max second difference.
    const double d2 = std::max(length(c.p[0] - 2.0 * c.p[1] + c.p[2]), length(c.p[1] - 2.0 * c.p[2] + c.p[3]));
    int n = static_cast<int>(std::ceil(std::sqrt(6.0 * d2 / (8.0 * tol))));
    // Keep chords short too, so that side values (linear in u) are sampled finely.
    const double hull = length(c.p[1] - c.p[0]) + length(c.p[2] - c.p[1]) + length(c.p[3] - c.p[2]);
    n = outside ? 1 : std::clamp(std::max(n, static_cast<int>(std::ceil(hull / 4.0))), 1, 8192);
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

// With a = max(nx, ny) ≥ b = min(nx, ny), n · (p − centre) over the unit square is the sum of two
// independent uniform variables of widths a and b: its density is a trapezoid (rising over
// [−h, −k], flat at 1/a over [−k, k], falling over [k, h], with h = (a + b)/2, k = (a − b)/2).
// The area beyond the line n · (p − centre) = d is the density's tail beyond d: a trapezoid of
// the square while the line crosses two opposite sides (|d| ≤ k), a corner triangle with legs
// (h − d)/a and (h − d)/b after.
double pixel_area_beyond_line(double distance, double nx, double ny) {
  const double a = std::max(nx, ny), b = std::min(nx, ny);
  const double d = std::fabs(distance);
  const double h = 0.5 * (a + b), k = 0.5 * (a - b);
  double beyond;  // the area beyond the line at distance |d|
  if (d >= h) {
    beyond = 0.0;
  } else if (d <= k) {
    beyond = 0.5 - d / a;  // a ≥ 1/√2
  } else {
    const double c = h - d;
    beyond = c * c / (2.0 * a * b);  // b > 0 here: d ≤ k = h when b = 0
  }
  return distance >= 0.0 ? beyond : 1.0 - beyond;
}

// Merges the band's pending crossings of every path chunk, in chunk (= path) order: for each
// link the crossings nearest to its two pixels; cuts the link and marks its pixels in the
// band's bitmap (a south link's lower pixel on the band's last row is the next band's, which
// finds it by itself).
void CurveRasterizer::merge_band(Band& band, int b, GridSystem& sys) {
  const std::size_t stride = std::size_t(sys.stride);
  const int y0 = band_start_[std::size_t(b)], y1 = band_start_[std::size_t(b) + 1];
  const std::size_t base = std::size_t(y0 + 1) * stride;  // bit 0 of the band's bitmap
  const std::size_t end = std::size_t(y1 + 1) * stride;
  band.mark.resize((end - base + 63) / 64, 0);  // all zero between calls
  auto mark = [&](std::size_t p) { band.set_mark(p - base); };
  band.crossings.clear();
  for (auto& chunk : pending_) {
    for (const Pending& pc : chunk[std::size_t(b)].items) {
      const auto idx = static_cast<std::int32_t>(band.crossings.size());
      band.crossings.push_back(pc.crossing);
      const std::size_t link = pc.link;
      LinkBest& lb = best_[link];
      std::int32_t& best_a = pc.horizontal ? lb.xa : lb.ya;
      std::int32_t& best_b = pc.horizontal ? lb.xb : lb.yb;
      if (best_a < 0 && best_b < 0) {
        (pc.horizontal ? sys.wx : sys.wy)[link] = 0.0f;
        mark(link);
        const std::size_t far = pc.horizontal ? link + 1 : link + stride;
        if (far < end) mark(far);
      }
      const float th = pc.crossing.theta_a;
      if (best_a < 0 || th < band.crossings[std::size_t(best_a)].theta_a) best_a = idx;
      if (best_b < 0 || th > band.crossings[std::size_t(best_b)].theta_a) best_b = idx;
    }
  }
}

// The pixels of the band's first row below a cut link of the band above (merged before) join
// the band's bitmap; the bitmap then counts the band's pixels next to a cut link.
std::size_t CurveRasterizer::count_band(Band& band, int b, const GridSystem& sys) {
  const std::size_t stride = std::size_t(sys.stride);
  const int y0 = band_start_[std::size_t(b)];
  const std::size_t base = std::size_t(y0 + 1) * stride;
  if (y0 > 0)
    for (int x = 0; x < sys.width; ++x) {
      const std::size_t p = sys.index(x, y0);
      if (best_[p - stride].yb >= 0) band.set_mark(p - base);
    }
  std::size_t n = 0;
  for (std::uint64_t w : band.mark) n += std::size_t(__builtin_popcountll(w));
  return n;
}

// Dirichlet terms and edge coverage of the band's pixels next to a cut link. Each pixel is
// done once, from its four links in a fixed order; it reads the best crossings of links in
// the band above too (merged before), and writes only its own pixel and its edge sample, the
// band's samples in pixel order from `first` on (straight into the coverage: a list per band
// to be copied after took 40 % of the assembly).
void CurveRasterizer::assemble_band(Band& band, int b, const RasterOptions& opt, GridSystem& sys,
                                    EdgeCoverage& cov, std::size_t first) {
  const std::size_t stride = std::size_t(sys.stride);
  const float min_theta = float(opt.min_theta);
  const int y0 = band_start_[std::size_t(b)];
  const std::vector<Crossing>& own = band.crossings;
  const std::vector<Crossing>& above =
      b > 0 ? bands_[std::size_t(b - 1)].crossings : band.crossings;
  const std::size_t first_row_end = sys.index(0, y0) + stride;  // pixels before it: row y0
  EdgeSample best;  // of the pixel being done
  const Crossing* nearest = nullptr;  // the crossing that gave best.distance
  auto impose = [&](std::size_t pixel, std::size_t across, const Crossing& c, bool pixel_is_a) {
    const float theta = std::max(pixel_is_a ? c.theta_a : 1.0f - c.theta_a, min_theta);
    const bool pixel_left = pixel_is_a == c.a_is_left;
    const bool own_has = pixel_left ? c.has_left : c.has_right;
    const bool other_has = pixel_left ? c.has_right : c.has_left;
    if (own_has) {
      const float w = 1.0f / theta;
      const f4 value = pixel_left ? c.left : c.right;
      sys.dir[pixel] += w;
      sys.rhs[pixel] += w * value;
      if (record_terms_) band.terms.push_back(DirichletTerm{std::uint32_t(pixel), w, value});
    }
    const float dist = theta * c.normal;
    if (dist < best.distance) {
      best.distance = dist;
      nearest = &c;
      best.other = other_has ? (pixel_left ? c.right : c.left) : f4{0, 0, 0, -1};
      best.neighbour = static_cast<std::int32_t>(across);
    }
  };
  // The west, east and south links of a band's pixel are the band's; the north link of its first
  // row is the band above's.
  auto pixel_done = [&](std::size_t p) {
    best.distance = kInf;
    const LinkBest& west = best_[p - 1];
    const LinkBest& here = best_[p];
    const LinkBest& north = best_[p - stride];
    if (west.xb >= 0) impose(p, p - 1, own[std::size_t(west.xb)], false);
    if (here.xa >= 0) impose(p, p + 1, own[std::size_t(here.xa)], true);
    if (north.yb >= 0)
      impose(p, p - stride, (p < first_row_end ? above : own)[std::size_t(north.yb)], false);
    if (here.ya >= 0) impose(p, p + stride, own[std::size_t(here.ya)], true);
    // Every marked pixel has a cut link, so a finite distance (count_band counted it).
    best.coverage =
        float(pixel_area_beyond_line(best.distance, nearest->normal, nearest->normal_across));
    cov.samples[first] = best;
    cov.slot[p] = static_cast<std::int32_t>(first++);
  };
  // The pixels next to a cut link were marked in a bitmap of the band's rows by merge_band and
  // count_band and are now done in index order (once each, and walking the grid's arrays
  // forward instead of in path order).
  const std::size_t base = std::size_t(y0 + 1) * stride;
  band.terms.clear();
  for (std::size_t w = 0; w < band.mark.size(); ++w) {
    std::uint64_t bits = band.mark[w];
    if (bits == 0) continue;
    band.mark[w] = 0;
    while (bits != 0) {
      const std::size_t p = base + w * 64 + std::size_t(__builtin_ctzll(bits));
      band.touched_pixels.push_back(p);
      pixel_done(p);
      bits &= bits - 1;
    }
  }
}

std::vector<DirichletTerm> CurveRasterizer::recorded_terms() const {
  std::vector<DirichletTerm> all;
  std::size_t n = 0;
  for (const Band& band : bands_) n += band.terms.size();
  all.reserve(n);
  for (const Band& band : bands_) all.insert(all.end(), band.terms.begin(), band.terms.end());
  return all;
}

void CurveRasterizer::release_memory() {
  std::vector<LinkBest>().swap(best_);
  std::vector<Band>().swap(bands_);
  decltype(pending_)().swap(pending_);
  width_ = height_ = 0;  // the next call starts over
}

// The system and coverage at the output size: rebuilt when the size changed (or after
// release_memory), else with the previous call's cuts undone (each band its own links and
// pixels). Those pixels become changed_pixels(); the bands' pixel lists are then emptied.
void CurveRasterizer::reset_or_undo(int W, int H, GridSystem& sys, EdgeCoverage& cov,
                                    ThreadPool* pool) {
  const std::size_t n = std::size_t(W + 2) * (H + 2);
  if (sys.width != W || sys.height != H || width_ != W || height_ != H ||
      cov.slot.size() != n) {
    sys.reset(W, H, pool);
    assign_big(best_, n, LinkBest{}, pool);
    assign_big(cov.slot, n, std::int32_t(-1), pool);
    bands_.clear();
    changed_.clear();
    width_ = W;
    height_ = H;
    reset_ = true;
  } else {
    reset_ = false;
    // Undo the previous frame's cuts only (each band its own links and pixels).
    changed_.clear();
    for (const Band& band : bands_)
      changed_.insert(changed_.end(), band.touched_pixels.begin(), band.touched_pixels.end());
    // Every cut link belongs to a touched pixel (a pixel owns its east and south links), so
    // the band's pixel list, in index order, finds them all.
    auto undo = [&](Band& band) {
      for (std::size_t p : band.touched_pixels) {
        LinkBest& lb = best_[p];
        if (lb.xa >= 0 || lb.xb >= 0) sys.wx[p] = 1.0f;
        if (lb.ya >= 0 || lb.yb >= 0) sys.wy[p] = 1.0f;
        lb = LinkBest{};
        sys.dir[p] = 0.0f;
        sys.rhs[p] = f4{0, 0, 0, 0};
        cov.slot[p] = -1;
      }
    };
    if (pool != nullptr && bands_.size() > 1 && changed_.size() > 4096) {
      pool->parallel_for(std::int64_t(bands_.size()), [&](std::int64_t a, std::int64_t b) {
        for (std::int64_t k = a; k < b; ++k) undo(bands_[std::size_t(k)]);
      });
    } else {
      for (Band& band : bands_) undo(band);
    }
  }
  for (Band& band : bands_) band.touched_pixels.clear();
}

// One band of rows per thread, as many rows as the pool would give each thread now (it follows
// their measured speeds), none empty.
void CurveRasterizer::plan_bands(int H, ThreadPool* pool) {
  const int threads = pool != nullptr ? pool->size() : 1;
  const int nbands = std::max(1, std::min(threads, H));
  band_start_.resize(std::size_t(nbands) + 1);
  const bool one_per_thread = pool != nullptr && nbands == threads;
  for (int b = 0; b <= nbands; ++b)
    band_start_[std::size_t(b)] =
        one_per_thread ? int(pool->planned_begin(H, b)) : int(std::int64_t(H) * b / nbands);
  row_band_.resize(std::size_t(H));
  for (int b = 0; b < nbands; ++b)
    for (int y = band_start_[std::size_t(b)]; y < band_start_[std::size_t(b) + 1]; ++y) row_band_[std::size_t(y)] = b;
  if (bands_.size() != std::size_t(nbands)) bands_.resize(std::size_t(nbands));
}

// Crossings of paths [p0, p1), in path order, into `out` (one list per band). Pure: runs on any
// thread.
void CurveRasterizer::collect_crossings(const Document& doc, const RasterOptions& opt,
                                        std::size_t p0, std::size_t p1,
                                        std::vector<PendingList>& out) const {
  const int W = opt.width, H = opt.height;
  const double sx = opt.scale_x > 0 ? opt.scale_x : doc.width > 0 ? double(W) / doc.width : 1.0;
  const double sy = opt.scale_y > 0 ? opt.scale_y : doc.height > 0 ? double(H) / doc.height : 1.0;
  const double blur_scale = 0.5 * (sx + sy);
  const std::size_t stride = std::size_t(W) + 2;
  // Crossings are found in the whole image's pixel coordinates (the same arithmetic for a
  // window as for the whole render, so that both cut the same links at the same distances);
  // (i, j) below are whole-image pixel indices, the grid's pixel is (i − ox, j − oy).
  const int ox = opt.offset_x, oy = opt.offset_y;
  auto index = [stride, ox, oy](int x, int y) { return std::size_t(y - oy + 1) * stride + std::size_t(x - ox + 1); };
  std::vector<PolyVertex> poly;
  for (std::size_t pi = p0; pi < p1; ++pi) {
    const Path& path = doc.paths[pi];
    if (path.segment_count() == 0) continue;
    flatten(path, sx, sy, ox, oy, ox + W, oy + H, blur_scale, opt.flatten_tolerance, poly);
    const bool has_left = !path.left_neumann, has_right = !path.right_neumann;
    for (std::size_t e = 0; e + 1 < poly.size(); ++e) {
      const PolyVertex& a = poly[e];
      const PolyVertex& b = poly[e + 1];
      const double dx = b.x - a.x, dy = b.y - a.y;
      // The plain root (std::hypot, which guards against overflow, costs 3× as much); hypot
      // only where the squares overflow (coordinates beyond 1e154, never from the readers).
      double len = std::sqrt(dx * dx + dy * dy);
      if (!std::isfinite(len)) len = std::hypot(dx, dy);
      if (len == 0.0) continue;
      // Crossings with the vertical lines x = i + 0.5 cut the vertical links (i, j)–(i, j+1).
      // A line counts when a and b lie strictly on different sides of it (half-open rule).
      if (dx != 0.0) {
        const double lo = std::min(a.x, b.x), hi = std::max(a.x, b.x);
        const int i0 = std::max(ox, static_cast<int>(std::ceil(lo - 0.5)));
        const int i1 = std::min(ox + W - 1, static_cast<int>(std::floor(hi - 0.5)));
        for (int i = i0; i <= i1; ++i) {
          const double X = i + 0.5;
          if ((a.x < X) == (b.x < X)) continue;
          const double t = (X - a.x) / dx;
          const double Y = a.y + t * dy;
          const int j = static_cast<int>(std::floor(Y - 0.5));
          if (j < oy || j + 1 >= oy + H) continue;
          Crossing c;
          c.theta_a = float(Y - (j + 0.5));
          c.normal = float(std::fabs(dx) / len);  // |n · (0, 1)| with n ⟂ (dx, dy)
          c.normal_across = float(std::fabs(dy) / len);
          c.a_is_left = dx > 0.0;                 // the upper pixel is on the left going right
          c.has_left = has_left;
          c.has_right = has_right;
          const float tf = float(t);
          c.left = a.left + tf * (b.left - a.left);
          c.right = a.right + tf * (b.right - a.right);
          out[std::size_t(band_of_row(j - oy))].items.push_back({false, index(i, j), c});
        }
      }
      // Crossings with the horizontal lines y = j + 0.5 cut the links (i, j)–(i+1, j).
      if (dy != 0.0) {
        const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
        const int j0 = std::max(oy, static_cast<int>(std::ceil(lo - 0.5)));
        const int j1 = std::min(oy + H - 1, static_cast<int>(std::floor(hi - 0.5)));
        for (int j = j0; j <= j1; ++j) {
          const double Y = j + 0.5;
          if ((a.y < Y) == (b.y < Y)) continue;
          const double t = (Y - a.y) / dy;
          const double X = a.x + t * dx;
          const int i = static_cast<int>(std::floor(X - 0.5));
          if (i < ox || i + 1 >= ox + W) continue;
          Crossing c;
          c.theta_a = float(X - (i + 0.5));
          c.normal = float(std::fabs(dy) / len);
          c.normal_across = float(std::fabs(dx) / len);
          c.a_is_left = dy < 0.0;  // the left pixel is on the left going up the screen
          c.has_left = has_left;
          c.has_right = has_right;
          const float tf = float(t);
          c.left = a.left + tf * (b.left - a.left);
          c.right = a.right + tf * (b.right - a.right);
          out[std::size_t(band_of_row(j - oy))].items.push_back({true, index(i, j), c});
        }
      }
    }
  }
}

// Paths are flattened and crossed in parallel (64 paths or more), each chunk of paths sorting
// its crossings into the bands' lists of pending_.
void CurveRasterizer::cross_paths(const Document& doc, const RasterOptions& opt, ThreadPool* pool) {
  const int threads = pool != nullptr ? pool->size() : 1;
  const std::size_t np = doc.paths.size();
  const int chunks = (threads > 1 && np >= 64) ? threads : 1;
  if (pending_.size() != std::size_t(chunks)) pending_.resize(std::size_t(chunks));
  for (auto& chunk : pending_) {
    chunk.resize(bands_.size());
    for (auto& v : chunk) v.items.clear();
  }
  if (chunks == 1) {
    collect_crossings(doc, opt, 0, np, pending_[0]);
  } else {
    pool->parallel_for(std::int64_t(np), [&](std::int64_t a, std::int64_t b) {
      collect_crossings(doc, opt, std::size_t(a), std::size_t(b),
                        pending_[std::size_t(pool->chunk_index(std::int64_t(np), a))]);
    });
  }
}

// Each band merges its crossings in chunk (= path) order, counts its pixels next to a cut link
// and assembles them, the bands in parallel; their edge samples follow one another in
// coverage.samples. Then the crossing count and the changed pixels.
void CurveRasterizer::merge_and_assemble(const RasterOptions& opt, GridSystem& sys,
                                         EdgeCoverage& cov, ThreadPool* pool) {
  const int nbands = int(bands_.size());
  auto for_bands = [&](auto&& body) {
    if (nbands == 1) {
      body(0);
    } else {
      pool->parallel_for(nbands, [&](std::int64_t a, std::int64_t b) {
        for (std::int64_t k = a; k < b; ++k) body(int(k));
      });
    }
  };
  for_bands([&](int b) { merge_band(bands_[std::size_t(b)], b, sys); });
  // The bands' edge samples, one after the other: each band's count first, then its samples
  // and each pixel's slot.
  std::vector<std::size_t> first(bands_.size() + 1, 0);
  for_bands([&](int b) { first[std::size_t(b) + 1] = count_band(bands_[std::size_t(b)], b, sys); });
  for (std::size_t b = 0; b < bands_.size(); ++b) first[b + 1] += first[b];
  cov.samples.resize(first.back());
  for_bands([&](int b) { assemble_band(bands_[std::size_t(b)], b, opt, sys, cov, first[std::size_t(b)]); });
  crossing_count_ = 0;
  for (const Band& band : bands_) {
    crossing_count_ += band.crossings.size();
    changed_.insert(changed_.end(), band.touched_pixels.begin(), band.touched_pixels.end());
  }
}

void CurveRasterizer::rasterize(const Document& doc, const RasterOptions& opt, GridSystem& sys,
                                EdgeCoverage& cov, ThreadPool* pool) {
  reset_or_undo(opt.width, opt.height, sys, cov, pool);
  plan_bands(opt.height, pool);
  cross_paths(doc, opt, pool);
  merge_and_assemble(opt, sys, cov, pool);
}

}  // namespace dcshape
