// dcshape trace: what it writes (every format by extension, the render with --png), its --json
// report, and its refusals (exit 1 for bad input, 2 for bad options, nothing written either way).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_cli.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/render/image.h"

namespace {

namespace fs = std::filesystem;
using dcshape::testing::CliRun;
using dcshape::testing::run_cli;

std::string traced_quoted(const fs::path& p) { return "'" + p.string() + "'"; }

struct TraceScratch {
  TraceScratch() {
    path = fs::temp_directory_path() / ("dcshape-trace-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TraceScratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::size_t files() const { return std::size_t(std::distance(fs::directory_iterator(path), fs::directory_iterator())); }
  fs::path path;
};

const std::string kCoffee = std::string(DCSHAPE_DATA_DIR) + "/photos/coffee.png";

TEST(CliTrace, WritesTheDocumentItsRenderAndAReport) {
  TraceScratch s;
  const fs::path out = s.path / "coffee.xml", png = s.path / "coffee.png";
  const CliRun r = run_cli("trace " + traced_quoted(kCoffee) + " -o " + traced_quoted(out) + " --png " +
                           traced_quoted(png) + " --max-segments 300 --threads 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"input", "output", "png", "input_format", "bit_depth", "colour_type", "width", "height",
                          "detail", "max_segments", "blur", "paths", "segments", "closed_paths", "junctions",
                          "color_stops", "blur_stops", "edge_pixels", "chains", "chains_kept", "fit_iterations",
                          "psnr", "ssim", "times_ms", "total_ms"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["input_format"], "PNG");
  EXPECT_EQ(j["width"], 512);
  EXPECT_EQ(j["height"], 341);
  EXPECT_EQ(j["detail"], 1.0);  // unset under a budget
  EXPECT_LE(j["segments"].get<int>(), 300);
  EXPECT_GT(j["segments"].get<int>(), 250);
  EXPECT_GT(j["psnr"].get<double>(), 24.0);
  for (const char* stage : {"edges", "chains", "curves", "blur", "colours", "score"}) EXPECT_TRUE(j["times_ms"].contains(stage));

  // The document reads back with the report's figures, and the PNG is its render.
  dcshape::Result<dcshape::LoadedDocument> doc = dcshape::load_document(out.string());
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  EXPECT_EQ(doc->document.segment_count(), j["segments"].get<int>());
  EXPECT_EQ(int(doc->document.paths.size()), j["paths"].get<int>());
  EXPECT_EQ(doc->document.width, 512);
  const fs::path rendered = s.path / "rendered.png";
  ASSERT_EQ(run_cli("render " + traced_quoted(out) + " -o " + traced_quoted(rendered)).status, 0);
  dcshape::Result<dcshape::Image8> a = dcshape::read_png(png.string()), b = dcshape::read_png(rendered.string());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->data, b->data);
}

TEST(CliTrace, WritesEveryFormatByItsExtensionAndSaysWhatIsLost) {
  TraceScratch s;
  // A small picture (poivron rendered at a quarter of its size, 128²): three traces in a second.
  const fs::path small = s.path / "small.png";
  ASSERT_EQ(run_cli("render '" + std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml' --scale 0.25 -o " + traced_quoted(small)).status, 0);
  for (const char* name : {"a.dvg", "a.mvg", "a.dcxml"}) {
    const CliRun r = run_cli("trace " + traced_quoted(small) + " -o " + traced_quoted(s.path / name));
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    dcshape::Result<dcshape::LoadedDocument> doc = dcshape::load_document((s.path / name).string());
    ASSERT_TRUE(doc.ok()) << name;
    EXPECT_GT(doc->document.paths.size(), 5u) << name;
    if (std::string(name) == "a.mvg") EXPECT_NE(r.err.find("mvg has no blur"), std::string::npos) << r.err;
  }
}

// A flat picture is its colour, with no curves, in the file.
TEST(CliTrace, AFlatPictureIsItsBackground) {
  TraceScratch s;
  dcshape::Image8 flat{20, 10, 3, std::vector<std::uint8_t>(600)};
  for (std::size_t i = 0; i < 600; i += 3) flat.data[i] = 10, flat.data[i + 1] = 200, flat.data[i + 2] = 90;
  ASSERT_TRUE(dcshape::write_png(flat, (s.path / "flat.png").string()).ok());
  const CliRun r = run_cli("trace " + traced_quoted(s.path / "flat.png") + " -o " + traced_quoted(s.path / "flat.xml") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["paths"], 0);
  EXPECT_EQ(nlohmann::json::parse(r.out)["psnr"], "inf");
  std::ifstream in(s.path / "flat.xml");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("dcshape_background=\"#0ac85a\""), std::string::npos) << text;
}

// Refused: exit 1 with the file and the problem named, nothing written, not even the render.
TEST(CliTrace, BadPicturesAreRefusedAndNothingIsWritten) {
  TraceScratch s;
  { std::ofstream(s.path / "notes.png") << "not a picture"; }
  dcshape::Image8 one{1, 1, 3, {1, 2, 3}};
  ASSERT_TRUE(dcshape::write_png(one, (s.path / "one.png").string()).ok());
  {
    // A PNG cut in the middle of its pixels.
    std::ifstream in(kCoffee, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(s.path / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const std::size_t before = s.files();
  struct Case {
    std::string args, message;
  };
  const std::string out = " -o " + traced_quoted(s.path / "out.xml") + " --png " + traced_quoted(s.path / "out.png");
  for (const Case& c : std::vector<Case>{
           {traced_quoted(s.path / "notes.png") + out, "not a PNG or JPEG"},
           {traced_quoted(s.path / "missing.jpg") + out, "missing.jpg"},
           {traced_quoted(s.path / "one.png") + out, "too small"},
           {traced_quoted(s.path / "cut.png") + out, "cut.png"},
           {traced_quoted(kCoffee) + out + " --max-pixels 1000", "more than the limit"},
           {traced_quoted(kCoffee) + " -o " + traced_quoted(s.path / "out.png"), "names a picture"},
           {traced_quoted(kCoffee) + " -o " + traced_quoted(s.path / "out.xml") + " --png " + traced_quoted(s.path / "out.jpg"), "PNG"},
           {traced_quoted(kCoffee) + " -o " + traced_quoted(s.path / "no" / "out.xml"), "does not exist"},
           {traced_quoted(kCoffee) + out + " --background red", "#rrggbb"},
           {traced_quoted(kCoffee) + out + " --max-segments 0", "at least 1 segment"},
           {traced_quoted(kCoffee) + out + " --max-segments -3", "at least 1 segment"},
       }) {
    const CliRun r = run_cli("trace " + c.args);
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(s.files(), before) << c.args;
  }
  for (const std::string& usage : {std::string(" --detail 2"), std::string(" --max-segments x"), std::string(" --threads x")}) {
    const CliRun r = run_cli("trace " + traced_quoted(kCoffee) + out + usage);
    EXPECT_EQ(r.status, 2) << usage << "\n" << r.err;
    EXPECT_EQ(s.files(), before) << usage;
  }
}

}  // namespace
