// Vitelotte .mvg: the numbers read are the file's, the curve parameter maps as the file's own
// mesh shows, what is skipped is counted, the writer's files read back, errors name the line, and
// the colours appear beside the curves in a render.
#include "dcshape/formats/mvg.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dcshape/formats/document_io.h"
#include "dcshape/formats/dvg.h"
#include "dcshape/render/renderer.h"
#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::kDataDir;
using testing::slurp;

const testing::fs::path kMvgDir = kDataDir / "formats" / "mvg";
const char* const kMvgSamples[] = {"neko", "poring", "simple", "sphere", "umbrella", "yin-yang"};

ForeignDocument mvg_read_sample(const std::string& stem) {
  const std::string text = slurp(kMvgDir / (stem + ".mvg"));
  EXPECT_FALSE(text.empty()) << stem;
  Result<ForeignDocument> r = parse_mvg(text, stem + ".mvg");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r).value() : ForeignDocument{};
}

// Geometry, colours, stop positions and Neumann flags within `tol`; blur when `blur`.
void mvg_expect_same(const Document& a, const Document& b, double tol, bool blur,
                     const std::string& what) {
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
    EXPECT_EQ(p.left_neumann, q.left_neumann) << where;
    EXPECT_EQ(p.right_neumann, q.right_neumann) << where;
    for (const auto& [sp, sq] : {std::pair{&p.left, &q.left}, std::pair{&p.right, &q.right}}) {
      ASSERT_EQ(sp->size(), sq->size()) << where;
      for (std::size_t k = 0; k < sp->size(); ++k) {
        EXPECT_NEAR((*sp)[k].u, (*sq)[k].u, tol) << where;
        EXPECT_NEAR((*sp)[k].color.r, (*sq)[k].color.r, tol) << where;
        EXPECT_NEAR((*sp)[k].color.g, (*sq)[k].color.g, tol) << where;
        EXPECT_NEAR((*sp)[k].color.b, (*sq)[k].color.b, tol) << where;
      }
    }
    if (blur) {
      ASSERT_EQ(p.blur.size(), q.blur.size()) << where;
      for (std::size_t k = 0; k < p.blur.size(); ++k) {
        EXPECT_NEAR(p.blur[k].u, q.blur[k].u, tol) << where;
        EXPECT_NEAR(p.blur[k].sigma, q.blur[k].sigma, tol) << where;
      }
    }
  }
}

TEST(Mvg, SimpleReadsTheFilesNumbers) {
  const ForeignDocument f = mvg_read_sample("simple");
  const Document& d = f.document;
  // bp 0 M -300 0 C 0 300 0 -300 300 0; the curve's y spans ±86.6: a 600 × 174 canvas whose
  // left edge is x = −300 and top edge y = 87 (y up in the file).
  EXPECT_EQ(d.width, 600);
  EXPECT_EQ(d.height, 174);
  ASSERT_EQ(d.paths.size(), 1u);
  const Path& p = d.paths[0];
  const std::vector<Vec2> expected{{0, 87}, {300, -213}, {300, 387}, {600, 87}};
  EXPECT_EQ(p.points, expected);
  // dcvLeft 0   0 0.333333 0.666667 1 1   1 0 0.333333 0.498039 1
  ASSERT_EQ(p.left.size(), 2u);
  EXPECT_EQ(p.left[0].u, 0.0);
  EXPECT_DOUBLE_EQ(p.left[0].color.r, 0.333333 * 255);
  EXPECT_DOUBLE_EQ(p.left[0].color.g, 0.666667 * 255);
  EXPECT_EQ(p.left[0].color.b, 255.0);
  EXPECT_EQ(p.left[1].u, 1.0);
  EXPECT_EQ(p.left[1].color.r, 0.0);
  EXPECT_DOUBLE_EQ(p.left[1].color.b, 0.498039 * 255);
  // dcvRight 0   0 1 0.333333 0 1   1 1 1 0.498039 1
  ASSERT_EQ(p.right.size(), 2u);
  EXPECT_EQ(p.right[0].color.r, 255.0);
  EXPECT_DOUBLE_EQ(p.right[0].color.g, 0.333333 * 255);
  EXPECT_EQ(p.right[1].color.g, 255.0);
  EXPECT_FALSE(p.left_neumann || p.right_neumann);
  // Colours between the stops are linear in u, as the file's piecewise-linear functions.
  EXPECT_NEAR(p.left_color(0.5).b, 0.5 * (255 + 0.498039 * 255), 1e-9);
}

TEST(Mvg, WarningsCountWhatIsSkippedOncePerKind) {
  const ForeignDocument f = mvg_read_sample("neko");
  EXPECT_EQ(f.document.paths.size(), 96u);
  EXPECT_EQ(f.document.segment_count(), 185);
  EXPECT_EQ(f.document.width, 343);
  EXPECT_EQ(f.document.height, 413);
  const std::vector<std::string> expected{
      "neko.mvg: skipped 12376 mesh faces and 6197 vertices (dcshape diffuses over the canvas, not "
      "a mesh)",
      "neko.mvg: skipped 1 curve without a Bézier path (bp): mesh-only boundaries",
      "neko.mvg: skipped 20 curves with a Bézier path but no colour values (dcv…): gradient-only "
      "curves are not supported",
      "neko.mvg: skipped 107 gradient constraints (dcg, dcgLeft, dcgRight) and 105 gradient tears "
      "(dcgTear) (not supported)",
      "neko.mvg: skipped 13 point constraints (pvc, pgc) (not supported)"};
  EXPECT_EQ(f.warnings, expected);
}

TEST(Mvg, EverySampleReads) {
  // paths, segments, canvas per sample (docs/formats.md quotes them).
  const std::map<std::string, std::array<int, 4>> expected{
      {"neko", {96, 185, 343, 413}},    {"poring", {16, 48, 487, 407}},
      {"simple", {1, 1, 600, 174}},     {"sphere", {3, 6, 464, 464}},
      {"umbrella", {30, 48, 518, 468}}, {"yin-yang", {6, 18, 512, 512}}};
  for (const char* stem : kMvgSamples) {
    const ForeignDocument f = mvg_read_sample(stem);
    const std::array<int, 4> e = expected.at(stem);
    EXPECT_EQ(static_cast<int>(f.document.paths.size()), e[0]) << stem;
    EXPECT_EQ(f.document.segment_count(), e[1]) << stem;
    EXPECT_EQ(f.document.width, e[2]) << stem;
    EXPECT_EQ(f.document.height, e[3]) << stem;
    EXPECT_GE(f.warnings.size(), 2u) << stem;  // at least the mesh and the boundary curve
  }
}

// The oracle of the parameter mapping: each c line lists mesh vertices with their curve
// parameter t; Vitelotte's mesher put them on the Bézier path, so they must lie at u = t·m.
TEST(Mvg, CurveVerticesLieOnThePathAtUEqualsTTimesM) {
  const std::string text = slurp(kMvgDir / "yin-yang.mvg");
  const ForeignDocument f = mvg_read_sample("yin-yang");
  std::vector<Vec2> vertices;
  std::vector<std::vector<std::pair<int, double>>> curves;
  Vec2 first_bp{};
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string spec;
    ls >> spec;
    if (spec == "v") {
      Vec2 v;
      ls >> v.x >> v.y;
      vertices.push_back(v);
    } else if (spec == "c") {
      curves.emplace_back();
      int vi;
      double t;
      while (ls >> vi >> t) curves.back().emplace_back(vi, t);
    } else if (spec == "bp" && line.rfind("bp 0 ", 0) == 0) {
      std::string m;
      int ci;
      ls >> ci >> m >> first_bp.x >> first_bp.y;
    }
  }
  // yin-yang: curves 0..5 have paths and colours, in order; curve 6 is the mesh boundary.
  ASSERT_EQ(f.document.paths.size(), 6u);
  ASSERT_EQ(curves.size(), 7u);
  // The reader's map is (x − left, top − y): find left and top from curve 0's first point.
  const Vec2 p0 = f.document.paths[0].points[0];
  const double left = first_bp.x - p0.x, top = p0.y + first_bp.y;
  double worst = 0.0;
  for (std::size_t c = 0; c < 6; ++c) {
    const Path& path = f.document.paths[c];
    for (const auto& [vi, t] : curves[c]) {
      const Vec2 v{vertices[static_cast<std::size_t>(vi)].x - left,
                   top - vertices[static_cast<std::size_t>(vi)].y};
      worst = std::max(worst, distance(path.eval(t * path.segment_count()), v));
    }
  }
  EXPECT_LT(worst, 0.01) << "px between a curve vertex and the path at u = t·m";
}

TEST(Mvg, TornCurveWithOneSideIsNeumannOnTheOther) {
  // sphere.mvg curve 1: dcvTear and dcvRight only; yin-yang curve 3: dcvTear and dcvLeft only.
  const ForeignDocument sphere = mvg_read_sample("sphere");
  ASSERT_EQ(sphere.document.paths.size(), 3u);
  EXPECT_TRUE(sphere.document.paths[1].left_neumann);
  EXPECT_FALSE(sphere.document.paths[1].right_neumann);
  EXPECT_EQ(sphere.document.paths[1].right.size(), 5u);
  // Curve 0: dcv only, no tear: the same colours on both sides.
  EXPECT_EQ(sphere.document.paths[0].left, sphere.document.paths[0].right);
  const ForeignDocument yy = mvg_read_sample("yin-yang");
  EXPECT_FALSE(yy.document.paths[3].left_neumann);
  EXPECT_TRUE(yy.document.paths[3].right_neumann);
}

TEST(Mvg, WrittenFilesReadBackOnEverySample) {
  for (const char* stem : kMvgSamples) {
    const ForeignDocument f = mvg_read_sample(stem);
    const ForeignText written = write_mvg(f.document);
    Result<ForeignDocument> again = parse_mvg(written.text, "written.mvg");
    ASSERT_TRUE(again.ok()) << again.error().message;
    mvg_expect_same(f.document, again->document, 1e-9, false, stem);
    EXPECT_TRUE(again->warnings.empty()) << stem << ": " << again->warnings.front();
    // And through .dvg, which holds the same but for the Neumann sides (torn curves with one
    // side free), written without colours: read back as empty sides (black), and reported.
    const ForeignText dvg = write_dvg(f.document);
    Result<ForeignDocument> via_dvg = parse_dvg(dvg.text, "written.dvg");
    ASSERT_TRUE(via_dvg.ok()) << via_dvg.error().message;
    Document expected = f.document;
    std::size_t neumann = 0;
    for (Path& p : expected.paths) {
      for (auto [flag, stops] :
           {std::pair{&p.left_neumann, &p.left}, std::pair{&p.right_neumann, &p.right}}) {
        if (*flag) stops->clear();
        neumann += *flag;
        *flag = false;
      }
    }
    mvg_expect_same(expected, via_dvg->document, 1e-9, true, std::string(stem) + " via dvg");
    if (neumann > 0) {
      ASSERT_FALSE(dvg.lost.empty()) << stem;
      EXPECT_EQ(dvg.lost.front(),
                "dvg has no side without colour values: " + std::to_string(neumann) +
                    " Neumann sides are written without colours (black when read)");
    }
    // Written twice, the text is the same.
    EXPECT_EQ(write_mvg(again->document).text, written.text) << stem;
  }
}

TEST(Mvg, BundledExamplesRoundTripWithoutTheirBlur) {
  for (const char* stem : {"poivron", "lady_bug", "flower", "dolphin", "roses", "pink_flowers"}) {
    Result<LoadedDocument> loaded =
        load_document((kDataDir / "examples" / (std::string(stem) + ".xml")).string());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const ForeignText written = write_mvg(loaded->document);
    Result<ForeignDocument> again = parse_mvg(written.text, "written.mvg");
    ASSERT_TRUE(again.ok()) << again.error().message;
    mvg_expect_same(loaded->document, again->document, 1e-9, false, stem);
    ASSERT_FALSE(written.lost.empty());
    EXPECT_NE(written.lost.front().find("mvg has no blur: the blur stops of"), std::string::npos)
        << written.lost.front();
  }
}

TEST(Mvg, NeumannSidesAndEmptySidesAreWrittenAsTheyRead) {
  Document d;
  d.width = 64;
  d.height = 32;
  Path p;
  p.points = {{4, 4}, {20, 8}, {40, 8}, {60, 28}};
  p.left = {ColorStop{0.0, Rgb{10, 20, 30}}, ColorStop{1.0, Rgb{200, 100, 0}}};
  p.right_neumann = true;
  d.paths.push_back(p);
  Path q = p;
  q.right_neumann = false;  // right: no stops, so black
  d.paths.push_back(q);
  const ForeignText w = write_mvg(d);
  EXPECT_NE(w.text.find("dcvTear 0\ndcvLeft 0"), std::string::npos) << w.text;
  Result<ForeignDocument> back = parse_mvg(w.text, "n.mvg");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->document.paths[0].right_neumann);
  EXPECT_FALSE(back->document.paths[0].left_neumann);
  EXPECT_EQ(back->document.paths[0].left, p.left);
  EXPECT_EQ(back->document.paths[1].right, (std::vector<ColorStop>{ColorStop{0.0, Rgb{}}}));
  bool reported = false;
  for (const std::string& l : w.lost)
    reported |= l.find("1 sides without colour stops (black)") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST(Mvg, MalformedInputsNameTheLineAndTheProblem) {
  const std::vector<std::pair<std::string, std::vector<std::string_view>>> cases{
      {"", {"x.mvg: the file is empty"}},
      {"mvg 2.0\n", {"x.mvg:1:", "version '2.0'"}},
      {"svg 1.0\n", {"x.mvg:1:", "not an MVG file"}},
      {"mvg 1.0\ndim 3\n", {"x.mvg:2:", "dim", "2D files only"}},
      {"mvg 1.0\ncolorSpace cie_lab\n", {"x.mvg:2:", "colorSpace 'cie_lab'"}},
      {"mvg 1.0\ncoefficients 7\n", {"x.mvg:2:", "coefficients 7"}},
      // The fuzzer's find: a count beyond any integer type, printed, not cast.
      {"mvg 1.0\ncoefficients 77777777777777777777777\n",
       {"x.mvg:2:", "coefficients 7.777777777777777e+22"}},
      {"mvg 1.0\ndim 1e300\n", {"x.mvg:2:", "dim 1e+300"}},
      {"mvg 1.0\nbp 0 M 0 0 C 1 1 2 2 3 3\n", {"x.mvg:2:", "bp: curve '0' is not declared"}},
      {"mvg 1.0\nc 0 0\nbp 0 M 0 0 C 1 1 2 2\n", {"x.mvg:3:", "incomplete C segment"}},
      {"mvg 1.0\nc 0 0\nbp 0 M 0 zero\n", {"x.mvg:3:", "'zero' is not a number"}},
      {"mvg 1.0\nc 0 0\nbp 0 L 0 0\n", {"x.mvg:3:", "starts with 'M x y'"}},
      {"mvg 1.0\nc 0 0\nbp 0 M 0 0 A 1 1\n", {"x.mvg:3:", "path command 'A' is not supported"}},
      {"mvg 1.0\nc 0 0\ndcv 0 0 1 1\n", {"x.mvg:3:", "fewer than 4 coefficients"}},
      {"mvg 1.0\nc 0 0\ndcvLeft 1 0 1 1 1 1\n", {"x.mvg:3:", "curve '1' is not declared"}},
      {"mvg 1.0\nc 0 0\nbp 0 M 0 0 C 1 1 2 2 3 nan\n", {"x.mvg:3:", "'nan' is not a number"}},
      {"mvg 1.0\nc 0 0\nbp 0 M 0 0 C 1 1 2 2 3 1e999\n", {"x.mvg:3:", "out of range"}},
      {"mvg 1.0\n# dcshape canvas 0 10\n", {"x.mvg:2:", "canvas comment"}},
      {"mvg 1.0\nv 0 0\nc 0 0\n", {}},  // a document without paths: read (canvas from the vertex)
      {"mvg 1.0\nc 0 0\n", {"x.mvg: nothing to read"}},
  };
  for (const auto& [text, parts] : cases) {
    Result<ForeignDocument> r = parse_mvg(text, "x.mvg");
    if (parts.empty()) {
      EXPECT_TRUE(r.ok()) << text;
      continue;
    }
    ASSERT_FALSE(r.ok()) << text;
    for (std::string_view part : parts) {
      EXPECT_NE(r.error().message.find(part), std::string::npos)
          << r.error().message << "\n lacks: " << part;
    }
  }
}

TEST(Mvg, LoadDocumentDetectsMvgByContentAndSaveAsWritesIt) {
  Result<LoadedDocument> loaded = load_document((kMvgDir / "sphere.mvg").string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->format, FileFormat::kMvg);
  EXPECT_TRUE(loaded->document.junctions.has_value());
  EXPECT_GE(loaded->warnings.size(), 3u);
  // The same bytes under another name are still MVG: content, not extension, decides.
  Result<LoadedDocument> renamed = parse_document(slurp(kMvgDir / "sphere.mvg"), "sphere.txt");
  ASSERT_TRUE(renamed.ok());
  EXPECT_EQ(renamed->format, FileFormat::kMvg);

  testing::TempDir dir;
  Result<SavedDocument> saved = save_document_as(loaded->document, dir.file("out.MVG"));
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  EXPECT_EQ(saved->format, FileFormat::kMvg);
  Result<LoadedDocument> back = load_document(dir.file("out.MVG"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->warnings.empty()) << back->warnings.front();
  mvg_expect_same(loaded->document, back->document, 1e-9, false, "saved");

  Result<SavedDocument> refused = save_document_as(loaded->document, dir.file("out.svg"));
  testing::expect_error(refused, {"out.svg", "unknown extension '.svg'", ".xml", ".dvg", ".mvg"});
  EXPECT_FALSE(testing::fs::exists(dir.file("out.svg")));
}

// The render shows the file's colours beside its curves: a pixel 3 px to the left of simple.mvg's
// curve has the left colour there, one to the right the right colour.
TEST(Mvg, RenderShowsTheCurveColoursOnTheirSides) {
  const ForeignDocument f = mvg_read_sample("simple");
  Renderer renderer(2);
  RenderOptions options;
  options.blur = false;
  Result<Image> img = renderer.render(f.document, options);
  ASSERT_TRUE(img.ok()) << img.error().message;
  const Path& p = f.document.paths[0];
  for (const double u : {0.1, 0.35, 0.5, 0.65, 0.9}) {
    const Vec2 at = p.eval(u);
    const Vec2 d = p.segment(0).derivative(u);
    const Vec2 left_normal =
        Vec2{d.y, -d.x} * (1.0 / std::hypot(d.x, d.y));  // y down: the viewer's left
    for (const bool left : {true, false}) {
      const Vec2 q = at + left_normal * (left ? 3.0 : -3.0);
      const int x = static_cast<int>(q.x), y = static_cast<int>(q.y);
      ASSERT_TRUE(x >= 0 && y >= 0 && x < img->width && y < img->height);
      const float* px = img->pixel(x, y);
      const Rgb want = left ? p.left_color(u) : p.right_color(u);
      EXPECT_NEAR(px[0], want.r / 255, 0.06) << "u " << u << (left ? " left" : " right");
      EXPECT_NEAR(px[1], want.g / 255, 0.06) << "u " << u << (left ? " left" : " right");
      EXPECT_NEAR(px[2], want.b / 255, 0.06) << "u " << u << (left ? " left" : " right");
    }
  }
}

}  // namespace
}  // namespace dcshape
