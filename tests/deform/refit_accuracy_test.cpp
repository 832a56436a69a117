// Refit accuracy: polyline_distance against brute force, the point skinner against the
// binding's own sample weights, the two-sided error against cases with a known answer (and one
// that the one-sided sample error cannot see).
#include "dcshape/deform/refit_accuracy.h"

#include <gtest/gtest.h>

#include <random>

#include "common/shapes.h"
#include "dcshape/deform/deformer.h"
#include "dcshape/formats/document_io.h"

namespace dcshape {
namespace {

double brute_point_to_polyline(Vec2 p, const std::vector<Vec2>& b) {
  if (b.size() == 1) return distance(p, b[0]);
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < b.size(); ++i) {
    const Vec2 ab = b[i + 1] - b[i];
    const double l2 = squared_norm(ab);
    const double t = l2 > 0 ? std::clamp(dot(p - b[i], ab) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, distance(p, b[i] + t * ab));
  }
  return best;
}

double brute_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double worst = 0;
  for (Vec2 p : a) worst = std::max(worst, brute_point_to_polyline(p, b));
  for (Vec2 p : b) worst = std::max(worst, brute_point_to_polyline(p, a));
  return worst;
}

TEST(PolylineDistance, MatchesBruteForceOnCurvesLoopsAndNoise) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + int(rng() % 300), m = 1 + int(rng() % 300);
    std::vector<Vec2> a, b;
    // A spiral or loop with noise, and the same curve moved, noisier and with another count.
    const double turns = 0.2 + 3.0 * (trial % 7) / 6.0, shift = (trial % 5) * 0.7;
    for (int i = 0; i < n; ++i) {
      const double s = double(i) / (n - 1), ang = 2 * M_PI * turns * s;
      a.push_back(Vec2{50 * s * std::cos(ang), 50 * s * std::sin(ang)} + 0.3 * Vec2{u(rng), u(rng)});
    }
    for (int i = 0; i < m; ++i) {
      const double s = m > 1 ? double(i) / (m - 1) : 0.5, ang = 2 * M_PI * turns * s;
      b.push_back(Vec2{50 * s * std::cos(ang) + shift, 50 * s * std::sin(ang)} + (trial % 3) * Vec2{u(rng), u(rng)});
    }
    if (trial % 10 == 0) std::reverse(b.begin(), b.end());  // walked the other way
    if (trial % 13 == 0) b.insert(b.begin() + m / 2, b[std::size_t(m / 2)]);  // a repeated point
    EXPECT_NEAR(polyline_distance(a, b), brute_distance(a, b), 1e-12) << "trial " << trial;
  }
}

TEST(PolylineDistance, ParallelLinesAreTheirOffsetApart) {
  std::vector<Vec2> a, b;
  for (int i = 0; i <= 1000; ++i) {
    a.push_back({0.1 * i, 0.0});
    b.push_back({0.1 * i, 0.75});
  }
  EXPECT_NEAR(polyline_distance(a, b), 0.75, 1e-12);
  EXPECT_EQ(polyline_distance(a, a), 0.0);
}

struct Poivron {
  Document doc;
  Rig rig;
  std::shared_ptr<const Binding> binding;
  std::unique_ptr<Deformer> deformer;
};

Poivron poivron(bool cage) {
  Poivron f;
  Result<LoadedDocument> d = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  EXPECT_TRUE(d.ok());
  if (!d) return f;
  f.doc = d->document;
  if (cage) {
    // A cage that leaves some curves outside it.
    f.rig.cage.rest = {{120, 120}, {400, 120}, {400, 400}, {120, 400}};
  } else {
    for (Vec2 p : {Vec2{150, 150}, Vec2{360, 150}, Vec2{360, 370}, Vec2{150, 370}, Vec2{256, 260}})
      f.rig.handles.push_back(PointHandle{p, {}, 0, 1});
  }
  Result<Binding> b = bind(f.doc, f.rig);
  EXPECT_TRUE(b.ok()) << b.error().message;
  if (!b) return f;
  f.binding = std::make_shared<const Binding>(std::move(*b));
  Result<Deformer> def = Deformer::build(f.doc, f.binding);
  EXPECT_TRUE(def.ok());
  if (def) f.deformer = std::make_unique<Deformer>(std::move(*def));
  return f;
}

std::vector<Affine2> some_transforms(int count) {
  std::vector<Affine2> T(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    T[std::size_t(i)].b = Complex(7.0 * i - 10, 3.0 * (i % 3));
    T[std::size_t(i)].a = std::polar(1.0 + 0.02 * i, 0.03 * i);
  }
  return T;
}

TEST(PointSkinner, AgreesWithTheBindingsSampleWeights) {
  for (bool cage : {false, true}) {
    Poivron f = poivron(cage);
    ASSERT_TRUE(f.deformer);
    const std::vector<Affine2> T = some_transforms(f.binding->handle_count());
    const std::vector<Vec2> expected = f.deformer->deform_samples(T);
    const PointSkinner skinner(*f.binding);
    double worst = 0;
    int outside = 0;
    for (int s = 0; s < f.binding->samples.size(); ++s) {
      worst = std::max(worst, distance(skinner.skin(f.binding->samples.position[std::size_t(s)], T), expected[std::size_t(s)]));
      outside += f.binding->samples.outside[std::size_t(s)];
    }
    EXPECT_LT(worst, 1e-9) << (cage ? "cage" : "points");
    if (cage) EXPECT_GT(outside, 0) << "the cage should leave samples outside";
  }
}

TEST(RefitAccuracy, IsZeroAtRestAndSeesWhatTheSamplesMiss) {
  Poivron f = poivron(false);
  ASSERT_TRUE(f.deformer);
  const std::vector<Affine2> identity(std::size_t(f.binding->handle_count()));
  Result<Document> rest = f.deformer->deform(identity);
  ASSERT_TRUE(rest.ok());
  const RefitAccuracy a = f.deformer->accuracy(*rest, identity);
  EXPECT_LT(a.max_refit_error_px, 1e-9);
  EXPECT_LT(a.max_sample_error_px, 1e-9);
  EXPECT_EQ(a.dense_intervals, 10 * f.binding->samples.intervals_per_segment);

  // Segment 0 of path 0 refitted longer than its skinned image: it passes through every
  // fitting sample (sample error 0) and runs on beyond its end; the two-sided error is how far.
  Document longer = *rest;
  Path& p = longer.paths[0];
  const Vec2 a0 = p.points[0], a3 = p.points[3];
  Document line = *rest;  // rest with segment 0 straight, so that its extension is known
  line.paths[0].points[1] = lerp(a0, a3, 1.0 / 3);
  line.paths[0].points[2] = lerp(a0, a3, 2.0 / 3);
  const Vec2 beyond = a3 + 0.5 * (a3 - a0);
  p.points[1] = lerp(a0, beyond, 1.0 / 3);
  p.points[2] = lerp(a0, beyond, 2.0 / 3);
  p.points[3] = beyond;
  // The line's own samples (the fitting samples of `line` at rest) lie on the longer segment.
  SampleMap fitting = locate_curve_samples(line, f.binding->samples.intervals_per_segment, f.binding->mesh);
  const std::vector<Vec2> moved = skin_samples(fitting, sample_weights_of(fitting, f.binding->vertex_weights), identity);
  const RefitAccuracy b = measure_refit_accuracy(line, longer, *f.binding, identity, fitting, moved);
  EXPECT_NEAR(b.per_segment[0], 0.5 * distance(a0, a3), 1e-9);
  // The sample error does not see it: every fitting sample lies on the longer segment.
  std::vector<double> sample_err;
  refit_error(longer, fitting, moved, &sample_err);
  EXPECT_LT(sample_err[0], 1e-9);
  // Every other segment is where it was, zero both ways, but segment 1, which starts at the
  // moved end.
  for (std::size_t j = 2; j < b.per_segment.size(); ++j) EXPECT_LT(b.per_segment[j], 1e-9) << j;
}

}  // namespace
}  // namespace dcshape
