// When a re-plan routes afresh instead of hot-starting from the previous plan (mpc.reroute):
// the previous plan was made for beliefs that no longer hold. A hot start keeps the order of
// visits, and exp(-k rho) gives it no gradient towards a target far off its path, so a target
// reported late, or one that moved several sensor footprints from where the route had it, is
// only found by a new route (src/route/).
#pragma once

#include <string>
#include <vector>

#include "iceplan/scenario.hpp"

namespace iceplan {

// A target counts as moved once its believed position is this many sensor footprints (1/k) from
// where the last route believed it would be: past about 3/k the observation rate there is below
// b e^-3, and the hot start's gradient towards it with it.
inline constexpr double kRerouteFootprints = 3.0;

class RerouteTrigger {
 public:
  explicit RerouteTrigger(const Scenario& scenario);

  // Why the re-plan at flight time t_s (beliefs `believed`, time 0 = t_s) should route afresh;
  // "" when the last route still holds, or re-routing is off (mpc.reroute, or a start other
  // than the route).
  std::string reason(const Scenario& believed, double t_s) const;
  // A cold solve at t_s routed `believed` afresh: the reference from now on.
  void routed(const Scenario& believed, double t_s);

 private:
  struct Routed {
    bool reported = true;
    double north_m = 0.0, east_m = 0.0;  // believed position at the routing time...
    double velocity_north_mps = 0.0, velocity_east_mps = 0.0;  // ...and believed motion
  };
  bool enabled_;
  double routed_at_s_ = 0.0;
  std::vector<Routed> targets_;
};

}  // namespace iceplan
