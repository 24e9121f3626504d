#include "mpc/failure_policy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/team.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

// Ipopt 3.11's default max_cpu_time.
constexpr double kUnlimitedCpuTime_s = 1e6;
// A cold retry needs at least this much of the step's budget left to be worth starting.
constexpr double kMinRetryBudget_s = 1e-3;

bool usable(const Solution& solution) {
  return solution.summary.solved && solution.inputs.allFinite() && solution.states.allFinite();
}

bool contains(const std::vector<int>& steps, int step) {
  return std::find(steps.begin(), steps.end(), step) != steps.end();
}

// Whether a test keeps step `step`'s plan from UAV `uav` (mpc.inject_uav_failures_at_steps).
bool plan_lost(const Scenario& scenario, int uav, int step) {
  if (scenario.team.empty()) return false;
  const std::string& name = scenario.team[static_cast<std::size_t>(uav)].name;
  for (const MpcSettings::UavFailures& failures : scenario.mpc->inject_uav_failures_at_steps) {
    if (failures.uav == name && contains(failures.steps, step)) return true;
  }
  return false;
}

// The team's outcome of a step from its UAVs': none when every UAV flew the step's plan, else
// the worst fallback; the first UAV's plan.
void summarize_team_step(MpcStep& step) {
  step.fallback = Fallback::kNone;
  for (const MpcUavStep& uav : step.uavs) {
    if (uav.fallback == Fallback::kStraightLevel) step.fallback = Fallback::kStraightLevel;
    if (uav.fallback == Fallback::kPreviousPlan && step.fallback == Fallback::kNone) {
      step.fallback = Fallback::kPreviousPlan;
    }
  }
  step.flown_plan = step.uavs.front().flown_plan;
}

}  // namespace

StepSolver::StepSolver(Planner& planner, const Scenario& scenario, const WarmStartRecipe& recipe,
                       const MpcOptions& options)
    : planner_(planner),
      max_cpu_time_s_(scenario.mpc->max_cpu_time_s),
      injected_failures_(scenario.mpc->inject_failures_at_steps),
      failed_warm_attempts_(options.fail_warm_attempt_at_steps),
      shift_(shift_settings(recipe)),
      first_options_(ipopt_options(recipe, max_cpu_time_s_)),
      options_(first_options_) {
  // Before max_cpu_time, which stays last: attempt() sets each attempt's budget there.
  for (std::vector<IpoptOption>* list : {&options_.warm, &options_.cold}) {
    list->insert(list->end() - 1, options.resolve_ipopt_options.begin(),
                 options.resolve_ipopt_options.end());
  }
}

Solution StepSolver::attempt(const Scenario& next, const WarmStart* hot, double budget_s,
                             MpcStep& step, double& used_s) {
  RecipeOptions& lists = step.step == 0 && hot == nullptr ? first_options_ : options_;
  std::vector<IpoptOption>& options = hot != nullptr ? lists.warm : lists.cold;
  options.back().value = budget_s;
  Solution solution = planner_.solve(next, hot, options);
  ++step.attempts;
  used_s += solution.summary.wall_time_s;
  step.iterations += solution.summary.iterations;
  return solution;
}

Solution StepSolver::solve(const Scenario& next, const Solution* previous, int elapsed_nodes,
                           MpcStep& step) {
  const bool warm = previous != nullptr;
  Solution solution;
  if (contains(injected_failures_, step.step)) {
    step.status = "Injected_Failure";
    step.event = "failure injected";
    return solution;
  }
  step.warm_start = warm;
  double used_s = 0.0;
  if (warm && contains(failed_warm_attempts_, step.step)) {
    solution.summary.status = "Injected_Warm_Failure";
  } else if (warm) {
    const WarmStart start = planner_.shifted_start(*previous, elapsed_nodes, next, shift_);
    solution = attempt(next, &start, max_cpu_time_s_, step, used_s);
  } else {
    // The first plan is made before take-off, with no deadline: budgeting it would make the
    // whole flight depend on how loaded the machine was at the start (the first cold solve
    // needs ~300 iterations, about the thesis scenarios' budget), and a fallback at t = 0 has
    // no plan to fall back on.
    const double budget_s = step.step == 0 ? kUnlimitedCpuTime_s : max_cpu_time_s_;
    solution = attempt(next, nullptr, budget_s, step, used_s);
  }
  step.status = solution.summary.status;
  if (!usable(solution) && warm) {
    const std::string first_status = solution.summary.status;
    const double remaining_s = max_cpu_time_s_ - used_s;
    if (remaining_s > kMinRetryBudget_s) {
      solution = attempt(next, nullptr, remaining_s, step, used_s);
      step.retried = true;
      step.status = solution.summary.status;
      step.event = fmt::format("warm solve failed ({}); cold retry with {:.1f} ms left: {}",
                               first_status, 1e3 * remaining_s, step.status);
    } else {
      step.event = fmt::format("warm solve failed ({}); no budget left for a retry", first_status);
    }
  } else if (!usable(solution)) {
    step.event = fmt::format("solve failed ({})", step.status);
  }
  step.solve_wall_ms = 1e3 * used_s;
  step.solved = usable(solution);
  return solution;
}

void StepSolver::solve_cold_twin(const Scenario& next, MpcStep& step) {
  options_.cold.back().value = max_cpu_time_s_;
  const Solution cold = planner_.solve(next, nullptr, options_.cold);
  step.cold_status = cold.summary.status;
  step.cold_iterations = cold.summary.iterations;
  step.cold_solve_wall_ms = 1e3 * cold.summary.wall_time_s;
}

const Eigen::MatrixXd& planned_inputs(const Solution& plan, int uav) {
  return plan.team.empty() ? plan.inputs : plan.team.at(static_cast<std::size_t>(uav)).inputs;
}

MpcUavStep fall_back(const std::vector<MpcPlan>& plans, int held, double t_s, double T, int uav,
                     Eigen::MatrixXd& sequence, std::string& event, const std::string& who) {
  const auto S = static_cast<int>(sequence.rows()) - 1;
  const std::string subject = who.empty() ? "" : who + ": ";
  sequence.setZero();
  MpcUavStep flew;
  const int elapsed_nodes =
      held >= 0 ? static_cast<int>(
                      std::lround((t_s - plans[static_cast<std::size_t>(held)].start_time_s) / T))
                : S;
  if (elapsed_nodes >= S) {
    flew.fallback = Fallback::kStraightLevel;
    event += "; " + subject + "no plan left: straight and level flight";
    return flew;
  }
  const MpcPlan& plan = plans[static_cast<std::size_t>(held)];
  sequence.topRows(S + 1 - elapsed_nodes) =
      planned_inputs(plan.solution, uav).bottomRows(S + 1 - elapsed_nodes);
  flew.fallback = Fallback::kPreviousPlan;
  flew.flown_plan = held;
  event += fmt::format("; {}flying the remaining inputs of the plan solved at t = {} s", subject,
                       plan.start_time_s);
  return flew;
}

bool keeps_separation(const Scenario& next, const std::vector<Eigen::MatrixXd>& sequences) {
  if (next.separation_m <= 0.0 || sequences.size() < 2) return true;
  const Mesh mesh = Mesh::uniform(next.horizon.segments, next.horizon.segment_length_s);
  const ContinuousModel model = planner_model(next);
  return !score_team_flights(next, fly_team(next, model, sequences, mesh), model.targets)
              .separation_violated;
}

Dispatcher::Dispatcher(const Scenario& scenario) : scenario_(scenario) {
  const int n = scenario.num_uavs();
  held_.assign(static_cast<std::size_t>(n), -1);
  sequences_.assign(static_cast<std::size_t>(n),
                    Eigen::MatrixXd::Zero(scenario.horizon.segments + 1, input::kCount));
}

void Dispatcher::dispatch(const std::vector<MpcPlan>& plans, int newest, const Scenario& next,
                          double t_s, MpcStep& step) {
  const double T = scenario_.horizon.segment_length_s;
  const int n = scenario_.num_uavs();
  std::vector<MpcUavStep> flew(static_cast<std::size_t>(n));
  std::vector<bool> delivered(static_cast<std::size_t>(n), false);
  bool any_lost = false;
  for (int uav = 0; uav < n; ++uav) {
    const auto u = static_cast<std::size_t>(uav);
    const bool lost = newest >= 0 && plan_lost(scenario_, uav, step.step);
    any_lost = any_lost || lost;
    if (newest >= 0 && !lost) {
      sequences_[u] = planned_inputs(plans[static_cast<std::size_t>(newest)].solution, uav);
      flew[u].flown_plan = newest;
      delivered[u] = true;
      continue;
    }
    if (lost) step.event += "; " + name(uav) + " missed the plan (injected)";
    flew[u] = fall_back(plans, held_[u], t_s, T, uav, sequences_[u], step.event, name(uav));
    flew[u].plan_lost = lost;
  }
  if (any_lost && !keeps_separation(next, sequences_)) {
    // The new plan beside an old one: not planned together. The previous plans were.
    std::vector<std::string> kept;
    std::string event;
    for (int uav = 0; uav < n; ++uav) {
      const auto u = static_cast<std::size_t>(uav);
      if (!delivered[u]) continue;
      flew[u] = fall_back(plans, held_[u], t_s, T, uav, sequences_[u], event, name(uav));
      delivered[u] = false;
      kept.push_back(name(uav));
    }
    step.event +=
        "; the new plan beside a previous one would break the separation: " + join(kept, ", ") +
        " kept the previous plan" + event;
  }
  // Only now, once every UAV has been decided: a UAV sent back above falls back on the plan it
  // held before this step.
  for (int uav = 0; uav < n; ++uav) {
    const auto u = static_cast<std::size_t>(uav);
    held_[u] = delivered[u] ? newest : flew[u].flown_plan;
  }
  if (scenario_.team.empty()) {
    step.fallback = flew.front().fallback;
    step.flown_plan = flew.front().flown_plan;
  } else {
    step.uavs = std::move(flew);
    summarize_team_step(step);
  }
  // A step that solved has no event of its own before a lost plan's.
  if (step.event.rfind("; ", 0) == 0) step.event.erase(0, 2);
}

std::string Dispatcher::name(int uav) const {
  return scenario_.team.empty() ? "" : scenario_.team[static_cast<std::size_t>(uav)].name;
}

}  // namespace iceplan
