#include "dcshape/trace/budget.h"

#include <gtest/gtest.h>

#include <random>

namespace dcshape {
namespace {

int used(const std::vector<BudgetChoice>& c, const std::vector<int>& level) {
  int n = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (level[i] >= 0) n += c[i].segments[std::size_t(level[i])];
  return n;
}

TEST(Budget, NoBudgetDrawsEveryChainAtItsTightest) {
  std::vector<BudgetChoice> c(3);
  for (auto& x : c) x = {1.0, {0.5, 1.0}, {4, 2}};
  c[1].segments.clear();  // a chain that was not fitted
  c[1].tolerances.clear();
  EXPECT_EQ(choose_within_budget(c, 0), (std::vector<int>{0, -1, 0}));
}

// Random instances: the budget is never exceeded; with room for every chain at its tightest,
// every chain is drawn so; and the value per segment orders who enters: a chain worth more per
// segment is never left out while one worth less, and no cheaper, is in.
TEST(Budget, KeepsTheBudgetAndTakesTheBestPerSegmentFirst) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(0.1, 10.0);
  std::uniform_int_distribution<int> segs(1, 6);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<BudgetChoice> c(12);
    int loosest = 0;
    for (auto& x : c) {
      const int s = segs(rng);
      x = {value(rng), {0.5, 1.0, 2.0}, {3 * s, 2 * s, s}};
      loosest += s;
    }
    for (int budget : {1, 5, 17, loosest, 3 * loosest}) {
      const std::vector<int> level = choose_within_budget(c, budget);
      EXPECT_LE(used(c, level), budget);
      if (budget >= 3 * loosest)
        for (int l : level) EXPECT_EQ(l, 0);
      for (std::size_t a = 0; a < c.size(); ++a)
        for (std::size_t b = 0; b < c.size(); ++b)
          if (level[a] < 0 && level[b] >= 0 && c[a].segments.back() <= c[b].segments.back())
            EXPECT_LE(c[a].value / c[a].segments.back(), c[b].value / c[b].segments.back() + 1e-12)
                << "trial " << trial << " budget " << budget;
    }
  }
}

}  // namespace
}  // namespace dcshape
