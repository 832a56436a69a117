// load_document / save_document: format detection, warnings, messages, atomic saving.
#include "dcshape/formats/document_io.h"

#include <gtest/gtest.h>

#include <string>

#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::expect_error;
using testing::expect_same_document;
using testing::kDataDir;
using testing::kOneCurve;
using testing::kSharedDatasets;
using testing::replaced;
using testing::slurp;
using testing::spit;
using testing::TempDir;

TEST(LoadDocument, PoivronIsCurveSetXmlWithoutWarnings) {
  Result<LoadedDocument> r = load_document((kDataDir / "examples/poivron.xml").string());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->format, FileFormat::kCurveSetXml);
  EXPECT_TRUE(r->warnings.empty());
  EXPECT_EQ(r->document.paths.size(), 38u);
}

TEST(LoadDocument, PepperIsSceneXmlAndWarnsAboutWhatItSkipped) {
  const std::string pepper = (testing::kTestData / "scenes/pepper.xml").string();
  Result<LoadedDocument> r = load_document(pepper);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->format, FileFormat::kSceneXml);
  EXPECT_EQ(r->document.paths.size(), 36u);
  ASSERT_EQ(r->warnings.size(), 2u);
  EXPECT_EQ(r->warnings[0], pepper + ": skipped 3 Poisson curves (not supported)");
  EXPECT_EQ(r->warnings[1], pepper + ": skipped 1 gradient mesh (not supported)");
}

TEST(LoadDocument, DetectsTheFormatByRootElementWithoutDoctype) {
  TempDir dir;
  spit(dir.file("no_doctype.xml"), "<?xml version=\"1.0\"?>\n<!-- made by hand -->\n" +
                                       replaced(kOneCurve, "<!DOCTYPE CurveSetXML>\n", ""));
  Result<LoadedDocument> curves = load_document(dir.file("no_doctype.xml"));
  ASSERT_TRUE(curves.ok()) << curves.error().message;
  EXPECT_EQ(curves->format, FileFormat::kCurveSetXml);

  spit(dir.file("scene.xml"), "<scene image_width=\"4\" image_height=\"4\"><curve_set/></scene>");
  Result<LoadedDocument> scene = load_document(dir.file("scene.xml"));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->format, FileFormat::kSceneXml);
}

TEST(LoadDocument, UnknownFormatNamesTheFile) {
  TempDir dir;
  spit(dir.file("drawing.svg"), "<svg xmlns=\"http://www.w3.org/2000/svg\"/>");
  expect_error(load_document(dir.file("drawing.svg")),
               {dir.file("drawing.svg"), "not a diffusion-curve file", "<svg>", "CurveSetXML"});
  spit(dir.file("other.xml"), "<!DOCTYPE html>\n<html/>");
  expect_error(load_document(dir.file("other.xml")), {"other.xml", "DOCTYPE is 'html'"});
  // An MVG file is read (formats/mvg.h); one with nothing to draw is refused by its reader.
  spit(dir.file("mesh.mvg"), "mvg 1.0\ndim 2\n");
  expect_error(load_document(dir.file("mesh.mvg")), {"mesh.mvg", "nothing to read"});
}

TEST(LoadDocument, EmptyFile) {
  TempDir dir;
  spit(dir.file("empty.xml"), "");
  expect_error(load_document(dir.file("empty.xml")), {dir.file("empty.xml"), "empty"});
}

TEST(LoadDocument, MissingFileNamesThePathAndTheReason) {
  expect_error(load_document("/nonexistent/folder/poivron.xml"),
               {"/nonexistent/folder/poivron.xml", "No such file or directory"});
}

TEST(LoadDocument, ParseErrorsNameThePathAsGivenAndTheLine) {
  TempDir dir;
  spit(dir.file("bad.xml"), replaced(kOneCurve, R"(x="12")", R"(x="abc")"));
  expect_error(load_document(dir.file("bad.xml")),
               {dir.file("bad.xml") + ":7:", "control point 3", "('abc')"});
}

TEST(LoadDocument, FileLargerThanTheLimitIsRefused) {
  ReadLimits limits;
  limits.max_file_bytes = 1000;
  expect_error(load_document((kDataDir / "examples/poivron.xml").string(), limits),
               {"poivron.xml", "larger than the limit of 1000 bytes"});
}

TEST(LoadDocument, UnknownElementsInCurveSetXmlBecomeWarnings) {
  TempDir dir;
  spit(dir.file("extra.xml"),
       replaced(kOneCurve, "</curve_set>", " <legend a=\"b\"/>\n</curve_set>"));
  Result<LoadedDocument> r = load_document(dir.file("extra.xml"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->warnings, (std::vector<std::string>{dir.file("extra.xml") +
                                                   ":20: skipped <legend> (unknown element)"}));
}

TEST(SaveDocument, SavedFileLoadsBackAsTheSameDocument) {
  TempDir dir;
  Result<LoadedDocument> loaded = load_document((kDataDir / "examples/flower.xml").string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_TRUE(save_document(loaded->document, dir.file("flower.xml")).ok());
  Result<LoadedDocument> back = load_document(dir.file("flower.xml"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  expect_same_document(back->document, loaded->document);
}

TEST(SaveDocument, ReplacesAnExistingFile) {
  TempDir dir;
  spit(dir.file("out.xml"), "old contents");
  Result<LoadedDocument> loaded = load_document((kDataDir / "examples/poivron.xml").string());
  ASSERT_TRUE(loaded.ok());
  ASSERT_TRUE(save_document(loaded->document, dir.file("out.xml")).ok());
  EXPECT_EQ(slurp(dir.file("out.xml")).rfind("<!DOCTYPE CurveSetXML>\n", 0), 0u);
}

TEST(SaveDocument, RefusesADocumentThatCouldNotBeReadBack) {
  TempDir dir;
  spit(dir.file("out.xml"), "old contents");
  Document doc;  // 0 × 0 canvas
  expect_error(save_document(doc, dir.file("out.xml")), {"out.xml", "canvas", "positive"});
  doc.width = doc.height = 10;
  doc.paths.push_back(Path{});
  doc.paths[0].points = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}};
  expect_error(save_document(doc, dir.file("out.xml")), {"out.xml", "curve 1", "5 control points"});
  doc.paths[0].points.resize(4);
  doc.paths[0].left = {{0.0, {0, 300, 0}}};
  expect_error(save_document(doc, dir.file("out.xml")), {"out.xml", "curve 1", "0..255"});
  EXPECT_EQ(slurp(dir.file("out.xml")), "old contents");
}

TEST(SaveDocument, FailureInAMissingFolderNamesThePath) {
  Document doc;
  doc.width = doc.height = 10;
  expect_error(save_document(doc, "/nonexistent/folder/out.xml"),
               {"/nonexistent/folder/out.xml", "No such file or directory"});
}

}  // namespace
}  // namespace dcshape
