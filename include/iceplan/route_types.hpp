// The order of visits as data (src/route/ plans it, iceplan/route.hpp): apart from the planner
// so that a Solution, which records the tour its start flew, and the model that checks a
// Solution need not see the planner.
#pragma once

#include <vector>

namespace iceplan {

struct RouteVisit {
  int target = 0;        // index into scenario.targets
  double time_s = 0.0;   // planned arrival within half the sensor footprint (0.5 / k)
  double north_m = 0.0;  // where the target is then (ground frame, the planner's belief)
  double east_m = 0.0;
  double heading_rad = 0.0;  // air heading on arrival
};

// Why a target is not on the tour.
enum class RouteExclusion {
  kOutOfReach,    // no tour reaches it within the horizon (and back to the vessel if asked)
  kInsideZone,    // it lies inside a keep-out zone or outside a keep-in zone
  kNotSelected,   // reachable alone, but not with the targets the tour visits
  kUnreported,    // iceplan mpc has not been told of it yet (mpc.reports)
  kRecentlySeen,  // its uncertainty is below a fifth of the field's largest: seen moments ago
};

struct RouteSkip {
  int target = 0;
  RouteExclusion why = RouteExclusion::kNotSelected;
};

struct Route {
  double cruise_airspeed_mps = 0.0;
  double turn_radius_m = 0.0;      // at the cruise airspeed and the guidance's bank limit
  std::vector<RouteVisit> visits;  // in the order flown
  std::vector<RouteSkip> skipped;  // every target not visited, by index
  double tour_length_m = 0.0;      // air path of the legs, the return to the vessel included
  double tour_time_s = 0.0;        // arrival at the last visit (or at the vessel)
  bool returns_to_vessel = false;
  // A lower bound on the air path length of any tour through the same targets (and the
  // vessel): the Euclidean minimum spanning tree over the start and the targets' planned
  // positions. Exact for stationary targets in still air, an estimate otherwise.
  double length_lower_bound_m = 0.0;
  int reachable_alone = 0;  // targets each of which a tour could reach on its own
  // The uncertainty the route promises: sum over targets of int_0^H U dt, a pass removing
  // exp(-2 b / (k V)) of the target's U (an overflight at the cruise speed).
  double estimated_uncertainty_integral = 0.0;
  double planning_time_s = 0.0;

  double gap_to_bound() const {
    return length_lower_bound_m > 0.0 ? tour_length_m / length_lower_bound_m - 1.0 : 0.0;
  }
};

}  // namespace iceplan
