// Authoring in the editor (issue 24): the pen tool (D), the selected path's colour and blur
// stops as markers (dragged along the curve), the eyedropper (I), and the Path panel (stops'
// colours, positions and σ; reverse, duplicate, delete). Every change goes through
// EditorSession::author: one undo step each (a colour dragged in a picker, a stop dragged along
// its curve: one step per gesture).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "dcshape/model/path_ops.h"
#include "dcshape/model/segment_split.h"
#include "editor_app.h"
#include "editor_common.h"

namespace dcshape::editor {

namespace {

// The left normal of `p` at u (unit; the left of the direction of travel on screen, y down).
Vec2 left_normal(const Path& p, double u) {
  const int m = p.segment_count();
  const int s = std::clamp(int(std::floor(u)), 0, m - 1);
  const Cubic c = p.segment(s);
  Vec2 d = c.derivative(std::clamp(u - s, 0.0, 1.0));
  if (norm(d) < 1e-9) d = c.p[3] - c.p[0];
  if (norm(d) < 1e-9) return {0, -1};
  d = d / norm(d);
  return {d.y, -d.x};
}

// The position u on `p` nearest `q` (model/cubic.h closest_point, segment by segment).
double nearest_u(const Path& p, Vec2 q) {
  double best_u = 0, best_d = 1e300;
  for (int s = 0; s < p.segment_count(); ++s) {
    const ClosestPoint c = closest_point(p.segment(s), q);
    if (c.distance < best_d) {
      best_d = c.distance;
      best_u = s + c.t;
    }
  }
  return best_u;
}

template <class T>
Status status_of(const Result<T>& r) {
  if (!r) return r.error();
  return {};
}

Rgb to_rgb(const float* c) {
  auto byte = [](float v) { return double(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {byte(c[0]), byte(c[1]), byte(c[2])};
}

}  // namespace

int EditorApp::single_selected_path() const {
  const Selection& s = session_->selection();
  if (s.size() != 1 || s[0] >= int(session_->document().paths.size())) return -1;
  return session_->document().paths[std::size_t(s[0])].segment_count() > 0 ? s[0] : -1;
}

std::optional<Rgb> EditorApp::image_colour_at(Vec2 cm) const {
  const Document& d = session_->document();
  if (image_.data.empty() || d.width <= 0 || d.height <= 0 || shown_.full_w <= 0) return std::nullopt;
  const double sx = double(shown_.full_w) / d.width, sy = double(shown_.full_h) / d.height;
  const int x = int(std::floor(cm.x * sx)) - shown_.window.x, y = int(std::floor(cm.y * sy)) - shown_.window.y;
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height || image_.channels < 3) return std::nullopt;
  return to_rgb(image_.pixel(x, y));
}

Vec2 EditorApp::stop_marker(const Path& p, double u, bool left) const {
  const double offset = 10.0 / view_.zoom;  // 10 screen pixels off the curve
  return p.eval(u) + left_normal(p, u) * (left ? offset : -offset);
}

bool EditorApp::stop_marker_input(Vec2 cm) {
  const int path = single_selected_path();
  if (path < 0) return false;
  const Path& p = session_->document().paths[std::size_t(path)];
  const ImGuiIO& io = ImGui::GetIO();
  if (canvas_mouse_ && ImGui::IsMouseClicked(0)) {
    // The marker under the mouse (7 screen pixels), colour stops first.
    double best = 7.0 / view_.zoom;
    StopRef hit;
    for (int side = 0; side < 2; ++side) {
      const std::vector<ColorStop>& stops = side == 0 ? p.left : p.right;
      for (int k = 0; k < int(stops.size()); ++k)
        if (const double d = distance(stop_marker(p, stops[std::size_t(k)].u, side == 0), cm); d <= best) {
          best = d;
          hit = StopRef{path, side == 0 ? StopRef::kLeft : StopRef::kRight, k};
        }
    }
    for (int k = 0; k < int(p.blur.size()); ++k)
      if (const double d = distance(p.eval(p.blur[std::size_t(k)].u), cm); d <= best) {
        best = d;
        hit = StopRef{path, StopRef::kBlur, k};
      }
    if (hit.path < 0) return false;
    selected_stop_ = hit;
    dragging_stop_ = true;
    ++stop_gesture_;
    return true;
  }
  if (!dragging_stop_) return false;
  if (!io.MouseDown[0]) {
    dragging_stop_ = false;
    return true;
  }
  if (io.MouseDelta.x == 0 && io.MouseDelta.y == 0) return true;
  // Along the curve: the position nearest the mouse (a colour marker sits off the curve: the
  // mouse is taken back onto it first).
  const double u = nearest_u(p, cm);
  const StopRef s = selected_stop_;
  Result<int> moved = Error{""};
  const std::string key = "move stop " + std::to_string(stop_gesture_);
  const Status st = session_->author(
      [&](Document& d) -> Status {
        moved = s.kind == StopRef::kBlur ? move_blur_stop(d, s.path, s.index, u)
                                         : move_color_stop(d, s.path, s.kind == StopRef::kLeft ? Side::kLeft : Side::kRight,
                                                           s.index, u);
        if (!moved) return moved.error();
        return {};
      },
      "move stop", key);
  if (!st) {
    say_error(st.error().message);
    dragging_stop_ = false;
  } else if (moved) {
    selected_stop_.index = *moved;
    image_dirty_ = true;
  }
  return true;
}

void EditorApp::set_selected_stop_colour(Rgb c, const std::string& label, const std::string& key) {
  const StopRef s = selected_stop_;
  if (s.path < 0 || s.kind == StopRef::kBlur) return say_error(label + ": select a colour stop first (click its marker)");
  const Status st = session_->author(
      [&](Document& d) { return set_color_stop(d, s.path, s.kind == StopRef::kLeft ? Side::kLeft : Side::kRight, s.index, c); },
      label, key);
  if (!st) return say_error(st.error().message);
  image_dirty_ = true;
}

void EditorApp::eyedropper_input(Vec2 cm) {
  if (!canvas_mouse_ || !ImGui::IsMouseClicked(0)) return;
  eyedropper_ = false;
  const std::optional<Rgb> c = image_colour_at(cm);
  if (!c) return say_error("eyedropper: no image under the cursor");
  set_selected_stop_colour(*c, "pick colour");
  if (session_->undo_label() == "pick colour") {
    char text[96];
    std::snprintf(text, sizeof text, "picked (%.0f, %.0f, %.0f) for the %s stop %d", c->r, c->g, c->b,
                  selected_stop_.kind == StopRef::kLeft ? "left" : "right", selected_stop_.index);
    say(text);
  }
}

// --- The pen.

std::vector<Vec2> EditorApp::pen_points(bool closed) const {
  std::vector<Vec2> pts;
  const std::size_t k = pen_anchor_.size();
  if (k == 0) return pts;
  pts.push_back(pen_anchor_[0]);
  for (std::size_t i = 0; i + 1 < k; ++i) {
    pts.push_back(pen_out_[i]);
    pts.push_back(pen_in_[i + 1]);
    pts.push_back(pen_anchor_[i + 1]);
  }
  if (closed && k >= 2) {
    pts.push_back(pen_out_[k - 1]);
    pts.push_back(pen_in_[0]);
    pts.push_back(pen_anchor_[0]);
  }
  return pts;
}

void EditorApp::finish_pen(bool closed) {
  const std::size_t k = pen_anchor_.size();
  if (k < 2) {
    pen_anchor_.clear();
    pen_in_.clear();
    pen_out_.clear();
    return say_error("pen: a path needs two points at least (Escape cancels)");
  }
  const std::vector<Vec2> pts = pen_points(closed);
  // Its colours: the image on either side of its first segment's middle, 6 screen pixels off.
  Path probe;
  probe.points = pts;
  const Vec2 mid = probe.eval(0.5), n = left_normal(probe, 0.5) * (6.0 / view_.zoom);
  const Rgb left = image_colour_at(mid + n).value_or(Rgb{255, 255, 255});
  const Rgb right = image_colour_at(mid - n).value_or(Rgb{0, 0, 0});
  // A closed path is smooth where it closes when its first point was dragged into a tangent.
  const bool smooth_close = closed && distance(pen_out_[0], pen_anchor_[0]) > 1e-9;
  int made = -1;
  const Status st = session_->author(
      [&](Document& d) -> Status {
        Result<int> p = add_path(d, pts, left, right, closed, smooth_close);
        if (!p) return p.error();
        made = *p;
        return {};
      },
      closed ? "draw closed path" : "draw path");
  pen_anchor_.clear();
  pen_in_.clear();
  pen_out_.clear();
  pen_dragging_ = false;
  if (!st) return say_error(st.error().message);
  session_->set_selection({made});
  selected_stop_ = StopRef{made, StopRef::kLeft, 0};
  image_dirty_ = true;
  say("drew path " + std::to_string(made) + (closed ? " (closed)" : "") + ": " + std::to_string((pts.size() - 1) / 3) +
      " segments; I picks a colour from the image for the selected stop");
}

void EditorApp::pen_tool_input(Vec2 cm) {
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsKeyPressed(GLFW_KEY_ENTER, false) && !pen_anchor_.empty()) return finish_pen(false);
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) && !pen_anchor_.empty()) {
    pen_anchor_.clear();
    pen_in_.clear();
    pen_out_.clear();
    pen_dragging_ = false;
    return say("pen: path cancelled");
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE, false) && !pen_anchor_.empty()) {
    pen_anchor_.pop_back();
    pen_in_.pop_back();
    pen_out_.pop_back();
    return;
  }
  if (canvas_mouse_ && ImGui::IsMouseDoubleClicked(0)) {
    // The double click's first click put a point (or closed the path); its second ends the path
    // there, and adds no point of its own.
    if (pen_anchor_.size() >= 2 && distance(pen_anchor_.back(), pen_anchor_[pen_anchor_.size() - 2]) * view_.zoom <= 4.0) {
      pen_anchor_.pop_back();
      pen_in_.pop_back();
      pen_out_.pop_back();
    }
    if (pen_anchor_.size() >= 2) return finish_pen(false);
    return;
  }
  if (canvas_mouse_ && ImGui::IsMouseClicked(0)) {
    if (pen_anchor_.size() >= 2 && distance(cm, pen_anchor_[0]) * view_.zoom <= 8.0) return finish_pen(true);
    pen_anchor_.push_back(cm);
    pen_in_.push_back(cm);
    pen_out_.push_back(cm);
    pen_dragging_ = true;
    return;
  }
  if (pen_dragging_) {
    if (!io.MouseDown[0]) {
      pen_dragging_ = false;
      return;
    }
    // A drag pulls a smooth tangent: the handle after the point to the mouse, the one before opposite.
    const Vec2 a = pen_anchor_.back();
    if (distance(cm, a) * view_.zoom > 2.0) {
      pen_out_.back() = cm;
      pen_in_.back() = a * 2.0 - cm;
    }
  }
}

void EditorApp::draw_author_overlay(ImDrawList* dl) {
  // The pen's path so far, its points and the tangent being pulled.
  if (tool_ == Tool::kPen && !pen_anchor_.empty()) {
    const std::vector<Vec2> pts = pen_points(false);
    Path p;
    p.points = pts;
    std::vector<ImVec2> line;
    if (p.segment_count() > 0) window_polyline(p, 4.0, 64, line);
    if (line.size() >= 2) dl->AddPolyline(line.data(), int(line.size()), IM_COL32(255, 255, 255, 230), 0, 2.0f);
    for (std::size_t i = 0; i < pen_anchor_.size(); ++i) {
      const ImVec2 a = iv(view_.to_window(pen_anchor_[i]));
      if (pen_out_[i] != pen_anchor_[i]) {
        dl->AddLine(iv(view_.to_window(pen_in_[i])), iv(view_.to_window(pen_out_[i])), IM_COL32(120, 200, 255, 220), 1.0f);
        dl->AddCircleFilled(iv(view_.to_window(pen_out_[i])), 3.0f, IM_COL32(120, 200, 255, 255));
        dl->AddCircleFilled(iv(view_.to_window(pen_in_[i])), 3.0f, IM_COL32(120, 200, 255, 255));
      }
      dl->AddRectFilled(ImVec2(a.x - 4, a.y - 4), ImVec2(a.x + 4, a.y + 4),
                        i == 0 ? IM_COL32(255, 210, 70, 255) : IM_COL32(255, 255, 255, 255));
      dl->AddRect(ImVec2(a.x - 4, a.y - 4), ImVec2(a.x + 4, a.y + 4), IM_COL32(20, 20, 20, 255));
    }
  }
  // The selected path's stops: colour stops as discs off the curve on their side, blur stops
  // as squares on it; the selected stop ringed.
  const int path = single_selected_path();
  if (path < 0 || !show_paths_) return;
  const Path& p = session_->document().paths[std::size_t(path)];
  auto col = [](Rgb c) { return IM_COL32(int(c.r), int(c.g), int(c.b), 255); };
  for (int side = 0; side < 2; ++side) {
    const std::vector<ColorStop>& stops = side == 0 ? p.left : p.right;
    for (int k = 0; k < int(stops.size()); ++k) {
      const ColorStop& s = stops[std::size_t(k)];
      const ImVec2 at = iv(view_.to_window(stop_marker(p, s.u, side == 0)));
      dl->AddLine(iv(view_.to_window(p.eval(s.u))), at, IM_COL32(20, 20, 20, 200), 1.0f);
      dl->AddCircleFilled(at, 5.5f, col(s.color));
      const bool sel = selected_stop_.path == path && selected_stop_.index == k &&
                       selected_stop_.kind == (side == 0 ? StopRef::kLeft : StopRef::kRight);
      dl->AddCircle(at, sel ? 8.0f : 5.5f, sel ? IM_COL32(255, 210, 70, 255) : IM_COL32(20, 20, 20, 255), 0,
                    sel ? 2.0f : 1.0f);
    }
  }
  for (int k = 0; k < int(p.blur.size()); ++k) {
    const ImVec2 at = iv(view_.to_window(p.eval(p.blur[std::size_t(k)].u)));
    const bool sel = selected_stop_.path == path && selected_stop_.kind == StopRef::kBlur && selected_stop_.index == k;
    dl->AddRectFilled(ImVec2(at.x - 3.5f, at.y - 3.5f), ImVec2(at.x + 3.5f, at.y + 3.5f), IM_COL32(240, 240, 240, 255));
    dl->AddRect(ImVec2(at.x - 3.5f, at.y - 3.5f), ImVec2(at.x + 3.5f, at.y + 3.5f),
                sel ? IM_COL32(255, 210, 70, 255) : IM_COL32(20, 20, 20, 255));
  }
}

// --- The path menu (right-click in the select tool) and joining ends.

bool EditorApp::path_context_input(Vec2 cm) {
  // An end waiting to be joined is forgotten when anything changed since (an undo renumbers).
  if (join_from_ && session_->generation() != join_generation_) join_from_.reset();
  if (join_from_ && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
    join_from_.reset();
    say("join cancelled");
    return true;
  }
  if (!canvas_mouse_) return false;
  if (join_from_ && ImGui::IsMouseClicked(0)) {
    const Pick p = session_->pick(cm);
    const PathEnd from = *join_from_;
    join_from_.reset();
    const Document& d = session_->document();
    if (!p.found() || !p.is_endpoint() || p.path < 0 ||
        (p.point != 0 && p.point != int(d.paths[std::size_t(p.path)].points.size()) - 1)) {
      say_error("join: click a path's end (a square), not the middle of a curve; the join was cancelled");
      return true;
    }
    const PathEnd to{p.path, p.point != 0};
    const Status st = session_->author([&](Document& doc) { return join_ends(doc, from, to); }, "join ends");
    if (!st) say_error(st.error().message);
    else say("joined path " + std::to_string(to.path) + "'s " + (to.at_end ? "end" : "start") + " to path " +
             std::to_string(from.path) + "'s " + (from.at_end ? "end" : "start"));
    image_dirty_ = true;
    return true;
  }
  if (ImGui::IsMouseClicked(1)) {
    context_pick_ = session_->pick(cm);
    if (!context_pick_.found()) return false;
    session_->set_selection({context_pick_.path});
    ImGui::OpenPopup("path menu");
    return true;
  }
  return false;
}

void EditorApp::draw_path_context_menu() {
  if (!ImGui::BeginPopup("path menu")) return;
  const Pick pk = context_pick_;
  const Document& d = session_->document();
  if (pk.path < 0 || pk.path >= int(d.paths.size())) {
    ImGui::EndPopup();
    return;
  }
  const int last = int(d.paths[std::size_t(pk.path)].points.size()) - 1;
  const bool end = pk.is_endpoint() && (pk.point == 0 || pk.point == last);
  const bool joint = pk.kind == PickKind::kJoint && pk.point > 0 && pk.point < last;
  const bool inside = !pk.is_endpoint() && pk.t > 1e-3 && pk.t < 1 - 1e-3;
  ImGui::Text("path %d, %s", pk.path, std::string(to_string(pk.kind)).c_str());
  ImGui::Separator();
  std::function<void()> action;
  if (ImGui::MenuItem("Split the segment here", nullptr, false, inside))
    action = [this, pk] {
      const Status st = session_->author([&](Document& doc) { return split_segment(doc, pk.path, pk.segment, pk.t); },
                                         "split segment");
      if (!st) say_error(st.error().message);
    };
  if (ImGui::MenuItem("Delete this joint (merge its two segments)", nullptr, false, joint))
    action = [this, pk] {
      double err = 0;
      const Status st = session_->author(
          [&](Document& doc) -> Status {
            Result<double> e = merge_joint(doc, pk.path, pk.point / 3);
            if (!e) return e.error();
            err = *e;
            return {};
          },
          "delete joint");
      if (!st) return say_error(st.error().message);
      char text[96];
      std::snprintf(text, sizeof text, "merged the joint: the least-squares fit is within %.2f px of the two segments", err);
      say(text);
    };
  // Stops at the click: the colour (or σ) there, so the picture does not change until edited.
  const double u_here = pk.segment + pk.t;
  const bool on_curve = pk.segment >= 0;
  if (ImGui::MenuItem("Add colour stops here (left and right)", nullptr, false, on_curve))
    action = [this, pk, u_here] {
      int made = -1;
      const Status st = session_->author(
          [&](Document& doc) -> Status {
            const Path& p = doc.paths[std::size_t(pk.path)];
            const Rgb l = p.left_color(u_here), r = p.right_color(u_here);
            Result<int> a = add_color_stop(doc, pk.path, Side::kLeft, u_here, l);
            if (!a) return a.error();
            made = *a;
            return status_of(add_color_stop(doc, pk.path, Side::kRight, u_here, r));
          },
          "add stops");
      if (!st) return say_error(st.error().message);
      selected_stop_ = StopRef{pk.path, StopRef::kLeft, made};
      say("added a stop on each side at u = " + std::to_string(u_here).substr(0, 5) + "; I picks a colour for the left one");
    };
  for (const StopRef::Kind kind : {StopRef::kLeft, StopRef::kRight})
    if (ImGui::MenuItem(kind == StopRef::kLeft ? "Add a left colour stop here" : "Add a right colour stop here", nullptr,
                        false, on_curve))
      action = [this, pk, u_here, kind] {
        const Side side = kind == StopRef::kLeft ? Side::kLeft : Side::kRight;
        int made = -1;
        const Status st = session_->author(
            [&](Document& doc) -> Status {
              const Path& p = doc.paths[std::size_t(pk.path)];
              Result<int> a = add_color_stop(doc, pk.path, side, u_here,
                                             side == Side::kLeft ? p.left_color(u_here) : p.right_color(u_here));
              if (!a) return a.error();
              made = *a;
              return {};
            },
            "add stop");
        if (!st) return say_error(st.error().message);
        selected_stop_ = StopRef{pk.path, kind, made};
      };
  if (ImGui::MenuItem("Add a blur stop here", nullptr, false, on_curve))
    action = [this, pk, u_here] {
      const Status st = session_->author(
          [&](Document& doc) {
            const double sigma = doc.paths[std::size_t(pk.path)].blur_at(u_here);
            return status_of(add_blur_stop(doc, pk.path, u_here, sigma));
          },
          "add blur stop");
      if (!st) say_error(st.error().message);
    };
  if (ImGui::MenuItem("Join this end to another end...", nullptr, false, end)) {
    join_from_ = PathEnd{pk.path, pk.point != 0};
    join_generation_ = session_->generation();
    say("join: click the end to join to this one (it moves here); Escape cancels");
  }
  ImGui::Separator();
  if (ImGui::MenuItem("Reverse the path"))
    action = [this, pk] {
      if (Status st = session_->author([&](Document& doc) { return reverse_path(doc, pk.path); }, "reverse path"); !st)
        say_error(st.error().message);
    };
  if (ImGui::MenuItem("Duplicate the path"))
    action = [this, pk] {
      if (Status st = session_->author([&](Document& doc) { return status_of(duplicate_path(doc, pk.path, {10, 10})); },
                                       "duplicate path");
          !st)
        say_error(st.error().message);
    };
  if (ImGui::MenuItem("Delete the path"))
    action = [this, pk] {
      if (Status st = session_->author([&](Document& doc) { return delete_path(doc, pk.path); }, "delete path"); !st)
        say_error(st.error().message);
      selected_stop_ = {};
    };
  ImGui::EndPopup();
  if (action) {
    action();
    image_dirty_ = true;
  }
}

// --- The Path panel: the single selected path's stops and operations.

void EditorApp::draw_path_panel(int window_w) {
  const int path = single_selected_path();
  if (path < 0) return;
  const Path& p = session_->document().paths[std::size_t(path)];
  const int m = p.segment_count();
  ImGui::SetNextWindowPos(ImVec2(float(window_w) - 380, 30), ImGuiCond_Appearing);
  ImGui::SetNextWindowSize(ImVec2(370, 0), ImGuiCond_Appearing);
  char title[64];
  std::snprintf(title, sizeof title, "Path %d###path panel", path);
  if (!ImGui::Begin(title, nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing)) {
    ImGui::End();
    return;
  }
  ImGui::Text("%d segments%s; stops: %zu left, %zu right, %zu blur", m, p.is_closed() ? ", closed" : "", p.left.size(),
              p.right.size(), p.blur.size());
  // What a widget asks for runs after the panel is drawn: an edit replaces the document, and
  // `p` (and every reference into it) with it.
  std::function<void()> action;
  auto run = [&](std::function<Status(Document&)> op, std::string label, std::string key = "") {
    action = [this, op = std::move(op), label = std::move(label), key = std::move(key)] {
      if (Status s = session_->author(op, label, key); !s) say_error(s.error().message);
      image_dirty_ = true;
    };
  };
  if (ImGui::SmallButton("Reverse")) run([path](Document& d) { return reverse_path(d, path); }, "reverse path");
  ImGui::SameLine();
  if (ImGui::SmallButton("Duplicate"))
    action = [this, path] {
      int made = -1;
      const Status st = session_->author(
          [&](Document& d) -> Status {
            Result<int> c = duplicate_path(d, path, {10, 10});
            if (!c) return c.error();
            made = *c;
            return {};
          },
          "duplicate path");
      if (!st) say_error(st.error().message);
      if (made >= 0) session_->set_selection({made});
      image_dirty_ = true;
    };
  ImGui::SameLine();
  if (ImGui::SmallButton("Delete path")) {
    run([path](Document& d) { return delete_path(d, path); }, "delete path");
    selected_stop_ = StopRef{};
  }
  ImGui::SameLine();
  if (ImGui::SmallButton(eyedropper_ ? "Pick: click the image" : "Eyedropper (I)")) eyedropper_ = !eyedropper_;
  // One step per gesture: a widget's edits merge until it is let go (the key counts gestures).
  if (!ImGui::IsAnyItemActive()) ++panel_gesture_;
  const std::string gesture = std::to_string(panel_gesture_);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const std::vector<ColorStop>& stops = left ? p.left : p.right;
    const Side sd = left ? Side::kLeft : Side::kRight;
    ImGui::Separator();
    ImGui::Text("%s colour stops", left ? "Left" : "Right");
    for (int k = 0; k < int(stops.size()); ++k) {
      ImGui::PushID(side * 10000 + k);
      const ColorStop s = stops[std::size_t(k)];
      float c[3] = {float(s.color.r / 255.0), float(s.color.g / 255.0), float(s.color.b / 255.0)};
      const bool sel = selected_stop_.path == path && selected_stop_.index == k &&
                       selected_stop_.kind == (left ? StopRef::kLeft : StopRef::kRight);
      if (ImGui::RadioButton("##sel", sel)) selected_stop_ = StopRef{path, left ? StopRef::kLeft : StopRef::kRight, k};
      ImGui::SameLine();
      if (ImGui::ColorEdit3("##c", c, ImGuiColorEditFlags_NoInputs)) {
        const Rgb to{std::round(c[0] * 255.0), std::round(c[1] * 255.0), std::round(c[2] * 255.0)};
        run([=](Document& d) { return set_color_stop(d, path, sd, k, to); }, "stop colour", "colour " + gesture);
      }
      ImGui::SameLine();
      ImGui::SetNextItemWidth(140);
      float u = float(s.u);
      if (ImGui::DragFloat("u##u", &u, 0.005f, 0.0f, float(m), "%.3f")) {
        // Between its neighbours: the list's order (and so which stop this slider moves) holds;
        // the canvas drag takes a stop past others.
        const double lo = k > 0 ? stops[std::size_t(k - 1)].u : 0.0;
        const double hi = k + 1 < int(stops.size()) ? stops[std::size_t(k + 1)].u : double(m);
        const double to = std::clamp(double(u), lo, hi);
        run([=](Document& d) { return status_of(move_color_stop(d, path, sd, k, to)); }, "move stop", "u " + gesture);
      }
      ImGui::SameLine();
      if (ImGui::SmallButton("x")) {
        run([=](Document& d) { return delete_color_stop(d, path, sd, k); }, "delete stop");
        selected_stop_ = StopRef{};
      }
      ImGui::PopID();
    }
    ImGui::PushID(side);
    if (ImGui::SmallButton(left ? "Add a left stop" : "Add a right stop")) {
      // At the middle of the path, the colour there (the picture does not change until edited).
      const double u = m / 2.0;
      const Rgb c = left ? p.left_color(u) : p.right_color(u);
      const StopRef::Kind kind = left ? StopRef::kLeft : StopRef::kRight;
      action = [this, path, sd, u, c, kind] {
        int made = -1;
        const Status st = session_->author(
            [&](Document& d) -> Status {
              Result<int> r = add_color_stop(d, path, sd, u, c);
              if (!r) return r.error();
              made = *r;
              return {};
            },
            "add stop");
        if (!st) say_error(st.error().message);
        if (made >= 0) selected_stop_ = StopRef{path, kind, made};
        image_dirty_ = true;
      };
    }
    ImGui::PopID();
  }
  ImGui::Separator();
  ImGui::Text("Blur stops (sigma in pixels)");
  for (int k = 0; k < int(p.blur.size()); ++k) {
    ImGui::PushID(20000 + k);
    const BlurStop b = p.blur[std::size_t(k)];
    float sigma = float(b.sigma), u = float(b.u);
    ImGui::SetNextItemWidth(110);
    if (ImGui::DragFloat("sigma", &sigma, 0.05f, 0.0f, 200.0f, "%.2f")) {
      const double to = std::max(0.0, double(sigma));
      run([=](Document& d) { return set_blur_stop(d, path, k, to); }, "blur", "sigma " + gesture);
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    if (ImGui::DragFloat("u", &u, 0.005f, 0.0f, float(m), "%.3f")) {
      const double lo = k > 0 ? p.blur[std::size_t(k - 1)].u : 0.0;
      const double hi = k + 1 < int(p.blur.size()) ? p.blur[std::size_t(k + 1)].u : double(m);
      const double to = std::clamp(double(u), lo, hi);
      run([=](Document& d) { return status_of(move_blur_stop(d, path, k, to)); }, "move blur stop", "bu " + gesture);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) run([=](Document& d) { return delete_blur_stop(d, path, k); }, "delete blur stop");
    ImGui::PopID();
  }
  if (ImGui::SmallButton("Add a blur stop")) {
    const double sigma = p.blur_at(m / 2.0);
    run([=](Document& d) { return status_of(add_blur_stop(d, path, m / 2.0, sigma)); }, "add blur stop");
  }
  ImGui::End();
  if (action) action();
}

}  // namespace dcshape::editor
