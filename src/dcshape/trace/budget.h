// The segment budget: which chains to draw, and how tightly, when the document may have at most
// N cubic segments (`dcshape trace --max-segments N`).
//
// Each chain has been fitted at a few tolerances (the tightest first); a looser fit costs fewer
// segments and places the edge less exactly. A chain's value is what drawing it would take from
// the error, so it is estimated as its contrast squared along its length, times what a fit of
// tolerance ε keeps of it (1 − (ε / 6 px)²: an edge drawn a fraction of a pixel off still cuts
// nearly all the error it would leave undrawn, which spreads a few pixels either side). The choice is the greedy one for
// a knapsack with a choice per item: the best value per segment first, each chain entering at
// its loosest fit and tightened while the budget lasts and the gain per segment is the best left.
#pragma once

#include <vector>

namespace dcshape {

struct BudgetChoice {
  /// The value of drawing the chain at all (its contrast² × length, arbitrary units).
  double value = 0.0;
  std::vector<double> tolerances;  ///< the fits' tolerances, pixels, increasing
  std::vector<int> segments;       ///< the segments of each fit
};

/// Per chain: the index of the fit it is drawn with, or −1 (not drawn). budget ≤ 0: every chain
/// with its tightest fit.
std::vector<int> choose_within_budget(const std::vector<BudgetChoice>& chains, int budget);

}  // namespace dcshape
