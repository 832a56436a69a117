// The typed values of dcshape's JSON files (rigs, animations), read with messages that name the
// file and the JSON path ("rig.json: handles[2].rest: expected [x, y] numbers").
//
// Index: field_error · json_number · json_point · json_point_list · json_pair.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dcshape/model/vec2.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// Error "NAME: WHERE: WHAT".
Error field_error(const std::string& name, const std::string& where, const std::string& what);
/// A finite number.
Result<double> json_number(const nlohmann::json& j, const std::string& name, const std::string& where);
/// [x, y], two finite numbers (pixels).
Result<Vec2> json_point(const nlohmann::json& j, const std::string& name, const std::string& where);
/// A list of [x, y] points; entries are named where[i].
Result<std::vector<Vec2>> json_point_list(const nlohmann::json& j, const std::string& name, const std::string& where);
/// [x, y] as written.
nlohmann::json json_pair(Vec2 p);

}  // namespace dcshape
