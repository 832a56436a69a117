// SceneXML: its conventions (x = column, true RGB, left/right swapped, Neumann sides), the
// report of skipped parts, errors, and pepper.xml against the Poivron it was made from.
#include "dcshape/formats/scene_xml.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::expect_error;
using testing::expect_same_document;
using testing::kDataDir;
using testing::kSharedDatasets;
using testing::replaced;
using testing::slurp;
using testing::fs::path;

const std::string kScene = R"(<!DOCTYPE SceneXML>
<scene image_height="100" image_width="200">
  <curve_set nb_curves="1">
    <!--curve 1-->
    <curve lifetime="32" nb_blur_points="1" nb_control_points="4" nb_right_colors="1"
           nb_left_colors="1">
      <control_points_set>
        <control_point x="10" y="20"/>
        <control_point x="30" y="20"/>
        <control_point x="50" y="20"/>
        <control_point x="70" y="20"/>
      </control_points_set>
      <right_colors_set>
        <right_color R="200" G="100" B="50" globalID="0"/>
      </right_colors_set>
      <left_colors_set boundary="Neumann">
        <left_color R="127" G="127" B="127" globalID="0"/>
      </left_colors_set>
      <blur_points_set>
        <best_scale globalID="0" value="2"/>
      </blur_points_set>
    </curve>
  </curve_set>
  <poisson_curve_set nb_curves="2">
    <poisson_curve nb_control_points="4"/>
    <poisson_curve nb_control_points="4"/>
  </poisson_curve_set>
  <mesh_set nb_meshes="1">
    <mesh nb_rows="1" nb_cols="1"/>
  </mesh_set>
</scene>
)";

SceneDocument read_ok(const std::string& text, const std::string& name = "scene.xml") {
  Result<SceneDocument> r = parse_scene_xml(text, name);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(r).value() : SceneDocument{};
}

TEST(SceneXml, Conventions) {
  const SceneDocument scene = read_ok(kScene);
  const Document& doc = scene.document;
  EXPECT_EQ(doc.width, 200);
  EXPECT_EQ(doc.height, 100);
  ASSERT_EQ(doc.paths.size(), 1u);
  const Path& p = doc.paths[0];
  // x is the column: the path runs along display x.
  EXPECT_EQ(p.points, (std::vector<Vec2>{{10, 20}, {30, 20}, {50, 20}, {70, 20}}));
  // The file's right set is the viewer's left, in true RGB order.
  EXPECT_EQ(p.left, (std::vector<ColorStop>{{0.0, {200, 100, 50}}}));
  EXPECT_FALSE(p.left_neumann);
  // The file's left set is Neumann: the viewer's right has no values, and no stops.
  EXPECT_TRUE(p.right_neumann);
  EXPECT_TRUE(p.right.empty());
  EXPECT_EQ(p.blur, (std::vector<BlurStop>{{0.0, 2.0}}));
  EXPECT_EQ(p.kept_attributes, (std::vector<KeptAttribute>{{"lifetime", "32"}}));
}

TEST(SceneXml, ReportsSkippedPoissonCurvesAndMeshes) {
  const SceneDocument scene = read_ok(kScene);
  EXPECT_EQ(scene.report.skipped,
            (std::vector<std::string>{"skipped 2 Poisson curves (not supported)",
                                      "skipped 1 gradient mesh (not supported)"}));
}

TEST(SceneXml, EmptySkippedSetsAreNotReported) {
  std::string text = replaced(kScene, R"(    <poisson_curve nb_control_points="4"/>
)",
                              "");
  text = replaced(text, R"(    <mesh nb_rows="1" nb_cols="1"/>
)",
                  "");
  EXPECT_TRUE(read_ok(text).report.skipped.empty());
}

TEST(SceneXml, UnknownTopLevelElementIsReportedWithItsLine) {
  const SceneDocument scene = read_ok(replaced(kScene, "</scene>", "  <sparkles/>\n</scene>"));
  ASSERT_EQ(scene.report.skipped.size(), 3u);
  EXPECT_EQ(scene.report.skipped[2], "skipped <sparkles> at line 31 (unknown element)");
}

TEST(SceneXml, SceneWithoutCurvesIsAnEmptyDocument) {
  const SceneDocument scene = read_ok(
      "<!DOCTYPE SceneXML>\n<scene image_width=\"8\" image_height=\"8\">\n"
      "<mesh_set><mesh/><mesh/></mesh_set></scene>");
  EXPECT_TRUE(scene.document.paths.empty());
  EXPECT_EQ(scene.report.skipped,
            (std::vector<std::string>{"skipped 2 gradient meshes (not supported)"}));
}

TEST(SceneXml, ErrorsNameFileLineCurveAndProblem) {
  expect_error(parse_scene_xml(replaced(kScene, R"(<control_point x="30" y="20"/>)",
                                        R"(<control_point x="30" y="abc"/>)"),
                               "scene.xml"),
               {"scene.xml:9:", "curve 1, control point 2: attribute 'y' is not a number ('abc')"});
  expect_error(parse_scene_xml(replaced(kScene, R"(G="100")", R"(G="256")"), "scene.xml"),
               {"scene.xml:14:", "right colour 1", "G = 256 is outside 0..255"});
  expect_error(parse_scene_xml(replaced(kScene, R"(image_width="200")", ""), "scene.xml"),
               {"scene.xml:2:", "<scene> has no attribute 'image_width'"});
  expect_error(
      parse_scene_xml(replaced(kScene, "</curve_set>", "</curve_set><curve_set/>"), "scene.xml"),
      {"scene.xml:23:", "more than one <curve_set>"});
}

TEST(SceneXml, CurveSetXmlIsNotAScene) {
  expect_error(parse_scene_xml(testing::kOneCurve, "one.xml"),
               {"one.xml:2:", "root element is <curve_set>", "expected <scene>", "SceneXML"});
}

TEST(SceneXml, CrlfReadsLikeLf) {
  expect_same_document(read_ok(replaced(kScene, "\n", "\r\n")).document, read_ok(kScene).document,
                       0.0);
}

// ---------------------------------------------------------------------------------------------
// The shared data.

// pepper.xml is poivron with x/y swapped, left/right swapped, R/B swapped, moved by 10 px, plus a
// bite (a few curves reshaped or replaced) and a gradient-mesh background. Checked by hand: the
// attribute called y in pepper is the row, and pepper's rows are poivron's rows + 10, i.e. the
// shift is +10 in display y; its coordinates are rounded to 4 decimals.
TEST(SceneXml, PepperIsPoivronShiftedTenPixelsDown) {
  const path pepper_file = testing::kTestData / "scenes/pepper.xml";
  Result<Document> poivron =
      parse_curveset_xml(slurp(kDataDir / "examples/poivron.xml"), "poivron.xml");
  ASSERT_TRUE(poivron.ok()) << poivron.error().message;
  const SceneDocument pepper = read_ok(slurp(pepper_file), "pepper.xml");
  EXPECT_EQ(pepper.document.width, 512);
  EXPECT_EQ(pepper.document.height, 512);
  EXPECT_EQ(pepper.document.paths.size(), 36u);

  const Vec2 shift{0.0, 10.0};
  auto matches = [&](const Path& a, const Path& b) {  // a from pepper, b from poivron
    if (a.points.size() != b.points.size()) return false;
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      const Vec2 d = a.points[k] - (b.points[k] + shift);
      if (std::abs(d.x) > 1e-4 || std::abs(d.y) > 1e-4) return false;
    }
    return true;
  };
  int matched = 0;
  for (const Path& a : pepper.document.paths) {
    const auto it = std::find_if(poivron->paths.begin(), poivron->paths.end(),
                                 [&](const Path& b) { return matches(a, b); });
    if (it == poivron->paths.end()) continue;  // bitten
    ++matched;
    SCOPED_TRACE("poivron path " + std::to_string(it - poivron->paths.begin()));
    // Same colours on the same side once both files' conventions are undone.
    if (!a.left_neumann) EXPECT_EQ(a.left, it->left);
    if (!a.right_neumann) EXPECT_EQ(a.right, it->right);
    EXPECT_EQ(a.blur, it->blur);
  }
  EXPECT_GE(matched, 25);
  // A shift in display x instead would match nothing: the axes really are swapped.
  int matched_in_x = 0;
  for (const Path& a : pepper.document.paths) {
    for (const Path& b : poivron->paths) {
      Path moved = b;
      for (Vec2& q : moved.points) q = q + Vec2{10.0, -10.0};  // net shift (10, 0)
      matched_in_x += matches(a, moved) ? 1 : 0;
    }
  }
  EXPECT_EQ(matched_in_x, 0);

  // The first curve's file left set is Neumann: the viewer's right after the swap.
  EXPECT_TRUE(pepper.document.paths[0].right_neumann);
  EXPECT_EQ(pepper.document.paths[0].left.at(0).color, (Rgb{181, 59, 46}));
  EXPECT_EQ(pepper.report.skipped,
            (std::vector<std::string>{"skipped 3 Poisson curves (not supported)",
                                      "skipped 1 gradient mesh (not supported)"}));
}

TEST(SceneXml, EverySharedSceneReadsAndSurvivesSavingAsCurveSetXml) {
  const path folder = testing::kTestData / "scenes";
  int files = 0;
  for (const auto& entry : testing::fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".xml" || !testing::has_doctype(entry.path(), "SceneXML")) {
      continue;
    }
    ++files;
    SCOPED_TRACE(entry.path().string());
    const SceneDocument scene = read_ok(slurp(entry.path()), entry.path().filename().string());
    EXPECT_FALSE(scene.document.paths.empty());
    Result<Document> back = parse_curveset_xml(write_curveset_xml(scene.document), "written.xml");
    ASSERT_TRUE(back.ok()) << back.error().message;
    expect_same_document(*back, scene.document);
  }
  EXPECT_EQ(files, 8);
}

}  // namespace
}  // namespace dcshape
