#include "dcshape/trace/edge_blur.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcshape/render/renderer.h"

namespace dcshape {
namespace {

// A disc of radius 60 px (four cubic quarter arcs) on a 160² canvas: dark inside, light
// outside, blurred by σ; and the polyline of its circle.
Document disc(double sigma) {
  Document doc;
  doc.width = doc.height = 160;
  Path p;
  const double k = 0.5522847498 * 60.0, cx = 80.3, cy = 79.6;
  const Vec2 e[4] = {{60, 0}, {0, 60}, {-60, 0}, {0, -60}};
  for (int q = 0; q < 4; ++q) {
    const Vec2 a = e[q], b = e[(q + 1) % 4];
    const Vec2 ta = Vec2{-a.y, a.x} / 60.0, tb = Vec2{-b.y, b.x} / 60.0;
    if (q == 0) p.points.push_back(Vec2{cx, cy} + a);
    p.points.push_back(Vec2{cx, cy} + a + ta * k);
    p.points.push_back(Vec2{cx, cy} + b - tb * k);
    p.points.push_back(Vec2{cx, cy} + b);
  }
  p.points.back() = p.points.front();
  p.left = {ColorStop{0, Rgb{200, 180, 90}}};
  p.right = {ColorStop{0, Rgb{30, 40, 120}}};
  p.blur = {BlurStop{0, sigma}};
  doc.paths.push_back(p);
  return doc;
}

std::vector<Vec2> circle() {
  std::vector<Vec2> pts;
  for (int i = 0; i <= 360; ++i) {
    const double a = 2 * std::numbers::pi * i / 360.0;
    pts.push_back(Vec2{80.3 + 60 * std::cos(a), 79.6 + 60 * std::sin(a)});
  }
  return pts;
}

// The σ measured on rendered discs is the σ they were rendered with: within 0.15 px up to 1 px,
// within 8 % above; a sharp edge measures under 0.2 px.
TEST(EdgeBlur, MeasuresTheBlurOfRenderedEdges) {
  Renderer renderer(1);
  for (double sigma : {0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0}) {
    Result<Image> img = renderer.render(disc(sigma));
    ASSERT_TRUE(img.ok());
    const double s = chain_blur(*img, circle());
    std::printf("rendered with sigma %.2f: measured %.2f\n", sigma, s);
    if (sigma == 0.0) EXPECT_LT(s, 0.2);
    else EXPECT_NEAR(s, sigma, std::max(0.15, 0.08 * sigma)) << sigma;
  }
}

TEST(EdgeBlur, AFlatPictureHasNoEdgeToMeasure) {
  Image flat(64, 64, 3);
  for (float& v : flat.data) v = 0.4f;
  EXPECT_EQ(chain_blur(flat, {{10, 10}, {50, 50}}), -1.0);
}

}  // namespace
}  // namespace dcshape
