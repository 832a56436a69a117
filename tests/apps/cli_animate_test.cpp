// dcshape animate end to end: frames split over runs are the bytes of one run, a frame at a
// key's time is `dcshape deform` with that key's pose, bad input writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_cli.h"
#include "common/video_read.h"
#include "dcshape/render/image.h"

namespace {

namespace fs = std::filesystem;
using dcshape::testing::CliRun;
using dcshape::testing::run_cli;

const std::string kExamples = std::string(DCSHAPE_DATA_DIR) + "/examples";
const std::string kAnimPoivron = "'" + kExamples + "/poivron.xml' --animation '" + kExamples + "/animations/poivron.json'";

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class CliAnimate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dcshape_animate_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// Frames 20–30 in one run, and in two (20–25, 26–30: the second starts inside a group of 24
// and renders its first frames without writing them): the same bytes.
TEST_F(CliAnimate, PiecesAreTheBytesOfOneRun) {
  const CliRun whole = run_cli("animate " + kAnimPoivron + " -o '" + at("whole") + "' --frames 20-30 --scale 0.5 --no-cache --json");
  ASSERT_EQ(whole.status, 0) << whole.err;
  const nlohmann::json j = nlohmann::json::parse(whole.out);
  EXPECT_EQ(j["frames"], 11);
  EXPECT_EQ(j["animation_frames"], 97);  // 4 s at 24 fps, both ends
  EXPECT_EQ(j["width"], 256);
  for (const char* range : {"20-25", "26-30"}) {
    const CliRun part = run_cli("animate " + kAnimPoivron + " -o '" + at("parts/%03d.png") + "' --frames " + range +
                                " --scale 0.5 --no-cache");
    ASSERT_EQ(part.status, 0) << part.err;
  }
  for (int f = 20; f <= 30; ++f) {
    char a[16], b[16];
    std::snprintf(a, sizeof a, "%04d.png", f);
    std::snprintf(b, sizeof b, "%03d.png", f);
    const std::string x = read_bytes(dir_ / "whole" / a), y = read_bytes(dir_ / "parts" / b);
    ASSERT_FALSE(x.empty()) << a;
    EXPECT_EQ(x, y) << "frame " << f;
  }
  EXPECT_FALSE(fs::exists(dir_ / "whole" / "0019.png"));
}

// Frame 24 is at t = 1 s, the second key: its document is what `dcshape deform` writes for the
// rig at that key's pose.
TEST_F(CliAnimate, AFrameAtAKeyIsDeformWithThatPose) {
  const CliRun r = run_cli("animate " + kAnimPoivron + " -o '" + at("png") + "' --xml '" + at("xml/%04d.xml") +
                           "' --frames 24-24 --scale 0.25 --no-cache");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json anim = nlohmann::json::parse(read_bytes(kExamples + "/animations/poivron.json"));
  nlohmann::json rig = nlohmann::json::parse(read_bytes(kExamples + "/rigs/poivron_points.json"));
  const nlohmann::json& key = anim["keys"][1];
  ASSERT_EQ(key["time"], 1);
  for (std::size_t i = 0; i < rig["handles"].size(); ++i) {
    rig["handles"][i]["translate"] = key["handles"][i]["translate"];
    rig["handles"][i]["rotate"] = key["handles"][i]["rotate"];
    rig["handles"][i]["scale"] = key["handles"][i]["scale"];
  }
  std::ofstream(at("pose.json")) << rig.dump();
  const CliRun d = run_cli("deform '" + kExamples + "/poivron.xml' --rig '" + at("pose.json") + "' -o '" + at("deform.xml") +
                           "' --no-cache --repeat 1");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(read_bytes(at("xml/0024.xml")), read_bytes(at("deform.xml")));
}

TEST_F(CliAnimate, BadInputIsRefusedAndWritesNothing) {
  CliRun r = run_cli("animate " + kAnimPoivron + " -o '" + at("out") + "' --frames 90-200");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames: '90-200': the animation has 97 frames, 0-96"), std::string::npos) << r.err;
  r = run_cli("animate " + kAnimPoivron + " -o '" + at("out.avi") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(".avi output is not supported"), std::string::npos) << r.err;
  r = run_cli("animate " + kAnimPoivron + " -o '" + at("out.png") + "' --frames 3-1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames: '3-1' is not A-B"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("out.png")));
  std::ofstream(at("bad.json")) << R"({"version": 1, "document": "p.xml", "rig": {"version": 1, "handles": [{"rest": [1, 1]}]},
    "keys": [{"time": 0, "handles": [{"scale": -1}]}]})";
  r = run_cli("animate '" + kExamples + "/poivron.xml' --animation '" + at("bad.json") + "' -o '" + at("out") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.json: keys[0].handles[0].scale: must be > 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("out")));
}

// OUT.png: one animated PNG of the frames; a PNG reader sees its first frame, which is the
// first numbered frame's pixels, and it announces every frame.
TEST_F(CliAnimate, AnAnimatedPngHoldsTheFrames) {
  CliRun r = run_cli("animate " + kAnimPoivron + " -o '" + at("movie.png") + "' --frames 0-5 --scale 0.25 --no-cache --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["format"], "apng");
  r = run_cli("animate " + kAnimPoivron + " -o '" + at("frames") + "' --frames 0-5 --scale 0.25 --no-cache");
  ASSERT_EQ(r.status, 0) << r.err;
  dcshape::Result<dcshape::Image8> first = dcshape::read_png(at("movie.png")), png = dcshape::read_png(at("frames/0000.png"));
  ASSERT_TRUE(first.ok() && png.ok());
  EXPECT_EQ(first->data, png->data);
  const std::string bytes = read_bytes(at("movie.png"));
  const std::size_t actl = bytes.find("acTL");
  ASSERT_NE(actl, std::string::npos);
  EXPECT_EQ(std::uint8_t(bytes[actl + 7]), 6);  // num_frames, big-endian
  std::size_t fctl = 0;
  for (std::size_t at = bytes.find("fcTL"); at != std::string::npos; at = bytes.find("fcTL", at + 4)) ++fctl;
  EXPECT_EQ(fctl, 6u);
}

// OUT.mp4: an H.264 video of the frames; decoded (libavformat), it has as many frames of the
// same size, and its first frame is the first PNG frame within codec error (PSNR ≥ 35 dB).
TEST_F(CliAnimate, AVideoDecodesToTheFrames) {
  CliRun r = run_cli("animate " + kAnimPoivron + " -o '" + at("movie.mp4") + "' --frames 0-11 --scale 0.25 --no-cache --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["format"], "mp4");
  r = run_cli("animate " + kAnimPoivron + " -o '" + at("frames") + "' --frames 0-11 --scale 0.25 --no-cache");
  ASSERT_EQ(r.status, 0) << r.err;
  const dcshape::testing::DecodedVideo v = dcshape::testing::decode_video(at("movie.mp4"));
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.frames.size(), 12u);
  EXPECT_EQ(v.width, 128);
  EXPECT_EQ(v.height, 128);
  EXPECT_NEAR(v.fps, 24.0, 1e-6);
  dcshape::Result<dcshape::Image8> png = dcshape::read_png(at("frames/0000.png"));
  ASSERT_TRUE(png.ok());
  ASSERT_FALSE(v.frames.empty());
  const double psnr = dcshape::testing::psnr_rgb(v.frames[0].data(), v.width, png->data.data(), png->width, 128, 128);
  std::printf("poivron 128², H.264: first frame %.1f dB PSNR against the PNG\n", psnr);
  EXPECT_GE(psnr, 35.0);
}

}  // namespace
