// The rig file: a versioned JSON file of point handles and a cage (model/rig.h).
//
// Index: kRigVersion · parse_rig / read_rig / write_rig.
//
// Format (display pixels, x right, y down): {"version": 1, "handles": [{"rest": [x, y],
// "translate": [dx, dy], "rotate": degrees, "scale": s, "pin": false}], "cage": {"rest":
// [[x, y], ...], "target": [[x, y], ...]}, "region": [path indices]}; either list may be
// missing or empty. A handle with "pin": true never moves (it may not have a translate, rotate
// or scale other than the identity's); "region" names the paths the rig binds (rig.h). Unknown fields, at any level,
// are kept in Rig::extra and written back.
#pragma once

#include <string>

#include "dcshape/model/rig.h"
#include "dcshape/util/result.h"

namespace dcshape {

inline constexpr int kRigVersion = 1;

/// Parses a rig file's text. `name` is used in messages ("rig.json: handles[2].rest: expected
/// [x, y] numbers"). Refused: invalid JSON, a version other than 1, wrong types, NaN or
/// infinite numbers (JSON has none, but huge literals overflow to inf), a cage target list whose
/// length differs from the rest list, nesting deeper than 64 arrays/objects (a rig needs 4).
Result<Rig> parse_rig(const std::string& text, const std::string& name);
/// Reads and parses a rig file; messages name `path`.
Result<Rig> read_rig(const std::string& path);
/// The JSON text of a rig (2-space indented), unknown fields of `rig.extra` kept.
std::string write_rig(const Rig& rig);

}  // namespace dcshape
