// Failures of the XML readers found with the fuzz targets (fuzz/curveset_xml_fuzz.cpp,
// fuzz/scene_xml_fuzz.cpp) and their checks, reduced by hand to what triggered each one. Each
// test failed before its fix.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/formats/scene_xml.h"
#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::kOneCurve;
using testing::replaced;

// A 100 × 90 SceneXML scene of one four-point curve, with these attributes on <curve_set> and
// (each with its leading space) on <curve>.
std::string one_curve_scene(const std::string& curve_set_attributes, const std::string& curve_attributes) {
  return "<!DOCTYPE SceneXML>\n<scene image_width=\"100\" image_height=\"90\">\n <curve_set " + curve_set_attributes +
         ">\n  <curve" + curve_attributes + R"(><control_points_set>
   <control_point x="1" y="2"/><control_point x="3" y="4"/>
   <control_point x="5" y="6"/><control_point x="7" y="8"/>
  </control_points_set></curve>
 </curve_set>
</scene>
)";
}

Document read_regression_case(const std::string& text) {
  Result<Document> r = parse_curveset_xml(text, "fuzz.xml");
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(r).value() : Document{};
}

// An unknown element whose text is whitespace written as character references: it was kept as
// raw whitespace, which the next read dropped, so the first and second saves differed.
TEST(XmlFuzzRegression, KeptElementWithEscapedWhitespaceSurvivesEverySave) {
  const std::string text =
      replaced(kOneCurve, "  <blur_points_set>",
               "  <weight_set><weight w=\"1\"/>&#10;  <weight w=\"2\"/></weight_set>\n"
               "  <note>a&#13;b&#13;&#10;c</note>\n"
               "  <blur_points_set>");
  const Document first = read_regression_case(text);
  ASSERT_EQ(first.paths[0].kept_elements.size(), 2u);
  const Document second = read_regression_case(write_curveset_xml(first));
  EXPECT_EQ(second.paths[0].kept_elements, first.paths[0].kept_elements);
  EXPECT_EQ(write_curveset_xml(second), write_curveset_xml(first));
}

// A SceneXML <curve_set> with canvas attributes of its own: they were kept, and the CurveSetXML
// written from the scene then had image_width and image_height twice on its root, which XML
// forbids (the reader itself did not notice, and read back a different document).
TEST(XmlFuzzRegression, SceneCurveSetCanvasAttributesAreNotWrittenTwice) {
  const std::string scene = one_curve_scene(R"(nb_curves="1" image_width="7" image_height="8" author="me")", "");
  Result<SceneDocument> read = parse_scene_xml(scene, "fuzz.xml");
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->document.kept_attributes, (std::vector<KeptAttribute>{{"author", "me"}}));
  const std::string written = write_curveset_xml(read->document);
  EXPECT_NE(
      written.find(R"(<curve_set image_width="100" image_height="90" nb_curves="1" author="me" dcshape_junctions="1">)"),
      std::string::npos)
      << written;
  const Document back = read_regression_case(written);
  EXPECT_EQ(back.width, 100);
  EXPECT_EQ(back.kept_attributes, read->document.kept_attributes);

  // Kept attributes that a program put there under a name the writer owns are left out too.
  Document doc = back;
  doc.kept_attributes.emplace_back("nb_curves", "12");
  doc.paths[0].kept_attributes.emplace_back("nb_control_points", "3");
  EXPECT_EQ(write_curveset_xml(doc), written);
}

// pugixml accepts an attribute twice on one element; the reader read the first, kept or wrote
// both, and so saved files that other XML readers refuse. It is now an error, with the line.
TEST(XmlFuzzRegression, RepeatedAttributeIsNotWellFormed) {
  testing::expect_error(
      parse_curveset_xml(replaced(kOneCurve, R"(lifetime="32")", R"(lifetime="32" lifetime="1")"),
                         "bad.xml"),
      {"bad.xml:3:", "not well-formed XML", "attribute 'lifetime' appears twice in <curve>"});
  testing::expect_error(
      parse_curveset_xml(replaced(kOneCurve, R"(<control_point x="12" y="40" />)",
                                  "<control_point x=\"12\"\n y=\"40\" x=\"0\" />"),
                         "bad.xml"),
      {"bad.xml:8:", "attribute 'x' appears twice in <control_point>"});
  // Also in parts that are not read: the file is not XML.
  testing::expect_error(
      parse_curveset_xml(
          replaced(kOneCurve, "</curve_set>", "<extra a=\"1\" a=\"1\"/></curve_set>"), "bad.xml"),
      {"bad.xml:20:", "attribute 'a' appears twice in <extra>"});
  testing::expect_error(
      parse_scene_xml("<scene image_width=\"4\" image_height=\"4\" image_width=\"4\"/>", "bad.xml"),
      {"bad.xml:1:", "attribute 'image_width' appears twice in <scene>"});
}

// Each skipped element is reported with its line, and each line number was counted from the
// start of the file: quadratic, 10^5 unknown elements in half a megabyte took 6 s in dcshape
// info (found by reading the reader while writing the fuzz targets, whose inputs are too small
// to show it). Now the lines are counted once, in file order.
TEST(XmlFuzzRegression, ManySkippedElementsTakeLinearTime) {
  constexpr int kElements = 400'000;
  std::string text = "<!DOCTYPE CurveSetXML>\n<curve_set image_width=\"10\" image_height=\"10\">\n";
  for (int i = 0; i < kElements; ++i) text += "<x/>\n";
  text += "</curve_set>\n";
  const auto start = std::chrono::steady_clock::now();
  const Result<LoadedDocument> r = parse_document(text, "many.xml");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->warnings.size(), std::size_t(kElements));
  EXPECT_EQ(r->warnings.front(), "many.xml:3: skipped <x> (unknown element)");
  EXPECT_EQ(r->warnings.back(),
            "many.xml:" + std::to_string(kElements + 2) + ": skipped <x> (unknown element)");
  // Counting each line from the start, half as many elements took 65 s (-O1); now 0.6 s.
  EXPECT_LT(seconds, 10.0);
  // Line numbers asked out of order are still right (the error after the skipped elements).
  testing::expect_error(
      parse_curveset_xml(replaced(text, "</curve_set>", "<curve/></curve_set>"), "many.xml"),
      {"many.xml:" + std::to_string(kElements + 3) + ":", "curve 1"});
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// The writer left out every kept attribute named like a junction attribute, on any element: a
// <curve> with dcshape_junctions (the root's name) lost it at the first save, so that the
// document read back differed (found by fuzz/scene_xml_fuzz.cpp). Names are now left out only
// where the writer writes them itself.
TEST(XmlFuzzRegression, JunctionNamesOnTheOtherElementSurviveASave) {
  const std::string text = replaced(replaced(testing::kOneCurve, R"(lifetime="32")", R"(lifetime="32" dcshape_junctions="13")"),
                                    "<curve_set ", R"(<curve_set dcshape_start="4" )");
  const Document first = read_regression_case(text);
  ASSERT_EQ(first.paths[0].kept_attributes.size(), 2u);
  const Document second = read_regression_case(write_curveset_xml(first));
  EXPECT_EQ(second.paths[0].kept_attributes, first.paths[0].kept_attributes);
  EXPECT_EQ(second.kept_attributes, first.kept_attributes);
  EXPECT_EQ(write_curveset_xml(second), write_curveset_xml(first));

  const std::string scene = one_curve_scene(R"(nb_curves="1")", R"( dcshape_junctions="13")");
  Result<SceneDocument> read = parse_scene_xml(scene, "fuzz.xml");
  ASSERT_TRUE(read.ok()) << read.error().message;
  const Document back = read_regression_case(write_curveset_xml(read->document));
  EXPECT_EQ(back.paths[0].kept_attributes, read->document.paths[0].kept_attributes);
}

}  // namespace
}  // namespace dcshape
