// dcshape bench table1: the JSON keys and files scripts rely on, and figures that agree with what
// the same run can know (dcshape info's counts, FPS = 1000 / (update + render), ratios that follow
// from the printed figures and the paper's), on one small dataset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/run_cli.h"

namespace dcshape {
namespace {

using testing::run_cli;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The cells of the Markdown table line that starts with `start` ("| poivron |"), trimmed; empty
// if there is none.
std::vector<std::string> markdown_cells(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(start, 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t a = 1;
    for (std::size_t b; (b = line.find('|', a)) != std::string::npos; a = b + 1) {
      std::string c = line.substr(a, b - a);
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
      cells.push_back(c);
    }
    return cells;
  }
  return {};
}

// Half a unit of the last digit printed in `number` ("0.030" → 0.0005, "69" → 0.5).
double half_unit(const std::string& number) {
  const std::size_t dot = number.find('.');
  const int decimals = dot == std::string::npos ? 0 : int(number.size() - dot - 1);
  return 0.5 * std::pow(10.0, -decimals);
}

// A cell "0.030 (55× faster)" against the paper's time `paper`: the printed ratio must be the
// paper's time over the printed figure (or its inverse, "× slower", and then ≥ 1), within the
// rounding of both printed numbers. Returns what is wrong, or "".
std::string check_speed_cell(const std::string& cell, double paper) {
  std::smatch m;
  if (!std::regex_match(cell, m, std::regex(R"(([0-9.]+) \(([0-9.]+)× (faster|slower)\))")))
    return "not 'figure (N× faster|slower)': " + cell;
  const double v = std::stod(m[1]), hv = half_unit(m[1]), r = std::stod(m[2]), hr = half_unit(m[2]);
  const bool faster = m[3] == "faster";
  if (r < 1.0) return "a ratio below 1: " + cell;
  // The ratio the printed figure allows, as an interval.
  const double lo = faster ? paper / (v + hv) : (v - hv) / paper;
  const double hi = faster ? paper / std::max(v - hv, 1e-300) : (v + hv) / paper;
  if (r + hr < lo || r - hr > hi)
    return cell + ": the paper's " + std::to_string(paper) + " gives " + std::to_string(lo) + "–" + std::to_string(hi);
  return "";
}

TEST(BenchTable1, PoivronRowWithEveryOutput) {
  const auto dir = std::filesystem::temp_directory_path() / ("dcshape_t1_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string md = (dir / "t.md").string(), csv = (dir / "t.csv").string(), png = (dir / "t.png").string();
  const testing::CliRun r = run_cli("bench table1 --only poivron --frames 3 --all-samples-max-segments 0 --json --markdown '" +
                                    md + "' --csv '" + csv + "' --plot '" + png + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"machine", "build", "protocol", "rows", "paper", "paper_machine", "fps_definition"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["protocol"]["all_samples_max_segments"], 0);
  ASSERT_EQ(j["rows"].size(), 1u);
  const nlohmann::json& row = j["rows"][0];
  for (const char* key : {"dataset", "paths", "segments", "handles", "seconds_per_handle", "update_ms", "render_ms",
                          "fps", "peak_rss_mb", "mesh_vertices", "preview_render_ms", "preview_fps",
                          "all_samples_measured", "all_samples_mesh_vertices", "all_samples_seconds_per_handle",
                          "all_samples_update_ms", "all_samples_peak_rss_mb"})
    EXPECT_TRUE(row.contains(key)) << key;
  EXPECT_EQ(row["dataset"], "poivron");
  EXPECT_EQ(row["handles"], 8);
  EXPECT_EQ(row["all_samples_measured"], false);
  EXPECT_TRUE(row["all_samples_seconds_per_handle"].is_null());
  EXPECT_GT(row["update_ms"].get<double>(), 0.0);
  EXPECT_EQ(j["paper"][0]["dataset"], "Poivron");
  const std::string text = read_text(md);
  EXPECT_NE(text.find("| poivron (dcshape, default mesh: "), std::string::npos) << text;
  EXPECT_EQ(text.find("every sample a vertex:"), std::string::npos) << "not measured, so not printed";
  EXPECT_NE(text.find("Protocol:"), std::string::npos);
  std::ifstream c(csv);
  std::string header, line;
  std::getline(c, header);
  std::getline(c, line);
  EXPECT_EQ(header.rfind("dataset,paths,segments,handles,mesh_vertices,mesh_seconds,weights_seconds,"
                         "seconds_per_handle,precompute_ms,update_ms,render_ms,width,height,fps,preview_render_ms,"
                         "preview_width,preview_height,preview_fps,refit_error_px,peak_rss_mb,error,",
                         0),
            0u)
      << header;
  EXPECT_NE(header.find(",all_samples_seconds_per_handle,"), std::string::npos);
  EXPECT_EQ(line.rfind("poivron,38,109,8,", 0), 0u);
  std::ifstream p(png, std::ios::binary);
  char sig[8] = {};
  p.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

// One run with the binding of every sample a vertex (poivron, 3 frames; the test takes about 10 s
// on 2 idle cores, 25 s beside a parallel build), checked against what it can know. The other
// tests bind nothing with every sample a vertex (--all-samples-max-segments 0, or no dataset).
TEST(BenchTable1, FiguresAgreeWithInfoTheirDefinitionsAndThePaper) {
  const auto dir = std::filesystem::temp_directory_path() / ("dcshape_t1c_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string md = (dir / "t.md").string(), csv = (dir / "t.csv").string();
  const testing::CliRun r =
      run_cli("bench table1 --only poivron --frames 3 --json --markdown '" + md + "' --csv '" + csv + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  const nlohmann::json& row = j["rows"][0];
  ASSERT_TRUE(row["ok"].get<bool>());

  // Counts: what `dcshape info` reads from the same file.
  const std::string file = std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml";
  const testing::CliRun info = run_cli("info '" + file + "' --json");
  ASSERT_EQ(info.status, 0) << info.err;
  const nlohmann::json in = nlohmann::json::parse(info.out);
  EXPECT_EQ(row["paths"], in["paths"]);
  EXPECT_EQ(row["segments"], in["segments"]);

  // Figures against their definitions.
  const double update = row["update_ms"], render = row["render_ms"], preview = row["preview_render_ms"];
  EXPECT_NEAR(row["fps"].get<double>(), 1000.0 / (update + render), 1e-9 * row["fps"].get<double>());
  EXPECT_NEAR(row["preview_fps"].get<double>(), 1000.0 / (update + preview), 1e-9 * row["preview_fps"].get<double>());
  const int handles = row["handles"];
  EXPECT_NEAR(row["seconds_per_handle"].get<double>(),
              (row["mesh_seconds"].get<double>() + row["weights_seconds"].get<double>()) / handles, 1e-12);
  ASSERT_TRUE(row["all_samples_measured"].get<bool>());
  ASSERT_FALSE(row.contains("all_samples_error")) << row["all_samples_error"];
  EXPECT_NEAR(row["all_samples_seconds_per_handle"].get<double>(),
              (row["all_samples_mesh_seconds"].get<double>() + row["all_samples_weights_seconds"].get<double>()) /
                  handles,
              1e-12);
  // Every one of the 109 × 101 samples at its own place is a vertex (a joint's two samples are one).
  EXPECT_GT(row["all_samples_mesh_vertices"].get<int>(), 109 * 100);
  EXPECT_GT(row["all_samples_mesh_vertices"].get<int>(), row["mesh_vertices"].get<int>());

  // Refit errors: the two-sided figure sees what the one at the samples sees; the adaptive refit
  // (--max-refit-error 0.25 by default) meets its bound by adding segments (poivron's drag misses
  // it by about a pixel with one cubic per segment).
  EXPECT_EQ(j["protocol"]["adaptive_max_error_px"], 0.25);
  EXPECT_GE(row["refit_error_px"].get<double>(), row["max_sample_error_px"].get<double>() - 1e-3);
  EXPECT_GT(row["refit_error_px"].get<double>(), 0.25);
  EXPECT_LE(row["adaptive_refit_error_px"].get<double>(), 0.25);
  EXPECT_GT(row["adaptive_segments_added"].get<int>(), 0);
  EXPECT_LE(row["adaptive_segments_added"].get<int>(), 109 / 4);
  EXPECT_GE(row["adaptive_rounds"].get<int>(), 1);

  // The paper's rows as published (Table 1 of the paper): Poivron and Panda, its largest.
  const nlohmann::json& paper = j["paper"];
  ASSERT_EQ(paper.size(), 9u);
  const nlohmann::json& pv = paper[0];
  const nlohmann::json& panda = paper[8];
  EXPECT_EQ(pv["dataset"], "Poivron");
  EXPECT_EQ(pv["segments"], 109);
  EXPECT_EQ(pv["handles"], 8);
  EXPECT_DOUBLE_EQ(pv["seconds_per_handle"].get<double>(), 1.66);
  EXPECT_DOUBLE_EQ(pv["update_ms"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(pv["fps"].get<double>(), 60.0);
  EXPECT_EQ(panda["dataset"], "Panda");
  EXPECT_EQ(panda["segments"], 310);
  EXPECT_DOUBLE_EQ(panda["fps"].get<double>(), 33.0);

  // The CSV holds the same figures (6 significant digits).
  std::ifstream c(csv);
  std::string header, line;
  std::getline(c, header);
  std::getline(c, line);
  std::map<std::string, std::string> csv_row;
  {
    std::istringstream h(header), v(line);
    for (std::string k, x; std::getline(h, k, ',');) {
      std::getline(v, x, ',');
      csv_row[k] = x;
    }
  }
  for (const char* key : {"fps", "preview_fps", "update_ms", "render_ms", "all_samples_seconds_per_handle",
                          "max_sample_error_px", "adaptive_refit_error_px", "adaptive_seconds"})
    EXPECT_NEAR(std::stod(csv_row[key]), row[key].get<double>(), 1e-5 * row[key].get<double>()) << key;
  EXPECT_EQ(std::stoi(csv_row["segments"]), in["segments"].get<int>());
  EXPECT_EQ(std::stoi(csv_row["adaptive_segments_added"]), row["adaptive_segments_added"].get<int>());

  // The Markdown prints them as the JSON has them.
  const std::string text = read_text(md);
  auto fixed = [](const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  const std::vector<std::string> main = markdown_cells(text, "| poivron |");
  ASSERT_EQ(main.size(), 13u) << text;
  EXPECT_EQ(main[2], std::to_string(in["segments"].get<int>()));
  EXPECT_EQ(main[1], std::to_string(in["paths"].get<int>()));
  EXPECT_EQ(main[8], fixed("%.0f", row["fps"].get<double>()));
  EXPECT_EQ(main[10], fixed("%.0f", row["preview_fps"].get<double>()));
  {
    // 1000 / (update + render) from the printed figures, within their rounding and the FPS's.
    const std::string u = main[6], rd = main[7].substr(0, main[7].find(' '));
    const double lo = 1000.0 / (std::stod(u) + half_unit(u) + std::stod(rd) + half_unit(rd));
    const double hi = 1000.0 / (std::stod(u) - half_unit(u) + std::stod(rd) - half_unit(rd));
    const double fps = std::stod(main[8]);
    EXPECT_TRUE(fps + 0.5 >= lo && fps - 0.5 <= hi) << "FPS " << main[8] << " is not 1000 / (" << u << " + " << rd << ")";
  }

  // Beside the paper: each ratio follows from the printed figure and the paper's.
  const std::vector<std::string> def =
      markdown_cells(text, "| poivron (dcshape, default mesh: " + std::to_string(row["mesh_vertices"].get<int>()) +
                               " vertices) |");
  ASSERT_EQ(def.size(), 6u) << text;
  EXPECT_EQ(check_speed_cell(def[3], 1.66), "");
  EXPECT_EQ(check_speed_cell(def[4], 3.0), "");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(def[5], m, std::regex(R"(([0-9]+), no display \(([0-9.]+)× the paper's\))"))) << def[5];
  EXPECT_EQ(m[1].str(), fixed("%.0f", row["fps"].get<double>()));
  EXPECT_NEAR(std::stod(m[2]), row["fps"].get<double>() / 60.0, 0.005 + 1e-9);
  const std::vector<std::string> all = markdown_cells(
      text, "| poivron (dcshape, every sample a vertex: " +
                std::to_string(row["all_samples_mesh_vertices"].get<int>()) + " vertices) |");
  ASSERT_EQ(all.size(), 6u) << text;
  EXPECT_EQ(check_speed_cell(all[3], 1.66), "");
  EXPECT_EQ(check_speed_cell(all[4], 3.0), "");
  EXPECT_NE(text.find("| Panda | 34 | 310 | 8 | 3.07 | 3.3 | 33 |"), std::string::npos) << text;
  EXPECT_EQ(text.find("could not run"), std::string::npos);
  EXPECT_EQ(text.find("better"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(BenchTable1, UnknownDatasetIsAnError) {
  const testing::CliRun r = run_cli("bench table1 --only nonesuch");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("matches no dataset"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dcshape
