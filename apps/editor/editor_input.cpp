// The editor's input: shortcuts, and the canvas under each tool (point handles, cage, local edit).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "dcshape/edit/area_select.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/mesh/scalar_raster.h"
#include "dcshape/model/path_ops.h"
#include "editor_app.h"
#include "editor_common.h"

namespace dcshape::editor {

void EditorApp::handle_shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  timeline_shortcuts();
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_Z) && io.KeyShift) {
      session_->redo();
      image_dirty_ = true;
    } else if (pressed(GLFW_KEY_Z)) {
      session_->undo();
      image_dirty_ = true;
    }
    if (pressed(GLFW_KEY_Y)) {
      session_->redo();
      image_dirty_ = true;
    }
    if (pressed(GLFW_KEY_S) && !io.KeyAlt) {
      if (path_.empty()) {
        prompt_ = Prompt::kSaveAs;
        std::snprintf(prompt_text_, sizeof prompt_text_, "%s", save_as_proposal().c_str());
      } else {
        save(path_);
      }
    }
    if (pressed(GLFW_KEY_O)) {
      prompt_ = io.KeyShift ? Prompt::kOpenImage : Prompt::kOpen;
      std::snprintf(prompt_text_, sizeof prompt_text_, "%s", io.KeyShift ? open_image_proposal().c_str() : path_.c_str());
    }
    if (pressed(GLFW_KEY_Q)) request_quit();
    // Selection: all / none (Shift), invert, connected (linked through junctions).
    if (pressed(GLFW_KEY_A)) {
      if (io.KeyShift) select({}, false);
      else select(invert_selection({}, int(session_->document().paths.size())), false);
    }
    if (pressed(GLFW_KEY_I)) select(invert_selection(session_->selection(), int(session_->document().paths.size())), false);
    if (pressed(GLFW_KEY_L)) select(connected_paths(session_->document(), session_->selection()), false);
    return;
  }
  if (pressed(GLFW_KEY_L)) tool_ = Tool::kLocal;
  if (pressed(GLFW_KEY_S)) tool_ = Tool::kSelect;
  if (pressed(GLFW_KEY_D)) tool_ = Tool::kPen;
  if (pressed(GLFW_KEY_I)) {
    eyedropper_ = !eyedropper_;
    if (eyedropper_) say("eyedropper: click the image to give its colour to the selected stop");
  }
  if (pressed(GLFW_KEY_H)) tool_ = Tool::kHandles;
  if (pressed(GLFW_KEY_G)) tool_ = Tool::kCage;
  if (pressed(GLFW_KEY_A)) default_cage();
  if (pressed(GLFW_KEY_M)) {
    const bool paper = session_->local_mode() == EditMode::kPaper;
    session_->set_local_mode(paper ? EditMode::kFollow : EditMode::kPaper);
    say(paper ? "local edits: follow mode" : "local edits: paper mode (simulation points t = 1/3, 2/3)");
  }
  if (pressed(GLFW_KEY_T)) show_mesh_ = !show_mesh_;
  if (pressed(GLFW_KEY_W)) show_weights_ = !show_weights_;
  if (tool_ == Tool::kCage && !draft_.empty()) {
    if (pressed(GLFW_KEY_ENTER) && draft_.close()) close_draft();
    if (pressed(GLFW_KEY_BACKSPACE)) draft_.remove_last();
    if (pressed(GLFW_KEY_ESCAPE)) {
      draft_.clear();
      say("cage cancelled");
    }
    return;
  }
  if (pressed(GLFW_KEY_B)) {
    if (io.KeyShift) bind_selection();
    else session_->start_bind();
  }
  if (pressed(GLFW_KEY_F)) fit();
  if (pressed(GLFW_KEY_1)) {
    const Document& d = session_->document();
    view_.actual_size(d.width, d.height, win_w_, win_h_);
  }
  // + / − (= and - on the main keys, or the keypad's): zoom 2× in / out about the cursor (or
  // the window's centre when the cursor is outside it); the view re-renders at the new scale.
  const bool zoom_in = pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD);
  const bool zoom_out = pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT);
  if (zoom_in || zoom_out) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const bool inside = m.x >= 0 && m.y >= 0 && m.x < win_w_ && m.y < win_h_;
    view_.zoom_about(inside ? Vec2{m.x, m.y} : Vec2{win_w_ / 2.0, win_h_ / 2.0}, zoom_in ? 2.0 : 0.5);
  }
  if (pressed(GLFW_KEY_P)) show_paths_ = !show_paths_;
  if (pressed(GLFW_KEY_N)) show_numbers_ = !show_numbers_;
  if (pressed(GLFW_KEY_C)) show_points_ = !show_points_;
  if (pressed(GLFW_KEY_J)) show_junctions_ = !show_junctions_;
  if (pressed(GLFW_KEY_O)) {
    // Every overlay off (the image alone), or back on.
    const bool any = show_paths_ || show_points_ || show_junctions_ || show_handles_;
    show_paths_ = show_junctions_ = show_handles_ = !any;
    show_points_ = false;
  }
  if (pressed(GLFW_KEY_F1)) show_help_ = !show_help_;
  if (pressed(GLFW_KEY_ESCAPE)) {
    wheel_gesture_ = false;
    gizmo_ = Gizmo::kNone;
    if (session_->dragging_handle()) session_->cancel_handle_drag();
    if (session_->dragging_local()) session_->cancel_local_drag();
    if (session_->bind_state() == BindState::kRunning) session_->cancel_bind();
    if (tracing()) cancel_trace();
    area_ = Area::kNone;
    image_dirty_ = true;
  }
  if ((pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE))) {
    if (tool_ == Tool::kPen) {
      // Backspace removes the pen's last point (pen_tool_input); nothing else goes.
    } else if (tool_ == Tool::kSelect && !session_->selection().empty()) {
      // The selected paths go, in one step (from the last, so the indices hold).
      Selection sel = session_->selection();
      const Status s = session_->author(
          [&](Document& d) -> Status {
            for (auto it = sel.rbegin(); it != sel.rend(); ++it)
              if (Status ok = delete_path(d, *it); !ok) return ok;
            return {};
          },
          sel.size() == 1 ? "delete path" : "delete paths");
      if (!s) say_error(s.error().message);
      else say("deleted " + std::to_string(sel.size()) + (sel.size() == 1 ? " path" : " paths"));
      selected_stop_ = {};
      image_dirty_ = true;
    } else if (tool_ == Tool::kCage && session_->has_cage()) {
      session_->remove_cage();
      selected_cage_vertex_ = -1;
      say("cage removed");
    } else if (selected_handle_ >= 0 && selected_handle_ < int(session_->handles().size())) {
      session_->remove_handle(selected_handle_);
      say("removed handle " + std::to_string(selected_handle_));
      selected_handle_ = -1;
    }
  }
}

void EditorApp::handle_canvas_input() {
  ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse{io.MousePos.x, io.MousePos.y};
  const Vec2 cm = view_.to_canvas(mouse);
  // Picks reach 8 screen pixels, an end wins within 3 (edit/picking.h), at every zoom.
  session_->set_pick_radii(8.0 / view_.zoom, 3.0 / view_.zoom);
  // Pan: middle drag, or space + left drag.
  const bool space = ImGui::IsKeyDown(GLFW_KEY_SPACE) && !io.WantTextInput;
  if (canvas_mouse_ && (ImGui::IsMouseClicked(2) || (space && ImGui::IsMouseClicked(0)))) panning_ = true;
  if (panning_) {
    view_.pan({io.MouseDelta.x, io.MouseDelta.y});
    if (!io.MouseDown[2] && !io.MouseDown[0]) panning_ = false;
    return;
  }
  wheel_input(mouse, cm);
  if (tool_ != Tool::kSelect && area_ != Area::kNone) {
    area_ = Area::kNone;  // a box or lasso ends with its tool
    lasso_.clear();
  }
  if (eyedropper_) {
    hover_ = Pick{};
    eyedropper_input(cm);
    return;
  }
  if (tool_ != Tool::kSelect) join_from_.reset();     // a join waiting for its end ends with its tool
  if (tool_ != Tool::kPen && !pen_anchor_.empty()) {  // a path being drawn ends with its tool
    pen_anchor_.clear();
    pen_in_.clear();
    pen_out_.clear();
    pen_dragging_ = false;
  }
  if (tool_ == Tool::kPen) {
    hover_ = Pick{};
    pen_tool_input(cm);
    return;
  }
  if (tool_ == Tool::kCage) {
    cage_tool_input(cm, kCageVertex * 2.0 / view_.zoom);
    return;
  }
  if (tool_ == Tool::kSelect) {
    hover_ = Pick{};
    if (path_context_input(cm) || stop_marker_input(cm)) return;
    select_tool_input(cm);
    return;
  }
  if (tool_ == Tool::kLocal) {
    // Before the button goes down: what a drag would take (drawn by draw_hover).
    hover_ = canvas_mouse_ && !dragging() ? session_->pick(cm) : Pick{};
    if (canvas_mouse_ && ImGui::IsMouseClicked(0)) {
      const Pick p = session_->begin_local_drag(cm);
      local_drag_path_ = p.path;
      if (!p.found()) say("nothing to grab here: no curve within reach of the cursor");
    }
    follow_drag(cm);
    return;
  }
  hover_ = Pick{};
  handle_tool_input(cm);
}

EditorApp::Gizmo EditorApp::gizmo_part_at(Vec2 w) const {
  const int h = selected_handle_;
  if (h < 0 || h >= int(session_->handles().size()) || !show_handles_ || session_->handles()[std::size_t(h)].pin)
    return Gizmo::kNone;
  const Vec2 c = view_.to_window(session_->handle_position(h));
  const double a = session_->handles()[std::size_t(h)].rotate_deg * M_PI / 180.0;
  const Vec2 square = c + double(kGizmoRadius) * Vec2{std::cos(a), std::sin(a)};
  if (distance(w, square) <= 7.0) return Gizmo::kScale;
  if (std::abs(distance(w, c) - kGizmoRadius) <= 5.0) return Gizmo::kRotate;
  return Gizmo::kNone;
}

void EditorApp::handle_tool_input(Vec2 cm) {
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse{io.MousePos.x, io.MousePos.y};
  const double handle_pick = kHandleRadius * 1.6 / view_.zoom;  // canvas pixels
  if (canvas_mouse_ && ImGui::IsMouseClicked(0)) {
    end_wheel_gesture();
    const int h = session_->handle_at(cm, handle_pick);
    const Gizmo part = h >= 0 ? Gizmo::kNone : gizmo_part_at(mouse);
    if (part != Gizmo::kNone) {
      // The selected handle's ring turns it, the square on the ring scales it: one drag, one step.
      const int s = selected_handle_;
      if (session_->begin_handle_drag(s)) {
        const PointHandle& ph = session_->handles()[std::size_t(s)];
        const Vec2 d = mouse - view_.to_window(session_->handle_position(s));
        gizmo_ = part;
        gizmo_angle0_ = std::atan2(d.y, d.x);
        gizmo_radius0_ = std::max(1.0, norm(d));
        gizmo_rotate0_ = ph.rotate_deg;
        gizmo_scale0_ = ph.scale;
      } else {
        say(not_draggable("handle " + std::to_string(s)));
      }
    } else if (h >= 0) {
      selected_handle_ = h;
      selected_cage_vertex_ = -1;
      if (session_->handles()[std::size_t(h)].pin) say("pin " + std::to_string(h) + ": a pin never moves (Delete removes it)");
      else if (session_->begin_handle_drag(h)) gizmo_ = Gizmo::kMove;
      else say(not_draggable("handle " + std::to_string(h)));
    } else if (cm.x >= 0 && cm.y >= 0 && cm.x <= session_->document().width && cm.y <= session_->document().height) {
      // Shift + click: a pin, which holds the curves around it while the handles move.
      selected_handle_ = io.KeyShift ? session_->add_pin(cm) : session_->add_handle(cm);
      say(std::string(io.KeyShift ? "added pin " : "added handle ") + std::to_string(selected_handle_));
    } else {
      selected_handle_ = -1;
    }
  }
  if (canvas_mouse_ && ImGui::IsMouseClicked(1)) {
    const int h = session_->handle_at(cm, handle_pick);
    if (h >= 0) {
      session_->remove_handle(h);
      say("removed handle " + std::to_string(h));
      selected_handle_ = -1;
    }
  }
  if (wheel_gesture_) return;  // its drag ends with the gesture (wheel_input), not with the button
  if (session_->dragging_handle() && (gizmo_ == Gizmo::kRotate || gizmo_ == Gizmo::kScale)) {
    gizmo_drag(mouse);
    return;
  }
  follow_drag(cm);
}

void EditorApp::select(Selection paths, bool add) {
  if (add) {
    // Shift: the paths join the selection; a single path already in it leaves it.
    Selection now = session_->selection();
    if (paths.size() == 1 && std::binary_search(now.begin(), now.end(), paths[0])) {
      now.erase(std::lower_bound(now.begin(), now.end(), paths[0]));
    } else {
      now.insert(now.end(), paths.begin(), paths.end());
    }
    paths = std::move(now);
  }
  session_->set_selection(std::move(paths));
}

void EditorApp::bind_selection() {
  const Selection& sel = session_->selection();
  if (Status s = session_->set_region(sel); !s) {
    say_error(s.error().message);
    return;
  }
  if (sel.empty())
    say("binding every path");
  else
    say("binding the selection: " + std::to_string(sel.size()) + " of " + std::to_string(session_->document().paths.size()) +
        " paths; the others stay where they are");
  if (session_->bind_state() == BindState::kStale) session_->start_bind();
}

void EditorApp::select_tool_input(Vec2 cm) {
  const ImGuiIO& io = ImGui::GetIO();
  if (canvas_mouse_ && ImGui::IsMouseClicked(0)) {
    area_add_ = io.KeyShift;
    const Pick p = session_->pick(cm);
    if (p.found() && !io.KeyAlt) {
      select({p.path}, area_add_);
      area_ = Area::kNone;
    } else {
      // Away from every curve (or with Alt): a box or, with Alt, a lasso once the mouse moves.
      area_ = io.KeyAlt ? Area::kLasso : Area::kPending;
      area_start_ = cm;
      lasso_ = {cm};
    }
  }
  if (area_ == Area::kNone) return;
  if (io.MouseDown[0]) {
    if (area_ == Area::kPending && distance(cm, area_start_) * view_.zoom > 3.0) area_ = Area::kBox;
    if (area_ == Area::kLasso && distance(cm, lasso_.back()) * view_.zoom > 2.0) lasso_.push_back(cm);
    return;
  }
  // Released.
  if (area_ == Area::kPending) {
    if (!area_add_) select({}, false);  // a click on nothing clears the selection
  } else {
    std::vector<Vec2> polygon = area_ == Area::kLasso ? lasso_
                                                      : std::vector<Vec2>{area_start_, {cm.x, area_start_.y}, cm,
                                                                          {area_start_.x, cm.y}};
    Selection inside = paths_inside(session_->document(), polygon);
    if (area_add_) {
      Selection now = session_->selection();
      now.insert(now.end(), inside.begin(), inside.end());
      inside = std::move(now);
    }
    session_->set_selection(std::move(inside));
  }
  area_ = Area::kNone;
  lasso_.clear();
}

void EditorApp::gizmo_drag(Vec2 mouse) {
  const ImGuiIO& io = ImGui::GetIO();
  const int h = session_->dragged_handle();
  if (h < 0) return;
  if (!io.MouseDown[0]) {
    session_->end_handle_drag();
    gizmo_ = Gizmo::kNone;
    image_dirty_ = true;
    return;
  }
  if (io.MouseDelta.x == 0 && io.MouseDelta.y == 0 && !ImGui::IsKeyPressed(GLFW_KEY_LEFT_SHIFT, false)) return;
  const PointHandle& ph = session_->handles()[std::size_t(h)];
  const Vec2 d = mouse - view_.to_window(session_->handle_position(h));
  double rotate = ph.rotate_deg, scale = ph.scale;
  if (gizmo_ == Gizmo::kRotate) {
    rotate = gizmo_rotate0_ + (std::atan2(d.y, d.x) - gizmo_angle0_) * 180.0 / M_PI;
    if (io.KeyShift) rotate = 15.0 * std::round(rotate / 15.0);  // Shift snaps to 15°
  } else {
    scale = std::max(0.05, gizmo_scale0_ * norm(d) / gizmo_radius0_);
  }
  session_->move_handle_drag(session_->handle_position(h), rotate, scale);
  image_dirty_ = true;
}

void EditorApp::wheel_input(Vec2 mouse, Vec2 cm) {
  const ImGuiIO& io = ImGui::GetIO();
  const double handle_pick = kHandleRadius * 1.6 / view_.zoom;
  if (wheel_gesture_ && (!(io.KeyAlt || io.KeyShift) || clock() > wheel_gesture_end_ ||
                         io.MouseDown[0] || io.MouseDown[1] ||
                         distance(cm, session_->handle_position(session_->dragged_handle())) > 3 * handle_pick))
    end_wheel_gesture();
  if (!canvas_mouse_ || io.MouseWheel == 0.0f) return;
  const int hovered = session_->handle_at(cm, handle_pick);
  const int h = wheel_gesture_ ? session_->dragged_handle() : hovered >= 0 ? hovered : selected_handle_;
  if (tool_ == Tool::kHandles && (io.KeyAlt || io.KeyShift) && h >= 0 && session_->can_drag_handle(h)) {
    // Alt + wheel turns the handle by 5° a notch; Shift + wheel scales it by 5 % a notch; the
    // notches of one gesture make one undo step.
    if (!wheel_gesture_) {
      if (!session_->begin_handle_drag(h)) return;
      wheel_gesture_ = true;
      selected_handle_ = h;
    }
    const PointHandle& ph = session_->handles()[std::size_t(h)];
    const double rot = ph.rotate_deg + (io.KeyAlt ? 5.0 * io.MouseWheel : 0.0);
    const double scale = ph.scale * (io.KeyShift && !io.KeyAlt ? std::pow(1.05, io.MouseWheel) : 1.0);
    session_->move_handle_drag(session_->handle_position(h), rot, scale);
    wheel_gesture_end_ = clock() + 0.6;
    image_dirty_ = true;
  } else if (!wheel_gesture_) {
    view_.zoom_about(mouse, std::pow(1.15, io.MouseWheel));
  }
}

void EditorApp::end_wheel_gesture() {
  if (!wheel_gesture_) return;
  wheel_gesture_ = false;
  if (session_->dragging_handle()) session_->end_handle_drag();
  image_dirty_ = true;
}

void EditorApp::follow_drag(Vec2 cm) {
  // The drag in progress (handle, cage vertex or curve) follows the mouse; releasing ends it.
  const ImGuiIO& io = ImGui::GetIO();
  if (!session_->dragging_handle() && !session_->dragging_local()) return;
  if (io.MouseDown[0]) {
    if (io.MouseDelta.x == 0 && io.MouseDelta.y == 0) return;
    if (session_->dragging_handle()) session_->move_handle_drag(cm);
    else session_->move_local_drag(cm);
  } else if (session_->dragging_handle()) {
    session_->end_handle_drag();
    gizmo_ = Gizmo::kNone;
  } else {
    session_->end_local_drag();
  }
  image_dirty_ = true;
}

void EditorApp::default_cage() {
  if (Status st = session_->set_default_cage(); !st) {
    say_error(st.error().message);
    return;
  }
  draft_.clear();
  tool_ = Tool::kCage;
  selected_cage_vertex_ = -1;
  fit();
  say("cage around all paths (" + std::to_string(session_->cage().rest.size()) + " vertices)");
}

void EditorApp::close_draft() {
  if (Status st = session_->set_cage(draft_.polygon()); !st) {
    say_error(st.error().message + "; keep placing vertices, Backspace removes the last");
    draft_.remove_last();  // reopen: the user can fix it
    return;
  }
  say("cage closed (" + std::to_string(draft_.polygon().size()) + " vertices)");
  draft_.clear();
  selected_cage_vertex_ = -1;
}

std::string EditorApp::not_draggable(const std::string& what) const {
  switch (session_->bind_state()) {
    case BindState::kRunning: return what + " waits for the binding that is running";
    case BindState::kFailed: return "cannot move " + what + ": the bind failed: " + session_->bind_error();
    default: return "cannot move " + what + " yet: " + state_name(session_->bind_state());
  }
}

void EditorApp::cage_tool_input(Vec2 cm, double pick_radius) {
  if (canvas_mouse_ && ImGui::IsMouseClicked(0)) {
    const int v = draft_.empty() ? session_->cage_vertex_at(cm, pick_radius) : -1;
    if (v >= 0) {
      selected_cage_vertex_ = v;
      selected_handle_ = -1;
      if (!session_->begin_cage_drag(v)) say(not_draggable("the cage"));
    } else {
      // A click away from the cage places a vertex of a new cage (it replaces the old one
      // when closed; Escape cancels it).
      if (draft_.click(cm, pick_radius) == CageDraft::Click::kClosed) close_draft();
      else if (!draft_.empty()) say("cage: " + std::to_string(draft_.polygon().size()) + " vertices; click the first to close (or Enter)");
    }
  }
  follow_drag(cm);
}

}  // namespace dcshape::editor
