// Junctions and joints: where segments meet, and whether they meet smoothly.
//
// A *joint* is the point shared by segments s−1 and s inside one path (s = 1..m−1).
// A *junction* is a cluster of path endpoints that coincide within a tolerance: endpoints of
// different paths, and the two ends of a closed path. Each is classified smooth (the tangents
// are collinear and opposite within an angle tolerance) or a corner. The refit of the global
// deformation keeps C0 at all of them and, at the smooth ones, the two handles' rest angle and
// length ratio (G1 with the rest length ratio where they were collinear, not C1); local editing
// keeps angles.
// A loaded document carries its structure (junction_structure.h), which topology_of follows.
#pragma once

#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/model/junction_structure.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct JunctionOptions {
  double distance_tolerance = 0.5;  ///< endpoints closer than this (pixels) form a junction
  double angle_tolerance_deg = 5.0; ///< tangents within this angle of collinear are smooth
};

/// Junctions with more ends than this (duplicated paths, in practice) are corners without
/// smooth pairs: pairing them costs time and memory quadratic in the number of ends.
inline constexpr int kMaxPairedEnds = 64;

struct Junction {
  std::vector<PathEnd> ends;  ///< ≥ 2 ends; sorted by (path, at_end)
  Vec2 position;              ///< mean of the ends' positions, pixels
  /// Pairs of indices into `ends` whose tangents are collinear and opposite (G1 pairs). Each end
  /// is in at most one pair (greedy by best angle). Empty when there are more than
  /// kMaxPairedEnds ends.
  std::vector<std::pair<int, int>> smooth_pairs;
  /// True when every end belongs to a smooth pair (two ends meeting smoothly, typically).
  bool smooth = false;
};

struct Topology {
  std::vector<Junction> junctions;
  std::vector<Joint> joints;
  int smooth_junction_count() const;
  int corner_junction_count() const;
  int smooth_joint_count() const;
};

/// Outgoing unit tangent at a path end, pointing into the path (from the end toward its
/// neighbours). Falls back to the next distinct control point when handles are degenerate;
/// (0, 0) when the whole segment is a point.
Vec2 end_tangent(const Path& path, bool at_end);

/// Finds junctions (spatial grid, O(n) expected) and classifies joints and junctions.
Topology find_topology(const Document& doc, const JunctionOptions& options = {});

/// The structure of a topology (its junctions' ends and smooth pairs, its joints).
JunctionStructure structure_of(const Topology& topology);

/// The topology of `doc` as everything that edits it should see it: its stored structure
/// (Document::junctions), with positions and smooth flags from it and the current geometry,
/// or, when it has none (a document made in code), find_topology(doc, options).
Topology topology_of(const Document& doc, const JunctionOptions& options = {});

/// Whether `s` can be the structure of `doc`: every end and joint names a path of it, each
/// junction's ends lie within `tolerance` pixels of their mean, each end is in at most one
/// junction and one smooth pair, and every joint of every path is listed once. Errors say
/// which junction or joint does not fit.
Status check_structure(const Document& doc, const JunctionStructure& s, double tolerance);

}  // namespace dcshape
