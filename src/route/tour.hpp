// The pieces of plan_route() that tests reach: the tour's schedule in the air frame, where
// constant wind disappears (a target drifting at v is seen moving at v - wind, and the UAV flies
// Dubins paths at its airspeed).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "iceplan/route.hpp"
#include "route/dubins.hpp"

namespace iceplan::route {

// A point moving at constant velocity in the air frame: p0 + v t.
struct MovingPoint {
  double north_m = 0.0;
  double east_m = 0.0;
  double velocity_north_mps = 0.0;
  double velocity_east_mps = 0.0;
  double north_at(double t_s) const { return north_m + velocity_north_mps * t_s; }
  double east_at(double t_s) const { return east_m + velocity_east_mps * t_s; }
};

// A keep-out circle in the air frame, grown by the guidance's clearance.
struct AirCircle {
  MovingPoint centre;
  double radius_m = 0.0;
};

// A target counts as visited once the UAV is within this share of its sensor footprint 1/k
// (docs/formulation.md: the observation rate b exp(-k rho) is then above b e^-1/2): on a dense
// field the tour passes beside targets instead of looping back over each.
inline constexpr double kVisitReachShareOfFootprint = 0.5;
// The guidance that flies the route banks at most this share of the bank bound; the tour is
// planned with the turn radius at that bank.
inline constexpr double kGuidanceBankShare = 0.9;
inline double guidance_bank_limit_rad(const UavBounds& bounds) {
  return kGuidanceBankShare *
         std::min(std::abs(bounds.bank_min_rad), std::abs(bounds.bank_max_rad));
}

struct TourProblem {
  Pose start;  // air frame = ground frame at t = 0
  double airspeed_mps = 0.0;
  double turn_radius_m = 0.0;
  double budget_s = 0.0;  // the tour (and the return) must end by then
  std::vector<MovingPoint> targets;
  std::vector<double> reach_m;             // per target: visited within this distance (empty: 0)
  std::optional<MovingPoint> home;         // the vessel, when the tour must end there
  std::optional<double> home_heading_rad;  // the air heading on arriving there, when asked
  std::vector<AirCircle> keep_out;
};

// The time to fly from `from` (at time t_s) to within reach_m of the moving point: the fixed
// point of tau = L(from, p(t + tau)) / V with L the shortest path to the point, less the reach
// along its final straight line, plus the detours around keep-out circles; empty when the point
// outruns the UAV or tau exceeds max_s. The arrival pose is where the reach is entered.
struct Intercept {
  double time_s = 0.0;
  double length_m = 0.0;
  Pose arrival;
};
std::optional<Intercept> intercept(const TourProblem& problem, const Pose& from, double t_s,
                                   const MovingPoint& point, double max_s, double reach_m = 0.0);

// The way home: intercept() of problem.home, or with problem.home_heading_rad the shortest
// Dubins path onto the moving pose (the vessel, that heading), so that the last leg lines up.
std::optional<Intercept> home_intercept(const TourProblem& problem, const Pose& from, double t_s,
                                        double max_s);

// The extra length of going round the keep-out circles that the straight line a -> b (at time
// t_s) crosses: the arc in place of the chord.
double detour_m(const std::vector<AirCircle>& keep_out, double a_north, double a_east,
                double b_north, double b_east, double t_s);

// The schedule of visiting `order` (indices into problem.targets) and then home: arrival
// times, or empty when some leg cannot be flown or the end is past the budget.
struct Schedule {
  std::vector<Intercept> arrivals;  // one per visit, then home's
  double end_time_s = 0.0;
  double length_m = 0.0;
};
std::optional<Schedule> schedule(const TourProblem& problem, const std::vector<int>& order);

// The longest prefix of `order` whose schedule (and way home) fits the budget.
std::vector<int> feasible_prefix(const TourProblem& problem, const std::vector<int>& order);

// The orienteering tour: the most targets within the budget, then the smallest
// earliest end; cheapest insertion, then (up to kMaxExactSearchTargets visits) a local search
// of 2-opt, or-opt and re-insertion moves on the exact schedule, iterated from seeded
// perturbations that drop a few visits and re-insert them elsewhere.
std::vector<int> orienteering_tour(const TourProblem& problem);

// Sum of the lengths of the Euclidean minimum spanning tree over the points (Prim, O(n^2)).
double minimum_spanning_tree_m(const std::vector<std::pair<double, double>>& points);

}  // namespace iceplan::route
