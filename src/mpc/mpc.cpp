#include "iceplan/mpc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/report.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "mpc/beliefs.hpp"
#include "mpc/failure_policy.hpp"
#include "mpc/plant.hpp"
#include "mpc/reroute.hpp"
#include "mpc/warm_start.hpp"
#include "spelling.hpp"

namespace iceplan {
namespace {

constexpr Spelling<Fallback> kFallbacks[] = {
    {"none", Fallback::kNone},
    {"previous_plan", Fallback::kPreviousPlan},
    {"straight_level", Fallback::kStraightLevel},
};

}  // namespace

const char* to_string(Fallback fallback) { return spelling_of(kFallbacks, fallback); }

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

namespace {

MpcSummary summarize(const Scenario& scenario, const MpcResult& result) {
  MpcSummary s;
  s.steps = static_cast<int>(result.log.size());
  s.duration_s = result.flown.t_s.empty() ? 0.0 : result.flown.t_s.back();
  s.overflight_radius_m = kDefaultOverflightRadius_m;
  std::vector<double> times_ms, iterations;
  for (const MpcStep& step : result.log) {
    if (!step.solved) ++s.failed_steps;
    if (step.retried) ++s.retries;
    if (step.warm_start) ++s.warm_steps;
    if (step.rerouted) ++s.reroutes;
    if (step.fallback == Fallback::kPreviousPlan) ++s.fallbacks_previous_plan;
    if (step.fallback == Fallback::kStraightLevel) ++s.fallbacks_straight_level;
    s.failed_attempts += step.attempts - (step.solved ? 1 : 0);
    s.total_iterations += step.iterations;
    if (step.attempts > 0) {
      times_ms.push_back(step.solve_wall_ms);
      iterations.push_back(step.iterations);
    }
  }
  s.solve_ms_median = percentile(times_ms, 0.5);
  s.solve_ms_p95 = percentile(times_ms, 0.95);
  s.solve_ms_max = times_ms.empty() ? 0.0 : *std::max_element(times_ms.begin(), times_ms.end());
  s.iterations_median = percentile(iterations, 0.5);
  // The same yardstick as an offline plan's re-simulation, along the flight in the true world.
  const Trajectory& flown = result.flown;
  PathScore along = score_sampled_path(flown.t_s, flown.states, true_model(scenario).targets,
                                       s.overflight_radius_m);
  s.path_length_m = along.path_length_m;
  s.targets = std::move(along.targets);
  for (std::size_t t = 0; t < s.targets.size(); ++t) s.targets[t].name = scenario.targets[t].name;
  s.zones = zone_clearances(flown.t_s, flown.states, scenario.zones);
  s.final_vessel_distance_m = final_vessel_distance_m(flown.t_s, flown.states, scenario.vessel);
  s.final_heading_error_rad = final_heading_error_rad(flown.states, scenario.recovery);
  InputEffort effort;
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(flown.t_s.size());
       k += kSimulationSubsteps) {
    effort.add(flown.inputs.row(k));
  }
  s.accel_effort = effort.accel;
  s.bank_effort = effort.bank;
  return s;
}

// A plan superseded by a newer good one: no hot start will read its primal-dual point again.
void drop_primal_dual(Solution& solution) {
  solution.z.resize(0);
  solution.constraint_multipliers.resize(0);
  solution.lower_bound_multipliers.resize(0);
  solution.upper_bound_multipliers.resize(0);
}

}  // namespace

MpcResult run_mpc(const Scenario& scenario, const MpcOptions& options) {
  require_mpc_section(scenario);
  const int S = scenario.horizon.segments;
  const double T = scenario.horizon.segment_length_s;
  const ReplanPeriods periods(scenario);
  const WarmStartRecipe recipe =
      options.recipe ? *options.recipe : default_warm_start_recipe(scenario);

  // Everything the loop touches is sized here, once (acados's rule): the Planner (NLP
  // structure, Ipopt application), the option lists, the scenario it is told, the flown path.
  SolveOptions solve_options;
  solve_options.print_log = options.print_ipopt_log;
  Planner planner(scenario, solve_options);
  StepSolver solver(planner, scenario, recipe, options);
  Beliefs beliefs(scenario);
  RerouteTrigger reroute(scenario);
  Plant plant(scenario, periods);
  Dispatcher dispatcher(scenario);
  MpcResult result;
  result.log.reserve(static_cast<std::size_t>(periods.count));
  result.plans.reserve(static_cast<std::size_t>(periods.count));
  int last_good = -1;  // index into result.plans

  std::vector<Trajectory> open_loop;
  for (int k = 0; k < periods.count; ++k) {
    const double t = periods.start_s(k);
    MpcStep step;
    step.step = k;
    step.t_s = t;
    const Scenario& next = beliefs.at(t, plant);
    const int elapsed_nodes =
        last_good >= 0
            ? static_cast<int>(std::lround((t - result.plans[last_good].start_time_s) / T))
            : 0;
    const std::string reroute_reason = k > 0 ? reroute.reason(next, t) : "";
    // Hot-started while the last good plan still reaches past now and its beliefs hold.
    const bool hot =
        scenario.mpc->warm_start && last_good >= 0 && elapsed_nodes < S && reroute_reason.empty();
    Solution solution =
        solver.solve(next, hot ? &result.plans[last_good].solution : nullptr, elapsed_nodes, step);
    if (!step.warm_start) reroute.routed(next, t);  // a cold solve starts from a new route
    if (!reroute_reason.empty()) {
      step.rerouted = true;
      step.event = "re-routed: " + reroute_reason + (step.event.empty() ? "" : "; " + step.event);
    }

    if (step.solved) {
      if (last_good >= 0) drop_primal_dual(result.plans[last_good].solution);
      result.plans.push_back({k, t, std::move(solution)});
      last_good = static_cast<int>(result.plans.size()) - 1;
    }
    dispatcher.dispatch(result.plans, step.solved ? last_good : -1, next, t, step);

    if (options.compare_cold && step.warm_start && step.attempts > 0) {
      solver.solve_cold_twin(next, step);
    }
    if (k == 0) {
      // The first plan flown open loop through the true world, over its whole horizon.
      open_loop = plant.fly_open_loop(dispatcher.sequences(), t, S * T);
    }
    plant.fly(dispatcher.sequences(), t, periods.length_s(k), k == periods.count - 1);
    result.log.push_back(step);
    if (options.on_step) options.on_step(result.log.back());
  }
  std::vector<Trajectory> flown = plant.take_flown();
  result.flown = flown.front();
  result.open_loop = open_loop.front();
  result.summary = summarize(scenario, result);
  if (!scenario.team.empty()) {
    for (std::size_t uav = 0; uav < flown.size(); ++uav) {
      result.team.push_back({std::move(flown[uav]), std::move(open_loop[uav])});
    }
    std::vector<Trajectory> flights;
    for (const MpcResult::UavFlight& uav : result.team) flights.push_back(uav.flown);
    result.team_report = score_team_flights(scenario, flights, true_model(scenario).targets,
                                            result.summary.overflight_radius_m);
  }
  return result;
}

MpcResult uav_result(const Scenario& scenario, const MpcResult& result, int uav) {
  if (scenario.team.empty()) {
    if (uav != 0) throw std::invalid_argument("uav_result: a one-UAV flight has UAV 0 only");
    return result;
  }
  const auto u = static_cast<std::size_t>(uav);
  MpcResult alone;
  alone.flown = result.team.at(u).flown;
  alone.open_loop = result.team.at(u).open_loop;
  for (const MpcPlan& plan : result.plans) {
    alone.plans.push_back({plan.step, plan.start_time_s, uav_solution(plan.solution, uav)});
  }
  alone.log = result.log;
  for (MpcStep& step : alone.log) {
    step.fallback = step.uavs.at(u).fallback;
    step.flown_plan = step.uavs.at(u).flown_plan;
    step.uavs.clear();
  }
  alone.summary = summarize(uav_scenario(scenario, uav), alone);
  return alone;
}

}  // namespace iceplan
