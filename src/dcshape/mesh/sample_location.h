// Where points of a document's curves sit in a binding mesh made before: the same placement as
// build_bind_mesh gives its own samples, for curve points it never saw (a refit's samples on a
// split segment, the dense points that measure a refit's error).
//
// Index: CageBoundaryLocator · MeshPointLocator · locate_curve_samples.
//
// A point inside the domain gets the triangle that contains it and its barycentric coordinates
// there, so its weights are the mesh's piecewise-linear interpolation. A point outside a cage
// gets the weights of the nearest point of the cage boundary (constant along the normal), which
// the cage-edge constraints make linear between the mesh vertices on that edge.
#pragma once

#include <array>
#include <memory>
#include <unordered_map>
#include <vector>

#include "dcshape/mesh/bind_mesh.h"
#include "dcshape/mesh/point_locator.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

/// The mesh triangle and barycentric coordinates of the point of a cage boundary nearest p.
class CageBoundaryLocator {
 public:
  /// `mesh` must be a cage mesh (mesh.domain.is_cage) and outlive the locator.
  explicit CageBoundaryLocator(const BindMesh& mesh);
  /// p anywhere, pixels. The triangle is the one on the boundary edge (between two mesh
  /// vertices of one cage edge) that holds the nearest boundary point; the coordinates are
  /// non-zero only at that edge's two vertices.
  PointLocator::Location locate(Vec2 p) const;

 private:
  const BindMesh& mesh_;
  std::unordered_map<std::uint64_t, int> boundary_edge_triangle_;  // mesh edge key → row of F
  std::vector<std::vector<std::pair<double, int>>> on_edge_;        // [cage edge] (t, vertex), sorted
};

/// Any point's place in a binding mesh, as build_bind_mesh places its samples (see above).
class MeshPointLocator {
 public:
  /// `mesh` must outlive the locator.
  explicit MeshPointLocator(const BindMesh& mesh);
  /// p, pixels; *outside (if given) is set when p lies outside a cage; `hint`: a triangle to
  /// try first (PointLocator::locate), e.g. the last point's. Thread-safe.
  PointLocator::Location locate(Vec2 p, bool* outside = nullptr, int hint = -1) const;

 private:
  const BindMesh& mesh_;
  PointLocator inside_;
  std::unique_ptr<CageBoundaryLocator> cage_;
};

/// The samples of every segment of `doc` at t = k/n, k = 0..n (n ≥ 1), placed in `mesh` (which
/// may have been made for another document with the same domain): a SampleMap laid out like
/// build_bind_mesh's (path by path, segment by segment, n + 1 samples each), with its matrix.
/// Points outside a cage are marked `outside`. Runs on `pool` if given.
SampleMap locate_curve_samples(const Document& doc, int n, const BindMesh& mesh, ThreadPool* pool = nullptr);

}  // namespace dcshape
