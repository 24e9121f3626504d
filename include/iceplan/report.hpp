// What a plan achieves, measured after the solve on one yardstick whatever the objective:
// its RK4 re-simulation, and per target how close the path comes, how often it passes over,
// and the information uncertainty the scenario's uncertainty model gives along the path.
#pragma once

#include <optional>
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
  // The field yardstick: a target is observed when the sampled (flown) path comes within its
  // sensor footprint 1/k, where the observation rate b exp(-k rho) has fallen to b/e.
  double flown_min_distance_m = 0.0;
  double sensor_footprint_m = 0.0;
  bool observed = false;
};

// How near a path comes to a zone's real edge (radius_m, without the planning margin).
// Clearance is signed, positive on the allowed side; a flown path violates a zone when its
// clearance drops below -kZoneViolationTolerance_m somewhere (a cm: well above the RK4
// re-simulation's own error, well below anything a crew would care about).
inline constexpr double kZoneViolationTolerance_m = 0.01;
// The plan's last node is held inside the recovery circle exactly; the flown path's end may
// lie a little further out by the re-simulation's deviation (well under a metre on every
// reference scenario): past this it counts as missed.
inline constexpr double kRecoveryTolerance_m = 1.0;
// The same for the approach heading: the flight's heading error at the end is a few
// thousandths of a radian where its position is off by a metre.
inline constexpr double kApproachHeadingSlack_rad = 0.01;
struct ZoneReport {
  std::string name;
  double min_clearance_m = 0.0;  // along the sampled (flown) path
  double min_clearance_t_s = 0.0;
  bool violated = false;
  // Over the planned nodes and collocation points (where the NLP holds the plan to the zone),
  // to the planning circle (radius_m +- margin_m):
  // about 0 where the constraint is active, < 0 where the plan breaks it (an infeasible solve).
  double planned_min_clearance_m = 0.0;
};

// Per zone, the closest approach along a sampled path (rows of `states` at times t_s, columns
// N, E first).
std::vector<ZoneReport> zone_clearances(const std::vector<double>& t_s,
                                        const Eigen::MatrixXd& states,
                                        const std::vector<Zone>& zones);

// From the last sample of a path (rows of `states` at times t_s, N, E first) to the vessel at
// that time; empty without a vessel or samples.
std::optional<double> final_vessel_distance_m(const std::vector<double>& t_s,
                                              const Eigen::MatrixXd& states,
                                              const std::optional<Vessel>& vessel);
// How far the last sample's heading lies from recovery.heading_rad, in [0, pi] (whole turns
// removed); empty without an approach heading or samples.
std::optional<double> final_heading_error_rad(const Eigen::MatrixXd& states,
                                              const std::optional<Recovery>& recovery);

// The yardstick's effort terms: sum a^2 and sum phi^2 over a plan's nodes or a flight's node
// times, each input row [a, phi] (input::kAccel, input::kBank) with its node's weight.
struct InputEffort {
  double accel = 0.0;  // (m/s^2)^2
  double bank = 0.0;   // rad^2

  template <typename Row>
  void add(const Row& u, double weight = 1.0) {
    accel += weight * u[input::kAccel] * u[input::kAccel];
    bank += weight * u[input::kBank] * u[input::kBank];
  }
};

struct PlanReport {
  Trajectory simulation;  // the planner's model flown with the plan's inputs (UAV states)
  double rk4_max_position_deviation_m = 0.0;  // simulation vs planned nodes
  double overflight_radius_m = kDefaultOverflightRadius_m;
  double accel_effort = 0.0;   // sum_j a_j^2 over the nodes
  double bank_effort = 0.0;    // sum_j phi_j^2 over the nodes (rad^2)
  double path_length_m = 0.0;  // of the simulated path
  std::vector<TargetReport> targets;
  std::vector<ZoneReport> zones;  // along the simulated path
  // From the simulated path's end to the vessel at the end of the horizon (with a vessel).
  std::optional<double> final_vessel_distance_m;
  std::optional<double> final_heading_error_rad;  // with recovery.heading_rad
  // The field yardstick over all targets, along the simulated path.
  int observed = 0;                   // targets observed (within 1/k)
  int overflown = 0;                  // targets with at least one overflight
  double uncertainty_integral = 0.0;  // sum of the targets' int U dt
  // With a route start: the same sum along the start's own flight, before the NLP improved it.
  std::optional<double> route_start_uncertainty_integral;
};

// Counts of a scored path: observed and overflown targets, and the summed int U dt.
struct FieldCounts {
  int observed = 0;
  int overflown = 0;
  double uncertainty_integral = 0.0;
};
FieldCounts field_counts(const std::vector<TargetReport>& targets);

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
// What it scores in: the planner's wind (the path the plan flies) with every target's true
// motion and uncertainty (where the targets really are).
ContinuousModel scoring_model(const Scenario& scenario);
// evaluate_plan's yardstick along a given flight of the plan's inputs in scoring_model (rows at
// its RK4 step boundaries, columns N, E, V, psi, then every target's U) instead of its own:
// a team's UAV along the team's flight, whose U has every UAV's observations in it. Leaves
// route_start_uncertainty_integral empty.
PlanReport evaluate_plan_along(const Scenario& scenario, const Solution& solution,
                               const Trajectory& flown,
                               double overflight_radius_m = kDefaultOverflightRadius_m);

}  // namespace iceplan
