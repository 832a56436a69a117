// Replay files: recorded input events for the editor (`dcshape-editor FILE --replay F.json`),
// played frame by frame through the same input path as a user's.
//
// Index: ReplayEvent · Replay · parse_replay / read_replay · write_replay · InputFrame ·
// ReplayRecorder (input states frame by frame → events: the editor's "Record input").
//
// {"version": 1, "window": [w, h], "events": [{"frame": n, "type": "mouse_move" | "mouse_down" |
//  "mouse_up" | "scroll" | "key" | "text" | "idle" | "wait", "pos": [x, y] | "canvas": [x, y],
//  "button": "left" | "right" | "middle", "delta": dy, "key": "Z", "text": "300",
//  "mods": ["ctrl", "shift", "alt"], "seconds": s}]}
// Positions are window pixels ("pos") or canvas pixels ("canvas", mapped through the view at
// that frame). Frames count from 0; events of a frame apply in file order. "idle" hands the
// window to the editor's own event loop for `seconds` of real time with no input (it waits
// for events as it does for a user; --frame-stats counts the frames it draws meanwhile).
// "text" types characters (UTF-8) into the text field that has the keyboard, as a keyboard's
// text input does ("key" presses keys: shortcuts, Enter). "wait" holds the replay until the
// editor is idle (nothing runs that it would wait for before a screenshot: a bind, a trace,
// an export, an image to render), drawing frames in its own loop meanwhile as for a user; it
// waits at most `seconds` (default 60) of real time, after which the replay fails. Robust to
// the machine's speed where a count of frames is not.
#pragma once

#include <string>
#include <vector>

#include "dcshape/model/vec2.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct ReplayEvent {
  enum class Type { kMouseMove, kMouseDown, kMouseUp, kScroll, kKey, kIdle, kText, kWait };
  int frame = 0;
  Type type = Type::kMouseMove;
  bool has_pos = false;     ///< a position is given
  bool canvas = false;      ///< the position is in canvas pixels (else window pixels)
  Vec2 pos;
  int button = 0;           ///< 0 left, 1 right, 2 middle
  double delta = 0;         ///< scroll: wheel steps, positive zooms in
  /// idle: how long, real seconds (0..60); wait: the longest it waits, real seconds (0..600,
  /// default kDefaultWaitSeconds)
  double seconds = 0;
  std::string key;          ///< key name as in the README's shortcut table ("Z", "Delete", "F1")
  std::string text;         ///< text: the characters typed (UTF-8, not empty)
  bool ctrl = false, shift = false, alt = false;
};

/// How long a "wait" event without "seconds" waits at most, real seconds.
inline constexpr double kDefaultWaitSeconds = 60.0;

struct Replay {
  int width = 1280, height = 800;  ///< window size, pixels
  std::vector<ReplayEvent> events;  ///< sorted by frame (stable)
  int last_frame() const { return events.empty() ? 0 : events.back().frame; }
};

/// Parses a replay file's text; messages name `name` and the event ("events[3].pos: ...").
Result<Replay> parse_replay(const std::string& text, const std::string& name);
Result<Replay> read_replay(const std::string& path);
/// The file's text (one event per line; positions as recorded, "pos" or "canvas"):
/// parse_replay(write_replay(r)) gives r back.
std::string write_replay(const Replay& replay);

/// The devices' state in one frame, as the editor reads it.
struct InputFrame {
  Vec2 mouse;                     ///< window pixels
  bool down[3] = {false, false, false};  ///< left, right, middle
  double wheel = 0;               ///< wheel steps this frame
  std::vector<std::string> keys;  ///< keys pressed this frame (shortcut-table names)
  std::string text;               ///< characters typed this frame (UTF-8)
  bool ctrl = false, shift = false, alt = false;
};

/// Turns input states, frame by frame, into replay events: a mouse_move when the mouse moved,
/// mouse_down/up when a button changed, scroll when the wheel turned, key per key pressed, text
/// when characters were typed, each carrying the modifiers held. Positions are window pixels ("pos"); frames count from the
/// first frame recorded.
class ReplayRecorder {
 public:
  ReplayRecorder(int window_w, int window_h);
  void frame(const InputFrame& in);
  const Replay& replay() const { return replay_; }
  int frames() const { return frame_; }

 private:
  Replay replay_;
  InputFrame last_;
  int frame_ = 0;
};

}  // namespace dcshape
