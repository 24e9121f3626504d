// `solver.coarse_to_fine`: the scenario solved first on a grid of half as many segments over the
// same horizon, whose plan, interpolated to the scenario's own grid, is the fine solve's start.
#pragma once

#include <Eigen/Core>

#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// The fewest segments coarse_to_fine halves; a shorter grid is solved as it is.
inline constexpr int kMinCoarseToFineSegments = 4;

// `fine` with ceil(S / 2) segments over the same horizon S * T: for an even S every coarse node is
// a fine node (segments of 2T); for an odd S the coarse segments are S T / ((S + 1) / 2) long and
// only the first and last nodes coincide.
Scenario coarse_scenario(const Scenario& fine);

// `coarse` (a plan of coarse_scenario(fine)) at the nodes of `fine_layout`, as z: each state by
// the cubic Hermite polynomial of its coarse segment (the end values and the planner model's
// rates there: the collocation's own interpolant), the inputs linearly. At a fine node that is a
// coarse node the values are the coarse node's, exactly.
Eigen::VectorXd interpolate_plan(const Scenario& coarse, const Solution& coarse_plan,
                                 const Scenario& fine, const Layout& fine_layout);

// The fine solve's summary made the total over both solves (iterations, factorizations, times),
// with the coarse solve's own record in summary.coarse_solve.
void add_coarse_solve(const Scenario& coarse, const SolveSummary& coarse_summary,
                      bool fine_started_from_coarse, SolveSummary& fine_summary);

}  // namespace iceplan
