// The editor under xvfb-run, driven by replay files: the file it saves equals what the
// command-line tools write for the same edits, and the screenshot shows the same image as the
// command-line render. Skipped where the editor was not built or xvfb-run is missing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/run_cli.h"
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
#endif
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  int run_editor(const std::string& replay, const std::string& shot) {
#ifdef DCSHAPE_EDITOR_PATH
    // Mesa and X11 keep allocations until exit: LeakSanitizer would report them in the ASan build.
    const std::string cmd = "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 1280x1024x24' '" + std::string(DCSHAPE_EDITOR_PATH) + "' '" +
                            (dir_ / "p.xml").string() + "' --replay '" + std::string(DCSHAPE_TEST_REPLAYS) + "/" + replay +
                            "' --screenshot '" + shot + "' 2>'" + (dir_ / "err.txt").string() + "'";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
#else
    return -1;
#endif
  }
  fs::path dir_;
};

TEST_F(EditorReplay, HandlesBindDragSaveMatchTheCommandLine) {
  const std::string shot = (dir_ / "shot.png").string();
  ASSERT_EQ(run_editor("handles_drag_save.json", shot), 0) << slurp((dir_ / "err.txt").string());
  // The same three handles and drag through `dcshape deform`.
  std::ofstream(dir_ / "rig.json")
      << R"({"version": 1, "handles": [{"rest": [150, 150]}, {"rest": [360, 370]}, {"rest": [360, 150], "translate": [40, -20]}]})";
  const std::string cli = (dir_ / "cli.xml").string();
  testing::CliRun r = testing::run_cli("deform '" + std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml' --rig '" +
                                       (dir_ / "rig.json").string() + "' -o '" + cli + "' --no-cache --repeat 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp((dir_ / "p.xml").string()), slurp(cli)) << "the editor's save differs from dcshape deform";

  // The screenshot at 100 %, overlays off: the canvas is the command-line render.
  r = testing::run_cli("render '" + cli + "' -o '" + (dir_ / "cli.png").string() + "'");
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

}  // namespace
}  // namespace dcshape
