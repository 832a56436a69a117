// dcshape deform end to end: the file written, the JSON keys scripts rely on, the binding cache,
// bad input; and the library's binding cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_cli.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/weights/binding_cache.h"

namespace dcshape {
namespace {

using testing::CliRun;
using testing::run_cli;

const std::string kPoivron = std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml";

class CliDeform : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("dcshape_deform_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string file(const char* name) const { return (dir_ / name).string(); }
  void write(const char* name, const std::string& text) const { std::ofstream(file(name)) << text; }
  std::filesystem::path dir_;
};

const char* kRig = R"({"version": 1, "note": "kept",
  "handles": [{"rest": [150, 150], "translate": [0, 0]}, {"rest": [360, 150], "translate": [20, -10]},
              {"rest": [360, 370], "translate": [0, 0], "rotate": 5}, {"rest": [150, 370], "scale": 1.05}]})";

TEST_F(CliDeform, WritesTheDeformedFileAndReusesTheCachedBinding) {
  write("rig.json", kRig);
  const std::string base = "deform '" + kPoivron + "' --rig '" + file("rig.json") + "' -o '" + file("out.xml") +
                           "' --repeat 5 --json";
  const std::string args = base + " --samples 20";
  CliRun r = run_cli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"bind_seconds", "update_ms", "max_refit_error_px", "binding_cached", "handles", "segments"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j["binding_cached"].get<bool>());
  EXPECT_EQ(j["handles"], 4);
  EXPECT_GT(j["max_refit_error_px"].get<double>(), 0.0);
  EXPECT_LT(j["max_refit_error_px"].get<double>(), 1.0);
  EXPECT_TRUE(std::filesystem::exists(file("rig.dcbind")));
  Result<LoadedDocument> in = load_document(kPoivron), out = load_document(file("out.xml"));
  ASSERT_TRUE(in.ok() && out.ok());
  ASSERT_EQ(in->document.paths.size(), out->document.paths.size());
  double moved = 0;
  for (std::size_t p = 0; p < in->document.paths.size(); ++p) {
    EXPECT_EQ(in->document.paths[p].left, out->document.paths[p].left);
    for (std::size_t i = 0; i < in->document.paths[p].points.size(); ++i)
      moved = std::max(moved, distance(in->document.paths[p].points[i], out->document.paths[p].points[i]));
  }
  EXPECT_GT(moved, 5.0);

  // Second run: the cache is used; a different bind option rebuilds it.
  r = run_cli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["binding_cached"].get<bool>());
  r = run_cli(base + " --samples 21");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["binding_cached"].get<bool>());
  EXPECT_NE(r.err.find("other bind options"), std::string::npos) << r.err;
}

TEST_F(CliDeform, IdentityRigWritesTheInputGeometry) {
  write("rig.json", R"({"version": 1, "handles": [{"rest": [150, 150]}, {"rest": [360, 370]}]})");
  CliRun r = run_cli("deform '" + kPoivron + "' --rig '" + file("rig.json") + "' -o '" + file("out.xml") +
                     "' --samples 10 --no-cache --png '" + file("out.png") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file("rig.dcbind")));
  EXPECT_TRUE(std::filesystem::exists(file("out.png")));
  Result<LoadedDocument> in = load_document(kPoivron), out = load_document(file("out.xml"));
  ASSERT_TRUE(in.ok() && out.ok());
  for (std::size_t p = 0; p < in->document.paths.size(); ++p)
    for (std::size_t i = 0; i < in->document.paths[p].points.size(); ++i)
      EXPECT_LT(distance(in->document.paths[p].points[i], out->document.paths[p].points[i]), 1e-9);
}

TEST_F(CliDeform, BadInputFailsAndWritesNothing) {
  write("bad.json", R"({"version": 1, "handles": [{"rest": [150, "x"]}]})");
  CliRun r = run_cli("deform '" + kPoivron + "' --rig '" + file("bad.json") + "' -o '" + file("out.xml") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("handles[0].rest"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file("out.xml")));
  // A handle outside the domain.
  write("far.json", R"({"version": 1, "handles": [{"rest": [5000, 150]}]})");
  r = run_cli("deform '" + kPoivron + "' --rig '" + file("far.json") + "' -o '" + file("out.xml") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("far.json"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(file("out.xml")));
  // Overwriting the input is refused; a missing -o is a usage error.
  write("rig.json", kRig);
  r = run_cli("deform '" + kPoivron + "' --rig '" + file("rig.json") + "' -o '" + kPoivron + "'");
  EXPECT_EQ(r.status, 1);
  r = run_cli("deform '" + kPoivron + "' --rig '" + file("rig.json") + "'");
  EXPECT_EQ(r.status, 2);
}

TEST_F(CliDeform, MaxRefitErrorSplitsSegmentsUntilTheBoundHolds) {
  // The middle of a 3 × 3 grid dragged 40 px: one cubic per segment misses by more than 1 px.
  write("rig.json", R"({"version": 1, "handles": [
    {"rest": [85, 87]}, {"rest": [256, 87]}, {"rest": [427, 87]},
    {"rest": [85, 260]}, {"rest": [256, 260], "translate": [40, 0]}, {"rest": [427, 260]},
    {"rest": [85, 433]}, {"rest": [256, 433]}, {"rest": [427, 433]}]})");
  const std::string base = "deform '" + kPoivron + "' --rig '" + file("rig.json") + "' --no-cache --json";
  CliRun plain = run_cli(base + " -o '" + file("plain.xml") + "'");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const nlohmann::json p = nlohmann::json::parse(plain.out);
  EXPECT_TRUE(p["max_refit_error_bound_px"].is_null());
  EXPECT_EQ(p["segments_added"], 0);
  EXPECT_EQ(p["segments_out"], p["segments"]);
  EXPECT_GT(p["max_refit_error_px"].get<double>(), 0.25);
  EXPECT_GE(p["max_refit_error_px"].get<double>(), p["max_sample_error_px"].get<double>() - 1e-3);

  CliRun fine = run_cli(base + " -o '" + file("fine.xml") + "' --max-refit-error 0.25");
  ASSERT_EQ(fine.status, 0) << fine.err;
  const nlohmann::json j = nlohmann::json::parse(fine.out);
  EXPECT_EQ(j["max_refit_error_bound_px"], 0.25);
  EXPECT_LE(j["max_refit_error_px"].get<double>(), 0.25);
  EXPECT_GT(j["segments_added"].get<int>(), 0);
  EXPECT_GE(j["refine_rounds"].get<int>(), 1);
  Result<LoadedDocument> out = load_document(file("fine.xml"));
  ASSERT_TRUE(out.ok()) << out.error().message;
  EXPECT_EQ(out->document.segment_count(), j["segments_out"].get<int>());
  EXPECT_EQ(j["segments_out"].get<int>(), j["segments"].get<int>() + j["segments_added"].get<int>());
  EXPECT_EQ(fine.err.find("not met"), std::string::npos) << fine.err;

  // A negative bound is a usage error; nothing is written.
  CliRun bad = run_cli(base + " -o '" + file("bad.xml") + "' --max-refit-error -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--max-refit-error"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(file("bad.xml")));
}

TEST_F(CliDeform, StaleOrBrokenCacheIsRebuiltNotAnError) {
  Result<LoadedDocument> doc = load_document(kPoivron);
  ASSERT_TRUE(doc.ok());
  Rig rig;
  rig.handles = {PointHandle{{150, 150}, {}, 0, 1}, PointHandle{{360, 370}, {}, 0, 1}};
  BindOptions o;
  o.mesh.samples_per_segment = 10;
  const std::string cache = file("c.dcbind");
  write("c.dcbind", "not a binding");
  Result<CachedBinding> a = load_or_bind(doc->document, rig, o, cache);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_FALSE(a->from_cache);
  EXPECT_NE(a->note.find("not a valid binding"), std::string::npos) << a->note;
  Result<CachedBinding> b = load_or_bind(doc->document, rig, o, cache);
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(b->from_cache);
  rig.handles[1].rest.x += 1;  // handles moved at rest: stale
  Result<CachedBinding> c = load_or_bind(doc->document, rig, o, cache);
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(c->from_cache);
  EXPECT_NE(c->note.find("another document or other handles"), std::string::npos) << c->note;
  EXPECT_EQ(default_binding_path("a/b/rig.json"), "a/b/rig.dcbind");
  EXPECT_EQ(default_binding_path("rig"), "rig.dcbind");
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// The <curve> elements of a CurveSetXML text, in order.
std::vector<std::string> curve_elements(const std::string& xml) {
  std::vector<std::string> out;
  for (std::size_t at = xml.find("<curve "); at != std::string::npos; at = xml.find("<curve ", at + 1)) {
    const std::size_t end = xml.find("</curve>", at);
    out.push_back(xml.substr(at, end - at));
  }
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Groups named with `dcshape group`, a pin and a region by group: the paths outside the region
// are written byte for byte as the input saved unchanged, the region's are not, and the JSON
// says what was bound.
TEST_F(CliDeform, RegionLeavesTheOtherCurvesByteForByte) {
  ASSERT_EQ(run_cli("group '" + kPoivron + "' --add stem --paths 0-4 -o '" + file("g.xml") + "'").status, 0);
  const CliRun saved = run_cli("convert '" + file("g.xml") + "' -o '" + file("same.xml") + "'");
  ASSERT_EQ(saved.status, 0) << saved.err;
  const CliRun init = run_cli("rig init '" + file("g.xml") + "' --points 150,150 360,150 --pin 256,300 --group stem -o '" +
                              file("r.json") + "'");
  ASSERT_EQ(init.status, 0) << init.err;
  nlohmann::json rig = nlohmann::json::parse(slurp(file("r.json")));
  EXPECT_EQ(rig["region"], nlohmann::json({0, 1, 2, 3, 4}));
  EXPECT_EQ(rig["handles"][2]["pin"], true);
  rig["handles"][0]["translate"] = {25, 10};
  write("r.json", rig.dump());
  const CliRun d = run_cli("deform '" + file("g.xml") + "' --rig '" + file("r.json") + "' -o '" + file("out.xml") + "' --json");
  ASSERT_EQ(d.status, 0) << d.err;
  const nlohmann::json j = nlohmann::json::parse(d.out);
  EXPECT_EQ(j["region"], nlohmann::json({0, 1, 2, 3, 4}));
  EXPECT_EQ(j["pins"], 1);
  const std::vector<std::string> a = curve_elements(slurp(file("same.xml")));
  const std::vector<std::string> b = curve_elements(slurp(file("out.xml")));
  ASSERT_EQ(a.size(), 38u);
  ASSERT_EQ(a.size(), b.size());
  int changed = 0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    if (p >= 5) EXPECT_EQ(a[p], b[p]) << "curve " << p + 1 << " outside the region changed";
    changed += a[p] != b[p];
  }
  EXPECT_GT(changed, 0);
  EXPECT_NE(a[0].find("dcshape_groups=\"stem\""), std::string::npos);
  // The same by indices; a bad index or group is refused naming it, and nothing is written.
  const CliRun r = run_cli("deform '" + file("g.xml") + "' --rig '" + file("r.json") + "' --region 0-4 -o '" +
                           file("out2.xml") + "' --no-cache");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(file("out2.xml")), slurp(file("out.xml")));
  const CliRun bad = run_cli("deform '" + file("g.xml") + "' --rig '" + file("r.json") + "' --region 3,40 -o '" +
                             file("out3.xml") + "'");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--region: '40' is not a path: the document has 38 paths"), std::string::npos) << bad.err;
  const CliRun nogroup = run_cli("deform '" + file("g.xml") + "' --rig '" + file("r.json") + "' --group leaf -o '" +
                                 file("out3.xml") + "'");
  EXPECT_EQ(nogroup.status, 1);
  EXPECT_NE(nogroup.err.find("no path is in group 'leaf' (its groups: stem)"), std::string::npos) << nogroup.err;
  EXPECT_FALSE(std::filesystem::exists(file("out3.xml")));
  const CliRun info = run_cli("info '" + file("out.xml") + "' --json");
  ASSERT_EQ(info.status, 0);
  EXPECT_EQ(nlohmann::json::parse(info.out)["groups"][0]["selection"], "0-4");
}

}  // namespace
}  // namespace dcshape
