// `solver.coarse_to_fine`: the scenario solved first on a grid of half as many segments over the
// same horizon, whose plan, interpolated to the scenario's own grid (nlp/plan_interpolation.hpp),
// is the fine solve's start. The passes are run by nlp/passes.hpp.
#pragma once

#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

// The fewest segments coarse_to_fine halves; a shorter grid is solved as it is.
inline constexpr int kMinCoarseToFineSegments = 4;

// `fine` with ceil(S / 2) segments over the same horizon S * T: for an even S every coarse node is
// a fine node (segments of 2T); for an odd S the coarse segments are S T / ((S + 1) / 2) long and
// only the first and last nodes coincide.
Scenario coarse_scenario(const Scenario& fine);

// The coarse solve's own record (summary.coarse_solve).
CoarseSolve coarse_solve_record(const Scenario& coarse, const SolveSummary& coarse_summary,
                                int fine_iterations, bool fine_started_from_coarse);

}  // namespace iceplan
