// The editor's menus, status bar, help, path prompts and dialogs.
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
#include "dcshape/formats/rig_json.h"
#include "dcshape/mesh/scalar_raster.h"
#include "dcshape/model/groups.h"
#include "dcshape/util/text.h"
#include "editor_app.h"
#include "editor_common.h"

namespace dcshape::editor {

void EditorApp::draw_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  auto start_prompt = [&](Prompt p, const std::string& initial) {
    prompt_ = p;
    std::snprintf(prompt_text_, sizeof prompt_text_, "%s", initial.c_str());
  };
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) start_prompt(Prompt::kOpen, path_);
    if (ImGui::MenuItem("Open image...", "Ctrl+Shift+O")) start_prompt(Prompt::kOpenImage, open_image_proposal());
    if (ImGui::MenuItem("Save", "Ctrl+S", false, !path_.empty())) save(path_);
    if (ImGui::MenuItem("Save as...")) start_prompt(Prompt::kSaveAs, save_as_proposal());
    if (ImGui::MenuItem("Export PNG..."))
      start_prompt(Prompt::kExport,
                   path_.empty() ? "out.png" : std::filesystem::path(path_).replace_extension(".png").string());
    ImGui::Separator();
    if (ImGui::MenuItem("Open animation...")) start_prompt(Prompt::kLoadAnimation, "animation.json");
    if (ImGui::MenuItem("Save animation...", "Ctrl+Alt+S", false, session_->timeline() != nullptr))
      start_prompt(Prompt::kSaveAnimation, default_animation_path());
    if (ImGui::MenuItem("Export video...", "Ctrl+E", false, session_->timeline() != nullptr && !video_))
      start_prompt(Prompt::kExportVideo, default_video_path());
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
    // One tick for the tool; the local edit's mode is a choice of its own, in a submenu.
    if (ImGui::MenuItem("Point handles", "H", tool_ == Tool::kHandles)) tool_ = Tool::kHandles;
    if (ImGui::MenuItem("Cage", "G", tool_ == Tool::kCage)) tool_ = Tool::kCage;
    if (ImGui::MenuItem("Local edit", "L", tool_ == Tool::kLocal)) tool_ = Tool::kLocal;
    if (ImGui::MenuItem("Select paths", "S", tool_ == Tool::kSelect)) tool_ = Tool::kSelect;
    if (ImGui::MenuItem("Pen: draw a path", "D", tool_ == Tool::kPen)) tool_ = Tool::kPen;
    if (ImGui::MenuItem("Eyedropper: the image's colour to the selected stop", "I", eyedropper_)) eyedropper_ = !eyedropper_;
    if (ImGui::BeginMenu("Local edit mode")) {
      const bool paper = session_->local_mode() == EditMode::kPaper;
      if (ImGui::MenuItem("Follow: the curve point under the cursor follows it", "M", !paper))
        session_->set_local_mode(EditMode::kFollow);
      if (ImGui::MenuItem("Paper: the control point behind t = 1/3 or 2/3 moves", "M", paper))
        session_->set_local_mode(EditMode::kPaper);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Cage around all paths", "A")) default_cage();
    if (ImGui::MenuItem("Remove cage", nullptr, false, session_->has_cage())) {
      session_->remove_cage();
      selected_cage_vertex_ = -1;
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Bind now", "B", false, session_->bind_state() != BindState::kNoHandles)) session_->start_bind();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Select")) {
    const Document& d = session_->document();
    const int n = int(d.paths.size());
    const Selection& sel = session_->selection();
    if (ImGui::MenuItem("All", "Ctrl+A")) select(invert_selection({}, n), false);
    if (ImGui::MenuItem("None", "Ctrl+Shift+A", false, !sel.empty())) select({}, false);
    if (ImGui::MenuItem("Invert", "Ctrl+I")) select(invert_selection(sel, n), false);
    if (ImGui::MenuItem("Connected (through junctions)", "Ctrl+L", false, !sel.empty()))
      select(connected_paths(d, sel), false);
    const std::vector<std::string> groups = group_names(d);
    if (ImGui::BeginMenu("Group", !groups.empty())) {
      // Shift adds the group to the selection.
      for (const std::string& g : groups)
        if (ImGui::MenuItem(g.c_str())) select(group_paths(d, g), ImGui::GetIO().KeyShift);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Add the selection to a group...", nullptr, false, !sel.empty()))
      start_prompt(Prompt::kGroupName, group_name_);
    if (ImGui::BeginMenu("Remove the selection from", !groups.empty() && !sel.empty())) {
      for (const std::string& g : groups)
        if (ImGui::MenuItem(g.c_str())) {
          if (Status s = session_->set_group(sel, g, false); !s) say_error(s.error().message);
          else say("took " + std::to_string(sel.size()) + " paths out of group '" + g + "'");
        }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Bind the selection only", "Shift+B", false, !sel.empty())) bind_selection();
    if (ImGui::MenuItem("Bind every path", nullptr, false, !session_->region().empty())) {
      session_->set_selection({});
      bind_selection();
    }
    if (ImGui::MenuItem("Select the bound region", nullptr, false, !session_->region().empty()))
      select(session_->region(), false);
    ImGui::EndMenu();
  }
  draw_animation_menu();
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit to window", "F")) fit();
    if (ImGui::MenuItem("100 %", "1")) {
      const Document& d = session_->document();
      view_.actual_size(d.width, d.height, win_w_, win_h_);
    }
    if (ImGui::MenuItem("Zoom in", "+")) view_.zoom_about(Vec2{win_w_ / 2.0, win_h_ / 2.0}, 2.0);
    if (ImGui::MenuItem("Zoom out", "-")) view_.zoom_about(Vec2{win_w_ / 2.0, win_h_ / 2.0}, 0.5);
    ImGui::MenuItem("Paths", "P", &show_paths_);
    ImGui::MenuItem("Control points", "C", &show_points_);
    ImGui::MenuItem("Junctions", "J", &show_junctions_);
    ImGui::MenuItem("Handles and cage", nullptr, &show_handles_);
    ImGui::MenuItem("Handle numbers", "N", &show_numbers_);
    ImGui::MenuItem("Triangulation", "T", &show_mesh_);
    ImGui::MenuItem("Weights of the selected handle", "W", &show_weights_);
    ImGui::MenuItem("Messages", nullptr, &show_messages_);
    show_trace_panel_menu_item();
    ImGui::MenuItem("Help", "F1", &show_help_);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

namespace {

// `text` cut to `width` pixels with "..." at the end (the whole text goes in a tooltip).
std::string fit_text(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  const char* ellipsis = "...";  // the default font has Latin-1 only: no U+2026
  const float room = width - ImGui::CalcTextSize(ellipsis).x;
  std::size_t n = text.size();
  while (n > 0 && ImGui::CalcTextSize(text.c_str(), text.c_str() + n).x > room) {
    --n;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // whole UTF-8 characters
  }
  return text.substr(0, n) + ellipsis;
}

}  // namespace

void EditorApp::draw_status(int window_w, int window_h) {
  ImGui::SetNextWindowPos(ImVec2(0, float(window_h) - 26));
  ImGui::SetNextWindowSize(ImVec2(float(window_w), 26));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 cm = view_.to_canvas({io.MousePos.x, io.MousePos.y});
  const BindState bs = session_->bind_state();
  static const char* tools[] = {"local edit", "handles", "cage", "select", "pen"};
  const bool paper_mode = tool_ == Tool::kLocal && session_->local_mode() == EditMode::kPaper;
  int pins = 0;
  for (const PointHandle& h : session_->handles()) pins += h.pin;
  std::string rig_text = std::to_string(session_->handles().size() - std::size_t(pins)) + " handles";
  if (pins > 0) rig_text += ", " + std::to_string(pins) + (pins == 1 ? " pin" : " pins");
  if (session_->has_cage()) rig_text += " + " + std::to_string(session_->cage().rest.size()) + "-vertex cage";
  if (!session_->region().empty())
    rig_text += " on " + std::to_string(session_->region().size()) + " of " +
                std::to_string(session_->document().paths.size()) + " paths";
  if (!session_->selection().empty()) rig_text += " | " + std::to_string(session_->selection().size()) + " selected";
  ImGui::Text("%s%s | (%.1f, %.1f) | %s, %s", tools[int(tool_)], paper_mode ? " (paper)" : "", cm.x, cm.y,
              rig_text.c_str(), state_name(bs));
  ImGui::SameLine();
  if (bs == BindState::kRunning) {
    const BindStage st = session_->bind_progress();
    char label[64];
    std::snprintf(label, sizeof label, "%s %d/%d", st.stage, st.index, st.total);
    ImGui::ProgressBar(st.total > 0 ? float(st.index) / float(st.total) : 0.0f, ImVec2(140, 0), label);
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) session_->cancel_bind();
    ImGui::SameLine();
    const int known = session_->bound_handles(), all = int(session_->handles().size());
    if (known > 0 && known < all) {
      // While the new binding runs, the handles the last one knows stay draggable.
      ImGui::Text("handles 0-%d move, %s%d wait", known - 1, all - known > 1 ? (std::to_string(known) + "-").c_str() : "",
                  all - 1);
      ImGui::SameLine();
    }
  }
  if (export_) {
    if (ImGui::SmallButton("Cancel export")) cancel_export();
    ImGui::SameLine();
  }
  // The image's resolution: the view's (its zoom), or a preview of it while dragging.
  char resolution[64];
  const double full_scale = std::clamp(view_.zoom, kMinViewScale, kMaxViewScale);
  if (image_preview_ && full_scale > 0)
    std::snprintf(resolution, sizeof resolution, "preview %.0f %%", 100.0 * shown_.scale / full_scale);
  else
    std::snprintf(resolution, sizeof resolution, "%s %.0f %%", dragging() ? "full resolution" : "view", 100.0 * shown_.scale);
  ImGui::Text("| bind %.2f s | update %.3f ms | render %.1f ms, %s | %.0f FPS%s |", session_->last_bind_seconds(),
              session_->last_update_ms(), render_ms_, resolution, fps_, session_->modified() ? " | modified" : "");
  // What goes on now, the bind's failure (until a bind succeeds), or the last message (until
  // it fades): one line cut to the room left, the whole text on hover and in View > Messages.
  std::string text = activity();
  bool error = false;
  if (text.empty() && bs == BindState::kFailed) {
    text = "bind failed: " + session_->bind_error();
    error = true;
  }
  if (text.empty() && message_visible()) {
    text = message_.text;
    error = message_.error;
  }
  if (!text.empty()) {
    ImGui::SameLine();
    const float room = ImGui::GetContentRegionAvail().x - 4;
    const std::string shown = fit_text(text, room);
    if (error) ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.45f, 1.0f), "%s", shown.c_str());
    else ImGui::TextUnformatted(shown.c_str());
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(std::min(640.0f, float(window_w) - 40));
      ImGui::TextUnformatted(text.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
    if (ImGui::IsItemClicked()) show_messages_ = true;
  }
  ImGui::End();
}

void EditorApp::draw_messages() {
  if (!show_messages_) return;
  ImGui::SetNextWindowSize(ImVec2(560, 260), ImGuiCond_FirstUseEver);
  ImGui::Begin("Messages", &show_messages_);
  for (auto it = message_log_.rbegin(); it != message_log_.rend(); ++it) {
    ImGui::PushTextWrapPos(0.0f);
    if (it->error) ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.45f, 1.0f), "%s", it->text.c_str());
    else ImGui::TextUnformatted(it->text.c_str());
    ImGui::PopTextWrapPos();
  }
  if (session_->bind_state() == BindState::kFailed) {
    ImGui::Separator();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.45f, 1.0f), "bind failed: %s", session_->bind_error().c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

void EditorApp::draw_help() {
  ImGui::SetNextWindowPos(ImVec2(40, 60), ImGuiCond_FirstUseEver);
  ImGui::Begin("Help (F1)", &show_help_, ImGuiWindowFlags_AlwaysAutoResize);
  // Every shortcut (the README's list is the same).
  static const char* rows[][2] = {
      {"H", "point-handle tool (the first tool): click to add a handle, drag one to move it, right-click or Delete to remove"},
      {"Shift + click (handle tool)", "add a pin: a handle that never moves and holds the curves around it (a red square)"},
      {"ring / square of the selected handle", "drag to turn it (Shift: 15° steps) / to scale it; one drag, one undo step"},
      {"Alt + wheel / Shift + wheel", "turn the handle under the cursor by 5° / scale it by 5 % a notch (one gesture, one step)"},
      {"G", "cage tool: click to place vertices, click the first (or Enter) to close; drag vertices"},
      {"A", "a cage around all paths in one click"},
      {"Enter / Backspace / Escape", "while placing a cage: close it / remove the last vertex / cancel"},
      {"Delete (cage tool)", "remove the cage"},
      {"L", "local edit tool: drag near a curve or a junction (what it would take is marked under the cursor)"},
      {"M", "local edits: follow mode (default) / paper mode (simulation points t = 1/3, 2/3)"},
      {"S", "select tool: click a path (Shift: add or remove it), drag a box (Alt: a lasso) around paths"},
      {"Ctrl+A / Ctrl+Shift+A / Ctrl+I / Ctrl+L", "select all / none / invert / connected through junctions"},
      {"Delete (select tool)", "delete the selected paths"},
      {"D", "pen: click = a corner, drag = a smooth tangent; click the first point to close; Enter or double-click ends"},
      {"Backspace / Escape (pen)", "remove the last point / cancel the path"},
      {"stop markers (one path selected)", "colour stops beside the curve, blur stops on it: click to select, drag along"},
      {"I", "eyedropper: the next click on the image gives its colour to the selected colour stop"},
      {"right-click a curve (select tool)", "split here, delete the joint, join this end to another, reverse, duplicate, delete"},
      {"Shift+B", "bind the selection only: the other paths stay exactly where they are (Select menu: groups, every path)"},
      {"B", "bind now (the handle and cage tools bind by themselves when needed)"},
      {"wheel, + / -", "zoom about the cursor (+ and - by 2×); the image is rendered at the zoom, 1/16× to 64×"},
      {"middle drag, Space + drag", "pan"},
      {"F / 1", "fit to window / 100 %"},
      {"P / C / J / N", "toggle paths / control points / junctions / handle numbers"},
      {"T / W", "toggle the triangulation / the selected handle's weights (colour map, legend)"},
      {"O", "all overlays off / on"},
      {"K / Shift+K", "set a key at the time cursor from the pose (the first starts an animation) / delete it"},
      {"Space (a tap)", "play / pause the timeline (looping, at real speed)"},
      {"Right / Left, Alt + Right / Left", "the next / previous frame, key; Home / End: the first / last frame"},
      {"timeline strip", "click or drag to scrub; drag a key to move it; right-click a key: delete, copy, interpolation"},
      {"Ctrl+C / Ctrl+V", "copy the pose at the cursor / paste it as a key at the cursor"},
      {"Ctrl+Alt+S / Ctrl+E", "save the animation / export the video (.mp4, .webm, .png, frames)"},
      {"Ctrl+Z / Ctrl+Shift+Z or Ctrl+Y", "undo / redo (one drag per step)"},
      {"Ctrl+S / Ctrl+O / Ctrl+Q", "save / open / quit"},
      {"Ctrl+Shift+O", "open an image (PNG, JPEG) in the Trace panel; dropping one on the window does too"},
      {"R / D", "when an autosave is offered: recover it (one undo step) / discard it"},
      {"Escape", "cancel the drag, the bind or the trace; close a menu"},
      {"F1", "this help"}};
  for (const auto& r : rows) {
    ImGui::TextUnformatted(r[0]);
    ImGui::SameLine(310);
    ImGui::TextUnformatted(r[1]);
  }
  ImGui::End();
}

void EditorApp::draw_path_prompt() {
  if (prompt_ == Prompt::kNone) return;
  static const char* titles[] = {"", "Open file", "Save as", "Export PNG", "Load handles", "Save handles",
                                 "Save the recording", "Add the selection to a group", "Load animation",
                                 "Save animation", "Export video", "Animation timing", "Open image"};
  const char* title = titles[int(prompt_)];
  ImGui::OpenPopup(title);
  if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const bool naming = prompt_ == Prompt::kGroupName || prompt_ == Prompt::kTiming;
    ImGui::Text(prompt_ == Prompt::kTiming ? "Frames per second and duration in seconds (0: the last key's time):"
                : naming                  ? "Group name:"
                                          : "Path:");
    ImGui::SetNextItemWidth(480);
    const bool enter = ImGui::InputText("##path", prompt_text_, sizeof prompt_text_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere(-1);
    const bool picked = naming ? false : draw_file_list();
    if (prompt_ == Prompt::kExport || prompt_ == Prompt::kExportVideo) {
      const Document& d = session_->document();
      ImGui::SetNextItemWidth(120);
      ImGui::InputDouble("scale", &export_scale_, 0.5, 1.0, "%.2f");
      export_scale_ = std::clamp(export_scale_, 0.05, 64.0);  // over 4 Mpx: rendered in tiles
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
        case Prompt::kSaveRig: s = write_file_atomically(p, write_rig(session_->rig())); if (s) say("saved " + p); break;
        case Prompt::kSaveRecording: s = stop_recording(p); break;
        case Prompt::kGroupName:
          s = session_->set_group(session_->selection(), p, true);
          if (s) {
            group_name_ = trim_spaces(p);
            say("group '" + group_name_ + "': " + std::to_string(group_paths(session_->document(), group_name_).size()) +
                " paths");
          }
          break;
        case Prompt::kLoadAnimation: request_open(p); break;
        case Prompt::kSaveAnimation: s = save_animation(p); break;
        case Prompt::kExportVideo: start_video_export(p); break;
        case Prompt::kOpenImage: s = open_picture(p); break;
        case Prompt::kTiming: {
          double fps = 0, duration = -1;
          if (std::sscanf(p.c_str(), " %lf , %lf", &fps, &duration) != 2)
            s = Error{"animation timing: '" + p + "' is not 'FPS, DURATION' (24, 3)"};
          else
            s = session_->set_animation_timing(fps, duration);
          break;
        }
        case Prompt::kNone: break;
      }
      if (!s) say_error(s.error().message);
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
  // Documents: every format dcshape reads (CurveSetXML and SceneXML as .xml, .dvg, .mvg).
  const std::vector<std::string> want =
      prompt_ == Prompt::kExport        ? std::vector<std::string>{".png"}
      : prompt_ == Prompt::kExportVideo ? std::vector<std::string>{".mp4"}
      : prompt_ == Prompt::kOpenImage   ? std::vector<std::string>{".png", ".jpg", ".jpeg", ".PNG", ".JPG", ".JPEG"}
      : prompt_ == Prompt::kLoadRig || prompt_ == Prompt::kSaveRig || prompt_ == Prompt::kSaveRecording ||
              prompt_ == Prompt::kLoadAnimation || prompt_ == Prompt::kSaveAnimation
          ? std::vector<std::string>{".json"}
          : std::vector<std::string>{".xml", ".mvg", ".dvg"};
  std::vector<std::pair<std::string, bool>> entries;  // name, is folder
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end && entries.size() < 2000; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    const bool dir = it->is_directory(ec);
    if (dir || std::find(want.begin(), want.end(), it->path().extension().string()) != want.end())
      entries.emplace_back(name, dir);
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
    const bool doc_changed = session_->modified(), anim_changed = animation_modified();
    if (doc_changed) ImGui::Text("%s has changes that are not saved.", path_.empty() ? "The document" : path_.c_str());
    if (anim_changed)
      ImGui::Text("The animation%s has changes that are not saved.",
                  animation_path_.empty() ? "" : (" " + animation_path_).c_str());
    ImGui::Text(pending_ == Pending::kQuit        ? "Save them before quitting?"
                : pending_ == Pending::kUseTrace ? "Save them before the traced document replaces it? (Undo brings it back.)"
                                                 : "Save them before opening another file?");
    bool close = false;
    if (ImGui::Button("Save")) {
      close = true;
      if (anim_changed && animation_path_.empty()) {  // the animation has no file yet: ask for one
        pending_ = Pending::kNone;
        prompt_ = Prompt::kSaveAnimation;
        std::snprintf(prompt_text_, sizeof prompt_text_, "%s", default_animation_path().c_str());
      } else if (Status st = anim_changed ? save_animation(animation_path_) : Status::success(); !st) {
        say_error(st.error().message);
        pending_ = Pending::kNone;  // nothing is lost
      } else if (!doc_changed) {
        run_pending();
      } else if (path_.empty()) {
        pending_ = Pending::kNone;
        prompt_ = Prompt::kSaveAs;
        std::snprintf(prompt_text_, sizeof prompt_text_, "%s", save_as_proposal().c_str());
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
      // The file as opened, then the recovery (document, handles and cage) as one step: undo
      // shows the file. A file that changed shape since: the recovery alone, unsaved.
      if (Status s = session_->replace_all(r.document, r.rig, "recover"); s) {
        say("recovered the autosave of " + r.saved_at);
      } else {
        session_ = std::make_unique<EditorSession>(r.document);
        if (Status t = session_->set_rig(r.rig); !t) say_error("recovered the document; the rig: " + t.error().message);
        else say("recovered the autosave of " + r.saved_at + " (the file has changed since: no undo to it)");
        session_->mark_unsaved();
      }
      image_dirty_ = true;
      need_fit_ = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard it (D)") || ImGui::IsKeyPressed(GLFW_KEY_D, false)) {
      close = true;
      recovery_.discard(path_);
      say("discarded the autosave");
    }
    if (close) {
      recovery_offer_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace dcshape::editor
