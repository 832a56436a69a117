// dcshape edit end to end: the file written, JSON, exit statuses.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "dcshape/edit/local_edit.h"
#include "common/run_cli.h"
#include "edit/edit_test_util.h"

namespace dcshape {
namespace {

using testing::CliRun;
using testing::run_cli;

const std::string kPoivronPath = std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml";
const std::string kPoivron = "'" + kPoivronPath + "'";

class CliEdit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("dcshape_edit_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string file(const char* name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(CliEdit, DragWritesAFileThatReadsBackWithTheEdit) {
  const Document original = testing::load_example("poivron.xml");
  // A click exactly on the middle of a segment, dragged 6 px right and 4 px down.
  const Vec2 q = original.paths[11].segment(0).eval(0.5);
  char drag[128];
  std::snprintf(drag, sizeof drag, "%.17g,%.17g:%.17g,%.17g", q.x, q.y, q.x + 6.0, q.y + 4.0);
  const CliRun r = run_cli("edit " + kPoivron + " --drag " + drag + " --radius 2 -o '" + file("out.xml") +
                           "' --png '" + file("out.png") + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["output"], file("out.xml"));
  ASSERT_EQ(j["drags"].size(), 1u);
  const nlohmann::json& d = j["drags"][0];
  ASSERT_EQ(d["picked"], "curve point") << r.out;
  const int path = d["path"], segment = d["segment"];
  const double t = d["t"];
  const Vec2 position{d["position"][0], d["position"][1]};
  Result<LoadedDocument> edited = load_document(file("out.xml"));
  ASSERT_TRUE(edited.ok());
  const Vec2 now = edited->document.paths[std::size_t(path)].segment(segment).eval(t);
  EXPECT_LT(distance(now, position + Vec2{6.0, 4.0}), 1e-9);
  EXPECT_NE(edited->document, original);
  EXPECT_TRUE(std::filesystem::file_size(file("out.png")) > 0);

  // The same edit through the library gives the same document.
  Document lib = original;
  History h;
  LocalEditor::Options o;
  o.pick.radius = 2;
  LocalEditor editor(lib, h, o);
  ASSERT_TRUE(editor.begin_drag(q).found());
  editor.move_drag(q + Vec2{6.0, 4.0});
  editor.end_drag();
  EXPECT_EQ(edited->document.paths, lib.paths);
}

TEST_F(CliEdit, HumanReadableReportAndPaperMode) {
  const CliRun r = run_cli("edit " + kPoivron + " --mode paper --radius 30 --drag 200,200:205,210 --drag 250,250:240,260 -o '" +
                           file("o.xml") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("drag 1: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("drag 2: "), std::string::npos) << r.out;
}

TEST_F(CliEdit, AMissFailsUnlessAllowed) {
  const std::string out = file("miss.xml");
  CliRun r = run_cli("edit " + kPoivron + " --drag 2,2:3,3 -o '" + out + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nothing within"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = run_cli("edit " + kPoivron + " --drag 2,2:3,3 --allow-miss -o '" + out + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["drags"][0]["picked"], "nothing");
  EXPECT_TRUE(j["drags"][0]["path"].is_null());
  EXPECT_EQ(j["missed"], 1);
  Result<LoadedDocument> back = load_document(out);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->document.paths, testing::load_example("poivron.xml").paths);
}

TEST_F(CliEdit, UsageErrorsExit2AndAMissingFileExits1) {
  const std::string o = " -o '" + file("x.xml") + "'";
  for (const char* bad : {"1,2:3", "1,2,3,4", "a,b:c,d", "1,2:3,4x", "1,2:3,inf", ":", "1,2;3,4"})
    EXPECT_EQ(run_cli("edit " + kPoivron + " --drag '" + bad + "'" + o).status, 2) << bad;
  EXPECT_EQ(run_cli("edit " + kPoivron + o).status, 2);  // no --drag
  EXPECT_EQ(run_cli("edit " + kPoivron + " --drag 1,2:3,4 --mode sideways" + o).status, 2);
  EXPECT_EQ(run_cli("edit " + kPoivron + " --drag 1,2:3,4 --radius -1" + o).status, 2);
  const CliRun r = run_cli("edit /nonexistent/in.xml --drag 1,2:3,4" + o);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent/in.xml"), std::string::npos);
  EXPECT_EQ(run_cli("edit --help").status, 0);
}

}  // namespace
}  // namespace dcshape
