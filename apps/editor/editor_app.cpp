#include "editor_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/document_io.h"

namespace dcshape::editor {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ImVec2 iv(Vec2 p) { return ImVec2(float(p.x), float(p.y)); }

const char* state_name(BindState s) {
  switch (s) {
    case BindState::kNoHandles: return "no handles";
    case BindState::kStale: return "not bound";
    case BindState::kRunning: return "binding";
    case BindState::kReady: return "bound";
    case BindState::kFailed: return "bind failed";
  }
  return "";
}

constexpr float kHandleRadius = 7.0f;  // screen pixels, whatever the zoom

}  // namespace

EditorApp::EditorApp() : session_(std::make_unique<EditorSession>(Document{})) {}

EditorApp::~EditorApp() {
  if (texture_) glDeleteTextures(1, &texture_);
}

Status EditorApp::open(const std::string& path) {
  Result<LoadedDocument> d = load_document(path);
  if (!d) return d.error();
  session_ = std::make_unique<EditorSession>(d->document);
  path_ = path;
  selected_handle_ = -1;
  need_fit_ = true;
  image_dirty_ = true;
  renderer_.reset_warm_start();
  message_ = "opened " + path;
  for (const std::string& w : d->warnings) message_ += "; " + w;
  return {};
}

Status EditorApp::load_rig(const std::string& path) {
  Result<Rig> r = read_rig(path);
  if (!r) return r.error();
  if (r->has_cage()) return Error{path + ": cages are not supported by the editor yet (point handles only)"};
  for (const PointHandle& h : r->handles) session_->add_handle(h.rest + h.translate);
  message_ = "loaded " + std::to_string(r->handles.size()) + " handles from " + path;
  return {};
}

bool EditorApp::busy() const {
  return session_->bind_state() == BindState::kRunning || image_dirty_ || image_preview_;
}

void EditorApp::fit() {
  const Document& d = session_->document();
  view_.fit(std::max(1, d.width), std::max(1, d.height), win_w_, win_h_ - 50.0);
  view_.offset.y += 22;  // below the menu bar
}

bool EditorApp::save(const std::string& path) {
  if (path.empty()) return false;
  Status s = save_document(session_->document(), path);
  if (!s) {
    message_ = s.error().message;
    return false;
  }
  session_->mark_saved();
  path_ = path;
  message_ = "saved " + path;
  return true;
}

void EditorApp::frame(int window_w, int window_h) {
  const bool resized = window_w != win_w_ || window_h != win_h_;
  win_w_ = window_w;
  win_h_ = window_h;
  if (need_fit_ || (resized && win_w_ > 0)) {
    fit();
    need_fit_ = false;
  }
  const double t = now_s();
  if (last_frame_time_ > 0) fps_ = 0.9 * fps_ + 0.1 / std::max(1e-6, t - last_frame_time_);
  last_frame_time_ = t;

  if (session_->poll()) image_dirty_ = true;
  // The handle tool keeps the binding current: a stale binding starts binding by itself.
  if (tool_ == Tool::kHandles && session_->bind_state() == BindState::kStale) session_->start_bind();

  draw_menu();
  handle_shortcuts();
  handle_canvas_input();
  update_image();

  // The image, then the overlays, behind every ImGui window.
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  const Document& d = session_->document();
  bg->AddRectFilled(ImVec2(0, 0), ImVec2(float(win_w_), float(win_h_)), IM_COL32(60, 60, 64, 255));
  if (texture_) {
    bg->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), iv(view_.to_window({0, 0})),
                 iv(view_.to_window({double(d.width), double(d.height)})));
  }
  draw_overlays();
  draw_status(window_w, window_h);
  if (show_help_) draw_help();
  draw_path_prompt();
}

void EditorApp::draw_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  auto start_prompt = [&](Prompt p, const std::string& initial) {
    prompt_ = p;
    std::snprintf(prompt_text_, sizeof prompt_text_, "%s", initial.c_str());
  };
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) start_prompt(Prompt::kOpen, path_);
    if (ImGui::MenuItem("Save", "Ctrl+S", false, !path_.empty())) save(path_);
    if (ImGui::MenuItem("Save as...")) start_prompt(Prompt::kSaveAs, path_);
    if (ImGui::MenuItem("Export PNG...")) start_prompt(Prompt::kExport, path_.empty() ? "out.png" : path_ + ".png");
    ImGui::Separator();
    if (ImGui::MenuItem("Load handles (rig)...")) start_prompt(Prompt::kLoadRig, "rig.json");
    if (ImGui::MenuItem("Save handles (rig)...")) start_prompt(Prompt::kSaveRig, "rig.json");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) quit_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem(("Undo " + session_->undo_label()).c_str(), "Ctrl+Z", false, session_->can_undo())) {
      session_->undo();
      image_dirty_ = true;
    }
    if (ImGui::MenuItem(("Redo " + session_->redo_label()).c_str(), "Ctrl+Shift+Z", false, session_->can_redo())) {
      session_->redo();
      image_dirty_ = true;
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Tools")) {
    if (ImGui::MenuItem("Local edit", "L", tool_ == Tool::kLocal)) tool_ = Tool::kLocal;
    if (ImGui::MenuItem("Point handles", "H", tool_ == Tool::kHandles)) tool_ = Tool::kHandles;
    if (ImGui::MenuItem("Bind now", "B", false, !session_->handles().empty())) session_->start_bind();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit to window", "F")) fit();
    if (ImGui::MenuItem("100 %", "1")) {
      const Document& d = session_->document();
      view_.actual_size(d.width, d.height, win_w_, win_h_);
    }
    ImGui::MenuItem("Paths", "P", &show_paths_);
    ImGui::MenuItem("Control points", "C", &show_points_);
    ImGui::MenuItem("Junctions", "J", &show_junctions_);
    ImGui::MenuItem("Handles", nullptr, &show_handles_);
    ImGui::MenuItem("Help", "F1", &show_help_);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void EditorApp::handle_shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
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
    if (pressed(GLFW_KEY_S)) {
      if (path_.empty()) {
        prompt_ = Prompt::kSaveAs;
      } else {
        save(path_);
      }
    }
    if (pressed(GLFW_KEY_O)) prompt_ = Prompt::kOpen;
    if (pressed(GLFW_KEY_Q)) quit_ = true;
    return;
  }
  if (pressed(GLFW_KEY_L)) tool_ = Tool::kLocal;
  if (pressed(GLFW_KEY_H)) tool_ = Tool::kHandles;
  if (pressed(GLFW_KEY_B)) session_->start_bind();
  if (pressed(GLFW_KEY_F)) fit();
  if (pressed(GLFW_KEY_1)) {
    const Document& d = session_->document();
    view_.actual_size(d.width, d.height, win_w_, win_h_);
  }
  if (pressed(GLFW_KEY_P)) show_paths_ = !show_paths_;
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
    if (session_->dragging_handle()) session_->cancel_handle_drag();
    if (session_->dragging_local()) session_->cancel_local_drag();
    if (session_->bind_state() == BindState::kRunning) session_->cancel_bind();
    image_dirty_ = true;
  }
  if ((pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) && selected_handle_ >= 0) {
    session_->remove_handle(selected_handle_);
    selected_handle_ = -1;
  }
}

void EditorApp::handle_canvas_input() {
  ImGuiIO& io = ImGui::GetIO();
  const Vec2 mouse{io.MousePos.x, io.MousePos.y};
  const Vec2 cm = view_.to_canvas(mouse);
  // Pan: middle drag, or space + left drag.
  const bool space = ImGui::IsKeyDown(GLFW_KEY_SPACE) && !io.WantTextInput;
  if (!io.WantCaptureMouse && (ImGui::IsMouseClicked(2) || (space && ImGui::IsMouseClicked(0)))) panning_ = true;
  if (panning_) {
    view_.pan({io.MouseDelta.x, io.MouseDelta.y});
    if (!io.MouseDown[2] && !io.MouseDown[0]) panning_ = false;
    return;
  }
  const double handle_pick = kHandleRadius * 1.6 / view_.zoom;  // canvas pixels
  if (!io.WantCaptureMouse && io.MouseWheel != 0.0f) {
    const int hovered = session_->handle_at(cm, handle_pick);
    const int h = hovered >= 0 ? hovered : selected_handle_;
    if (tool_ == Tool::kHandles && (io.KeyAlt || io.KeyShift) && h >= 0 &&
        session_->bind_state() == BindState::kReady && session_->begin_handle_drag(h)) {
      // Alt + wheel turns the handle by 5° a step; Shift + wheel scales it by 5 % a step.
      const PointHandle& ph = session_->handles()[std::size_t(h)];
      const double rot = ph.rotate_deg + (io.KeyAlt ? 5.0 * io.MouseWheel : 0.0);
      const double scale = ph.scale * (io.KeyShift ? std::pow(1.05, io.MouseWheel) : 1.0);
      session_->move_handle_drag(session_->handle_position(h), rot, scale);
      session_->end_handle_drag();
      selected_handle_ = h;
      image_dirty_ = true;
    } else {
      view_.zoom_about(mouse, std::pow(1.15, io.MouseWheel));
    }
  }

  if (tool_ == Tool::kLocal) {
    if (!io.WantCaptureMouse && ImGui::IsMouseClicked(0)) {
      const Pick p = session_->begin_local_drag(cm);
      message_ = p.found() ? "dragging path " + std::to_string(p.path) : "nothing to grab here";
    }
    if (session_->dragging_local()) {
      if (io.MouseDown[0]) {
        if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
          session_->move_local_drag(cm);
          image_dirty_ = true;
        }
      } else {
        session_->end_local_drag();
        image_dirty_ = true;
      }
    }
    return;
  }

  // Point-handle tool.
  if (!io.WantCaptureMouse && ImGui::IsMouseClicked(0)) {
    const int h = session_->handle_at(cm, handle_pick);
    if (h >= 0) {
      selected_handle_ = h;
      if (!session_->begin_handle_drag(h)) message_ = std::string("cannot move the handle yet: ") + state_name(session_->bind_state());
    } else if (cm.x >= 0 && cm.y >= 0 && cm.x <= session_->document().width && cm.y <= session_->document().height) {
      selected_handle_ = session_->add_handle(cm);
      message_ = "added handle " + std::to_string(selected_handle_);
    }
  }
  if (!io.WantCaptureMouse && ImGui::IsMouseClicked(1)) {
    const int h = session_->handle_at(cm, handle_pick);
    if (h >= 0) {
      session_->remove_handle(h);
      selected_handle_ = -1;
    }
  }
  if (session_->dragging_handle()) {
    if (io.MouseDown[0]) {
      if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) {
        session_->move_handle_drag(cm);
        image_dirty_ = true;
      }
    } else {
      session_->end_handle_drag();
      image_dirty_ = true;
    }
  }
}

void EditorApp::update_image() {
  const bool dragging = session_->dragging_handle() || session_->dragging_local();
  // While dragging: a half-size preview every frame; on release: full size.
  if (!image_dirty_ && !(image_preview_ && !dragging)) return;
  const Document& d = session_->document();
  if (d.width <= 0 || d.height <= 0 || d.paths.empty()) {
    image_dirty_ = false;
    return;
  }
  topology_ = find_topology(d);  // the junction overlay follows the document
  RenderOptions ro;
  ro.scale = dragging ? 0.5 : 1.0;
  const double t0 = now_s();
  Status s = renderer_.render_into(d, ro, image_);
  render_ms_ = (now_s() - t0) * 1000.0;
  if (!s) {
    message_ = s.error().message;
  } else {
    upload_texture();
  }
  image_dirty_ = false;
  image_preview_ = dragging;
}

void EditorApp::upload_texture() {
  const Image8 rgb = to_rgb8(image_);
  if (!texture_) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, rgb.width, rgb.height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data.data());
  tex_w_ = rgb.width;
  tex_h_ = rgb.height;
}

void EditorApp::draw_overlays() {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const Document& d = session_->document();
  if (show_paths_) {
    std::vector<ImVec2> pts;
    for (const Path& p : d.paths) {
      pts.clear();
      for (int s = 0; s < p.segment_count(); ++s) {
        const Cubic c = p.segment(s);
        for (int k = (s == 0 ? 0 : 1); k <= 12; ++k) pts.push_back(iv(view_.to_window(c.eval(k / 12.0))));
      }
      if (pts.size() >= 2) dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(20, 20, 20, 110), 0, 1.0f);
    }
  }
  if (show_points_) {
    for (const Path& p : d.paths)
      for (int s = 0; s < p.segment_count(); ++s) {
        const Cubic c = p.segment(s);
        dl->AddLine(iv(view_.to_window(c.p[0])), iv(view_.to_window(c.p[1])), IM_COL32(40, 90, 220, 200));
        dl->AddLine(iv(view_.to_window(c.p[3])), iv(view_.to_window(c.p[2])), IM_COL32(40, 90, 220, 200));
        for (int k = 0; k < 4; ++k) {
          const ImVec2 q = iv(view_.to_window(c.p[std::size_t(k)]));
          dl->AddRectFilled(ImVec2(q.x - 2, q.y - 2), ImVec2(q.x + 2, q.y + 2),
                            k == 0 || k == 3 ? IM_COL32(255, 255, 255, 230) : IM_COL32(40, 90, 220, 230));
        }
      }
  }
  if (show_junctions_) {
    for (const Junction& j : topology_.junctions) {
      const ImVec2 q = iv(view_.to_window(j.position));
      if (j.smooth)
        dl->AddCircle(q, 4.0f, IM_COL32(30, 200, 90, 230), 12, 2.0f);
      else
        dl->AddRect(ImVec2(q.x - 4, q.y - 4), ImVec2(q.x + 4, q.y + 4), IM_COL32(240, 140, 20, 230), 0, 0, 2.0f);
    }
  }
  if (show_handles_) {
    for (int i = 0; i < int(session_->handles().size()); ++i) {
      const ImVec2 q = iv(view_.to_window(session_->handle_position(i)));
      const bool sel = i == selected_handle_;
      // A dark ring around a light disc: readable on any colour.
      dl->AddCircleFilled(q, kHandleRadius + 2, IM_COL32(0, 0, 0, 220), 20);
      dl->AddCircleFilled(q, kHandleRadius, sel ? IM_COL32(255, 210, 40, 255) : IM_COL32(255, 255, 255, 255), 20);
      const PointHandle& h = session_->handles()[std::size_t(i)];
      const double a = h.rotate_deg * M_PI / 180.0;
      dl->AddLine(q, ImVec2(q.x + float(kHandleRadius * std::cos(a)), q.y + float(kHandleRadius * std::sin(a))),
                  IM_COL32(0, 0, 0, 255), 2.0f);
    }
  }
}

void EditorApp::draw_status(int window_w, int window_h) {
  ImGui::SetNextWindowPos(ImVec2(0, float(window_h) - 26));
  ImGui::SetNextWindowSize(ImVec2(float(window_w), 26));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 cm = view_.to_canvas({io.MousePos.x, io.MousePos.y});
  const BindState bs = session_->bind_state();
  ImGui::Text("%s | (%.1f, %.1f) | %d handles, %s", tool_ == Tool::kLocal ? "local edit" : "handles", cm.x, cm.y,
              int(session_->handles().size()), state_name(bs));
  ImGui::SameLine();
  if (bs == BindState::kRunning) {
    const BindStage st = session_->bind_progress();
    char label[64];
    std::snprintf(label, sizeof label, "%s %d/%d", st.stage, st.index, st.total);
    ImGui::ProgressBar(st.total > 0 ? float(st.index) / float(st.total) : 0.0f, ImVec2(160, 0), label);
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) session_->cancel_bind();
    ImGui::SameLine();
  }
  ImGui::Text("| bind %.2f s | update %.3f ms | render %.1f ms%s | %.0f FPS | %s%s", session_->last_bind_seconds(),
              session_->last_update_ms(), render_ms_, image_preview_ ? " (preview)" : "", fps_,
              session_->modified() ? "modified | " : "", message_.c_str());
  ImGui::End();
}

void EditorApp::draw_help() {
  ImGui::SetNextWindowPos(ImVec2(40, 60), ImGuiCond_FirstUseEver);
  ImGui::Begin("Help (F1)", &show_help_, ImGuiWindowFlags_AlwaysAutoResize);
  static const char* rows[][2] = {
      {"L", "local edit tool: drag near a curve or a junction"},
      {"H", "point-handle tool: click to add, drag to move, right-click or Delete to remove"},
      {"Alt + wheel", "turn the handle under the cursor by 5 degrees"},
      {"Shift + wheel", "scale the handle under the cursor by 5 %"},
      {"B", "bind now (the handle tool binds by itself when needed)"},
      {"wheel", "zoom about the cursor"},
      {"middle drag, Space + drag", "pan"},
      {"F / 1", "fit to window / 100 %"},
      {"P / C / J", "toggle paths / control points / junctions"},
      {"O", "all overlays off / on"},
      {"Ctrl+Z / Ctrl+Shift+Z", "undo / redo (one drag per step)"},
      {"Ctrl+S / Ctrl+O / Ctrl+Q", "save / open / quit"},
      {"Escape", "cancel the drag or the bind"},
      {"F1", "this help"}};
  for (const auto& r : rows) {
    ImGui::TextUnformatted(r[0]);
    ImGui::SameLine(200);
    ImGui::TextUnformatted(r[1]);
  }
  ImGui::End();
}

void EditorApp::draw_path_prompt() {
  if (prompt_ == Prompt::kNone) return;
  static const char* titles[] = {"", "Open file", "Save as", "Export PNG", "Load handles", "Save handles"};
  const char* title = titles[int(prompt_)];
  ImGui::OpenPopup(title);
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Path:");
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("##path", prompt_text_, sizeof prompt_text_, ImGuiInputTextFlags_EnterReturnsTrue);
    const bool ok = ImGui::Button("OK") || enter;
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel");
    if (ok) {
      const std::string p = prompt_text_;
      Status s;
      switch (prompt_) {
        case Prompt::kOpen: s = open(p); break;
        case Prompt::kSaveAs: save(p); break;
        case Prompt::kExport: {
          Renderer r(2);
          Result<Image> img = r.render(session_->document(), {});
          s = img ? write_png(to_rgb8(*img), p) : Status(img.error());
          if (s) message_ = "exported " + p;
          break;
        }
        case Prompt::kLoadRig: s = load_rig(p); break;
        case Prompt::kSaveRig: s = write_file_atomically(p, write_rig(session_->rig())); if (s) message_ = "saved " + p; break;
        case Prompt::kNone: break;
      }
      if (!s) message_ = s.error().message;
      image_dirty_ = true;
    }
    if (ok || cancel) {
      prompt_ = Prompt::kNone;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace dcshape::editor
