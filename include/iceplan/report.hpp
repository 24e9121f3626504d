// What a plan achieves, measured after the solve: its RK4 re-simulation and, per target,
// how close the planned path comes and when.
#pragma once

#include <string>
#include <vector>

#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

struct TargetReport {
  std::string name;
  double min_distance_m = 0.0;  // over the planned nodes, to the target's true position
  double min_distance_t_s = 0.0;
};

struct PlanReport {
  Trajectory simulation;                    // the planner's model flown with the plan's inputs
  double rk4_max_position_deviation_m = 0;  // simulation vs planned nodes
  std::vector<TargetReport> targets;
};

PlanReport evaluate_plan(const Scenario& scenario, const Solution& solution);

}  // namespace iceplan
