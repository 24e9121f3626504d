// Initial points of the NLP (thesis 3.9).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iceplan/route.hpp"
#include "iceplan/scenario.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// Straight flight: zero inputs flown from the start state by the one rollout (simulate_inputs,
// RK4 at T/10), uncertainty states included; all inputs 0. Returns z.
Eigen::VectorXd straight_flight_guess(const Scenario& scenario, const Layout& layout);

// Straight flight with zero inputs integrated by the collocation scheme itself: node s+1
// solves segment s's Hermite-Simpson defect by Newton (thesis eq. 2.41), so the initial point
// satisfies every defect (to 1e-12) instead of only approximately (RK4).
Eigen::VectorXd collocation_guess(const Scenario& scenario, const Layout& layout);

// Differently shaped starts of a multi-start: a turn at the bank bound (right for a positive
// change) until the heading has changed by about heading_change_rad, then straight and level
// flight; zero acceleration throughout, flown by the one rollout. Local optima of the NLP are
// mostly "which way round the targets": a start heading elsewhere can land in another one.
Eigen::VectorXd turn_then_straight_guess(const Scenario& scenario, const Layout& layout,
                                         double heading_change_rad);

// The heading change of alternative start i = 1 .. kMaxAlternativeStarts: multiples of 22.5
// degrees, the coarsest first (+-90, +-180, +-45, +-135, then the odd multiples), right first.
inline constexpr int kMaxAlternativeStarts = 16;
double alternative_start_heading_change_rad(int start_index);

// The guess of start `start_index` of a multi-start: 0 is the one scenario.initial_guess names
// (straight, collocation or route),
// i >= 1 the turn of alternative_start_heading_change_rad(i). Its nodes are then moved to the
// allowed side of every zone (radially, to 1.1 times a keep-out planning radius or 0.9 times a
// keep-in one). Throws std::invalid_argument for an index outside 0 .. kMaxAlternativeStarts.
// With initial_guess: route, `route` is the tour to fly (planned here when null).
Eigen::VectorXd initial_guess(const Scenario& scenario, const Layout& layout, int start_index = 0,
                              const Route* route = nullptr);

// The route flown by its guidance law (src/route/guidance.hpp) through the one rollout.
Eigen::VectorXd route_guess(const Scenario& scenario, const Layout& layout, const Route& route);

// A team's route start: each UAV flies its own tour (routes[u], plan_team_routes) by the guidance
// law, the team's uncertainty along all of them (fly_team), nodes moved out of zones and the
// uncertainties made consistent with their defects, as the one-UAV route start.
Eigen::VectorXd team_route_guess(const Scenario& scenario, const Layout& layout,
                                 const std::vector<Route>& routes);

}  // namespace iceplan
