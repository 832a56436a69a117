// CurveSetXML: every kind of bad input gives an Error naming the file, the line and the problem,
// and nothing crashes or reads past the input.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "dcshape/formats/curveset_xml.h"
#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::expect_error;
using testing::kOneCurve;
using testing::replaced;

Result<Document> parse(const std::string& text, const ReadLimits& limits = {}) {
  return parse_curveset_xml(text, "bad.xml", limits);
}

// kOneCurve with `from` replaced by `to`.
Result<Document> parse_edited(std::string_view from, std::string_view to,
                              const ReadLimits& limits = {}) {
  return parse(replaced(kOneCurve, from, to), limits);
}

TEST(CurveSetXmlErrors, TheTestInputIsValid) { EXPECT_TRUE(parse(kOneCurve).ok()); }

// ---------------------------------------------------------------------------------------------
// The file as a whole.

TEST(CurveSetXmlErrors, EmptyFile) {
  expect_error(parse(""), {"bad.xml:1:", "empty"});
  expect_error(parse(" \r\n\t\n"), {"bad.xml:1:", "empty"});
  expect_error(parse("\xEF\xBB\xBF"), {"bad.xml:1:", "empty"});
}

TEST(CurveSetXmlErrors, NotWellFormedXmlGivesPugixmlsReasonAndTheLine) {
  expect_error(parse_edited("  </control_points_set>", "  </control_point_set>"),
               {"bad.xml:9:", "not well-formed XML", "mismatch"});
  expect_error(
      parse_edited(R"(<control_point x="11" y="30" />)", R"(<control_point x="11" y=30 />)"),
      {"bad.xml:6:", "not well-formed XML"});
  expect_error(parse("<!DOCTYPE CurveSetXML>\n<!-- only a comment -->\n"),
               {"bad.xml:", "not well-formed XML"});
}

TEST(CurveSetXmlErrors, TruncatedFile) {
  const std::string text = kOneCurve.substr(0, kOneCurve.find("  <left_colors_set>"));
  expect_error(parse(text), {"bad.xml:", "not well-formed XML"});
}

TEST(CurveSetXmlErrors, WrongRootElement) {
  std::string text = replaced(kOneCurve, "<curve_set ", "<scene ");
  text = replaced(text, "</curve_set>", "</scene>");
  expect_error(parse(text), {"bad.xml:2:", "root element is <scene>", "expected <curve_set>"});
  expect_error(parse("<svg width=\"3\"/>"), {"bad.xml:1:", "<svg>"});
}

TEST(CurveSetXmlErrors, SecondRootElement) {
  expect_error(parse(kOneCurve + "<curve_set image_width=\"3\" image_height=\"3\"/>\n"),
               {"bad.xml:21:", "second root element"});
}

// ---------------------------------------------------------------------------------------------
// The canvas.

TEST(CurveSetXmlErrors, MissingCanvasSize) {
  expect_error(parse_edited(R"(image_width="300" )", ""),
               {"bad.xml:2:", "<curve_set> has no attribute 'image_width'"});
}

TEST(CurveSetXmlErrors, NonNumericCanvasSize) {
  expect_error(parse_edited(R"(image_height="200")", R"(image_height="200px")"),
               {"bad.xml:2:", "'image_height' is not a number ('200px')"});
}

TEST(CurveSetXmlErrors, ZeroOrNegativeCanvasSize) {
  expect_error(parse_edited(R"(image_width="300")", R"(image_width="0")"),
               {"bad.xml:2:", "image_width = 0 must be positive"});
  expect_error(parse_edited(R"(image_height="200")", R"(image_height="-5")"),
               {"bad.xml:2:", "image_height = -5 must be positive"});
}

TEST(CurveSetXmlErrors, FractionalCanvasSize) {
  expect_error(parse_edited(R"(image_width="300")", R"(image_width="300.5")"),
               {"bad.xml:2:", "image_width = 300.5 is not a whole number"});
  EXPECT_TRUE(parse_edited(R"(image_width="300")", R"(image_width="300.0")").ok());
}

TEST(CurveSetXmlErrors, AbsurdCanvasSideNamesTheLimitAndHowToRaiseIt) {
  expect_error(parse_edited(R"(image_width="300")", R"(image_width="100000")"),
               {"bad.xml:2:", "image_width = 100000", "32768", "ReadLimits::max_canvas_side", "dcshape --max-canvas-side"});
  ReadLimits raised;
  raised.max_canvas_side = 200000;
  raised.max_canvas_pixels = 1LL << 40;
  EXPECT_TRUE(parse_edited(R"(image_width="300")", R"(image_width="100000")", raised).ok());
}

TEST(CurveSetXmlErrors, AbsurdCanvasAreaNamesTheLimitAndHowToRaiseIt) {
  std::string text = replaced(kOneCurve, R"(image_width="300")", R"(image_width="30000")");
  text = replaced(text, R"(image_height="200")", R"(image_height="30000")");
  expect_error(parse(text),
               {"bad.xml:2:", "30000 × 30000", "67108864", "ReadLimits::max_canvas_pixels"});
}

TEST(CurveSetXmlErrors, HugeCanvasNumberIsOutOfRange) {
  expect_error(parse_edited(R"(image_width="300")", R"(image_width="1e999")"),
               {"bad.xml:2:", "'image_width' is out of range"});
}

// ---------------------------------------------------------------------------------------------
// Control points.

TEST(CurveSetXmlErrors, NonNumericCoordinateNamesCurvePointAndValue) {
  expect_error(parse_edited(R"(x="12" y="40")", R"(x="abc" y="40")"),
               {"bad.xml:7:", "curve 1, control point 3: attribute 'x' is not a number ('abc')"});
}

TEST(CurveSetXmlErrors, TrailingJunkIsRejected) {
  expect_error(parse_edited(R"(x="12" y="40")", R"(x="12" y="40px")"),
               {"bad.xml:7:", "control point 3", "'y' is not a number ('40px')"});
  expect_error(parse_edited(R"(x="12" y="40")", R"(x="1,5" y="40")"), {"bad.xml:7:", "'1,5'"});
  expect_error(parse_edited(R"(x="12" y="40")", R"(x="0x10" y="40")"), {"bad.xml:7:", "'0x10'"});
  expect_error(parse_edited(R"(x="12" y="40")", R"(x="" y="40")"),
               {"bad.xml:7:", "'x' is not a number ('')"});
}

TEST(CurveSetXmlErrors, NanAndInfinityAreRejected) {
  expect_error(parse_edited(R"(x="12")", R"(x="nan")"),
               {"bad.xml:7:", "control point 3", "not a finite number ('nan')"});
  expect_error(parse_edited(R"(y="50")", R"(y="-inf")"),
               {"bad.xml:8:", "control point 4", "not a finite number ('-inf')"});
  expect_error(parse_edited(R"(y="50")", R"(y="1e400")"), {"bad.xml:8:", "out of range"});
}

TEST(CurveSetXmlErrors, MissingCoordinate) {
  expect_error(parse_edited(R"(x="11" y="30")", R"(x="11")"),
               {"bad.xml:6:", "curve 1, control point 2", "no attribute 'y'"});
}

TEST(CurveSetXmlErrors, LineIsTheAttributesOwnLineInAMultiLineTag) {
  expect_error(parse_edited(R"(<control_point x="12" y="40" />)",
                            "<control_point x=\"12\"\n      y=\"forty\" />"),
               {"bad.xml:8:", "control point 3", "'forty'"});
}

TEST(CurveSetXmlErrors, FewerThanFourControlPoints) {
  expect_error(parse_edited("   <control_point x=\"13\" y=\"50\" />\n", ""),
               {"bad.xml:4:", "curve 1", "3 control points", "fewer than 4"});
  std::string none = replaced(kOneCurve, "   <control_point x=\"10\" y=\"20\" />\n", "");
  none = replaced(none, "   <control_point x=\"11\" y=\"30\" />\n", "");
  none = replaced(none, "   <control_point x=\"12\" y=\"40\" />\n", "");
  expect_error(parse(replaced(none, "   <control_point x=\"13\" y=\"50\" />\n", "")),
               {"bad.xml:4:", "0 control points"});
}

TEST(CurveSetXmlErrors, MissingControlPointSetPointsAtTheCurve) {
  const std::size_t begin = kOneCurve.find("  <control_points_set>");
  const std::size_t end = kOneCurve.find("  <left_colors_set>");
  std::string text = kOneCurve;
  text.replace(begin, end - begin, "\n\n\n\n\n\n");  // keep the line numbers
  expect_error(parse(text), {"bad.xml:3:", "curve 1", "0 control points"});
}

TEST(CurveSetXmlErrors, ControlPointCountNotThreeMPlusOne) {
  expect_error(parse_edited(R"(   <control_point x="13" y="50" />)",
                            "   <control_point x=\"13\" y=\"50\" />\n"
                            "   <control_point x=\"14\" y=\"60\" />"),
               {"bad.xml:4:", "curve 1", "5 control points", "3m+1"});
}

TEST(CurveSetXmlErrors, CoordinateBeyondTheLimit) {
  expect_error(
      parse_edited(R"(x="12")", R"(x="-2e7")"),
      {"bad.xml:7:", "control point 3", "-20000000", "10000000", "ReadLimits::max_abs_coordinate"});
  ReadLimits raised;
  raised.max_abs_coordinate = 1e8;
  EXPECT_TRUE(parse_edited(R"(x="12")", R"(x="-2e7")", raised).ok());
}

TEST(CurveSetXmlErrors, MoreControlPointsThanTheLimit) {
  ReadLimits limits;
  limits.max_control_points = 3;
  expect_error(parse(kOneCurve, limits),
               {"bad.xml:4:", "more than 3 control points", "ReadLimits::max_control_points"});
}

TEST(CurveSetXmlErrors, MoreStopsThanTheLimit) {
  ReadLimits limits;
  limits.max_stops = 2;  // the file has a left, a right and a blur stop
  expect_error(parse(kOneCurve, limits),
               {"bad.xml:16:", "more than 2 colour and blur stops", "ReadLimits::max_stops"});
}

TEST(CurveSetXmlErrors, UnexpectedElementInASet) {
  expect_error(
      parse_edited(R"(   <control_point x="12" y="40" />)", "   <point x=\"12\" y=\"40\" />"),
      {"bad.xml:7:", "curve 1", "unexpected <point> in <control_points_set>"});
}

TEST(CurveSetXmlErrors, RepeatedSet) {
  expect_error(parse_edited("  <blur_points_set>\n", "  <left_colors_set/><blur_points_set>\n"),
               {"bad.xml:16:", "curve 1", "more than one <left_colors_set>"});
}

// ---------------------------------------------------------------------------------------------
// Colours and blur.

TEST(CurveSetXmlErrors, ColourOutOfRange) {
  expect_error(parse_edited(R"(G="59")", R"(G="300")"),
               {"bad.xml:11:", "curve 1, left colour 1", "G = 300 is outside 0..255"});
  expect_error(parse_edited(R"(B="251")", R"(B="-1")"),
               {"bad.xml:14:", "curve 1, right colour 1", "B = -1 is outside 0..255"});
}

TEST(CurveSetXmlErrors, NonNumericColour) {
  expect_error(parse_edited(R"(R="46")", R"(R="red")"),
               {"bad.xml:11:", "left colour 1", "attribute 'R' is not a number ('red')"});
  expect_error(parse_edited(R"(G="249" )", ""),
               {"bad.xml:14:", "right colour 1", "no attribute 'G'"});
}

TEST(CurveSetXmlErrors, NonNumericOrMissingGlobalId) {
  expect_error(parse_edited(R"(globalID="10")", R"(globalID="ten")"),
               {"bad.xml:14:", "right colour 1", "'globalID' is not a number ('ten')"});
  expect_error(parse_edited(R"(value="1.5" globalID="0")", R"(value="1.5")"),
               {"bad.xml:17:", "blur point 1", "no attribute 'globalID'"});
}

TEST(CurveSetXmlErrors, BadBlurValue) {
  expect_error(parse_edited(R"(value="1.5")", R"(value="-2")"),
               {"bad.xml:17:", "blur point 1", "negative"});
  expect_error(parse_edited(R"(value="1.5")", R"(value="inf")"),
               {"bad.xml:17:", "blur point 1", "not a finite number"});
}

TEST(CurveSetXmlErrors, UnknownBoundaryKind) {
  expect_error(parse_edited("<left_colors_set>", R"(<left_colors_set boundary="Robin">)"),
               {"bad.xml:10:", "curve 1", "unknown boundary 'Robin'"});
}

TEST(CurveSetXmlErrors, CurveNumberCountsFromOne) {
  const std::size_t begin = kOneCurve.find(" <curve ");
  const std::size_t end = kOneCurve.find("</curve_set>");
  const std::string curve = kOneCurve.substr(begin, end - begin);
  const std::string text = kOneCurve.substr(0, begin) + curve +
                           replaced(curve, R"(x="12")", R"(x="?")") + "</curve_set>\n";
  expect_error(parse(text), {"bad.xml:24:", "curve 2, control point 3"});
}

TEST(CurveSetXmlErrors, CrlfKeepsLineNumbers) {
  const std::string crlf = replaced(replaced(kOneCurve, R"(x="12")", R"(x="?")"), "\n", "\r\n");
  expect_error(parse(crlf), {"bad.xml:7:", "control point 3"});
}

TEST(CurveSetXmlErrors, LongValuesAreShortenedInMessages) {
  const std::string junk(10000, 'z');
  Result<Document> r = parse_edited(R"(x="12")", "x=\"" + junk + "\"");
  expect_error(r, {"bad.xml:7:", "...'"});
  if (!r.ok()) EXPECT_LT(r.error().message.size(), 200u);
}

// ---------------------------------------------------------------------------------------------
// Robustness: every prefix of a valid file, each in a buffer of exactly its length (so that the
// sanitizers catch a read past the end), parses or fails cleanly.

TEST(CurveSetXmlErrors, EveryPrefixParsesOrFailsCleanly) {
  int failures = 0;
  for (std::size_t n = 0; n < kOneCurve.size(); ++n) {
    auto bytes = std::make_unique<char[]>(n == 0 ? 1 : n);
    std::copy(kOneCurve.data(), kOneCurve.data() + n, bytes.get());
    Result<Document> r = parse_curveset_xml(std::string_view(bytes.get(), n), "prefix.xml");
    if (!r.ok()) {
      ++failures;
      EXPECT_EQ(r.error().message.rfind("prefix.xml:", 0), 0u) << r.error().message;
    }
  }
  EXPECT_GT(failures, 0);
}

TEST(CurveSetXmlErrors, BinaryGarbageFailsCleanly) {
  std::string garbage;
  unsigned state = 12345;
  for (int i = 0; i < 4096; ++i) {
    state = state * 1103515245u + 12345u;
    garbage += static_cast<char>(state >> 16);
  }
  expect_error(parse(garbage), {"bad.xml:"});
  expect_error(parse(std::string("<curve_set\0 image_width=\"1\"/>", 29)), {"bad.xml:"});
}

}  // namespace
}  // namespace dcshape
