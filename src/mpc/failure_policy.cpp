#include "mpc/failure_policy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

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

void fall_back(const std::vector<MpcPlan>& plans, int last_good, int elapsed_nodes,
               Eigen::MatrixXd& sequence, MpcStep& step) {
  const auto S = static_cast<int>(sequence.rows()) - 1;
  sequence.setZero();
  if (last_good < 0 || elapsed_nodes >= S) {
    step.fallback = Fallback::kStraightLevel;
    step.event += "; no plan left: straight and level flight";
    return;
  }
  const MpcPlan& plan = plans[static_cast<std::size_t>(last_good)];
  sequence.topRows(S + 1 - elapsed_nodes) = plan.solution.inputs.bottomRows(S + 1 - elapsed_nodes);
  step.fallback = Fallback::kPreviousPlan;
  step.flown_plan = last_good;
  step.event += fmt::format("; flying the remaining inputs of the plan solved at t = {} s",
                            plan.start_time_s);
}

}  // namespace iceplan
