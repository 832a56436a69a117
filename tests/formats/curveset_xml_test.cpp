// CurveSetXML: reading the bundled and shared data, conventions, stop handling, the writer and
// round trips. Bad input is in curveset_xml_errors_test.cpp.
#include "dcshape/formats/curveset_xml.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::expect_same_document;
using testing::kDataDir;
using testing::kOneCurve;
using testing::kSharedDatasets;
using testing::replaced;
using testing::slurp;
using testing::total_segments;
using testing::fs::path;

Document read_ok(const std::string& text, const std::string& name = "test.xml") {
  Result<Document> r = parse_curveset_xml(text, name);
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? std::move(r).value() : Document{};
}

Document read_file_ok(const path& file) {
  const std::string text = slurp(file);
  EXPECT_FALSE(text.empty()) << file;
  return read_ok(text, file.filename().string());
}

// ---------------------------------------------------------------------------------------------
// Bundled examples against values read off the raw files.

TEST(CurveSetXml, PoivronHasThePapersCounts) {
  const Document doc = read_file_ok(kDataDir / "examples/poivron.xml");
  EXPECT_EQ(doc.paths.size(), 38u);
  EXPECT_EQ(total_segments(doc), 109);
  EXPECT_EQ(doc.width, 512);
  EXPECT_EQ(doc.height, 512);
}

TEST(CurveSetXml, PoivronFirstPointAndColourFollowTheConventions) {
  const Document doc = read_file_ok(kDataDir / "examples/poivron.xml");
  ASSERT_FALSE(doc.paths.empty());
  const Path& p = doc.paths[0];
  // File: <control_point x="122.3125" y="310.5" />; x is the row.
  EXPECT_EQ(p.points[0], Vec2(310.5, 122.3125));
  EXPECT_EQ(p.points.size(), 22u);
  // File: <left_color G="59" R="46" globalID="0" B="181" />; R holds blue.
  ASSERT_EQ(p.left.size(), 13u);
  EXPECT_EQ(p.left[0].u, 0.0);
  EXPECT_EQ(p.left[0].color, (Rgb{181, 59, 46}));
  // File: <right_color G="249" R="250" globalID="0" B="251" />.
  ASSERT_EQ(p.right.size(), 12u);
  EXPECT_EQ(p.right[0].color, (Rgb{251, 249, 250}));
  ASSERT_EQ(p.blur.size(), 2u);
  EXPECT_EQ(p.kept_attributes, (std::vector<KeptAttribute>{{"lifetime", "32"}}));
  EXPECT_TRUE(p.kept_elements.empty());
  EXPECT_FALSE(p.left_neumann || p.right_neumann);
}

TEST(CurveSetXml, LadyBugAndFlowerRead) {
  const Document lady_bug = read_file_ok(kDataDir / "examples/lady_bug.xml");
  EXPECT_EQ(lady_bug.paths.size(), 71u);
  EXPECT_EQ(total_segments(lady_bug), 150);
  const Document flower = read_file_ok(kDataDir / "examples/flower.xml");
  EXPECT_EQ(flower.paths.size(), 281u);
  EXPECT_EQ(total_segments(flower), 338);
  EXPECT_EQ(flower.width, 512);
  EXPECT_EQ(flower.paths[0].kept_attributes, (std::vector<KeptAttribute>{{"lifetime", "40"}}));
}

// ---------------------------------------------------------------------------------------------
// Conventions and stops.

TEST(CurveSetXml, OneCurveConventions) {
  const Document doc = read_ok(kOneCurve);
  EXPECT_EQ(doc.width, 300);  // columns
  EXPECT_EQ(doc.height, 200);
  ASSERT_EQ(doc.paths.size(), 1u);
  const Path& p = doc.paths[0];
  EXPECT_EQ(p.points, (std::vector<Vec2>{{20, 10}, {30, 11}, {40, 12}, {50, 13}}));
  EXPECT_EQ(p.left, (std::vector<ColorStop>{{0.0, {181, 59, 46}}}));
  EXPECT_EQ(p.right, (std::vector<ColorStop>{{1.0, {251, 249, 250}}}));
  EXPECT_EQ(p.blur, (std::vector<BlurStop>{{0.0, 1.5}}));
}

TEST(CurveSetXml, UnsortedStopsAreSortedStablyAndRepeatedIdsKeepFileOrder) {
  // m = 2. IDs 20, 10 (red), 0, 10 (green): sorted 0, 10 red, 10 green, 20 — a step at u = 1.
  std::string text = replaced(kOneCurve, R"(   <control_point x="13" y="50" />)",
                              R"(   <control_point x="13" y="50" />
   <control_point x="14" y="60" />
   <control_point x="15" y="70" />
   <control_point x="16" y="80" />)");
  text = replaced(text, R"(   <left_color G="59" R="46" globalID="0" B="181" />)",
                  R"(   <left_color G="0" R="0" globalID="20" B="3" />
   <left_color G="0" R="0" globalID="10" B="255" />
   <left_color G="0" R="0" globalID="0" B="1" />
   <left_color G="255" R="0" globalID="10" B="0" />)");
  const Document doc = read_ok(text);
  const Path& p = doc.paths.at(0);
  ASSERT_EQ(p.segment_count(), 2);
  EXPECT_EQ(p.left,
            (std::vector<ColorStop>{
                {0.0, {1, 0, 0}}, {1.0, {255, 0, 0}}, {1.0, {0, 255, 0}}, {2.0, {3, 0, 0}}}));
}

TEST(CurveSetXml, GlobalIdBeyondTheEndClampsAndNegativeClampsToZero) {
  std::string text = replaced(kOneCurve, R"(globalID="10" B="251")", R"(globalID="35" B="251")");
  text = replaced(text, R"(<best_scale value="1.5" globalID="0" />)",
                  R"(<best_scale value="1.5" globalID="-4" />)");
  const Document doc = read_ok(text);
  EXPECT_EQ(doc.paths[0].right.at(0).u, 1.0);  // m = 1
  EXPECT_EQ(doc.paths[0].blur.at(0).u, 0.0);
}

TEST(CurveSetXml, FractionalGlobalIdIsTenthsOfASegment) {
  const Document doc =
      read_ok(replaced(kOneCurve, R"(globalID="10" B="251")", R"(globalID="3.5" B="251")"));
  EXPECT_DOUBLE_EQ(doc.paths[0].right.at(0).u, 0.35);
}

TEST(CurveSetXml, CrlfReadsLikeLf) {
  const std::string crlf = replaced(kOneCurve, "\n", "\r\n");
  expect_same_document(read_ok(crlf), read_ok(kOneCurve), 0.0);
}

TEST(CurveSetXml, CountsAreHintsAndChildrenAreCounted) {
  std::string text = replaced(kOneCurve, R"(nb_control_points="4")", R"(nb_control_points="99")");
  text = replaced(text, R"(nb_curves="1")", R"(nb_curves="7")");
  const Document doc = read_ok(text);
  EXPECT_EQ(doc.paths.size(), 1u);
  EXPECT_EQ(doc.paths[0].points.size(), 4u);
}

TEST(CurveSetXml, SurroundingWhitespaceAndPlusSignInNumbersAreAccepted) {
  const Document doc = read_ok(replaced(kOneCurve, R"(x="12" y="40")", R"(x=" +12 " y="	4e1 ")"));
  EXPECT_EQ(doc.paths[0].points[2], Vec2(40, 12));
}

TEST(CurveSetXml, MissingSetsGiveEmptyStops) {
  std::string text = replaced(kOneCurve, R"(   <right_color G="249" R="250" globalID="10" B="251" />
)",
                              "");
  text = replaced(text, R"(  <blur_points_set>
   <best_scale value="1.5" globalID="0" />
  </blur_points_set>
)",
                  "");
  const Document doc = read_ok(text);
  EXPECT_TRUE(doc.paths[0].right.empty());
  EXPECT_TRUE(doc.paths[0].blur.empty());
}

TEST(CurveSetXml, GlobalLenAndLifetimeAreKeptInFileOrder) {
  const path file = testing::kTestData / "orzan/gm_cup.xml";
  // <curve nb_control_points="7" nb_left_colors="2" global_len="86" ... lifetime="40" >
  const Document doc = read_file_ok(file);
  ASSERT_FALSE(doc.paths.empty());
  EXPECT_EQ(doc.paths[0].kept_attributes,
            (std::vector<KeptAttribute>{{"global_len", "86"}, {"lifetime", "40"}}));
}

TEST(CurveSetXml, UnknownAttributesAndElementsAreKeptInFileOrder) {
  std::string text =
      replaced(kOneCurve, R"(lifetime="32" >)",
               R"(lifetime="32" global_len="12.75" use_endcap="1" connects="3 &amp; 4" >)");
  text = replaced(text, R"(nb_curves="1" >)", R"(nb_curves="1" author="me" >)");
  text = replaced(text, R"(  </blur_points_set>
)",
                  R"(  </blur_points_set>
  <weight_set>
   <weight globalID="0" w="20" />
   <weight globalID="10" w="1.5" />
  </weight_set>
  <weight_degree_set note="a &lt; b"><weight_degree globalID="0" w="0.9"/></weight_degree_set>
)");
  const Document doc = read_ok(text);
  EXPECT_EQ(doc.kept_attributes, (std::vector<KeptAttribute>{{"author", "me"}}));
  const Path& p = doc.paths[0];
  EXPECT_EQ(p.kept_attributes, (std::vector<KeptAttribute>{{"lifetime", "32"},
                                                           {"global_len", "12.75"},
                                                           {"use_endcap", "1"},
                                                           {"connects", "3 & 4"}}));
  // Stored as pugixml prints them raw: no whitespace between elements, no space before "/>".
  const std::vector<std::string> expected = {
      R"(<weight_set><weight globalID="0" w="20"/><weight globalID="10" w="1.5"/>)"
      R"(</weight_set>)",
      R"(<weight_degree_set note="a &lt; b"><weight_degree globalID="0" w="0.9"/>)"
      R"(</weight_degree_set>)"};
  EXPECT_EQ(p.kept_elements, expected);
}

TEST(CurveSetXml, NeumannExtensionReadsAsASideWithoutValues) {
  const Document doc =
      read_ok(replaced(kOneCurve, "<left_colors_set>", R"(<left_colors_set boundary="Neumann">)"));
  EXPECT_TRUE(doc.paths[0].left_neumann);
  EXPECT_TRUE(doc.paths[0].left.empty());
  EXPECT_FALSE(doc.paths[0].right_neumann);
}

TEST(CurveSetXml, DeeplyNestedExtensionElementDoesNotExhaustTheStack) {
  constexpr int kDepth = 200'000;
  std::string nested;
  for (int i = 0; i < kDepth; ++i) nested += "<a>";
  for (int i = 0; i < kDepth; ++i) nested += "</a>";
  const std::string text =
      replaced(kOneCurve, "  <control_points_set>", nested + "<control_points_set>");
  const Document doc = read_ok(text);
  ASSERT_EQ(doc.paths[0].kept_elements.size(), 1u);
  // Kept raw, with the innermost <a></a> printed as <a/>; and it survives a round trip.
  EXPECT_EQ(doc.paths[0].kept_elements[0].size(), nested.size() - 3);
  Result<Document> back = parse_curveset_xml(write_curveset_xml(doc), "deep.xml");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->paths[0].kept_elements, doc.paths[0].kept_elements);
  // Also when the deep part sits where nothing is read (skipped at the top level).
  EXPECT_TRUE(
      parse_curveset_xml(replaced(kOneCurve, "</curve_set>", nested + "</curve_set>"), "deep.xml")
          .ok());
}

// ---------------------------------------------------------------------------------------------
// The writer.

TEST(CurveSetXmlWriter, StartsWithTheDoctypeAndRecomputesCounts) {
  std::string text = replaced(kOneCurve, R"(nb_control_points="4")", R"(nb_control_points="99")");
  text = replaced(text, R"(nb_curves="1")", R"(nb_curves="7")");
  const std::string out = write_curveset_xml(read_ok(text));
  EXPECT_EQ(out.rfind("<!DOCTYPE CurveSetXML>\n<curve_set ", 0), 0u) << out.substr(0, 80);
  EXPECT_NE(out.find(R"(image_width="300" image_height="200" nb_curves="1")"), std::string::npos);
  EXPECT_NE(out.find(R"(nb_control_points="4" nb_left_colors="1" nb_right_colors="1" )"
                     R"(nb_blur_points="1" lifetime="32")"),
            std::string::npos)
      << out;
  // The file conventions come back: x = row, R = blue, globalID in tenths.
  EXPECT_NE(out.find(R"(<control_point x="10" y="20" />)"), std::string::npos) << out;
  EXPECT_NE(out.find(R"(<left_color G="59" R="46" globalID="0" B="181" />)"), std::string::npos);
  EXPECT_NE(out.find(R"(<right_color G="249" R="250" globalID="10" B="251" />)"),
            std::string::npos);
  EXPECT_EQ(out.find('\r'), std::string::npos);
}

Document one_segment_document() {
  Document doc;
  doc.width = 64;
  doc.height = 48;
  Path p;
  p.points = {{0.1, 1.0 / 3.0}, {-0.0, 1e-300}, {123456789.125, -2.5}, {7, 8}};
  p.left = {{0.3, {12.5, 0, 255}}, {0.7, {1, 2, 3}}};
  p.right = {{0.123456789, {0, 0, 0}}};
  p.blur = {{1.0, 0.25}};
  doc.paths.push_back(p);
  return doc;
}

TEST(CurveSetXmlWriter, PrintsIntegersAsIntegersAndGlobalIdNearIntegerAsInteger) {
  const std::string out = write_curveset_xml(one_segment_document());
  // u = 0.3 gives 10·u = 3.0000000000000004: printed as 3. Colours: 12.5 stays a decimal.
  EXPECT_NE(out.find(R"(<left_color G="0" R="255" globalID="3" B="12.5" />)"), std::string::npos)
      << out;
  EXPECT_NE(out.find(R"(globalID="7")"), std::string::npos);
  EXPECT_NE(out.find(R"(globalID="1.23456789")"), std::string::npos);
  EXPECT_NE(out.find(R"(<control_point x="-2.5" y="123456789.125" />)"), std::string::npos);
  EXPECT_EQ(out.find("e+"), std::string::npos) << "whole numbers are not printed in exponent form";
}

TEST(CurveSetXmlWriter, WriteThenReadGivesTheSameDocument) {
  const Document doc = one_segment_document();
  ReadLimits limits;
  limits.max_abs_coordinate = 1e9;
  Result<Document> back = parse_curveset_xml(write_curveset_xml(doc), "mem.xml", limits);
  ASSERT_TRUE(back.ok()) << back.error().message;
  expect_same_document(*back, doc);
  // Coordinates and colours are exact, not merely close.
  EXPECT_EQ(back->paths[0].points, doc.paths[0].points);
  EXPECT_EQ(back->paths[0].left[0].color, doc.paths[0].left[0].color);
}

TEST(CurveSetXmlWriter, KeptAttributesAreEscaped) {
  Document doc = one_segment_document();
  doc.paths[0].points[2] = {3, 4};
  doc.kept_attributes = {{"note", "a<b & \"c\"\n\td"}};
  doc.paths[0].kept_attributes = {{"lifetime", "32"}, {"x_extra", "'>'"}};
  // Kept elements are stored as pugixml prints them raw (no added whitespace, no space in "/>").
  doc.paths[0].kept_elements = {R"(<weight_set><weight globalID="0" w="20"/></weight_set>)"};
  Result<Document> back = parse_curveset_xml(write_curveset_xml(doc), "mem.xml");
  ASSERT_TRUE(back.ok()) << back.error().message;
  expect_same_document(*back, doc);
}

TEST(CurveSetXmlWriter, NeumannSidesRoundTrip) {
  Document doc = one_segment_document();
  doc.paths[0].points[2] = {3, 4};
  doc.paths[0].right_neumann = true;
  doc.paths[0].right.clear();
  const std::string out = write_curveset_xml(doc);
  EXPECT_NE(out.find(R"(<right_colors_set boundary="Neumann" />)"), std::string::npos) << out;
  Result<Document> back = parse_curveset_xml(out, "mem.xml");
  ASSERT_TRUE(back.ok()) << back.error().message;
  expect_same_document(*back, doc);
}

// ---------------------------------------------------------------------------------------------
// Round trips over real data.

// Reads `file`, writes, reads again: same document; writing again gives the same text.
void expect_round_trip(const path& file) {
  SCOPED_TRACE(file.string());
  const std::string text = slurp(file);
  Result<Document> first = parse_curveset_xml(text, file.filename().string());
  ASSERT_TRUE(first.ok()) << first.error().message;
  const std::string written = write_curveset_xml(*first);
  Result<Document> second = parse_curveset_xml(written, "rewritten " + file.filename().string());
  ASSERT_TRUE(second.ok()) << second.error().message;
  expect_same_document(*first, *second);
  EXPECT_EQ(write_curveset_xml(*second), written);
}

TEST(CurveSetXmlRoundTrip, BundledExamples) {
  for (const char* name : {"poivron.xml", "lady_bug.xml", "flower.xml"}) {
    expect_round_trip(kDataDir / "examples" / name);
  }
}

TEST(CurveSetXmlRoundTrip, EveryBundledCurveSetXmlFileAndTheSharedDatasetsWhenPresent) {
  // The bundled files always (data/examples, tests/data); the shared datasets as an extra.
  std::vector<path> files;
  auto collect = [&](const path& root) {
    for (const auto& entry : testing::fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().extension() == ".xml" &&
          testing::has_doctype(entry.path(), "CurveSetXML"))
        files.push_back(entry.path());
  };
  collect(kDataDir / "examples");
  collect(testing::kTestData);
  EXPECT_GE(files.size(), 25u);
  if (testing::fs::is_directory(kSharedDatasets)) collect(kSharedDatasets);
  std::printf("round trip of %zu CurveSetXML files\n", files.size());
  for (const path& f : files) expect_round_trip(f);
}

TEST(CurveSetXmlRoundTrip, SyntheticFilesWithWrongCountsAndExtensionElements) {
  const path synthetic = testing::kTestData / "synthetic";
  // weight_demo.xml says nb_curves="1" but holds 3 curves, each with a wrong
  // nb_control_points, a <weight_set> and a <weight_degree_set>.
  const Document doc = read_file_ok(synthetic / "weight_demo.xml");
  ASSERT_EQ(doc.paths.size(), 3u);
  EXPECT_EQ(doc.paths[0].points.size(), 7u);
  EXPECT_EQ(doc.paths[1].points.size(), 4u);
  ASSERT_EQ(doc.paths[0].kept_elements.size(), 2u);
  EXPECT_EQ(doc.paths[0].kept_elements[0].rfind("<weight_set>", 0), 0u);
  EXPECT_EQ(doc.paths[0].kept_elements[1].rfind("<weight_degree_set>", 0), 0u);
  // PortalDemo.xml: nb_curves="1" for 5 curves, which carry use_endcap and (from the third on)
  // connects.
  const Document portal = read_file_ok(synthetic / "PortalDemo.xml");
  EXPECT_EQ(portal.paths.size(), 5u);
  EXPECT_EQ(
      portal.paths.at(2).kept_attributes,
      (std::vector<KeptAttribute>{{"lifetime", "32"}, {"use_endcap", "false"}, {"connects", "3"}}));
  expect_round_trip(synthetic / "weight_demo.xml");
  expect_round_trip(synthetic / "endcap.xml");
  expect_round_trip(synthetic / "PortalDemo.xml");
}

}  // namespace
}  // namespace dcshape

namespace dcshape {
namespace {

// Groups ride on each <curve> as dcshape_groups; a file without the attribute has none, and
// adding it changes nothing else that a reader sees (every bundled example and test file).
TEST(CurveSetXml, GroupsRoundTripAndChangeNothingElse) {
  int files = 0;
  for (const auto& dir : {testing::kDataDir / "examples", testing::kTestData})
    for (const auto& entry : testing::fs::recursive_directory_iterator(dir)) {
      if (entry.path().extension() != ".xml") continue;
      const std::string text = testing::slurp(entry.path());
      if (text.find("CurveSetXML") == std::string::npos && text.find("<curve_set") == std::string::npos) continue;
      Result<Document> plain = parse_curveset_xml(text, entry.path().filename().string());
      if (!plain) continue;  // the error fixtures
      ++files;
      for (const Path& p : plain->paths) EXPECT_TRUE(p.groups.empty()) << entry.path();
      Document grouped = *plain;
      for (std::size_t p = 0; p < grouped.paths.size(); p += 3) grouped.paths[p].groups = {"every third", "a & <b>"};
      Result<Document> back = parse_curveset_xml(write_curveset_xml(grouped), "grouped.xml");
      ASSERT_TRUE(back.ok()) << back.error().message;
      EXPECT_EQ(back->paths.size(), grouped.paths.size());
      for (std::size_t p = 0; p < grouped.paths.size(); ++p) EXPECT_EQ(back->paths[p].groups, grouped.paths[p].groups);
      for (Path& p : back->paths) p.groups.clear();
      Result<Document> plain_back = parse_curveset_xml(write_curveset_xml(*plain), "plain.xml");
      ASSERT_TRUE(plain_back.ok());
      EXPECT_TRUE(*back == *plain_back) << entry.path() << ": the groups changed what else is read";
    }
  EXPECT_GE(files, 7);
  // Spaces, empty names and repeats are tidied on read.
  const std::string one = testing::replaced(testing::kOneCurve, "lifetime=\"32\"", "dcshape_groups=\" a, b,,a \"");
  Result<Document> d = parse_curveset_xml(one, "one.xml");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->paths[0].groups, (std::vector<std::string>{"a", "b"}));
  EXPECT_NE(write_curveset_xml(*d).find("dcshape_groups=\"a,b\""), std::string::npos);
}

}  // namespace
}  // namespace dcshape
