// RefitSystem against an independent dense solve of the same constrained least squares with
// Lagrange multipliers (the paper's formulation), and its exactness on the rest shape.
#include "dcshape/deform/refit.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "common/shapes.h"

namespace dcshape {
namespace {

using testing::circle_path;
using testing::line_path;

// Samples at t = k/n of every segment, in the SampleMap layout (no mesh needed for the refit).
SampleMap make_samples(const Document& doc, int n) {
  SampleMap m;
  m.intervals_per_segment = n;
  m.segment_offset.resize(doc.paths.size());
  for (std::size_t p = 0; p < doc.paths.size(); ++p)
    for (int s = 0; s < doc.paths[p].segment_count(); ++s) {
      m.segment_offset[p].push_back(m.size());
      for (Vec2 q : doc.paths[p].segment(s).sample(n)) m.position.push_back(q);
    }
  return m;
}

// A document with every kind of constraint: a smooth and a corner joint, a junction of three
// ends with a 0.2 px gap, a closed path, a smooth joint with a 3° kink, a degenerate segment.
Document mixed_document() {
  Document d;
  d.width = 200;
  d.height = 200;
  Path a;  // smooth joint at point 3 (exactly collinear handles), corner at point 6
  a.points = {{10, 10}, {30, 5}, {50, 20}, {60, 40}, {65, 50}, {80, 70}, {90, 60}, {100, 80}, {110, 90}, {120, 120}};
  Path b = line_path({120, 120}, {150, 100}, {}, {});     // meets a's end exactly
  Path c = line_path({120.2, 120}, {130, 160}, {}, {});   // 0.2 px away: same junction, with a gap
  Path circle = circle_path({60, 140}, 30, 4, {}, {});
  Path kink;  // smooth within 5° but with a 3° kink at point 3
  const double k = 3.0 * M_PI / 180.0;
  kink.points = {{150, 20}, {160, 20}, {170, 20}, {180, 20}, {180 + 10 * std::cos(k), 20 + 10 * std::sin(k)},
                 {195, 30}, {198, 40}};
  Path dot;  // all four points equal
  dot.points = {{20, 180}, {20, 180}, {20, 180}, {20, 180}};
  d.paths = {a, b, c, circle, kink, dot};
  return d;
}

// The same least squares solved densely with Lagrange multipliers on all 2N coordinates.
std::vector<Vec2> dense_oracle(const Document& rest, const Topology& topo, const SampleMap& sm,
                               const std::vector<Vec2>& deformed) {
  std::vector<int> base;
  int N = 0;
  for (const Path& p : rest.paths) {
    base.push_back(N);
    N += int(p.points.size());
  }
  const int n = sm.intervals_per_segment;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2 * N, 2 * N);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * N);
  for (std::size_t p = 0; p < rest.paths.size(); ++p)
    for (int s = 0; s < rest.paths[p].segment_count(); ++s) {
      const double eta = std::max(rest.paths[p].segment(s).arc_length(1e-6), 1e-3) / (n + 1);
      for (int k = 0; k <= n; ++k) {
        const double t = double(k) / n, u = 1 - t;
        const double B[4] = {u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t};
        const Vec2 q = deformed[std::size_t(sm.index(int(p), s, k))];
        for (int c = 0; c < 2; ++c)
          for (int l = 0; l < 4; ++l) {
            const int r = 2 * (base[p] + 3 * s + l) + c;
            g[r] += eta * B[l] * (c == 0 ? q.x : q.y);
            for (int m = 0; m < 4; ++m) H(r, 2 * (base[p] + 3 * s + m) + c) += eta * B[l] * B[m];
          }
      }
    }
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  auto end_point = [&](const PathEnd& e) { return base[e.path] + (e.at_end ? int(rest.paths[e.path].points.size()) - 1 : 0); };
  auto handle = [&](const PathEnd& e) { return base[e.path] + (e.at_end ? int(rest.paths[e.path].points.size()) - 2 : 1); };
  auto end_sample = [&](const PathEnd& e) {
    return e.at_end ? sm.index(e.path, rest.paths[e.path].segment_count() - 1, n) : sm.index(e.path, 0, 0);
  };
  auto rest_point = [&](int v) {
    for (std::size_t p = rest.paths.size(); p-- > 0;)
      if (v >= base[p]) return rest.paths[p].points[std::size_t(v - base[p])];
    return Vec2{};
  };
  for (const Junction& j : topo.junctions)
    for (std::size_t k = 1; k < j.ends.size(); ++k) {
      const int a = end_point(j.ends[k]), b = end_point(j.ends[0]);
      const bool gap = !(rest_point(a) == rest_point(b));
      const Vec2 d = gap ? deformed[std::size_t(end_sample(j.ends[k]))] - deformed[std::size_t(end_sample(j.ends[0]))] : Vec2{};
      for (int c = 0; c < 2; ++c) {
        Eigen::VectorXd r = Eigen::VectorXd::Zero(2 * N);
        r[2 * a + c] = 1;
        r[2 * b + c] = -1;
        rows.push_back(r);
        rhs.push_back(c == 0 ? d.x : d.y);
      }
    }
  auto tie = [&](int pe, int he, int pf, int hf) {
    const Vec2 ve = rest_point(he) - rest_point(pe), vf = rest_point(hf) - rest_point(pf);
    if (norm(ve) == 0 || norm(vf) == 0) return;
    // Q = ve / vf as complex numbers, as a 2×2 matrix.
    const double den = vf.x * vf.x + vf.y * vf.y;
    const double qr = (ve.x * vf.x + ve.y * vf.y) / den, qi = (ve.y * vf.x - ve.x * vf.y) / den;
    const double Q[2][2] = {{qr, -qi}, {qi, qr}};
    for (int c = 0; c < 2; ++c) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(2 * N);
      r[2 * he + c] += 1;
      r[2 * pe + c] -= 1;
      for (int d = 0; d < 2; ++d) {
        r[2 * hf + d] -= Q[c][d];
        r[2 * pf + d] += Q[c][d];
      }
      rows.push_back(r);
      rhs.push_back(0);
    }
  };
  for (const Joint& jt : topo.joints)
    if (jt.smooth) {
      const int v = base[jt.path] + 3 * jt.index;
      tie(v, v - 1, v, v + 1);
    }
  for (const Junction& j : topo.junctions)
    for (auto [a, b] : j.smooth_pairs) tie(end_point(j.ends[a]), handle(j.ends[a]), end_point(j.ends[b]), handle(j.ends[b]));

  const int C = int(rows.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * N + C, 2 * N + C);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * N + C);
  K.topLeftCorner(2 * N, 2 * N) = H;
  b.head(2 * N) = g;
  for (int i = 0; i < C; ++i) {
    K.block(2 * N + i, 0, 1, 2 * N) = rows[i].transpose();
    K.block(0, 2 * N + i, 2 * N, 1) = rows[i];
    b[2 * N + i] = rhs[i];
  }
  const Eigen::VectorXd x = K.fullPivLu().solve(b);
  std::vector<Vec2> out(static_cast<std::size_t>(N));
  for (int v = 0; v < N; ++v) out[std::size_t(v)] = {x[2 * v], x[2 * v + 1]};
  return out;
}

TEST(Refit, RestShapeIsExact) {
  const Document d = mixed_document();
  const Topology topo = find_topology(d);
  const SampleMap sm = make_samples(d, 20);
  Result<RefitSystem> r = RefitSystem::build(d, topo, sm);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_GT(r->stats().c0_constraints, 0);
  EXPECT_GT(r->stats().c1_constraints, 0);
  EXPECT_TRUE(r->stats().complex_coupling);  // the kinked joint
  const std::vector<Vec2> X = r->solve(sm.position);
  for (std::size_t p = 0; p < d.paths.size(); ++p)
    for (std::size_t i = 0; i < d.paths[p].points.size(); ++i)
      EXPECT_NEAR(distance(X[std::size_t(r->point_index(int(p), int(i)))], d.paths[p].points[i]), 0.0, 1e-9)
          << "path " << p << " point " << i;
}

TEST(Refit, MatchesDenseLagrangeSolve) {
  const Document d = mixed_document();
  const Topology topo = find_topology(d);
  ASSERT_GE(topo.junctions.size(), 2u);
  const SampleMap sm = make_samples(d, 12);
  Result<RefitSystem> r = RefitSystem::build(d, topo, sm);
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (int trial = 0; trial < 3; ++trial) {
    // A smooth warp plus noise: not representable by cubics, so the fit is a real compromise.
    std::vector<Vec2> q = sm.position;
    for (Vec2& p : q) p = Vec2{p.x + 8 * std::sin(p.y / 30.0 + trial), p.y + 5 * std::cos(p.x / 25.0)} + Vec2{noise(rng), noise(rng)};
    const std::vector<Vec2> X = r->solve(q);
    const std::vector<Vec2> Y = dense_oracle(d, topo, sm, q);
    ASSERT_EQ(X.size(), Y.size());
    for (std::size_t v = 0; v < X.size(); ++v) EXPECT_NEAR(distance(X[v], Y[v]), 0.0, 1e-8) << "point " << v;
  }
}

TEST(Refit, SnapClosesGapsAndStraightensKinks) {
  const Document d = mixed_document();
  const Topology topo = find_topology(d);
  const SampleMap sm = make_samples(d, 20);
  RefitOptions o;
  o.snap = true;
  Result<RefitSystem> r = RefitSystem::build(d, topo, sm, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->stats().complex_coupling);
  const std::vector<Vec2> X = r->solve(sm.position);
  // The 0.2 px gap between path a's end and path c's start is closed.
  EXPECT_LT(distance(X[std::size_t(r->point_index(0, 9))], X[std::size_t(r->point_index(2, 0))]), 1e-9);
  // The kinked joint of path 4 is now exactly G1: collinear tangents (with the rest length ratio).
  const Vec2 in = X[std::size_t(r->point_index(4, 3))] - X[std::size_t(r->point_index(4, 2))];
  const Vec2 out = X[std::size_t(r->point_index(4, 4))] - X[std::size_t(r->point_index(4, 3))];
  EXPECT_LT(std::abs(cross(in, out)) / (norm(in) * norm(out)), 1e-9);
  EXPECT_GT(dot(in, out), 0.0);
}

TEST(Refit, ErrorsAreReported) {
  const Document d = mixed_document();
  const Topology topo = find_topology(d);
  Result<RefitSystem> few = RefitSystem::build(d, topo, make_samples(d, 2));
  ASSERT_FALSE(few.ok());
  EXPECT_NE(few.error().message.find("samples per segment"), std::string::npos);
  Document other = d;
  other.paths.pop_back();
  Result<RefitSystem> mismatch = RefitSystem::build(other, find_topology(other), make_samples(d, 10));
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.error().message.find("paths"), std::string::npos);
}

TEST(Refit, ErrorMeasuresDistanceToTheCurve) {
  const Document d = mixed_document();
  const SampleMap sm = make_samples(d, 10);
  EXPECT_LT(refit_error(d, sm, sm.position), 1e-9);
  std::vector<Vec2> moved = sm.position;
  moved[std::size_t(sm.index(1, 0, 5))] += Vec2{0, 2};  // path b is the line (120,120)–(150,100)
  std::vector<double> per;
  const double e = refit_error(d, sm, moved, &per);
  EXPECT_NEAR(e, 2.0 * 30.0 / std::hypot(30.0, 20.0), 1e-6);  // distance to the line, not to the sample
  EXPECT_EQ(per.size(), std::size_t(d.segment_count()));
}

}  // namespace
}  // namespace dcshape
