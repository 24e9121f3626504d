#include "route/tour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace iceplan::route {
namespace {

constexpr int kMaxInterceptIterations = 60;
constexpr double kInterceptTolerance_s = 1e-3;
// Beyond this many targets the insertion looks only beside a target's nearest tour members,
// and the exact local search below is skipped past kMaxExactSearchTargets: the route of
// thousands of targets stays a matter of seconds.
constexpr int kFullInsertionTargets = 300;
constexpr int kNeighbours = 10;
constexpr int kMaxExactSearchTargets = 80;
// The local search's budget, in legs flown by the exact schedule (each a few shortest paths).
constexpr long kExactEvaluationBudget = 300000;
constexpr int kPerturbations = 30;

double distance(double an, double ae, double bn, double be) { return std::hypot(bn - an, be - ae); }

// Which turn-to-point path a leg flies costs turning the estimate below cannot see; a quarter
// circle per visit is the mean turn at random headings, (pi / 2) r.
double turn_allowance_s(const TourProblem& problem) {
  return 0.5 * M_PI * problem.turn_radius_m / problem.airspeed_mps;
}

double reach_of(const TourProblem& problem, int target) {
  return problem.reach_m.empty() ? 0.0 : problem.reach_m[static_cast<std::size_t>(target)];
}

bool better(const Schedule& a, int a_count, const Schedule& b, int b_count) {
  if (a_count != b_count) return a_count > b_count;
  return a.end_time_s < b.end_time_s - 1e-9;
}

}  // namespace

double detour_m(const std::vector<AirCircle>& keep_out, double a_north, double a_east,
                double b_north, double b_east, double t_s) {
  double extra = 0.0;
  const double dn = b_north - a_north, de = b_east - a_east;
  const double length = std::hypot(dn, de);
  if (length <= 0.0) return 0.0;
  for (const AirCircle& circle : keep_out) {
    const double cn = circle.centre.north_at(t_s), ce = circle.centre.east_at(t_s);
    const double along = ((cn - a_north) * dn + (ce - a_east) * de) / length;
    if (along <= 0.0 || along >= length) continue;
    const double off = std::abs((cn - a_north) * de - (ce - a_east) * dn) / length;
    if (off >= circle.radius_m) continue;
    const double half_chord = std::sqrt(circle.radius_m * circle.radius_m - off * off);
    extra += 2.0 * circle.radius_m * std::asin(half_chord / circle.radius_m) - 2.0 * half_chord;
  }
  return extra;
}

namespace {

// The fixed point of tau = L(tau) / V, where leg(tau) gives the leg to `goal` as it is at
// t_s + tau (its length, and the pose on arrival); empty when the goal outruns the UAV or tau
// exceeds max_s. The arrival moves with the goal to the converged time.
template <class Leg>
std::optional<Intercept> fixed_point_leg(const TourProblem& problem, const MovingPoint& goal,
                                         double t_s, double max_s, const Leg& leg) {
  double tau = 0.0;
  for (int iteration = 0; iteration < kMaxInterceptIterations; ++iteration) {
    Intercept result = leg(tau);
    const double next = result.length_m / problem.airspeed_mps;
    if (!std::isfinite(next) || next > max_s) return std::nullopt;
    const bool converged = std::abs(next - tau) < kInterceptTolerance_s;
    const double moved_s = next - tau;
    tau = next;
    if (converged) {
      result.time_s = t_s + tau;
      result.arrival.north_m += goal.velocity_north_mps * moved_s;
      result.arrival.east_m += goal.velocity_east_mps * moved_s;
      return result;
    }
  }
  return std::nullopt;  // the goal moves away about as fast as the UAV closes
}

}  // namespace

std::optional<Intercept> intercept(const TourProblem& problem, const Pose& from, double t_s,
                                   const MovingPoint& point, double max_s, double reach_m) {
  return fixed_point_leg(problem, point, t_s, max_s, [&](double tau) {
    const double north = point.north_at(t_s + tau), east = point.east_at(t_s + tau);
    const PointPath path = shortest_path_to_point(from, north, east, problem.turn_radius_m);
    const double cut = std::min(reach_m, path.final_straight_m);
    Intercept leg;
    leg.length_m =
        path.length_m - cut +
        detour_m(problem.keep_out, from.north_m, from.east_m, north, east, t_s + 0.5 * tau);
    leg.arrival = {north - cut * std::cos(path.arrival_heading_rad),
                   east - cut * std::sin(path.arrival_heading_rad), path.arrival_heading_rad};
    return leg;
  });
}

std::optional<Intercept> home_intercept(const TourProblem& problem, const Pose& from, double t_s,
                                        double max_s) {
  if (!problem.home_heading_rad) return intercept(problem, from, t_s, *problem.home, max_s);
  const MovingPoint& home = *problem.home;
  return fixed_point_leg(problem, home, t_s, max_s, [&](double tau) {
    Intercept leg;
    leg.arrival = {home.north_at(t_s + tau), home.east_at(t_s + tau), *problem.home_heading_rad};
    leg.length_m = shortest_dubins_path(from, leg.arrival, problem.turn_radius_m).length_m() +
                   detour_m(problem.keep_out, from.north_m, from.east_m, leg.arrival.north_m,
                            leg.arrival.east_m, t_s + 0.5 * tau);
    return leg;
  });
}

std::optional<Schedule> schedule(const TourProblem& problem, const std::vector<int>& order) {
  Schedule result;
  Pose pose = problem.start;
  double t = 0.0;
  auto fly = [&](const std::optional<Intercept>& leg) {
    if (!leg) return false;
    result.arrivals.push_back(*leg);
    result.length_m += leg->length_m;
    t = leg->time_s;
    pose = leg->arrival;
    return true;
  };
  for (int target : order) {
    if (!fly(intercept(problem, pose, t, problem.targets[static_cast<std::size_t>(target)],
                       problem.budget_s - t, reach_of(problem, target)))) {
      return std::nullopt;
    }
  }
  if (problem.home && !fly(home_intercept(problem, pose, t, problem.budget_s - t))) {
    return std::nullopt;
  }
  result.end_time_s = t;
  return result;
}

std::vector<int> feasible_prefix(const TourProblem& problem, const std::vector<int>& order) {
  Pose pose = problem.start;
  double t = 0.0;
  std::size_t fits = 0;  // the longest prefix known to fit
  auto home_fits = [&](const Pose& from, double at) {
    return !problem.home || home_intercept(problem, from, at, problem.budget_s - at);
  };
  if (!home_fits(pose, t)) return {};
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::optional<Intercept> leg =
        intercept(problem, pose, t, problem.targets[static_cast<std::size_t>(order[k])],
                  problem.budget_s - t, reach_of(problem, order[k]));
    if (!leg) break;
    t = leg->time_s;
    pose = leg->arrival;
    if (home_fits(pose, t)) fits = k + 1;
  }
  return {order.begin(), order.begin() + static_cast<long>(fits)};
}

double minimum_spanning_tree_m(const std::vector<std::pair<double, double>>& points) {
  const std::size_t n = points.size();
  if (n < 2) return 0.0;
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<char> in_tree(n, 0);
  best[0] = 0.0;
  double total = 0.0;
  for (std::size_t added = 0; added < n; ++added) {
    std::size_t next = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!in_tree[i] && (next == n || best[i] < best[next])) next = i;
    }
    in_tree[next] = 1;
    total += best[next];
    for (std::size_t i = 0; i < n; ++i) {
      if (in_tree[i]) continue;
      best[i] = std::min(best[i], distance(points[next].first, points[next].second, points[i].first,
                                           points[i].second));
    }
  }
  return total;
}

std::vector<int> orienteering_tour(const TourProblem& problem) {
  const int n = static_cast<int>(problem.targets.size());
  const double V = problem.airspeed_mps;
  const double turn_s = turn_allowance_s(problem);

  // Cheapest insertion on the straight-line estimate, the targets seen where they are when the
  // UAV would get there (the air frame moves them with the wind).
  std::vector<int> order;
  std::vector<double> times;  // estimated arrival per tour member
  std::vector<char> in_tour(static_cast<std::size_t>(n), 0);
  auto position = [&](int target, double t) {
    const MovingPoint& p = problem.targets[static_cast<std::size_t>(target)];
    return std::pair{p.north_at(t), p.east_at(t)};
  };
  auto estimate_times = [&]() {
    times.assign(order.size(), 0.0);
    double t = 0.0, north = problem.start.north_m, east = problem.start.east_m;
    for (std::size_t i = 0; i < order.size(); ++i) {
      auto [pn, pe] = position(order[i], t);
      t += distance(north, east, pn, pe) / V + turn_s;
      std::tie(pn, pe) = position(order[i], t);
      north = pn, east = pe;
      times[i] = t;
    }
    double end = t;
    if (problem.home) {
      end +=
          distance(north, east, problem.home->north_at(t), problem.home->east_at(t)) / V + turn_s;
    }
    return end;
  };
  // Nearest neighbours by position at the middle of the budget, for large instances only.
  std::vector<std::vector<int>> neighbours;
  if (n > kFullInsertionTargets) {
    neighbours.resize(static_cast<std::size_t>(n));
    const double mid = 0.5 * problem.budget_s;
    for (int i = 0; i < n; ++i) {
      const auto [in, ie] = position(i, mid);
      std::vector<std::pair<double, int>> by_distance;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        const auto [jn, je] = position(j, mid);
        by_distance.push_back({distance(in, ie, jn, je), j});
      }
      const auto keep = std::min<std::size_t>(kNeighbours, by_distance.size());
      std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<long>(keep),
                        by_distance.end());
      for (std::size_t k = 0; k < keep; ++k)
        neighbours[static_cast<std::size_t>(i)].push_back(by_distance[k].second);
    }
  }
  std::vector<int> tour_index(static_cast<std::size_t>(n), -1);
  double end_estimate = estimate_times();
  while (true) {
    double best_delta = std::numeric_limits<double>::infinity();
    int best_target = -1, best_slot = -1;
    for (int c = 0; c < n; ++c) {
      if (in_tour[static_cast<std::size_t>(c)]) continue;
      auto try_slot = [&](int slot) {  // insert before order[slot] (slot == size: at the end)
        const bool first = slot == 0;
        const double ta = first ? 0.0 : times[static_cast<std::size_t>(slot - 1)];
        const double an = first ? problem.start.north_m : position(order[slot - 1], ta).first;
        const double ae = first ? problem.start.east_m : position(order[slot - 1], ta).second;
        auto [cn, ce] = position(c, ta);
        const double tc = ta + distance(an, ae, cn, ce) / V;
        std::tie(cn, ce) = position(c, tc);
        double delta = distance(an, ae, cn, ce) / V + turn_s;
        const bool last = slot == static_cast<int>(order.size());
        if (!last) {
          const double tb = times[static_cast<std::size_t>(slot)];
          const auto [bn, be] = position(order[slot], tb);
          delta += (distance(cn, ce, bn, be) - distance(an, ae, bn, be)) / V;
        } else if (problem.home) {
          const double hn = problem.home->north_at(tc), he = problem.home->east_at(tc);
          delta += (distance(cn, ce, hn, he) - distance(an, ae, hn, he)) / V;
        }
        if (delta < best_delta && end_estimate + delta <= problem.budget_s) {
          best_delta = delta, best_target = c, best_slot = slot;
        }
      };
      const int size = static_cast<int>(order.size());
      if (neighbours.empty()) {
        for (int slot = 0; slot <= size; ++slot) try_slot(slot);
      } else {
        try_slot(size);
        for (int m : neighbours[static_cast<std::size_t>(c)]) {
          const int at = tour_index[static_cast<std::size_t>(m)];
          if (at < 0) continue;
          try_slot(at);
          try_slot(at + 1);
        }
        if (size == 0) try_slot(0);
      }
    }
    if (best_target < 0) break;
    order.insert(order.begin() + best_slot, best_target);
    in_tour[static_cast<std::size_t>(best_target)] = 1;
    for (std::size_t i = 0; i < order.size(); ++i)
      tour_index[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
    end_estimate = estimate_times();
  }

  // The exact schedule (Dubins legs, intercepts, detours) decides: drop visits until it fits,
  // each time the one whose loss shortens the tour most (the tail beyond what fits, on large
  // instances).
  if (static_cast<int>(order.size()) > kMaxExactSearchTargets || n > kFullInsertionTargets) {
    return feasible_prefix(problem, order);
  }
  std::optional<Schedule> exact = schedule(problem, order);
  while (!exact && !order.empty()) {
    std::optional<Schedule> best_after;
    std::size_t best_drop = order.size() - 1;
    for (std::size_t drop = 0; drop < order.size(); ++drop) {
      std::vector<int> shorter = order;
      shorter.erase(shorter.begin() + static_cast<long>(drop));
      std::optional<Schedule> s = schedule(problem, shorter);
      if (s && (!best_after || s->end_time_s < best_after->end_time_s)) {
        best_after = s, best_drop = drop;
      }
    }
    if (!best_after) {  // no single drop fits: keep what fits of the tour
      order = feasible_prefix(problem, order);
      exact = schedule(problem, order);
      break;
    }
    order.erase(order.begin() + static_cast<long>(best_drop));
    exact = best_after;
  }
  if (!exact) return {};

  // Local search on the exact schedule: re-insert left-out targets, move one (or-opt), reverse a
  // stretch (2-opt); first improvement, within an evaluation budget.
  long evaluations = 0;
  auto local_search = [&](std::vector<int>& tour, Schedule& at) {
    auto try_order = [&](std::vector<int>& candidate) {
      evaluations += static_cast<long>(candidate.size()) + 1;
      std::optional<Schedule> s = schedule(problem, candidate);
      if (s && better(*s, static_cast<int>(candidate.size()), at, static_cast<int>(tour.size()))) {
        tour.swap(candidate);
        at = *s;
        return true;
      }
      return false;
    };
    std::vector<char> member(static_cast<std::size_t>(n), 0);
    bool improved = true;
    while (improved && evaluations < kExactEvaluationBudget) {
      improved = false;
      std::fill(member.begin(), member.end(), 0);
      for (int t : tour) member[static_cast<std::size_t>(t)] = 1;
      for (int c = 0; c < n && !improved && evaluations < kExactEvaluationBudget; ++c) {
        if (member[static_cast<std::size_t>(c)]) continue;
        for (std::size_t slot = 0; slot <= tour.size() && !improved; ++slot) {
          std::vector<int> candidate = tour;
          candidate.insert(candidate.begin() + static_cast<long>(slot), c);
          improved = try_order(candidate);
        }
      }
      const std::size_t size = tour.size();
      for (std::size_t i = 0; i < size && !improved && evaluations < kExactEvaluationBudget; ++i) {
        for (std::size_t j = 0; j < size && !improved; ++j) {
          if (i == j) continue;
          std::vector<int> candidate = tour;
          const int moved = candidate[i];
          candidate.erase(candidate.begin() + static_cast<long>(i));
          candidate.insert(candidate.begin() + static_cast<long>(j), moved);
          improved = try_order(candidate);
        }
      }
      for (std::size_t i = 0; i + 1 < size && !improved && evaluations < kExactEvaluationBudget;
           ++i) {
        for (std::size_t j = i + 1; j < size && !improved; ++j) {
          std::vector<int> candidate = tour;
          std::reverse(candidate.begin() + static_cast<long>(i),
                       candidate.begin() + static_cast<long>(j) + 1);
          improved = try_order(candidate);
        }
      }
    }
  };
  Schedule best_schedule = *exact;
  local_search(order, best_schedule);
  // Iterated local search: drop a few visits of the best tour (seeded), search again, keep a
  // better result. Escapes the local optima where one left-out target fits only if another moves.
  std::mt19937 rng(12345);
  for (int kick = 0; kick < kPerturbations && evaluations < kExactEvaluationBudget; ++kick) {
    if (order.empty()) break;
    std::vector<int> tour = order;
    const int drops = 1 + kick % std::min<int>(3, static_cast<int>(tour.size()));
    for (int d = 0; d < drops && !tour.empty(); ++d) {
      std::uniform_int_distribution<std::size_t> pick(0, tour.size() - 1);
      tour.erase(tour.begin() + static_cast<long>(pick(rng)));
    }
    std::optional<Schedule> start = schedule(problem, tour);
    if (!start) continue;
    Schedule at = *start;
    local_search(tour, at);
    if (better(at, static_cast<int>(tour.size()), best_schedule, static_cast<int>(order.size()))) {
      order = tour;
      best_schedule = at;
    }
  }
  return order;
}

}  // namespace iceplan::route
