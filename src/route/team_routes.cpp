// The multi-vehicle orienteering split of a field (iceplan/route.hpp, plan_team_routes): a sweep
// of the targets by bearing from the team's starts, cut into one contiguous sector per UAV, each
// sector toured by the one-UAV orienteering (plan_route) from its UAV's start. The sweep is
// Gillett and Miller's for vehicle routing: sectors keep the tours apart, so that separation
// seldom binds, and every rotation of the cut and every assignment of sectors to UAVs is tried.
// Then each target a tour left out is offered to the other tours.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "iceplan/route.hpp"
#include "iceplan/team.hpp"

namespace iceplan {
namespace {

// The tour of UAV `uav` through `targets` alone (the others are hidden as not reported).
Route tour_of(const Scenario& scenario, int uav, const std::vector<int>& targets) {
  Scenario alone = uav_scenario(scenario, uav);
  for (std::size_t t = 0; t < alone.targets.size(); ++t) {
    const bool mine =
        std::find(targets.begin(), targets.end(), static_cast<int>(t)) != targets.end();
    alone.targets[t].reported = alone.targets[t].reported && mine;
  }
  Route route = plan_route(alone);
  // A target hidden here is another tour's, not an unreported one: say so only of the real ones.
  std::erase_if(route.skipped, [&](const RouteSkip& skip) {
    return skip.why == RouteExclusion::kUnreported &&
           scenario.targets[static_cast<std::size_t>(skip.target)].reported;
  });
  return route;
}

struct Split {
  std::vector<std::vector<int>> targets;  // per UAV
  std::vector<Route> routes;
  int visits = 0;
  double makespan_s = 0.0;  // the latest tour's end
  double length_m = 0.0;

  // More targets visited first, then the team done sooner, then the shorter flying.
  bool better_than(const Split& other) const {
    if (visits != other.visits) return visits > other.visits;
    if (std::abs(makespan_s - other.makespan_s) > 1e-6) return makespan_s < other.makespan_s;
    return length_m < other.length_m;
  }
};

// Tours already planned, by UAV and share: the rotations of the sweep share most sectors.
using TourCache = std::map<std::pair<int, std::vector<int>>, Route>;

Split toured(const Scenario& scenario, std::vector<std::vector<int>> targets, TourCache& cache) {
  Split split;
  split.targets = std::move(targets);
  for (std::size_t uav = 0; uav < split.targets.size(); ++uav) {
    std::vector<int> share = split.targets[uav];
    std::sort(share.begin(), share.end());
    auto key = std::make_pair(static_cast<int>(uav), std::move(share));
    auto found = cache.find(key);
    if (found == cache.end()) {
      Route route = tour_of(scenario, static_cast<int>(uav), split.targets[uav]);
      found = cache.emplace(std::move(key), std::move(route)).first;
    }
    split.routes.push_back(found->second);
    const Route& route = split.routes.back();
    split.visits += static_cast<int>(route.visits.size());
    split.makespan_s = std::max(split.makespan_s, route.tour_time_s);
    split.length_m += route.tour_length_m;
  }
  return split;
}

}  // namespace

std::vector<Route> plan_team_routes(const Scenario& scenario) {
  const int n = scenario.num_uavs();
  if (n == 1) return {plan_route(scenario)};
  double north = 0.0, east = 0.0;
  for (const TeamUav& uav : scenario.team) north += uav.start.north_m, east += uav.start.east_m;
  north /= n, east /= n;
  std::vector<int> order;
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    if (scenario.targets[t].reported) order.push_back(static_cast<int>(t));
  }
  const auto bearing = [&](int t) {
    const Target& target = scenario.targets[static_cast<std::size_t>(t)];
    return std::atan2(target.east_m - east, target.north_m - north);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return bearing(a) < bearing(b); });
  const int count = static_cast<int>(order.size());
  std::vector<int> uavs(static_cast<std::size_t>(n));
  std::iota(uavs.begin(), uavs.end(), 0);
  std::vector<std::vector<int>> permutations;
  do permutations.push_back(uavs);
  while (std::next_permutation(uavs.begin(), uavs.end()));
  std::optional<Split> best;
  TourCache cache;
    // Every assignment of sectors to UAVs is tried, so rotations by a whole sector repeat a cut.
  const int rotations = std::max(1, (count + n - 1) / n);
  for (int rotation = 0; rotation < rotations; ++rotation) {
    for (const std::vector<int>& assignment : permutations) {
      std::vector<std::vector<int>> targets(static_cast<std::size_t>(n));
      for (int i = 0; i < count; ++i) {
        const int sector = i * n / count;
        targets[static_cast<std::size_t>(assignment[static_cast<std::size_t>(sector)])].push_back(
            order[static_cast<std::size_t>((i + rotation) % count)]);
      }
      Split split = toured(scenario, std::move(targets), cache);
      if (!best || split.better_than(*best)) best = std::move(split);
    }
  }
  // A target its tour left out may fit another's.
  for (bool improved = true; improved;) {
    improved = false;
    for (int from = 0; from < n && !improved; ++from) {
      for (const RouteSkip& skip : best->routes[static_cast<std::size_t>(from)].skipped) {
        for (int to = 0; to < n && !improved; ++to) {
          if (to == from) continue;
          std::vector<std::vector<int>> targets = best->targets;
          std::erase(targets[static_cast<std::size_t>(from)], skip.target);
          targets[static_cast<std::size_t>(to)].push_back(skip.target);
          Split moved = toured(scenario, std::move(targets), cache);
          if (moved.visits > best->visits) {
            best = std::move(moved);
            improved = true;
          }
        }
        if (improved) break;
      }
    }
  }
  return best->routes;
}

}  // namespace iceplan
