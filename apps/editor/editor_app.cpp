// EditorApp: opening, saving, exporting, recording, autosave and the frame (see editor_app.h).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/formats/rig_json.h"
#include "dcshape/mesh/scalar_raster.h"
#include "dcshape/render/tiled_render.h"
#include "editor_app.h"
#include "editor_common.h"
#include <imgui_internal.h>

namespace dcshape::editor {

EditorApp::EditorApp(RecoveryStore recovery, double autosave_seconds)
    : session_(std::make_unique<EditorSession>(Document{})),
      recovery_(std::move(recovery)),
      autosave_seconds_(autosave_seconds) {}

EditorApp::~EditorApp() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (weights_texture_) glDeleteTextures(1, &weights_texture_);
}

double EditorApp::clock() const { return clock_ ? clock_() : now_s(); }

void EditorApp::say(const std::string& text) {
  message_ = Message{text, false, clock()};
  message_log_.push_back(message_);
  if (message_log_.size() > 100) message_log_.pop_front();
}

void EditorApp::say_error(const std::string& text) {
  message_ = Message{text, true, clock()};
  message_log_.push_back(message_);
  if (message_log_.size() > 100) message_log_.pop_front();
}

bool EditorApp::message_visible() const {
  return !message_.text.empty() && clock() - message_.at < (message_.error ? kErrorSeconds : kInfoSeconds);
}

std::string EditorApp::status_message() const { return message_visible() ? message_.text : std::string(); }

std::string EditorApp::activity() const {
  if (session_->dragging_local()) return "dragging a curve of path " + std::to_string(local_drag_path_);
  if (session_->dragging_handle()) {
    if (session_->dragged_cage_vertex() >= 0) return "moving cage vertex " + std::to_string(session_->dragged_cage_vertex());
    return (gizmo_ == Gizmo::kRotate ? "turning handle " : gizmo_ == Gizmo::kScale ? "scaling handle " : "moving handle ") +
           std::to_string(session_->dragged_handle());
  }
  if (tracing()) return trace_activity();
  if (export_) return "exporting " + export_path_;
  if (video_) return "exporting " + video_path_;
  if (playing_) return "playing";
  return "";
}

bool EditorApp::animating(double* seconds) const {
  double wait = 1e9;
  auto soon = [&](double s) { wait = std::min(wait, std::max(0.0, s)); };
  // Binding and exporting report progress; a preview waits for its full-size frame.
  if (session_->bind_state() == BindState::kRunning || export_ || video_ || tracing() || image_dirty_ || image_preview_)
    soon(0.1);
  if (playing_)  // the next animation frame (the play loops: the time within the loop)
    if (const Timeline* tl = session_->timeline()) {
      const double fps = tl->animation.fps, loop = frame_count(tl->animation) / fps;
      const double in_loop = std::fmod(play_time0_ + (clock() - play_clock0_), loop);
      if (frame_count(tl->animation) > 1) soon((std::floor(in_loop * fps + 1e-9) + 1) / fps - in_loop);
    }
  if (last_view_change_ >= 0) soon(last_view_change_ + kViewSettleSeconds - clock() + 0.01);  // a view to render
  if (message_visible()) soon(message_.at + (message_.error ? kErrorSeconds : kInfoSeconds) - clock() + 0.01);
  if (wheel_gesture_) soon(wheel_gesture_end_ - clock() + 0.01);
  if (autosave_seconds_ > 0 && session_->modified() && session_->generation() != autosaved_generation_) soon(0.0);
  if (seconds) *seconds = wait;
  return wait < 1e9;
}

Status EditorApp::open(const std::string& path) {
  Result<LoadedDocument> d = load_document(path);
  if (!d) return d.error();
  session_ = std::make_unique<EditorSession>(d->document);
  path_ = path;
  traced_step_.reset();  // the steps it named are gone with the session
  untitled_path_.clear();
  animation_path_.clear();
  animation_document_.clear();
  saved_timeline_.reset();
  reset_tool_state();
  std::string opened = "opened " + path;
  for (const std::string& w : d->warnings) opened += "; " + w;
  autosaved_generation_ = session_->generation();
  recovery_offer_.reset();
  Result<std::optional<Recovered>> rec = recovery_.find(path);
  if (!rec)
    opened += "; a recovery file exists but cannot be read: " + rec.error().message;
  else if (rec->has_value())
    recovery_offer_ = std::move(**rec);
  say(opened);
  return {};
}

void EditorApp::reset_tool_state() {
  playing_ = false;
  scrubbing_ = false;
  selected_stop_ = {};
  join_from_.reset();
  dragging_stop_ = eyedropper_ = pen_dragging_ = false;
  pen_anchor_.clear();
  pen_in_.clear();
  pen_out_.clear();
  selected_key_ = dragged_key_ = -1;
  copied_pose_.reset();
  selected_handle_ = -1;
  selected_cage_vertex_ = -1;
  draft_.clear();
  mesh_dirty_ = weights_dirty_ = true;
  need_fit_ = true;
  image_dirty_ = true;
  renderer_ = std::make_unique<Renderer>(render_pool_);
  // Thousands of curves cover the picture: their outlines and junction markers start hidden
  // (P and J show them).
  show_paths_ = show_junctions_ = session_->document().segment_count() <= 1000;
}

namespace {

// A .json file that holds an animation (its "keys") rather than a rig.
bool is_animation_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("keys");
}

// A picture for the Trace panel: named .png, .jpg or .jpeg (any case), or starting with a PNG
// or JPEG signature (formats/picture.h tells them so too).
bool is_picture_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return true;
  std::ifstream in(path, std::ios::binary);
  unsigned char head[8] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  return (in.gcount() == 8 && std::equal(head, head + 8, png)) ||
         (in.gcount() >= 3 && head[0] == 0xFF && head[1] == 0xD8 && head[2] == 0xFF);
}

}  // namespace

void EditorApp::request_open(const std::string& path) {
  if (is_picture_file(path)) {  // to the Trace panel: the document is not touched
    if (Status s = open_picture(path); !s) say_error(s.error().message);
    return;
  }
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".json" && is_animation_file(path)) {  // its document is opened: ask about changes first
    if (session_->modified() || animation_modified()) {
      pending_ = Pending::kOpen;
      pending_path_ = path;
      return;
    }
    if (Status s = open_animation(path); !s) say_error(s.error().message);
    return;
  }
  if (ext == ".json") {  // a rig: it adds to the document, nothing is lost
    if (Status s = load_rig(path); !s) say_error(s.error().message);
    return;
  }
  if (session_->modified() || animation_modified()) {
    pending_ = Pending::kOpen;
    pending_path_ = path;
    return;
  }
  if (Status s = open(path); !s) say_error(s.error().message);
}

void EditorApp::request_quit() {
  if (session_->modified() || animation_modified()) {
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
    const bool animation = std::filesystem::path(pending_path_).extension() == ".json";
    if (Status s = animation ? open_animation(pending_path_) : open(pending_path_); !s) say_error(s.error().message);
  } else if (p == Pending::kUseTrace) {
    recovery_.discard(path_);
    apply_trace();
  }
}


// The export renders a copy of the document on a thread of its own, so that editing goes on;
// Cancel (or a new export) stops the render (RenderOptions::cancel) and nothing is written. An
// image over 4 Mpx is rendered in tiles and streamed to its file (bounded memory, the file
// appears when the last row is written); a smaller one is encoded whole and written by the UI
// thread.
struct EditorApp::ExportJob {
  std::thread worker;
  std::atomic<bool> done{false};
  std::atomic<bool> cancel{false};
  std::string path, error;
  int width = 0, height = 0;
  bool streamed = false;  // the worker wrote the file itself
  std::string png;        // else the encoded file, written by the UI thread unless cancelled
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
  ro.max_pixels = 1LL << 30;
  ExportJob* j = job.get();
  job->worker = std::thread([j, doc = session_->document(), ro] {
    Renderer r(2);
    Result<std::pair<int, int>> size = output_size(doc, ro);
    if (!size) {
      j->error = size.error().message;
    } else if (double(size->first) * size->second > double(1 << 22)) {
      constexpr int kTile = 1536;  // dcshape render --tile's default
      j->width = size->first;
      j->height = size->second;
      j->streamed = true;
      Status s = write_png_in_tiles(doc, ro, kTile, 0, tile_band_count(size->second, kTile), r, j->path);
      if (!s) j->error = s.error().message;
    } else {
      RenderOptions one = ro;
      one.max_pixels = RenderOptions{}.max_pixels;
      Result<Image> img = r.render(doc, one);
      Result<std::string> png = img ? encode_png(to_rgb8(*img, &r.pool()), &r.pool())
                                    : Result<std::string>(img.error());
      if (png) {
        j->width = img->width;
        j->height = img->height;
        j->png = std::move(*png);
      } else {
        j->error = png.error().message;
      }
    }
    j->done.store(true);
  });
  export_ = job;
  export_path_ = path;
}

void EditorApp::cancel_export() {
  if (!export_) return;
  export_->cancel.store(true);
  export_.reset();  // joins: the render stops at its next check (a solver iteration)
  say("export cancelled; nothing written");
}

void EditorApp::poll_export() {
  if (!export_ || !export_->done.load()) return;
  const std::shared_ptr<ExportJob> job = std::move(export_);
  if (!job->error.empty()) {
    say_error(job->error);
    return;
  }
  const Status s = job->streamed ? Status::success() : write_file_atomically(job->path, job->png);
  if (s)
    say("exported " + job->path + " (" + std::to_string(job->width) + " x " + std::to_string(job->height) + ")");
  else
    say_error(s.error().message);
}

void EditorApp::start_recording(int window_w, int window_h, const std::string& path) {
  recorder_ = std::make_unique<ReplayRecorder>(window_w, window_h);
  record_path_ = path;
  say("recording input");
}

Status EditorApp::stop_recording(const std::string& path) {
  if (!recorder_) return {};
  const std::string out = path.empty() ? record_path_ : path;
  const Status s = write_file_atomically(out, write_replay(recorder_->replay()));
  if (s) say("recorded " + std::to_string(recorder_->frames()) + " frames to " + out);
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
    say_error("autosave failed: " + s.error().message);
  }
  autosaved_generation_ = session_->generation();
  last_autosave_ = t;
}

Status EditorApp::load_rig(const std::string& path) {
  Result<Rig> r = read_rig(path);
  if (!r) return r.error();
  if (Status s = session_->set_rig(*r); !s) return Error{path + ": " + s.error().message};
  selected_handle_ = selected_cage_vertex_ = -1;
  say("loaded " + std::to_string(r->handles.size()) + " handles" +
             (r->has_cage() ? " and a " + std::to_string(r->cage.rest.size()) + "-vertex cage" : "") + " from " + path);
  need_fit_ = r->has_cage();  // the cage may reach beyond the canvas
  if (r->has_cage() && r->handles.empty()) tool_ = Tool::kCage;
  else if (!r->handles.empty()) tool_ = Tool::kHandles;
  return {};
}

bool EditorApp::busy() const {
  return session_->bind_state() == BindState::kRunning || tracing() || image_dirty_ || image_preview_ ||
         export_ != nullptr || video_ != nullptr || last_view_change_ >= 0;
}

std::string EditorApp::busy_with() const {
  std::vector<std::string> what;
  if (session_->bind_state() == BindState::kRunning) what.push_back("binding");
  if (tracing()) what.push_back("tracing");
  if (export_ || video_) what.push_back("exporting");
  if (image_dirty_ || image_preview_ || last_view_change_ >= 0) what.push_back("an image to render");
  std::string text;
  for (const std::string& w : what) text += (text.empty() ? "" : ", ") + w;
  return text;
}

void EditorApp::fit() {
  // The canvas, and the cage where it reaches beyond the canvas.
  const Document& d = session_->document();
  Box2 box;
  box.add(Vec2{0, 0});
  box.add(Vec2{double(std::max(1, d.width)), double(std::max(1, d.height))});
  for (const Vec2& v : session_->cage().target) box.add(v);
  // Between the menu bar and the status bar (and the timeline strip when there is one).
  view_.fit_box(box, win_w_, win_h_ - 50.0 - (session_->timeline() ? kTimelineHeight : 0.0));
  view_.offset.y += 22;  // below the menu bar
}

bool EditorApp::save(const std::string& path) {
  if (path.empty()) return false;
  // The animation's document is what its keys pose: a posed frame saved over it would change it.
  std::error_code ec;
  if (const Timeline* tl = session_->timeline();
      tl && !animation_document_.empty() && std::filesystem::absolute(path, ec).string() == animation_document_ &&
      !(session_->document() == *tl->rest)) {
    say_error(path + " is the document the animation " + animation_path_ +
              " poses: saving this pose over it would change what every key poses. Use File > Save as, or go to "
              "a rest pose first");
    return false;
  }
  // A .dvg or .mvg is saved in its own format (what a user who opened one expects), saying
  // what it could not hold; any other name is CurveSetXML, which holds everything.
  std::vector<std::string> lost;
  if (Result<FileFormat> named = format_for_extension(path); named && *named != FileFormat::kCurveSetXml) {
    Result<SavedDocument> saved = save_document_as(session_->document(), path);
    if (!saved) {
      say_error(saved.error().message);
      return false;
    }
    lost = saved->lost;
  } else if (Status s = save_document(session_->document(), path); !s) {
    say_error(s.error().message);
    return false;
  }
  path_ = path;
  if (lost.empty()) {
    session_->mark_saved();
    recovery_.discard(path_);  // the file has it all now
    recovery_.discard(path);
    say("saved " + path);
  } else {
    // As Inkscape does for a format that loses data: the document stays unsaved (quitting
    // asks, the autosave keeps everything) until it is saved where it all fits.
    std::string text = "saved " + path + ", which could not hold: ";
    for (std::size_t i = 0; i < lost.size(); ++i) text += (i ? "; " : "") + lost[i];
    say(text + ". The document stays unsaved until File > Save as .xml, which keeps everything");
  }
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
  poll_trace();
  // The handle and cage tools keep the binding current: a stale binding starts binding by itself.
  if ((tool_ == Tool::kHandles || (tool_ == Tool::kCage && draft_.empty())) &&
      session_->bind_state() == BindState::kStale)
    session_->start_bind();

  // A menu open last frame (a click outside closes it at the end of this one).
  const bool menu_open = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId) && !ImGui::GetTopMostPopupModal();
  draw_menu();
  // The canvas takes the mouse when it is over no window and no widget is held: a click
  // beside an open menu closes the menu and acts on the canvas too (it used to be swallowed).
  canvas_mouse_ = !ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow | ImGuiHoveredFlags_AllowWhenBlockedByPopup) &&
                  !ImGui::IsAnyItemActive();
  // While a dialog is open, the canvas and the shortcuts wait; over a menu, Escape closes it.
  const bool dialog = ImGui::GetTopMostPopupModal() != nullptr || prompt_ != Prompt::kNone ||
                      pending_ != Pending::kNone || recovery_offer_.has_value();
  if (menu_open && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) {
    ImGui::ClosePopupToLevel(0, true);
  } else if (!dialog) {
    if (!menu_open) handle_shortcuts();
    handle_canvas_input();
  }
  follow_traced_step();  // after this frame's undo or redo
  play_frame();
  update_image();
  autosave();
  poll_export();
  poll_video_export();

  // The image, then the overlays, behind every ImGui window.
  ImDrawList* bg = ImGui::GetBackgroundDrawList();
  // The window's grey is the framebuffer's clear colour (main.cpp): no full-window fill. The
  // image is opaque: drawn without blending (half the cost of its pixels under Mesa's software
  // OpenGL), the backend's state restored after it.
  if (texture_) {
    bg->AddCallback([](const ImDrawList*, const ImDrawCmd*) { glDisable(GL_BLEND); }, nullptr);
    bg->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), iv(view_.to_window(tex_box_.first)),
                 iv(view_.to_window(tex_box_.second)));
    bg->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  }
  if (show_weights_) {
    update_weights_texture();
    if (weights_function_ >= 0)
      bg->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(weights_texture_)),
                   iv(view_.to_window(weights_box_.first)), iv(view_.to_window(weights_box_.second)));
  }
  draw_overlays();
  draw_path_panel(window_w);
  draw_trace_panel();
  draw_path_context_menu();
  draw_timeline(window_w, window_h);
  draw_status(window_w, window_h);
  if (show_help_) draw_help();
  draw_messages();
  draw_path_prompt();
  draw_confirm();
  draw_recovery_offer();
}

}  // namespace dcshape::editor
