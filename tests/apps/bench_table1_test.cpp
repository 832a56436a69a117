// dcshape bench table1: the JSON keys and files scripts rely on, on one small dataset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/run_cli.h"

namespace dcshape {
namespace {

using testing::run_cli;

TEST(BenchTable1, PoivronRowWithEveryOutput) {
  const auto dir = std::filesystem::temp_directory_path() / ("dcshape_t1_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string md = (dir / "t.md").string(), csv = (dir / "t.csv").string(), png = (dir / "t.png").string();
  const testing::CliRun r = run_cli("bench table1 --only poivron --frames 3 --json --markdown '" + md + "' --csv '" +
                                    csv + "' --plot '" + png + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.contains("machine"));
  EXPECT_TRUE(j.contains("protocol"));
  ASSERT_EQ(j["rows"].size(), 1u);
  const nlohmann::json& row = j["rows"][0];
  for (const char* key : {"dataset", "paths", "segments", "handles", "seconds_per_handle", "update_ms", "render_ms",
                          "fps", "peak_rss_mb", "mesh_vertices", "preview_render_ms", "preview_fps"})
    EXPECT_TRUE(row.contains(key)) << key;
  EXPECT_EQ(row["dataset"], "poivron");
  EXPECT_EQ(row["paths"], 38);
  EXPECT_EQ(row["segments"], 109);
  EXPECT_EQ(row["handles"], 8);
  EXPECT_GT(row["update_ms"].get<double>(), 0.0);
  EXPECT_GT(row["fps"].get<double>(), 0.0);
  EXPECT_EQ(j["paper"][0]["dataset"], "Poivron");
  std::ifstream m(md);
  const std::string text((std::istreambuf_iterator<char>(m)), {});
  EXPECT_NE(text.find("| poivron (dcshape) |"), std::string::npos);
  EXPECT_NE(text.find("Protocol:"), std::string::npos);
  std::ifstream c(csv);
  std::string header, line;
  std::getline(c, header);
  std::getline(c, line);
  EXPECT_EQ(header.rfind("dataset,paths,segments,handles", 0), 0u);
  EXPECT_EQ(line.rfind("poivron,38,109,8,", 0), 0u);
  std::ifstream p(png, std::ios::binary);
  char sig[8] = {};
  p.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

TEST(BenchTable1, UnknownDatasetIsAnError) {
  const testing::CliRun r = run_cli("bench table1 --only nonesuch");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("matches no dataset"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dcshape
