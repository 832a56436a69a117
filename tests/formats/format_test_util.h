// Helpers shared by the format tests: temporary folders, file text, document comparison.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <string_view>

#include "dcshape/model/document.h"
#include "dcshape/util/result.h"

namespace dcshape::testing {

namespace fs = std::filesystem;

inline const fs::path kDataDir = DCSHAPE_DATA_DIR;
inline const fs::path kSharedDatasets = DCSHAPE_SHARED_DATASETS;  // an extra, when beside the checkout
/// The files the tests need, bundled (tests/data/NOTICE.md): every test runs from a clone alone.
inline const fs::path kTestData = DCSHAPE_TEST_SOURCE_DIR "/data";

/// A valid CurveSetXML file: one path of one segment (x is the row, R holds blue). The line
/// numbers matter to the error tests: control points on lines 5–8, left colour 11, right colour
/// 14, blur 17.
inline const std::string kOneCurve = R"(<!DOCTYPE CurveSetXML>
<curve_set image_width="300" image_height="200" nb_curves="1" >
 <curve nb_control_points="4" nb_left_colors="1" nb_right_colors="1" nb_blur_points="1" lifetime="32" >
  <control_points_set>
   <control_point x="10" y="20" />
   <control_point x="11" y="30" />
   <control_point x="12" y="40" />
   <control_point x="13" y="50" />
  </control_points_set>
  <left_colors_set>
   <left_color G="59" R="46" globalID="0" B="181" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="249" R="250" globalID="10" B="251" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="1.5" globalID="0" />
  </blur_points_set>
 </curve>
</curve_set>
)";

/// A fresh folder under the system's temporary folder, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "dcshape-formats-XXXXXX").string();
    char* made = ::mkdtemp(pattern.data());
    EXPECT_NE(made, nullptr);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

/// The whole file as bytes; empty if it cannot be read.
inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void spit(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// The process's peak virtual memory (VmPeak of /proc/self/status), in KiB; -1 if unknown. An
/// allocation raises it by its size even if its pages are never touched: run the code in a fresh
/// process (a death test of style "threadsafe") to see whether it asked for a large buffer.
inline long vm_peak_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmPeak:", 0) == 0) return std::strtol(line.c_str() + 7, nullptr, 10);
  }
  return -1;
}

/// `text` with every occurrence of `from` replaced by `to`; fails the test if there is none.
inline std::string replaced(std::string text, std::string_view from, std::string_view to) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the test input";
  while (at != std::string::npos) {
    text.replace(at, from.size(), to);
    at = text.find(from, at + to.size());
  }
  return text;
}

/// Checks that an error message contains every fragment (file name, "name:line:", problem).
inline void expect_message(const Error& error, std::initializer_list<std::string_view> parts) {
  for (std::string_view part : parts) {
    EXPECT_NE(error.message.find(part), std::string::npos)
        << "message: " << error.message << "\n  lacks: " << part;
  }
}

template <class T>
void expect_error(const Result<T>& r, std::initializer_list<std::string_view> parts) {
  ASSERT_FALSE(r.ok()) << "expected an error mentioning " << *parts.begin();
  expect_message(r.error(), parts);
}

inline void expect_error(const Status& s, std::initializer_list<std::string_view> parts) {
  ASSERT_FALSE(s.ok()) << "expected an error mentioning " << *parts.begin();
  expect_message(s.error(), parts);
}

/// Same document: geometry and stop positions within `tol`, colours, blur, flags and kept
/// attributes/elements exactly.
inline void expect_same_document(const Document& a, const Document& b, double tol = 1e-9) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.kept_attributes, b.kept_attributes);
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    SCOPED_TRACE("path " + std::to_string(i));
    const Path& p = a.paths[i];
    const Path& q = b.paths[i];
    ASSERT_EQ(p.points.size(), q.points.size());
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      EXPECT_NEAR(p.points[k].x, q.points[k].x, tol) << "point " << k;
      EXPECT_NEAR(p.points[k].y, q.points[k].y, tol) << "point " << k;
    }
    for (auto [sp, sq] : {std::pair{&p.left, &q.left}, std::pair{&p.right, &q.right}}) {
      ASSERT_EQ(sp->size(), sq->size());
      for (std::size_t k = 0; k < sp->size(); ++k) {
        EXPECT_NEAR((*sp)[k].u, (*sq)[k].u, tol) << "colour stop " << k;
        EXPECT_EQ((*sp)[k].color, (*sq)[k].color) << "colour stop " << k;
      }
    }
    ASSERT_EQ(p.blur.size(), q.blur.size());
    for (std::size_t k = 0; k < p.blur.size(); ++k) {
      EXPECT_NEAR(p.blur[k].u, q.blur[k].u, tol) << "blur stop " << k;
      EXPECT_EQ(p.blur[k].sigma, q.blur[k].sigma) << "blur stop " << k;
    }
    EXPECT_EQ(p.left_neumann, q.left_neumann);
    EXPECT_EQ(p.right_neumann, q.right_neumann);
    EXPECT_EQ(p.kept_attributes, q.kept_attributes);
    EXPECT_EQ(p.kept_elements, q.kept_elements);
  }
}

/// Segments over all paths, without Path::segment (so the count needs no geometry code).
inline int total_segments(const Document& doc) {
  int n = 0;
  for (const Path& p : doc.paths) n += p.segment_count();
  return n;
}

/// True when the file starts (after an optional byte order mark) with `<!DOCTYPE kind>`.
inline bool has_doctype(const fs::path& path, std::string_view kind) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("\xEF\xBB\xBF", 0) == 0) head.erase(0, 3);
  return head.rfind("<!DOCTYPE " + std::string(kind), 0) == 0;
}

}  // namespace dcshape::testing
