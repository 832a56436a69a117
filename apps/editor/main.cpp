// dcshape-editor [FILE] [--rig RIG.json] [--trace PICTURE] [--replay EVENTS.json --screenshot
// OUT.png] [--record EVENTS.json] [--frame-stats STATS.json] [--preview-scale S] [--recovery-dir
// DIR] [--autosave-interval S]: the interactive editor (Dear ImGui over GLFW and OpenGL 3.3).
//
// Index: options · the window · fast key taps (KeyLatch) · a replay's devices · recording ·
// frame statistics · screenshot · the loop (waiting for events when nothing moves) · main.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui_internal.h>  // ImTextCharToUtf8

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "dcshape/edit/replay.h"
#include "dcshape/formats/atomic_file.h"
#include "dcshape/render/image.h"
#include "dcshape/formats/picture.h"
#include "editor_app.h"

namespace {

using dcshape::ReplayEvent;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string file, rig, trace, replay, screenshot, record, stats, recovery_dir;
  int width = 1280, height = 800;
  double preview_scale = 0, autosave_interval = 30.0;
};

int key_code(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name[0] == 'F' && std::isdigit(static_cast<unsigned char>(name[1]))) {
    const int n = std::atoi(name.c_str() + 1);
    if (n >= 1 && n <= 12) return GLFW_KEY_F1 + n - 1;
  }
  static const std::map<std::string, int> named = {{"Delete", GLFW_KEY_DELETE}, {"Backspace", GLFW_KEY_BACKSPACE},
                                                   {"Escape", GLFW_KEY_ESCAPE}, {"Space", GLFW_KEY_SPACE},
                                                   {"Enter", GLFW_KEY_ENTER}, {"Plus", GLFW_KEY_EQUAL},
                                                   {"Minus", GLFW_KEY_MINUS}, {"Left", GLFW_KEY_LEFT},
                                                   {"Right", GLFW_KEY_RIGHT}, {"Home", GLFW_KEY_HOME},
                                                   {"End", GLFW_KEY_END}};
  auto it = named.find(name);
  return it == named.end() ? -1 : it->second;
}

// The keys a replay can name (the README's shortcut table), for recording.
const std::vector<std::pair<std::string, int>>& named_keys() {
  static const std::vector<std::pair<std::string, int>> keys = [] {
    std::vector<std::pair<std::string, int>> k;
    for (char c = 'A'; c <= 'Z'; ++c) k.emplace_back(std::string(1, c), GLFW_KEY_A + (c - 'A'));
    for (char c = '0'; c <= '9'; ++c) k.emplace_back(std::string(1, c), GLFW_KEY_0 + (c - '0'));
    for (int n = 1; n <= 12; ++n) k.emplace_back("F" + std::to_string(n), GLFW_KEY_F1 + n - 1);
    for (const char* n : {"Delete", "Backspace", "Escape", "Space", "Enter", "Plus", "Minus", "Left", "Right", "Home", "End"})
      k.emplace_back(n, key_code(n));
    return k;
  }();
  return keys;
}

// Files dropped on the window since the last frame.
std::vector<std::string> g_dropped;
void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

// Fast key taps. Dear ImGui 1.86 reads the keys' state once a frame, so a key pressed and
// released between two frames (a fast typist at 15–25 frames a second, `xdotool key`) was seen
// one time in three. The latch records every press and holds the key down for the frame after
// it. A chord's modifier is held the same way when it is released before the next frame: Ctrl
// pressed in one frame and released with S before the next still makes Ctrl+S.
struct KeyLatch {
  GLFWkeyfun imgui_callback = nullptr;
  std::vector<int> pressed;             // keys pressed since the last frame
  std::vector<int> released_modifiers;  // Ctrl, Shift, Alt, Super released since the last frame
  std::vector<int> held;                // held down by the latch in the current frame
};
KeyLatch g_latch;

bool is_modifier(int key) {
  switch (key) {
    case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL: case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT:
    case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT: case GLFW_KEY_LEFT_SUPER: case GLFW_KEY_RIGHT_SUPER: return true;
    default: return false;
  }
}

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  if (g_latch.imgui_callback) g_latch.imgui_callback(w, key, scancode, action, mods);
  if (key < 0 || key >= 512) return;
  if (action == GLFW_PRESS) g_latch.pressed.push_back(key);
  if (action == GLFW_RELEASE && is_modifier(key)) g_latch.released_modifiers.push_back(key);
}

void latch_keys(GLFWwindow* window) {
  ImGuiIO& io = ImGui::GetIO();
  for (int k : g_latch.held) io.KeysDown[k] = glfwGetKey(window, k) == GLFW_PRESS;
  g_latch.held.clear();
  auto hold = [&](int k) {
    if (io.KeysDown[k]) return;
    io.KeysDown[k] = true;
    g_latch.held.push_back(k);
  };
  for (int k : g_latch.pressed) hold(k);
  // A modifier released alone (no key pressed since the last frame) is not held: it was seen.
  if (!g_latch.pressed.empty())
    for (int k : g_latch.released_modifiers) hold(k);
  g_latch.pressed.clear();
  g_latch.released_modifiers.clear();
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
}

// A replay's devices: its events of frame `frame`, written into ImGui's IO where the GLFW
// backend writes the real devices' state. Returns the seconds of an idle event of this frame
// (0 if none); `wait` receives the limit of a wait event of this frame (unchanged if none).
struct ReplayInput {
  dcshape::Vec2 mouse{-1, -1};
  bool down[3] = {false, false, false};
  std::vector<int> release;
  bool ctrl = false, shift = false, alt = false;
};

double apply_replay_frame(const dcshape::Replay& replay, std::size_t& next, int frame, ReplayInput& in,
                          const dcshape::editor::EditorApp& editor, double& wait) {
  ImGuiIO& io = ImGui::GetIO();
  for (int k : in.release) io.KeysDown[k] = false;
  in.release.clear();
  float wheel = 0;
  double idle = 0;
  while (next < replay.events.size() && replay.events[next].frame == frame) {
    const ReplayEvent& e = replay.events[next++];
    if (e.has_pos) in.mouse = e.canvas ? editor.view().to_window(e.pos) : e.pos;
    switch (e.type) {
      case ReplayEvent::Type::kMouseMove: break;
      case ReplayEvent::Type::kMouseDown: in.down[e.button] = true; break;
      case ReplayEvent::Type::kMouseUp: in.down[e.button] = false; break;
      case ReplayEvent::Type::kScroll: wheel += float(e.delta); break;
      case ReplayEvent::Type::kIdle: idle += e.seconds; break;
      case ReplayEvent::Type::kWait: wait = std::max(wait, e.seconds); break;
      case ReplayEvent::Type::kText: io.AddInputCharactersUTF8(e.text.c_str()); break;
      case ReplayEvent::Type::kKey: {
        const int k = key_code(e.key);
        io.KeysDown[k] = true;
        in.release.push_back(k);
        break;
      }
    }
    if (e.type != ReplayEvent::Type::kIdle && e.type != ReplayEvent::Type::kWait) {
      in.ctrl = e.ctrl;
      in.shift = e.shift;
      in.alt = e.alt;
    }
  }
  io.MousePos = ImVec2(float(in.mouse.x), float(in.mouse.y));
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.down[b];
  io.MouseWheel = wheel;
  io.KeyCtrl = in.ctrl;
  io.KeyShift = in.shift;
  io.KeyAlt = in.alt;
  return idle;
}

void record_frame(dcshape::editor::EditorApp& editor) {
  const ImGuiIO& io = ImGui::GetIO();
  dcshape::InputFrame rec;
  rec.mouse = {io.MousePos.x, io.MousePos.y};
  for (int b = 0; b < 3; ++b) rec.down[b] = io.MouseDown[b];
  rec.wheel = io.MouseWheel;
  for (const auto& [name, code] : named_keys())
    if (ImGui::IsKeyPressed(code, false)) rec.keys.push_back(name);
  // The characters typed (Dear ImGui 1.86 keeps this frame's queue until EndFrame).
  for (ImWchar c : io.InputQueueCharacters) {
    char utf8[8] = {};
    ImTextCharToUtf8(utf8, c);
    rec.text += utf8;
  }
  rec.ctrl = io.KeyCtrl;
  rec.shift = io.KeyShift;
  rec.alt = io.KeyAlt;
  editor.record(rec);
}

// Per-frame figures for --frame-stats: the FPS-while-dragging benchmark, and what the tests
// read (the status message, frames drawn while idle).
struct FrameStats {
  struct Frame {
    double t, ms, render_ms, update_ms;
    double upload_ms, app_ms, draw_ms, swap_ms;  // the frame's parts (see run)
    bool dragging, preview, idle, playing;
    std::string status;
  };
  std::vector<Frame> frames;
  // The last playback of the timeline: animation frames shown and its real seconds.
  int played_frames = 0;
  double played_seconds = 0;

  dcshape::Status write(const std::string& path, int width, int height, double preview_scale) const {
    nlohmann::json j;
    j["window"] = {width, height};
    j["preview_scale"] = preview_scale;
    nlohmann::json fr = nlohmann::json::array();
    std::vector<double> drag;
    int idle = 0;
    for (const Frame& f : frames) {
      fr.push_back({{"t", f.t}, {"ms", f.ms}, {"render_ms", f.render_ms}, {"update_ms", f.update_ms},
                    {"upload_ms", f.upload_ms}, {"app_ms", f.app_ms}, {"draw_ms", f.draw_ms}, {"swap_ms", f.swap_ms},
                    {"dragging", f.dragging}, {"preview", f.preview}, {"idle", f.idle}, {"playing", f.playing},
                    {"status", f.status}});
      if (f.dragging) drag.push_back(f.ms);
      idle += f.idle;
    }
    j["frames"] = fr;
    std::sort(drag.begin(), drag.end());
    const double med = drag.empty() ? 0.0 : drag[drag.size() / 2];
    j["dragging_frames"] = drag.size();
    j["dragging_median_ms"] = med;
    j["dragging_fps"] = med > 0 ? 1000.0 / med : 0.0;
    j["idle_frames"] = idle;
    j["played_frames"] = played_frames;
    j["played_seconds"] = played_seconds;
    j["playback_fps"] = played_seconds > 0 ? played_frames / played_seconds : 0.0;
    return dcshape::write_file_atomically(path, j.dump(1) + "\n");
  }
};

dcshape::Status write_screenshot(const std::string& path, int fw, int fh) {
  dcshape::Image8 shot{fw, fh, 3, std::vector<std::uint8_t>(std::size_t(fw) * fh * 3)};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fw, fh, GL_RGB, GL_UNSIGNED_BYTE, shot.data.data());
  for (int y = 0; y < fh / 2; ++y)
    std::swap_ranges(shot.data.begin() + std::ptrdiff_t(y) * fw * 3, shot.data.begin() + std::ptrdiff_t(y + 1) * fw * 3,
                     shot.data.begin() + std::ptrdiff_t(fh - 1 - y) * fw * 3);
  return dcshape::write_png(shot, path);
}

// ImGui's default font (ProggyClean, 13 px) has ASCII only, and the library's messages use
// typographic characters (×, σ, ≤, …, →, Greek letters): those glyphs are merged into it from
// DejaVu Sans (Debian's fonts-dejavu-core) when it is installed, so that no text shows "?".
// ASCII keeps ProggyClean's glyphs, so layouts do not move.
void add_fonts(ImGuiIO& io) {
  io.Fonts->AddFontDefault();
  static const char* const kCandidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                            "/usr/share/fonts/TTF/DejaVuSans.ttf"};
  static const ImWchar kRanges[] = {
      0x00A0, 0x00FF,  // Latin-1: ·, ×, ², °, ±, é, ½
      0x0370, 0x03FF,  // Greek: σ, Σ, α, τ, δ, π, λ, μ
      0x1D40, 0x1D40,  // ᵀ
      0x2010, 0x205E,  // punctuation: – — … ‖
      0x2070, 0x209F,  // superscripts and subscripts: ⁻ ¹
      0x2190, 0x21FF,  // arrows: →
      0x2200, 0x22FF,  // mathematical operators: − ≤ ≥ ≈ ≠ ∈ √ ∇
      0x27C2, 0x27C2,  // ⟂
      0,
  };
  for (const char* file : kCandidates) {
    if (!std::filesystem::exists(file)) continue;
    ImFontConfig merge;
    merge.MergeMode = true;
    merge.PixelSnapH = true;
    io.Fonts->AddFontFromFileTTF(file, 13.0f, &merge, kRanges);
    break;
  }
}

GLFWwindow* open_window(int width, int height, bool replaying) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, replaying ? GLFW_FALSE : GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "dcshape editor", nullptr, nullptr);
  if (!window) return nullptr;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(replaying ? 0 : 1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  add_fonts(ImGui::GetIO());
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  g_latch.imgui_callback = glfwSetKeyCallback(window, on_key);  // after ImGui's, calling it
  glfwSetDropCallback(window, on_drop);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return window;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "dcshape-editor: error: %s\n", message.c_str());
  return 1;
}

// The frame loop. Without a replay it waits for events whenever nothing moves (a user's idle
// editor draws nothing: EditorApp::animating), drawing one more frame after each wake for
// ImGui's hover states to settle. A replay runs its frames as fast as they go, on a clock of
// 1/60 s a frame; its "idle" events hand the window to the waiting loop for real seconds, its
// "wait" events until the editor is no longer busy (a trace, a bind, a render).
int run(GLFWwindow* window, dcshape::editor::EditorApp& editor, const Options& o, const dcshape::Replay& replay) {
  const bool replaying = !o.replay.empty();
  FrameStats stats;
  ReplayInput in;
  std::size_t next_event = 0;
  int settle = 0, frame = 0, replay_frame = 0, extra_frames = 2;  // replay frames stop while idle
  const Clock::time_point start = Clock::now();
  Clock::time_point idle_until = start;
  // The replay's clock: 1/60 s a replay frame, and real time while an idle event lasts (a
  // playback or a fading message goes on at real speed in it).
  double idle_done = 0, idle_length = 0;
  Clock::time_point idle_start = start;
  // A "wait" event in progress: its limit (real seconds) and the replay frame it stopped at.
  bool waiting = false;
  double wait_limit = 0;
  int wait_frame = 0;
  if (replaying)
    editor.set_clock([&] {
      const double in_idle = std::chrono::duration<double>(Clock::now() - idle_start).count();
      return replay_frame / 60.0 + idle_done + std::clamp(in_idle, 0.0, idle_length);
    });
  int status = 0;
  for (; !editor.wants_quit(); ++frame) {
    const bool idling = Clock::now() < idle_until || waiting;
    if (!replaying || idling) {
      if (extra_frames > 0) {
        glfwPollEvents();
        --extra_frames;
      } else {
        double wait = 0;
        const bool moving = editor.animating(&wait);
        // A wait ends when the editor is done: it is looked at every 0.1 s at least.
        const double until_idle_ends =
            waiting ? 0.1 : std::chrono::duration<double>(idle_until - Clock::now()).count();
        if (replaying) wait = moving ? std::min(wait, until_idle_ends) : until_idle_ends;
        if (moving || replaying) glfwWaitEventsTimeout(std::clamp(wait, 0.0, 10.0));
        else glfwWaitEvents();
        extra_frames = 1;  // the frame woken, and one more for ImGui's hover state
      }
    } else {
      glfwPollEvents();
    }
    const Clock::time_point frame_start = Clock::now();
    if (glfwWindowShouldClose(window)) {
      // Closing the window asks about unsaved changes first.
      glfwSetWindowShouldClose(window, GLFW_FALSE);
      editor.request_quit();
    }
    for (const std::string& p : g_dropped) editor.request_open(p);
    g_dropped.clear();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    if (!replaying) latch_keys(window);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (replaying && !idling) {
      double wait = -1;
      const double idle = apply_replay_frame(replay, next_event, replay_frame, in, editor, wait);
      if (idle > 0) {
        idle_done += idle_length;
        idle_length = idle;
        idle_start = Clock::now();
        idle_until = idle_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(idle));
      } else if (wait >= 0) {
        // The replay's clock runs in real time while it waits, as in an idle of unknown length.
        idle_done += idle_length;
        idle_length = wait;
        idle_start = Clock::now();
        waiting = true;
        wait_limit = wait;
        wait_frame = replay_frame;
      }
    }
    ImGui::NewFrame();
    if (editor.recording()) record_frame(editor);
    const Clock::time_point app_start = Clock::now();
    editor.frame(fw, fh);
    ImGui::Render();
    const Clock::time_point draw_start = Clock::now();
    glViewport(0, 0, fw, fh);
    glClearColor(60 / 255.0f, 60 / 255.0f, 64 / 255.0f, 1.0f);  // the window's grey around the canvas
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();  // the drawing's own time (else it lands in the next call that waits for it)
    const Clock::time_point draw_end = Clock::now();
    if (waiting) {
      const double waited = std::chrono::duration<double>(Clock::now() - idle_start).count();
      if (!editor.busy()) {
        waiting = false;
        idle_length = waited;
      } else if (waited > wait_limit) {
        char text[160];
        std::snprintf(text, sizeof text, "the replay waited %.1f s at frame %d for the editor to finish (still busy: %s)",
                      wait_limit, wait_frame, editor.busy_with().c_str());
        status = fail(text);
        if (!o.screenshot.empty())  // what it was doing
          if (dcshape::Status s = write_screenshot(o.screenshot, fw, fh); !s) fail(s.error().message);
        break;
      }
    }
    if (replaying && !idling && Clock::now() >= idle_until) {
      // A patient user: a bind started by this frame has finished before the next one.
      if (editor.session()->bind_state() == dcshape::BindState::kRunning) editor.session()->wait_for_bind();
      if (next_event >= replay.events.size() && !editor.busy() && ++settle > 3) {
        if (!o.screenshot.empty())
          if (dcshape::Status s = write_screenshot(o.screenshot, fw, fh); !s) status = fail(s.error().message);
        break;
      }
      if (replay_frame > replay.last_frame() + 100000) {
        status = fail("the replay did not settle");
        break;
      }
    }
    glfwSwapBuffers(window);
    if (replaying && !idling) ++replay_frame;
    auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    if (!o.stats.empty())
      stats.frames.push_back({std::chrono::duration<double>(frame_start - start).count(),
                              ms(frame_start, Clock::now()), editor.last_render_ms(),
                              editor.session()->last_update_ms(), editor.last_upload_ms(), ms(app_start, draw_start),
                              ms(draw_start, draw_end), ms(draw_end, Clock::now()), editor.dragging(),
                              editor.showing_preview(), idling, editor.playing(), editor.status_message()});
    stats.played_frames = editor.played_frames();
    stats.played_seconds = editor.played_seconds();
  }
  // A recording started with --record is written at exit; one started from the menu and not
  // stopped was never given a file: it ends with the editor.
  if (editor.recording() && !o.record.empty())
    if (dcshape::Status s = editor.stop_recording(); !s) status = fail(s.error().message);
  if (!o.stats.empty())
    if (dcshape::Status s = stats.write(o.stats, o.width, o.height, o.preview_scale); !s) status = fail(s.error().message);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcshape-editor: reshape diffusion curve images interactively"};
  Options o;
  app.add_option("FILE", o.file,
                 "CurveSetXML or SceneXML file to open, or an animation file (.json): its document, rig and timeline");
  app.add_option("--rig", o.rig, "Point handles to start with (a rig file)");
  app.add_option("--trace", o.trace,
                 "A picture (PNG or JPEG) to show in the Trace panel, ready to trace (File > Open image... does the same)");
  app.add_option("--replay", o.replay, "Play recorded input events (JSON), then exit");
  app.add_option("--screenshot", o.screenshot, "With --replay: write the window as a PNG at the end");
  app.add_option("--record", o.record, "Record the input from the first frame to a replay file (written at exit)");
  app.add_option("--frame-stats", o.stats,
                 "Write every frame's time, status message and what it did (dragging, preview, idle) as JSON at exit");
  app.add_option("--preview-scale", o.preview_scale,
                 "Resolution of the image while dragging, relative to the view's (default 0: automatic, full resolution while its renders take at most 28 ms, else about 256x256 pixels; 1: always full)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--recovery-dir", o.recovery_dir, "Folder of the autosaves (default: $DCSHAPE_RECOVERY_DIR, else ~/.local/state/dcshape/recovery)");
  app.add_option("--autosave-interval", o.autosave_interval,
                 "Seconds between autosaves during a drag (every completed step is autosaved too); 0: no autosave")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--width", o.width, "Window width")->check(CLI::Range(64, 8192));
  app.add_option("--height", o.height, "Window height")->check(CLI::Range(64, 8192));
  CLI11_PARSE(app, argc, argv);

  dcshape::Replay replay;
  const bool replaying = !o.replay.empty();
  if (replaying) {
    dcshape::Result<dcshape::Replay> r = dcshape::read_replay(o.replay);
    if (!r) return fail(r.error().message);
    replay = *r;
    o.width = replay.width;
    o.height = replay.height;
    for (const ReplayEvent& e : replay.events)
      if (e.type == ReplayEvent::Type::kKey && key_code(e.key) < 0)
        return fail(o.replay + ": unknown key '" + e.key + "' (see the README's shortcut table)");
  } else if (!o.screenshot.empty()) {
    std::fprintf(stderr, "dcshape-editor: error: --screenshot needs --replay\n");
    return 2;
  }

  // A picture to trace that cannot be read is refused before a window opens (as a bad replay).
  if (!o.trace.empty())
    if (dcshape::Result<dcshape::Picture> p = dcshape::read_picture(o.trace); !p) return fail(p.error().message);

  if (!glfwInit()) return fail("cannot open a window (no display? try xvfb-run)");
  GLFWwindow* window = open_window(o.width, o.height, replaying);
  if (!window) {
    glfwTerminate();
    return fail("cannot create an OpenGL 3.3 window");
  }
  int status = 0;
  {
    dcshape::editor::EditorApp editor(
        o.recovery_dir.empty() ? dcshape::RecoveryStore() : dcshape::RecoveryStore(o.recovery_dir), o.autosave_interval);
    editor.set_preview_scale(o.preview_scale);
    if (!o.record.empty()) editor.start_recording(o.width, o.height, o.record);
    const bool animation = std::filesystem::path(o.file).extension() == ".json";
    if (!o.file.empty())
      if (dcshape::Status s = animation ? editor.open_animation(o.file) : editor.open(o.file); !s)
        status = fail(s.error().message);
    if (status == 0 && !o.rig.empty())
      if (dcshape::Status s = editor.load_rig(o.rig); !s) status = fail(s.error().message);
    if (status == 0 && !o.trace.empty())
      if (dcshape::Status s = editor.open_picture(o.trace); !s) status = fail(s.error().message);
    if (status == 0) status = run(window, editor, o, replay);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
