// dcshape new and dcshape apply end to end: the bundled draw.json on a new document renders its
// shapes' colours on the right sides; the command's file equals the library's calls; a bad op
// is refused naming it, and nothing is written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_cli.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/formats/ops_json.h"
#include "dcshape/render/image.h"

namespace {

namespace fs = std::filesystem;
using dcshape::testing::CliRun;
using dcshape::testing::run_cli;

const std::string kDraw = std::string(DCSHAPE_DATA_DIR) + "/examples/ops/draw.json";

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class CliAuthor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dcshape_author_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CliAuthor, DrawOnANewDocumentRendersEachSidesColour) {
  CliRun r = run_cli("new --width 512 --height 512 -o '" + at("new.xml") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli("apply '" + at("new.xml") + "' --ops '" + kDraw + "' -o '" + at("drawn.xml") + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["paths"], 4);
  EXPECT_EQ(j["applied"], 9);
  EXPECT_EQ(j["results"][7]["op"], "duplicate");
  EXPECT_EQ(j["results"][7]["index"], 3);

  // The command's file is what the library's calls make of the same document.
  dcshape::Result<dcshape::LoadedDocument> fresh = dcshape::load_document(at("new.xml"));
  ASSERT_TRUE(fresh.ok());
  dcshape::Document doc = fresh->document;
  dcshape::Result<std::vector<dcshape::AuthoringOp>> ops = dcshape::read_ops(kDraw);
  ASSERT_TRUE(ops.ok()) << ops.error().message;
  ASSERT_TRUE(dcshape::apply_ops(doc, *ops, "draw.json").ok());
  ASSERT_TRUE(dcshape::save_document(doc, at("library.xml")));
  EXPECT_EQ(file_bytes(at("drawn.xml")), file_bytes(at("library.xml")));
  // Read back, the file is the document the ops made: paths, stops, junctions.
  dcshape::Result<dcshape::LoadedDocument> back = dcshape::load_document(at("drawn.xml"));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->document.paths, doc.paths);
  EXPECT_EQ(back->document.junctions, doc.junctions);

  // Rendered: inside the disc its inside colour (#f04a1c), outside it the pale blue (#bcd8ee),
  // inside the recoloured drop its purple (#9b3cff), each within 2/255.
  r = run_cli("render '" + at("drawn.xml") + "' -o '" + at("drawn.png") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  dcshape::Result<dcshape::Image8> png = dcshape::read_png(at("drawn.png"));
  ASSERT_TRUE(png.ok());
  auto expect_pixel = [&](int x, int y, int red, int green, int blue) {
    const std::uint8_t* p = &png->data[(std::size_t(y) * png->width + x) * png->channels];
    EXPECT_NEAR(p[0], red, 2) << x << "," << y;
    EXPECT_NEAR(p[1], green, 2) << x << "," << y;
    EXPECT_NEAR(p[2], blue, 2) << x << "," << y;
  };
  expect_pixel(190, 210, 0xf0, 0x4a, 0x1c);  // the disc's centre
  expect_pixel(190, 60, 0xbc, 0xd8, 0xee);   // between the disc and the top, outside every shape
  expect_pixel(395, 310, 0x9b, 0x3c, 0xff);  // inside the duplicated drop
  expect_pixel(395, 160, 0xff, 0xd2, 0x3c);  // inside the first drop (yellow)
}

TEST_F(CliAuthor, BadOpsAreRefusedNamingTheOpAndWriteNothing) {
  ASSERT_EQ(run_cli("new --width 100 --height 80 -o '" + at("new.xml") + "'").status, 0);
  std::ofstream(at("bad.json")) << R"({"version": 1, "ops": [
    {"op": "add_path", "points": [[0, 0], [10, 0], [20, 0], [30, 0]], "left": "#ff0000", "right": "#00ff00"},
    {"op": "split", "path": 0, "segment": 4}]})";
  CliRun r = run_cli("apply '" + at("new.xml") + "' --ops '" + at("bad.json") + "' -o '" + at("out.xml") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.json: ops[1] (split): split: path 0 has no segment 4"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("out.xml")));
  std::ofstream(at("typo.json")) << R"({"version": 1, "ops": [{"op": "add_pth", "points": []}]})";
  r = run_cli("apply '" + at("new.xml") + "' --ops '" + at("typo.json") + "' -o '" + at("out.xml") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("typo.json: ops[0] (add_pth).op: unknown op 'add_pth'"), std::string::npos) << r.err;
  std::ofstream(at("colour.json")) << R"({"version": 1, "ops": [
    {"op": "add_path", "points": [[0, 0], [10, 0], [20, 0], [30, 0]], "left": [300, 0, 0], "right": "#00ff00"}]})";
  r = run_cli("apply '" + at("new.xml") + "' --ops '" + at("colour.json") + "' -o '" + at("out.xml") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("colour.json: ops[0] (add_path).left: a channel outside [0, 255]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(at("out.xml")));
  r = run_cli("new --width 0 -o '" + at("zero.xml") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(fs::exists(at("zero.xml")));
}

}  // namespace
