#include "dcshape/trace/stop_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dcshape/formats/document_io.h"
#include "dcshape/render/renderer.h"

namespace dcshape {
namespace {

Document load_example(const std::string& name) {
  Result<LoadedDocument> r = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/" + name);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? r->document : Document{};
}

// The knot colours of a document's own stops (its knots_of_stops), in colour units.
KnotColors colors_of_stops(const Document& doc, const KnotSet& knots) {
  KnotColors c(knots.count, 3);
  for (std::size_t p = 0; p < doc.paths.size(); ++p)
    for (bool right : {false, true}) {
      const KnotSet::Side& side = knots.side(int(p), right);
      for (std::size_t j = 0; j < side.u.size(); ++j) {
        const Rgb v = right ? doc.paths[p].right_color(side.u[j]) : doc.paths[p].left_color(side.u[j]);
        c.row(side.first + Eigen::Index(j)) << v.r / 255.0, v.g / 255.0, v.b / 255.0;
      }
    }
  return c;
}

double psnr_float(const Image& a, const Image& b) {
  double se = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    const double d = std::clamp(a.data[i], 0.0f, 1.0f) - std::clamp(b.data[i], 0.0f, 1.0f);
    se += d * d;
  }
  return 10.0 * std::log10(1.0 / (se / double(a.data.size())));
}

// M·c with the document's own stops is its render (the renderer's converged solve, blur and
// edges): the operator is the renderer's, up to the fixed-count solve and the knots that fall
// inside a flattened chord.
TEST(StopOperator, ApplyWithTheDocumentsStopsIsItsRender) {
  auto pool = std::make_shared<ThreadPool>(2);
  for (const char* name : {"poivron.xml", "lady_bug.xml"}) {
    const Document doc = load_example(name);
    const KnotSet knots = knots_of_stops(doc);
    StopOperatorOptions o;
    Result<std::vector<float>> sigma = blur_field(doc, pool);
    ASSERT_TRUE(sigma.ok());
    o.sigma = *sigma;
    StopOperator op(pool);
    ASSERT_TRUE(op.prepare(doc, knots, o).ok());
    Image mine;
    op.apply(colors_of_stops(doc, knots), mine);
    Renderer renderer(pool);
    Result<Image> ref = renderer.render(doc);
    ASSERT_TRUE(ref.ok());
    const double db = psnr_float(mine, *ref);
    std::printf("%s: M·c against dcshape render: %.1f dB PSNR\n", name, db);
    EXPECT_GT(db, 45.0) << name;
  }
}

// ⟨M c, r⟩ = ⟨c, Mᵀ r⟩ for random c and r: the transpose is the operator's, with blur and
// edges (solves run to convergence: 40 iterations).
TEST(StopOperator, TransposeSatisfiesTheDotProductTest) {
  auto pool = std::make_shared<ThreadPool>(2);
  const Document doc = load_example("lady_bug.xml");
  const KnotSet knots = knots_by_arc_length(doc, 6.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  StopOperatorOptions o;
  o.solve_iterations = 40;
  Result<std::vector<float>> sigma = blur_field(doc, pool);
  ASSERT_TRUE(sigma.ok());
  o.sigma = *sigma;
  StopOperator op(pool);
  ASSERT_TRUE(op.prepare(doc, knots, o).ok());
  KnotColors c(knots.count, 3);
  for (Eigen::Index i = 0; i < c.size(); ++i) c.data()[i] = unit(rng);
  Image r(doc.width, doc.height, 3);
  for (float& v : r.data) v = float(unit(rng) - 0.5);
  Image mc;
  op.apply(c, mc);
  KnotColors mtr;
  op.apply_transpose(r, mtr);
  double lhs = 0, rhs = 0;
  for (std::size_t i = 0; i < r.data.size(); ++i) lhs += double(mc.data[i]) * r.data[i];
  for (Eigen::Index i = 0; i < c.size(); ++i) rhs += c.data()[i] * mtr.data()[i];
  EXPECT_NEAR(lhs, rhs, 1e-4 * std::fabs(lhs));
}

// The fixed count of the fit's solves (12) is accurate to 1e-3 of the converged operator, both
// ways, for a fit's inputs: knot colours, and a residual (the original software's PNG less
// dcshape's render).
TEST(StopOperator, TwelveIterationsAreWithinOneThousandthOfConverged) {
  auto pool = std::make_shared<ThreadPool>(2);
  for (const char* name : {"poivron", "lady_bug", "flower"}) {
    const Document doc = load_example(std::string(name) + ".xml");
    const KnotSet knots = knots_by_arc_length(doc, 6.0);
    Result<Image8> png = read_png(std::string(DCSHAPE_DATA_DIR) + "/examples/" + name + ".png");
    ASSERT_TRUE(png.ok());
    Renderer renderer(pool);
    Result<Image> render = renderer.render(doc);
    ASSERT_TRUE(render.ok());
    Image r(doc.width, doc.height, 3);
    for (std::size_t i = 0; i < r.data.size(); ++i) r.data[i] = png->data[i] / 255.0f - render->data[i];
    KnotColors c(knots.count, 3);
    for (Eigen::Index i = 0; i < c.rows(); ++i) c.row(i) << (i * 7919 % 100) / 100.0, 0.5, (i % 7) / 7.0;
    Image m[2];
    KnotColors g[2];
    int k = 0;
    for (int iterations : {80, 12}) {
      StopOperatorOptions o;
      o.solve_iterations = iterations;
      StopOperator op(pool);
      ASSERT_TRUE(op.prepare(doc, knots, o).ok());
      op.apply(c, m[k]);
      op.apply_transpose(r, g[k]);
      ++k;
    }
    double e = 0, n = 0;
    for (std::size_t i = 0; i < m[0].data.size(); ++i) {
      e += std::pow(m[1].data[i] - m[0].data[i], 2);
      n += std::pow(m[0].data[i], 2);
    }
    const double forward = std::sqrt(e / n), transpose = (g[1] - g[0]).norm() / g[0].norm();
    std::printf("%s: 12 iterations, relative error %.1e (M c), %.1e (M' r)\n", name, forward, transpose);
    EXPECT_LT(forward, 1e-3) << name;
    EXPECT_LT(transpose, 1e-3) << name;
  }
}

TEST(StopOperator, RefusesAnEmptyCanvasAndMismatchedKnots) {
  auto pool = std::make_shared<ThreadPool>(1);
  StopOperator op(pool);
  Document empty;
  EXPECT_FALSE(op.prepare(empty, KnotSet{}).ok());
  const Document doc = load_example("poivron.xml");
  KnotSet knots;
  const Status s = op.prepare(doc, knots);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("38"), std::string::npos);
}

}  // namespace
}  // namespace dcshape
