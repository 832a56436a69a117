#include "dcshape/mesh/scalar_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dcshape {

std::vector<float> rasterize_scalar(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& f,
                                    int width, int height, double scale) {
  std::vector<float> out(std::size_t(std::max(0, width)) * std::size_t(std::max(0, height)),
                         std::numeric_limits<float>::quiet_NaN());
  if (width <= 0 || height <= 0 || !(scale > 0)) return out;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    // Triangle in grid coordinates, where pixel (x, y) has its centre at (x + 0.5, y + 0.5).
    double px[3], py[3], fv[3];
    for (int k = 0; k < 3; ++k) {
      const int v = F(t, k);
      px[k] = V(v, 0) * scale;
      py[k] = V(v, 1) * scale;
      fv[k] = f(v);
    }
    const double area = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
    if (!(std::abs(area) > 0)) continue;
    const double x_lo = std::min({px[0], px[1], px[2]}), x_hi = std::max({px[0], px[1], px[2]});
    const double y_lo = std::min({py[0], py[1], py[2]}), y_hi = std::max({py[0], py[1], py[2]});
    const int x0 = std::max(0, int(std::ceil(x_lo - 0.5))), x1 = std::min(width - 1, int(std::floor(x_hi - 0.5)));
    const int y0 = std::max(0, int(std::ceil(y_lo - 0.5))), y1 = std::min(height - 1, int(std::floor(y_hi - 0.5)));
    // Centres exactly on an edge count as inside (up to a relative 1e-12 of the area).
    const double eps = -1e-12 * std::abs(area);
    for (int y = y0; y <= y1; ++y) {
      const double cy = y + 0.5;
      for (int x = x0; x <= x1; ++x) {
        const double cx = x + 0.5;
        // Barycentric coordinates by the sub-triangles' signed areas, in the triangle's orientation.
        const double b0 = ((px[1] - cx) * (py[2] - cy) - (px[2] - cx) * (py[1] - cy)) / area;
        const double b1 = ((px[2] - cx) * (py[0] - cy) - (px[0] - cx) * (py[2] - cy)) / area;
        const double b2 = 1.0 - b0 - b1;
        if (b0 * std::abs(area) < eps || b1 * std::abs(area) < eps || b2 * std::abs(area) < eps) continue;
        out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = float(b0 * fv[0] + b1 * fv[1] + b2 * fv[2]);
      }
    }
  }
  return out;
}

}  // namespace dcshape
