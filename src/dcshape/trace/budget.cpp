#include "dcshape/trace/budget.h"

#include <algorithm>
#include <queue>

namespace dcshape {

namespace {

// A fit of tolerance ε places the edge about ε/3 off on average; the error of a misplacement
// δ (under a pixel, anti-aliased) grows as δ², that of a missing edge as its reach, a few pixels:
// a fit of tolerance ε keeps 1 − (ε / kReach)² of the value.
constexpr double kReach = 6.0;

}  // namespace

std::vector<int> choose_within_budget(const std::vector<BudgetChoice>& chains, int budget) {
  std::vector<int> level(chains.size(), -1);
  if (budget <= 0) {
    for (std::size_t c = 0; c < chains.size(); ++c) level[c] = chains[c].segments.empty() ? -1 : 0;
    return level;
  }
  auto worth = [&](std::size_t c, int k) {
    const double e = chains[c].tolerances[std::size_t(k)] / kReach;
    return chains[c].value * std::max(0.05, 1.0 - e * e);
  };
  // A move: chain c to level k (from its level, or from not drawn): its gain per segment.
  struct Move {
    double ratio;
    std::size_t chain;
    int to;
    bool operator<(const Move& o) const { return ratio < o.ratio || (ratio == o.ratio && chain > o.chain); }
  };
  std::priority_queue<Move> moves;
  auto push = [&](std::size_t c, int to) {
    const int from = level[c];
    const double gain = worth(c, to) - (from >= 0 ? worth(c, from) : 0.0);
    const int cost = chains[c].segments[std::size_t(to)] - (from >= 0 ? chains[c].segments[std::size_t(from)] : 0);
    moves.push({cost > 0 ? gain / cost : 1e300, c, to});
  };
  for (std::size_t c = 0; c < chains.size(); ++c)
    if (!chains[c].segments.empty()) push(c, int(chains[c].segments.size()) - 1);
  int used = 0;
  while (!moves.empty()) {
    const Move m = moves.top();
    moves.pop();
    const std::size_t c = m.chain;
    const int from = level[c];
    const int cost = chains[c].segments[std::size_t(m.to)] - (from >= 0 ? chains[c].segments[std::size_t(from)] : 0);
    if (used + cost > budget) continue;
    used += cost;
    level[c] = m.to;
    if (m.to > 0) push(c, m.to - 1);
  }
  return level;
}

}  // namespace dcshape
