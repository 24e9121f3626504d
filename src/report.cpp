#include "iceplan/report.hpp"

#include <cmath>
#include <limits>

namespace iceplan {

PlanReport evaluate_plan(const Scenario& scenario, const Solution& solution) {
  PlanReport report;
  const ContinuousModel model = planner_model(scenario);
  const Eigen::VectorXd x0 = start_state(scenario, static_cast<int>(model.targets.size()));
  report.simulation = simulate_inputs(model, x0, solution.inputs, solution.segment_length_s);
  report.rk4_max_position_deviation_m = max_position_deviation(report.simulation, solution);
  const ContinuousModel truth = true_model(scenario);
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    TargetReport target;
    target.name = scenario.targets[t].name;
    target.min_distance_m = std::numeric_limits<double>::infinity();
    for (int j = 0; j < solution.num_nodes(); ++j) {
      const double time = solution.time_s(j);
      const TargetMotion& motion = truth.targets[t];
      const double d = std::hypot(solution.states(j, 0) - motion.north_at(time),
                                  solution.states(j, 1) - motion.east_at(time));
      if (d < target.min_distance_m) {
        target.min_distance_m = d;
        target.min_distance_t_s = time;
      }
    }
    report.targets.push_back(target);
  }
  return report;
}

}  // namespace iceplan
