// How CurveSetXML files written by dcshape store the junction structure
// (model/junction_structure.h): attributes that the original software does not read, so that a
// file saved after a deformation opens with the junctions it had, not with those the moved
// curves would suggest.
//
// Index: kJunctionsAttribute · curve_junction_attributes · take_junction_structure.
//
// On <curve_set>: dcshape_junctions="1" (the structure's version). On each <curve>, all
// optional: dcshape_start="J" and dcshape_end="J", the junction (any integer) its first and last
// points belong to; dcshape_start_pair="K" and dcshape_end_pair="K", two ends of one junction
// with the same K (any integer) meet smoothly; dcshape_joints="0110", one digit per joint inside
// the path (1 smooth, 0 corner). A file without dcshape_junctions="1" has no stored structure.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape {

inline constexpr const char* kJunctionsAttribute = "dcshape_junctions";

/// True for the attribute names above (the writer leaves kept copies of them out).
bool is_junction_attribute(std::string_view name);

/// The attributes of each path (#paths lists, in order) that store `s`.
std::vector<std::vector<KeptAttribute>> curve_junction_attributes(const Document& doc, const JunctionStructure& s);

/// After reading: removes the attributes above from the document's kept attributes and, when
/// the root says the file stores a structure, returns it (unchecked: see check_structure).
/// Errors: a malformed value, naming the curve ("curve 3: dcshape_joints: expected 2 digits").
Result<std::optional<JunctionStructure>> take_junction_structure(Document& doc);

}  // namespace dcshape
