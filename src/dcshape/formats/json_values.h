// The typed values of dcshape's JSON files (rigs, animations), read with messages that name the
// file and the JSON path ("rig.json: handles[2].rest: expected [x, y] numbers").
//
// Index: parse_json_object · field_error · json_number · json_point · json_point_list · json_pair.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dcshape/model/vec2.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// The text of a versioned JSON file as an object: refused (messages name `name`) when it
/// nests deeper than kMaxJsonDepth (formats/json_depth.h), is not valid JSON, is not an object,
/// or has no "version" equal to `version` ("rig.json: version: expected 1, found 2").
Result<nlohmann::json> parse_json_object(const std::string& text, const std::string& name, int version);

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
