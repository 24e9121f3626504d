#include "iceplan/mpc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "iceplan/dynamics.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/report.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "mpc/warm_start.hpp"

namespace iceplan {

const char* to_string(Fallback fallback) {
  switch (fallback) {
    case Fallback::kNone:
      return "none";
    case Fallback::kPreviousPlan:
      return "previous_plan";
    case Fallback::kStraightLevel:
      return "straight_level";
  }
  return "none";
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

namespace {

constexpr double kTimeTolerance_s = 1e-9;
// Ipopt 3.11's default max_cpu_time.
constexpr double kUnlimitedCpuTime_s = 1e6;
// A cold retry needs at least this much of the step's budget left to be worth starting.
constexpr double kMinRetryBudget_s = 1e-3;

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

// The input of a node-wise sequence at time tau after its node 0, linearly interpolated.
Input input_at(const Eigen::MatrixXd& sequence, double segment_length_s, double tau_s) {
  const int last = static_cast<int>(sequence.rows()) - 1;
  const double position = std::clamp(tau_s / segment_length_s, 0.0, static_cast<double>(last));
  const int s = std::min(static_cast<int>(std::floor(position)), std::max(last - 1, 0));
  const double w = last == 0 ? 0.0 : position - s;
  const int s1 = std::min(s + 1, last);
  return {(1.0 - w) * sequence(s, 0) + w * sequence(s1, 0),
          (1.0 - w) * sequence(s, 1) + w * sequence(s1, 1)};
}

int substeps_for(double duration_s, double h_s) {
  return std::max(1, static_cast<int>(std::ceil(duration_s / h_s - 1e-9)));
}

// Row `row` of `path`: the time, the state, the input applied from then on, and every
// target's true position at that time.
void record_sample(const ContinuousModel& model, double t_s, const Eigen::VectorXd& x,
                   const Input& u, FlownPath& path, int row) {
  path.t_s[row] = t_s;
  path.states.row(row) = x.transpose();
  path.inputs(row, 0) = u.accel_mps2;
  path.inputs(row, 1) = u.bank_rad;
  for (std::size_t k = 0; k < model.targets.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(2 * k);
    path.targets(row, c) = model.targets[k].north_at(t_s);
    path.targets(row, c + 1) = model.targets[k].east_at(t_s);
  }
}

// Flies `sequence` (node 0 at flight time t0) for fly_s seconds in `model` at RK4 steps of
// T/10, appending one row per step start to `path` from `row` on. Returns the next row.
int fly(const ContinuousModel& model, double t0_s, double fly_s, double segment_length_s,
        const Eigen::MatrixXd& sequence, Eigen::VectorXd& x, FlownPath& path, int row) {
  const double h = segment_length_s / kSimulationSubsteps;
  const int steps = substeps_for(fly_s, h);
  for (int i = 0; i < steps; ++i) {
    const double tau = i * segment_length_s / kSimulationSubsteps;
    const double step_h = std::min(h, fly_s - tau);
    const Input u0 = input_at(sequence, segment_length_s, tau);
    const Input u1 = input_at(sequence, segment_length_s, tau + step_h);
    const double t = t0_s + tau;
    record_sample(model, t, x, u0, path, row);
    x = rk4_step(model, t, step_h, x, u0, u1);
    ++row;
  }
  return row;
}

void allocate(FlownPath& path, int rows, int num_states, int num_targets) {
  path.t_s.assign(static_cast<std::size_t>(rows), 0.0);
  path.states.setZero(rows, num_states);
  path.inputs.setZero(rows, 2);
  path.targets.setZero(rows, 2 * num_targets);
}

bool usable(const Solution& solution) {
  return solution.summary.solved && solution.inputs.allFinite() && solution.states.allFinite();
}

// The replan period as a whole number of segments, as the loop flies it.
double replan_period_s(const Scenario& scenario) {
  const double T = scenario.horizon.segment_length_s;
  return static_cast<double>(std::lround(scenario.mpc->replan_every_s / T)) * T;
}

int num_flight_steps(const Scenario& scenario) {
  return std::max(1, static_cast<int>(std::ceil(
                         scenario.mpc->duration_s / replan_period_s(scenario) - kTimeTolerance_s)));
}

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
  const FlownPath& flown = result.flown;
  PathScore along = score_sampled_path(flown.t_s, flown.states, true_model(scenario).targets,
                                       s.overflight_radius_m);
  s.path_length_m = along.path_length_m;
  s.targets = std::move(along.targets);
  for (std::size_t t = 0; t < s.targets.size(); ++t) s.targets[t].name = scenario.targets[t].name;
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(flown.t_s.size());
       k += kSimulationSubsteps) {
    s.accel_effort += flown.inputs(k, 0) * flown.inputs(k, 0);
    s.bank_effort += flown.inputs(k, 1) * flown.inputs(k, 1);
  }
  return s;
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
//   multipliers, mu_init 1, rollout          13 / 37, 24x         24 / 63, 11.5x   <- chosen
//   multipliers, mu_init 10, rollout         15 / 39, 25x         22 / 63, 12.2x
//   chosen, with mu_strategy adaptive        16 / 37, no fewer iterations, 2x the time each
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
  };
  return recipe;
}

void check_mpc_settings(const Scenario& scenario) {
  if (!scenario.mpc) {
    throw InputError("scenario '" + scenario.name +
                     "' has no mpc: section (add one, or --set mpc.duration_s=30)");
  }
  const MpcSettings& mpc = *scenario.mpc;
  const int num_steps = num_flight_steps(scenario);
  for (std::size_t i = 0; i < mpc.inject_failures_at_steps.size(); ++i) {
    const int step = mpc.inject_failures_at_steps[i];
    if (step < num_steps) continue;
    throw ScenarioError(
        scenario.source_path, 0, 0, fmt::format("mpc.inject_failures_at_steps[{}]", i),
        fmt::format("expected a step of this flight, 0 to {} ({} steps: duration_s {} re-planned "
                    "every {} s), got {}",
                    num_steps - 1, num_steps, mpc.duration_s, replan_period_s(scenario), step));
  }
}

MpcResult run_mpc(const Scenario& scenario, const MpcOptions& options) {
  check_mpc_settings(scenario);
  const MpcSettings& mpc = *scenario.mpc;
  const int S = scenario.horizon.segments;
  const double T = scenario.horizon.segment_length_s;
  const double h = T / kSimulationSubsteps;
  const double replan_s = replan_period_s(scenario);
  const int num_steps = num_flight_steps(scenario);
  const int num_targets = static_cast<int>(scenario.targets.size());
  const WarmStartRecipe recipe =
      options.recipe ? *options.recipe : default_warm_start_recipe(scenario);

  // Everything the loop touches is sized here, once (acados's rule): the Planner (NLP
  // structure, Ipopt application), the per-solve scenario, the option lists, the flown path.
  SolveOptions solve_options;
  solve_options.print_log = options.print_ipopt_log;
  Planner planner(scenario, solve_options);
  Scenario next = scenario;
  std::vector<IpoptOption> warm_options, cold_options;
  for (const WarmStartRecipe::Option& option : recipe.options) {
    warm_options.push_back(option.warm);
    cold_options.push_back(option.cold);
  }
  std::vector<IpoptOption> first_options = cold_options;
  first_options.push_back({"max_cpu_time", kUnlimitedCpuTime_s});
  for (const IpoptOption& option : options.resolve_ipopt_options) {
    warm_options.push_back(option);
    cold_options.push_back(option);
  }
  warm_options.push_back({"max_cpu_time", mpc.max_cpu_time_s});
  cold_options.push_back({"max_cpu_time", mpc.max_cpu_time_s});
  const ShiftSettings shift{recipe.guess, recipe.interior_margin, recipe.multipliers};

  const ContinuousModel truth = true_model(scenario);
  MpcResult result;
  int total_rows = 1;
  for (int k = 0; k < num_steps; ++k) {
    total_rows += substeps_for(std::min(replan_s, mpc.duration_s - k * replan_s), h);
  }
  allocate(result.flown, total_rows, state::kNumUav + num_targets, num_targets);
  result.log.reserve(static_cast<std::size_t>(num_steps));
  result.plans.reserve(static_cast<std::size_t>(num_steps));
  Eigen::MatrixXd sequence = Eigen::MatrixXd::Zero(S + 1, 2);  // the inputs flown this step
  Eigen::VectorXd x = start_state(scenario, num_targets);      // the plant
  int row = 0;
  int last_good = -1;  // index into result.plans
  Solution last_solution;

  for (int k = 0; k < num_steps; ++k) {
    const double t = k * replan_s;
    MpcStep step;
    step.step = k;
    step.t_s = t;

    // What the planner knows: the plant's state and the targets' last reported positions.
    const double heard_s =
        std::floor(t / mpc.target_update_every_s + kTimeTolerance_s) * mpc.target_update_every_s;
    next.start = {x[state::kNorth], x[state::kEast], x[state::kSpeed], x[state::kHeading]};
    // A planner that models the drift also extrapolates the last report to the plan's time 0;
    // one that assumes stationary targets takes the report as it is (the thesis, 4.10).
    const double report_age_s = scenario.planner.targets_constant_velocity ? t - heard_s : 0.0;
    for (int i = 0; i < num_targets; ++i) {
      next.targets[i].north_m =
          truth.targets[i].north_at(heard_s) + report_age_s * scenario.targets[i].drift_north_mps;
      next.targets[i].east_m =
          truth.targets[i].east_at(heard_s) + report_age_s * scenario.targets[i].drift_east_mps;
      next.targets[i].uncertainty.initial = x[state::kNumUav + i];
    }

    const bool injected =
        std::find(mpc.inject_failures_at_steps.begin(), mpc.inject_failures_at_steps.end(), k) !=
        mpc.inject_failures_at_steps.end();
    int elapsed_nodes = 0;
    if (last_good >= 0) {
      elapsed_nodes = static_cast<int>(std::lround((t - result.plans[last_good].start_time_s) / T));
    }
    const bool warm = mpc.warm_start && last_good >= 0 && elapsed_nodes < S;
    step.warm_start = warm && !injected;
    // The first plan is made before take-off, with no deadline (first_options): budgeting it
    // would make the whole flight depend on how loaded the machine was at the start (the first
    // cold solve needs ~300 iterations, about the thesis scenarios' budget), and a fallback at
    // t = 0 has no plan to fall back on.
    Solution solution;
    double used_s = 0.0;
    std::string first_status;
    if (injected) {
      step.status = "Injected_Failure";
      step.event = "failure injected";
    } else {
      if (warm && std::find(options.fail_warm_attempt_at_steps.begin(),
                            options.fail_warm_attempt_at_steps.end(),
                            k) != options.fail_warm_attempt_at_steps.end()) {
        solution.summary.status = "Injected_Warm_Failure";
      } else {
        if (warm) {
          const WarmStart start = shifted_warm_start(last_solution, elapsed_nodes, next, shift);
          warm_options.back().value = mpc.max_cpu_time_s;
          solution = planner.solve(next, &start, warm_options);
        } else if (k == 0) {
          solution = planner.solve(next, nullptr, first_options);
        } else {
          cold_options.back().value = mpc.max_cpu_time_s;
          solution = planner.solve(next, nullptr, cold_options);
        }
        ++step.attempts;
        used_s += solution.summary.wall_time_s;
        step.iterations += solution.summary.iterations;
      }
      step.status = solution.summary.status;
      if (!usable(solution) && warm) {
        first_status = solution.summary.status;
        const double remaining_s = mpc.max_cpu_time_s - used_s;
        if (remaining_s > kMinRetryBudget_s) {
          cold_options.back().value = remaining_s;
          solution = planner.solve(next, nullptr, cold_options);
          ++step.attempts;
          used_s += solution.summary.wall_time_s;
          step.iterations += solution.summary.iterations;
          step.retried = true;
          step.status = solution.summary.status;
          step.event = fmt::format("warm solve failed ({}); cold retry with {:.1f} ms left: {}",
                                   first_status, 1e3 * remaining_s, step.status);
        } else {
          step.event =
              fmt::format("warm solve failed ({}); no budget left for a retry", first_status);
        }
      } else if (!usable(solution)) {
        step.event = fmt::format("solve failed ({})", step.status);
      }
    }
    step.solve_wall_ms = 1e3 * used_s;
    step.solved = !injected && usable(solution);

    if (step.solved) {
      MpcPlan plan;
      plan.step = k;
      plan.start_time_s = t;
      plan.states = solution.states;
      plan.inputs = solution.inputs;
      plan.summary = solution.summary;
      result.plans.push_back(std::move(plan));
      last_good = static_cast<int>(result.plans.size()) - 1;
      last_solution = std::move(solution);
      sequence = result.plans[last_good].inputs;
      step.flown_plan = last_good;
    } else {
      // A solution in hand (thesis 4.11): the rest of the last good plan, zero past its end.
      sequence.setZero();
      const int offset =
          last_good >= 0
              ? static_cast<int>(std::lround((t - result.plans[last_good].start_time_s) / T))
              : S + 1;
      if (offset < S) {
        const Eigen::MatrixXd& inputs = result.plans[last_good].inputs;
        sequence.topRows(S + 1 - offset) = inputs.bottomRows(S + 1 - offset);
        step.fallback = Fallback::kPreviousPlan;
        step.flown_plan = last_good;
        step.event += fmt::format("; flying the remaining inputs of the plan solved at t = {} s",
                                  result.plans[last_good].start_time_s);
      } else {
        step.fallback = Fallback::kStraightLevel;
        step.event += "; no plan left: straight and level flight";
      }
    }

    if (options.compare_cold && step.warm_start && step.attempts > 0) {
      cold_options.back().value = mpc.max_cpu_time_s;
      const Solution cold = planner.solve(next, nullptr, cold_options);
      step.cold_status = cold.summary.status;
      step.cold_iterations = cold.summary.iterations;
      step.cold_solve_wall_ms = 1e3 * cold.summary.wall_time_s;
    }

    if (k == 0) {
      // The first plan flown open loop through the true world, over its whole horizon.
      allocate(result.open_loop, S * kSimulationSubsteps + 1, state::kNumUav + num_targets,
               num_targets);
      Eigen::VectorXd open = x;
      const int end = fly(truth, 0.0, S * T, T, sequence, open, result.open_loop, 0);
      record_sample(truth, S * T, open, input_at(sequence, T, S * T), result.open_loop, end);
    }

    const double fly_s = std::min(replan_s, mpc.duration_s - t);
    row = fly(truth, t, fly_s, T, sequence, x, result.flown, row);
    if (k == num_steps - 1)
      record_sample(truth, t + fly_s, x, input_at(sequence, T, fly_s), result.flown, row);
    result.log.push_back(step);
    if (options.on_step) options.on_step(result.log.back());
  }
  result.summary = summarize(scenario, result);
  return result;
}

}  // namespace iceplan
