#include "dcshape/trace/chains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace dcshape {
namespace {

// An edge map with the given pixels on, each at its pixel's centre.
EdgeMap edge_map(int W, int H, const std::vector<std::pair<int, int>>& on) {
  EdgeMap e;
  e.width = W;
  e.height = H;
  const std::size_t n = std::size_t(W) * H;
  e.edge.assign(n, 0);
  e.strength.assign(n, 0.1f);
  e.nx.assign(n, 1.0f);
  e.ny.assign(n, 0.0f);
  e.px.assign(n, 0.0f);
  e.py.assign(n, 0.0f);
  e.lifetime.assign(n, 1);
  e.blur.assign(n, 0.0f);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      e.px[e.index(x, y)] = float(x) + 0.5f;
      e.py[e.index(x, y)] = float(y) + 0.5f;
    }
  for (auto [x, y] : on) e.edge[e.index(x, y)] = 1;
  return e;
}

std::vector<std::pair<int, int>> line(int x0, int y0, int x1, int y1) {
  std::vector<std::pair<int, int>> p;
  const int n = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  for (int i = 0; i <= n; ++i)
    p.push_back({x0 + int(std::lround(double(x1 - x0) * i / n)), y0 + int(std::lround(double(y1 - y0) * i / n))});
  return p;
}

ChainOptions unsmoothed() {
  ChainOptions o;
  o.smoothing_passes = 0;
  return o;
}

TEST(Chains, AStraightRunIsOneOpenChain) {
  const ChainGraph g = link_edges(edge_map(40, 20, line(3, 5, 35, 12)), unsmoothed());
  ASSERT_EQ(g.chains.size(), 1u);
  const EdgeChain& c = g.chains[0];
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.start_node, -1);
  EXPECT_EQ(c.end_node, -1);
  EXPECT_EQ(c.points.size(), 33u);
  // Its ends are the run's ends (either way round).
  const std::set<std::pair<double, double>> ends{{c.points.front().x, c.points.front().y}, {c.points.back().x, c.points.back().y}};
  EXPECT_EQ(ends, (std::set<std::pair<double, double>>{{3.5, 5.5}, {35.5, 12.5}}));
  EXPECT_NEAR(c.length, std::hypot(32.0, 7.0), 4.0);
}

// A staircase (a diagonal line drawn 4-connected) is one chain, its corner pixels absorbed.
TEST(Chains, AStaircaseIsOneChain) {
  std::vector<std::pair<int, int>> on;
  for (int i = 0; i < 20; ++i) on.push_back({5 + i, 5 + i}), on.push_back({6 + i, 5 + i});
  const ChainGraph g = link_edges(edge_map(40, 40, on), unsmoothed());
  ASSERT_EQ(g.chains.size(), 1u);
  EXPECT_TRUE(g.nodes.empty());
}

TEST(Chains, ALoopIsClosed) {
  std::vector<std::pair<int, int>> on;
  for (int i = 0; i < 360; i += 2) {
    const double a = i * 3.14159265358979 / 180;
    on.push_back({int(std::lround(30 + 15 * std::cos(a))), int(std::lround(30 + 15 * std::sin(a)))});
  }
  const ChainGraph g = link_edges(edge_map(60, 60, on));
  ASSERT_EQ(g.chains.size(), 1u);
  EXPECT_TRUE(g.chains[0].closed);
  EXPECT_EQ(g.chains[0].points.front(), g.chains[0].points.back());
}

// A T: the bar is split where the stem meets it; three chain ends meet in one node, exactly.
TEST(Chains, ATIsThreeChainsMeetingInANode) {
  std::vector<std::pair<int, int>> on = line(5, 10, 45, 10);
  for (auto p : line(25, 11, 25, 35)) on.push_back(p);
  const ChainGraph g = link_edges(edge_map(50, 40, on), unsmoothed());
  ASSERT_EQ(g.chains.size(), 3u);
  ASSERT_EQ(g.nodes.size(), 1u);
  int ends = 0;
  for (const EdgeChain& c : g.chains) {
    if (c.start_node == 0) {
      ++ends;
      EXPECT_EQ(c.points.front(), g.nodes[0]);
    }
    if (c.end_node == 0) {
      ++ends;
      EXPECT_EQ(c.points.back(), g.nodes[0]);
    }
  }
  EXPECT_EQ(ends, 3);
  EXPECT_NEAR(g.nodes[0].x, 25.5, 1.01);
  EXPECT_NEAR(g.nodes[0].y, 10.5, 1.01);
}

// An X: four ends in one node.
TEST(Chains, AnXIsFourChainsMeetingInANode) {
  std::vector<std::pair<int, int>> on = line(5, 20, 45, 20);
  for (auto p : line(25, 2, 25, 38)) on.push_back(p);
  const ChainGraph g = link_edges(edge_map(50, 40, on), unsmoothed());
  ASSERT_EQ(g.nodes.size(), 1u);
  int ends = 0;
  for (const EdgeChain& c : g.chains) ends += (c.start_node == 0) + (c.end_node == 0);
  EXPECT_EQ(ends, 4);
}

// A closed loop with a stem touching it: the loop starts and ends at the node where the stem
// meets it (one open chain both of whose ends are there), and the stem ends there too.
TEST(Chains, AStemOnALoopMeetsItAtANode) {
  std::vector<std::pair<int, int>> on;
  for (int i = 0; i < 360; i += 2) {
    const double a = i * 3.14159265358979 / 180;
    on.push_back({int(std::lround(30 + 15 * std::cos(a))), int(std::lround(30 + 15 * std::sin(a)))});
  }
  for (auto p : line(46, 30, 58, 30)) on.push_back(p);
  const ChainGraph g = link_edges(edge_map(64, 60, on), unsmoothed());
  ASSERT_EQ(g.nodes.size(), 1u);
  int ends = 0;
  for (const EdgeChain& c : g.chains) ends += (c.start_node == 0) + (c.end_node == 0);
  EXPECT_EQ(ends, 3);
}

TEST(Chains, ShortRunsAreDropped) {
  std::vector<std::pair<int, int>> on = line(5, 5, 7, 5);  // 3 pixels
  for (auto p : line(5, 15, 30, 15)) on.push_back(p);
  ChainOptions o;
  o.min_pixels = 4;
  const ChainGraph g = link_edges(edge_map(40, 20, on), o);
  ASSERT_EQ(g.chains.size(), 1u);
  EXPECT_GT(g.chains[0].points.size(), 20u);
}

}  // namespace
}  // namespace dcshape
