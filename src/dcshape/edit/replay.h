// Replay files: recorded input events for the editor (`dcshape-editor FILE --replay F.json`),
// played frame by frame through the same input path as a user's.
//
// Index: ReplayEvent · Replay · parse_replay / read_replay · key_code (the shortcut names).
//
// {"version": 1, "window": [w, h], "events": [{"frame": n, "type": "mouse_move" | "mouse_down" |
//  "mouse_up" | "scroll" | "key", "pos": [x, y] | "canvas": [x, y], "button": "left" | "right" |
//  "middle", "delta": dy, "key": "Z", "mods": ["ctrl", "shift", "alt"]}]}
// Positions are window pixels ("pos") or canvas pixels ("canvas", mapped through the view at
// that frame). Frames count from 0; events of a frame apply in file order.
#pragma once

#include <string>
#include <vector>

#include "dcshape/model/vec2.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct ReplayEvent {
  enum class Type { kMouseMove, kMouseDown, kMouseUp, kScroll, kKey };
  int frame = 0;
  Type type = Type::kMouseMove;
  bool has_pos = false;     ///< a position is given
  bool canvas = false;      ///< the position is in canvas pixels (else window pixels)
  Vec2 pos;
  int button = 0;           ///< 0 left, 1 right, 2 middle
  double delta = 0;         ///< scroll: wheel steps, positive zooms in
  std::string key;          ///< key name as in the README's shortcut table ("Z", "Delete", "F1")
  bool ctrl = false, shift = false, alt = false;
};

struct Replay {
  int width = 1280, height = 800;  ///< window size, pixels
  std::vector<ReplayEvent> events;  ///< sorted by frame (stable)
  int last_frame() const { return events.empty() ? 0 : events.back().frame; }
};

/// Parses a replay file's text; messages name `name` and the event ("events[3].pos: ...").
Result<Replay> parse_replay(const std::string& text, const std::string& name);
Result<Replay> read_replay(const std::string& path);

}  // namespace dcshape
