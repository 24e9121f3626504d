// The hot-start recipe of the online planner (WarmStartRecipe, iceplan/mpc.hpp): what is
// shifted and how, and the Ipopt options of a warm solve, each with the value a cold solve on the
// same Ipopt application resets it to. The shift itself is the Planner's (shifted_start).
#pragma once

#include <vector>

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solve.hpp"

namespace iceplan {

// What Planner::shifted_start is asked to do.
ShiftSettings shift_settings(const WarmStartRecipe& recipe);

// A recipe's option lists for warm and for cold solves, each ending with max_cpu_time (at
// max_cpu_time_s; an attempt sets its own budget there: back()).
struct RecipeOptions {
  std::vector<IpoptOption> warm;
  std::vector<IpoptOption> cold;
};
RecipeOptions ipopt_options(const WarmStartRecipe& recipe, double max_cpu_time_s);

}  // namespace iceplan
