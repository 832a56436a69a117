// Edge pixels linked into chains: the polylines that become the traced paths (Orzan et al. 2008,
// Sec. 4.1, "pixel chains").
//
// Each chain is walked from an end pixel (or, for a loop, from any pixel) to the neighbour that
// continues its direction best; the pixels of a staircase beside the walk are absorbed into it.
// A chain that ends next to another chain ends *at* it: the other chain is split there, so that
// the ends meet in a node (a junction of the document: a T is three ends, a Y three, an X four),
// and a chain whose ends touch each other is closed. Points are the edge pixels' sub-pixel
// positions, lightly smoothed along the chain (nodes and closed loops keep their ends).
#pragma once

#include <vector>

#include "dcshape/model/vec2.h"
#include "dcshape/trace/edges.h"

namespace dcshape {

struct ChainOptions {
  int min_pixels = 4;        ///< chains of fewer edge pixels (after linking) are dropped
  int smoothing_passes = 2;  ///< [1 2 1]/4 passes over the points along each chain
};

struct EdgeChain {
  std::vector<Vec2> points;         ///< canvas pixels, in walking order (≥ 2)
  std::vector<std::size_t> pixels;  ///< the edge pixel of each point (EdgeMap index); a node's: its chain's
  bool closed = false;              ///< the last point is the first one again (points.front() == points.back())
  int start_node = -1;              ///< the node at points.front(), or −1 (a free end)
  int end_node = -1;                ///< the node at points.back()
  double length = 0.0;              ///< polyline length, pixels
  double mean_strength = 0.0;       ///< mean EdgeMap::strength over its pixels
  double mean_lifetime = 0.0;       ///< mean EdgeMap::lifetime
};

struct ChainGraph {
  std::vector<EdgeChain> chains;
  std::vector<Vec2> nodes;  ///< where chain ends meet, canvas pixels
};

ChainGraph link_edges(const EdgeMap& edges, const ChainOptions& options = {});

}  // namespace dcshape
