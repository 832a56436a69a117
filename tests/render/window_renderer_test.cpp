// Window renders against the whole render of the same image: equal within 1/255 at every pixel.
#include "dcshape/render/window_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dcshape/formats/document_io.h"

namespace dcshape {
namespace {

Document load_example(const char* name) {
  Result<LoadedDocument> loaded = load_document(std::string(DCSHAPE_DATA_DIR "/examples/") + name);
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded ? loaded->document : Document{};
}

// The largest difference, any channel, between `window` and that part of `whole`.
double window_difference(const Image& whole, const Image& window, PixelRect at) {
  double worst = 0.0;
  for (int y = 0; y < at.height; ++y)
    for (int x = 0; x < at.width; ++x)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, double(std::fabs(window.pixel(x, y)[c] - whole.pixel(at.x + x, at.y + y)[c])));
  return worst;
}

// Both renders converge to the solver's default tolerance (0.5/255 per iteration); the window's
// largest difference is printed beside the bound.
void expect_window_matches(const char* file, double scale, std::vector<PixelRect> windows, long long base_pixels,
                           bool blur = true) {
  const Document doc = load_example(file);
  RenderOptions o;
  o.scale = scale;
  o.blur = blur;
  Renderer whole_renderer;
  Result<Image> whole = whole_renderer.render(doc, o);
  ASSERT_TRUE(whole.ok()) << whole.error().message;
  o.window_base_pixels = base_pixels;
  for (const PixelRect& w : windows) {
    RenderOptions wo = o;
    wo.window = w;
    Renderer r;
    Result<Image> part = r.render(doc, wo);
    ASSERT_TRUE(part.ok()) << part.error().message;
    ASSERT_EQ(part->width, w.width);
    ASSERT_EQ(part->height, w.height);
    const double d = window_difference(*whole, *part, w);
    std::printf("%s ×%g%s window %d×%d at (%d, %d): largest difference %.3f/255\n", file, scale,
                blur ? "" : " without blur", w.width, w.height, w.x, w.y, d * 255.0);
    EXPECT_LE(d, 1.0 / 255) << file << " window at (" << w.x << ", " << w.y << ")";
  }
}

// Poivron at 4× (2048²) from a 512² base: two nested window levels; windows that cut through
// the pepper's outline and its highlights, one at a corner of the image, one at an edge.
TEST(WindowRenderer, PoivronWindowsEqualTheWholeRender) {
  expect_window_matches("poivron.xml", 4.0,
                        {{700, 500, 640, 400}, {0, 0, 300, 260}, {1500, 900, 548, 300}, {1000, 1800, 333, 248}},
                        512 * 512);
}

// Without the blur the finest level has only its margin around the window (no blur reach): the
// edges' errors must fade across it. The default levels (a 512² base for poivron at 4×).
TEST(WindowRenderer, PoivronWindowsWithoutBlurEqualTheWholeRender) {
  expect_window_matches("poivron.xml", 4.0,
                        {{700, 500, 640, 400}, {350, 800, 512, 512}, {1024, 512, 512, 512}, {0, 1500, 512, 548}},
                        RenderOptions{}.window_base_pixels, false);
}

// Roses (800 × 642, 3 765 segments) at 2× from its own size.
TEST(WindowRenderer, RosesWindowsEqualTheWholeRender) {
  expect_window_matches("roses.xml", 2.0, {{500, 400, 480, 300}, {1200, 0, 400, 500}}, 800 * 642);
}

// A window of an image no larger than the base is cut from the whole render: exact.
TEST(WindowRenderer, SmallImageWindowIsTheWholeRenderCut) {
  const Document doc = load_example("lady_bug.xml");
  RenderOptions o;
  Renderer r;
  Result<Image> whole = r.render(doc, o);
  ASSERT_TRUE(whole.ok());
  o.window = {40, 30, 100, 80};
  Result<Image> part = Renderer().render(doc, o);
  ASSERT_TRUE(part.ok()) << part.error().message;
  EXPECT_LE(window_difference(*whole, *part, o.window), 1e-6);
}

TEST(WindowRenderer, WindowOutsideTheImageIsRefused) {
  const Document doc = load_example("lady_bug.xml");
  RenderOptions o;
  o.window = {doc.width - 10, 0, 20, 20};
  Result<Image> part = Renderer().render(doc, o);
  ASSERT_FALSE(part.ok());
  EXPECT_NE(part.error().message.find("not inside"), std::string::npos) << part.error().message;
}

// Warm: the same window again after a small move of one curve equals a cold render of it.
TEST(WindowRenderer, WarmWindowAfterAnEditEqualsACold) {
  Document doc = load_example("poivron.xml");
  RenderOptions o;
  o.scale = 4.0;
  o.window = {700, 500, 640, 400};
  o.window_base_pixels = 512 * 512;
  Renderer warm;
  ASSERT_TRUE(warm.render(doc, o).ok());
  for (Vec2& p : doc.paths[0].points) p.x += 1.5;
  Result<Image> a = warm.render(doc, o);
  ASSERT_TRUE(a.ok());
  Result<Image> b = Renderer().render(doc, o);
  ASSERT_TRUE(b.ok());
  EXPECT_LE(window_difference(*b, *a, {0, 0, o.window.width, o.window.height}), 1.0 / 255);
}

// A drag: the same window, frame after frame, while a curve moves. The blur's reach under the
// window moves with it; the finest level stays where it is while it holds that reach, so that
// every frame after the first starts warm (the old window moved on the fifth frame here and
// started cold), and the last frame still equals a cold render of it.
TEST(WindowRenderer, DragFramesStayWarmAndEqualACold) {
  Document doc = load_example("poivron.xml");
  RenderOptions o;
  o.scale = 8.0;
  o.window = {4096 / 2 - 640, 4096 / 2 - 400, 1280, 800};
  WindowRenderer drag(std::make_shared<ThreadPool>(2));
  Image a;
  ASSERT_TRUE(drag.render(doc, o, a).ok());
  const PixelRect first = drag.levels().back().window;
  for (int frame = 1; frame <= 6; ++frame) {
    for (Vec2& p : doc.paths[0].points) p.x += 0.25;
    ASSERT_TRUE(drag.render(doc, o, a).ok());
    EXPECT_TRUE(drag.levels().back().warm) << "frame " << frame;
    EXPECT_EQ(drag.levels().back().window, first) << "frame " << frame;
  }
  Result<Image> b = Renderer().render(doc, o);
  ASSERT_TRUE(b.ok());
  const double d = window_difference(*b, a, {0, 0, o.window.width, o.window.height});
  std::printf("poivron ×8 drag, last frame against a cold render: largest difference %.3f/255\n", d * 255.0);
  EXPECT_LE(d, 1.0 / 255);
}

// A window that is the whole image (a view zoomed out to the canvas) is the whole render, warm
// from the renderer's last frame.
TEST(WindowRenderer, WholeImageWindowIsTheWarmWholeRender) {
  const Document doc = load_example("poivron.xml");
  Renderer r;
  Result<Image> whole = r.render(doc, RenderOptions{});
  ASSERT_TRUE(whole.ok());
  RenderOptions o;
  o.window = {0, 0, whole->width, whole->height};
  Result<Image> view = r.render(doc, o);
  ASSERT_TRUE(view.ok());
  EXPECT_TRUE(r.stats().warm);
  EXPECT_LE(window_difference(*whole, *view, o.window), 1.0 / 255);
}

}  // namespace
}  // namespace dcshape
