// Picking: what a click on the canvas grabs for local editing (paper Section III-B).
//
// Index: EditMode · PickKind · Pick · PickOptions · Picker (uniform grid of segment bounds,
// kept between clicks) · pick_brute_force (the plain reference the grid is tested against).
//
// A click at q, with a pick radius r and an end radius e ≤ r (canvas pixels; the editor
// converts its 8 and 3 screen pixels):
//  1. The candidates within r: the nearest segment endpoint — a joint (point 3k inside a path,
//     0 < k < m), a junction end (a path end that meets other ends, see find_topology; both
//     ends of a closed path are one) or a free path end — and the nearest curve point: in
//     paper mode the nearest simulation point (s1 = B(1/3) stands for c2 and s2 = B(2/3) for
//     c3 of its segment), in follow mode the nearest point on any curve (closest_point), with
//     its segment and parameter t.
//  2. What is under the cursor wins: the endpoint when it is at least as near as the curve
//     point, or within e of q (so that a joint can be grabbed without hitting it exactly);
//     else the curve point. (An endpoint 7.8 px away used to beat a curve exactly under the
//     cursor: ends had priority over the whole radius.)
//  3. Nothing within r: a Pick of kind kNothing (not an error; the caller decides).
// Ties (equal distances) go to the smallest (path, segment, point), so the grid and the brute
// force agree exactly.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/model/junctions.h"

namespace dcshape {

/// How a drag reshapes the curve it grabbed.
enum class EditMode {
  kFollow,  ///< the grabbed curve point follows the cursor (least change to c2, c3); default
  kPaper,   ///< the paper's method: the drag is added to the control point a simulation point stands for
};

enum class PickKind {
  kNothing,          ///< nothing within the radius
  kSimulationPoint,  ///< paper mode: s1 (t = 1/3, point c2) or s2 (t = 2/3, point c3)
  kCurvePoint,       ///< follow mode: a point on a segment at parameter t
  kJoint,            ///< the shared point of segments k−1 and k inside one path
  kJunction,         ///< a path end that meets other path ends (or the other end of its path)
  kPathEnd,          ///< a path end that meets nothing (an open path's free end)
};

/// "nothing", "simulation point", "curve point", "joint", "junction", "path end".
std::string_view to_string(PickKind kind);

struct Pick {
  PickKind kind = PickKind::kNothing;
  int path = -1;     ///< index into Document::paths; −1 for kNothing
  int segment = -1;  ///< segment of `path` the pick lies on, [0, m); for an endpoint the segment it
                     ///< starts (t = 0), or the last segment (t = 1) for the path's end point
  double t = 0.0;    ///< Bézier parameter on `segment`, [0, 1]
  int point = -1;    ///< index into Path::points: c2 = 3s+1 or c3 = 3s+2 for a simulation point,
                     ///< 3k for a joint or an end; −1 for a curve point
  int junction = -1; ///< index into Topology::junctions for kJunction, else −1
  Vec2 position;     ///< the picked point (on the curve), pixels
  double distance = 0.0;  ///< |position − click|, pixels

  bool found() const { return kind != PickKind::kNothing; }
  bool is_endpoint() const {
    return kind == PickKind::kJoint || kind == PickKind::kJunction || kind == PickKind::kPathEnd;
  }
};

struct PickOptions {
  EditMode mode = EditMode::kFollow;
  double radius = 8.0;      ///< pick radius, canvas pixels (> 0)
  double end_radius = 3.0;  ///< an endpoint this near wins over a nearer curve point, canvas pixels
};

/// The pick index of one document state: a uniform grid over the tight bounds of every segment,
/// and the document's topology (which ends form junctions). Build once, pick many times;
/// rebuild after an edit (2–3 ms on roses, 4437 segments; a pick takes 1–5 µs there). It holds no reference
/// to the document: pass the same state it was built from to pick().
class Picker {
 public:
  Picker() = default;  ///< empty: picks nothing
  explicit Picker(const Document& doc, const JunctionOptions& junctions = {}) { rebuild(doc, junctions); }

  /// Recomputes the topology and the grid for `doc`.
  void rebuild(const Document& doc, const JunctionOptions& junctions = {});
  /// What a click at `q` (pixels) grabs; see the header comment for the rules.
  Pick pick(const Document& doc, Vec2 q, const PickOptions& options = {}) const;

  const Topology& topology() const { return topology_; }
  /// For each path, for its start (2p) and end (2p+1): the junction it belongs to, or −1.
  const std::vector<int>& end_junctions() const { return end_junction_; }

 private:
  struct SegmentRef {
    std::int32_t path, segment;
  };
  Topology topology_;
  std::vector<int> end_junction_;
  // Grid: cols_ × rows_ cells of side cell_ from origin_; cell c holds refs_[start_[c] ..
  // start_[c+1]) (CSR), each segment listed in every cell its bounds overlap.
  Vec2 origin_;
  double cell_ = 1.0;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint32_t> start_;
  std::vector<SegmentRef> refs_;
  std::vector<Box2> bounds_;             // padded tight bounds of segment seg_base_[p] + s
  std::vector<std::uint32_t> seg_base_;  // first flat segment index of each path (size paths + 1)
};

/// The same answer as Picker::pick by testing every segment: the oracle for the grid.
/// `end_junctions` as Picker::end_junctions() (from find_topology of `doc`).
Pick pick_brute_force(const Document& doc, const std::vector<int>& end_junctions, Vec2 q,
                      const PickOptions& options = {});

/// For each path p, the junction index of its start (entry 2p) and end (2p+1), or −1.
std::vector<int> end_junction_table(const Document& doc, const Topology& topology);

}  // namespace dcshape
