#include "mpc/warm_start.hpp"

#include <string>
#include <utility>
#include <variant>

namespace iceplan {
namespace {

// An option's cold value: the scenario's own solver.ipopt setting if it has one, else `fallback`
// (Ipopt 3.11's default).
IpoptOption cold_value(const Scenario& scenario, IpoptOption fallback) {
  for (const IpoptOption& option : scenario.solver.ipopt) {
    if (option.name == fallback.name) return option;
  }
  return fallback;
}

WarmStartRecipe::Option warm_option(const Scenario& scenario, const std::string& name,
                                    std::variant<std::string, int, double> warm,
                                    std::variant<std::string, int, double> ipopt_default) {
  return {{name, std::move(warm)}, cold_value(scenario, {name, std::move(ipopt_default)})};
}

}  // namespace

// Measured on Ipopt 3.11.9 (MUMPS) with scripts/bench_mpc.sh: iterations of the hot-started
// steps, median / p95, and the cold/warm ratio of total iterations over the flight, every step
// also solved cold from the same state (mpc_targets_1s: 2 drifting targets, S = 30, re-plan
// every 1 s; mpc_hotstart: 5 m/s wind, re-plan every 2 s):
//
//   recipe                                   targets_1s           hotstart (wind)
//   primal only, Ipopt defaults              69 / 112, 6.2x       58 / 126, 5.4x
//   primal only, mu_init 1e-6, pushes 1e-9   122 / 3000, 0.8x, 3 failed
//   multipliers, mu_init 1e-6, pushes 1e-9   45 / 2529, 1.2x, 2 failed
//   multipliers, mu_init 1e-4, pushes 1e-9   35 / 2211, 1.6x, 2 failed
//   multipliers, mu_init 1e-2, pushes 1e-9   14 / 61, 19x         36 / 87, 8.2x
//   multipliers, mu_init 0.1, pushes 1e-9    16 / 44, 21x         34 / 115, 7.8x
//     the same, pushes 1e-6 / 1e-3           16 / 42 / 52, 21x / 18x
//     the same, guess = rollout              15 / 44, 22x         32 / 76, 9.7x
//   multipliers, mu_init 1, rollout          13 / 37, 24x         24 / 63, 11.5x
//   multipliers, mu_init 10, rollout         15 / 39, 25x         22 / 63, 12.2x
//   chosen, with mu_strategy adaptive        16 / 37, no fewer iterations, 2x the time each
//   chosen, min_refinement_steps 0           14 / 37, 24.8x       26 / 63, 12.5x   <- chosen
//
// The last row (structured KKT solver): warm median 11.8 -> 9.5 ms and 27.9 -> 22.2 ms in one
// run, and fewer warm iterations in all (the ratios). Ipopt's compulsory refinement step repeats
// a solve and a residual that the structured solver has already refined to 1e-14, and Ipopt
// still refines any solve whose residual ratio exceeds residual_ratio_max. Offline it is not
// chosen: over B1-B15 from 10 perturbed starts it took 2% more iterations
// (docs/benchmarks/2026-12-16-online-warm-step.md).
//
// The small mu_init that warm-start folklore recommends is what fails here: the shifted point
// is not the new problem's central path (the start state and the targets moved), and started
// at mu = 1e-6 the barrier problem has no room to re-centre, so a few steps stall for thousands
// of iterations. A large mu_init with the shifted multipliers and bound pushes of 1e-9 keeps
// the shift's information and still re-centres (mu falls superlinearly once the point is
// near-optimal); between 1 and 10 the counts plateau. The pushes matter little; the rollout
// guess (every defect near zero) trims the tail.
WarmStartRecipe default_warm_start_recipe(const Scenario& scenario) {
  WarmStartRecipe recipe;
  recipe.guess = ShiftGuess::kRollout;
  recipe.multipliers = true;
  recipe.interior_margin = 1e-8;
  recipe.options = {
      warm_option(scenario, "mu_init", 1.0, 0.1),
      warm_option(scenario, "warm_start_bound_push", 1e-9, 1e-3),
      warm_option(scenario, "warm_start_bound_frac", 1e-9, 1e-3),
      warm_option(scenario, "warm_start_slack_bound_push", 1e-9, 1e-3),
      warm_option(scenario, "warm_start_slack_bound_frac", 1e-9, 1e-3),
      warm_option(scenario, "warm_start_mult_bound_push", 1e-9, 1e-3),
      warm_option(scenario, "min_refinement_steps", 0, 1),
  };
  return recipe;
}

ShiftSettings shift_settings(const WarmStartRecipe& recipe) {
  return {recipe.guess, recipe.interior_margin, recipe.multipliers};
}

RecipeOptions ipopt_options(const WarmStartRecipe& recipe, double max_cpu_time_s) {
  RecipeOptions lists;
  for (const WarmStartRecipe::Option& option : recipe.options) {
    lists.warm.push_back(option.warm);
    lists.cold.push_back(option.cold);
  }
  lists.warm.push_back({"max_cpu_time", max_cpu_time_s});
  lists.cold.push_back({"max_cpu_time", max_cpu_time_s});
  return lists;
}

}  // namespace iceplan
