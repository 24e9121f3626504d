// What a plan achieves, measured after the solve on one yardstick whatever the objective:
// its RK4 re-simulation, and per target how close the path comes, how often it passes over,
// and the information uncertainty the scenario's uncertainty model gives along the path.
#pragma once

#include <string>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

inline constexpr double kDefaultOverflightRadius_m = 5.0;

struct TargetReport {
  std::string name;
  double min_distance_m = 0.0;  // over the planned nodes, to the target's true position
  double min_distance_t_s = 0.0;
  int overflights = 0;  // separate entries into the overflight radius along the simulated path
  double uncertainty_integral = 0.0;  // int_0^{S T} U dt along the simulated path (trapezoid)
  double uncertainty_final = 0.0;     // U at the end of the horizon
};

struct PlanReport {
  Trajectory simulation;  // the planner's model flown with the plan's inputs (UAV states)
  double rk4_max_position_deviation_m = 0.0;  // simulation vs planned nodes
  double overflight_radius_m = kDefaultOverflightRadius_m;
  double accel_effort = 0.0;   // sum_j a_j^2 over the nodes
  double bank_effort = 0.0;    // sum_j phi_j^2 over the nodes (rad^2)
  double path_length_m = 0.0;  // of the simulated path
  std::vector<TargetReport> targets;
};

// The yardstick along a sampled path (an RK4 re-simulation, or an online flight): `states`
// has one row per time of `t_s`, columns [N, E, V, psi, U_0 ..] with one U per target of
// `targets`. Per target: the closest approach over the samples and its time, separate entries
// into the overflight radius, int U dt (trapezoid) and the final U; and the path's length.
struct PathScore {
  double path_length_m = 0.0;
  std::vector<TargetReport> targets;  // names left empty: the caller knows them
};
PathScore score_sampled_path(const std::vector<double>& t_s, const Eigen::MatrixXd& states,
                             const std::vector<TargetMotion>& targets, double overflight_radius_m);

// Uncertainty is scored for every target (modelled in the NLP or not) with its true motion,
// along the path the plan flies in the planner's model.
PlanReport evaluate_plan(const Scenario& scenario, const Solution& solution,
                         double overflight_radius_m = kDefaultOverflightRadius_m);

}  // namespace iceplan
