// PointLocator: which triangle of a mesh contains a point, and its barycentric coordinates
// there — a uniform grid of triangle bounding boxes. Used to carry weights from a coarse mesh to
// a fine one (the binding's multilevel warm start).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "dcshape/model/vec2.h"

namespace dcshape {

class PointLocator {
 public:
  /// V: #V by 2 positions, F: #F by 3 vertex indices (any orientation), pixels.
  PointLocator(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

  struct Location {
    int triangle = -1;                  ///< row of F; −1 only for an empty mesh
    std::array<double, 3> bary{0, 0, 0};  ///< in [0, 1], summing to 1
  };
  /// The triangle containing p; a point outside every triangle (rounding at the boundary, or
  /// truly outside) gets the triangle nearest in its grid cell's neighbourhood, with the
  /// barycentric coordinates clamped to it.
  Location locate(Vec2 p) const;
  /// The same, trying triangle `hint` first (a row of F, or −1): a run of nearby points (along
  /// a curve) mostly falls in the triangle of the one before.
  Location locate(Vec2 p, int hint) const;

 private:
  std::array<double, 3> bary(int f, Vec2 p) const;
  const Eigen::MatrixX2d& V_;
  const Eigen::MatrixX3i& F_;
  Box2 box_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;  // CSR: triangles overlapping each cell
};

}  // namespace dcshape
