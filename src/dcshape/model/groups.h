// Groups: named sets of paths saved with the document (Path::groups), so that a selection can
// be made again — a pepper's stem, a face's eyes.
//
// Index: split_groups / join_groups (the dcshape_groups attribute's text) · group_names ·
// group_paths · add_to_group / remove_from_group.
#pragma once

#include <string>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/model/selection.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// "stem, leaf,,stem" → {"stem", "leaf"}: names separated by commas, trimmed of spaces, empty
/// ones dropped, repeats removed (first kept).
std::vector<std::string> split_groups(const std::string& text);
/// {"stem", "leaf"} → "stem,leaf".
std::string join_groups(const std::vector<std::string>& groups);

/// Every group name used in `doc`, in the order of first use (path by path).
std::vector<std::string> group_names(const Document& doc);

/// The paths in group `name` (empty if none is).
Selection group_paths(const Document& doc, const std::string& name);

/// Puts the paths of `selection` into group `name` (trimmed). Errors: an empty name, a name
/// with a comma, an index that is not a path of `doc` (nothing changes then).
Status add_to_group(Document& doc, const Selection& selection, const std::string& name);
/// Takes the paths of `selection` out of group `name` (trimmed; indices out of range are ignored).
void remove_from_group(Document& doc, const Selection& selection, const std::string& name);

}  // namespace dcshape
