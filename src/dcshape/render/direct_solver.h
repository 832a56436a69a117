// Direct sparse solve of a GridSystem (CHOLMOD supernodal Cholesky through Eigen), in double
// precision. The oracle for the multigrid solver's tests and the baseline of its benchmark.
#pragma once

#include <vector>

#include "dcshape/render/grid_system.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct DirectSolveStats {
  double assemble_ms = 0, factor_ms = 0, solve_ms = 0;
  long long nonzeros = 0;  ///< of the assembled matrix
};

/// Solves A u = rhs for all four channels. Returns the solution in the padded layout of
/// `system` (ghosts 0). Fails if the matrix is not positive definite (a region with no curve);
/// `regularization` is added to every diagonal entry to allow such regions (solution 0 there).
Result<std::vector<f4>> solve_direct(const GridSystem& system, double regularization = 0.0,
                                     DirectSolveStats* stats = nullptr);

}  // namespace dcshape
