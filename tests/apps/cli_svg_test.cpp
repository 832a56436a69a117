// dcshape render FILE -o OUT.svg, checked in a real browser: headless Chromium (Debian's
// chromium, which scripts/install-deps.sh installs) screenshots the SVG at its own size. With the
// curves hidden the screenshot is `dcshape render`'s PNG within 2/255; with them shown, every
// pixel that differs lies near a curve, which checks the SVG's coordinates.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/run_cli.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/render/image.h"

namespace {

namespace fs = std::filesystem;
using dcshape::testing::CliRun;
using dcshape::testing::run_cli;

class CliSvg : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dcshape_svg_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }

  // Chromium's screenshot of `svg` in a w × h window at device scale 1.
  dcshape::Image8 screenshot(const std::string& svg, int w, int h) {
    const std::string shot = svg + ".shot.png";
    const std::string cmd = "timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                            "--no-first-run --force-device-scale-factor=1 --user-data-dir='" +
                            at("chromium-profile") + "' --window-size=" + std::to_string(w) + "," +
                            std::to_string(h) + " --screenshot='" + shot + "' 'file://" + svg +
                            "' >'" + at("chromium.log") + "' 2>&1";
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(status, 0) << "chromium failed (is Debian's chromium installed? scripts/install-deps.sh installs it): "
                         << cmd;
    dcshape::Result<dcshape::Image8> img = dcshape::read_png(shot);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().message);
    return img.ok() ? *img : dcshape::Image8{};
  }
  fs::path dir_;
};

int max_channel_difference(const dcshape::Image8& a, const dcshape::Image8& b, int x, int y) {
  int m = 0;
  for (int k = 0; k < 3; ++k)
    m = std::max(m, std::abs(int(a.data[(std::size_t(y) * a.width + x) * 3 + k]) -
                             int(b.data[(std::size_t(y) * b.width + x) * 3 + k])));
  return m;
}

TEST_F(CliSvg, ChromiumShowsTheRenderUnderCurvesWhereThePathsAre) {
  const std::string file = std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml";
  CliRun r = run_cli("render '" + file + "' -o '" + at("p.png") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli("render '" + file + "' -o '" + at("hidden.svg") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli("render '" + file + "' -o '" + at("shown.svg") + "' --svg-curves shown --svg-stroke black");
  ASSERT_EQ(r.status, 0) << r.err;

  dcshape::Result<dcshape::Image8> png = dcshape::read_png(at("p.png"));
  ASSERT_TRUE(png.ok());
  const int W = png->width, H = png->height;
  const dcshape::Image8 hidden = screenshot(at("hidden.svg"), W, H);
  ASSERT_EQ(hidden.width, W);
  ASSERT_EQ(hidden.height, H);
  int worst = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) worst = std::max(worst, max_channel_difference(hidden, *png, x, y));
  std::printf("SVG in Chromium vs dcshape render: largest difference %d/255 over %d x %d pixels\n", worst, W, H);
  EXPECT_LE(worst, 2);

  // Shown: the curves are drawn where the document's paths are: every changed pixel's centre
  // lies within 1.5 px of the path (a 1 px stroke, antialiased, touches pixels up to ~1.2 px away).
  dcshape::Result<dcshape::LoadedDocument> doc = dcshape::load_document(file);
  ASSERT_TRUE(doc.ok());
  std::vector<char> near(std::size_t(W) * H, 0);
  for (const dcshape::Path& p : doc->document.paths)
    for (int s = 0; s < p.segment_count(); ++s)
      for (const dcshape::Vec2& q : p.segment(s).sample(200))
        for (int y = int(std::floor(q.y - 1.5)); y <= int(std::ceil(q.y + 1.5)); ++y)
          for (int x = int(std::floor(q.x - 1.5)); x <= int(std::ceil(q.x + 1.5)); ++x)
            if (x >= 0 && y >= 0 && x < W && y < H && std::hypot(x + 0.5 - q.x, y + 0.5 - q.y) <= 1.5)
              near[std::size_t(y) * W + x] = 1;
  const dcshape::Image8 shown = screenshot(at("shown.svg"), W, H);
  ASSERT_EQ(shown.width, W);
  int drawn = 0, stray = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (max_channel_difference(shown, *png, x, y) > 2) (near[std::size_t(y) * W + x] ? drawn : stray) += 1;
  std::printf("curves shown: %d pixels drawn near the paths, %d elsewhere\n", drawn, stray);
  EXPECT_GT(drawn, 1000);
  EXPECT_EQ(stray, 0);
}

TEST_F(CliSvg, RefusesWhatAnSvgCannotHoldAndWritesNothing) {
  const std::string file = std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml";
  CliRun r = run_cli("render '" + file + "' -o '" + at("w.svg") + "' --window 0,0,10,10");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--window and --tiles write PNGs only"), std::string::npos) << r.err;
  r = run_cli("render '" + file + "' -o '" + at("s.svg") + "' --svg-stroke '\"/><script'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--svg-stroke"), std::string::npos) << r.err;
  r = run_cli("render '" + file + "' -o '" + at("big.svg") + "' --scale 2 --tile-above 100000");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("raise --tile-above"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("w.svg")));
  EXPECT_FALSE(fs::exists(at("s.svg")));
  EXPECT_FALSE(fs::exists(at("big.svg")));
}

}  // namespace
