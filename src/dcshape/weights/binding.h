// Binding: a rig bound to a document — the mesh, every vertex's and every sample's weights, the
// options used and a fingerprint of what was bound, so that a binding cached beside the rig can
// be reused until the document's geometry or the handles' rest positions change.
//
// Index: BindOptions · BindProgress · Binding · bind (the paper's precomputation step) ·
// geometry_fingerprint · save_binding / load_binding (the .dcbind file, see below).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <functional>
#include <string>

#include "dcshape/mesh/bind_mesh.h"
#include "dcshape/model/rig.h"
#include "dcshape/weights/bbw.h"
#include "dcshape/weights/bbw_joint.h"
#include "dcshape/weights/bbw_solver.h"

namespace dcshape {

/// How the weights come to sum to one at every vertex.
enum class PartitionOfUnity {
  kNormalize,  ///< each handle's QP alone, rows scaled to sum to one afterwards (the default)
  kJoint,      ///< one QP over all handles with Σ w = 1 as a constraint (weights/bbw_joint.h)
};

struct BindOptions {
  MeshOptions mesh;
  BbwSolverOptions solver;
  /// Normalize (default) or solve jointly: see the README (binding) for the measured difference
  /// in the deformed curves and the cost of the joint solve.
  PartitionOfUnity partition = PartitionOfUnity::kNormalize;
  /// Start the weights from a coarser mesh's solution (merge tolerances three times larger)
  /// when the mesh has more than this many vertices: the same optimum in fewer active-set
  /// iterations (see bench/bind_bench). ≤ 0: never.
  int multilevel_above_vertices = 1000;
};

/// What bind is doing: stage "meshing" (index = total = 0) or "weights" (handle `index` of
/// `total` done). Return false to cancel.
struct BindStage {
  const char* stage = "";
  int index = 0;
  int total = 0;
};
using BindProgress = std::function<bool(const BindStage&)>;

/// Quality and cost figures of a bind (not saved).
struct BindReport {
  double mesh_seconds = 0;
  double weights_seconds = 0;
  double factor_seconds = 0;
  /// Of the weights the deformation uses: the per-handle QPs' solutions before normalizing
  /// (kNormalize), or the joint QP (kJoint, kkt_residual_joint).
  KktReport kkt;
  /// max |Σ_i w_i − 1| over vertices before normalizing (kNormalize); after the joint solve,
  /// rounding only.
  double max_row_sum_error = 0;
  int joint_iterations = 0;        ///< kJoint: active-set iterations of the joint QP
  double min_weight = 0, max_weight = 0;  ///< after normalizing
  int inserted_samples = 0;        ///< distinct mesh vertices made from samples
  std::vector<int> iterations;     ///< #handles active-set iterations (the fine mesh)
  int coarse_vertices = 0;         ///< vertices of the multilevel start's mesh, 0 if none
  int warm_handles = 0;            ///< handles started from the previous binding's weights
  int fallback_handles = 0;        ///< handles the primal active-set method finished
};

struct Binding {
  BindMesh mesh;
  SampleMap samples;
  /// #V by #handles, rows normalized to sum to one (partition of unity), in [0, 1].
  Eigen::MatrixXd vertex_weights;
  /// #V by #handles: the QPs' solutions before normalizing (kNormalize; the same as
  /// vertex_weights for kJoint), the best start for a later bind(..., previous). Not saved:
  /// empty for a binding read from a file.
  Eigen::MatrixXd solved_weights;
  /// #samples by #handles = samples.matrix · vertex_weights, exact zeros dropped.
  Eigen::SparseMatrix<double, Eigen::RowMajor> sample_weights;
  BindOptions options;
  std::uint64_t fingerprint = 0;  ///< geometry_fingerprint of the document and rig bound
  /// The rig's region of interest (Rig::region; empty: every path). The samples of the other
  /// paths are placed in the mesh but make no vertices, and their rows of sample_weights are
  /// empty: they are fixed (skin_samples keeps them at rest, the deformer leaves their points).
  std::vector<int> region;

  int handle_count() const { return int(vertex_weights.cols()); }
  /// #paths flags, 1 for a path outside the region (held at rest); empty without a region.
  std::vector<unsigned char> fixed_paths() const;
  /// True when this binding was made with the same meshing and solver settings as `o` (the
  /// number of threads aside): a cached binding is reused only then.
  bool made_with(const BindOptions& o) const;
  /// True when `doc` and `rig` have the geometry and rest positions this binding was made for.
  bool matches(const Document& doc, const Rig& rig) const;

  // Moves the sparse sample weights by swapping (Eigen 3.4 would copy them; see SampleMap).
  Binding() = default;
  Binding(const Binding&) = default;
  Binding& operator=(const Binding&) = default;
  Binding(Binding&& o) noexcept { *this = std::move(o); }
  Binding& operator=(Binding&& o) noexcept {
    mesh = std::move(o.mesh);
    samples = std::move(o.samples);
    vertex_weights = std::move(o.vertex_weights);
    solved_weights = std::move(o.solved_weights);
    sample_weights.swap(o.sample_weights);
    o.sample_weights.resize(0, 0);
    options = std::move(o.options);
    fingerprint = o.fingerprint;
    region = std::move(o.region);
    return *this;
  }
};

/// 64-bit FNV-1a over the canvas size, every control point of every path (path and segment
/// structure included), every handle's and cage vertex's rest position and the region (when
/// there is one: a rig without keeps the fingerprint it had before regions existed). Colours, blur, the
/// handles' transforms and the cage target do not enter: changing them keeps a binding valid.
std::uint64_t geometry_fingerprint(const Document& doc, const Rig& rig);

/// Sample weights from vertex weights: `map` (#S samples placed in a mesh of #V vertices), W
/// (#V by #handles) → #S by #handles, row s = Σ_c bary(s, c) · W(vertex c of s's triangle),
/// exact zeros dropped (built row by row: a dense product would hold #S × #handles doubles).
Eigen::SparseMatrix<double, Eigen::RowMajor> sample_weights_of(const SampleMap& map, const Eigen::MatrixXd& W);

/// Empties the rows of `weights` (#S by #handles, sample_weights_of) that belong to paths
/// outside `region` (Binding::region; nothing when it is empty).
void drop_fixed_rows(Eigen::SparseMatrix<double, Eigen::RowMajor>& weights, const SampleMap& map,
                     const std::vector<int>& region);

/// Meshes the domain and computes the weights. `name` (the rig file) prefixes input errors.
/// A rig with a region binds only those paths (Rig::region; a path index that does not exist
/// is an error naming the entry).
/// Cancellation returns Error{"cancelled"}; nothing is kept. `previous` (optional): an earlier
/// binding over the same domain (no cage, or the same cage), e.g. before a handle was added,
/// removed or moved: the weights of every handle that rests where one of its handles rested
/// start from that handle's weights interpolated (the optimum is the same, reached in fewer
/// iterations), the others from their unconstrained minimizers; it is used instead of the
/// multilevel start.
Result<Binding> bind(const Document& doc, const Rig& rig, const BindOptions& options = {},
                     BindReport* report = nullptr, const BindProgress& progress = {},
                     const std::string& name = "rig", const Binding* previous = nullptr);

/// The .dcbind file: the 8 bytes "DCBIND01", a little-endian uint64 length and that many bytes
/// of JSON header ({"version": 1, "fingerprint": "<16 hex digits>", "options": {...},
/// "vertices", "triangles", "handles", "samples", "samples_per_segment", "segment_counts", and
/// "region" when the rig has one}),
/// then raw little-endian arrays: V (#V×2 float64, row-major), F (#F×3 int32), vertex kinds
/// (#V uint8), cage_edge (#V int32), cage_t (#V float64), handle vertices (#handles int32),
/// weights (#V×#handles float64, row-major), sample positions (#S×2 float64), sample triangles
/// (#S int32), barycentric coordinates (#S×3 float64), outside flags (#S uint8). Written
/// atomically. The sample weights are recomputed on load.
Status save_binding(const Binding& binding, const std::string& path);
Result<Binding> load_binding(const std::string& path);

}  // namespace dcshape
