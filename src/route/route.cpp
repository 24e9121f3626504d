#include "iceplan/route.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "iceplan/dynamics.hpp"
#include "route/tour.hpp"
#include "route/uncertainty_growth.hpp"

namespace iceplan {
namespace {

// The guidance reaches its turns late (a first-order loop): the tour must end by this share of
// the horizon, so that the flight keeps to it.
constexpr double kScheduleShare = 0.9;
// Targets whose uncertainty is below this share of the field's largest are not routed (see
// plan_route).
constexpr double kRecentlySeenShare = 0.2;
// Cruise airspeeds tried, as shares of the speed range: slow turns tight, fast covers ground.
constexpr double kAirspeedShares[] = {0.05, 0.15, 0.3, 0.5, 0.75, 0.95};

route::MovingPoint in_air_frame(double north_m, double east_m, double vn, double ve,
                                const Wind& wind) {
  return {north_m, east_m, vn - wind.north_mps, ve - wind.east_mps};
}

bool in_forbidden_zone(const Scenario& scenario, const Target& target) {
  for (const Zone& zone : scenario.zones) {
    const double d =
        std::hypot(target.north_m - zone.north_at(0.0), target.east_m - zone.east_at(0.0));
    const bool inside = d < zone.planning_radius_m();
    if (zone.kind == ZoneKind::kKeepOut ? inside : !inside) return true;
  }
  return false;
}

// Sum over every target of the scenario of int_0^H U dt when the tour passes over each of its
// targets once, at the schedule's times.
double promised_uncertainty(const Scenario& scenario, const std::vector<int>& eligible,
                            const std::vector<int>& order, const route::Schedule& s,
                            double airspeed_mps, double horizon_s) {
  std::vector<double> visit_time(scenario.targets.size(), -1.0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    visit_time[static_cast<std::size_t>(eligible[static_cast<std::size_t>(order[k])])] =
        s.arrivals[k].time_s;
  }
  double total = 0.0;
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    total += route::estimated_uncertainty_integral(scenario.targets[t].uncertainty, horizon_s,
                                                   visit_time[t], airspeed_mps);
  }
  return total;
}

}  // namespace

const char* to_string(RouteExclusion why) {
  switch (why) {
    case RouteExclusion::kOutOfReach:
      return "out_of_reach";
    case RouteExclusion::kInsideZone:
      return "inside_zone";
    case RouteExclusion::kNotSelected:
      return "not_selected";
    case RouteExclusion::kUnreported:
      return "unreported";
    case RouteExclusion::kRecentlySeen:
      return "recently_seen";
  }
  return "unknown";
}

const char* describe(RouteExclusion why) {
  switch (why) {
    case RouteExclusion::kOutOfReach:
      return "no tour reaches it within the horizon";
    case RouteExclusion::kInsideZone:
      return "it lies in a zone the UAV may not enter";
    case RouteExclusion::kNotSelected:
      return "not reachable together with the others";
    case RouteExclusion::kUnreported:
      return "not reported yet";
    case RouteExclusion::kRecentlySeen:
      return "its uncertainty is below a fifth of the field's largest";
  }
  return "unknown";
}

Route plan_route(const Scenario& scenario) {
  const auto started = std::chrono::steady_clock::now();
  const Wind wind = planner_model(scenario).wind;
  const std::vector<TargetMotion> beliefs = planner_targets(scenario);
  const double horizon_s = scenario.horizon.duration_s();
  const double route_end_s = std::min(horizon_s, scenario.flight_left_s.value_or(horizon_s));
  // A visit is worth the uncertainty it removes, and that is U at the visit: a target seen
  // moments ago (its believed U far below the field's largest, as in a re-route mid-flight) is
  // left for later passes, so that the tour goes first where U has piled up.
  double largest_uncertainty = 0.0;
  for (const Target& target : scenario.targets) {
    if (target.reported) {
      largest_uncertainty = std::max(largest_uncertainty, target.uncertainty.initial);
    }
  }

  route::TourProblem problem;
  problem.start = {scenario.start.north_m, scenario.start.east_m, scenario.start.heading_rad};
  problem.budget_s = kScheduleShare * route_end_s;
  std::vector<int> eligible;  // problem target i is scenario target eligible[i]
  std::vector<RouteSkip> skipped;
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    if (!scenario.targets[t].reported) {
      skipped.push_back({static_cast<int>(t), RouteExclusion::kUnreported});
      continue;
    }
    if (scenario.targets[t].uncertainty.initial < kRecentlySeenShare * largest_uncertainty) {
      skipped.push_back({static_cast<int>(t), RouteExclusion::kRecentlySeen});
      continue;
    }
    if (in_forbidden_zone(scenario, scenario.targets[t])) {
      skipped.push_back({static_cast<int>(t), RouteExclusion::kInsideZone});
      continue;
    }
    const TargetMotion& m = beliefs[t];
    problem.targets.push_back(
        in_air_frame(m.north_m, m.east_m, m.velocity_north_mps, m.velocity_east_mps, wind));
    problem.reach_m.push_back(route::kVisitReachShareOfFootprint / m.uncertainty.k);
    eligible.push_back(static_cast<int>(t));
  }
  if (scenario.recovery && scenario.vessel) {
    const Vessel& v = *scenario.vessel;
    problem.home =
        in_air_frame(v.north_m, v.east_m, v.velocity_north_mps(), v.velocity_east_mps(), wind);
    problem.home_heading_rad = scenario.recovery->heading_rad;
  }
  for (const Zone& zone : scenario.zones) {
    if (zone.kind != ZoneKind::kKeepOut) continue;
    const double vn = zone.north_at(1.0) - zone.north_at(0.0);
    const double ve = zone.east_at(1.0) - zone.east_at(0.0);
    problem.keep_out.push_back({in_air_frame(zone.north_at(0.0), zone.east_at(0.0), vn, ve, wind),
                                zone.planning_radius_m()});
  }

  const UavBounds& b = scenario.bounds;
  const double bank = route::guidance_bank_limit_rad(b);
  Route best;
  std::optional<route::Schedule> best_schedule;
  std::vector<int> best_order;
  for (double share : kAirspeedShares) {
    route::TourProblem candidate = problem;
    candidate.airspeed_mps = b.speed_min_mps + share * (b.speed_max_mps - b.speed_min_mps);
    candidate.turn_radius_m =
        candidate.airspeed_mps * candidate.airspeed_mps / (kGravity_mps2 * std::tan(bank));
    std::vector<int> order = route::orienteering_tour(candidate);
    std::optional<route::Schedule> s = route::schedule(candidate, order);
    if (!s) continue;
    // The most targets; among equals the least uncertainty the route promises.
    const double promised =
        promised_uncertainty(scenario, eligible, order, *s, candidate.airspeed_mps, horizon_s);
    const bool wins =
        !best_schedule || order.size() > best_order.size() ||
        (order.size() == best_order.size() && promised < best.estimated_uncertainty_integral);
    if (!wins) continue;
    best.estimated_uncertainty_integral = promised;
    best_schedule = s;
    best_order = order;
    best.cruise_airspeed_mps = candidate.airspeed_mps;
    best.turn_radius_m = candidate.turn_radius_m;
  }
  if (!best_schedule) {  // not even the way home fits: an empty tour, flown as it comes
    best.cruise_airspeed_mps =
        b.speed_min_mps + kAirspeedShares[0] * (b.speed_max_mps - b.speed_min_mps);
    best.turn_radius_m =
        best.cruise_airspeed_mps * best.cruise_airspeed_mps / (kGravity_mps2 * std::tan(bank));
    best_schedule = route::Schedule{};
    best.estimated_uncertainty_integral = promised_uncertainty(
        scenario, eligible, {}, *best_schedule, best.cruise_airspeed_mps, horizon_s);
  }

  std::vector<char> visited(scenario.targets.size(), 0);
  std::vector<std::pair<double, double>> tree_points{{problem.start.north_m, problem.start.east_m}};
  for (std::size_t k = 0; k < best_order.size(); ++k) {
    const route::Intercept& arrival = best_schedule->arrivals[k];
    const int target = eligible[static_cast<std::size_t>(best_order[k])];
    visited[static_cast<std::size_t>(target)] = 1;
    tree_points.push_back({arrival.arrival.north_m, arrival.arrival.east_m});
    RouteVisit visit;
    visit.target = target;
    visit.time_s = arrival.time_s;
    visit.north_m = beliefs[static_cast<std::size_t>(target)].north_at(arrival.time_s);
    visit.east_m = beliefs[static_cast<std::size_t>(target)].east_at(arrival.time_s);
    visit.heading_rad = arrival.arrival.heading_rad;
    best.visits.push_back(visit);
  }
  best.returns_to_vessel = problem.home.has_value() && !best_schedule->arrivals.empty();
  if (best.returns_to_vessel) {
    const route::Intercept& home = best_schedule->arrivals.back();
    tree_points.push_back({home.arrival.north_m, home.arrival.east_m});
  }
  best.tour_length_m = best_schedule->length_m;
  best.tour_time_s = best_schedule->end_time_s;
  best.length_lower_bound_m = route::minimum_spanning_tree_m(tree_points);

  route::TourProblem chosen = problem;
  chosen.airspeed_mps = best.cruise_airspeed_mps;
  chosen.turn_radius_m = best.turn_radius_m;
  // Reachability alone, once, at the chosen airspeed: the count and each skip's reason.
  best.reachable_alone = 0;
  for (std::size_t i = 0; i < eligible.size(); ++i) {
    const int target = eligible[i];
    const bool alone = route::schedule(chosen, {static_cast<int>(i)}).has_value();
    if (alone) ++best.reachable_alone;
    if (visited[static_cast<std::size_t>(target)]) continue;
    skipped.push_back({target, alone ? RouteExclusion::kNotSelected : RouteExclusion::kOutOfReach});
  }
  std::sort(skipped.begin(), skipped.end(),
            [](const RouteSkip& a, const RouteSkip& c) { return a.target < c.target; });
  best.skipped = skipped;

  best.planning_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return best;
}

}  // namespace iceplan
