// The editor under xvfb-run, driven by replay files: the file it saves equals what the
// command-line tools write for the same edits, and the screenshot shows the same image as the
// command-line render. Skipped where the editor was not built or xvfb-run is missing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/run_cli.h"
#include "dcshape/edit/recovery.h"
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

  // The screenshot at 100 %, overlays off: the canvas is the command-line render.
  testing::CliRun r = testing::run_cli("render '" + cli + "' -o '" + (dir_ / "cli.png").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  Result<Image8> s = read_png(shot), c = read_png((dir_ / "cli.png").string());
  ASSERT_TRUE(s.ok() && c.ok());
  ASSERT_EQ(s->width, 1000);
  ASSERT_EQ(s->height, 700);
  const int ox = (1000 - 512) / 2, oy = (700 - 512) / 2;
  double se = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      for (int k = 0; k < 3; ++k) {
        const double a = s->data[(std::size_t(y + oy) * s->width + (x + ox)) * s->channels + k];
        const double b = c->data[(std::size_t(y) * c->width + x) * c->channels + k];
        se += (a - b) * (a - b);
      }
  const double mse = se / (512.0 * 512 * 3);
  const double psnr = mse == 0 ? 99 : 10 * std::log10(255.0 * 255.0 / mse);
  std::printf("editor screenshot vs dcshape render: PSNR %.1f dB\n", psnr);
  EXPECT_GT(psnr, 40.0);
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

}  // namespace
}  // namespace dcshape
