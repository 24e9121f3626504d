#include "iceplan/report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace iceplan {

PathScore score_sampled_path(const std::vector<double>& t_s, const Eigen::MatrixXd& states,
                             const std::vector<TargetMotion>& targets, double overflight_radius_m) {
  PathScore score;
  const auto rows = static_cast<Eigen::Index>(t_s.size());
  for (Eigen::Index k = 1; k < rows; ++k) {
    score.path_length_m += std::hypot(states(k, state::kNorth) - states(k - 1, state::kNorth),
                                      states(k, state::kEast) - states(k - 1, state::kEast));
  }
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const TargetMotion& motion = targets[t];
    const Eigen::Index u = state::kNumUav + static_cast<Eigen::Index>(t);
    TargetReport target;
    target.min_distance_m = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (Eigen::Index k = 0; k < rows; ++k) {
      const double time = t_s[static_cast<std::size_t>(k)];
      const double d = std::hypot(states(k, state::kNorth) - motion.north_at(time),
                                  states(k, state::kEast) - motion.east_at(time));
      if (d < target.min_distance_m) {
        target.min_distance_m = d;
        target.min_distance_t_s = time;
      }
      if (d <= overflight_radius_m && !inside) ++target.overflights;
      inside = d <= overflight_radius_m;
      if (k > 0) {
        target.uncertainty_integral +=
            0.5 * (states(k, u) + states(k - 1, u)) * (time - t_s[static_cast<std::size_t>(k - 1)]);
      }
    }
    target.uncertainty_final = rows > 0 ? states(rows - 1, u) : 0.0;
    target.flown_min_distance_m = target.min_distance_m;
    target.sensor_footprint_m = 1.0 / motion.uncertainty.k;
    target.observed = target.flown_min_distance_m <= target.sensor_footprint_m;
    score.targets.push_back(target);
  }
  return score;
}

std::vector<ZoneReport> zone_clearances(const std::vector<double>& t_s,
                                        const Eigen::MatrixXd& states,
                                        const std::vector<Zone>& zones) {
  std::vector<ZoneReport> reports;
  for (const Zone& zone : zones) {
    ZoneReport report;
    report.name = zone.name;
    report.min_clearance_m = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(t_s.size()); ++k) {
      const double time = t_s[static_cast<std::size_t>(k)];
      const double clearance =
          zone.clearance_m(states(k, state::kNorth), states(k, state::kEast), time);
      if (clearance < report.min_clearance_m) {
        report.min_clearance_m = clearance;
        report.min_clearance_t_s = time;
      }
    }
    report.violated = report.min_clearance_m < -kZoneViolationTolerance_m;
    reports.push_back(report);
  }
  return reports;
}

std::optional<double> final_vessel_distance_m(const std::vector<double>& t_s,
                                              const Eigen::MatrixXd& states,
                                              const std::optional<Vessel>& vessel) {
  if (!vessel || t_s.empty()) return std::nullopt;
  const Eigen::Index last = states.rows() - 1;
  return std::hypot(states(last, state::kNorth) - vessel->north_at(t_s.back()),
                    states(last, state::kEast) - vessel->east_at(t_s.back()));
}

std::optional<double> final_heading_error_rad(const Eigen::MatrixXd& states,
                                              const std::optional<Recovery>& recovery) {
  if (!recovery || !recovery->heading_rad || states.rows() == 0) return std::nullopt;
  const double off = states(states.rows() - 1, state::kHeading) - *recovery->heading_rad;
  return std::abs(std::remainder(off, 2.0 * M_PI));
}

FieldCounts field_counts(const std::vector<TargetReport>& targets) {
  FieldCounts counts;
  for (const TargetReport& t : targets) {
    counts.observed += t.observed ? 1 : 0;
    counts.overflown += t.overflights > 0 ? 1 : 0;
    counts.uncertainty_integral += t.uncertainty_integral;
  }
  return counts;
}

PlanReport evaluate_plan(const Scenario& scenario, const Solution& solution,
                         double overflight_radius_m) {
  const ContinuousModel scoring = scoring_model(scenario);
  const Eigen::VectorXd x0 = start_state(scenario, static_cast<int>(scoring.targets.size()));
  PlanReport report = evaluate_plan_along(
      scenario, solution, simulate_inputs(scoring, x0, solution.inputs, solution.mesh),
      overflight_radius_m);
  if (solution.route_start_inputs.size() > 0) {
    const Trajectory start_flight =
        simulate_inputs(scoring, x0, solution.route_start_inputs, solution.route_start_mesh);
    report.route_start_uncertainty_integral =
        field_counts(score_sampled_path(start_flight.t_s, start_flight.states, scoring.targets,
                                        overflight_radius_m)
                         .targets)
            .uncertainty_integral;
  }
  return report;
}

ContinuousModel scoring_model(const Scenario& scenario) {
  ContinuousModel scoring = planner_model(scenario);
  scoring.targets = true_model(scenario).targets;
  return scoring;
}

PlanReport evaluate_plan_along(const Scenario& scenario, const Solution& solution,
                               const Trajectory& flown, double overflight_radius_m) {
  PlanReport report;
  report.overflight_radius_m = overflight_radius_m;
  const ContinuousModel scoring = scoring_model(scenario);
  report.simulation.t_s = flown.t_s;
  report.simulation.states = flown.states.leftCols(state::kNumUav);
  report.rk4_max_position_deviation_m = max_position_deviation(report.simulation, solution);

  InputEffort effort;
  for (int j = 0; j < solution.num_nodes(); ++j) {
    // The objective's own weighting (KernelParameters): the sums of a refined mesh are those
    // of the uniform one it refines.
    effort.add(solution.inputs.row(j),
               solution.mesh.node_weight(j, scenario.horizon.segment_length_s));
  }
  report.accel_effort = effort.accel;
  report.bank_effort = effort.bank;
  const PathScore along =
      score_sampled_path(flown.t_s, flown.states, scoring.targets, overflight_radius_m);
  report.path_length_m = along.path_length_m;
  report.targets = along.targets;
  report.zones = zone_clearances(flown.t_s, flown.states, scenario.zones);
  // The plan's positions where the NLP holds it to the zones: nodes 1..S and each segment's
  // Hermite-Simpson collocation point (x0 + x1)/2 + T/8 (f0 - f1), in the planner's model.
  ContinuousModel uav_only = planner_model(scenario);
  uav_only.targets.clear();  // only the UAV's rates: the nodes below have no uncertainty states
  std::vector<std::array<double, 3>> planned_points;  // north, east, t
  for (int j = 1; j < solution.num_nodes(); ++j) {
    planned_points.push_back(
        {solution.states(j, state::kNorth), solution.states(j, state::kEast), solution.time_s(j)});
  }
  for (int s = 0; s + 1 < solution.num_nodes(); ++s) {
    const Eigen::VectorXd node0 = solution.states.row(s).leftCols(state::kNumUav).transpose();
    const Eigen::VectorXd node1 = solution.states.row(s + 1).leftCols(state::kNumUav).transpose();
    const Input u0{solution.inputs(s, 0), solution.inputs(s, 1)};
    const Input u1{solution.inputs(s + 1, 0), solution.inputs(s + 1, 1)};
    const Eigen::VectorXd f0 = rates(uav_only, solution.time_s(s), node0, u0);
    const Eigen::VectorXd f1 = rates(uav_only, solution.time_s(s + 1), node1, u1);
    const double T = solution.mesh.length_s(s);
    const Eigen::VectorXd mid = 0.5 * (node0 + node1) + T / 8.0 * (f0 - f1);
    planned_points.push_back({mid[state::kNorth], mid[state::kEast], solution.mesh.midpoint_s(s)});
  }
  for (std::size_t z = 0; z < scenario.zones.size(); ++z) {
    const Zone& zone = scenario.zones[z];
    double planned = std::numeric_limits<double>::infinity();
    for (const auto& [north, east, time] : planned_points) {
      // clearance_m measures to radius_m; the plan is held to radius_m +- margin_m.
      planned = std::min(planned, zone.clearance_m(north, east, time) - zone.margin_m);
    }
    report.zones[z].planned_min_clearance_m = planned;
  }
  report.final_vessel_distance_m =
      final_vessel_distance_m(flown.t_s, flown.states, scenario.vessel);
  report.final_heading_error_rad = final_heading_error_rad(flown.states, scenario.recovery);
  const FieldCounts counts = field_counts(report.targets);
  report.observed = counts.observed;
  report.overflown = counts.overflown;
  report.uncertainty_integral = counts.uncertainty_integral;

  // The closest approach is the planned nodes', not the re-simulation's: the plan is what is
  // flown, the re-simulation only checks it.
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    const TargetMotion& motion = scoring.targets[t];
    TargetReport& target = report.targets[t];
    target.name = scenario.targets[t].name;
    target.min_distance_m = std::numeric_limits<double>::infinity();
    for (int j = 0; j < solution.num_nodes(); ++j) {
      const double time = solution.time_s(j);
      const double d = std::hypot(solution.states(j, state::kNorth) - motion.north_at(time),
                                  solution.states(j, state::kEast) - motion.east_at(time));
      if (d < target.min_distance_m) {
        target.min_distance_m = d;
        target.min_distance_t_s = time;
      }
    }
  }
  return report;
}

}  // namespace iceplan
