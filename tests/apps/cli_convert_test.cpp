// dcshape convert between every pair of the formats it writes (CurveSetXML, .dvg, .mvg), from
// SceneXML and the foreign samples, its --json report, and its refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_cli.h"
#include "dcshape/formats/document_io.h"

namespace {

namespace fs = std::filesystem;
using dcshape::testing::CliRun;
using dcshape::testing::run_cli;

std::string convert_quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// A fresh folder for the files a test writes.
struct ConvertScratch {
  ConvertScratch() {
    path = fs::temp_directory_path() /
           ("dcshape-convert-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ConvertScratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

nlohmann::json convert_json(const fs::path& in, const fs::path& out) {
  const CliRun r =
      run_cli("convert " + convert_quoted(in) + " -o " + convert_quoted(out) + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  if (r.status != 0) return {};
  return nlohmann::json::parse(r.out);
}

TEST(CliConvert, EveryPairOfWrittenFormats) {
  ConvertScratch dir;
  const fs::path poivron = fs::path(DCSHAPE_DATA_DIR) / "examples" / "poivron.xml";
  const char* const exts[] = {"xml", "dvg", "mvg"};
  const char* const names[] = {"CurveSetXML", "dvg", "mvg"};
  // poivron.xml → each format, then each of those → each format: 38 paths, 109 segments all along.
  for (int a = 0; a < 3; ++a) {
    const fs::path first = dir.path / (std::string("first.") + exts[a]);
    const nlohmann::json j = convert_json(poivron, first);
    ASSERT_FALSE(j.is_null());
    EXPECT_EQ(j["input_format"], "CurveSetXML");
    EXPECT_EQ(j["output_format"], names[a]);
    EXPECT_EQ(j["paths"], 38);
    EXPECT_EQ(j["segments"], 109);
    for (const char* key : {"input", "output", "warnings", "lost"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["lost"].empty(), a == 0) << j["lost"].dump();
    for (int b = 0; b < 3; ++b) {
      const fs::path second = dir.path / (std::string("second_") + exts[a] + "." + exts[b]);
      const nlohmann::json k = convert_json(first, second);
      ASSERT_FALSE(k.is_null()) << exts[a] << " → " << exts[b];
      EXPECT_EQ(k["input_format"], names[a]);
      EXPECT_EQ(k["output_format"], names[b]);
      EXPECT_EQ(k["paths"], 38) << exts[a] << " → " << exts[b];
      EXPECT_EQ(k["segments"], 109) << exts[a] << " → " << exts[b];
      EXPECT_TRUE(k["warnings"].empty())
          << exts[a] << " → " << exts[b] << ": " << k["warnings"].dump();
      EXPECT_TRUE(fs::exists(second));
    }
  }
}

TEST(CliConvert, ForeignSamplesAndSceneXml) {
  ConvertScratch dir;
  const fs::path data(DCSHAPE_DATA_DIR);
  const nlohmann::json neko =
      convert_json(data / "formats" / "mvg" / "neko.mvg", dir.path / "neko.xml");
  EXPECT_EQ(neko["input_format"], "mvg");
  EXPECT_EQ(neko["paths"], 96);
  EXPECT_EQ(neko["warnings"].size(), 5u) << neko["warnings"].dump();
  const nlohmann::json dvg =
      convert_json(data / "formats" / "dvg" / "python_decimal_comma.dvg", dir.path / "p.mvg");
  EXPECT_EQ(dvg["input_format"], "dvg");
  EXPECT_EQ(dvg["output_format"], "mvg");
  EXPECT_EQ(dvg["paths"], 2);
  EXPECT_EQ(dvg["lost"][0], "mvg has no blur: the blur stops of 1 path are not written");
  // The rendered file: dcshape render reads .mvg like any other input.
  const CliRun r = run_cli("render " + convert_quoted(dir.path / "p.mvg") + " -o " +
                           convert_quoted(dir.path / "p.png"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.path / "p.png"));
}

TEST(CliConvert, ImageNamesAreRefusedAndOtherNamesAreCurveSetXml) {
  ConvertScratch dir;
  const fs::path poivron = fs::path(DCSHAPE_DATA_DIR) / "examples" / "poivron.xml";
  for (const char* out : {"out.svg", "out.PNG"}) {
    const CliRun r =
        run_cli("convert " + convert_quoted(poivron) + " -o " + convert_quoted(dir.path / out));
    EXPECT_EQ(r.status, 1) << out;
    EXPECT_NE(r.err.find("dcshape render FILE -o OUT"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path / out)) << out;
  }
  // Any other name is CurveSetXML, as convert always wrote.
  const nlohmann::json j = convert_json(poivron, dir.path / "out");
  EXPECT_EQ(j["output_format"], "CurveSetXML");
  dcshape::Result<dcshape::LoadedDocument> back = dcshape::load_document((dir.path / "out").string());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->format, dcshape::FileFormat::kCurveSetXml);
  EXPECT_EQ(back->document.paths.size(), 38u);
  // A bad input: an error naming it, and no output.
  const CliRun bad =
      run_cli("convert /nonexistent/in.mvg -o " + convert_quoted(dir.path / "x.dvg"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("/nonexistent/in.mvg"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.path / "x.dvg"));
}

}  // namespace
