#include "mpc/beliefs.hpp"

#include <cmath>

#include "iceplan/dynamics.hpp"

namespace iceplan {

const Scenario& Beliefs::at(double t_s, const Plant& plant) {
  const MpcSettings& mpc = *told_.mpc;
  const Eigen::VectorXd& x = plant.state(0);
  const std::vector<TargetMotion>& truth = plant.truth().targets;
  const double heard_s = std::floor(t_s / mpc.target_update_every_s + kFlightTimeTolerance_s) *
                         mpc.target_update_every_s;
  const double report_age_s = told_.planner.targets_constant_velocity ? t_s - heard_s : 0.0;
  told_.start = {x[state::kNorth], x[state::kEast], x[state::kSpeed], x[state::kHeading]};
  for (std::size_t uav = 0; uav < told_.team.size(); ++uav) {
    const Eigen::VectorXd& own = plant.state(static_cast<int>(uav));
    told_.team[uav].start = {own[state::kNorth], own[state::kEast], own[state::kSpeed],
                             own[state::kHeading]};
  }
  for (std::size_t i = 0; i < told_.targets.size(); ++i) {
    Target& target = told_.targets[i];
    target.north_m = truth[i].north_at(heard_s) + report_age_s * target.drift_north_mps;
    target.east_m = truth[i].east_at(heard_s) + report_age_s * target.drift_east_mps;
    target.uncertainty.initial = x[state::uncertainty(static_cast<int>(i))];
    target.reported = true;
  }
  for (const LateReport& report : mpc.reports) {
    if (t_s + kFlightTimeTolerance_s >= report.at_s) continue;
    for (Target& target : told_.targets) {
      if (target.name == report.target) target.reported = false;
    }
  }
  for (std::size_t z = 0; z < told_.zones.size(); ++z) {
    told_.zones[z].north_m = zones_at_takeoff_[z].north_at(t_s);
    told_.zones[z].east_m = zones_at_takeoff_[z].east_at(t_s);
  }
  if (told_.vessel) {
    told_.vessel->north_m = vessel_at_takeoff_->north_at(t_s);
    told_.vessel->east_m = vessel_at_takeoff_->east_at(t_s);
  }
  // Recovery is at the end of the flight: once that is within the horizon, the plan is to be
  // at the vessel then, not at the horizon's end.
  told_.flight_left_s = mpc.duration_s - t_s;
  if (told_.recovery) {
    const double remaining_s = mpc.duration_s - t_s;
    const double horizon_s = told_.horizon.duration_s();
    told_.recovery->within_s =
        remaining_s < horizon_s ? std::optional<double>(remaining_s) : std::nullopt;
  }
  return told_;
}

}  // namespace iceplan
