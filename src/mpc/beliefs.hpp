// What the planner is told (thesis 4.10): the plant's measured state (every UAV's), uncertainty
// included, and where each target was last reported (every mpc.target_update_every_s). A planner
// that models the drift (planner.targets: constant_velocity) extrapolates the report to the plan's
// time 0; one that assumes stationary targets takes it as it is (the thesis). Zones and the vessel
// are known exactly (the crew's own ship and charts).
#pragma once

#include "iceplan/scenario.hpp"
#include "mpc/plant.hpp"

namespace iceplan {

class Beliefs {
 public:
  explicit Beliefs(const Scenario& scenario)
      : told_(scenario), zones_at_takeoff_(scenario.zones), vessel_at_takeoff_(scenario.vessel) {}

  // The scenario the planner solves at flight time t_s: the flight's own, started from the
  // plant's state, with the targets as reported. Valid until the next call.
  const Scenario& at(double t_s, const Plant& plant);

 private:
  Scenario told_;  // the flight's scenario; start and target positions rewritten at every call
  // The crew knows its own vessel and the zones' motion: at flight time t they are where the
  // scenario's motion puts them, re-based so that the plan's time 0 is t.
  std::vector<Zone> zones_at_takeoff_;
  std::optional<Vessel> vessel_at_takeoff_;
};

}  // namespace iceplan
