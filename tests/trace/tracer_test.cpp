#include "dcshape/trace/tracer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <random>

#include "dcshape/deform/affine.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/edit/history.h"
#include "dcshape/edit/local_edit.h"
#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/junctions.h"
#include "dcshape/render/renderer.h"
#include "dcshape/weights/binding.h"

namespace dcshape {
namespace {

Image float_picture(const Image8& a) {
  Image r(a.width, a.height, 3);
  for (std::size_t i = 0; i < std::size_t(a.width) * a.height; ++i)
    for (int c = 0; c < 3; ++c) r.data[i * 3 + c] = a.data[i * std::size_t(a.channels) + c] / 255.0f;
  return r;
}

Image example_png(const std::string& name) {
  Result<Image8> r = read_png(std::string(DCSHAPE_DATA_DIR) + "/" + name);
  EXPECT_TRUE(r.ok()) << name;
  return r.ok() ? float_picture(*r) : Image{};
}

Image render_of(const Document& doc) {
  Renderer renderer(2);
  Result<Image> img = renderer.render(doc);
  EXPECT_TRUE(img.ok());
  return img.ok() ? *img : Image{};
}

// A picture dcshape rendered from a known document traces back to one whose render is within
// 30 dB of it (measured: poivron 36.8 dB with 235 segments, its own 109; lady_bug 39.7 dB with
// 383, its own 150), and within 28 dB under a budget of the document's own segment count.
TEST(Trace, ARenderTracesBackToItsPicture) {
  for (const char* name : {"poivron.xml", "lady_bug.xml"}) {
    Result<LoadedDocument> loaded = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/" + name);
    ASSERT_TRUE(loaded.ok());
    const Image picture = render_of(loaded->document);
    TraceOptions o;
    o.threads = 2;
    Result<TraceResult> r = trace(picture, o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    std::printf("%s: %d segments, %.1f dB PSNR, SSIM %.3f\n", name, r->report.segments, r->report.psnr, r->report.ssim);
    EXPECT_GT(r->report.psnr, 30.0) << name;
    EXPECT_GT(r->report.ssim, 0.95) << name;
    o.max_segments = loaded->document.segment_count();
    Result<TraceResult> budget = trace(picture, o);
    ASSERT_TRUE(budget.ok());
    EXPECT_LE(budget->report.segments, o.max_segments);
    EXPECT_GT(budget->report.psnr, 28.0) << name;
  }
}

// A flat picture has no edge: no paths, and the flat colour is the document's background.
TEST(Trace, AFlatPictureIsItsColourAndNoCurves) {
  Image flat(40, 30, 3);
  for (std::size_t i = 0; i < flat.data.size(); i += 3) flat.data[i] = 0.2f, flat.data[i + 1] = 0.6f, flat.data[i + 2] = 0.8f;
  Result<TraceResult> r = trace(flat);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->document.paths.empty());
  EXPECT_EQ(r->document.background, (Rgb{51, 153, 204}));
  EXPECT_TRUE(std::isinf(r->report.psnr));
  // Saved and read back, it renders as the flat colour.
  Result<Document> back = parse_curveset_xml(write_curveset_xml(r->document), "flat.xml");
  ASSERT_TRUE(back.ok());
  const Image8 again = to_rgb8(render_of(*back));
  EXPECT_EQ(again.data[0], 51);
  EXPECT_EQ(again.data[1], 153);
  EXPECT_EQ(again.data[2], 204);
}

// A disc of one colour on another: one closed path, one colour each side.
TEST(Trace, ATwoColourDiscIsOneClosedPathWithTheTwoColours) {
  const int W = 120, H = 100;
  Image disc(W, H, 3);
  const Rgb inside{200, 40, 30}, outside{20, 60, 180};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      // Area-sampled: 4 × 4 points per pixel.
      int in = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          const double px = x + (sx + 0.5) / 4, py = y + (sy + 0.5) / 4;
          in += std::hypot(px - 61.3, py - 48.7) < 30.0;
        }
      const double a = in / 16.0;
      float* p = disc.pixel(x, y);
      p[0] = float((a * inside.r + (1 - a) * outside.r) / 255);
      p[1] = float((a * inside.g + (1 - a) * outside.g) / 255);
      p[2] = float((a * inside.b + (1 - a) * outside.b) / 255);
    }
  Result<TraceResult> r = trace(disc);
  ASSERT_TRUE(r.ok());
  const Document& doc = r->document;
  ASSERT_EQ(doc.paths.size(), 1u);
  const Path& p = doc.paths[0];
  EXPECT_TRUE(p.is_closed());
  // The circle within half a pixel all round.
  for (int s = 0; s < p.segment_count(); ++s)
    for (double t = 0; t <= 1.0; t += 0.125)
      EXPECT_NEAR(std::hypot(p.segment(s).eval(t).x - 61.3, p.segment(s).eval(t).y - 48.7), 30.0, 0.5);
  ASSERT_EQ(p.left.size(), 1u);
  ASSERT_EQ(p.right.size(), 1u);
  // Which side is inside depends on the direction: the colours are the two, within 4 levels.
  const Rgb a = p.left[0].color, b = p.right[0].color;
  const bool left_inside = std::fabs(a.r - inside.r) < std::fabs(b.r - inside.r);
  const Rgb in = left_inside ? a : b, out = left_inside ? b : a;
  for (auto [got, want] : {std::pair{in, inside}, std::pair{out, outside}}) {
    EXPECT_NEAR(got.r, want.r, 4);
    EXPECT_NEAR(got.g, want.g, 4);
    EXPECT_NEAR(got.b, want.b, 4);
  }
  EXPECT_GT(r->report.psnr, 35.0);
}

// Every budget is kept, and the same picture and options give the same document.
TEST(Trace, KeepsTheBudgetAndRepeatsItself) {
  Result<LoadedDocument> loaded = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/lady_bug.xml");
  ASSERT_TRUE(loaded.ok());
  Renderer renderer(2);
  RenderOptions half;
  half.scale = 0.5;  // 256²: the budget's choices, four times as fast
  Result<Image> rendered = renderer.render(loaded->document, half);
  ASSERT_TRUE(rendered.ok());
  const Image picture = *rendered;
  for (int budget : {1, 10, 60}) {
    TraceOptions o;
    o.max_segments = budget;
    o.threads = 2;
    Result<TraceResult> a = trace(picture, o);
    ASSERT_TRUE(a.ok());
    EXPECT_LE(a->report.segments, budget);
    EXPECT_GT(a->report.segments, budget / 2);
    Result<TraceResult> b = trace(picture, o);
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(write_curveset_xml(a->document), write_curveset_xml(b->document)) << budget;
  }
}

// A traced document is like any other: it saves and reads back as itself, its junctions are
// the structure it was made with, it binds, deforms, refits, renders and takes local edits.
TEST(Trace, ATracedDocumentBindsDeformsAndSaves) {
  const Image picture = example_png("photos/coffee.png");
  TraceOptions o;
  o.max_segments = 400;
  o.threads = 2;
  Result<TraceResult> r = trace(picture, o);
  ASSERT_TRUE(r.ok());
  const Document& doc = r->document;
  EXPECT_GT(r->report.junctions, 10);
  EXPECT_GT(r->report.closed_paths, 0);
  ASSERT_TRUE(check_structure(doc, *doc.junctions, 1e-9).ok());
  Result<Document> back = parse_curveset_xml(write_curveset_xml(doc), "coffee.xml");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->paths, doc.paths);
  EXPECT_EQ(back->junctions, doc.junctions);

  // Four handles in the corners of the cup's picture; the top-right one moved.
  Rig rig;
  for (Vec2 h : {Vec2{60, 50}, Vec2{450, 50}, Vec2{60, 290}, Vec2{450, 290}}) rig.handles.push_back(PointHandle{h});
  Result<Binding> binding = bind(doc, rig);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  Result<Deformer> deformer = Deformer::build(doc, std::make_shared<const Binding>(std::move(*binding)));
  ASSERT_TRUE(deformer.ok()) << deformer.error().message;
  rig.handles[1].translate = Vec2{30, -10};
  Result<Document> moved = deformer->deform(handle_transforms(rig));
  ASSERT_TRUE(moved.ok()) << moved.error().message;
  EXPECT_EQ(moved->paths.size(), doc.paths.size());
  EXPECT_NE(moved->paths, doc.paths);
  // The junctions hold: every junction's ends still meet.
  const Topology t = topology_of(*moved);
  for (const Junction& j : t.junctions)
    for (const PathEnd& e : j.ends) {
      const Path& p = moved->paths[std::size_t(e.path)];
      EXPECT_LT(distance(e.at_end ? p.points.back() : p.points.front(), j.position), 1e-6);
    }
  Renderer renderer(2);
  EXPECT_TRUE(renderer.render(*moved).ok());

  // A local edit: a junction of the trace dragged 6 px keeps every end there together; undo
  // gives the trace back exactly.
  Document edited = doc;
  History history;
  LocalEditor editor(edited, history, LocalEditor::Options{});
  const Topology before = topology_of(edited);
  ASSERT_FALSE(before.junctions.empty());
  const Junction& j = before.junctions[before.junctions.size() / 2];
  const Pick pick = editor.begin_drag(j.position);
  ASSERT_TRUE(pick.found());
  editor.move_drag(pick.position + Vec2{6, 3});
  EXPECT_TRUE(editor.end_drag());
  EXPECT_NE(edited.paths, doc.paths);
  for (const Junction& k : topology_of(edited).junctions)
    for (const PathEnd& e : k.ends) {
      const Path& p = edited.paths[std::size_t(e.path)];
      EXPECT_LT(distance(e.at_end ? p.points.back() : p.points.front(), k.position), 1e-6);
    }
  EXPECT_TRUE(editor.undo());
  EXPECT_EQ(edited.paths, doc.paths);
}

TEST(Trace, RefusesWhatItCannotTrace) {
  Image one(1, 1, 3);
  EXPECT_NE(trace(one).error().message.find("too small"), std::string::npos);
  Image pic(8, 8, 3);
  TraceOptions o;
  o.max_segments = -1;
  EXPECT_NE(trace(pic, o).error().message.find("budget"), std::string::npos);
  o = TraceOptions{};
  o.detail = 1.5;
  EXPECT_NE(trace(pic, o).error().message.find("detail"), std::string::npos);
  pic.data[5] = std::nanf("");
  EXPECT_NE(trace(pic).error().message.find("not a number"), std::string::npos);
}

TEST(Trace, ReportsProgressAndCanBeCancelled) {
  const Image picture = example_png("examples/poivron.png");
  std::vector<double> seen;
  std::vector<std::string> stages;
  TraceOptions o;
  o.progress = [&](const std::string& stage, double done) {
    seen.push_back(done);
    if (stages.empty() || stages.back() != stage) stages.push_back(stage);
  };
  Result<TraceResult> r = trace(picture, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_EQ(stages, (std::vector<std::string>{"edges", "chains", "curves", "blur", "colours", "score", "done"}));
  std::vector<std::string> timed;
  for (const TraceStageTime& t : r->report.times) timed.push_back(t.stage);
  EXPECT_EQ(timed, (std::vector<std::string>{"edges", "chains", "curves", "blur", "colours", "score"}));

  // Cancelled from the progress callback in the middle of the colour fit.
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  o.progress = [&](const std::string&, double done) {
    if (done > 0.5) cancel = true;
  };
  Result<TraceResult> c = trace(picture, o);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, kTraceCancelled);
}

// A picture with alpha is traced as it looks over the background (white by default).
TEST(Trace, APictureWithAlphaIsTracedOverTheBackground) {
  Picture p;
  p.width = 16;
  p.height = 12;
  p.rgb.assign(std::size_t(16 * 12 * 3), 0.0f);
  p.alpha.assign(std::size_t(16 * 12), 0.0f);
  Result<TraceResult> r = trace(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->document.background, (Rgb{255, 255, 255}));
  TraceOptions o;
  o.background = Rgb{10, 20, 30};
  r = trace(p, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->document.background, (Rgb{10, 20, 30}));
}

// Pictures with every kind of trouble for the chains and fits (noise everywhere, a checkerboard's
// crossings, one-pixel dots, thin strips, the smallest size): each traces to a document that
// saves, reads back as itself, has a valid junction structure and renders.
TEST(Trace, AnyPictureTracesToAValidDocument) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  auto make = [&](int W, int H, auto&& value) {
    Image img(W, H, 3);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = value(x, y, c);
    return img;
  };
  const std::vector<std::pair<const char*, Image>> pictures = {
      {"noise", make(64, 48, [&](int, int, int) { return unit(rng); })},
      {"checkerboard", make(48, 48, [](int x, int y, int) { return ((x / 6 + y / 6) % 2) ? 0.9f : 0.1f; })},
      {"dots", make(40, 30, [](int x, int y, int c) { return (x % 7 == 3 && y % 5 == 2) ? float(c) / 2 : 0.5f; })},
      {"strip", make(3, 200, [](int, int y, int c) { return (y / 10) % 2 ? 0.2f : 0.3f * c; })},
      {"smallest", make(2, 2, [](int x, int y, int) { return float(x ^ y); })},
      {"gradient", make(50, 40, [](int x, int y, int c) { return (x + y + c * 9) / 100.0f; })}};
  for (const auto& [name, picture] : pictures)
    for (int budget : {0, 7}) {
      TraceOptions o;
      o.max_segments = budget;
      o.threads = 1;
      Result<TraceResult> r = trace(picture, o);
      ASSERT_TRUE(r.ok()) << name << ": " << r.error().message;
      const Document& doc = r->document;
      if (budget > 0) EXPECT_LE(doc.segment_count(), budget) << name;
      ASSERT_TRUE(doc.junctions.has_value());
      EXPECT_TRUE(check_structure(doc, *doc.junctions, 1e-9).ok()) << name;
      for (const Path& p : doc.paths)
        for (Vec2 q : p.points) EXPECT_TRUE(is_finite(q)) << name;
      Result<Document> back = parse_curveset_xml(write_curveset_xml(doc), std::string(name) + ".xml");
      ASSERT_TRUE(back.ok()) << name << ": " << back.error().message;
      EXPECT_EQ(back->paths, doc.paths) << name;
      EXPECT_EQ(r->render.width, picture.width);
      EXPECT_TRUE(std::isfinite(r->report.ssim)) << name;
    }
}

}  // namespace
}  // namespace dcshape
