// Deterministic rigs for a document: point handles on a jittered grid, spread at random or in a
// cluster, and an elliptic cage. Used
// by the benchmarks (a fixed, documented protocol) and by `dcshape rig init --grid / --ellipse`.
//
// Index: grid_handles · random_handles · cluster_handles · ellipse_cage.
#pragma once

#include "dcshape/model/document.h"
#include "dcshape/model/rig.h"

namespace dcshape {

/// `m` point handles on a jittered grid over the bounding box of all control points shrunk by
/// 10 % on each side: ⌈√m⌉ columns, ⌈m / columns⌉ rows, the first m cells in row order, each
/// handle at its cell centre plus a uniform jitter of ±25 % of the cell (std::mt19937 seeded with
/// `seed`, x then y per handle). Transforms are the identity.
Rig grid_handles(const Document& doc, int m, unsigned seed = 42);

/// `m` point handles uniform over the bounding box of all control points (std::mt19937 seeded
/// with `seed`, x then y per handle): a placement no grid regularity helps.
Rig random_handles(const Document& doc, int m, unsigned seed = 42);

/// `m` point handles uniform over a box of one tenth of that bounding box's area, centred in it
/// (sides × √0.1): handles crowded together, as around a face's features.
Rig cluster_handles(const Document& doc, int m, unsigned seed = 42);

/// A cage of `n` ≥ 3 vertices on an ellipse around the same (unshrunk) box, counter-clockwise in
/// numbers starting at angle 0: radii = half the box's width and height × √2 / cos(π/n) (so the
/// polygon contains the box) plus `margin` pixels. The target equals the rest.
Rig ellipse_cage(const Document& doc, int n, double margin = 10.0);

}  // namespace dcshape
