#include "mpc/beliefs.hpp"

#include <cmath>

#include "iceplan/dynamics.hpp"

namespace iceplan {

const Scenario& Beliefs::at(double t_s, const Plant& plant) {
  const MpcSettings& mpc = *told_.mpc;
  const Eigen::VectorXd& x = plant.state();
  const std::vector<TargetMotion>& truth = plant.truth().targets;
  const double heard_s = std::floor(t_s / mpc.target_update_every_s + kFlightTimeTolerance_s) *
                         mpc.target_update_every_s;
  const double report_age_s = told_.planner.targets_constant_velocity ? t_s - heard_s : 0.0;
  told_.start = {x[state::kNorth], x[state::kEast], x[state::kSpeed], x[state::kHeading]};
  for (std::size_t i = 0; i < told_.targets.size(); ++i) {
    Target& target = told_.targets[i];
    target.north_m = truth[i].north_at(heard_s) + report_age_s * target.drift_north_mps;
    target.east_m = truth[i].east_at(heard_s) + report_age_s * target.drift_east_mps;
    target.uncertainty.initial = x[state::uncertainty(static_cast<int>(i))];
  }
  return told_;
}

}  // namespace iceplan
