// The order of visits, decided before the NLP (src/route/): an orienteering tour over the
// targets within the horizon, with Dubins legs at a cruise airspeed, drifting targets and the
// wind as the planner believes them, the vessel at the end when recovery is asked, and detours
// around keep-out zones. The NLP cannot make this choice: exp(-k rho) has no gradient towards a
// target more than a few 1/k away, and the order is combinatorial.
#pragma once

#include <vector>

#include "iceplan/route_types.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan {

// "out_of_reach", "inside_zone", "not_selected", "unreported", "recently_seen"
const char* to_string(RouteExclusion why);
// The same for a crew: "no tour reaches it within the horizon", ...
const char* describe(RouteExclusion why);

// The tour of `scenario` (its targets, horizon, wind and target drift as `planner:` says, its
// vessel and zones). Deterministic. Bounded in time for thousands of targets: candidate moves
// are limited to near neighbours and the improvement passes to a fixed budget.
Route plan_route(const Scenario& scenario);

// One tour per UAV of scenario.team (a single one for one UAV): the field split among them
// (src/route/team_routes.cpp), each tour flown from its UAV's start within its bounds. A target
// is on at most one tour; each tour's `skipped` lists the targets of its share it leaves out.
std::vector<Route> plan_team_routes(const Scenario& scenario);

}  // namespace iceplan
