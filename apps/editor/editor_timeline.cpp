// The timeline (issue 23): the strip above the status bar (time cursor, key markers, play and
// pause), the Animation menu and its shortcuts, playback at real speed, saving and opening
// animation files, and the video export on a thread of its own.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "dcshape/animate/frame_sink.h"
#include "dcshape/formats/animation_json.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/document_io.h"
#include "editor_app.h"
#include "editor_common.h"

namespace dcshape::editor {

namespace fs = std::filesystem;

struct EditorApp::VideoJob {
  std::thread worker;
  std::atomic<bool> done{false}, cancel{false};
  std::atomic<int> frames_done{0};
  std::string error;
  double seconds = 0;
  ~VideoJob() {
    cancel.store(true);
    if (worker.joinable()) worker.join();
  }
};


// --- Playback and the time cursor.

double EditorApp::played_seconds() const { return (playing_ ? now_s() : play_real_end_) - play_real0_; }

void EditorApp::set_playing(bool play) {
  if (play == playing_) return;
  if (!play) {
    playing_ = false;
    play_real_end_ = now_s();
    return;
  }
  const Timeline* tl = session_->timeline();
  if (!tl) return say_error("play: there is no animation (K sets a first key)");
  if (std::string why = session_->pose_problem(); !why.empty()) return say_error("play: " + why);
  const Animation& a = tl->animation;
  const int n = frame_count(a);
  // From the cursor; from the start when the cursor is on the last frame.
  int f = int(std::lround(session_->time() * a.fps));
  if (f >= n - 1) f = 0;
  playing_ = true;
  play_time0_ = frame_time(a, f);
  play_clock0_ = clock();
  play_real0_ = play_real_end_ = now_s();
  played_frames_ = 0;
  shown_frame_ = -1;
  play_factor_ = 1.0;
  play_renders_ = play_shown_ = play_skips_ = 0;
}

void EditorApp::play_frame() {
  if (!playing_) return;
  const Timeline* tl = session_->timeline();
  if (!tl || !session_->can_pose()) {
    set_playing(false);
    if (tl) say_error("playback stopped: " + session_->pose_problem());
    return;
  }
  const Animation& a = tl->animation;
  const int n = frame_count(a);
  // The frame due now at real speed (frames late are skipped), looping at the end.
  const double t = play_time0_ + (clock() - play_clock0_);
  const int f = int(std::floor(t * a.fps + 1e-9)) % std::max(1, n);
  if (f == shown_frame_) return;
  if (Status s = session_->set_time(frame_time(a, f)); !s) {
    set_playing(false);
    return say_error(s.error().message);
  }
  // The resolution: the view's while frames come in time; when two of twelve were skipped
  // (late), lowered for the rest of the play (a size change renders cold once) by the square
  // root of the render's overshoot of its share of a frame — the frame time less ~12 ms for
  // the rest of the editor's frame (docs/performance.md) — at least by 10 %, to 1/4 at most.
  if (shown_frame_ >= 0 && f != (shown_frame_ + 1) % std::max(1, n)) ++play_skips_;
  if (++play_shown_ >= 12) {
    if (play_skips_ >= 2 && play_factor_ > 0.25 && preview_scale_ <= 0) {
      const double share = std::max(1.0, 1000.0 / a.fps - 12.0);
      play_factor_ = std::max(0.25, play_factor_ * std::min(0.9, std::sqrt(0.85 * share / std::max(play_ms_, 1e-3))));
      image_dirty_ = true;
    }
    play_shown_ = play_skips_ = 0;
  }
  shown_frame_ = f;
  ++played_frames_;
  image_dirty_ = true;
}

void EditorApp::go_to_time(double t) {
  set_playing(false);
  const Timeline* tl = session_->timeline();
  if (!tl) return;
  const Animation& a = tl->animation;
  const int f = std::clamp(int(std::lround(t * a.fps)), 0, frame_count(a) - 1);
  if (Status s = session_->set_time(frame_time(a, f)); !s) return say_error(s.error().message);
  image_dirty_ = true;
}

void EditorApp::set_key_here() {
  if (!session_->timeline()) {
    // The first K starts an animation: 24 fps, 3 s, this pose as its key at 0 s.
    if (Status s = session_->new_animation(24.0, 3.0); !s) return say_error(s.error().message);
    selected_key_ = 0;
    return say("new animation (24 fps, 3 s) with a key at 0 s: move the cursor (Right, or click the strip), "
               "pose, and press K");
  }
  set_playing(false);
  Result<int> k = session_->set_key(session_->time());
  if (!k) return say_error(k.error().message);
  selected_key_ = *k;
  char text[64];
  std::snprintf(text, sizeof text, " at %.2f s", session_->timeline()->animation.keys[std::size_t(*k)].time);
  say(session_->undo_label() + text);
}

void EditorApp::delete_key_here() {
  const Timeline* tl = session_->timeline();
  if (!tl) return;
  const int k = key_near(tl->animation, session_->time(), key_tolerance(tl->animation));
  if (k < 0) return say_error("delete key: no key at the cursor");
  const double at = tl->animation.keys[std::size_t(k)].time;
  if (Status s = session_->delete_key(k); !s) return say_error(s.error().message);
  selected_key_ = -1;
  char text[64];
  std::snprintf(text, sizeof text, "deleted the key at %.2f s", at);
  say(text);
}

void EditorApp::timeline_shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  auto repeated = [](int key) { return ImGui::IsKeyPressed(key, true); };
  // Space alone plays and pauses (released with no click since; Space + drag pans).
  if (pressed(GLFW_KEY_SPACE)) space_tap_ = true;
  if (space_tap_ && (io.MouseClicked[0] || io.MouseClicked[2])) space_tap_ = false;
  if (space_tap_ && !ImGui::IsKeyDown(GLFW_KEY_SPACE)) {
    space_tap_ = false;
    if (session_->timeline()) set_playing(!playing_);
  }
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_E) && session_->timeline() && !video_) {
      prompt_ = Prompt::kExportVideo;
      std::snprintf(prompt_text_, sizeof prompt_text_, "%s", default_video_path().c_str());
    }
    if (pressed(GLFW_KEY_S) && io.KeyAlt && session_->timeline()) {
      prompt_ = Prompt::kSaveAnimation;
      std::snprintf(prompt_text_, sizeof prompt_text_, "%s", default_animation_path().c_str());
    }
    if (pressed(GLFW_KEY_C) && session_->timeline()) {
      copied_pose_ = session_->current_key(session_->time());
      say("copied the pose at " + std::to_string(session_->time()).substr(0, 5) + " s");
    }
    if (pressed(GLFW_KEY_V) && copied_pose_ && session_->timeline()) {
      Result<int> k = session_->paste_key(session_->time(), *copied_pose_);
      if (!k) say_error(k.error().message);
      else selected_key_ = *k;
    }
    return;
  }
  if (pressed(GLFW_KEY_K)) {
    if (io.KeyShift) delete_key_here();
    else set_key_here();
  }
  const Timeline* tl = session_->timeline();
  if (!tl) return;
  const Animation& a = tl->animation;
  const int n = frame_count(a);
  const int f = int(std::lround(session_->time() * a.fps));
  if (repeated(GLFW_KEY_RIGHT) || repeated(GLFW_KEY_LEFT)) {
    const int step = repeated(GLFW_KEY_RIGHT) ? 1 : -1;
    if (io.KeyAlt) {  // the next / previous key
      const double now = session_->time();
      int to = -1;
      for (int k = 0; k < int(a.keys.size()); ++k) {
        const double kt = a.keys[std::size_t(k)].time;
        if (step > 0 && kt > now + key_tolerance(a) && to < 0) to = k;
        if (step < 0 && kt < now - key_tolerance(a)) to = k;
      }
      if (to >= 0) go_to_time(a.keys[std::size_t(to)].time);
    } else {
      go_to_time(frame_time(a, std::clamp(f + step, 0, n - 1)));
    }
  }
  if (pressed(GLFW_KEY_HOME)) go_to_time(0.0);
  if (pressed(GLFW_KEY_END)) go_to_time(frame_time(a, n - 1));
}

// --- The strip.

void EditorApp::draw_timeline(int window_w, int window_h) {
  const Timeline* tl = session_->timeline();
  if (!tl) {  // gone (undo, close): nothing of the strip's is held
    dragged_key_ = selected_key_ = -1;
    scrubbing_ = false;
    set_playing(false);
  } else if (selected_key_ >= int(tl->animation.keys.size()) || dragged_key_ >= int(tl->animation.keys.size())) {
    selected_key_ = dragged_key_ = -1;
  }
  if (!tl && !video_) return;
  ImGui::SetNextWindowPos(ImVec2(0, float(window_h) - 26 - kTimelineHeight));
  ImGui::SetNextWindowSize(ImVec2(float(window_w), kTimelineHeight));
  ImGui::Begin("timeline", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  if (video_) {
    const int done = video_->frames_done.load(), total = std::max(1, video_total_);
    char label[96];
    std::snprintf(label, sizeof label, "frame %d of %d", done, total);
    ImGui::Text("exporting %s", video_path_.c_str());
    ImGui::SameLine();
    ImGui::ProgressBar(float(done) / float(total), ImVec2(220, 0), label);
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel##video")) cancel_video_export();
    if (tl) ImGui::SameLine();
  }
  if (tl) {
    const Animation& a = tl->animation;
    const int n = frame_count(a);
    const double length = frame_time(a, n - 1);
    const int f = int(std::lround(session_->time() * a.fps));
    if (ImGui::SmallButton("|<")) go_to_time(0.0);
    ImGui::SameLine();
    if (ImGui::SmallButton(playing_ ? "Pause" : "Play")) set_playing(!playing_);
    ImGui::SameLine();
    if (ImGui::SmallButton(">|")) go_to_time(length);
    ImGui::SameLine();
    if (ImGui::SmallButton("Key")) set_key_here();
    ImGui::SameLine();
    if (ImGui::SmallButton("Delete key")) delete_key_here();
    ImGui::SameLine();
    ImGui::Text("%.2f / %.2f s | frame %d of %d | %g fps | %zu keys", session_->time(), length, f, n, a.fps, a.keys.size());
    if (playing_ && played_seconds() > 0.5) {
      ImGui::SameLine();
      ImGui::Text("| playing %.1f frames/s", played_frames_ / played_seconds());
    }
    if (std::string why = session_->pose_problem(); !why.empty()) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1.0f), "| cannot pose: %s", why.c_str());
    }

    // The strip: seconds as ticks, keys as diamonds, the cursor as a line.
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const float w = std::max(40.0f, ImGui::GetContentRegionAvail().x), h = 20.0f, pad = 8.0f;
    ImGui::InvisibleButton("strip", ImVec2(w, h), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const double span = std::max(length, 1.0 / a.fps);
    auto x_of = [&](double t) { return p0.x + pad + float((w - 2 * pad) * t / span); };
    auto time_of = [&](float x) { return std::clamp(double(x - p0.x - pad) / double(w - 2 * pad) * span, 0.0, span); };
    auto snap = [&](double t) { return frame_time(a, std::clamp(int(std::lround(t * a.fps)), 0, n - 1)); };
    const float mx = ImGui::GetIO().MousePos.x;
    auto key_under_mouse = [&]() {
      int best = -1;
      float best_d = 6.0f;
      for (int k = 0; k < int(a.keys.size()); ++k) {
        const float d = std::fabs(x_of(a.keys[std::size_t(k)].time) - mx);
        if (d <= best_d) {
          best = k;
          best_d = d;
        }
      }
      return best;
    };
    if (ImGui::IsItemClicked(0)) {
      dragged_key_ = key_under_mouse();
      scrubbing_ = dragged_key_ < 0;
      if (dragged_key_ >= 0) {
        selected_key_ = dragged_key_;
        dragged_key_time_ = a.keys[std::size_t(dragged_key_)].time;
      }
    }
    if (ImGui::IsItemActive() && ImGui::IsMouseDown(0)) {
      if (dragged_key_ >= 0) dragged_key_time_ = snap(time_of(mx));
      else if (scrubbing_ && std::fabs(snap(time_of(mx)) - session_->time()) > 1e-9) go_to_time(snap(time_of(mx)));
    }
    if (ImGui::IsItemDeactivated()) {
      if (dragged_key_ >= 0 && dragged_key_ < int(a.keys.size())) {
        const double from = a.keys[std::size_t(dragged_key_)].time;
        if (std::fabs(dragged_key_time_ - from) > 1e-9) {
          Result<int> k = session_->move_key(dragged_key_, dragged_key_time_);
          if (!k) say_error(k.error().message);
          else selected_key_ = *k;
        } else {
          go_to_time(from);  // a click on a key goes to it
        }
      }
      dragged_key_ = -1;
      scrubbing_ = false;
    }
    if (ImGui::IsItemClicked(1)) {
      selected_key_ = key_under_mouse();
      if (selected_key_ >= 0) ImGui::OpenPopup("key menu");
    }
    if (ImGui::BeginPopup("key menu")) {
      if (selected_key_ >= 0 && selected_key_ < int(a.keys.size())) {
        const Keyframe& key = a.keys[std::size_t(selected_key_)];
        ImGui::Text("key %d at %.3f s", selected_key_, key.time);
        ImGui::Separator();
        if (ImGui::MenuItem("Go to the key")) go_to_time(key.time);
        if (ImGui::MenuItem("Copy its pose")) {
          copied_pose_ = key;
          say("copied the pose of key " + std::to_string(selected_key_));
        }
        const Interpolation ips[] = {Interpolation::kConstant, Interpolation::kLinear, Interpolation::kSmooth};
        for (Interpolation ip : ips)
          if (ImGui::MenuItem((std::string("Then ") + to_string(ip)).c_str(), nullptr, key.interpolation == ip))
            if (Status s = session_->set_key_interpolation(selected_key_, ip); !s) say_error(s.error().message);
        ImGui::Separator();
        if (ImGui::MenuItem("Delete")) {
          if (Status s = session_->delete_key(selected_key_); !s) say_error(s.error().message);
          selected_key_ = -1;
        }
      }
      ImGui::EndPopup();
    }

    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float y0 = p0.y, y1 = p0.y + h, ym = (y0 + y1) / 2;
    dl->AddRectFilled(ImVec2(p0.x, y0), ImVec2(p0.x + w, y1), IM_COL32(40, 40, 46, 255), 3.0f);
    for (int s = 0; s <= int(span); ++s) {
      const float x = x_of(s);
      dl->AddLine(ImVec2(x, y1 - 7), ImVec2(x, y1), IM_COL32(150, 150, 160, 255));
      char label[16];
      std::snprintf(label, sizeof label, "%d s", s);
      if (span < 60 || s % 10 == 0) dl->AddText(ImVec2(x + 7, y0 + 2), IM_COL32(150, 150, 160, 255), label);
    }
    for (int k = 0; k < int(a.keys.size()); ++k) {
      const double t = k == dragged_key_ ? dragged_key_time_ : a.keys[std::size_t(k)].time;
      const float x = x_of(t), r = 5.5f;
      const ImU32 c = k == selected_key_ ? IM_COL32(255, 210, 70, 255) : IM_COL32(230, 230, 235, 255);
      dl->AddQuadFilled(ImVec2(x, ym - r), ImVec2(x + r, ym), ImVec2(x, ym + r), ImVec2(x - r, ym), c);
      dl->AddQuad(ImVec2(x, ym - r), ImVec2(x + r, ym), ImVec2(x, ym + r), ImVec2(x - r, ym), IM_COL32(20, 20, 20, 255));
    }
    const float xc = x_of(session_->time());
    dl->AddLine(ImVec2(xc, y0 - 2), ImVec2(xc, y1 + 2), IM_COL32(255, 90, 70, 255), 2.0f);
  }
  ImGui::End();
}

void EditorApp::draw_animation_menu() {
  if (!ImGui::BeginMenu("Animation")) return;
  const Timeline* tl = session_->timeline();
  auto prompt = [&](Prompt p, const std::string& initial) {
    prompt_ = p;
    std::snprintf(prompt_text_, sizeof prompt_text_, "%s", initial.c_str());
  };
  if (ImGui::MenuItem("New animation (24 fps, 3 s)", nullptr, false, session_->bind_state() == BindState::kReady)) {
    if (Status s = session_->new_animation(24.0, 3.0); !s) say_error(s.error().message);
    else say("new animation with a key at 0 s");
  }
  ImGui::Separator();
  if (ImGui::MenuItem(tl ? "Set key at the cursor" : "Set a first key (starts an animation)", "K")) set_key_here();
  if (ImGui::MenuItem("Delete the key at the cursor", "Shift+K", false, tl != nullptr)) delete_key_here();
  if (ImGui::MenuItem("Copy the pose", "Ctrl+C", false, tl != nullptr)) copied_pose_ = session_->current_key(session_->time());
  if (ImGui::MenuItem("Paste the pose as a key", "Ctrl+V", false, tl != nullptr && copied_pose_.has_value())) {
    Result<int> k = session_->paste_key(session_->time(), *copied_pose_);
    if (!k) say_error(k.error().message);
  }
  if (ImGui::MenuItem(playing_ ? "Pause" : "Play", "Space", false, tl != nullptr)) set_playing(!playing_);
  if (ImGui::MenuItem("Timing (fps, duration)...", nullptr, false, tl != nullptr)) {
    char t[64];
    std::snprintf(t, sizeof t, "%g, %g", tl->animation.fps, tl->animation.duration);
    prompt(Prompt::kTiming, t);
  }
  if (ImGui::MenuItem("Close the animation", nullptr, false, tl != nullptr)) {
    set_playing(false);
    session_->close_animation();
  }
  ImGui::EndMenu();
}

// --- Files.

std::string EditorApp::default_animation_path() const {
  if (!animation_path_.empty()) return animation_path_;
  if (path_.empty()) return "animation.json";
  return fs::path(path_).replace_extension("").string() + "_animation.json";
}

std::string EditorApp::default_video_path() const {
  return fs::path(default_animation_path()).replace_extension(".mp4").string();
}

Status EditorApp::open_animation(const std::string& path) {
  Result<Animation> anim = read_animation(path);
  if (!anim) return anim.error();
  if (anim->document.empty()) return Error{path + ": document: the animation names no document"};
  const fs::path doc = fs::path(path).parent_path() / anim->document;
  if (Status s = open(doc.string()); !s) return Error{path + ": " + s.error().message};
  if (Status s = session_->load_animation(*anim); !s) return Error{path + ": " + s.error().message};
  animation_path_ = path;
  animation_document_ = fs::absolute(doc).string();
  saved_timeline_ = session_->shared_timeline();
  selected_key_ = -1;
  tool_ = Tool::kHandles;  // its bind starts at once
  need_fit_ = true;  // with the timeline strip, and the cage where it reaches beyond the canvas
  say("opened the animation " + path + ": " + std::to_string(anim->keys.size()) + " keys, " +
      std::to_string(frame_count(*anim)) + " frames; Space plays once it is bound");
  return {};
}

Status EditorApp::save_animation(const std::string& path) {
  const Timeline* tl = session_->timeline();
  if (!tl) return Error{"save animation: there is no animation"};
  Animation a = tl->animation;
  // The document: the open file if it holds the rest document, else <name>.rest.xml beside.
  const fs::path folder = fs::absolute(fs::path(path)).parent_path();
  fs::path doc_file;
  if (!path_.empty()) {
    Result<LoadedDocument> on_disk = load_document(path_);
    if (on_disk && on_disk->document == *tl->rest) doc_file = fs::absolute(path_);
  }
  if (doc_file.empty()) {
    doc_file = fs::absolute(fs::path(path)).replace_extension(".rest.xml");
    if (Status s = save_document(*tl->rest, doc_file.string()); !s) return s;
  }
  std::error_code ec;
  const fs::path rel = fs::relative(doc_file, folder, ec);
  a.document = ec || rel.empty() ? doc_file.string() : rel.string();
  a.rig_file.clear();  // the rig inline: its rest state
  if (Status s = write_file_atomically(path, write_animation(a)); !s) return s;
  animation_path_ = path;
  animation_document_ = doc_file.string();
  saved_timeline_ = session_->shared_timeline();
  say("saved the animation " + path + " (" + std::to_string(a.keys.size()) + " keys, document " + a.document + ")");
  return {};
}

// --- The video export: AnimationFrames on a copy of the rest document, the binding shared;
// the frames go to a FrameSink (a video, an APNG or numbered PNGs, by the name). Cancel stops it
// between two frames; a video or APNG then never appears.

void EditorApp::start_video_export(const std::string& path) {
  const Timeline* tl = session_->timeline();
  if (!tl) return say_error("export video: there is no animation");
  if (video_) return say_error("export video: an export is running");
  // The live binding must be the animation's (its rest rig and document): what posing needs.
  if (std::string why = session_->pose_problem(); !why.empty()) return say_error("export video: " + why);
  set_playing(false);
  auto job = std::make_shared<VideoJob>();
  VideoJob* j = job.get();
  const Animation anim = tl->animation;
  video_total_ = frame_count(anim);
  video_path_ = path;
  RenderOptions ro;
  ro.scale = export_scale_;
  job->worker = std::thread([j, rest = tl->rest, anim, binding = session_->deformer()->shared_binding(), ro, path] {
    const double t0 = now_s();
    Result<AnimationFrames> frames = AnimationFrames::make(*rest, anim, binding, {}, 2);
    Result<std::pair<int, int>> size = output_size(*rest, ro);
    Status s = !frames ? Status(frames.error()) : !size ? Status(size.error()) : Status::success();
    if (s) {
      Result<std::unique_ptr<FrameSink>> sink =
          FrameSink::open(path, size->first, size->second, 0, frames->frame_count() - 1, anim.fps);
      s = !sink ? Status(sink.error())
                : render_frames(*frames, 0, frames->frame_count() - 1, ro, **sink, nullptr, [j](const FrameTimes&) {
                    j->frames_done.fetch_add(1);
                    return !j->cancel.load();
                  });
    }
    if (!s) j->error = s.error().message;
    j->seconds = now_s() - t0;
    j->done.store(true);
  });
  video_ = job;
}

void EditorApp::cancel_video_export() {
  if (!video_) return;
  const int done = video_->frames_done.load();
  video_.reset();  // cancels and joins (the frame being rendered ends first)
  say("export cancelled after " + std::to_string(done) + " of " + std::to_string(video_total_) + " frames: " +
      video_path_ + (frame_pattern(video_path_, ".png") ? ": the frames written so far stay" : " was not written"));
}

void EditorApp::poll_video_export() {
  if (!video_ || !video_->done.load()) return;
  const std::shared_ptr<VideoJob> job = std::move(video_);
  if (!job->error.empty()) return say_error("export video: " + job->error);
  char text[128];
  std::snprintf(text, sizeof text, " (%d frames in %.1f s)", job->frames_done.load(), job->seconds);
  say("exported " + video_path_ + text);
}

}  // namespace dcshape::editor
