// The command-line tool end to end: exit statuses, JSON output, files written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_cli.h"
#include "dcshape/render/image.h"

namespace {

using dcshape::testing::CliRun;
using dcshape::testing::run_cli;

const std::string kPoivron = std::string("'") + DCSHAPE_DATA_DIR + "/examples/poivron.xml'";

TEST(Cli, InfoJsonOnPoivron) {
  const CliRun r = run_cli("info " + kPoivron + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["paths"], 38);
  EXPECT_EQ(j["segments"], 109);
  EXPECT_EQ(j["width"], 512);
  EXPECT_EQ(j["height"], 512);
  for (const char* key : {"closed_paths", "junctions", "smooth_junctions", "corner_junctions"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(Cli, InfoHumanReadable) {
  const CliRun r = run_cli("info " + kPoivron);
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("109"), std::string::npos);
}

TEST(Cli, MissingFileFailsWithItsName) {
  const CliRun r = run_cli("info /nonexistent/x.xml");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent/x.xml"), std::string::npos) << r.err;
}

TEST(Cli, UsageErrorsExitWith2) {
  EXPECT_EQ(run_cli("info").status, 2);
  EXPECT_EQ(run_cli("frobnicate").status, 2);
  EXPECT_EQ(run_cli("render " + kPoivron + " -o x.png --scale 2 --width 10").status, 2);
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* c : {"", "info ", "convert ", "render "}) {
    const CliRun r = run_cli(std::string(c) + "--help");
    EXPECT_EQ(r.status, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
}

TEST(Cli, ConvertRoundTripsAndRenderWritesAPng) {
  const auto dir = std::filesystem::temp_directory_path() / ("dcshape_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string xml = (dir / "p.xml").string(), png = (dir / "p.png").string();
  CliRun r = run_cli("convert " + kPoivron + " -o '" + xml + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["segments"], 109);
  r = run_cli("info '" + xml + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["segments"], 109);
  r = run_cli("render '" + xml + "' -o '" + png + "' --width 128 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 128);
  EXPECT_EQ(j["height"], 128);
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  std::filesystem::remove_all(dir);
}

TEST(Cli, FailedRenderLeavesTheOldFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("dcshape_cli_old_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "keep.png").string();
  { std::ofstream(png) << "old contents"; }
  // A broken input fails before anything is written.
  const std::string bad = (dir / "bad.xml").string();
  { std::ofstream(bad) << "<!DOCTYPE CurveSetXML>\n<curve_set image_width=\"10\""; }
  const CliRun r = run_cli("render '" + bad + "' -o '" + png + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.xml"), std::string::npos) << r.err;
  std::ifstream in(png);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "old contents");
  std::filesystem::remove_all(dir);
}

TEST(Cli, LimitsSayHowToRaiseThemAndCanBeRaised) {
  const auto dir = std::filesystem::temp_directory_path() / ("dcshape_cli_limits_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string wide = (dir / "wide.xml").string(), zero = (dir / "zero.xml").string();
  {
    std::string t = text;
    t.replace(t.find("image_width=\"512\""), 17, "image_width=\"40000\"");
    std::ofstream(wide) << t;
    t = text;
    t.replace(t.find("image_width=\"512\""), 17, "image_width=\"0\"");
    std::ofstream(zero) << t;
  }
  CliRun r = run_cli("info '" + wide + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("limit of 32768 px"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-canvas-side"), std::string::npos) << r.err;
  // Raised (before or after the command's name): the file reads.
  r = run_cli("--max-canvas-side 50000 info '" + wide + "' --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["width"], 40000);
  r = run_cli("info '" + wide + "' --max-canvas-side 50000");
  EXPECT_EQ(r.status, 0) << r.err;
  r = run_cli("info '" + zero + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("must be positive"), std::string::npos) << r.err;
  // The render size has its own guard and flag.
  const std::string png = (dir / "big.png").string();
  r = run_cli("render " + kPoivron + " -o '" + png + "' --scale 100");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--max-pixels"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(png));
  r = run_cli("render " + kPoivron + " -o '" + png + "' --scale 0.25 --max-pixels 1000");
  EXPECT_EQ(r.status, 1);
  r = run_cli("render " + kPoivron + " -o '" + png + "' --scale 0.25 --max-pixels 20000");
  EXPECT_EQ(r.status, 0) << r.err;
  std::filesystem::remove_all(dir);
}

// --window renders a part of the canvas at --scale: equal (±1 at 8 bits) to that part of the
// whole render; --tiles K/N writes parts that `dcshape assemble` joins into the tiled image;
// bad windows and shares are refused with the flag named and nothing written.
TEST(Cli, WindowTilesAndAssemble) {
  const auto dir = std::filesystem::temp_directory_path() / ("dcshape_cli_win_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string whole = (dir / "whole.png").string(), part = (dir / "part.png").string();
  CliRun r = run_cli("render " + kPoivron + " -o '" + whole + "' --scale 2");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli("render " + kPoivron + " -o '" + part + "' --scale 2 --window 100,150,200,120 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"].get<int>() > 0, true);
  dcshape::Result<dcshape::Image8> a = dcshape::read_png(whole), b = dcshape::read_png(part);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(b->width, 400);
  ASSERT_EQ(b->height, 240);
  int worst = 0;
  for (int y = 0; y < b->height; ++y)
    for (int x = 0; x < b->width * 3; ++x)
      worst = std::max(worst, std::abs(int(b->data[std::size_t(y) * b->width * 3 + x]) -
                                       int(a->data[std::size_t(y + 300) * a->width * 3 + 600 + x])));
  EXPECT_LE(worst, 1);
  // Parts of a tiled render (tiles of 256 px: 4 bands), in two shares, then assembled.
  const std::string tiled = (dir / "tiled.png").string(), p1 = (dir / "p1.png").string(),
                    p2 = (dir / "p2.png").string(), joined = (dir / "joined.png").string();
  r = run_cli("render " + kPoivron + " -o '" + tiled + "' --scale 2 --tile 256 --tile-above 1000");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(run_cli("render " + kPoivron + " -o '" + p2 + "' --scale 2 --tile 256 --tiles 2/2").status, 0);
  ASSERT_EQ(run_cli("render " + kPoivron + " -o '" + p1 + "' --scale 2 --tile 256 --tiles 1/2").status, 0);
  r = run_cli("assemble '" + p2 + "' '" + p1 + "' -o '" + joined + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  dcshape::Result<dcshape::Image8> t = dcshape::read_png(tiled), s = dcshape::read_png(joined);
  ASSERT_TRUE(t.ok() && s.ok());
  EXPECT_EQ(t->data, s->data);
  worst = 0;
  for (std::size_t i = 0; i < t->data.size(); ++i) worst = std::max(worst, std::abs(int(t->data[i]) - int(a->data[i])));
  EXPECT_LE(worst, 1);
  // Refusals.
  const std::string none = (dir / "none.png").string();
  r = run_cli("render " + kPoivron + " -o '" + none + "' --window 400,400,200,200");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("inside the 512 × 512 canvas"), std::string::npos) << r.err;
  r = run_cli("render " + kPoivron + " -o '" + none + "' --window 1,2,x");
  EXPECT_EQ(r.status, 1);
  r = run_cli("render " + kPoivron + " -o '" + none + "' --tiles 3/2");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--tiles"), std::string::npos) << r.err;
  r = run_cli("assemble '" + p1 + "' -o '" + none + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("in no part"), std::string::npos) << r.err;
  r = run_cli("assemble '" + whole + "' -o '" + none + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(whole), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(none));
  std::filesystem::remove_all(dir);
}

}  // namespace
