// The editor under xvfb-run, driven by replay files: the file it saves equals what the
// command-line tools write for the same edits, and the screenshot's canvas has exactly the pixels
// of the command-line render (as the README says). Skipped where the editor was not built or xvfb-run is missing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "common/run_cli.h"
#include "common/video_read.h"
#include "dcshape/formats/animation_json.h"
#include "dcshape/edit/recovery.h"
#include "dcshape/edit/area_select.h"
#include "dcshape/edit/replay.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/render/image.h"

namespace dcshape {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

class EditorReplay : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef DCSHAPE_EDITOR_PATH
    GTEST_SKIP() << "dcshape-editor was not built";
#else
    if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
    dir_ = fs::temp_directory_path() / ("dcshape_editor_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    fs::copy_file(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml", dir_ / "p.xml");
    fs::copy_file(std::string(DCSHAPE_DATA_DIR) + "/examples/lady_bug.xml", dir_ / "l.xml");
#endif
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  // The editor's command line for `replay` (a name in tests/editor_replays, or a path) on
  // dir_/file, its autosaves in dir_/rec, `extra` options added.
  std::string editor_command(const std::string& replay, const std::string& shot, const std::string& file,
                             const std::string& extra = "") const {
#ifdef DCSHAPE_EDITOR_PATH
    // Mesa and X11 keep allocations until exit: LeakSanitizer would report them in the ASan build.
    return "ASAN_OPTIONS=detect_leaks=0 DCSHAPE_RECOVERY_DIR='" + (dir_ / "rec").string() +
           "' timeout 300 xvfb-run -a -s '-screen 0 1280x1024x24' '" + std::string(DCSHAPE_EDITOR_PATH) + "' '" +
           (dir_ / file).string() + "' --replay '" +
           (replay.find('/') == std::string::npos ? std::string(DCSHAPE_TEST_REPLAYS) + "/" + replay : replay) + "'" +
           (shot.empty() ? "" : " --screenshot '" + shot + "'") + " " + extra + " 2>'" + (dir_ / "err.txt").string() + "'";
#else
    return "false";
#endif
  }
  int run_editor(const std::string& replay, const std::string& shot, const std::string& file = "p.xml") {
    const int st = std::system(editor_command(replay, shot, file).c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  // What `dcshape deform` makes of poivron with the three handles and the drag of
  // handles_drag_save.json: the path of its output (dir_/cli.xml); empty if it failed.
  std::string deform_like_handles_replay() const {
    std::ofstream(dir_ / "rig.json") << R"({"version": 1, "handles": [{"rest": [150, 150]}, {"rest": [360, 370]},)"
                                        R"( {"rest": [360, 150], "translate": [40, -20]}]})";
    const std::string cli = (dir_ / "cli.xml").string();
    const testing::CliRun r = testing::run_cli("deform '" + std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml' --rig '" +
                                               (dir_ / "rig.json").string() + "' -o '" + cli + "' --no-cache --repeat 1");
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? cli : "";
  }
  fs::path dir_;
};

TEST_F(EditorReplay, HandlesBindDragSaveMatchTheCommandLine) {
  const std::string shot = (dir_ / "shot.png").string();
  ASSERT_EQ(run_editor("handles_drag_save.json", shot), 0) << slurp((dir_ / "err.txt").string());
  // The same three handles and drag through `dcshape deform`.
  const std::string cli = deform_like_handles_replay();
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), slurp(cli)) << "the editor's save differs from dcshape deform";

  // The screenshot at 100 %, overlays off: the canvas is the command-line render, pixel for pixel
  // (the full-size frame after the drag's half-size preview is rendered from scratch, as
  // `dcshape render` renders, and the texture sits on whole window pixels).
  testing::CliRun r = testing::run_cli("render '" + cli + "' -o '" + (dir_ / "cli.png").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  Result<Image8> s = read_png(shot), c = read_png((dir_ / "cli.png").string());
  ASSERT_TRUE(s.ok() && c.ok());
  ASSERT_EQ(s->width, 1000);
  ASSERT_EQ(s->height, 700);
  const int ox = (1000 - 512) / 2, oy = (700 - 512) / 2;
  int max_diff = 0, differing = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      bool differs = false;
      for (int k = 0; k < 3; ++k) {
        const int a = s->data[(std::size_t(y + oy) * s->width + (x + ox)) * s->channels + k];
        const int b = c->data[(std::size_t(y) * c->width + x) * c->channels + k];
        max_diff = std::max(max_diff, std::abs(a - b));
        differs = differs || a != b;
      }
      differing += differs;
    }
  EXPECT_EQ(differing, 0) << "of 512 × 512 pixels differ from dcshape render's, by up to " << max_diff << "/255";
}

// Issue 22 by replay: two lassos select paths (the second with Shift adds), Shift+B binds the
// selection only, two handles and a pin (Shift + click; a drag on it moves nothing), one handle
// dragged, saved: the file is byte for byte what `dcshape deform` writes with the same rig and
// region, and the paths outside the region are the input's.
TEST_F(EditorReplay, LassoRegionAndPinMatchTheCommandLine) {
  const std::string shot = (dir_ / "shot.png").string();
  ASSERT_EQ(run_editor("region_pin_save.json", shot), 0) << slurp((dir_ / "err.txt").string());
  const std::string input = std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml";
  Result<LoadedDocument> doc = load_document(input);
  ASSERT_TRUE(doc.ok());
  Selection region = paths_inside(doc->document, {{330, 130}, {440, 130}, {440, 200}, {330, 200}});
  const Selection second = paths_inside(doc->document, {{240, 115}, {280, 115}, {280, 145}, {240, 145}});
  region.insert(region.end(), second.begin(), second.end());
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  ASSERT_GE(region.size(), 4u);
  nlohmann::json rig = {{"version", 1},
                        {"handles", {{{"rest", {300, 150}}}, {{"rest", {430, 110}}, {"translate", {20, -10}}},
                                     {{"rest", {350, 230}}, {"pin", true}}}},
                        {"region", region}};
  std::ofstream(dir_ / "rig.json") << rig.dump();
  const std::string cli = (dir_ / "cli.xml").string();
  const testing::CliRun r = testing::run_cli("deform '" + input + "' --rig '" + (dir_ / "rig.json").string() + "' -o '" + cli +
                                             "' --no-cache --repeat 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), slurp(cli)) << "the editor's save differs from dcshape deform";
  Result<LoadedDocument> saved = load_document((dir_ / "p.xml").string());
  ASSERT_TRUE(saved.ok());
  const std::vector<unsigned char> in = region_mask(region, doc->document.paths.size());
  int moved = 0;
  for (std::size_t p = 0; p < in.size(); ++p) {
    if (!in[p]) EXPECT_EQ(saved->document.paths[p].points, doc->document.paths[p].points) << "path " << p;
    moved += saved->document.paths[p].points != doc->document.paths[p].points;
  }
  EXPECT_GT(moved, 0);
}

// Zoomed 8× into poivron (1 for 100 %, then + three times about the canvas point (256, 256) at
// window pixel (500, 350)): the editor renders the view at 8×, and its canvas is what
// `dcshape render --scale 8 --window` gives for the same part of the canvas, within 1/255 (the
// two windows differ by a pixel, so their margins do: both are within 1/255 of the whole
// 4096² render).
TEST_F(EditorReplay, ZoomedInViewIsTheCommandLineWindowRender) {
  const std::string shot = (dir_ / "shot.png").string();
  ASSERT_EQ(run_editor("zoom8.json", shot), 0) << slurp((dir_ / "err.txt").string());
  // The canvas point (256, 256) stays at window pixel (500, 350): window pixel (x, y) shows
  // canvas (256 + (x − 500) / 8, 256 + (y − 350) / 8), so the window is canvas
  // (193.5, 212.25) to (318.5, 299.75).
  const std::string cli = (dir_ / "cli.png").string();
  testing::CliRun r = testing::run_cli("render '" + std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml' -o '" + cli +
                                       "' --scale 8 --window 193.5,212.25,125,87.5");
  ASSERT_EQ(r.status, 0) << r.err;
  Result<Image8> s = read_png(shot), c = read_png(cli);
  ASSERT_TRUE(s.ok() && c.ok());
  ASSERT_EQ(c->width, 1000);
  ASSERT_EQ(c->height, 700);
  // Below the menu bar and above the status bar.
  int max_diff = 0;
  for (int y = 40; y < 640; ++y)
    for (int x = 0; x < 1000; ++x)
      for (int k = 0; k < 3; ++k) {
        const int a = s->data[(std::size_t(y) * s->width + x) * s->channels + k];
        const int b = c->data[(std::size_t(y) * c->width + x) * c->channels + k];
        max_diff = std::max(max_diff, std::abs(a - b));
      }
  EXPECT_LE(max_diff, 1) << "the zoomed view differs from dcshape render --window by up to " << max_diff << "/255";
}

TEST_F(EditorReplay, LocalDragsAndUndoMatchTheCommandLine) {
  ASSERT_EQ(run_editor("local_then_undo.json", (dir_ / "shot.png").string()), 0) << slurp((dir_ / "err.txt").string());
  const std::string cli = (dir_ / "cli.xml").string();
  testing::CliRun r = testing::run_cli("edit '" + std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml' --drag 300,100:310,90 -o '" + cli + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), slurp(cli)) << "the editor's save differs from dcshape edit";
}

TEST_F(EditorReplay, BrokenReplayIsRefusedWithItsPlace) {
  std::ofstream(dir_ / "bad.json") << R"({"version": 1, "events": [{"frame": 1, "type": "jump"}]})";
#ifdef DCSHAPE_EDITOR_PATH
  const std::string cmd = "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a '" + std::string(DCSHAPE_EDITOR_PATH) + "' '" + (dir_ / "p.xml").string() +
                          "' --replay '" + (dir_ / "bad.json").string() + "' 2>'" + (dir_ / "err.txt").string() + "'";
  const int st = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 1);
  EXPECT_NE(slurp((dir_ / "err.txt").string()).find("events[0].type"), std::string::npos);
#endif
}

TEST_F(EditorReplay, CageAroundAllPathsDragSaveMatchesTheCommandLine) {
  const std::string shot = (dir_ / "shot.png").string();
  ASSERT_EQ(run_editor("cage_drag_save.json", shot, "l.xml"), 0) << slurp((dir_ / "err.txt").string());
  // The same cage (dcshape rig init --ellipse-cage 12) with vertex 0 dragged, through dcshape deform.
  const std::string lady = std::string(DCSHAPE_DATA_DIR) + "/examples/lady_bug.xml";
  testing::CliRun r = testing::run_cli("rig init '" + lady + "' --ellipse-cage 12 -o '" + (dir_ / "rig.json").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json rig = nlohmann::json::parse(slurp((dir_ / "rig.json").string()));
  rig["cage"]["target"] = rig["cage"]["rest"];
  rig["cage"]["target"][0] = {570, 240};
  std::ofstream(dir_ / "rig.json") << rig.dump(2);
  const std::string cli = (dir_ / "cli.xml").string();
  r = testing::run_cli("deform '" + lady + "' --rig '" + (dir_ / "rig.json").string() + "' -o '" + cli + "' --no-cache --repeat 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp((dir_ / "l.xml").string()), slurp(cli)) << "the editor's save differs from dcshape deform";
  EXPECT_NE(slurp((dir_ / "l.xml").string()), slurp(lady));
  Result<Image8> s = read_png(shot);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->width, 1000);
}

TEST_F(EditorReplay, AutosaveSurvivesAKillAndIsRecoveredAtTheNextStart) {
  // Run 1, killed: three handles, a drag; the editor lingers until the kill.
  const std::string cmd = editor_command("handles_drag_linger.json", "", "p.xml") + " &";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const RecoveryStore store((dir_ / "rec").string());
  const Result<LoadedDocument> original = load_document((dir_ / "p.xml").string());
  ASSERT_TRUE(original.ok());
  bool dragged = false;
  for (int i = 0; i < 600 && !dragged; ++i) {  // up to 2 minutes
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    Result<std::optional<Recovered>> rec = store.find((dir_ / "p.xml").string());
    dragged = rec.ok() && rec->has_value() && !((*rec)->document == original->document) && (*rec)->rig.handles.size() == 3;
  }
#ifdef DCSHAPE_EDITOR_PATH
  // The editor alone (not timeout or xvfb-run, whose command lines name it too): xvfb-run then
  // stops its X server as after any exit.
  const std::string kill = "pkill -KILL -f '^" + std::string(DCSHAPE_EDITOR_PATH) + " " + dir_.string() + "/p.xml'";
  std::system(kill.c_str());
#endif
  ASSERT_TRUE(dragged) << "no autosave of the drag appeared in " << store.dir() << ": " << slurp((dir_ / "err.txt").string());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // The file itself was never written.
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), slurp(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml"));

  // Run 2: the editor offers the recovery; R takes it, Ctrl+S saves it.
  ASSERT_EQ(run_editor("recover_save.json", ""), 0) << slurp((dir_ / "err.txt").string());
  const std::string cli = deform_like_handles_replay();
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), slurp(cli)) << "the recovered, saved file differs from the drag's result";
  // Saved: the recovery is gone.
  EXPECT_FALSE(store.find((dir_ / "p.xml").string())->has_value());
}

TEST_F(EditorReplay, RecordingReplaysToTheSameFile) {
  // Record a replayed session with --record, then replay the recording: the same saved file.
  const std::string rec = (dir_ / "recorded.json").string();
  ASSERT_EQ(std::system(editor_command("handles_drag_save.json", "", "p.xml", "--record '" + rec + "'").c_str()), 0)
      << slurp((dir_ / "err.txt").string());
  const std::string first = slurp((dir_ / "p.xml").string());
  EXPECT_NE(first, slurp(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml"));
  Result<Replay> parsed = read_replay(rec);
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_GT(parsed->events.size(), 10u);
  fs::copy_file(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml", dir_ / "p.xml", fs::copy_options::overwrite_existing);
  ASSERT_EQ(run_editor(rec, ""), 0) << slurp((dir_ / "err.txt").string());
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), first);
}


// Replay events written by hand: a click, a key, a move.
ReplayEvent at_canvas(int frame, ReplayEvent::Type type, Vec2 pos, bool shift = false) {
  ReplayEvent e;
  e.frame = frame;
  e.type = type;
  e.has_pos = e.canvas = true;
  e.pos = pos;
  e.shift = shift;
  return e;
}
ReplayEvent key_at(int frame, const std::string& key, bool ctrl = false) {
  ReplayEvent e;
  e.frame = frame;
  e.type = ReplayEvent::Type::kKey;
  e.key = key;
  e.ctrl = ctrl;
  return e;
}
void click_at(std::vector<ReplayEvent>& ev, int frame, Vec2 pos) {
  ev.push_back(at_canvas(frame, ReplayEvent::Type::kMouseMove, pos));
  ev.push_back(at_canvas(frame + 1, ReplayEvent::Type::kMouseDown, pos));
  ev.push_back(at_canvas(frame + 2, ReplayEvent::Type::kMouseUp, pos));
}
std::string write_events(const fs::path& path, std::vector<ReplayEvent> events, int w = 1000, int h = 700) {
  Replay r;
  r.width = w;
  r.height = h;
  r.events = std::move(events);
  std::stable_sort(r.events.begin(), r.events.end(), [](const ReplayEvent& a, const ReplayEvent& b) { return a.frame < b.frame; });
  std::ofstream(path) << write_replay(r);
  return path.string();
}

TEST_F(EditorReplay, StatusMessagesEndWithTheirActionOrFade) {
  // Add a handle ("added handle 0"), drag a curve in the local edit tool, then wait: nothing is
  // left in the status bar about either (messages fade after 4 s, 240 frames of a replay's
  // clock; a drag is the bar's activity while it lasts, never a message).
  std::vector<ReplayEvent> ev;
  click_at(ev, 2, {200, 200});
  ev.push_back(key_at(10, "L"));
  ev.push_back(at_canvas(12, ReplayEvent::Type::kMouseMove, {300, 100}));
  ev.push_back(at_canvas(13, ReplayEvent::Type::kMouseDown, {300, 100}));
  ev.push_back(at_canvas(14, ReplayEvent::Type::kMouseMove, {306, 95}));
  ev.push_back(at_canvas(15, ReplayEvent::Type::kMouseUp, {306, 95}));
  ev.push_back(at_canvas(400, ReplayEvent::Type::kMouseMove, {306, 95}));
  const std::string replay = write_events(dir_ / "status.json", ev);
  const std::string stats = (dir_ / "stats.json").string();
  ASSERT_EQ(std::system(editor_command(replay, "", "p.xml", "--frame-stats '" + stats + "'").c_str()), 0)
      << slurp((dir_ / "err.txt").string());
  const nlohmann::json j = nlohmann::json::parse(slurp(stats));
  const nlohmann::json& f = j["frames"];
  ASSERT_GT(f.size(), 300u);
  int added = -1;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (added < 0 && f[i]["status"].get<std::string>() == "added handle 0") added = int(i);
  ASSERT_GE(added, 0) << "no frame said 'added handle 0'";
  EXPECT_EQ(f[std::size_t(added + 100)]["status"], "added handle 0");  // still there 1.7 s later
  for (std::size_t i = std::size_t(added) + 250; i < f.size(); ++i)
    EXPECT_EQ(f[i]["status"], "") << "frame " << i;
  for (const nlohmann::json& fr : f) EXPECT_EQ(fr["status"].get<std::string>().find("dragging"), std::string::npos);
}

TEST_F(EditorReplay, GizmoTurnEqualsDeformWithTheSameRotation) {
  // At 100 %, three handles; the last one added is selected. Its gizmo ring (34 px) is grabbed
  // below it (90°) and dragged to 135° with Shift: a turn of 45° exactly, one step; then Ctrl+S.
  std::vector<ReplayEvent> ev;
  ev.push_back(key_at(1, "1"));
  click_at(ev, 3, {150, 150});
  click_at(ev, 7, {360, 370});
  click_at(ev, 11, {360, 150});
  const double r = 34.0, a = 135.0 * M_PI / 180.0;
  ev.push_back(at_canvas(20, ReplayEvent::Type::kMouseMove, {360, 150 + r}));
  ev.push_back(at_canvas(21, ReplayEvent::Type::kMouseDown, {360, 150 + r}));
  ev.push_back(at_canvas(22, ReplayEvent::Type::kMouseMove, {360 + r * std::cos(a) + 0.7, 150 + r * std::sin(a) - 0.4}, true));
  ev.push_back(at_canvas(23, ReplayEvent::Type::kMouseMove, {360 + r * std::cos(a), 150 + r * std::sin(a)}, true));
  ev.push_back(at_canvas(24, ReplayEvent::Type::kMouseUp, {360 + r * std::cos(a), 150 + r * std::sin(a)}, true));
  ev.push_back(key_at(27, "S", true));
  ASSERT_EQ(run_editor(write_events(dir_ / "gizmo.json", ev), ""), 0) << slurp((dir_ / "err.txt").string());
  std::ofstream(dir_ / "rig45.json") << R"({"version": 1, "handles": [{"rest": [150, 150]}, {"rest": [360, 370]},)"
                                        R"( {"rest": [360, 150], "rotate": 45}]})";
  const std::string cli = (dir_ / "cli.xml").string();
  const testing::CliRun d = testing::run_cli("deform '" + std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml' --rig '" +
                                             (dir_ / "rig45.json").string() + "' -o '" + cli + "' --no-cache --repeat 1");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), slurp(cli)) << "the gizmo's turn differs from dcshape deform --rotate 45";
}

TEST_F(EditorReplay, AnIdleEditorDrawsNothing) {
  // Two seconds of no input in the editor's own event loop: a couple of frames at most (it
  // redrew every frame before, about 120 in two seconds).
  std::vector<ReplayEvent> ev;
  ev.push_back(key_at(2, "F"));
  ReplayEvent idle;
  idle.frame = 20;
  idle.type = ReplayEvent::Type::kIdle;
  idle.seconds = 2.0;
  ev.push_back(idle);
  ev.push_back(at_canvas(30, ReplayEvent::Type::kMouseMove, {100, 100}));
  const std::string stats = (dir_ / "idle_stats.json").string();
  ASSERT_EQ(std::system(editor_command(write_events(dir_ / "idle.json", ev), "", "p.xml", "--frame-stats '" + stats + "'").c_str()), 0)
      << slurp((dir_ / "err.txt").string());
  const nlohmann::json j = nlohmann::json::parse(slurp(stats));
  int idle_frames = 0;
  double first = -1, last = -1;
  for (const nlohmann::json& f : j["frames"])
    if (f["idle"].get<bool>()) {
      ++idle_frames;
      if (first < 0) first = f["t"].get<double>();
      last = f["t"].get<double>();
    }
  std::printf("frames drawn in 2 s idle: %d\n", idle_frames);
  EXPECT_GE(idle_frames, 1);
  EXPECT_LE(idle_frames, 6);
}

TEST_F(EditorReplay, AFastKeyTapRegisters) {
  // Real X key events from xdotool, pressed and released at once (between two frames): Ctrl+S
  // saves, Ctrl+Q quits. Without the key latch the editor saw such a tap one time in three; with
  // a latch of pressed keys only, one time in four (Ctrl seen in one frame, S in the next).
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0) GTEST_FAIL() << "xdotool is not installed (scripts/install-deps.sh installs it)";
#ifdef DCSHAPE_EDITOR_PATH
  const std::string before = slurp((dir_ / "p.xml").string());
  const std::string script = (dir_ / "tap.sh").string();
  std::ofstream(script) << "set -e\n"
                        << "ASAN_OPTIONS=detect_leaks=0 '" << DCSHAPE_EDITOR_PATH << "' '" << (dir_ / "p.xml").string()
                        << "' --recovery-dir '" << (dir_ / "rec").string() << "' --autosave-interval 0 &\n"
                        << "pid=$!\n"
                        << "win=$(xdotool search --sync --onlyvisible --name 'dcshape editor' | head -1)\n"
                        << "sleep 2\n"
                        << "xdotool key --window \"$win\" --delay 0 ctrl+s\n"
                        << "sleep 1\n"
                        << "xdotool key --window \"$win\" --delay 0 ctrl+q\n"
                        << "for i in $(seq 1 100); do kill -0 $pid 2>/dev/null || exit 0; sleep 0.1; done\n"
                        << "kill $pid; exit 3\n";
  const int st = std::system(("timeout 120 xvfb-run -a -s '-screen 0 1280x1024x24' sh '" + script + "' 2>'" +
                              (dir_ / "err.txt").string() + "'").c_str());
  EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 0) << "Ctrl+Q did not quit: " << slurp((dir_ / "err.txt").string());
  const std::string after = slurp((dir_ / "p.xml").string());
  EXPECT_NE(after, before) << "Ctrl+S did not save";
  EXPECT_NE(after.find("dcshape_junctions"), std::string::npos);
#endif
}


TEST_F(EditorReplay, TenThousandRandomEventsLeaveAReadableDocument) {
  // A seeded stream of mouse, wheel and key events over every tool, the menus and the dialogs
  // they open, played through the replay path (under ASan + UBSan in the sanitizer build): no
  // crash, no sanitizer report, and what is saved at the end reads back.
  std::mt19937 rng(2026);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto pick = [&](int n) { return int(rng() % unsigned(n)); };
  static const char* keys[] = {"H", "G", "L", "A", "B", "F", "1", "P", "C", "J", "T", "W", "O", "N", "M",
                               "Escape", "Delete", "Backspace", "Enter", "Space", "F1", "R", "D", "X",
                               "S", "I", "K", "Right", "Left"};
  static const char* ctrl_keys[] = {"Z", "Y", "S", "O", "Z"};
  std::vector<ReplayEvent> ev;
  int frame = 2;
  bool down[3] = {false, false, false};
  for (int n = 0; n < 10000; ++n) {
    if (n % 7 == 0) ++frame;  // about seven events a frame
    ReplayEvent e;
    e.frame = frame;
    const int r = pick(100);
    if (r < 38) {
      e.type = ReplayEvent::Type::kMouseMove;
      e.has_pos = e.canvas = true;
      e.pos = {uniform(-60, 580), uniform(-60, 580)};
    } else if (r < 64) {
      const int b = r < 56 ? 0 : r < 61 ? 1 : 2;
      e.type = down[b] ? ReplayEvent::Type::kMouseUp : ReplayEvent::Type::kMouseDown;
      e.button = b;
      down[b] = !down[b];
      e.shift = pick(5) == 0;
    } else if (r < 72) {
      e.type = ReplayEvent::Type::kScroll;
      e.delta = double(pick(7) - 3);
      e.alt = pick(3) == 0;
      e.shift = !e.alt && pick(3) == 0;
    } else if (r < 75) {
      // The menu bar and what opens below it (window pixels).
      e.type = ReplayEvent::Type::kMouseMove;
      e.has_pos = true;
      e.pos = {uniform(5, 240), pick(2) ? uniform(2, 18) : uniform(20, 300)};
    } else if (r < 94) {
      e.type = ReplayEvent::Type::kKey;
      e.key = keys[pick(int(std::size(keys)))];
    } else {
      e.type = ReplayEvent::Type::kKey;
      e.key = ctrl_keys[pick(int(std::size(ctrl_keys)))];
      e.ctrl = true;
      e.shift = e.key == "Z" && pick(2) == 0;
    }
    ev.push_back(e);
  }
  for (int b = 0; b < 3; ++b)
    if (down[b]) {
      ReplayEvent up;
      up.frame = ++frame;
      up.type = ReplayEvent::Type::kMouseUp;
      up.button = b;
      ev.push_back(up);
    }
  for (int k = 0; k < 4; ++k) ev.push_back(key_at(++frame, "Escape"));
  ev.push_back(key_at(++frame, "S", true));
  const std::string replay = write_events(dir_ / "random.json", ev);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_editor(replay, ""), 0) << slurp((dir_ / "err.txt").string());
  std::printf("10,000 random events in %d frames: %.1f s\n", frame,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const std::string err = slurp((dir_ / "err.txt").string());
  EXPECT_EQ(err.find("ERROR: AddressSanitizer"), std::string::npos) << err;
  EXPECT_EQ(err.find("runtime error"), std::string::npos) << err;
  // Every document file in the folder reads back (the file list of Open and Save as lets the
  // random clicks open l.xml and save over p.xml, which is fine).
  for (const char* name : {"p.xml", "l.xml"}) {
    Result<LoadedDocument> back = load_document((dir_ / name).string());
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_GT(back->document.paths.size(), 0u);
  }
}


TEST_F(EditorReplay, MenusCloseWithEscapeAndAClickBesideOneReachesTheCanvas) {
  // View opens (the menu bar's third title); a click on the canvas beside it closes it and adds
  // a handle (the point-handle tool is the first). File opens; Escape closes it, so Ctrl+S,
  // which an open menu holds back, saves.
  std::vector<ReplayEvent> ev;
  ReplayEvent m;
  m.has_pos = true;
  m.frame = 2, m.type = ReplayEvent::Type::kMouseMove, m.pos = {165, 10};
  ev.push_back(m);
  m.frame = 3, m.type = ReplayEvent::Type::kMouseDown, ev.push_back(m);
  m.frame = 4, m.type = ReplayEvent::Type::kMouseUp, ev.push_back(m);
  click_at(ev, 8, {300, 300});
  m.frame = 14, m.type = ReplayEvent::Type::kMouseMove, m.pos = {25, 10};
  ev.push_back(m);
  m.frame = 15, m.type = ReplayEvent::Type::kMouseDown, ev.push_back(m);
  m.frame = 16, m.type = ReplayEvent::Type::kMouseUp, ev.push_back(m);
  ev.push_back(key_at(19, "Escape"));
  ev.push_back(key_at(22, "S", true));
  const std::string stats = (dir_ / "menu_stats.json").string();
  ASSERT_EQ(std::system(editor_command(write_events(dir_ / "menus.json", ev), "", "p.xml", "--frame-stats '" + stats + "'").c_str()), 0)
      << slurp((dir_ / "err.txt").string());
  bool added = false;
  const nlohmann::json j = nlohmann::json::parse(slurp(stats));
  for (const nlohmann::json& f : j["frames"]) added |= f["status"].get<std::string>() == "added handle 0";
  EXPECT_TRUE(added) << "the click beside the open View menu was swallowed";
  EXPECT_NE(slurp((dir_ / "p.xml").string()).find("dcshape_junctions"), std::string::npos)
      << "Ctrl+S after Escape did not save: the File menu stayed open";
}

TEST_F(EditorReplay, AWheelGestureOnAHandleIsOneUndoStep) {
  // Three handles; Alt + wheel over the last one, four notches (20°), then one Ctrl+Z: every
  // notch is undone at once and the file saved is the undeformed document.
  std::vector<ReplayEvent> ev;
  click_at(ev, 3, {150, 150});
  click_at(ev, 7, {360, 370});
  click_at(ev, 11, {360, 150});
  for (int k = 0; k < 4; ++k) {
    ReplayEvent w = at_canvas(20 + k, ReplayEvent::Type::kScroll, {360, 150});
    w.delta = 1;
    w.alt = true;
    ev.push_back(w);
  }
  ev.push_back(at_canvas(60, ReplayEvent::Type::kMouseMove, {450, 450}));  // off the handle: the gesture ends
  ev.push_back(key_at(63, "Z", true));
  ev.push_back(key_at(66, "S", true));
  const std::string stats = (dir_ / "wheel_stats.json").string();
  ASSERT_EQ(std::system(editor_command(write_events(dir_ / "wheel.json", ev), "", "p.xml", "--frame-stats '" + stats + "'").c_str()), 0)
      << slurp((dir_ / "err.txt").string());
  Result<LoadedDocument> saved = load_document((dir_ / "p.xml").string());
  Result<LoadedDocument> original = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  ASSERT_TRUE(saved.ok() && original.ok());
  EXPECT_EQ(saved->document, original->document) << "one Ctrl+Z did not undo the whole wheel gesture";
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Issue 23 by replay: two handles on poivron, K starts an animation (a key at 0 s), the cursor
// moves a second on (Right × 24), handle 0 is dragged and keyed, another second, handle 1 dragged
// and keyed; Space plays and pauses; Ctrl+Alt+S saves the animation and Ctrl+E exports the video
// (both prompts accepted with Enter at their default paths). The animation file has the three
// keys and names the untouched p.xml; the video decodes to every frame at the canvas size; its
// frame 24 (the key at 1 s) matches `dcshape animate`'s PNG of that frame within codec error.
TEST_F(EditorReplay, TwoKeysPlayAndExportMatchTheCommandLine) {
  std::vector<ReplayEvent> ev;
  ev.push_back(key_at(1, "1"));
  click_at(ev, 2, {150, 150});
  click_at(ev, 6, {360, 370});
  ev.push_back(key_at(12, "K"));
  int f = 14;
  auto one_second_on = [&] {
    for (int k = 0; k < 24; ++k, f += 2) ev.push_back(key_at(f, "Right"));
  };
  auto drag = [&](Vec2 from, Vec2 to) {
    ev.push_back(at_canvas(f++, ReplayEvent::Type::kMouseMove, from));
    ev.push_back(at_canvas(f++, ReplayEvent::Type::kMouseDown, from));
    for (int k = 1; k <= 4; ++k) ev.push_back(at_canvas(f++, ReplayEvent::Type::kMouseMove, from + (to - from) * (k / 4.0)));
    ev.push_back(at_canvas(f++, ReplayEvent::Type::kMouseUp, to));
    f += 2;
  };
  one_second_on();
  drag({150, 150}, {190, 130});
  ev.push_back(key_at(f, "K"));
  f += 2;
  one_second_on();
  drag({360, 370}, {330, 400});
  ev.push_back(key_at(f, "K"));
  f += 2;
  ev.push_back(key_at(f, "Space"));
  f += 60;  // a second of the replay's clock
  ev.push_back(key_at(f, "Space"));
  f += 4;
  ReplayEvent save = key_at(f, "S", true);
  save.alt = true;
  ev.push_back(save);
  ev.push_back(key_at(f + 3, "Enter"));
  f += 6;
  ev.push_back(key_at(f, "E", true));
  ev.push_back(key_at(f + 3, "Enter"));
  ev.push_back(key_at(f + 8, "S", true));  // Ctrl+S on a posed frame: refused, p.xml is what the keys pose
  const std::string stats = (dir_ / "anim_stats.json").string();
  const std::string original = slurp((dir_ / "p.xml").string());
  ASSERT_EQ(std::system(editor_command(write_events(dir_ / "anim.json", ev), (dir_ / "shot.png").string(), "p.xml",
                                       "--frame-stats '" + stats + "'")
                            .c_str()),
            0)
      << slurp((dir_ / "err.txt").string());
  const nlohmann::json j = nlohmann::json::parse(slurp(stats));
  EXPECT_GE(j["played_frames"].get<int>(), 12) << "Space played the timeline";
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), original);
  bool refused = false;
  for (const nlohmann::json& fr : j["frames"])
    refused = refused || fr["status"].get<std::string>().find("is the document the animation") != std::string::npos;
  EXPECT_TRUE(refused) << "Ctrl+S over the animation's document said nothing";

  // The animation file: three keys, the document as it was opened, the rig inline.
  Result<Animation> anim = read_animation((dir_ / "p_animation.json").string());
  ASSERT_TRUE(anim) << anim.error().message << "\n" << slurp((dir_ / "err.txt").string());
  EXPECT_EQ(anim->document, "p.xml");
  ASSERT_EQ(anim->keys.size(), 3u);
  EXPECT_NEAR(anim->keys[1].time, 1.0, 1e-9);
  EXPECT_NEAR(anim->keys[2].time, 2.0, 1e-9);
  ASSERT_EQ(anim->rig.handles.size(), 2u);
  EXPECT_EQ(anim->keys[0].handles[0], HandlePose{});
  EXPECT_GT(norm(anim->keys[1].handles[0].translate), 30.0);
  EXPECT_EQ(anim->keys[1].handles[1], HandlePose{});
  EXPECT_GT(norm(anim->keys[2].handles[1].translate), 30.0);
  EXPECT_EQ(frame_count(*anim), 73);  // 3 s at 24 fps

  // The video: every frame at the canvas's size; frame 24 is dcshape animate's within codec error.
  const testing::DecodedVideo v = testing::decode_video((dir_ / "p_animation.mp4").string());
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.width, 512);
  EXPECT_EQ(v.height, 512);
  ASSERT_EQ(v.frames.size(), 73u);
  const testing::CliRun r = testing::run_cli("animate '" + (dir_ / "p.xml").string() + "' --animation '" +
                                             (dir_ / "p_animation.json").string() + "' --frames 24-24 -o '" +
                                             (dir_ / "cli").string() + "' --no-cache");
  ASSERT_EQ(r.status, 0) << r.err;
  Result<Image8> png = read_png((dir_ / "cli" / "0024.png").string());
  ASSERT_TRUE(png.ok());
  const double psnr = testing::psnr_rgb(v.frames[24].data(), v.width, png->data.data(), png->width, 512, 512);
  std::printf("editor export, frame 24 against dcshape animate's PNG: %.1f dB PSNR\n", psnr);
  EXPECT_GE(psnr, 35.0);
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Issue 24 by replay: on draw.json's picture, the pen (D) draws a closed square clockwise (four
// clicks and a click on the first point); I and a click on the first drop give its yellow to the
// selected (left, outside) stop; in the select tool a click on the right stop's marker selects
// it, I and a click on the disc give it the disc's orange; Ctrl+S saves. Read back, the new path
// is closed with those colours, and the render has the inside colour inside, within 2/255.
TEST_F(EditorReplay, PenDrawsAClosedPathAndTheEyedropperColoursBothSides) {
  const std::string draw = std::string(DCSHAPE_DATA_DIR) + "/examples/ops/draw.json";
  ASSERT_EQ(testing::run_cli("new -o '" + (dir_ / "new.xml").string() + "'").status, 0);
  testing::CliRun r = testing::run_cli("apply '" + (dir_ / "new.xml").string() + "' --ops '" + draw + "' -o '" +
                                       (dir_ / "d.xml").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<ReplayEvent> ev;
  ev.push_back(key_at(1, "1"));
  ev.push_back(key_at(3, "D"));
  int f = 5;
  for (Vec2 p : {Vec2{30, 30}, Vec2{90, 30}, Vec2{90, 90}, Vec2{30, 90}, Vec2{30, 30}}) {
    click_at(ev, f, p);
    f += 4;
  }
  ev.push_back(key_at(f, "I"));
  click_at(ev, f + 2, {370, 190});  // the first drop (below the Path panel): yellow, to the left (outside) stop
  f += 8;
  ev.push_back(key_at(f, "S"));
  click_at(ev, f + 2, {30, 40});  // the right stop's marker: 10 px to the right of the path's start
  f += 8;
  ev.push_back(key_at(f, "I"));
  click_at(ev, f + 2, {190, 210});  // the disc: orange, to the right (inside) stop
  f += 8;
  ev.push_back(key_at(f, "S", true));
  const std::string stats = (dir_ / "pen_stats.json").string();
  ASSERT_EQ(std::system(editor_command(write_events(dir_ / "pen.json", ev), "", "d.xml", "--frame-stats '" + stats + "'").c_str()),
            0)
      << slurp((dir_ / "err.txt").string());
  Result<LoadedDocument> saved = load_document((dir_ / "d.xml").string());
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  ASSERT_EQ(saved->document.paths.size(), 5u) << slurp(stats).substr(0, 2000);
  const Path& p = saved->document.paths[4];
  EXPECT_EQ(p.segment_count(), 4);
  EXPECT_TRUE(p.is_closed(1e-9));
  EXPECT_EQ(p.points.front(), Vec2(30, 30));
  EXPECT_EQ(p.points[3], Vec2(90, 30));
  ASSERT_EQ(p.left.size(), 1u);
  ASSERT_EQ(p.right.size(), 1u);
  auto near = [](Rgb c, int r, int g, int b) {
    return std::abs(c.r - r) <= 1 && std::abs(c.g - g) <= 1 && std::abs(c.b - b) <= 1;
  };
  EXPECT_TRUE(near(p.left[0].color, 0xff, 0xd2, 0x3c)) << p.left[0].color.r << " " << p.left[0].color.g << " " << p.left[0].color.b;
  EXPECT_TRUE(near(p.right[0].color, 0xf0, 0x4a, 0x1c)) << p.right[0].color.r << " " << p.right[0].color.g << " " << p.right[0].color.b;
  r = testing::run_cli("render '" + (dir_ / "d.xml").string() + "' -o '" + (dir_ / "d.png").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  Result<Image8> png = read_png((dir_ / "d.png").string());
  ASSERT_TRUE(png.ok());
  for (Vec2 inside : {Vec2{60, 60}, Vec2{40, 40}, Vec2{85, 85}}) {
    const std::uint8_t* px = &png->data[(std::size_t(inside.y) * png->width + std::size_t(inside.x)) * png->channels];
    EXPECT_NEAR(px[0], p.right[0].color.r, 2) << inside.x << "," << inside.y;
    EXPECT_NEAR(px[1], p.right[0].color.g, 2);
    EXPECT_NEAR(px[2], p.right[0].color.b, 2);
  }
  // Just outside its left edge: nearer the outside colour (yellow) than the inside (orange).
  const std::uint8_t* out = &png->data[(std::size_t(60) * png->width + 28) * png->channels];
  EXPECT_GT(out[1], 0xd2 - 40) << "green of a pixel 2 px outside";
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// The path menu by replay (right-click in the select tool): split the disc's top-right segment
// at the click, undo and redo it, then delete the joint the split made (a least-squares merge
// of two halves of one cubic: the curve comes back) and save. Menu items are clicked where the
// menu draws them: below the click, 17 px apart (the default font).
TEST_F(EditorReplay, PathMenuSplitsAndMergesWithUndo) {
  const std::string draw = std::string(DCSHAPE_DATA_DIR) + "/examples/ops/draw.json";
  ASSERT_EQ(testing::run_cli("new -o '" + (dir_ / "new.xml").string() + "'").status, 0);
  ASSERT_EQ(testing::run_cli("apply '" + (dir_ / "new.xml").string() + "' --ops '" + draw + "' -o '" +
                             (dir_ / "d.xml").string() + "'")
                .status,
            0);
  Result<LoadedDocument> before = load_document((dir_ / "d.xml").string());
  ASSERT_TRUE(before.ok());
  // At 100 % in a 1000 × 700 window the 512² canvas starts at window (244, 94).
  const Vec2 origin{244, 94};
  const Vec2 at = Vec2{190, 210} + Vec2{110 * std::cos(-M_PI / 4), 110 * std::sin(-M_PI / 4)};  // on the disc
  auto window = [&](Vec2 c) { return origin + c; };
  auto item = [&](Vec2 c, int i) { return window(c) + Vec2{50, 36 + 17.0 * i}; };
  std::vector<ReplayEvent> ev;
  auto pos = [](int frame, ReplayEvent::Type type, Vec2 p, int button = 0) {
    ReplayEvent e;
    e.frame = frame;
    e.type = type;
    e.has_pos = true;
    e.pos = p;
    e.button = button;
    return e;
  };
  ev.push_back(key_at(1, "1"));
  ev.push_back(key_at(3, "S"));
  int f = 5;
  auto right_click_then_item = [&](Vec2 c, int i) {
    ev.push_back(pos(f, ReplayEvent::Type::kMouseMove, window(c)));
    ev.push_back(pos(f + 1, ReplayEvent::Type::kMouseDown, window(c), 1));
    ev.push_back(pos(f + 2, ReplayEvent::Type::kMouseUp, window(c), 1));
    ev.push_back(pos(f + 5, ReplayEvent::Type::kMouseMove, item(c, i)));
    ev.push_back(pos(f + 6, ReplayEvent::Type::kMouseDown, item(c, i)));
    ev.push_back(pos(f + 7, ReplayEvent::Type::kMouseUp, item(c, i)));
    f += 10;
  };
  right_click_then_item(at, 0);  // Split the segment here
  ev.push_back(key_at(f, "Z", true));
  ReplayEvent redo = key_at(f + 2, "Z", true);
  redo.shift = true;
  ev.push_back(redo);
  f += 4;
  ev.push_back(key_at(f, "S", true));  // saved with the split
  f += 2;
  const std::string replay1 = write_events(dir_ / "split.json", ev);
  ASSERT_EQ(run_editor(replay1, "", "d.xml"), 0) << slurp((dir_ / "err.txt").string());
  Result<LoadedDocument> split = load_document((dir_ / "d.xml").string());
  ASSERT_TRUE(split.ok());
  ASSERT_EQ(split->document.paths[0].segment_count(), 5) << "the split (redone after its undo) was saved";
  // The joint the split made: the point nearest the click, now a joint of path 0.
  const Vec2 joint = split->document.paths[0].points[12];
  EXPECT_LT(distance(joint, at), 1.0);
  ev.clear();
  ev.push_back(key_at(1, "1"));
  ev.push_back(key_at(3, "S"));
  f = 5;
  right_click_then_item(joint, 1);  // Delete this joint
  ev.push_back(key_at(f, "S", true));
  ASSERT_EQ(run_editor(write_events(dir_ / "merge.json", ev), "", "d.xml"), 0) << slurp((dir_ / "err.txt").string());
  Result<LoadedDocument> merged = load_document((dir_ / "d.xml").string());
  ASSERT_TRUE(merged.ok());
  const Path& a = merged->document.paths[0];
  const Path& b = before->document.paths[0];
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_LT(distance(a.points[i], b.points[i]), 1e-4) << i;
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Replay events in window pixels, typed text and waits (the Trace panel's tests).
ReplayEvent in_window(int frame, ReplayEvent::Type type, Vec2 pos) {
  ReplayEvent e;
  e.frame = frame;
  e.type = type;
  e.has_pos = true;
  e.pos = pos;
  return e;
}
void click_window(std::vector<ReplayEvent>& ev, int frame, Vec2 pos) {
  ev.push_back(in_window(frame, ReplayEvent::Type::kMouseMove, pos));
  ev.push_back(in_window(frame + 1, ReplayEvent::Type::kMouseDown, pos));
  ev.push_back(in_window(frame + 2, ReplayEvent::Type::kMouseUp, pos));
}
ReplayEvent typed(int frame, const std::string& text) {
  ReplayEvent e;
  e.frame = frame;
  e.type = ReplayEvent::Type::kText;
  e.text = text;
  return e;
}
ReplayEvent wait_until_idle(int frame) {
  ReplayEvent e;
  e.frame = frame;
  e.type = ReplayEvent::Type::kWait;
  e.seconds = 120;
  return e;
}
// Ctrl+Shift+O, the prompt's path replaced by `path` (Ctrl+A, typed), Enter: frames f … f + 6.
void open_image(std::vector<ReplayEvent>& ev, int f, const std::string& path) {
  ReplayEvent open = key_at(f, "O", true);
  open.shift = true;
  ev.push_back(open);
  ev.push_back(key_at(f + 3, "A", true));
  ev.push_back(typed(f + 4, path));
  ev.push_back(key_at(f + 6, "Enter"));
}
// The Trace panel's widgets where it draws them (window pixels: the panel at (20, 30), the
// default font), and "Unsaved changes"' Discard button, the dialog centred in 1280 × 800 and as
// wide as its question (the longest line while the path is under ~40 characters).
const Vec2 kMaxSegmentsField{100, 106}, kTraceButton{49, 152}, kUseButton{143, 152}, kDiscardButton{487, 427};

std::vector<std::string> statuses_of(const std::string& stats_json) {
  std::vector<std::string> seen;
  const nlohmann::json j = nlohmann::json::parse(stats_json);
  for (const nlohmann::json& f : j["frames"])
    if (seen.empty() || seen.back() != f["status"].get<std::string>()) seen.push_back(f["status"].get<std::string>());
  return seen;
}
bool any_contains(const std::vector<std::string>& texts, const std::string& part) {
  return std::any_of(texts.begin(), texts.end(), [&](const std::string& t) { return t.find(part) != std::string::npos; });
}

// Issue 33 by replay: a handle (the document now has unsaved changes); File > Open image
// (Ctrl+Shift+O) on coffee.png, the segment budget typed (300), Trace, a wait until the worker is
// done, Use this document: "Unsaved changes" asks first, Discard; Ctrl+S asks for a name, the
// picture's with .xml, Enter saves it; Ctrl+Z brings back poivron and its file name, Ctrl+S
// saves p.xml. The saved trace is byte for byte `dcshape trace coffee.png --max-segments 300`'s
// (the same options and thread count), so it renders at the PSNR the command line reports.
TEST_F(EditorReplay, TraceAPictureUseItSaveItAndUndo) {
  fs::copy_file(std::string(DCSHAPE_DATA_DIR) + "/photos/coffee.png", dir_ / "coffee.png");
  std::vector<ReplayEvent> ev;
  click_window(ev, 1, {900, 600});  // a handle on poivron's canvas, beside the panel
  open_image(ev, 5, (dir_ / "coffee.png").string());
  click_window(ev, 14, kMaxSegmentsField);
  ev.push_back(key_at(18, "A", true));
  ev.push_back(typed(19, "300"));
  click_window(ev, 22, kTraceButton);
  ev.push_back(wait_until_idle(26));
  click_window(ev, 28, kUseButton);
  click_window(ev, 33, kDiscardButton);
  ev.push_back(key_at(38, "S", true));
  ev.push_back(key_at(41, "Enter"));
  ev.push_back(key_at(44, "Z", true));
  ev.push_back(key_at(47, "S", true));
  const std::string stats = (dir_ / "trace_stats.json").string();
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(std::system(editor_command(write_events(dir_ / "trace.json", ev, 1280, 800), (dir_ / "shot.png").string(),
                                       "p.xml", "--frame-stats '" + stats + "'")
                            .c_str()),
            0)
      << slurp((dir_ / "err.txt").string());
  std::printf("the trace replay: %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const std::vector<std::string> said = statuses_of(slurp(stats));
  EXPECT_TRUE(any_contains(said, "the trace of coffee.png is the document")) << ::testing::PrintToString(said);
  EXPECT_TRUE(any_contains(said, "saved " + (dir_ / "coffee.xml").string()));
  EXPECT_TRUE(any_contains(said, "saved " + (dir_ / "p.xml").string())) << "Ctrl+S after the undo did not save p.xml";

  Result<LoadedDocument> traced = load_document((dir_ / "coffee.xml").string());
  ASSERT_TRUE(traced.ok()) << traced.error().message;
  EXPECT_EQ(traced->document.width, 512);
  EXPECT_EQ(traced->document.height, 341);
  EXPECT_LE(traced->document.segment_count(), 300);
  const std::string cli = (dir_ / "cli.xml").string();
  const testing::CliRun r =
      testing::run_cli("trace '" + (dir_ / "coffee.png").string() + "' --max-segments 300 -o '" + cli + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp((dir_ / "coffee.xml").string()), slurp(cli)) << "the editor's trace differs from dcshape trace's";
  char psnr[32];
  std::snprintf(psnr, sizeof psnr, "PSNR %.2f dB", nlohmann::json::parse(r.out)["psnr"].get<double>());
  EXPECT_TRUE(any_contains(said, psnr)) << "the editor reported another PSNR than dcshape trace's " << psnr;

  // The undo: poivron again, saved under its own name (the traced document had none).
  Result<LoadedDocument> back = load_document((dir_ / "p.xml").string());
  Result<LoadedDocument> original = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  ASSERT_TRUE(back.ok() && original.ok());
  EXPECT_EQ(back->document, original->document);
  EXPECT_NE(slurp((dir_ / "p.xml").string()).find("dcshape_junctions"), std::string::npos) << "p.xml was not written";
}

// `--trace coffee.png` opens the panel; Trace, then Escape at once: cancelled, said so, nothing
// changed. Open image on a document: the picture reader's message. File > Open (what a drop
// does) on a PNG without an extension: told by its signature, it goes to the panel, the
// document stays. `--trace` on a document: the editor exits with the reader's message.
TEST_F(EditorReplay, TraceCancelsWithEscapeAndOpenImageRefusesANonPicture) {
  fs::copy_file(std::string(DCSHAPE_DATA_DIR) + "/photos/coffee.png", dir_ / "coffee.png");
  fs::copy_file(std::string(DCSHAPE_DATA_DIR) + "/photos/coffee.png", dir_ / "picture");
  std::vector<ReplayEvent> ev;
  click_window(ev, 2, kTraceButton);
  ev.push_back(key_at(6, "Escape"));
  ev.push_back(wait_until_idle(7));
  open_image(ev, 9, (dir_ / "p.xml").string());
  ev.push_back(key_at(18, "O", true));  // File > Open..., the path replaced as in open_image
  ev.push_back(key_at(21, "A", true));
  ev.push_back(typed(22, (dir_ / "picture").string()));
  ev.push_back(key_at(24, "Enter"));
  ev.push_back(in_window(28, ReplayEvent::Type::kMouseMove, {900, 700}));
  const std::string stats = (dir_ / "cancel_stats.json").string();
  const std::string before = slurp((dir_ / "p.xml").string());
  ASSERT_EQ(std::system(editor_command(write_events(dir_ / "cancel.json", ev, 1280, 800), (dir_ / "shot.png").string(),
                                       "p.xml", "--trace '" + (dir_ / "coffee.png").string() + "' --frame-stats '" + stats + "'")
                            .c_str()),
            0)
      << slurp((dir_ / "err.txt").string());
  const std::vector<std::string> said = statuses_of(slurp(stats));
  EXPECT_TRUE(any_contains(said, "trace of coffee.png cancelled"));
  EXPECT_FALSE(any_contains(said, "traced coffee.png"));
  EXPECT_TRUE(any_contains(said, (dir_ / "p.xml").string() + ": the file is not a PNG or JPEG picture"));
  EXPECT_TRUE(any_contains(said, "opened the picture " + (dir_ / "picture").string())) << ::testing::PrintToString(said);
  EXPECT_FALSE(any_contains(said, "opened " + (dir_ / "picture").string()));  // not as a document
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), before);

  // A --trace that is not a picture is refused before any window opens: no display needed.
  const int st = std::system(("ASAN_OPTIONS=detect_leaks=0 DISPLAY= '" + std::string(DCSHAPE_EDITOR_PATH) + "' '" +
                              (dir_ / "p.xml").string() + "' --trace '" + (dir_ / "l.xml").string() + "' 2>'" +
                              (dir_ / "err.txt").string() + "'").c_str());
  EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 1) << slurp((dir_ / "err.txt").string());
  EXPECT_NE(slurp((dir_ / "err.txt").string()).find("l.xml: the file is not a PNG or JPEG picture"), std::string::npos)
      << slurp((dir_ / "err.txt").string());
}

}  // namespace
}  // namespace dcshape
