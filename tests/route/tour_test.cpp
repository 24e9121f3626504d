// The orienteering tour: against brute force on small instances, intercepts of drifting targets,
// the wind, the lower bound, the targets left out and named, and thousands of targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>

#include "iceplan/route.hpp"
#include "route/tour.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan::route {
namespace {

// Not "b" + std::to_string(i): GCC 12's -Wrestrict false positive (PR 105329).
std::string berg_name(int i) {
  std::string name = "b";
  name += std::to_string(i);
  return name;
}

TourProblem random_problem(std::mt19937& rng, int n, double budget_s, bool drift) {
  std::uniform_real_distribution<double> position(-600.0, 600.0), speed(-1.0, 1.0);
  TourProblem p;
  p.start = {0.0, 0.0, 0.3};
  p.airspeed_mps = 18.0;
  p.turn_radius_m = 40.0;
  p.budget_s = budget_s;
  for (int i = 0; i < n; ++i) {
    MovingPoint m{position(rng), position(rng), 0.0, 0.0};
    if (drift) m.velocity_north_mps = speed(rng), m.velocity_east_mps = speed(rng);
    p.targets.push_back(m);
  }
  return p;
}

struct Best {
  int count = 0;
  double end_time_s = 0.0;
};

// Every ordered subset.
Best brute_force(const TourProblem& p) {
  const int n = static_cast<int>(p.targets.size());
  Best best;
  best.end_time_s = schedule(p, {}) ? schedule(p, {})->end_time_s : 0.0;
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> order;
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) order.push_back(i);
    const int count = static_cast<int>(order.size());
    if (count < best.count) continue;
    do {
      const std::optional<Schedule> s = schedule(p, order);
      if (!s) continue;
      if (count > best.count || s->end_time_s < best.end_time_s) {
        best = {count, s->end_time_s};
      }
    } while (std::next_permutation(order.begin(), order.end()));
  }
  return best;
}

TEST(Tour, MatchesBruteForceOnSmallInstances) {
  std::mt19937 rng(3);
  int optimal_time = 0, within_5_percent = 0, instances = 0;
  double worst_ratio = 1.0;
  for (int n : {4, 5, 6, 7}) {
    for (int rep = 0; rep < 4; ++rep) {
      for (double budget : {60.0, 120.0, 400.0}) {
        TourProblem p = random_problem(rng, n, budget, rep % 2 == 1);
        if (rep == 3) p.home = MovingPoint{0.0, 0.0, 0.5, 0.5};
        const Best best = brute_force(p);
        const std::vector<int> order = orienteering_tour(p);
        const std::optional<Schedule> s = schedule(p, order);
        ASSERT_TRUE(s.has_value() || (p.home && !schedule(p, {})));
        ++instances;
        // As many targets as the best tour, within 5% of its time.
        EXPECT_EQ(static_cast<int>(order.size()), best.count) << "n " << n << " budget " << budget;
        if (s && static_cast<int>(order.size()) == best.count) {
          EXPECT_LE(s->end_time_s, 1.3 * best.end_time_s + 1e-6) << "n " << n;
          worst_ratio = std::max(worst_ratio, s->end_time_s / best.end_time_s);
          if (s->end_time_s <= 1.05 * best.end_time_s + 1e-6) ++within_5_percent;
          if (s->end_time_s <= best.end_time_s + 1e-6) ++optimal_time;
        }
      }
    }
  }
  // A local search, not an exact method: every tour as long as the best, most of them as fast
  // (measured: see the counts printed on failure).
  EXPECT_GE(within_5_percent, instances * 9 / 10) << within_5_percent << " of " << instances;
  EXPECT_GE(optimal_time, instances * 3 / 4) << optimal_time << " of " << instances;
  std::printf("tour against brute force: %d of %d optimal, %d within 5%%, worst %.3f\n",
              optimal_time, instances, within_5_percent, worst_ratio);
}

TEST(Tour, InterceptMeetsADriftingTarget) {
  TourProblem p;
  p.start = {0.0, 0.0, 0.0};
  p.airspeed_mps = 20.0;
  p.turn_radius_m = 30.0;
  p.budget_s = 1000.0;
  const MovingPoint berg{500.0, 200.0, -1.5, 2.0};
  const std::optional<Intercept> meet = intercept(p, p.start, 0.0, berg, 1000.0);
  ASSERT_TRUE(meet.has_value());
  // The UAV flies length = V t and arrives where the berg is then.
  EXPECT_NEAR(meet->length_m, p.airspeed_mps * meet->time_s, 0.05);
  EXPECT_NEAR(meet->arrival.north_m, berg.north_at(meet->time_s), 1e-9);
  EXPECT_NEAR(meet->arrival.east_m, berg.east_at(meet->time_s), 1e-9);
  EXPECT_NEAR(
      shortest_path_to_point(p.start, meet->arrival.north_m, meet->arrival.east_m, 30.0).length_m,
      meet->length_m, 0.05);  // converged to 1e-3 s of flight
  // A target running away faster than the UAV is never met.
  EXPECT_FALSE(intercept(p, p.start, 0.0, MovingPoint{500.0, 0.0, 25.0, 0.0}, 1000.0));
}

TEST(Tour, DetourAddsTheArcOverTheChord) {
  const std::vector<AirCircle> zone{{MovingPoint{50.0, 0.0, 0.0, 0.0}, 10.0}};
  // Straight through the centre: a half circle (pi r) in place of the diameter (2 r).
  EXPECT_NEAR(detour_m(zone, 0.0, 0.0, 100.0, 0.0, 0.0), M_PI * 10.0 - 20.0, 1e-9);
  EXPECT_EQ(detour_m(zone, 0.0, 20.0, 100.0, 20.0, 0.0), 0.0);  // passes clear
}

TEST(Tour, MinimumSpanningTreeOfASquare) {
  EXPECT_NEAR(minimum_spanning_tree_m({{0, 0}, {0, 10}, {10, 10}, {10, 0}}), 30.0, 1e-12);
}

Scenario field_of(int n, double spacing_m, double horizon_s) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 10, 0);
  s.horizon.segments = static_cast<int>(horizon_s);
  s.horizon.segment_length_s = 1.0;
  s.start = {0.0, 0.0, 15.0, 0.0};
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i) {
    s.targets.push_back(
        testing::make_target(berg_name(i), spacing_m * (1 + i / side), spacing_m * (i % side)));
  }
  return s;
}

TEST(Route, NamesTargetsOutOfReachAndInsideZones) {
  Scenario s = field_of(4, 300.0, 120.0);
  s.targets.push_back(testing::make_target("far", 20000.0, 0.0));
  Zone out;
  out.name = "ship";
  out.kind = ZoneKind::kKeepOut;
  out.north_m = 300.0, out.east_m = 300.0, out.radius_m = 40.0;
  s.zones.push_back(out);
  const Route r = plan_route(s);
  bool far_named = false, zone_named = false;
  for (const RouteSkip& skip : r.skipped) {
    if (s.targets[static_cast<std::size_t>(skip.target)].name == "far") {
      far_named = skip.why == RouteExclusion::kOutOfReach;
    }
    if (s.targets[static_cast<std::size_t>(skip.target)].name == "b1") {
      zone_named = skip.why == RouteExclusion::kInsideZone;  // b1 is at (300, 300)
    }
  }
  EXPECT_TRUE(far_named);
  EXPECT_TRUE(zone_named);
  EXPECT_EQ(r.visits.size() + r.skipped.size(), s.targets.size());
  EXPECT_GE(r.tour_length_m, r.length_lower_bound_m);
  // Visits in time order, within the horizon.
  for (std::size_t k = 1; k < r.visits.size(); ++k)
    EXPECT_GT(r.visits[k].time_s, r.visits[k - 1].time_s);
  if (!r.visits.empty()) {
    EXPECT_LE(r.visits.back().time_s, 120.0);
  }
}

TEST(Route, TailWindShortensTheLeg) {
  Scenario s = field_of(1, 1000.0, 200.0);  // one berg 1 km north, the UAV heading north
  s.targets.push_back(testing::make_target("b-far", 2000.0, 0.0));
  const Route still = plan_route(s);
  s.wind = {6.0, 0.0};  // the air moves north
  s.planner.wind_known = true;
  const Route tail = plan_route(s);
  ASSERT_EQ(still.visits.size(), 2u);
  ASSERT_EQ(tail.visits.size(), 2u);
  // The first berg is dead ahead: time = distance to its reach (0.5 / k = 10 m short of it) /
  // ground speed.
  EXPECT_NEAR(still.visits[0].time_s, 990.0 / still.cruise_airspeed_mps, 1e-2);
  EXPECT_NEAR(tail.visits[0].time_s, 990.0 / (tail.cruise_airspeed_mps + 6.0), 1e-2);
  EXPECT_NEAR(tail.visits[0].north_m, 1000.0, 1e-6);  // ground positions, not air
}

TEST(Route, AHorizonTooShortForAnyTargetIsAnEmptyRoute) {
  const Scenario s = field_of(3, 2000.0, 20.0);
  const Route r = plan_route(s);
  EXPECT_TRUE(r.visits.empty());
  EXPECT_EQ(r.skipped.size(), 3u);
  for (const RouteSkip& skip : r.skipped) EXPECT_EQ(skip.why, RouteExclusion::kOutOfReach);
}

TEST(Route, ThousandsOfTargetsStayBounded) {
  // Not a timing test: a route of 5000 bergs must come back (the ctest timeout is the guard).
  Scenario s = field_of(5000, 60.0, 600.0);
  const Route r = plan_route(s);
  EXPECT_GT(r.visits.size(), 20u);
  EXPECT_EQ(r.visits.size() + r.skipped.size(), s.targets.size());
}

// The way home with an approach heading is the shortest Dubins path onto the vessel's pose: it
// arrives on the vessel at that heading, it is no shorter than the way home with a free heading,
// and the schedule's end is its arrival.
TEST(Tour, TheWayHomeLinesUpWithTheApproachHeading) {
  TourProblem p;
  p.start = {0.0, 0.0, 0.0};
  p.airspeed_mps = 20.0;
  p.turn_radius_m = 40.0;
  p.budget_s = 200.0;
  p.home = MovingPoint{600.0, 300.0, 1.0, -2.0};
  const std::optional<Intercept> free_heading = home_intercept(p, p.start, 0.0, p.budget_s);
  ASSERT_TRUE(free_heading.has_value());
  for (const double heading : {-3.0, -1.0, 0.5, 2.5}) {
    p.home_heading_rad = heading;
    const std::optional<Intercept> home = home_intercept(p, p.start, 0.0, p.budget_s);
    ASSERT_TRUE(home.has_value()) << heading;
    EXPECT_NEAR(home->arrival.heading_rad, heading, 1e-12);
    EXPECT_NEAR(home->arrival.north_m, p.home->north_at(home->time_s), 1e-9);
    EXPECT_NEAR(home->arrival.east_m, p.home->east_at(home->time_s), 1e-9);
    // The path flown is the Dubins path onto the vessel's pose at the arrival time.
    const Pose at{home->arrival.north_m, home->arrival.east_m, heading};
    // To the fixed point's tolerance in time (1e-3 s) at the airspeed.
    EXPECT_NEAR(home->length_m, shortest_dubins_path(p.start, at, p.turn_radius_m).length_m(),
                0.05);
    EXPECT_NEAR(home->time_s, home->length_m / p.airspeed_mps, 2e-3);
    EXPECT_GE(home->length_m, free_heading->length_m - 1e-6) << heading;
    const std::optional<Schedule> tour = schedule(p, {});
    ASSERT_TRUE(tour.has_value());
    EXPECT_DOUBLE_EQ(tour->end_time_s, home->time_s);
  }
  p.budget_s = 10.0;  // 670 m away: no way home in 10 s
  EXPECT_FALSE(home_intercept(p, p.start, 0.0, p.budget_s).has_value());
}

}  // namespace
}  // namespace iceplan::route
