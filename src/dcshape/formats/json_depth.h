// How deep a JSON text nests, checked before parsing: nlohmann::json parses without recursion
// but copies, compares and prints recursively, so a file nested 10^5 deep overflows the stack
// later (found by fuzzing the rig reader). The rig and replay readers refuse such files first.
//
// Index: kMaxJsonDepth · json_too_deep_at.
#pragma once

#include <cstddef>
#include <string>

namespace dcshape {

/// How deep arrays and objects may nest in the JSON files dcshape reads (a rig needs 4 levels,
/// a replay 4).
inline constexpr int kMaxJsonDepth = 64;

/// Byte offset at which `text` first nests deeper than `max_depth` arrays and objects
/// (brackets inside strings do not count), or std::string::npos. For text that is not JSON at
/// all the answer means little; the parser refuses such text anyway.
std::size_t json_too_deep_at(const std::string& text, int max_depth = kMaxJsonDepth);

}  // namespace dcshape
