// BindMesh: the triangulation of a binding domain with the handles, the cage and the curve
// samples as constrained vertices, and the map from every curve sample to the mesh.
//
// Index: MeshOptions · BindMesh (vertices, triangles, handle vertices, cage-edge vertices) ·
// SampleMap (sample → triangle + barycentric coordinates, as a sparse matrix) · build_bind_mesh.
//
// Display coordinates (x right, y down), pixels. Meshing is CGAL's constrained Delaunay
// triangulation refined by Delaunay_mesher_2 (Shewchuk-style quality refinement), as the paper's
// Section III-A2 uses Triangle [50]; like the paper's second option the curves enter as samples,
// not as control points.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <string>
#include <vector>

#include "dcshape/mesh/domain.h"
#include "dcshape/model/document.h"
#include "dcshape/model/rig.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct MeshOptions {
  /// n, 1..100000: each segment is sampled at t = k/n, k = 0..n (Cubic::sample(n)), so it
  /// gets n + 1 samples. Named as the binding file's JSON key is; SampleMap calls the same n
  /// intervals_per_segment.
  int samples_per_segment = 100;
  /// The paper's other option (its Fig. 8): bind the control points instead of curve samples.
  /// The "samples" are then each segment's four control points (intervals_per_segment is 3 in
  /// the SampleMap) and the deformation skins them directly, without a refit.
  bool at_control_points = false;
  /// A sample closer than its merge tolerance to a vertex already placed (or to the cage
  /// boundary) is not made a vertex; it still gets weights by interpolation in its triangle.
  /// The tolerance of a sample at distance d (pixels) from the nearest handle or cage vertex is
  /// merge_tolerance + merge_growth · d, at most merge_max: the weights vary fastest near the
  /// handles and slowly far from them, so the mesh is fine where they need it and coarse where
  /// they do not. merge_growth = 0: merge_tolerance everywhere; merge_tolerance = 0 with
  /// merge_growth = 0: every sample is a vertex (the paper's mesh, Section III-A2). Defaults:
  /// see the README (binding) and bench/bind_bench --accuracy for the measurement behind them.
  double merge_tolerance = 2.0;  ///< pixels
  double merge_growth = 0.2;     ///< pixels of tolerance per pixel of distance, ≥ 0
  double merge_max = 0.0;        ///< pixels; 0: half the longest edge (max_edge / 2)
  double min_angle_deg = 20.0;  ///< quality bound, degrees (CGAL's B = sin²; ≤ 30 terminates)
  /// Longest edge allowed, pixels; ≤ 0: the domain's bounding-box diagonal / 20.
  double max_edge = 0.0;
  /// A rig with a region: the samples of the fixed paths that meet it, near those junctions,
  /// become anchors (kAnchor) where every handle's weight is 0, so the region's border follows
  /// the held junctions smoothly. false:
  /// the mesh holds the region's samples alone and only the refit holds the border's ends
  /// (docs/binding.md measures both).
  bool region_anchors = true;
  DomainOptions domain;
};

/// What made a vertex. kAnchor: a sample of a path outside the rig's region (Rig::region) near
/// a junction where it meets the region; every handle's weight is 0 there (the fixed path holds
/// the weights as a pin would: make_bbw_problem).
enum class VertexKind : unsigned char { kSteiner = 0, kHandle = 1, kCage = 2, kSample = 3, kBoundary = 4, kAnchor = 5 };

/// How far (pixels) from a junction on the region's border the samples of the fixed paths
/// there become anchors, as a multiple of the mesh's longest edge (MeshOptions::max_edge, or
/// its default: the domain's diagonal / 20).
inline constexpr double kAnchorReachEdges = 1.0;

struct BindMesh {
  Eigen::MatrixX2d V;  ///< #V by 2 vertex positions, pixels
  /// #F by 3 vertex indices; counter-clockwise in numbers (positive cross(b−a, c−a)), which is
  /// clockwise on screen since y points down.
  Eigen::MatrixX3i F;
  std::vector<VertexKind> kind;    ///< #V
  std::vector<int> handle_vertex;  ///< #handles: the vertex at each handle (rig order: cage first)
  /// #V: for a cage, the cage edge a vertex lies on (edge e joins cage vertices e and e+1 mod #C),
  /// −1 elsewhere; a cage vertex has the edge that starts there, at t = 0.
  std::vector<int> cage_edge;
  std::vector<double> cage_t;  ///< #V: parameter along cage_edge, [0, 1)
  Domain domain;
};

/// Where each curve sample sits in the mesh (with MeshOptions::at_control_points, "sample" k of
/// a segment is its control point k). Samples are numbered path by path, segment by
/// segment, k = 0..n within a segment (so a joint appears twice: end of one segment, start of
/// the next): index = segment_offset[path][segment] + k.
struct SampleMap {
  /// n: each segment is sampled at t = k/n, k = 0..n, so it has n + 1 samples (a segment's
  /// four control points with MeshOptions::at_control_points: n = 3).
  int intervals_per_segment = 0;
  std::vector<std::vector<int>> segment_offset;  ///< [path][segment] first sample index
  std::vector<Vec2> position;                  ///< #S sample positions, pixels
  std::vector<int> triangle;                   ///< #S containing triangle (row of F)
  std::vector<std::array<double, 3>> bary;     ///< #S barycentric coordinates in that triangle
  /// #S: true for a sample outside a cage; it takes the weights of the nearest point of the cage
  /// boundary (the triangle and bary then describe that point, so Σ bary·vertex ≠ position).
  std::vector<unsigned char> outside;
  /// #S by #V, row s holds sample s's barycentric coordinates: sample weights = matrix · W.
  Eigen::SparseMatrix<double, Eigen::RowMajor> matrix;

  int size() const { return int(position.size()); }
  int index(int path, int segment, int k) const { return segment_offset[path][segment] + k; }

  // Eigen 3.4's SparseMatrix has no move constructor or assignment: moving one copies it (with
  // two million samples, a hundred megabytes every time a result was passed on). These move it
  // by swapping.
  SampleMap() = default;
  SampleMap(const SampleMap&) = default;
  SampleMap& operator=(const SampleMap&) = default;
  SampleMap(SampleMap&& o) noexcept { *this = std::move(o); }
  SampleMap& operator=(SampleMap&& o) noexcept {
    intervals_per_segment = o.intervals_per_segment;
    segment_offset = std::move(o.segment_offset);
    position = std::move(o.position);
    triangle = std::move(o.triangle);
    bary = std::move(o.bary);
    outside = std::move(o.outside);
    matrix.swap(o.matrix);
    o.matrix.resize(0, 0);
    return *this;
  }
};

struct MeshResult {
  BindMesh mesh;
  SampleMap samples;
  int inserted_samples = 0;  ///< samples that became vertices
};

/// Return false to cancel; called now and then during meshing.
using CancelCheck = std::function<bool()>;

/// Triangulates the domain of `rig` over `doc`. Errors: those of make_domain (named `name`),
/// bad options, "cancelled" if `keep_going` returned false.
Result<MeshResult> build_bind_mesh(const Document& doc, const Rig& rig, const MeshOptions& options,
                                   const std::string& name = "rig", const CancelCheck& keep_going = {});

/// The domain triangulated with the handles, the cage and the boundary only, no curve samples
/// (so no sample map), refined as build_bind_mesh refines: a coarse level whose weights start
/// the solver on the fine one (BindOptions::multilevel_above_vertices).
/// With `with_samples` the curve samples are merged into it as build_bind_mesh merges them
/// (still without the sample map).
Result<BindMesh> build_mesh_only(const Document& doc, const Rig& rig, const MeshOptions& options,
                                 const std::string& name = "rig", const CancelCheck& keep_going = {},
                                 bool with_samples = false);

/// Rebuilds SampleMap::matrix from triangle and bary (after loading).
void rebuild_sample_matrix(SampleMap& map, int vertex_count, const Eigen::MatrixX3i& F);

}  // namespace dcshape
