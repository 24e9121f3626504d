// Measures hot-start recipes of the online planner (issue 5): flies one scenario's mpc loop
// once per recipe and prints a table of per-step solve times and iterations, each step paired
// with the same solve started cold (MpcOptions::compare_cold), so that recipes are compared on
// the states their own flights reach and against cold starts from exactly those states.
//
//   bench_mpc_warm_start SCENARIO [--budget-s B] [--recipes SPEC,SPEC,...] [--set key=value ...]
//
// SPEC: see parse_recipe() below, e.g. --recipes 'default,mult=0;mu=0.01'.
//
// A generous budget (default 10 s) lets every solve run to convergence, so a failure in the
// table is a real failure of the recipe, not the noise of a shared machine hitting a deadline.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/heap.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"

namespace {

using iceplan::IpoptOption;
using iceplan::MpcOptions;
using iceplan::percentile;
using iceplan::Scenario;
using iceplan::ShiftGuess;
using iceplan::WarmStartRecipe;

// Replaces (or adds) option `name` of the recipe's warm list.
void set_warm(WarmStartRecipe& recipe, const std::string& name, double value) {
  for (WarmStartRecipe::Option& option : recipe.options) {
    if (option.warm.name == name) {
      option.warm.value = value;
      return;
    }
  }
  recipe.options.push_back({{name, value}, {name, value}});
}

// A recipe from a spec "default" or "key=value;key=value": mult=0|1 (shift the multipliers),
// mu=<mu_init>, push=<every warm_start_*_push/frac>, margin=<interior margin>,
// guess=copy|translate|rollout, ipopt.<option>=<value> (warm and cold alike). Keys not given keep
// default_warm_start_recipe()'s values.
WarmStartRecipe parse_recipe(const std::string& spec, const Scenario& scenario) {
  WarmStartRecipe recipe = iceplan::default_warm_start_recipe(scenario);
  if (spec == "default") return recipe;
  std::size_t start = 0;
  while (start < spec.size()) {
    std::size_t end = spec.find(';', start);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(start, end - start);
    start = end + 1;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw iceplan::InputError("recipe item '" + item + "': key=value");
    const std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    if (key == "mult") {
      recipe.multipliers = value == "1";
    } else if (key == "mu") {
      set_warm(recipe, "mu_init", std::stod(value));
    } else if (key == "push") {
      for (const char* name :
           {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
            "warm_start_slack_bound_frac", "warm_start_mult_bound_push"}) {
        set_warm(recipe, name, std::stod(value));
      }
    } else if (key == "margin") {
      recipe.interior_margin = std::stod(value);
    } else if (key == "guess") {
      if (value == "copy") {
        recipe.guess = ShiftGuess::kCopy;
      } else if (value == "translate") {
        recipe.guess = ShiftGuess::kTranslate;
      } else if (value == "rollout") {
        recipe.guess = ShiftGuess::kRollout;
      } else {
        throw iceplan::InputError("recipe guess '" + value + "': copy, translate or rollout");
      }
    } else if (key.rfind("ipopt.", 0) == 0) {
      // Any other Ipopt option for the warm solves: an integer or a number if it reads as one
      // (Ipopt refuses a number for an integer option such as min_refinement_steps).
      char* parsed_end = nullptr;
      const long integer = std::strtol(value.c_str(), &parsed_end, 10);
      const bool is_integer = parsed_end != value.c_str() && *parsed_end == '\0';
      const double number = std::strtod(value.c_str(), &parsed_end);
      const bool is_number = parsed_end != value.c_str() && *parsed_end == '\0';
      WarmStartRecipe::Option option;
      option.warm = {key.substr(6), value};
      if (is_integer) {
        option.warm.value = static_cast<int>(integer);
      } else if (is_number) {
        option.warm.value = number;
      }
      option.cold = option.warm;  // set for the cold twin too: what the option does to both
      recipe.options.push_back(option);
    } else {
      throw iceplan::InputError("recipe key '" + key +
                                "': mult, mu, push, margin, guess or ipopt.<option>");
    }
  }
  return recipe;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);  // recipes are separated by commas
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    if (end > start) out.push_back(text.substr(start, end - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int run(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(stderr,
               "usage: {} SCENARIO [--budget-s B] [--recipes a,b] [--solvers structured,mumps] "
               "[--set k=v ...]\n",
               argv[0]);
    return 2;
  }
  std::string path = argv[1];
  double budget_s = 10.0;
  std::vector<std::string> names;
  std::vector<std::string> solvers;  // solver.linear_solver values; empty: the scenario's own
  std::vector<iceplan::Override> overrides;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--budget-s" && i + 1 < argc) {
      budget_s = std::atof(argv[++i]);
    } else if (arg == "--recipes" && i + 1 < argc) {
      names = split(argv[++i]);
    } else if (arg == "--solvers" && i + 1 < argc) {
      solvers = split(argv[++i]);
    } else if (arg == "--set" && i + 1 < argc) {
      overrides.push_back(iceplan::parse_override(argv[++i]));
    } else {
      fmt::print(stderr, "unknown argument '{}'\n", arg);
      return 2;
    }
  }
  // One scenario per linear solver, each read through the loader so a bad name is bad input.
  std::vector<Scenario> scenarios;
  if (solvers.empty()) scenarios.push_back(iceplan::load_scenario(path, overrides));
  for (const std::string& solver : solvers) {
    std::vector<iceplan::Override> with_solver = overrides;
    with_solver.push_back(iceplan::parse_override("solver.linear_solver=" + solver));
    scenarios.push_back(iceplan::load_scenario(path, with_solver));
  }
  for (Scenario& each : scenarios) {
    iceplan::require_mpc_section(each);
    each.mpc->max_cpu_time_s = budget_s;
    iceplan::validate(each);  // the budget too
  }
  const Scenario& first = scenarios.front();
  if (names.empty()) names = {"default", "mult=0", "mult=0;mu=0.01", "mult=1;mu=0.1"};
  fmt::print("# {}: S = {}, T = {} s, replan every {} s, {} s flight, budget {} s per solve\n",
             first.name, first.horizon.segments, first.horizon.segment_length_s,
             first.mpc->replan_every_s, first.mpc->duration_s, budget_s);
  fmt::print(
      "# warm columns: the hot-started steps of the recipe's own flight; cold columns: the "
      "same steps solved cold from the same state\n");
  fmt::print(
      "| {:<24} | {:<10} | {:>5} | {:>6} | {:>9} | {:>9} | {:>7} | {:>7} | {:>9} | {:>9} | {:>7} "
      "| {:>10} |\n",
      "recipe", "solver", "steps", "failed", "warm ms50", "warm ms95", "warm it50", "warm it95",
      "cold ms50", "cold ms95", "cold it50", "it ratio");
  fmt::print(
      "|{:-<26}|{:-<12}|{:->7}|{:->8}|{:->11}|{:->11}|{:->9}|{:->9}|{:->11}|{:->11}|{:->9}|{:->12}|"
      "\n",
      "", "", "", "", "", "", "", "", "", "", "", "");
  for (const Scenario& scenario : scenarios) {
    for (const std::string& name : names) {
      MpcOptions options;
      options.recipe = parse_recipe(name, scenario);
      options.compare_cold = true;
      const iceplan::MpcResult result = iceplan::run_mpc(scenario, options);
      std::vector<double> warm_ms, warm_it, cold_ms, cold_it;
      long warm_total = 0, cold_total = 0;
      for (const iceplan::MpcStep& step : result.log) {
        if (!step.warm_start || step.attempts == 0) continue;
        warm_ms.push_back(step.solve_wall_ms);
        warm_it.push_back(step.iterations);
        cold_ms.push_back(step.cold_solve_wall_ms);
        cold_it.push_back(step.cold_iterations);
        warm_total += step.iterations;
        cold_total += step.cold_iterations;
      }
      fmt::print(
          "| {:<24} | {:<10} | {:>5} | {:>6} | {:>9.1f} | {:>9.1f} | {:>9.0f} | {:>9.0f} | "
          "{:>9.1f} | {:>9.1f} | {:>9.0f} | {:>10.2f} |\n",
          name, iceplan::to_string(scenario.solver.linear_solver), result.summary.steps,
          result.summary.failed_attempts, percentile(warm_ms, 0.5), percentile(warm_ms, 0.95),
          percentile(warm_it, 0.5), percentile(warm_it, 0.95), percentile(cold_ms, 0.5),
          percentile(cold_ms, 0.95), percentile(cold_it, 0.5),
          warm_total > 0 ? static_cast<double>(cold_total) / static_cast<double>(warm_total) : NAN);
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  iceplan::keep_large_allocations_on_the_heap();
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_mpc_warm_start: {}\n", e.what());
    return 2;
  }
}
