// The route split of a team's field (src/route/team_routes.cpp, plan_team_routes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "iceplan/dynamics.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/report.hpp"
#include "iceplan/route.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/team.hpp"
#include "iceplan/writers.hpp"
#include "nlp/layout.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// Eight targets in two clusters, east and west of a shared start.
Scenario two_clusters(int num_uavs) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 120, 0, 1.0);
  for (int i = 0; i < 8; ++i) {
    const double side = i < 4 ? 1.0 : -1.0;
    s.targets.push_back(testing::make_target(std::string(1, static_cast<char>('a' + i)),
                                             150.0 * (i % 4), side * (500.0 + 60.0 * (i % 2))));
  }
  s.start = {0.0, 0.0, 15.0, 0.0};
  const UavState starts[3] = {s.start, {0.0, 40.0, 15.0, 0.0}, {0.0, -40.0, 15.0, 0.0}};
  for (int u = 0; u < num_uavs && num_uavs > 1; ++u) {
    s.team.push_back(
        {std::string("uav-").append(1, static_cast<char>('a' + u)), starts[u], s.bounds, {}});
  }
  s.initial_guess = InitialGuessKind::kRoute;
  return s;
}

TEST(TeamRoutes, EveryTargetIsOnOneTourAtMostAndTwoUavsTakeOneClusterEach) {
  const Scenario s = two_clusters(2);
  const std::vector<Route> routes = plan_team_routes(s);
  ASSERT_EQ(routes.size(), 2u);
  std::set<int> routed;
  std::vector<std::set<int>> sides(2);
  for (std::size_t u = 0; u < 2; ++u) {
    for (const RouteVisit& v : routes[u].visits) {
      EXPECT_TRUE(routed.insert(v.target).second) << "target " << v.target << " on two tours";
      sides[u].insert(v.target < 4 ? 1 : -1);
    }
  }
  EXPECT_EQ(routed.size(), 8u);
  EXPECT_EQ(sides[0].size(), 1u);  // a cluster each: sectors of the sweep
  EXPECT_EQ(sides[1].size(), 1u);
  EXPECT_NE(*sides[0].begin(), *sides[1].begin());
  // One UAV cannot tour both clusters in the horizon.
  const Route alone = plan_route(two_clusters(1));
  EXPECT_LT(alone.visits.size(), 8u);
}

}  // namespace
}  // namespace iceplan
