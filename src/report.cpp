#include "iceplan/report.hpp"

#include <cmath>
#include <limits>

namespace iceplan {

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
  report.simulation.states = flown.states.leftCols(4);
  report.rk4_max_position_deviation_m = max_position_deviation(report.simulation, solution);

  for (int j = 0; j < solution.num_nodes(); ++j) {
    report.accel_effort += solution.inputs(j, 0) * solution.inputs(j, 0);
    report.bank_effort += solution.inputs(j, 1) * solution.inputs(j, 1);
  }
  for (Eigen::Index k = 1; k < flown.states.rows(); ++k) {
    report.path_length_m += std::hypot(flown.states(k, 0) - flown.states(k - 1, 0),
                                       flown.states(k, 1) - flown.states(k - 1, 1));
  }

  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    const TargetMotion& motion = scoring.targets[t];
    TargetReport target;
    target.name = scenario.targets[t].name;
    target.min_distance_m = std::numeric_limits<double>::infinity();
    for (int j = 0; j < solution.num_nodes(); ++j) {
      const double time = solution.time_s(j);
      const double d = std::hypot(solution.states(j, 0) - motion.north_at(time),
                                  solution.states(j, 1) - motion.east_at(time));
      if (d < target.min_distance_m) {
        target.min_distance_m = d;
        target.min_distance_t_s = time;
      }
    }
    const Eigen::Index u = 4 + static_cast<Eigen::Index>(t);
    bool inside = false;
    for (Eigen::Index k = 0; k < flown.states.rows(); ++k) {
      const double time = flown.t_s[k];
      const double d = std::hypot(flown.states(k, 0) - motion.north_at(time),
                                  flown.states(k, 1) - motion.east_at(time));
      if (d <= overflight_radius_m && !inside) ++target.overflights;
      inside = d <= overflight_radius_m;
      if (k > 0) {
        target.uncertainty_integral +=
            0.5 * (flown.states(k, u) + flown.states(k - 1, u)) * (time - flown.t_s[k - 1]);
      }
    }
    target.uncertainty_final = flown.states(flown.states.rows() - 1, u);
    report.targets.push_back(target);
  }
  return report;
}

}  // namespace iceplan
