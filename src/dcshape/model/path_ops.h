// Authoring operations on a document: making paths, removing, reversing, duplicating and joining
// them, removing a joint, and adding, moving, recolouring and removing colour and blur stops —
// what the editor's pen and stop tools and `dcshape apply` call (issue 24). Splitting a segment
// is model/segment_split.h.
//
// Index: Side · PathEnd helpers · add_path · delete_path · reverse_path · duplicate_path ·
// merge_joint · join_ends · colour stops · blur stops.
//
// Every operation keeps Document::junctions (when the document has it) true to the new paths:
// path indices renumbered after a removal, ends and joints mirrored by a reversal, a joint gone
// after a merge, a meeting made by a join. Errors change nothing and name the operation and the
// place ("delete path: path 9 does not exist (the document has 4)").
#pragma once

#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// Which colour set of a path an operation acts on (left and right of its direction of travel).
enum class Side { kLeft, kRight, kBoth };

/// "left", "right", "both".
const char* to_string(Side side);

/// Appends a path through `points` (3m+1 control points, m ≥ 1, canvas pixels, finite) with one
/// colour stop on each side at u = 0 (`left`, `right`, channels in [0, 255]) and no blur. With
/// `closed` the last point is set equal to the first and, when the document has a junction
/// structure, its two ends meet (smooth when `smooth_close`). Returns the new path's index.
/// Its joints (in the structure) are smooth where the points on both sides are collinear
/// within 1°, else corners. Errors: fewer than 4 points or not 3m+1, a non-finite point, a
/// colour channel outside [0, 255].
Result<int> add_path(Document& doc, std::vector<Vec2> points, Rgb left, Rgb right, bool closed = false,
                     bool smooth_close = false);

/// Removes path `path`; later paths move down one index (the junctions follow; a meeting left
/// with one end goes).
Status delete_path(Document& doc, int path);

/// Reverses path `path`'s direction: its points in the other order, every stop at u → m − u,
/// and its left and right colour sets (and Neumann flags) swapped, so that the picture stays
/// the same; its ends and joints in the junctions mirrored.
Status reverse_path(Document& doc, int path);

/// Appends a copy of path `path` moved by `offset` (pixels), with its stops, groups and joints'
/// smoothness; the copy meets no other path (a closed path's copy is closed: its ends meet each
/// other as the original's do). Returns its index.
Result<int> duplicate_path(Document& doc, int path, Vec2 offset = {});

/// Removes the joint between segments `joint` − 1 and `joint` of path `path` (1 ≤ joint < m):
/// the two segments become one cubic with the same end points and the same tangent directions
/// there (the span's outer handles: a smooth joint or junction at either end stays smooth),
/// whose handle lengths are the least-squares fit of 32 samples of each segment (parameters
/// refined by Newton steps; exact for two halves of one cubic); positions along the path are
/// remapped so that the joint's stops land where the fit's parameter puts it. Returns the fit's
/// largest distance from the samples, pixels (what the merge changed of the curve).
Result<double> merge_joint(Document& doc, int path, int joint);

/// Joins end `b` to end `a`: b's end point moves onto a's (its neighbouring handle with it),
/// and the two ends meet at a corner junction in the structure (joining the meeting a or b is
/// in, if any). Errors: the same end twice, a path without segments, ends already meeting.
Status join_ends(Document& doc, PathEnd a, PathEnd b);

// --- Colour stops (Path::left / right; u in [0, m]). Indices are into the side's sorted list.

/// Adds a stop at u with `color` on `side` (both: one on each). Returns its index on the
/// left (or only) side. Errors: u outside [0, m] or not finite, a channel outside [0, 255].
Result<int> add_color_stop(Document& doc, int path, Side side, double u, Rgb color);
/// Sets stop `index`'s colour. `side` must be left or right.
Status set_color_stop(Document& doc, int path, Side side, int index, Rgb color);
/// Moves stop `index` to u (the list stays sorted: returns its new index).
Result<int> move_color_stop(Document& doc, int path, Side side, int index, double u);
Status delete_color_stop(Document& doc, int path, Side side, int index);

// --- Blur stops (Path::blur; σ in pixels, ≥ 0).
Result<int> add_blur_stop(Document& doc, int path, double u, double sigma);
Status set_blur_stop(Document& doc, int path, int index, double sigma);
Result<int> move_blur_stop(Document& doc, int path, int index, double u);
Status delete_blur_stop(Document& doc, int path, int index);

}  // namespace dcshape
