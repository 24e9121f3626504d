// The offline solve in passes (iceplan/solve.hpp says which): the one place that re-solves.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/team.hpp"
#include "nlp/coarse_to_fine.hpp"
#include "nlp/initial_guess.hpp"
#include "nlp/layout.hpp"
#include "nlp/memory_estimate.hpp"
#include "nlp/mesh_refinement.hpp"
#include "nlp/plan_interpolation.hpp"
#include "nlp/target_windows.hpp"

namespace iceplan {
namespace {

// See first_grid().
constexpr double kMaxObservationPerSegment = 5.0;
constexpr int kMaxFirstGridSegments = 2400;
constexpr double kPiecesTolerance = 1e-9;

// `later`'s summary made the total over both solves: counts and times.
void add_totals(const SolveSummary& earlier, SolveSummary& later) {
  later.iterations += earlier.iterations;
  later.structured_factorizations += earlier.structured_factorizations;
  later.mumps_factorizations += earlier.mumps_factorizations;
  later.wall_time_s += earlier.wall_time_s;
  later.ipopt_cpu_time_s += earlier.ipopt_cpu_time_s;
  later.function_evaluation_cpu_time_s += earlier.function_evaluation_cpu_time_s;
  later.evaluation_wall_time_s += earlier.evaluation_wall_time_s;
  later.factorization_wall_time_s += earlier.factorization_wall_time_s;
  later.linear_solve_wall_time_s += earlier.linear_solve_wall_time_s;
}

// Passes 1 and 2: the scenario on its own grid, from the coarse grid's plan when asked.
Solution solve_own_grid(const Scenario& scenario, const SolveOptions& options, Planner* planner) {
  std::unique_ptr<Planner> own;
  const auto own_planner = [&]() -> Planner& {
    if (planner != nullptr) return *planner;
    own = std::make_unique<Planner>(scenario, options);
    return *own;
  };
  if (!scenario.solver.coarse_to_fine || scenario.horizon.segments < kMinCoarseToFineSegments) {
    return own_planner().solve(scenario);
  }
  const Scenario coarse = coarse_scenario(scenario);
  const Solution coarse_plan = Planner(coarse, options).solve(coarse);
  const bool from_coarse = coarse_plan.summary.solved;
  Planner& fine_planner = own_planner();
  WarmStart start;
  if (from_coarse) start.z = interpolate_plan(coarse, coarse_plan, scenario, fine_planner.layout());
  Solution fine = fine_planner.solve(scenario, from_coarse ? &start : nullptr);
  fine.summary.coarse_solve =
      coarse_solve_record(coarse, coarse_plan.summary, fine.summary.iterations, from_coarse);
  add_totals(coarse_plan.summary, fine.summary);
  if (!fine.route && coarse_plan.route) {  // the route was flown by the coarse solve's start
    fine.route = coarse_plan.route;
    fine.route_start_inputs = coarse_plan.route_start_inputs;
    fine.route_start_mesh = coarse_plan.route_start_mesh;
  }
  return fine;
}

// A pass's record; `errors` are the plan's segment_errors.
MeshPass mesh_pass(const Scenario& scenario, const Solution& plan,
                   const std::vector<SegmentError>& errors) {
  const SolveSummary& own = plan.summary;
  MeshPass pass;
  pass.segments = plan.num_segments;
  pass.shortest_s = plan.mesh.shortest_s();
  pass.longest_s = plan.mesh.longest_s();
  pass.status = own.status;
  pass.iterations = own.iterations;
  pass.wall_time_s = own.wall_time_s;
  pass.max_deviation_m = flown_deviation_m(scenario, plan);
  for (const SegmentError& e : errors) {
    pass.worst_segment_error_m = std::max(pass.worst_segment_error_m, e.position_m);
  }
  return pass;
}

Scenario on_mesh(const Scenario& scenario, const Mesh& mesh) {
  Scenario refined = scenario;
  refined.horizon.segments = mesh.num_segments();
  refined.horizon.refined_node_times_s = mesh.node_times_s();
  return refined;
}

// A refined pass starts near the optimum of the pass before, from its primal point alone: the
// adaptive barrier update finds the small barrier parameter such a point needs, where the
// monotone one would start at mu_init = 0.1 and push the point off it. Measured against the
// pass's multipliers carried over (defects', zones' and bounds', warm_start_init_point with
// mu_init 1 and pushes of 1e-9, the online planner's recipe): f02 25 against 44 iterations,
// f04 128 against 158, B4 60 against 232 (docs/benchmarks/2026-12-23-mesh-refinement.md).
std::vector<IpoptOption> refined_pass_options(const Scenario& scenario) {
  for (const IpoptOption& option : scenario.solver.ipopt) {
    if (option.name == "mu_strategy") return {};
  }
  return {IpoptOption{"mu_strategy", std::string("adaptive")}};
}

// `next` solved from `plan` (of `from`, over the same horizon) interpolated: a pass on another
// mesh or with other windows.
Solution resolve(const Scenario& next, const Scenario& from, const Solution& plan,
                 const SolveOptions& options) {
  Planner planner(next, options);
  WarmStart start;
  start.z = interpolate_plan(from, plan, next, planner.layout());
  return planner.solve(next, &start, refined_pass_options(next));
}

// The route the first pass flew, kept by every later plan.
void carry_route(Solution& from, Solution& to) {
  to.route = std::move(from.route);
  to.route_start_inputs = std::move(from.route_start_inputs);
  to.route_start_mesh = from.route_start_mesh;
  for (std::size_t uav = 0; uav < std::min(from.team.size(), to.team.size()); ++uav) {
    to.team[uav].route = std::move(from.team[uav].route);
    to.team[uav].route_start_inputs = std::move(from.team[uav].route_start_inputs);
  }
}

// The states at the nodes of the RK4 flight of `plan` (planner's model), every modelled target's
// uncertainty with its beta along the flight: one matrix per UAV (a team's flown by fly_team).
std::vector<Eigen::MatrixXd> flown_nodes(const Scenario& scenario, const Solution& plan) {
  std::vector<Trajectory> flights;
  if (plan.team.empty()) {
    flights.push_back(simulate_inputs(planner_model(scenario), plan.states.row(0).transpose(),
                                      plan.inputs, plan.mesh));
  } else {
    std::vector<Eigen::MatrixXd> inputs;
    for (const UavPlan& part : plan.team) inputs.push_back(part.inputs);
    flights = fly_team(scenario, inputs, plan.mesh);
  }
  std::vector<Eigen::MatrixXd> nodes;
  for (const Trajectory& flown : flights) nodes.push_back(states_at_nodes(flown, plan.num_nodes()));
  return nodes;
}

// At most this many re-solves on the same mesh only to widen windows (a refined pass widens them
// too, at no extra solve).
constexpr int kMaxWindowOnlyPasses = 2;

// `best` with each uncertainty that is about to enter a wider window taken from the flight: the
// plan's is the closed form there, blind to the pass that made the window widen; the flight's,
// which sees it, is the better start.
Solution with_flown_uncertainty(const Solution& best, const Scenario& current,
                                const WindowWidening& widening, const Eigen::MatrixXd& flown) {
  Solution start = best;
  const std::vector<NodeWindow> held = node_windows(current);
  const auto take_flown = [&](Eigen::MatrixXd& states) {
    for (const int t : widening.targets) {
      const int column = state::kNumUav + t;
      for (int j = 0; j < best.num_nodes(); ++j) {
        if (!held[static_cast<std::size_t>(t)].holds_node(j)) states(j, column) = flown(j, column);
      }
    }
  };
  take_flown(start.states);
  for (UavPlan& part : start.team) take_flown(part.states);  // a team's U is every UAV's
  return start;
}

// The targets the route visits, in its order: those objective.observe_routed holds; a team's,
// every UAV's tour's in team order.
std::vector<int> visited_targets(const Solution& plan) {
  std::vector<int> targets;
  const auto add = [&](const Route& route) {
    for (const RouteVisit& visit : route.visits) targets.push_back(visit.target);
  };
  if (plan.team.empty()) {
    if (plan.route) add(*plan.route);
  } else {
    for (const UavPlan& part : plan.team) {
      if (part.route) add(*part.route);
    }
  }
  return targets;
}

// The node (1..S) where `states` (rows: N, E, ... at the mesh's nodes) come closest to `target`.
struct ClosestNode {
  int node = 1;
  double distance_m = std::numeric_limits<double>::infinity();
};
ClosestNode closest_node(const TargetMotion& target, const Mesh& mesh,
                         const Eigen::MatrixXd& states) {
  ClosestNode closest;
  for (int j = 1; j < mesh.num_nodes(); ++j) {
    const double t_s = mesh.time_s(j);
    const double d = std::hypot(states(j, state::kNorth) - target.north_at(t_s),
                                states(j, state::kEast) - target.east_at(t_s));
    if (d < closest.distance_m) closest = {j, d};
  }
  return closest;
}

// The closest of every UAV's (one states matrix each), and which UAV's it is.
struct ClosestUav {
  int uav = 0;
  ClosestNode closest;
};
ClosestUav closest_uav(const TargetMotion& target, const Mesh& mesh,
                       const std::vector<Eigen::MatrixXd>& states) {
  ClosestUav best;
  for (std::size_t uav = 0; uav < states.size(); ++uav) {
    const ClosestNode own = closest_node(target, mesh, states[uav]);
    if (own.distance_m < best.closest.distance_m) best = {static_cast<int>(uav), own};
  }
  return best;
}

// Every UAV's states of a plan (the one UAV's alone).
std::vector<Eigen::MatrixXd> uav_states(const Solution& plan) {
  if (plan.team.empty()) return {plan.states};
  std::vector<Eigen::MatrixXd> states;
  for (const UavPlan& part : plan.team) states.push_back(part.states);
  return states;
}

// The uncertainty bound goes to the routed targets the start passes within this many 1/k.
constexpr double kBoundReachFootprints = 2.0;
// Visit rows go to the routed targets the plan passes within this many 1/k.
constexpr double kMaxVisitReachFootprints = 3.0;

// Visit rows for the routed targets (objective.observe_routed) that have none yet: each target
// to be within 1/k less the tolerance at the plan's node closest to it, so that the flight,
// within the tolerance of the plan, observes it; the closest node keeps the time the plan chose.
// A re-solve is needed when one of them is passed outside 1/k less half the tolerance; whenever
// there is a re-solve every routed target gets its row, so that no later pass can drift out of
// a footprint it was inside (on f08, rows for the outside ones only took two more re-solves).
struct VisitRows {
  std::vector<RequiredVisit> rows;
  bool needed = false;
};
VisitRows visit_rows(const Scenario& scenario, const Solution& plan) {
  VisitRows visits;
  const std::vector<TargetMotion> beliefs = planner_targets(scenario);
  const double tolerance_m = scenario.horizon.max_deviation_m;
  for (const int t : scenario.observed_targets) {
    const auto has_visit = [t](const RequiredVisit& v) { return v.target == t; };
    if (std::any_of(scenario.required_visits.begin(), scenario.required_visits.end(), has_visit))
      continue;
    const TargetMotion& target = beliefs[static_cast<std::size_t>(t)];
    // A team's visit is the UAV's that comes closest.
    const auto [uav, nearest] = closest_uav(target, plan.mesh, uav_states(plan));
    const auto [closest, closest_m] = nearest;
    const double footprint_m = 1.0 / target.uncertainty.k;
    // Farther off, the closest node is no time to be there: a row would pull the plan across the
    // field (f10's start before the guidance's fix: rows at 200 m made the pass infeasible).
    if (closest_m > kMaxVisitReachFootprints * footprint_m) continue;
    visits.needed = visits.needed || closest_m > footprint_m - 0.5 * tolerance_m;
    visits.rows.push_back({t, plan.mesh.time_s(closest),
                           std::max(0.5 * footprint_m, footprint_m - tolerance_m), uav});
  }
  return visits;
}

// Pass 2 with solver.target_windows: the start (the route's, or the scenario's guess) made on the
// full model, each target's window where that start brings the UAV near it, and the windowed NLP
// solved from the start.
Solution solve_windowed(const Scenario& scenario, const SolveOptions& options, Scenario& windowed) {
  const int num_uavs = scenario.num_uavs();
  const Layout full(scenario.horizon.segments, scenario.num_modelled_targets(),
                    static_cast<int>(scenario.zones.size()), scenario.recovery.has_value(), {}, {},
                    num_uavs, scenario.separation_m > 0.0);
  std::optional<Route> route;
  std::vector<Route> team_routes;  // a team's, one per UAV
  const bool routed =
      options.start_index == 0 && scenario.initial_guess == InitialGuessKind::kRoute;
  Eigen::VectorXd guess;
  if (num_uavs > 1 && routed) {
    team_routes = plan_team_routes(scenario);
    guess = team_route_guess(scenario, full, team_routes);
  } else {
    if (routed) route = plan_route(scenario);
    guess = initial_guess(scenario, full, options.start_index, route ? &*route : nullptr);
  }
  const std::vector<Eigen::MatrixXd> team_states = uav_full_states(scenario, full, guess);
  const Mesh mesh = scenario.horizon.node_mesh();
  windowed = scenario;
  windowed.uncertainty_windows_s = spans_from_flights(scenario, mesh, team_states);
  if ((route || !team_routes.empty()) && scenario.objective.observe_routed) {
    // The bound asks the plan to observe what its start nearly does: a start that passes far
    // from a routed target could make the first pass infeasible with it.
    const std::vector<TargetMotion> beliefs = planner_targets(scenario);
    Solution start;
    start.route = route;
    for (const Route& tour : team_routes) start.team.push_back({"", {}, {}, tour, {}});
    windowed.observed_targets = visited_targets(start);
    for (const int t : windowed.observed_targets) {
      const TargetMotion& target = beliefs[static_cast<std::size_t>(t)];
      if (closest_uav(target, mesh, team_states).closest.distance_m <=
          kBoundReachFootprints / target.uncertainty.k) {
        windowed.uncertainty_bounded_targets.push_back(t);
      }
    }
  }
  Planner planner(windowed, options);
  WarmStart start;
  std::vector<Eigen::MatrixXd> team_inputs;
  for (int uav = 0; uav < num_uavs; ++uav) team_inputs.push_back(full.inputs_of(guess, uav));
  start.z = planner.layout().point(team_states, team_inputs);
  Solution plan = planner.solve(windowed, &start, refined_pass_options(scenario));
  if (route) {
    plan.route = std::move(route);
    plan.route_start_inputs = team_inputs.front();
    plan.route_start_mesh = mesh;
  }
  if (!team_routes.empty()) {
    for (std::size_t uav = 0; uav < plan.team.size(); ++uav) {
      plan.team[uav].route = team_routes[uav];
      plan.team[uav].route_start_inputs = team_inputs[uav];
    }
    plan.route = team_routes.front();
    plan.route_start_inputs = team_inputs.front();
    plan.route_start_mesh = mesh;
  }
  return plan;
}

bool uses_windows(const Scenario& scenario) {
  return scenario.solver.target_windows && scenario.num_modelled_targets() > 0 &&
         !scenario.solver.coarse_to_fine;
}

// Pass 3: mesh refinement and the windows' widening, from `plan` (pass 2's, solved on
// `solved_on`).
Solution refine(const Scenario& scenario, const Scenario& solved_on, const SolveOptions& options,
                Solution plan, std::optional<TargetWindowsRecord> windows) {
  MeshRefinement refinement;
  refinement.tolerance_m = scenario.horizon.max_deviation_m;
  refinement.max_passes = scenario.horizon.max_refinement_passes;
  const bool refining = scenario.horizon.mesh == MeshKind::kRefined;
  Scenario current = solved_on;
  const std::optional<CoarseSolve> first_coarse_solve = plan.summary.coarse_solve;
  Solution best = std::move(plan);
  std::vector<SegmentError> best_errors = segment_errors(current, best);
  refinement.passes.push_back(mesh_pass(current, best, best_errors));
  // Every pass's counts and times but the returned plan's own (which its summary holds).
  SolveSummary others;
  int refined_passes = 0, window_only_passes = 0;
  int max_pieces = kMaxPiecesPerPass;  // kRetryPiecesPerPass once a refined pass failed
  bool holding_visits = true;          // false once a pass with new visit rows failed
  // After each pass: split where the flight leaves the plan, widen where it comes near a target
  // outside its window, both in one re-solve; on the same mesh when only windows must widen.
  while (true) {
    const MeshPass& last = refinement.passes[static_cast<std::size_t>(refinement.returned_pass)];
    if (!best.summary.solved) {
      refinement.stop_reason = "pass_failed";
      break;
    }
    const bool within = last.max_deviation_m <= refinement.tolerance_m;
    // A uniform mesh is never split, so its flights need not be flown for the separation.
    const std::vector<int> crowded =
        refining ? segments_below_separation(current, best) : std::vector<int>{};
    const bool split =
        refining && (!within || !crowded.empty()) && refined_passes < refinement.max_passes;
    WindowWidening widening;
    std::vector<Eigen::MatrixXd> flown;
    if (windows) {
      flown = flown_nodes(current, best);
      widening = widen_windows(current, best.mesh, flown);
    }
    const bool widen =
        !widening.targets.empty() && (split || window_only_passes < kMaxWindowOnlyPasses);
    const VisitRows visits = holding_visits ? visit_rows(current, best) : VisitRows{};
    const bool visit =
        visits.needed && (split || widen || window_only_passes < kMaxWindowOnlyPasses);
    if (!split && !widen && !visit) {
      refinement.stop_reason = within && crowded.empty() ? "within_tolerance" : "max_passes";
      break;
    }
    Scenario next = current;
    if (widen) next.uncertainty_windows_s = widening.spans;
    next.required_visits.insert(next.required_visits.end(), visits.rows.begin(), visits.rows.end());
    if (split) {
      std::vector<int> pieces =
          refinement_pieces(best_errors, last.max_deviation_m, refinement.tolerance_m, max_pieces);
      for (int s : crowded) {
        int& p = pieces[static_cast<std::size_t>(s)];
        p = std::max(p, 2);
      }
      next = on_mesh(next, best.mesh.split(pieces));
    }
    if (!memory_within_limit(next)) {
      refinement.stop_reason = "memory";
      break;
    }
    const Solution start =
        widen ? with_flown_uncertainty(best, current, widening, flown.front()) : best;
    Solution solved = resolve(next, current, start, options);
    std::vector<SegmentError> errors = segment_errors(next, solved);
    refinement.passes.push_back(mesh_pass(next, solved, errors));
    std::string kind = split ? "refined" : "";
    if (widen) kind += kind.empty() ? "windows" : "+windows";
    if (!visits.rows.empty()) kind += kind.empty() ? "visits" : "+visits";
    refinement.passes.back().kind = kind;
    refined_passes += split ? 1 : 0;
    window_only_passes += split ? 0 : 1;
    if (!solved.summary.solved) {
      // A large split of a plan far off its flight can leave Ipopt wandering (f05, f06 in
      // docs/benchmarks/2026-12-23-mesh-refinement.md); the same step in smaller pieces, from
      // the same plan, converged there. It replaces the failed pass in the count.
      add_totals(solved.summary, others);
      // New visit rows may ask what the plan cannot fly: the same pass again without them, so
      // that the refinement and the windows still go on.
      if (!visits.rows.empty()) {
        holding_visits = false;
        refined_passes -= split ? 1 : 0;
        window_only_passes -= split ? 0 : 1;
        continue;
      }
      if (split && max_pieces > kRetryPiecesPerPass) {
        max_pieces = kRetryPiecesPerPass;
        --refined_passes;
        continue;
      }
      refinement.stop_reason = "pass_failed";
      break;
    }
    if (widen) ++windows->widenings;
    add_totals(best.summary, others);
    carry_route(best, solved);
    best = std::move(solved);
    best_errors = std::move(errors);
    current = std::move(next);
    refinement.returned_pass = static_cast<int>(refinement.passes.size()) - 1;
  }
  // Whatever ended the passes, the record says whether the plan returned flies within tolerance.
  refinement.within_tolerance =
      best.summary.solved &&
      refinement.passes[static_cast<std::size_t>(refinement.returned_pass)].max_deviation_m <=
          refinement.tolerance_m;
  // The returned plan's own record, with the counts and times of every pass.
  add_totals(others, best.summary);
  best.summary.coarse_solve = first_coarse_solve;
  best.summary.required_visits = current.required_visits;
  if (refining) best.summary.mesh_refinement = std::move(refinement);
  if (windows) {
    TargetWindowsRecord record = windows_record(current);
    record.widenings = windows->widenings;
    best.summary.target_windows = std::move(record);
  }
  return best;
}

// With a refined mesh the first pass already resolves the observation: its uniform segments are
// split until b T <= kMaxObservationPerSegment for every modelled target. At b T = 10 (b = 5,
// T = 2 s) Hermite-Simpson misrepresents a pass's drop of U and the turns over a berg, and the
// optimizer exploits it: measured on f03 and f05, whose first passes at T = 2 s flew 41 m and
// 28 m off their plans, and whose refinement then took 26 s (3/10 observed) and 46 s (3.5 m,
// max_passes); from T = 1 s they took 11 s (8/10) and 24 s (0.28 m)
// (docs/benchmarks/2026-12-23-online-reroute.md). At most kMaxFirstGridSegments segments.
Scenario first_grid(const Scenario& scenario) {
  if (scenario.horizon.mesh != MeshKind::kRefined ||
      !scenario.horizon.refined_node_times_s.empty()) {
    return scenario;
  }
  double largest_rate = 0.0;
  for (int t = 0; t < scenario.num_modelled_targets(); ++t) {
    largest_rate =
        std::max(largest_rate, scenario.targets[static_cast<std::size_t>(t)].uncertainty.b);
  }
  const int segments = scenario.horizon.segments;
  const double length_s = scenario.horizon.segment_length_s;
  const int wanted = static_cast<int>(
      std::ceil(largest_rate * length_s / kMaxObservationPerSegment - kPiecesTolerance));
  const int pieces = std::min(wanted, std::max(1, kMaxFirstGridSegments / segments));
  if (pieces <= 1) return scenario;
  Scenario finer = scenario;
  finer.horizon.segments = segments * pieces;
  finer.horizon.segment_length_s = length_s / pieces;
  return finer;
}

}  // namespace

Solution solve(const Scenario& asked, const SolveOptions& options, Planner* planner) {
  const Scenario scenario = first_grid(asked);
  if (uses_windows(scenario)) {
    Scenario windowed;
    Solution plan = solve_windowed(scenario, options, windowed);
    return refine(scenario, windowed, options, std::move(plan), TargetWindowsRecord{});
  }
  // A caller's Planner is built for the grid it asked for.
  const bool same_grid = scenario.horizon.segments == asked.horizon.segments;
  Solution plan = solve_own_grid(scenario, options, same_grid ? planner : nullptr);
  // Without windows the routed targets are observed by visit rows alone (their "window" is the
  // horizon), from the plan of the route start's solve.
  Scenario solved_on = scenario;
  if (scenario.objective.observe_routed && plan.route && plan.summary.solved) {
    solved_on.observed_targets = visited_targets(plan);
  }
  if (scenario.horizon.mesh != MeshKind::kRefined && solved_on.observed_targets.empty()) {
    return plan;
  }
  return refine(scenario, solved_on, options, std::move(plan), std::nullopt);
}

}  // namespace iceplan
