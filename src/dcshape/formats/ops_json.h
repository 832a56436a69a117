// The authoring batch file (`dcshape apply FILE --ops OPS.json`): a versioned JSON list of the
// operations of model/path_ops.h and model/segment_split.h, applied in order.
//
// Index: AuthoringOp · parse_ops / read_ops · apply_ops.
//
// {"version": 1, "ops": [{"op": "add_path", "points": [[x, y], ...], "closed": false,
//   "smooth_close": false, "left": [r, g, b] | "#rrggbb", "right": ...}, {"op": "delete_path",
//   "path": p}, {"op": "reverse", "path": p}, {"op": "duplicate", "path": p, "offset": [dx, dy]},
//   {"op": "split", "path": p, "segment": s, "t": 0.5}, {"op": "merge_joint", "path": p,
//   "joint": j}, {"op": "join", "a": {"path": p, "end": "start" | "end"}, "b": {...}},
//   {"op": "add_color_stop", "path": p, "side": "left" | "right" | "both", "u": u, "color": c},
//   {"op": "set_color_stop", "path": p, "side": "left" | "right", "index": k, "color": c},
//   {"op": "move_color_stop", ..., "index": k, "u": u}, {"op": "delete_color_stop", ..., "index": k},
//   {"op": "add_blur_stop", "path": p, "u": u, "sigma": px}, {"op": "set_blur_stop", "path": p,
//   "index": k, "sigma": px}, {"op": "move_blur_stop", ..., "index": k, "u": u},
//   {"op": "delete_blur_stop", ..., "index": k}]}
// A path index may be negative: −1 is the last path when the op runs (the one add_path just
// made), −2 the one before. Colours are 0–255 per channel. Pixels and u as in model/path.h.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dcshape/model/document.h"
#include "dcshape/model/path_ops.h"
#include "dcshape/util/result.h"

namespace dcshape {

inline constexpr int kOpsVersion = 1;

struct AuthoringOp {
  std::string op;  ///< the op's name as in the file ("split")
  int path = 0;    ///< negative: counted from the end when the op runs
  std::vector<Vec2> points;
  bool closed = false, smooth_close = false;
  Rgb left, right, color;
  Vec2 offset;
  int segment = 0, joint = 0, index = 0;
  double t = 0.5, u = 0.0, sigma = 0.0;
  PathEnd a, b;  ///< join (path indices may be negative)
  Side side = Side::kLeft;
};

/// Parses a batch's text; messages name `name` and the op ("draw.json: ops[2] (split): t:
/// expected a number in (0, 1)"). Refused: invalid JSON, another version, an unknown op, a
/// missing or mistyped field, a colour channel outside [0, 255].
Result<std::vector<AuthoringOp>> parse_ops(const std::string& text, const std::string& name);
Result<std::vector<AuthoringOp>> read_ops(const std::string& path);

/// Applies the ops to `doc` in order. Returns one JSON object per op ({"op", "path"} and what
/// it made: "index" of a new path or stop, "fit_error_px" of a merge). Errors (`doc` unchanged:
/// the ops run on a copy) name `name` and the op: "draw.json: ops[4] (delete_path): path 9 does
/// not exist (the document has 3)".
Result<nlohmann::json> apply_ops(Document& doc, const std::vector<AuthoringOp>& ops, const std::string& name);

}  // namespace dcshape
