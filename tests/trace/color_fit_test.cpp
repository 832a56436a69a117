#include "dcshape/trace/color_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "dcshape/formats/document_io.h"
#include "dcshape/render/renderer.h"

namespace dcshape {
namespace {

double psnr_of(const Image& a, const Image& b) {
  double se = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) se += std::pow(double(a.data[i]) - b.data[i], 2);
  return 10 * std::log10(double(a.data.size()) / se);
}

// The oracle is the document itself: its render is the picture, its own stops are the knots,
// and from a grey start the fit finds colours whose render (M c) is within 40 dB of it; the
// renderer, drawing the fitted stops, agrees.
TEST(ColorFit, FindsTheColoursOfARenderedDocument) {
  auto pool = std::make_shared<ThreadPool>(2);
  Result<LoadedDocument> loaded = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/lady_bug.xml");
  ASSERT_TRUE(loaded.ok());
  const Document& doc = loaded->document;
  Renderer renderer(pool);
  const Image picture = *renderer.render(doc);
  const KnotSet knots = knots_of_stops(doc);
  StopOperatorOptions so;
  so.sigma = *blur_field(doc, pool);
  StopOperator op(pool);
  ASSERT_TRUE(op.prepare(doc, knots, so).ok());
  KnotColors c = KnotColors::Constant(knots.count, 3, 0.5);
  Image start;
  op.apply(c, start);
  ColorFitOptions o;
  o.iterations = 40;
  const ColorFitReport r = fit_colors(op, knots, picture, c, o);
  Image fitted;
  op.apply(c, fitted);
  std::printf("from grey: %.1f dB; fitted: %.1f dB in %d iterations\n", psnr_of(start, picture), psnr_of(fitted, picture), r.iterations);
  EXPECT_LT(psnr_of(start, picture), 15.0);
  EXPECT_GT(psnr_of(fitted, picture), 40.0);
  EXPECT_LT(r.rms_end, r.rms_start / 10);
  EXPECT_TRUE((c.array() >= 0.0).all() && (c.array() <= 1.0).all());
}

// The start is the picture next to each knot: on a render of the document's own (unblurred)
// colours, close to the stops themselves.
TEST(ColorFit, StartsFromThePictureBesideTheCurves) {
  auto pool = std::make_shared<ThreadPool>(2);
  Result<LoadedDocument> loaded = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  ASSERT_TRUE(loaded.ok());
  Document doc = loaded->document;
  for (Path& p : doc.paths) p.blur.clear();
  Renderer renderer(pool);
  const Image picture = *renderer.render(doc);
  const KnotSet knots = knots_of_stops(doc);
  StopOperator op(pool);
  ASSERT_TRUE(op.prepare(doc, knots).ok());
  const KnotColors c = initial_knot_colors(op, knots, picture);
  double err = 0;
  int n = 0;
  for (std::size_t p = 0; p < doc.paths.size(); ++p)
    for (std::size_t j = 0; j < knots.left[p].u.size(); ++j) {
      const Rgb want = doc.paths[p].left_color(knots.left[p].u[j]);
      err += std::fabs(c(knots.left[p].first + Eigen::Index(j), 0) * 255 - want.r);
      ++n;
    }
  std::printf("start: mean |error| %.1f levels over %d knots\n", err / n, n);
  EXPECT_LT(err / n, 25.0);
}

TEST(ColorFit, ThinningKeepsWhereTheColourBends) {
  KnotSet k;
  k.left = {{{0, 0.5, 1, 1.5, 2, 2.5, 3}}};
  k.right = {{{0, 1, 2, 3}}};
  k.renumber();
  KnotColors c(k.count, 3);
  // Left: a ramp up to u = 2, then flat; right: one colour.
  for (int j = 0; j < 7; ++j) {
    const double u = k.left[0].u[std::size_t(j)];
    c.row(j) << std::min(u, 2.0) / 4, 0.3, 0.3;
  }
  for (int j = 7; j < 11; ++j) c.row(j) << 0.2, 0.4, 0.6 + (j == 8 ? 0.001 : 0.0);
  KnotColors kept;
  const KnotSet t = thin_knots(k, c, 2.0 / 255, kept);
  EXPECT_EQ(t.left[0].u, (std::vector<double>{0, 2, 3}));
  EXPECT_EQ(t.right[0].u, (std::vector<double>{0}));
  ASSERT_EQ(kept.rows(), 4);
  EXPECT_NEAR(kept(1, 0), 0.5, 1e-12);
  EXPECT_NEAR(kept(3, 2), 0.60025, 1e-12);  // the mean of the one-colour side
}

}  // namespace
}  // namespace dcshape
