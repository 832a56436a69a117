// What the editor's files share: time, ImGui conversions, the handle and cage marker sizes,
// the weights' colour map and the names of binding states.
#pragma once

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "dcshape/edit/session.h"

namespace dcshape::editor {

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline ImVec2 iv(Vec2 p) { return ImVec2(float(p.x), float(p.y)); }

inline const char* state_name(BindState s) {
  switch (s) {
    case BindState::kNoHandles: return "no handles";
    case BindState::kStale: return "not bound";
    case BindState::kRunning: return "binding";
    case BindState::kReady: return "bound";
    case BindState::kFailed: return "bind failed";
  }
  return "";
}

inline constexpr float kHandleRadius = 7.0f;  // screen pixels, whatever the zoom
inline constexpr float kCageVertex = 5.0f;    // half the side of a cage vertex's square, screen pixels

// A perceptually ordered map for weights in [0, 1]: dark blue, teal, green, yellow.
inline void weight_colour(float w, std::uint8_t* rgba) {
  static const float stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const float t = std::clamp(w, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(3, int(t));
  const float f = t - float(i);
  for (int c = 0; c < 3; ++c) rgba[c] = std::uint8_t(stops[i][c] + f * (stops[i + 1][c] - stops[i][c]) + 0.5f);
  rgba[3] = 170;
}

}  // namespace dcshape::editor
