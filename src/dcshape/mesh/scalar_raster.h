// Rasterizing a piecewise-linear scalar over a triangle mesh into a pixel grid: what the editor's
// weights overlay shows (one handle's weight function, on the mesh as it is deformed now).
//
// Index: rasterize_scalar.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dcshape {

/// Samples the function that is linear on each triangle of (V, F) and takes the value f(v) at
/// vertex v, at every pixel centre of a `width` × `height` grid: pixel (x, y) samples the point
/// ((x + 0.5) / scale, (y + 0.5) / scale) in V's units (canvas pixels; scale = grid pixels per
/// canvas pixel, > 0). V: #V by 2, F: #F by 3 vertex indices (either orientation, degenerate
/// triangles skipped), f: #V values. Returns width·height values in row-major order (row y at
/// y·width); NaN where no triangle covers the pixel centre. A centre on an edge shared by two
/// triangles takes either one's value (they agree). Cost: the sum of the triangles' bounding
/// boxes in pixels.
std::vector<float> rasterize_scalar(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& f,
                                    int width, int height, double scale = 1.0);

}  // namespace dcshape
