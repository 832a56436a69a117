// harry75369's .dvg: both spellings read to the file's numbers under the documented mapping,
// the decimal-comma typo is repaired with a warning, files written read back to the numbers they
// had, errors name the line, and the bundled examples survive doc → dvg → doc.
#include "dcshape/formats/dvg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dcshape/formats/document_io.h"
#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::kDataDir;
using testing::slurp;

const testing::fs::path kDvgDir = kDataDir / "formats" / "dvg";

ForeignDocument dvg_read_bundled(const std::string& file) {
  const std::string text = slurp(kDvgDir / file);
  EXPECT_FALSE(text.empty()) << file;
  Result<ForeignDocument> r = parse_dvg(text, file);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : ForeignDocument{};
}

void dvg_expect_near(Vec2 a, Vec2 b, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, 1e-9) << what;
  EXPECT_NEAR(a.y, b.y, 1e-9) << what;
}

// Geometry, stops (colour and blur) and Neumann flags within `tol`.
void dvg_expect_same(const Document& a, const Document& b, double tol, const std::string& what) {
  ASSERT_EQ(a.width, b.width) << what;
  ASSERT_EQ(a.height, b.height) << what;
  ASSERT_EQ(a.paths.size(), b.paths.size()) << what;
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    const Path& p = a.paths[i];
    const Path& q = b.paths[i];
    const std::string where = what + ", path " + std::to_string(i);
    ASSERT_EQ(p.points.size(), q.points.size()) << where;
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      EXPECT_NEAR(p.points[k].x, q.points[k].x, tol) << where;
      EXPECT_NEAR(p.points[k].y, q.points[k].y, tol) << where;
    }
    for (const auto& [sp, sq] : {std::pair{&p.left, &q.left}, std::pair{&p.right, &q.right}}) {
      ASSERT_EQ(sp->size(), sq->size()) << where;
      for (std::size_t k = 0; k < sp->size(); ++k) {
        EXPECT_NEAR((*sp)[k].u, (*sq)[k].u, tol) << where;
        EXPECT_NEAR((*sp)[k].color.r, (*sq)[k].color.r, tol) << where;
        EXPECT_NEAR((*sp)[k].color.g, (*sq)[k].color.g, tol) << where;
        EXPECT_NEAR((*sp)[k].color.b, (*sq)[k].color.b, tol) << where;
      }
    }
    ASSERT_EQ(p.blur.size(), q.blur.size()) << where;
    for (std::size_t k = 0; k < p.blur.size(); ++k) {
      EXPECT_NEAR(p.blur[k].u, q.blur[k].u, tol) << where;
      EXPECT_NEAR(p.blur[k].sigma, q.blur[k].sigma, tol * (1 + p.blur[k].sigma)) << where;
    }
  }
}

TEST(Dvg, BareSpellingReadsTheFilesNumbers) {
  const ForeignDocument f = dvg_read_bundled("bare_one_curve.dvg");
  const Document& d = f.document;
  EXPECT_EQ(d.width, kDvgDefaultWidth);
  EXPECT_EQ(d.height, kDvgDefaultHeight);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(
      f.warnings[0].find("bare_one_curve.dvg: the file names no canvas: read on the 100 × 75"),
      std::string::npos)
      << f.warnings[0];
  ASSERT_EQ(d.paths.size(), 1u);
  const Path& p = d.paths[0];
  // control: [(0.1,0.2),(0.3,0.9),(0.6,-0.4),(0.9,0.5)] → (x·100, (1 − y)·75)
  ASSERT_EQ(p.points.size(), 4u);
  dvg_expect_near(p.points[0], {10, 60}, "point 0");
  dvg_expect_near(p.points[1], {30, 7.5}, "point 1");
  dvg_expect_near(p.points[2], {60, 105}, "point 2");
  dvg_expect_near(p.points[3], {90, 37.5}, "point 3");
  // lcolor: [(0.2,0.4,0.6,0.0),(1.0,0.5,0.0,1.0)]
  ASSERT_EQ(p.left.size(), 2u);
  EXPECT_EQ(p.left[0].color, (Rgb{51, 102, 153}));
  EXPECT_EQ(p.left[0].u, 0.0);
  EXPECT_EQ(p.left[1].color, (Rgb{255, 127.5, 0}));
  EXPECT_EQ(p.left[1].u, 1.0);
  // rcolor: [(0,0,0,0),(0.25,0.75,1,0.5),(1,1,1,1)]
  ASSERT_EQ(p.right.size(), 3u);
  EXPECT_EQ(p.right[1].color, (Rgb{63.75, 191.25, 255}));
  EXPECT_EQ(p.right[1].u, 0.5);
  // blur: [(0,0),(0.02,1)]: σ = s·min(100, 75)
  ASSERT_EQ(p.blur.size(), 2u);
  EXPECT_NEAR(p.blur[1].sigma, 0.02 * 75, 1e-12);
  EXPECT_EQ(p.blur[1].u, 1.0);
}

TEST(Dvg, PythonSpellingAndTheDecimalCommaTypo) {
  const ForeignDocument f = dvg_read_bundled("python_decimal_comma.dvg");
  ASSERT_EQ(f.document.paths.size(), 2u);
  ASSERT_EQ(f.warnings.size(), 2u);
  EXPECT_EQ(f.warnings[1],
            "python_decimal_comma.dvg:7: curve 1, blur point 2: read '(0,3,0.2)' as (0.3, 0.2), "
            "taking the first comma for a decimal comma");
  const Path& p = f.document.paths[0];
  ASSERT_EQ(p.blur.size(), 3u);
  EXPECT_NEAR(p.blur[1].sigma, 0.3 * 75, 1e-12);
  EXPECT_NEAR(p.blur[1].u, 0.2, 1e-15);
  dvg_expect_near(p.points[0], {5, 37.5}, "point 0");
  const Path& q = f.document.paths[1];
  EXPECT_TRUE(q.blur.empty());
  EXPECT_EQ(q.right[0].color, (Rgb{31.875, 63.75, 95.625}));
}

TEST(Dvg, MultiSegmentLinesAndQuadraticsOnTheFilesCanvas) {
  const ForeignDocument f = dvg_read_bundled("multi_segment.dvg");
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
  const Document& d = f.document;
  EXPECT_EQ(d.width, 200);
  EXPECT_EQ(d.height, 160);
  ASSERT_EQ(d.paths.size(), 4u);
  EXPECT_EQ(d.paths[0].segment_count(), 2);
  EXPECT_EQ(d.paths[1].segment_count(), 3);
  // t is uniform over the segments: u = t·m.
  EXPECT_NEAR(d.paths[0].left[1].u, 1.0, 1e-15);
  EXPECT_NEAR(d.paths[0].blur[1].u, 1.0, 1e-15);
  EXPECT_NEAR(d.paths[0].blur[1].sigma, 0.0125 * 160, 1e-12);
  EXPECT_NEAR(d.paths[1].left[1].u, 2.25, 1e-15);
  dvg_expect_near(d.paths[0].points[3], {80, 144}, "joint of path 0");
  // Two points: the line, as a cubic with inner points at thirds.
  const Path& line = d.paths[2];
  ASSERT_EQ(line.points.size(), 4u);
  dvg_expect_near(line.points[1], {80, 80}, "line third");
  dvg_expect_near(line.eval(0.5), {100, 80}, "line middle");
  // Three points: the quadratic, elevated exactly: its middle is (a + 2c + b)/4.
  const Path& quad = d.paths[3];
  const Vec2 a{60, 112}, c{100, 64}, b{140, 112};
  dvg_expect_near(quad.eval(0.5), (a + c * 2.0 + b) * 0.25, "quadratic middle");
  dvg_expect_near(quad.eval(0.25), a * (0.75 * 0.75) + c * (2 * 0.25 * 0.75) + b * (0.25 * 0.25),
                  "quadratic quarter");
}

TEST(Dvg, WrittenFilesGiveTheOriginalNumbersBack) {
  const ForeignDocument f = dvg_read_bundled("bare_one_curve.dvg");
  const ForeignText w = write_dvg(f.document);
  EXPECT_TRUE(w.lost.empty()) << w.lost.front();
  EXPECT_NE(w.text.find("[ -- dcshape canvas 100 75\n"), std::string::npos) << w.text;
  EXPECT_NE(w.text.find("control: [(0.1,0.2),(0.3,0.9),(0.6,-0.4),(0.9,0.5)]"), std::string::npos)
      << w.text;
  EXPECT_NE(w.text.find("lcolor: [(0.2,0.4,0.6,0),(1,0.5,0,1)]"), std::string::npos) << w.text;
  EXPECT_NE(w.text.find("rcolor: [(0,0,0,0),(0.25,0.75,1,0.5),(1,1,1,1)]"), std::string::npos)
      << w.text;
  EXPECT_NE(w.text.find("blur: [(0,0),(0.02,1)]"), std::string::npos) << w.text;
  for (const char* file : {"bare_one_curve.dvg", "python_decimal_comma.dvg", "multi_segment.dvg"}) {
    const ForeignDocument g = dvg_read_bundled(file);
    const ForeignText text = write_dvg(g.document);
    Result<ForeignDocument> back = parse_dvg(text.text, "written.dvg");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_TRUE(back->warnings.empty()) << file;
    dvg_expect_same(g.document, back->document, 1e-9, file);
    EXPECT_EQ(write_dvg(back->document).text, text.text) << file;  // a fixed point
  }
  const ForeignText multi = write_dvg(dvg_read_bundled("multi_segment.dvg").document);
  EXPECT_NE(
      multi.text.find(
          "control: [(0.1,0.1),(0.2,0.4),(0.3,0.4),(0.4,0.1),(0.5,-0.2),(0.6,-0.2),(0.7,0.1)]"),
      std::string::npos)
      << multi.text;
}

TEST(Dvg, BundledExamplesAndMvgSamplesRoundTrip) {
  for (const char* stem : {"poivron", "lady_bug", "flower", "dolphin", "roses", "pink_flowers"}) {
    Result<LoadedDocument> loaded =
        load_document((kDataDir / "examples" / (std::string(stem) + ".xml")).string());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const ForeignText w = write_dvg(loaded->document);
    Result<ForeignDocument> back = parse_dvg(w.text, "written.dvg");
    ASSERT_TRUE(back.ok()) << back.error().message;
    // 15 significant digits of a fraction of the canvas: 1e-9 px and better.
    dvg_expect_same(loaded->document, back->document, 1e-9, stem);
  }
  Result<LoadedDocument> poivron = load_document((kDataDir / "examples" / "poivron.xml").string());
  ASSERT_TRUE(poivron.ok());
  const ForeignText w = write_dvg(poivron->document);
  std::string lost;
  for (const std::string& l : w.lost) lost += l + "\n";
  EXPECT_NE(lost.find("of more than one segment are written as their 3m+1 points"),
            std::string::npos)
      << lost;
  EXPECT_NE(lost.find("dvg has no junction structure: the 8 junctions"), std::string::npos) << lost;
}

TEST(Dvg, EveryBundledFileLoadsAndTheSharedSamplesWhenPresent) {
  // The bundled files always (our own, in both spellings); harry75369's samples, which carry no
  // licence and so are not bundled, as an extra when ../shared is beside the checkout.
  int bundled = 0;
  for (const auto& e : testing::fs::directory_iterator(testing::kDataDir / "formats" / "dvg")) {
    if (e.path().extension() != ".dvg") continue;
    Result<LoadedDocument> loaded = load_document(e.path().string());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->format, FileFormat::kDvg) << e.path();
    EXPECT_FALSE(loaded->document.paths.empty()) << e.path();
    ++bundled;
  }
  EXPECT_EQ(bundled, 3);
  const testing::fs::path dir = testing::kSharedDatasets / "DiffusionCurves-harry75369";
  if (!testing::fs::exists(dir)) return;
  Result<ForeignDocument> bare = parse_dvg(slurp(dir / "sample-01.dvg"), "sample-01.dvg");
  Result<ForeignDocument> python =
      parse_dvg(slurp(dir / "python-sample-01.dvg"), "python-sample-01.dvg");
  ASSERT_TRUE(bare.ok()) << bare.error().message;
  ASSERT_TRUE(python.ok()) << python.error().message;
  // The same curve in both spellings, once the typo is repaired.
  dvg_expect_same(bare->document, python->document, 0.0, "python vs bare");
  ASSERT_EQ(python->warnings.size(), 2u);
  EXPECT_NE(python->warnings[1].find(
                "python-sample-01.dvg:7: curve 1, blur point 2: read '(0,5,0.5)' as (0.5, 0.5)"),
            std::string::npos)
      << python->warnings[1];
  Result<LoadedDocument> loaded = load_document((dir / "sample-02.dvg").string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->format, FileFormat::kDvg);
}

TEST(Dvg, MalformedInputsNameTheLineAndTheProblem) {
  const std::vector<std::pair<std::string, std::vector<std::string_view>>> cases{
      {"", {"x.dvg:1:", "expected '['"}},
      {"[\n{ id: 0 }\n]", {"x.dvg:2:", "curve 1: has no control points"}},
      {"[{control: [(0,0),(1,1),(2,2),(3,3),(4,4)]}]", {"x.dvg:1:", "curve 1: 5 control points"}},
      {"[{control: [(0,0)(1,1)]}]", {"x.dvg:1:", "expected ',' or ']' after control point 1"}},
      {"[{control: [(0,0),(1)]}]", {"x.dvg:1:", "control point 2: 1 numbers, expected 2"}},
      {"[{colour: []}]", {"x.dvg:1:", "unknown key 'colour'"}},
      {"[{control: [], control: []}]", {"x.dvg:1:", "key 'control' appears twice"}},
      {"[{\"control\": \"[(0,0),(1,1)]}]", {"x.dvg:1:", "an unterminated string"}},
      {"[{\"control\": \"[(0,0),(1,1)] x\"}]",
       {"x.dvg:1:", "unexpected 'x' after the list of control points"}},
      {"[{control: [(0,0),(1,1)],\n lcolor: [(2,0,0,0)]}]",
       {"x.dvg:1:", "curve 1: left colour 1: component 2 is outside 0..1"}},
      {"[{control: [(0,0),(1,1)], blur: [(-1,0)]}]", {"x.dvg:1:", "blur s is negative"}},
      // The fuzzer's find: s·min(W, H) overflowed to an infinite σ.
      {"[{control: [(0,0),(1,1)], blur: [(1e307,0)]}]",
       {"x.dvg:1:", "blur point 1: blur s = 1e+307 is a σ beyond"}},
      {"[{control: [(0,0),(1,nan)]}]", {"x.dvg:1:", "expected a number"}},
      {"[{control: [(0,0),(1,1.2.3)]}]", {"x.dvg:1:", "'1.2.3' is not a number"}},
      {"[{control: [(0,0),(1,1)]}] trailing", {"x.dvg:1:", "after the closing ']'"}},
      {"[{id: -1, control: [(0,0),(1,1)]}]", {"x.dvg:1:", "id: expected a whole number"}},
      {"[ -- dcshape canvas 0 10\n{control: [(0,0),(1,1)]}]", {"x.dvg:1:", "canvas comment"}},
      {"[\n{control: [(0,0),(1,1)]},\n\n{control: [(0,0)]}\n]",
       {"x.dvg:4:", "curve 2: 1 control points"}},
  };
  for (const auto& [text, parts] : cases) {
    Result<ForeignDocument> r = parse_dvg(text, "x.dvg");
    ASSERT_FALSE(r.ok()) << text;
    for (std::string_view part : parts) {
      EXPECT_NE(r.error().message.find(part), std::string::npos)
          << r.error().message << "\n lacks: " << part;
    }
  }
}

TEST(Dvg, LoadDocumentDetectsDvgAndSaveAsWritesIt) {
  Result<LoadedDocument> loaded = load_document((kDvgDir / "multi_segment.dvg").string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->format, FileFormat::kDvg);
  EXPECT_STREQ(format_name(loaded->format), "dvg");
  testing::TempDir dir;
  Result<SavedDocument> saved = save_document_as(loaded->document, dir.file("copy.dvg"));
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  EXPECT_EQ(saved->format, FileFormat::kDvg);
  Result<LoadedDocument> back = load_document(dir.file("copy.dvg"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  dvg_expect_same(loaded->document, back->document, 1e-9, "saved");
  // To CurveSetXML and back: nothing lost.
  Result<SavedDocument> xml = save_document_as(loaded->document, dir.file("copy.xml"));
  ASSERT_TRUE(xml.ok());
  EXPECT_TRUE(xml->lost.empty());
  Result<FileFormat> none = format_for_extension(dir.file("noext"));
  testing::expect_error(none, {"noext", "it has no extension"});

  // save_document goes by the name too: .dvg in that format, an image's name refused, any other
  // name CurveSetXML.
  ASSERT_TRUE(save_document(loaded->document, dir.file("plain.DVG")).ok());
  Result<LoadedDocument> plain = load_document(dir.file("plain.DVG"));
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->format, FileFormat::kDvg);
  for (const char* image : {"x.png", "x.SVG", "x.mp4"}) {
    Status s = save_document(loaded->document, dir.file(image));
    ASSERT_FALSE(s.ok()) << image;
    EXPECT_NE(s.error().message.find("that is an image's name"), std::string::npos) << s.error().message;
    EXPECT_FALSE(testing::fs::exists(dir.file(image))) << image;
  }
  ASSERT_TRUE(save_document(loaded->document, dir.file("noext")).ok());
  Result<LoadedDocument> noext = load_document(dir.file("noext"));
  ASSERT_TRUE(noext.ok());
  EXPECT_EQ(noext->format, FileFormat::kCurveSetXml);
}

TEST(Dvg, TheDecimalCommaIsRepairedInBlurListsOnly) {
  Result<ForeignDocument> blur = parse_dvg("[{control: [(0,0),(1,1)], blur: [(0,0),(0,5,0.5)]}]", "b.dvg");
  ASSERT_TRUE(blur.ok()) << blur.error().message;
  ASSERT_EQ(blur->warnings.size(), 2u);  // the canvas comment's absence, and the repair
  EXPECT_NE(blur->warnings[1].find("as (0.5, 0.5)"), std::string::npos) << blur->warnings[1];
  Result<ForeignDocument> control = parse_dvg("[{control: [(0,0),(0,5,0.5)]}]", "c.dvg");
  ASSERT_FALSE(control.ok());
  EXPECT_NE(control.error().message.find("control point 2: 3 numbers, expected 2"), std::string::npos)
      << control.error().message;
}

}  // namespace
}  // namespace dcshape
