#include "mpc/reroute.hpp"

#include <fmt/format.h>

#include <cmath>

#include "iceplan/dynamics.hpp"

namespace iceplan {

RerouteTrigger::RerouteTrigger(const Scenario& scenario)
    : enabled_(scenario.mpc && scenario.mpc->reroute &&
               scenario.initial_guess == InitialGuessKind::kRoute),
      targets_(scenario.targets.size()) {}

std::string RerouteTrigger::reason(const Scenario& believed, double t_s) const {
  if (!enabled_) return "";
  const std::vector<TargetMotion> now = planner_targets(believed);
  const double since_s = t_s - routed_at_s_;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Target& target = believed.targets[i];
    const Routed& then = targets_[i];
    if (target.reported && !then.reported) return fmt::format("{} reported", target.name);
    if (!target.reported) continue;
    const double expected_north = then.north_m + then.velocity_north_mps * since_s;
    const double expected_east = then.east_m + then.velocity_east_mps * since_s;
    const double moved_m =
        std::hypot(now[i].north_m - expected_north, now[i].east_m - expected_east);
    if (moved_m > kRerouteFootprints / target.uncertainty.k) {
      return fmt::format("{} {:.0f} m from where the route had it", target.name, moved_m);
    }
  }
  return "";
}

void RerouteTrigger::routed(const Scenario& believed, double t_s) {
  const std::vector<TargetMotion> motion = planner_targets(believed);
  routed_at_s_ = t_s;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    targets_[i] = {believed.targets[i].reported, motion[i].north_m, motion[i].east_m,
                   motion[i].velocity_north_mps, motion[i].velocity_east_mps};
  }
}

}  // namespace iceplan
