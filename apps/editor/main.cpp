// dcshape-editor [FILE] [--rig RIG.json] [--replay EVENTS.json --screenshot OUT.png]: the
// interactive editor (Dear ImGui over GLFW and OpenGL 3.3).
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
  std::string file, rig, replay_path, screenshot;
  int width = 1280, height = 800;
  app.add_option("FILE", file, "CurveSetXML or SceneXML file to open");
  app.add_option("--rig", rig, "Point handles to start with (a rig file)");
  app.add_option("--replay", replay_path, "Play recorded input events (JSON), then exit");
  app.add_option("--screenshot", screenshot, "With --replay: write the window as a PNG at the end");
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
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int status = 0;
  {
    dcshape::editor::EditorApp editor;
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
    for (int frame = 0; status == 0 && !glfwWindowShouldClose(window) && !editor.wants_quit(); ++frame) {
      glfwPollEvents();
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
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
