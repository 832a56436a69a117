// Tests for model/junctions: hand-built documents with known junctions and joints, and the
// spatial-hash clustering against a brute-force all-pairs oracle.
#include "dcshape/model/junctions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace dcshape {
namespace {

// A one-segment straight path from a to b with handles at thirds.
Path line(Vec2 a, Vec2 b) {
  Path p;
  p.points = {a, lerp(a, b, 1.0 / 3), lerp(a, b, 2.0 / 3), b};
  return p;
}

Document doc_of(std::vector<Path> paths) {
  Document d;
  d.width = 512;
  d.height = 512;
  d.paths = std::move(paths);
  return d;
}

Vec2 direction(double degrees) {
  const double r = degrees * std::numbers::pi / 180.0;
  return {std::cos(r), std::sin(r)};
}

void expect_unit_near(Vec2 got, Vec2 want) {
  EXPECT_NEAR(got.x, want.x, 1e-12);
  EXPECT_NEAR(got.y, want.y, 1e-12);
}

using Pair = std::pair<int, int>;

// ---------------------------------------------------------------------------------------------
// end_tangent

TEST(EndTangent, PointsIntoThePath) {
  Path p;
  p.points = {{0, 0}, {3, 4}, {10, 10}, {20, 0}};
  expect_unit_near(end_tangent(p, false), {0.6, 0.8});
  expect_unit_near(end_tangent(p, true), Vec2(-10, 10) / std::sqrt(200.0));
}

TEST(EndTangent, FallsBackToTheNextDistinctControlPoint) {
  Path p;
  p.points = {{0, 0}, {0, 0}, {0, 5}, {8, 8}};
  expect_unit_near(end_tangent(p, false), {0, 1});
  p.points = {{0, 0}, {0, 0}, {0, 0}, {8, 0}};
  expect_unit_near(end_tangent(p, false), {1, 0});
  p.points = {{0, 0}, {4, 0}, {8, 8}, {8, 8}};
  expect_unit_near(end_tangent(p, true), Vec2(-4, -8) / std::sqrt(80.0));
  // A point-like end segment has no tangent, even though the next segment does.
  p.points = {{1, 1}, {1, 1}, {1, 1}, {1, 1}, {5, 1}, {9, 1}, {12, 1}};
  EXPECT_EQ(end_tangent(p, false), Vec2(0, 0));
  expect_unit_near(end_tangent(p, true), {-1, 0});
  EXPECT_EQ(end_tangent(Path{}, false), Vec2(0, 0));
}

// ---------------------------------------------------------------------------------------------
// Junctions between paths

TEST(Junctions, TwoPathsMeetingSmoothly) {
  const Topology t = find_topology(doc_of({line({0, 0}, {100, 0}), line({100, 0}, {200, 0})}));
  ASSERT_EQ(t.junctions.size(), 1u);
  const Junction& j = t.junctions[0];
  EXPECT_EQ(j.ends, (std::vector<PathEnd>{{0, true}, {1, false}}));
  EXPECT_EQ(j.position, Vec2(100, 0));
  EXPECT_TRUE(j.smooth);
  EXPECT_EQ(j.smooth_pairs, (std::vector<Pair>{{0, 1}}));
  EXPECT_EQ(t.smooth_junction_count(), 1);
  EXPECT_EQ(t.corner_junction_count(), 0);
}

TEST(Junctions, OrientationOfThePathsDoesNotMatter) {
  // End meets end: both tangents point into their own paths, so they are still opposite.
  const Topology t = find_topology(doc_of({line({0, 0}, {100, 0}), line({200, 0}, {100, 0})}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_EQ(t.junctions[0].ends, (std::vector<PathEnd>{{0, true}, {1, true}}));
  EXPECT_TRUE(t.junctions[0].smooth);
}

TEST(Junctions, Corner) {
  const Topology t = find_topology(doc_of({line({0, 0}, {100, 0}), line({100, 0}, {100, 100})}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_FALSE(t.junctions[0].smooth);
  EXPECT_TRUE(t.junctions[0].smooth_pairs.empty());
  EXPECT_EQ(t.smooth_junction_count(), 0);
  EXPECT_EQ(t.corner_junction_count(), 1);
}

TEST(Junctions, TOfThreePathsPairsTheStraightThrough) {
  const Topology t = find_topology(
      doc_of({line({0, 0}, {100, 0}), line({100, 100}, {100, 0}), line({100, 0}, {200, 0})}));
  ASSERT_EQ(t.junctions.size(), 1u);
  const Junction& j = t.junctions[0];
  EXPECT_EQ(j.ends, (std::vector<PathEnd>{{0, true}, {1, true}, {2, false}}));
  EXPECT_EQ(j.smooth_pairs, (std::vector<Pair>{{0, 2}}));
  EXPECT_FALSE(j.smooth);  // the stem is unpaired
}

TEST(Junctions, CrossOfFourPathsIsSmooth) {
  const Vec2 c{50, 50};
  const Topology t = find_topology(
      doc_of({line({0, 50}, c), line(c, {100, 50}), line({50, 0}, c), line(c, {50, 100})}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_EQ(t.junctions[0].smooth_pairs, (std::vector<Pair>{{0, 1}, {2, 3}}));
  EXPECT_TRUE(t.junctions[0].smooth);
}

TEST(Junctions, GreedyPairingTakesTheBestAngle) {
  // Both continuations are within 5° of the first path; the exact one wins, the 3° one is left.
  const Vec2 c{100, 0};
  const Topology t = find_topology(
      doc_of({line({0, 0}, c), line(c, c + direction(3) * 100), line(c, c + direction(0) * 100)}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_EQ(t.junctions[0].smooth_pairs, (std::vector<Pair>{{0, 2}}));
  EXPECT_FALSE(t.junctions[0].smooth);
}

TEST(Junctions, DistanceTolerance) {
  // 0.4 px apart: one junction at the midpoint; 0.6 px: none (default tolerance 0.5 px).
  const Topology near = find_topology(doc_of({line({0, 0}, {100, 0}), line({100.4, 0}, {200, 0})}));
  ASSERT_EQ(near.junctions.size(), 1u);
  EXPECT_NEAR(near.junctions[0].position.x, 100.2, 1e-12);
  EXPECT_TRUE(near.junctions[0].smooth);
  EXPECT_TRUE(find_topology(doc_of({line({0, 0}, {100, 0}), line({100.6, 0}, {200, 0})}))
                  .junctions.empty());
  // Diagonal offsets, which test the grid's neighbouring cells rather than one axis.
  EXPECT_EQ(find_topology(doc_of({line({0, 0}, {100, 0}), line({100.28, 0.28}, {200, 0})}))
                .junctions.size(),
            1u);
  EXPECT_TRUE(find_topology(doc_of({line({0, 0}, {100, 0}), line({100.43, 0.43}, {200, 0})}))
                  .junctions.empty());
  // The tolerance is inclusive (as for Path::is_closed), and options change it.
  EXPECT_EQ(
      find_topology(doc_of({line({0, 0}, {100, 0}), line({100.5, 0}, {200, 0})})).junctions.size(),
      1u);
  JunctionOptions wide;
  wide.distance_tolerance = 1.0;
  EXPECT_EQ(find_topology(doc_of({line({0, 0}, {100, 0}), line({100.6, 0}, {200, 0})}), wide)
                .junctions.size(),
            1u);
}

TEST(Junctions, ChainsOfCloseEndsFormOneJunction) {
  // A–B and B–C are 0.4 px apart, A–C 0.8 px: single linkage puts all three together.
  const Topology t = find_topology(
      doc_of({line({0, 0}, {100, 0}), line({100.4, 0}, {100.4, 90}), line({100.8, 0}, {200, 0})}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_EQ(t.junctions[0].ends.size(), 3u);
}

TEST(Junctions, AngleToleranceBoundary) {
  const Vec2 c{100, 0};
  auto with_turn = [&](double degrees, const JunctionOptions& options = {}) {
    const Topology t =
        find_topology(doc_of({line({0, 0}, c), line(c, c + direction(degrees) * 100)}), options);
    EXPECT_EQ(t.junctions.size(), 1u);
    return !t.junctions.empty() && t.junctions[0].smooth;
  };
  EXPECT_TRUE(with_turn(4.99));
  EXPECT_TRUE(with_turn(-4.99));
  EXPECT_FALSE(with_turn(5.01));
  EXPECT_FALSE(with_turn(-5.01));
  JunctionOptions loose;
  loose.angle_tolerance_deg = 10.0;
  EXPECT_TRUE(with_turn(5.01, loose));
  EXPECT_FALSE(with_turn(10.01, loose));
  JunctionOptions strict;
  strict.angle_tolerance_deg = 0.0;
  EXPECT_TRUE(with_turn(0.0, strict));
  EXPECT_FALSE(with_turn(0.01, strict));
}

TEST(Junctions, DegenerateHandles) {
  // The first path's end handle sits on its end point: the tangent comes from the next point.
  Path a;
  a.points = {{0, 0}, {30, 0}, {100, 0}, {100, 0}};
  Path b;
  b.points = {{100, 0}, {100, 0}, {100, 0}, {200, 0}};
  const Topology t = find_topology(doc_of({a, b}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_TRUE(t.junctions[0].smooth);
  // A segment that is a single point has no tangent and is never smooth.
  Path dot;
  dot.points = {{100, 0}, {100, 0}, {100, 0}, {100, 0}};
  const Topology u = find_topology(doc_of({line({0, 0}, {100, 0}), dot}));
  ASSERT_EQ(u.junctions.size(), 1u);
  EXPECT_EQ(u.junctions[0].ends.size(), 3u);  // the dot's two ends and the line's end
  EXPECT_TRUE(u.junctions[0].smooth_pairs.empty());
}

TEST(Junctions, EmptyAndShortPathsAreIgnored) {
  EXPECT_TRUE(find_topology(Document{}).junctions.empty());
  Path stub;
  stub.points = {{100, 0}, {100, 1}};
  const Topology t = find_topology(doc_of({line({0, 0}, {100, 0}), stub, Path{}}));
  EXPECT_TRUE(t.junctions.empty());
  EXPECT_TRUE(t.joints.empty());
}

TEST(Junctions, OutputIsSortedByFirstEnd) {
  // Junctions {0 start, 2 end}, {0 end, 1 start}, {1 end, 3 start}, built in shuffled order.
  const Topology t = find_topology(doc_of({line({0, 0}, {100, 0}), line({100, 0}, {100, 100}),
                                           line({0, 100}, {0, 0}), line({100, 100}, {200, 200})}));
  ASSERT_EQ(t.junctions.size(), 3u);
  EXPECT_EQ(t.junctions[0].ends, (std::vector<PathEnd>{{0, false}, {2, true}}));
  EXPECT_EQ(t.junctions[1].ends, (std::vector<PathEnd>{{0, true}, {1, false}}));
  EXPECT_EQ(t.junctions[2].ends, (std::vector<PathEnd>{{1, true}, {3, false}}));
}

// ---------------------------------------------------------------------------------------------
// Closed paths and joints

// A circle of radius r about c from four quarter arcs (control distance k·r): every joint and
// the closure are C1.
Path circle(Vec2 c, double r) {
  const double k = 0.5522847498 * r;
  Path p;
  p.points = {c + Vec2{r, 0},  c + Vec2{r, k},  c + Vec2{k, r},   c + Vec2{0, r},   c + Vec2{-k, r},
              c + Vec2{-r, k}, c + Vec2{-r, 0}, c + Vec2{-r, -k}, c + Vec2{-k, -r}, c + Vec2{0, -r},
              c + Vec2{k, -r}, c + Vec2{r, -k}, c + Vec2{r, 0}};
  return p;
}

TEST(ClosedPaths, SmoothClosureIsASmoothJunction) {
  const Topology t = find_topology(doc_of({circle({200, 200}, 50)}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_EQ(t.junctions[0].ends, (std::vector<PathEnd>{{0, false}, {0, true}}));
  EXPECT_TRUE(t.junctions[0].smooth);
  ASSERT_EQ(t.joints.size(), 3u);
  EXPECT_EQ(t.smooth_joint_count(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(t.joints[static_cast<std::size_t>(k)].path, 0);
    EXPECT_EQ(t.joints[static_cast<std::size_t>(k)].index, k + 1);
  }
}

TEST(ClosedPaths, CornerClosure) {
  // A triangle of three straight segments; the closure is 0.3 px short of exact.
  const Vec2 corners[] = {{0, 0}, {100, 0}, {50, 80}, {0.3, 0}};
  Path p;
  p.points = {corners[0]};
  for (int s = 0; s < 3; ++s) {
    const Vec2 a = corners[s], b = corners[s + 1];
    p.points.insert(p.points.end(), {lerp(a, b, 1.0 / 3), lerp(a, b, 2.0 / 3), b});
  }
  const Topology t = find_topology(doc_of({p}));
  ASSERT_EQ(t.junctions.size(), 1u);
  EXPECT_FALSE(t.junctions[0].smooth);
  EXPECT_EQ(t.corner_junction_count(), 1);
  ASSERT_EQ(t.joints.size(), 2u);
  EXPECT_EQ(t.smooth_joint_count(), 0);
}

TEST(Joints, SmoothCornerAndDegenerateHandles) {
  Path p;
  p.points = {{0, 0},    {10, 10},  {20, 10},  {30, 10},  // joint 1 at (30, 10): +x in, +x out
              {50, 10},  {60, 0},   {60, -10},            // joint 2 at (60, −10): up in, +x out
              {70, -10}, {70, -40}, {80, -40},            // joint 3 at (80, −40): +x in, and
              {80, -40}, {90, -40}, {100, -40}};          // a zero outgoing handle: fall back
  const Topology t = find_topology(doc_of({p}));
  ASSERT_EQ(t.joints.size(), 3u);
  EXPECT_TRUE(t.joints[0].smooth);
  EXPECT_FALSE(t.joints[1].smooth);
  EXPECT_TRUE(t.joints[2].smooth);
  EXPECT_EQ(t.smooth_joint_count(), 2);
  // A cusp (the path reverses at the joint) is not smooth, though the tangents are collinear.
  Path cusp;
  cusp.points = {{0, 0}, {10, 0}, {20, 0}, {30, 0}, {20, 0}, {10, 0}, {0, 5}};
  EXPECT_FALSE(find_topology(doc_of({cusp})).joints.at(0).smooth);
}

// ---------------------------------------------------------------------------------------------
// Clustering at scale against brute force

// Union-find over all pairs: the plain oracle for the grid.
std::vector<std::vector<PathEnd>> brute_force_clusters(const Document& doc, double tol) {
  const std::size_t n = 2 * doc.paths.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i];
    return i;
  };
  auto pos = [&](std::size_t e) {
    const Path& p = doc.paths[e / 2];
    return e % 2 ? p.points.back() : p.points.front();
  };
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (distance(pos(a), pos(b)) <= tol) {
        const std::size_t ra = find(a), rb = find(b);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    }
  }
  std::vector<std::vector<PathEnd>> clusters(n);
  for (std::size_t e = 0; e < n; ++e) {
    clusters[find(e)].push_back(PathEnd{static_cast<int>(e / 2), e % 2 == 1});
  }
  std::vector<std::vector<PathEnd>> out;
  for (auto& c : clusters) {
    if (c.size() >= 2) out.push_back(std::move(c));
  }
  return out;  // each sorted, and in order of first end (roots are the smallest index)
}

TEST(Junctions, GridMatchesBruteForceOn4000Paths) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0, 1024), y(0, 768), jitter(-0.35, 0.35);
  std::vector<Path> paths;
  std::vector<Vec2> ends;
  for (int i = 0; i < 4000; ++i) {
    // A third of the ends snap near an earlier end, as in files with many junctions; the rest
    // are free. Jitter up to 0.35 px per axis straddles the 0.5 px tolerance.
    auto pick = [&]() {
      if (!ends.empty() && rng() % 3 == 0) {
        return ends[rng() % ends.size()] + Vec2{jitter(rng), jitter(rng)};
      }
      return Vec2{x(rng), y(rng)};
    };
    const Vec2 a = pick(), b = pick();
    ends.push_back(a);
    ends.push_back(b);
    Path p = line(a, b);
    p.points[1] += Vec2{jitter(rng), jitter(rng)} * 20.0;
    paths.push_back(std::move(p));
  }
  const Document doc = doc_of(std::move(paths));
  const Topology t = find_topology(doc);
  const auto want = brute_force_clusters(doc, 0.5);
  ASSERT_GT(want.size(), 500u);
  ASSERT_EQ(t.junctions.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(t.junctions[i].ends, want[i]) << i;
}

// The same smooth closed path repeated: every start pairs with every end, so pairing all of them
// took memory quadratic in the copies (540 MB and 5.5 s for 5000, from an 885 KB file; found
// while writing the fuzz targets, whose inputs are too small to show it), and clustering the
// coincident ends took quadratic time. Up to kMaxPairedEnds ends pair as before; beyond, the
// junction is a corner.
TEST(Junctions, ManyCoincidentEndsAreACornerWithoutPairs) {
  Path loop;
  loop.points = {{10, 10}, {50, 10}, {-30, 10}, {10, 10}};  // leaves along +x, returns along +x
  const auto repeated = [&](int copies) { return doc_of(std::vector<Path>(copies, loop)); };

  const Topology at_limit = find_topology(repeated(kMaxPairedEnds / 2));
  ASSERT_EQ(at_limit.junctions.size(), 1u);
  EXPECT_EQ(at_limit.junctions[0].ends.size(), std::size_t(kMaxPairedEnds));
  EXPECT_EQ(at_limit.junctions[0].smooth_pairs.size(), std::size_t(kMaxPairedEnds / 2));
  EXPECT_TRUE(at_limit.junctions[0].smooth);

  const Topology beyond = find_topology(repeated(5000));
  ASSERT_EQ(beyond.junctions.size(), 1u);
  EXPECT_EQ(beyond.junctions[0].ends.size(), 10000u);
  EXPECT_TRUE(beyond.junctions[0].smooth_pairs.empty());
  EXPECT_FALSE(beyond.junctions[0].smooth);
  EXPECT_EQ(beyond.corner_junction_count(), 1);

  // Exact duplicates join at once; an end merely near one of them (0.3 px) joins them too, and
  // one 0.3 px farther joins through it (single linkage).
  std::vector<Path> paths(3, loop);
  paths.push_back(line({10.3, 10}, {100, 100}));
  paths.push_back(line({10.6, 10}, {100, 200}));
  const Topology mixed = find_topology(doc_of(paths));
  ASSERT_EQ(mixed.junctions.size(), 1u);
  const std::vector<PathEnd> ends = {{0, false}, {0, true}, {1, false}, {1, true},
                                     {2, false}, {2, true}, {3, false}, {4, false}};
  EXPECT_EQ(mixed.junctions[0].ends, ends);
  const auto want = brute_force_clusters(doc_of(paths), 0.5);
  ASSERT_EQ(want.size(), 1u);
  EXPECT_EQ(mixed.junctions[0].ends, want[0]);
}

}  // namespace
}  // namespace dcshape
