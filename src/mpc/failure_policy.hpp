// The retry/fallback policy of a step of the online planner (thesis 4.11): a solve that fails,
// is infeasible or overruns its CPU budget never stops the flight. A failed hot-started attempt
// is retried cold once if the step's budget has room for it; a step left without a plan flies
// the rest of the last good plan (zero past its end), else straight and level. A team's UAV that
// a plan did not reach does the same, and the others fly the new plan beside it only while the
// separation holds.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "iceplan/solve.hpp"
#include "mpc/warm_start.hpp"

namespace iceplan {

// The Planner's attempts at one step: the budgets, the hot start, the cold retry, and the
// failures tests inject (mpc.inject_failures_at_steps, MpcOptions::fail_warm_attempt_at_steps).
class StepSolver {
 public:
  StepSolver(Planner& planner, const Scenario& scenario, const WarmStartRecipe& recipe,
             const MpcOptions& options);

  // Solves step `step.step` for `next`: hot-started from `previous` (solved elapsed_nodes
  // segments ago) when one is given, cold otherwise. Fills the step's warm_start, attempts,
  // iterations, solve_wall_ms, status, event and solved; returns the last attempt's solution.
  Solution solve(const Scenario& next, const Solution* previous, int elapsed_nodes, MpcStep& step);
  // The same step solved from a cold start, not flown (MpcOptions::compare_cold): step.cold_*.
  void solve_cold_twin(const Scenario& next, MpcStep& step);

 private:
  Solution attempt(const Scenario& next, const WarmStart* hot, double budget_s, MpcStep& step,
                   double& used_s);

  Planner& planner_;
  double max_cpu_time_s_;
  std::vector<int> injected_failures_;
  std::vector<int> failed_warm_attempts_;
  ShiftSettings shift_;
  RecipeOptions first_options_;  // the first plan's (before take-off)
  RecipeOptions options_;        // every re-solve's: the recipe's and MpcOptions' resolve options
};

// UAV `uav`'s inputs in a plan (one row [a, phi] per node): a team plan's part, or the plan's.
const Eigen::MatrixXd& planned_inputs(const Solution& plan, int uav);

// The inputs UAV `uav` flies from flight time t_s when the step gave it no plan, into `sequence`
// (S + 1 nodes of T): plans[held], the plan it holds, from the node reached by now on, zero past
// its end; straight and level when it holds none (held < 0) or none of it is left. Returns what
// it flew and adds why to `event`, the sentence prefixed by `who` (a team's UAV) when given.
MpcUavStep fall_back(const std::vector<MpcPlan>& plans, int held, double t_s, double T, int uav,
                     Eigen::MatrixXd& sequence, std::string& event, const std::string& who = "");

// Whether the team flying `sequences` (each UAV's S + 1 nodes of next.horizon) from its start in
// `next` keeps next's separation along the RK4 flights in the planner's model (always, without
// separation_m). What decides whether a UAV that missed a plan can fly beside the others' new one.
bool keeps_separation(const Scenario& next, const std::vector<Eigen::MatrixXd>& sequences);

// What every UAV flies at a step: the newest plan where it reached the UAV, else the plan the UAV
// holds (fall_back). It remembers each UAV's plan across steps, as a UAV that misses one keeps
// flying the last it received.
class Dispatcher {
 public:
  explicit Dispatcher(const Scenario& scenario);

  // Each UAV's inputs for the step last dispatched (S + 1 nodes of T), what the plant flies.
  const std::vector<Eigen::MatrixXd>& sequences() const { return sequences_; }

  // Step `step` at flight time t_s, planned for `next`: plans[newest] is the step's plan, -1
  // when it made none. Fills the step's fallback, flown_plan and event, and a team's uavs.
  void dispatch(const std::vector<MpcPlan>& plans, int newest, const Scenario& next, double t_s,
                MpcStep& step);

 private:
  std::string name(int uav) const;

  const Scenario& scenario_;
  std::vector<int> held_;  // per UAV, the plan it flies (index into MpcResult::plans); -1: none
  std::vector<Eigen::MatrixXd> sequences_;  // per UAV, the inputs flown this step
};

}  // namespace iceplan
