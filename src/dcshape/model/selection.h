// Selections: sets of paths, as the editor's selection tools, a rig's region of interest and
// `dcshape deform --region` name them.
//
// Index: Selection · parse_selection / format_selection (the "0,3-7" notation) ·
// connected_paths (the paths joined to a selection by junctions) · invert_selection.
#pragma once

#include <string>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// Path indices into Document::paths, sorted, no repeats.
using Selection = std::vector<int>;

/// "0,3-7,12" → {0, 3, 4, 5, 6, 7, 12}: comma-separated indices (from 0) and inclusive ranges
/// A-B (A ≤ B), spaces allowed around them. `path_count` > 0 bounds the indices (an Error names
/// the entry and the count); ≤ 0 does not. An empty text or entry is an Error. `what` prefixes
/// messages ("--region: '9' is not a path: the document has 8 paths, numbered from 0").
Result<Selection> parse_selection(const std::string& text, int path_count, const std::string& what);

/// The shortest text parse_selection reads back as `selection` (runs of 3 or more as ranges):
/// {0, 3, 4, 5, 6, 7, 12} → "0,3-7,12".
std::string format_selection(const Selection& selection);

/// Every path that `selection` reaches through junctions (Document::junctions, else the
/// junctions found from the geometry), the selection included: "select connected".
Selection connected_paths(const Document& doc, const Selection& selection);

/// The paths of a document with `path_count` paths that are not in `selection`.
Selection invert_selection(const Selection& selection, int path_count);

}  // namespace dcshape
