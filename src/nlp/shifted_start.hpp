// The hot start of a re-solve, made from the NLP's own layout and bounds: what
// Planner::shifted_start (iceplan/solve.hpp, where the contract is stated) does.
#pragma once

#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "iceplan/solve.hpp"
#include "nlp/collocation_nlp.hpp"

namespace iceplan {

WarmStart shift_plan(const CollocationNlp& nlp, const Solution& previous, int elapsed_nodes,
                     const Scenario& next, const ShiftSettings& settings);

}  // namespace iceplan
