#include "editor_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/mesh/scalar_raster.h"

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
constexpr float kCageVertex = 5.0f;    // half the side of a cage vertex's square, screen pixels

// A perceptually ordered map for weights in [0, 1]: dark blue, teal, green, yellow.
void weight_colour(float w, std::uint8_t* rgba) {
  static const float stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const float t = std::clamp(w, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(3, int(t));
  const float f = t - float(i);
  for (int c = 0; c < 3; ++c) rgba[c] = std::uint8_t(stops[i][c] + f * (stops[i + 1][c] - stops[i][c]) + 0.5f);
  rgba[3] = 170;
}

}  // namespace

EditorApp::EditorApp(RecoveryStore recovery, double autosave_seconds)
    : session_(std::make_unique<EditorSession>(Document{})),
      recovery_(std::move(recovery)),
      autosave_seconds_(autosave_seconds) {}

EditorApp::~EditorApp() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (weights_texture_) glDeleteTextures(1, &weights_texture_);
}

Status EditorApp::open(const std::string& path) {
  Result<LoadedDocument> d = load_document(path);
  if (!d) return d.error();
  session_ = std::make_unique<EditorSession>(d->document);
  path_ = path;
  selected_handle_ = -1;
  selected_cage_vertex_ = -1;
  draft_.clear();
  mesh_dirty_ = weights_dirty_ = true;
  need_fit_ = true;
  image_dirty_ = true;
  renderer_.reset_warm_start();
  // Thousands of curves cover the picture: their outlines start hidden (P shows them).
  show_paths_ = d->document.segment_count() <= 1000;
  message_ = "opened " + path;
  for (const std::string& w : d->warnings) message_ += "; " + w;
  autosaved_generation_ = session_->generation();
  recovery_offer_.reset();
  Result<std::optional<Recovered>> rec = recovery_.find(path);
  if (!rec)
    message_ += "; a recovery file exists but cannot be read: " + rec.error().message;
  else if (rec->has_value())
    recovery_offer_ = std::move(**rec);
  return {};
}

void EditorApp::request_open(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".json") {  // a rig: it adds to the document, nothing is lost
    if (Status s = load_rig(path); !s) message_ = s.error().message;
    return;
  }
  if (session_->modified()) {
    pending_ = Pending::kOpen;
    pending_path_ = path;
    return;
  }
  if (Status s = open(path); !s) message_ = s.error().message;
}

void EditorApp::request_quit() {
  if (session_->modified()) {
    pending_ = Pending::kQuit;
    return;
  }
  recovery_.discard(path_);
  quit_ = true;
}

void EditorApp::run_pending() {
  const Pending p = pending_;
  pending_ = Pending::kNone;
  if (p == Pending::kQuit) {
    recovery_.discard(path_);
    quit_ = true;
  } else if (p == Pending::kOpen) {
    recovery_.discard(path_);
    if (Status s = open(pending_path_); !s) message_ = s.error().message;
  }
}

// The export renders a copy of the document on a thread of its own, so that editing goes on;
// Cancel (or a new export) stops the render (RenderOptions::cancel) and nothing is written.
struct EditorApp::ExportJob {
  std::thread worker;
  std::atomic<bool> done{false};
  std::atomic<bool> cancel{false};
  std::string path, error;
  int width = 0, height = 0;
  std::string png;  // the encoded file, written by the UI thread unless cancelled
  ~ExportJob() {
    if (worker.joinable()) worker.join();
  }
};

void EditorApp::start_export(const std::string& path) {
  cancel_export();
  auto job = std::make_shared<ExportJob>();
  job->path = path;
  RenderOptions ro;
  ro.scale = export_scale_;
  ro.keep_work_memory = false;  // one image: free the scratch as soon as it is done with
  ro.cancel = &job->cancel;     // the job outlives its worker (its destructor joins)
  ExportJob* j = job.get();
  job->worker = std::thread([j, doc = session_->document(), ro] {
    Renderer r(2);
    Result<Image> img = r.render(doc, ro);
    Result<std::string> png = img ? encode_png(to_rgb8(*img, &r.pool()), &r.pool())
                                  : Result<std::string>(img.error());
    if (png) {
      j->width = img->width;
      j->height = img->height;
      j->png = std::move(*png);
    } else {
      j->error = png.error().message;
    }
    j->done.store(true);
  });
  export_ = job;
  message_ = "exporting " + path + " ...";
}

void EditorApp::cancel_export() {
  if (!export_) return;
  export_->cancel.store(true);
  export_.reset();  // joins: the render stops at its next check (a solver iteration)
  message_ = "export cancelled; nothing written";
}

void EditorApp::poll_export() {
  if (!export_ || !export_->done.load()) return;
  const std::shared_ptr<ExportJob> job = std::move(export_);
  if (!job->error.empty()) {
    message_ = job->error;
    return;
  }
  const Status s = write_file_atomically(job->path, job->png);
  message_ = s ? "exported " + job->path + " (" + std::to_string(job->width) + " x " +
                     std::to_string(job->height) + ")"
               : s.error().message;
}

void EditorApp::start_recording(int window_w, int window_h, const std::string& path) {
  recorder_ = std::make_unique<ReplayRecorder>(window_w, window_h);
  record_path_ = path;
  message_ = "recording input";
}

Status EditorApp::stop_recording(const std::string& path) {
  if (!recorder_) return {};
  const std::string out = path.empty() ? record_path_ : path;
  const Status s = write_file_atomically(out, write_replay(recorder_->replay()));
  if (s) message_ = "recorded " + std::to_string(recorder_->frames()) + " frames to " + out;
  recorder_.reset();
  return s;
}

void EditorApp::autosave() {
  if (autosave_seconds_ <= 0 || !session_->modified()) return;
  const double t = now_s();
  const bool dragging = session_->dragging_handle() || session_->dragging_local();
  // After every completed step, and every autosave_seconds_ during a long drag.
  const bool stepped = !dragging && session_->generation() != autosaved_generation_;
  const bool due = dragging && t - last_autosave_ >= autosave_seconds_;
  if (!stepped && !due) return;
  const EditorSession::Snapshot snap = session_->snapshot();
  if (Status s = recovery_.save(path_, snap.document, snap.rig); !s) {
    message_ = "autosave failed: " + s.error().message;
  }
  autosaved_generation_ = session_->generation();
  last_autosave_ = t;
}

Status EditorApp::load_rig(const std::string& path) {
  Result<Rig> r = read_rig(path);
  if (!r) return r.error();
  if (Status s = session_->set_rig(*r); !s) return Error{path + ": " + s.error().message};
  selected_handle_ = selected_cage_vertex_ = -1;
  message_ = "loaded " + std::to_string(r->handles.size()) + " handles" +
             (r->has_cage() ? " and a " + std::to_string(r->cage.rest.size()) + "-vertex cage" : "") + " from " + path;
  need_fit_ = r->has_cage();  // the cage may reach beyond the canvas
  if (r->has_cage() && r->handles.empty()) tool_ = Tool::kCage;
  else if (!r->handles.empty()) tool_ = Tool::kHandles;
  return {};
}

bool EditorApp::busy() const {
  return session_->bind_state() == BindState::kRunning || image_dirty_ || image_preview_ || export_ != nullptr;
}

void EditorApp::fit() {
  // The canvas, and the cage where it reaches beyond the canvas.
  const Document& d = session_->document();
  Box2 box;
  box.add(Vec2{0, 0});
  box.add(Vec2{double(std::max(1, d.width)), double(std::max(1, d.height))});
  for (const Vec2& v : session_->cage().target) box.add(v);
  view_.fit_box(box, win_w_, win_h_ - 50.0);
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
  recovery_.discard(path_);  // the file has it all now
  recovery_.discard(path);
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
  // The handle and cage tools keep the binding current: a stale binding starts binding by itself.
  if ((tool_ == Tool::kHandles || (tool_ == Tool::kCage && draft_.empty())) &&
      session_->bind_state() == BindState::kStale)
    session_->start_bind();

  draw_menu();
  // While a dialog is open, the canvas and the shortcuts wait.
  if (!ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId) && prompt_ == Prompt::kNone &&
      pending_ == Pending::kNone && !recovery_offer_) {
    handle_shortcuts();
    handle_canvas_input();
  }
  update_image();
  autosave();
  poll_export();

  // The image, then the overlays, behind every ImGui window.
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  const Document& d = session_->document();
  bg->AddRectFilled(ImVec2(0, 0), ImVec2(float(win_w_), float(win_h_)), IM_COL32(60, 60, 64, 255));
  if (texture_) {
    bg->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), iv(view_.to_window({0, 0})),
                 iv(view_.to_window({double(d.width), double(d.height)})));
  }
  if (show_weights_) {
    update_weights_texture();
    if (weights_function_ >= 0)
      bg->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(weights_texture_)),
                   iv(view_.to_window(weights_box_.first)), iv(view_.to_window(weights_box_.second)));
  }
  draw_overlays();
  draw_status(window_w, window_h);
  if (show_help_) draw_help();
  draw_path_prompt();
  draw_confirm();
  draw_recovery_offer();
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
    if (!recording()) {
      if (ImGui::MenuItem("Record input...")) start_recording(win_w_, win_h_);
    } else if (ImGui::MenuItem("Stop recording and save...")) {
      start_prompt(Prompt::kSaveRecording, record_path_.empty() ? "recording.json" : record_path_);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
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
    const bool paper = session_->local_mode() == EditMode::kPaper;
    if (ImGui::MenuItem("  follow mode: the point under the cursor follows it", "M", !paper))
      session_->set_local_mode(EditMode::kFollow);
    if (ImGui::MenuItem("  paper mode: move the control point behind t = 1/3 or 2/3", "M", paper))
      session_->set_local_mode(EditMode::kPaper);
    if (ImGui::MenuItem("Point handles", "H", tool_ == Tool::kHandles)) tool_ = Tool::kHandles;
    if (ImGui::MenuItem("Cage", "G", tool_ == Tool::kCage)) tool_ = Tool::kCage;
    if (ImGui::MenuItem("Cage around all paths", "A")) default_cage();
    if (ImGui::MenuItem("Remove cage", nullptr, false, session_->has_cage())) {
      session_->remove_cage();
      selected_cage_vertex_ = -1;
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Bind now", "B", false, session_->bind_state() != BindState::kNoHandles)) session_->start_bind();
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
    ImGui::MenuItem("Handles and cage", nullptr, &show_handles_);
    ImGui::MenuItem("Triangulation", "T", &show_mesh_);
    ImGui::MenuItem("Weights of the selected handle", "W", &show_weights_);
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
    if (pressed(GLFW_KEY_O)) {
      prompt_ = Prompt::kOpen;
      std::snprintf(prompt_text_, sizeof prompt_text_, "%s", path_.c_str());
    }
    if (pressed(GLFW_KEY_Q)) request_quit();
    return;
  }
  if (pressed(GLFW_KEY_L)) tool_ = Tool::kLocal;
  if (pressed(GLFW_KEY_H)) tool_ = Tool::kHandles;
  if (pressed(GLFW_KEY_G)) tool_ = Tool::kCage;
  if (pressed(GLFW_KEY_A)) default_cage();
  if (pressed(GLFW_KEY_M)) {
    const bool paper = session_->local_mode() == EditMode::kPaper;
    session_->set_local_mode(paper ? EditMode::kFollow : EditMode::kPaper);
    message_ = paper ? "local edits: follow mode" : "local edits: paper mode (simulation points t = 1/3, 2/3)";
  }
  if (pressed(GLFW_KEY_T)) show_mesh_ = !show_mesh_;
  if (pressed(GLFW_KEY_W)) show_weights_ = !show_weights_;
  if (tool_ == Tool::kCage && !draft_.empty()) {
    if (pressed(GLFW_KEY_ENTER) && draft_.close()) close_draft();
    if (pressed(GLFW_KEY_BACKSPACE)) draft_.remove_last();
    if (pressed(GLFW_KEY_ESCAPE)) {
      draft_.clear();
      message_ = "cage cancelled";
    }
    return;
  }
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
  if ((pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE))) {
    if (tool_ == Tool::kCage && session_->has_cage()) {
      session_->remove_cage();
      selected_cage_vertex_ = -1;
      message_ = "cage removed";
    } else if (selected_handle_ >= 0) {
      session_->remove_handle(selected_handle_);
      selected_handle_ = -1;
    }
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
    if (tool_ == Tool::kHandles && (io.KeyAlt || io.KeyShift) && h >= 0 && session_->can_drag_handle(h) &&
        session_->begin_handle_drag(h)) {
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

  if (tool_ == Tool::kCage) {
    cage_tool_input(cm, kCageVertex * 2.0 / view_.zoom);
    return;
  }
  if (tool_ == Tool::kLocal) {
    if (!io.WantCaptureMouse && ImGui::IsMouseClicked(0)) {
      const Pick p = session_->begin_local_drag(cm);
      message_ = p.found() ? "dragging path " + std::to_string(p.path) : "nothing to grab here";
    }
    follow_drag(cm);
    return;
  }

  // Point-handle tool.
  if (!io.WantCaptureMouse && ImGui::IsMouseClicked(0)) {
    const int h = session_->handle_at(cm, handle_pick);
    if (h >= 0) {
      selected_handle_ = h;
      selected_cage_vertex_ = -1;
      if (!session_->begin_handle_drag(h)) message_ = not_draggable("handle " + std::to_string(h));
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
  follow_drag(cm);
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
  } else {
    session_->end_local_drag();
  }
  image_dirty_ = true;
}

void EditorApp::default_cage() {
  if (Status st = session_->set_default_cage(); !st) {
    message_ = st.error().message;
    return;
  }
  draft_.clear();
  tool_ = Tool::kCage;
  selected_cage_vertex_ = -1;
  fit();
  message_ = "cage around all paths (" + std::to_string(session_->cage().rest.size()) + " vertices)";
}

void EditorApp::close_draft() {
  if (Status st = session_->set_cage(draft_.polygon()); !st) {
    message_ = st.error().message + " — keep placing vertices, Backspace removes the last";
    draft_.remove_last();  // reopen: the user can fix it
    return;
  }
  message_ = "cage closed (" + std::to_string(draft_.polygon().size()) + " vertices)";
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
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse && ImGui::IsMouseClicked(0)) {
    const int v = draft_.empty() ? session_->cage_vertex_at(cm, pick_radius) : -1;
    if (v >= 0) {
      selected_cage_vertex_ = v;
      selected_handle_ = -1;
      if (!session_->begin_cage_drag(v)) message_ = not_draggable("the cage");
    } else {
      // A click away from the cage places a vertex of a new cage (it replaces the old one
      // when closed; Escape cancels it).
      if (draft_.click(cm, pick_radius) == CageDraft::Click::kClosed) close_draft();
      else if (!draft_.empty()) message_ = "cage: " + std::to_string(draft_.polygon().size()) + " vertices; click the first to close (or Enter)";
    }
  }
  follow_drag(cm);
}

int EditorApp::selected_function() const {
  const int nc = int(session_->cage().rest.size());
  if (selected_cage_vertex_ >= 0 && selected_cage_vertex_ < nc) return selected_cage_vertex_;
  if (selected_handle_ >= 0 && selected_handle_ < int(session_->handles().size())) return nc + selected_handle_;
  return -1;
}

const Eigen::MatrixX2d& EditorApp::deformed_mesh(const Deformer& def) {
  if (mesh_dirty_ || mesh_vertices_.rows() != def.binding().mesh.V.rows()) {
    mesh_vertices_ = def.deform_vertices(session_->live_transforms());
    mesh_dirty_ = false;
  }
  return mesh_vertices_;
}

void EditorApp::update_weights_texture() {
  const Deformer* def = session_->deformer();
  const int fn = def ? selected_function() : -1;
  if (fn < 0 || fn >= def->handle_count()) {
    weights_function_ = -1;
    return;
  }
  if (!weights_dirty_ && fn == weights_function_) return;
  // Over the whole mesh (a cage reaches beyond the canvas), at most 1024 texels a side and half
  // the canvas resolution: the texture is filtered, the weights are smooth.
  const Eigen::MatrixX2d& V = deformed_mesh(*def);
  Box2 box;
  for (Eigen::Index v = 0; v < V.rows(); ++v) box.add(Vec2{V(v, 0), V(v, 1)});
  const double bw = std::max(1.0, box.max.x - box.min.x), bh = std::max(1.0, box.max.y - box.min.y);
  const double scale = std::min(0.5, 1024.0 / std::max(bw, bh));
  const int w = std::max(1, int(std::ceil(bw * scale))), h = std::max(1, int(std::ceil(bh * scale)));
  Eigen::MatrixX2d shifted = V;
  shifted.col(0).array() -= box.min.x;
  shifted.col(1).array() -= box.min.y;
  weights_box_ = {box.min, box.min + Vec2{w / scale, h / scale}};
  const Eigen::VectorXd f = def->binding().vertex_weights.col(fn);
  const std::vector<float> r = rasterize_scalar(shifted, def->binding().mesh.F, f, w, h, scale);
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4, 0);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!std::isnan(r[i])) weight_colour(r[i], &rgba[4 * i]);
  if (!weights_texture_) glGenTextures(1, &weights_texture_);
  glBindTexture(GL_TEXTURE_2D, weights_texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  weights_function_ = fn;
  weights_dirty_ = false;
}

void EditorApp::draw_mesh_overlay(ImDrawList* dl) {
  const Deformer* def = session_->deformer();
  if (!def) return;
  if (edges_of_ != def) {
    // Each edge once: (a, b) with a < b, from every triangle.
    const Eigen::MatrixX3i& F = def->binding().mesh.F;
    mesh_edges_.clear();
    mesh_edges_.reserve(std::size_t(F.rows()) * 3);
    for (Eigen::Index t = 0; t < F.rows(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = F(t, k), b = F(t, (k + 1) % 3);
        mesh_edges_.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(mesh_edges_.begin(), mesh_edges_.end());
    mesh_edges_.erase(std::unique(mesh_edges_.begin(), mesh_edges_.end()), mesh_edges_.end());
    edges_of_ = def;
    mesh_dirty_ = true;
  }
  const Eigen::MatrixX2d& V = deformed_mesh(*def);
  for (const auto& [a, b] : mesh_edges_)
    dl->AddLine(iv(view_.to_window({V(a, 0), V(a, 1)})), iv(view_.to_window({V(b, 0), V(b, 1)})),
                IM_COL32(255, 255, 255, 90));
}

void EditorApp::draw_cage_overlay(ImDrawList* dl) {
  const ImU32 dark = IM_COL32(0, 0, 0, 220), light = IM_COL32(120, 230, 255, 255);
  auto square = [&](ImVec2 q, bool selected) {
    dl->AddRectFilled(ImVec2(q.x - kCageVertex - 1.5f, q.y - kCageVertex - 1.5f),
                      ImVec2(q.x + kCageVertex + 1.5f, q.y + kCageVertex + 1.5f), dark);
    dl->AddRectFilled(ImVec2(q.x - kCageVertex, q.y - kCageVertex), ImVec2(q.x + kCageVertex, q.y + kCageVertex),
                      selected ? IM_COL32(255, 210, 40, 255) : light);
  };
  if (session_->has_cage()) {
    std::vector<ImVec2> pts;
    for (const Vec2& v : session_->cage().target) pts.push_back(iv(view_.to_window(v)));
    // A dark line under a light one: readable on any colour.
    dl->AddPolyline(pts.data(), int(pts.size()), dark, ImDrawFlags_Closed, 3.5f);
    dl->AddPolyline(pts.data(), int(pts.size()), light, ImDrawFlags_Closed, 1.5f);
    for (int v = 0; v < int(pts.size()); ++v) square(pts[std::size_t(v)], v == selected_cage_vertex_);
  }
  if (!draft_.empty()) {
    std::vector<ImVec2> pts;
    for (const Vec2& v : draft_.polygon()) pts.push_back(iv(view_.to_window(v)));
    const ImGuiIO& io = ImGui::GetIO();
    if (!draft_.closed()) pts.push_back(io.MousePos);  // the rubber band to the cursor
    dl->AddPolyline(pts.data(), int(pts.size()), dark, draft_.closed() ? ImDrawFlags_Closed : 0, 3.0f);
    dl->AddPolyline(pts.data(), int(pts.size()), IM_COL32(255, 160, 60, 255), draft_.closed() ? ImDrawFlags_Closed : 0, 1.5f);
    for (std::size_t v = 0; v < draft_.polygon().size(); ++v) square(pts[v], v == 0);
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
  // The junction overlay follows the document: found again when a drag ends; during a drag the
  // junctions stay the same and only move with their ends (finding them costs more than a frame).
  if (dragging && !topology_.junctions.empty() && topology_paths_ == d.paths.size()) {
    for (Junction& j : topology_.junctions) {
      Vec2 sum{0, 0};
      for (const PathEnd& e : j.ends) {
        const std::vector<Vec2>& pts = d.paths[std::size_t(e.path)].points;
        sum += e.at_end ? pts.back() : pts.front();
      }
      j.position = sum / double(j.ends.size());
    }
  } else {
    topology_ = find_topology(d);
    topology_paths_ = d.paths.size();
  }
  mesh_dirty_ = weights_dirty_ = true;  // and so do the mesh and weights overlays
  RenderOptions ro;
  // The preview: about 256² pixels (half size for poivron's 512²), unless set.
  ro.scale = dragging ? (preview_scale_ > 0 ? preview_scale_ : drag_preview_scale(d.width, d.height)) : 1.0;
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
  if (show_mesh_) draw_mesh_overlay(dl);
  // Thousands of curves: thin lines without anti-aliasing cost a third as much to draw.
  const ImDrawListFlags flags = dl->Flags;
  if (d.segment_count() > 1000) dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;
  if (show_paths_) {
    std::vector<ImVec2> pts;
    for (const Path& p : d.paths) {
      pts.clear();
      for (int s = 0; s < p.segment_count(); ++s) {
        const Cubic c = p.segment(s);
        // As many pieces as the control polygon is long on screen / 6 px, 1 to 12.
        const double len = (distance(c.p[0], c.p[1]) + distance(c.p[1], c.p[2]) + distance(c.p[2], c.p[3])) * view_.zoom;
        const int n = std::clamp(int(std::ceil(len / 6.0)), 1, 12);
        for (int k = (s == 0 ? 0 : 1); k <= n; ++k) pts.push_back(iv(view_.to_window(c.eval(double(k) / n))));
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
  if (show_handles_ || tool_ == Tool::kCage) draw_cage_overlay(dl);
  dl->Flags = flags;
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
  static const char* tools[] = {"local edit", "handles", "cage"};
  const bool paper_mode = tool_ == Tool::kLocal && session_->local_mode() == EditMode::kPaper;
  ImGui::Text("%s%s | (%.1f, %.1f) | %d handles%s, %s", tools[int(tool_)], paper_mode ? " (paper)" : "", cm.x, cm.y, int(session_->handles().size()),
              session_->has_cage() ? (" + " + std::to_string(session_->cage().rest.size()) + "-vertex cage").c_str() : "",
              state_name(bs));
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
  if (export_) {
    ImGui::TextUnformatted("| exporting");
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel export")) cancel_export();
    ImGui::SameLine();
  }
  if (bs == BindState::kRunning && session_->bound_handles() > 0 &&
      session_->bound_handles() < int(session_->handles().size())) {
    ImGui::Text("| handles 0–%d can move, %d–%d wait |", session_->bound_handles() - 1, session_->bound_handles(),
                int(session_->handles().size()) - 1);
    ImGui::SameLine();
  }
  if (bs == BindState::kFailed) {
    // The reason in full: "rig: handle 3 (handles[3].rest) at (412, 80) is outside the cage".
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.45f, 1.0f), "| %s |", session_->bind_error().c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", session_->bind_error().c_str());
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
      {"M", "local edits: follow mode (default) / paper mode (simulation points)"},
      {"H", "point-handle tool: click to add, drag to move, right-click or Delete to remove"},
      {"Alt + wheel", "turn the handle under the cursor by 5 degrees"},
      {"Shift + wheel", "scale the handle under the cursor by 5 %"},
      {"G", "cage tool: click to place vertices, click the first (or Enter) to close; drag vertices"},
      {"A", "a cage around all paths in one click"},
      {"Backspace / Escape", "while placing a cage: remove the last vertex / cancel"},
      {"Delete (cage tool)", "remove the cage"},
      {"B", "bind now (the handle and cage tools bind by itself when needed)"},
      {"wheel", "zoom about the cursor"},
      {"middle drag, Space + drag", "pan"},
      {"F / 1", "fit to window / 100 %"},
      {"P / C / J", "toggle paths / control points / junctions"},
      {"T / W", "toggle the triangulation / the selected handle's weights (colour map)"},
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
  static const char* titles[] = {"", "Open file", "Save as", "Export PNG", "Load handles", "Save handles",
                                 "Save the recording"};
  const char* title = titles[int(prompt_)];
  ImGui::OpenPopup(title);
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Path:");
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("##path", prompt_text_, sizeof prompt_text_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere(-1);
    const bool picked = draw_file_list();
    if (prompt_ == Prompt::kExport) {
      const Document& d = session_->document();
      ImGui::SetNextItemWidth(120);
      ImGui::InputDouble("scale", &export_scale_, 0.5, 1.0, "%.2f");
      export_scale_ = std::clamp(export_scale_, 0.05, 16.0);
      ImGui::SameLine();
      ImGui::Text("%d x %d pixels", int(std::lround(d.width * export_scale_)), int(std::lround(d.height * export_scale_)));
    }
    const bool ok = ImGui::Button("OK") || enter || picked;
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel");
    if (ok) {
      const std::string p = prompt_text_;
      Status s;
      switch (prompt_) {
        case Prompt::kOpen: request_open(p); break;
        case Prompt::kSaveAs: save(p); break;
        case Prompt::kExport: start_export(p); break;
        case Prompt::kLoadRig: s = load_rig(p); break;
        case Prompt::kSaveRig: s = write_file_atomically(p, write_rig(session_->rig())); if (s) message_ = "saved " + p; break;
        case Prompt::kSaveRecording: s = stop_recording(p); break;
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

bool EditorApp::draw_file_list() {
  // The folder of the typed path: its sub-folders and the files the prompt is for; a click
  // fills the path in (a folder: opens it), a double click on a file is OK.
  namespace fs = std::filesystem;
  std::string typed = prompt_text_;
  fs::path folder = typed.empty() ? fs::path(".") : fs::path(typed);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) folder = folder.parent_path();
  if (folder.empty()) folder = ".";
  const char* want = prompt_ == Prompt::kExport ? ".png"
                     : prompt_ == Prompt::kLoadRig || prompt_ == Prompt::kSaveRig || prompt_ == Prompt::kSaveRecording
                         ? ".json"
                         : ".xml";
  std::vector<std::pair<std::string, bool>> entries;  // name, is folder
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end && entries.size() < 2000; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    const bool dir = it->is_directory(ec);
    if (dir || it->path().extension() == want) entries.emplace_back(name, dir);
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second : a.first < b.first;
  });
  bool accept = false;
  ImGui::BeginChild("files", ImVec2(480, 180), true);
  if (ImGui::Selectable("../")) {
    const fs::path up = fs::absolute(folder, ec).parent_path();
    std::snprintf(prompt_text_, sizeof prompt_text_, "%s/", up.string().c_str());
  }
  for (const auto& [name, dir] : entries) {
    const std::string label = dir ? name + "/" : name;
    const fs::path full = folder == "." && typed.rfind("./", 0) != 0 ? fs::path(name) : folder / name;
    if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) {
      std::snprintf(prompt_text_, sizeof prompt_text_, "%s%s", full.string().c_str(), dir ? "/" : "");
      if (!dir && ImGui::IsMouseDoubleClicked(0)) accept = true;  // as if OK was pressed
    }
  }
  ImGui::EndChild();
  return accept;
}

void EditorApp::draw_confirm() {
  if (pending_ == Pending::kNone) return;
  const char* title = "Unsaved changes";
  ImGui::OpenPopup(title);
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has changes that are not saved.", path_.empty() ? "The document" : path_.c_str());
    ImGui::Text(pending_ == Pending::kQuit ? "Save them before quitting?" : "Save them before opening another file?");
    bool close = false;
    if (ImGui::Button("Save")) {
      close = true;
      if (path_.empty()) {
        pending_ = Pending::kNone;
        prompt_ = Prompt::kSaveAs;
      } else if (save(path_)) {
        run_pending();
      } else {
        pending_ = Pending::kNone;  // the message says why; nothing is lost
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard changes")) {
      close = true;
      run_pending();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
      close = true;
      pending_ = Pending::kNone;
    }
    if (close) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void EditorApp::draw_recovery_offer() {
  if (!recovery_offer_) return;
  const char* title = "Recover unsaved changes?";
  ImGui::OpenPopup(title);
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The editor stopped before %s was saved.", path_.empty() ? "the document" : path_.c_str());
    ImGui::Text("An autosave from %s (UTC) has %d handles%s.", recovery_offer_->saved_at.c_str(),
                int(recovery_offer_->rig.handles.size()), recovery_offer_->rig.has_cage() ? " and a cage" : "");
    bool close = false;
    if (ImGui::Button("Recover (R)") || ImGui::IsKeyPressed(GLFW_KEY_R, false)) {
      close = true;
      Recovered r = std::move(*recovery_offer_);
      // The file as opened, then the recovery as one step (undo shows the file); a file that
      // changed shape since: the recovery alone, unsaved.
      if (!session_->replace_document(r.document)) {
        session_ = std::make_unique<EditorSession>(r.document);
        session_->mark_unsaved();
      }
      if (Status s = session_->set_rig(r.rig); !s) message_ = "recovered the document; the rig: " + s.error().message;
      else message_ = "recovered the autosave of " + r.saved_at;
      image_dirty_ = true;
      need_fit_ = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard it (D)") || ImGui::IsKeyPressed(GLFW_KEY_D, false)) {
      close = true;
      recovery_.discard(path_);
      message_ = "discarded the autosave";
    }
    if (close) {
      recovery_offer_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace dcshape::editor
