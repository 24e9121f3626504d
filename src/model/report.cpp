#include "iceplan/report.hpp"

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
    score.targets.push_back(target);
  }
  return score;
}

PlanReport evaluate_plan(const Scenario& scenario, const Solution& solution,
                         double overflight_radius_m) {
  PlanReport report;
  report.overflight_radius_m = overflight_radius_m;
  // The planner's wind with every target's true motion and uncertainty: the path is the one
  // the plan flies; the uncertainty is scored against where the targets really are.
  ContinuousModel scoring = planner_model(scenario);
  scoring.targets = true_model(scenario).targets;
  const Eigen::VectorXd x0 = start_state(scenario, static_cast<int>(scoring.targets.size()));
  const Trajectory flown = simulate_inputs(scoring, x0, solution.inputs, solution.segment_length_s);
  report.simulation.t_s = flown.t_s;
  report.simulation.states = flown.states.leftCols(state::kNumUav);
  report.rk4_max_position_deviation_m = max_position_deviation(report.simulation, solution);

  for (int j = 0; j < solution.num_nodes(); ++j) {
    report.accel_effort += solution.inputs(j, 0) * solution.inputs(j, 0);
    report.bank_effort += solution.inputs(j, 1) * solution.inputs(j, 1);
  }
  const PathScore along =
      score_sampled_path(flown.t_s, flown.states, scoring.targets, overflight_radius_m);
  report.path_length_m = along.path_length_m;
  report.targets = along.targets;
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
