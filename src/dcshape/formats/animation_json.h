// The animation file: a versioned JSON file of keyframes for a rig over a document
// (model/animation.h).
//
// Index: kAnimationVersion · parse_animation / read_animation / write_animation.
//
// Format (display pixels, seconds; docs/reference.md): {"version": 1, "document": "poivron.xml",
// "rig": "rigs/poivron_points.json" or a rig object (rig_json.h: its rest state), "fps": 24,
// "duration": 3, "keys": [{"time": 0, "interpolation": "constant" | "linear" | "smooth",
// "handles": [{"translate": [dx, dy], "rotate": deg, "scale": s}, ...], "cage": [[dx, dy], ...]}]}.
// Paths are relative to the animation file's folder. "interpolation" defaults to "smooth", a
// handle's fields to the identity's, "duration" to 0 (the last key's time), "fps" to 24.
// Unknown fields, at the top level and in each key and handle, are kept and written back.
#pragma once

#include <string>

#include "dcshape/model/animation.h"
#include "dcshape/util/result.h"

namespace dcshape {

inline constexpr int kAnimationVersion = 1;

/// Parses an animation file's text. `name` prefixes messages ("walk.json: keys[2].handles[0].scale:
/// must be > 0 (it is interpolated geometrically)"); `folder` is where relative paths start (a
/// rig given as a file is read from there). Refused: invalid JSON, another version, wrong types,
/// non-finite numbers, no keys, times not increasing, a key whose handle or cage vertex count
/// differs from the rig's, a scale outside [10^-6, 10^6], fps outside (0, 1000], a duration < 0,
/// more than kMaxAnimationFrames frames, a rig the rig reader refuses.
Result<Animation> parse_animation(const std::string& text, const std::string& name, const std::string& folder);
/// Reads and parses a file; messages name `path`, relative paths start at its folder.
Result<Animation> read_animation(const std::string& path);
/// The file's text (2-space indented): unknown fields kept; the rig written as it was given (a
/// file name, or the rig object).
std::string write_animation(const Animation& anim);

}  // namespace dcshape
