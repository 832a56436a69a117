// dcshape-editor [FILE] [--rig RIG.json] [--replay EVENTS.json --screenshot OUT.png]
// [--record EVENTS.json] [--frame-stats STATS.json] [--preview-scale S] [--recovery-dir DIR]
// [--autosave-interval S]: the interactive editor (Dear ImGui over GLFW and OpenGL 3.3).
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>

#include "dcshape/edit/replay.h"
#include "dcshape/formats/atomic_file.h"
#include <chrono>
#include <nlohmann/json.hpp>
#include "dcshape/render/image.h"
#include "editor_app.h"

namespace {

using dcshape::ReplayEvent;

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
                                                   {"Enter", GLFW_KEY_ENTER}};
  auto it = named.find(name);
  return it == named.end() ? -1 : it->second;
}

// Input state a replay writes into ImGui's IO every frame, in place of the devices.
// The keys a replay can name (the README's shortcut table), for recording.
const std::vector<std::pair<std::string, int>>& named_keys() {
  static const std::vector<std::pair<std::string, int>> keys = [] {
    std::vector<std::pair<std::string, int>> k;
    for (char c = 'A'; c <= 'Z'; ++c) k.emplace_back(std::string(1, c), GLFW_KEY_A + (c - 'A'));
    for (char c = '0'; c <= '9'; ++c) k.emplace_back(std::string(1, c), GLFW_KEY_0 + (c - '0'));
    for (int n = 1; n <= 12; ++n) k.emplace_back("F" + std::to_string(n), GLFW_KEY_F1 + n - 1);
    for (const char* n : {"Delete", "Backspace", "Escape", "Space", "Enter"}) k.emplace_back(n, key_code(n));
    return k;
  }();
  return keys;
}

// Files dropped on the window since the last frame.
std::vector<std::string> g_dropped;
void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

// Per-frame times for --frame-stats: the FPS-while-dragging benchmark.
struct FrameStats {
  struct Frame {
    double ms, render_ms, update_ms;
    bool dragging, preview;
  };
  std::vector<Frame> frames;

  dcshape::Status write(const std::string& path, int width, int height, double preview_scale) const {
    nlohmann::json j;
    j["window"] = {width, height};
    j["preview_scale"] = preview_scale;
    nlohmann::json fr = nlohmann::json::array();
    std::vector<double> drag;
    for (const Frame& f : frames) {
      fr.push_back({{"ms", f.ms}, {"render_ms", f.render_ms}, {"update_ms", f.update_ms}, {"dragging", f.dragging},
                    {"preview", f.preview}});
      if (f.dragging) drag.push_back(f.ms);
    }
    j["frames"] = fr;
    std::sort(drag.begin(), drag.end());
    const double med = drag.empty() ? 0.0 : drag[drag.size() / 2];
    j["dragging_frames"] = drag.size();
    j["dragging_median_ms"] = med;
    j["dragging_fps"] = med > 0 ? 1000.0 / med : 0.0;
    return dcshape::write_file_atomically(path, j.dump(1) + "\n");
  }
};

struct ReplayInput {
  dcshape::Vec2 mouse{-1, -1};
  bool down[3] = {false, false, false};
  float wheel = 0;
  std::vector<int> keys_down, release;
  bool ctrl = false, shift = false, alt = false;
};


}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dcshape-editor: reshape diffusion curve images interactively"};
  std::string file, rig, replay_path, screenshot, record_path, stats_path, recovery_dir;
  int width = 1280, height = 800;
  double preview_scale = 0, autosave_interval = 30.0;
  app.add_option("FILE", file, "CurveSetXML or SceneXML file to open");
  app.add_option("--rig", rig, "Point handles to start with (a rig file)");
  app.add_option("--replay", replay_path, "Play recorded input events (JSON), then exit");
  app.add_option("--screenshot", screenshot, "With --replay: write the window as a PNG at the end");
  app.add_option("--record", record_path, "Record the input from the first frame to a replay file (written at exit)");
  app.add_option("--frame-stats", stats_path,
                 "Write every frame's time and what it did (dragging, preview) as JSON at exit (the FPS benchmark)");
  app.add_option("--preview-scale", preview_scale,
                 "Resolution of the image while dragging, relative to full size (default 0: about 256x256 pixels, at most half size)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--recovery-dir", recovery_dir, "Folder of the autosaves (default: $DCSHAPE_RECOVERY_DIR, else ~/.local/state/dcshape/recovery)");
  app.add_option("--autosave-interval", autosave_interval,
                 "Seconds between autosaves during a drag (every completed step is autosaved too); 0: no autosave")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--width", width, "Window width")->check(CLI::Range(64, 8192));
  app.add_option("--height", height, "Window height")->check(CLI::Range(64, 8192));
  CLI11_PARSE(app, argc, argv);

  dcshape::Replay replay;
  const bool replaying = !replay_path.empty();
  if (replaying) {
    dcshape::Result<dcshape::Replay> r = dcshape::read_replay(replay_path);
    if (!r) {
      std::fprintf(stderr, "dcshape-editor: error: %s\n", r.error().message.c_str());
      return 1;
    }
    replay = *r;
    width = replay.width;
    height = replay.height;
    for (const ReplayEvent& e : replay.events)
      if (e.type == ReplayEvent::Type::kKey && key_code(e.key) < 0) {
        std::fprintf(stderr, "dcshape-editor: error: %s: unknown key '%s' (see the README's shortcut table)\n",
                     replay_path.c_str(), e.key.c_str());
        return 1;
      }
  } else if (!screenshot.empty()) {
    std::fprintf(stderr, "dcshape-editor: error: --screenshot needs --replay\n");
    return 2;
  }

  if (!glfwInit()) {
    std::fprintf(stderr, "dcshape-editor: error: cannot open a window (no display? try xvfb-run)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, replaying ? GLFW_FALSE : GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "dcshape editor", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "dcshape-editor: error: cannot create an OpenGL 3.3 window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(replaying ? 0 : 1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  glfwSetDropCallback(window, on_drop);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int status = 0;
  {
    dcshape::editor::EditorApp editor(
        recovery_dir.empty() ? dcshape::RecoveryStore() : dcshape::RecoveryStore(recovery_dir), autosave_interval);
    editor.set_preview_scale(preview_scale);
    if (!record_path.empty()) editor.start_recording(width, height, record_path);
    FrameStats stats;
    if (!file.empty())
      if (dcshape::Status s = editor.open(file); !s) {
        std::fprintf(stderr, "dcshape-editor: error: %s\n", s.error().message.c_str());
        status = 1;
      }
    if (status == 0 && !rig.empty())
      if (dcshape::Status s = editor.load_rig(rig); !s) {
        std::fprintf(stderr, "dcshape-editor: error: %s\n", s.error().message.c_str());
        status = 1;
      }
    ReplayInput in;
    std::size_t next_event = 0;
    int settle = 0;
    for (int frame = 0; status == 0 && !editor.wants_quit(); ++frame) {
      const auto frame_start = std::chrono::steady_clock::now();
      glfwPollEvents();
      if (glfwWindowShouldClose(window)) {
        // Closing the window asks about unsaved changes first.
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        editor.request_quit();
      }
      for (const std::string& p : g_dropped) editor.request_open(p);
      g_dropped.clear();
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(window, &fw, &fh);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      if (replaying) {
        // The replay's devices: this frame's events, written where the GLFW backend writes.
        ImGuiIO& io = ImGui::GetIO();
        for (int k : in.release) io.KeysDown[k] = false;
        in.release.clear();
        in.wheel = 0;
        while (next_event < replay.events.size() && replay.events[next_event].frame == frame) {
          const ReplayEvent& e = replay.events[next_event++];
          if (e.has_pos) in.mouse = e.canvas ? editor.view().to_window(e.pos) : e.pos;
          switch (e.type) {
            case ReplayEvent::Type::kMouseMove: break;
            case ReplayEvent::Type::kMouseDown: in.down[e.button] = true; break;
            case ReplayEvent::Type::kMouseUp: in.down[e.button] = false; break;
            case ReplayEvent::Type::kScroll: in.wheel += float(e.delta); break;
            case ReplayEvent::Type::kKey: {
              const int k = key_code(e.key);
              io.KeysDown[k] = true;
              in.release.push_back(k);
              break;
            }
          }
          in.ctrl = e.ctrl;
          in.shift = e.shift;
          in.alt = e.alt;
        }
        io.MousePos = ImVec2(float(in.mouse.x), float(in.mouse.y));
        for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.down[b];
        io.MouseWheel = in.wheel;
        io.KeyCtrl = in.ctrl;
        io.KeyShift = in.shift;
        io.KeyAlt = in.alt;
      }
      ImGui::NewFrame();
      if (editor.recording()) {
        const ImGuiIO& io = ImGui::GetIO();
        dcshape::InputFrame rec;
        rec.mouse = {io.MousePos.x, io.MousePos.y};
        for (int b = 0; b < 3; ++b) rec.down[b] = io.MouseDown[b];
        rec.wheel = io.MouseWheel;
        for (const auto& [name, code] : named_keys())
          if (ImGui::IsKeyPressed(code, false)) rec.keys.push_back(name);
        rec.ctrl = io.KeyCtrl;
        rec.shift = io.KeyShift;
        rec.alt = io.KeyAlt;
        editor.record(rec);
      }
      editor.frame(fw, fh);
      ImGui::Render();
      glViewport(0, 0, fw, fh);
      glClearColor(0.2f, 0.2f, 0.22f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (replaying) {
        // A patient user: a bind started by this frame has finished before the next one.
        if (editor.session()->bind_state() == dcshape::BindState::kRunning) editor.session()->wait_for_bind();
        if (next_event >= replay.events.size() && !editor.busy() && ++settle > 3) {
          if (!screenshot.empty()) {
            dcshape::Image8 shot{fw, fh, 3, std::vector<std::uint8_t>(std::size_t(fw) * fh * 3)};
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(0, 0, fw, fh, GL_RGB, GL_UNSIGNED_BYTE, shot.data.data());
            for (int y = 0; y < fh / 2; ++y)
              std::swap_ranges(shot.data.begin() + std::ptrdiff_t(y) * fw * 3, shot.data.begin() + std::ptrdiff_t(y + 1) * fw * 3,
                               shot.data.begin() + std::ptrdiff_t(fh - 1 - y) * fw * 3);
            if (dcshape::Status s = dcshape::write_png(shot, screenshot); !s) {
              std::fprintf(stderr, "dcshape-editor: error: %s\n", s.error().message.c_str());
              status = 1;
            }
          }
          break;
        }
        if (frame > replay.last_frame() + 100000) {
          std::fprintf(stderr, "dcshape-editor: error: the replay did not settle\n");
          status = 1;
          break;
        }
      }
      glfwSwapBuffers(window);
      if (!stats_path.empty())
        stats.frames.push_back({std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count(),
                                editor.last_render_ms(), editor.session()->last_update_ms(), editor.dragging(),
                                editor.showing_preview()});
    }
    if (editor.recording())
      if (dcshape::Status s = editor.stop_recording(); !s) {
        std::fprintf(stderr, "dcshape-editor: error: %s\n", s.error().message.c_str());
        status = 1;
      }
    if (!stats_path.empty())
      if (dcshape::Status s = stats.write(stats_path, width, height, preview_scale); !s) {
        std::fprintf(stderr, "dcshape-editor: error: %s\n", s.error().message.c_str());
        status = 1;
      }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
