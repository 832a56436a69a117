// Small text helpers shared by the parsers of user-typed lists (selections, group names).
//
// Index: trim_spaces.
#pragma once

#include <string>
#include <string_view>

namespace dcshape {

/// `text` without the white space (std::isspace) at its start and end.
std::string trim_spaces(std::string_view text);

}  // namespace dcshape
