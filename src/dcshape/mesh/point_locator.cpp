#include "dcshape/mesh/point_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dcshape {

PointLocator::PointLocator(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) : V_(V), F_(F) {
  for (int v = 0; v < V.rows(); ++v) box_.add(Vec2{V(v, 0), V(v, 1)});
  const int nf = int(F.rows());
  if (nf == 0) {
    start_.assign(2, 0);
    return;
  }
  // About two triangles per cell.
  const double area = std::max(box_.width() * box_.height(), 1e-12);
  cell_ = std::max(std::sqrt(2.0 * area / nf), 1e-9);
  nx_ = std::max(1, int(std::ceil(box_.width() / cell_)) + 1);
  ny_ = std::max(1, int(std::ceil(box_.height() / cell_)) + 1);
  std::vector<int> count(std::size_t(nx_) * ny_ + 1, 0);
  auto range = [&](int f, int& x0, int& x1, int& y0, int& y1) {
    Box2 b;
    for (int c = 0; c < 3; ++c) b.add(Vec2{V(F(f, c), 0), V(F(f, c), 1)});
    x0 = std::clamp(int((b.min.x - box_.min.x) / cell_), 0, nx_ - 1);
    x1 = std::clamp(int((b.max.x - box_.min.x) / cell_), 0, nx_ - 1);
    y0 = std::clamp(int((b.min.y - box_.min.y) / cell_), 0, ny_ - 1);
    y1 = std::clamp(int((b.max.y - box_.min.y) / cell_), 0, ny_ - 1);
  };
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      start_.assign(count.size(), 0);
      for (std::size_t i = 1; i < count.size(); ++i) start_[i] = start_[i - 1] + count[i - 1];
      items_.resize(std::size_t(start_.back()));
      std::fill(count.begin(), count.end(), 0);
    }
    for (int f = 0; f < nf; ++f) {
      int x0, x1, y0, y1;
      range(f, x0, x1, y0, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const std::size_t c = std::size_t(y) * nx_ + x;
          if (pass == 1) items_[std::size_t(start_[c] + count[c])] = f;
          ++count[c];
        }
    }
  }
}

std::array<double, 3> PointLocator::bary(int f, Vec2 p) const {
  const Vec2 a{V_(F_(f, 0), 0), V_(F_(f, 0), 1)}, b{V_(F_(f, 1), 0), V_(F_(f, 1), 1)}, c{V_(F_(f, 2), 0), V_(F_(f, 2), 1)};
  const double d = cross(b - a, c - a);
  if (d == 0.0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  const double l1 = cross(c - b, p - b) / d, l2 = cross(a - c, p - c) / d;
  return {l1, l2, 1.0 - l1 - l2};
}

PointLocator::Location PointLocator::locate(Vec2 p, int hint) const {
  if (hint >= 0 && hint < F_.rows()) {
    const std::array<double, 3> l = bary(hint, p);
    if (l[0] >= 0 && l[1] >= 0 && l[2] >= 0) return Location{hint, l};
  }
  return locate(p);
}

PointLocator::Location PointLocator::locate(Vec2 p) const {
  Location best;
  if (F_.rows() == 0) return best;
  const int cx = std::clamp(int((p.x - box_.min.x) / cell_), 0, nx_ - 1);
  const int cy = std::clamp(int((p.y - box_.min.y) / cell_), 0, ny_ - 1);
  double best_violation = std::numeric_limits<double>::infinity();
  // The point's cell first, then the rings around it until a containing triangle is found.
  for (int ring = 0; ring <= std::max(nx_, ny_); ++ring) {
    for (int y = cy - ring; y <= cy + ring; ++y)
      for (int x = cx - ring; x <= cx + ring; ++x) {
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring) continue;
        const std::size_t c = std::size_t(y) * nx_ + x;
        for (int k = start_[c]; k < start_[c + 1]; ++k) {
          const int f = items_[std::size_t(k)];
          const std::array<double, 3> l = bary(f, p);
          const double violation = std::max({0.0, -l[0], -l[1], -l[2]});
          if (violation < best_violation) {
            best_violation = violation;
            best.triangle = f;
            best.bary = l;
          }
        }
      }
    if (best_violation <= 1e-12 || (best.triangle >= 0 && ring >= 1)) break;
  }
  double sum = 0;
  for (double& x : best.bary) sum += (x = std::max(0.0, x));
  for (double& x : best.bary) x = sum > 0 ? x / sum : 1.0 / 3;
  return best;
}

}  // namespace dcshape
