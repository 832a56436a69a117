// JunctionStructure: which path ends meet, which of them meet smoothly and which joints are
// smooth — a document's junctions without their geometry. A document loaded from a file carries
// one (Document::junctions: stored in the file by dcshape, else found from the geometry on
// load), and every deformation and edit keeps it, so that moving curves can neither join ends
// that were apart, nor part ends that were joined, nor turn a corner smooth or a smooth
// junction into a corner (a re-detection after a drag did all three: issue 20).
//
// Index: PathEnd · Joint · JunctionStructure.
#pragma once

#include <utility>
#include <vector>

namespace dcshape {

/// One endpoint of a path.
struct PathEnd {
  int path = 0;
  bool at_end = false;  ///< false: point 0 (u = 0); true: last point (u = m)
  bool operator==(const PathEnd&) const = default;
};

/// The point shared by segments index−1 and index inside one path.
struct Joint {
  int path = 0;
  int index = 0;  ///< the joint between segments index−1 and index; its point is points[3·index]
  bool smooth = false;
  bool operator==(const Joint&) const = default;
};

struct JunctionStructure {
  struct Meeting {
    std::vector<PathEnd> ends;                      ///< ≥ 2 ends, sorted by (path, at_end)
    std::vector<std::pair<int, int>> smooth_pairs;  ///< indices into `ends`, each end in ≤ 1 pair
    bool operator==(const Meeting&) const = default;
  };
  std::vector<Meeting> junctions;
  std::vector<Joint> joints;  ///< every joint of every path, in path order
  bool operator==(const JunctionStructure&) const = default;
};

}  // namespace dcshape
