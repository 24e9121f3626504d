// `iceplan solve` and `iceplan check`.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cli/command.hpp"
#include "cli/fixed.hpp"
#include "cli/positive_option.hpp"
#include "cli/stop_on_signals.hpp"
#include "cli/zone_lines.hpp"
#include "iceplan/batch.hpp"
#include "iceplan/report.hpp"
#include "iceplan/route.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/team.hpp"
#include "iceplan/writers.hpp"
#include "text.hpp"

namespace iceplan::cli {
namespace {

std::string describe_problem(const Scenario& s) {
  return fmt::format("{} objective, {} target{}, S = {}, T = {} s, {} Hessian",
                     to_string(s.objective.kind), s.targets.size(),
                     s.targets.size() == 1 ? "" : "s", s.horizon.segments,
                     format_number(s.horizon.segment_length_s),
                     s.solver.hessian == HessianMode::kExact ? "exact" : "BFGS");
}

// The route and the field yardstick: what was planned to be visited, what the flight observed.
void print_field_lines(const Scenario& scenario, const Solution& solution,
                       const PlanReport& report) {
  if (const std::optional<Route>& route = solution.route) {
    std::string order;
    for (const RouteVisit& v : route->visits) {
      order +=
          (order.empty() ? "" : " ") + scenario.targets[static_cast<std::size_t>(v.target)].name;
    }
    fmt::print(
        "  route       {} of {} targets in {} s at {} m/s ({} m, {:.0f}% above the bound): {}\n",
        route->visits.size(), scenario.targets.size(),
        format_number(std::round(route->tour_time_s)),
        format_number(std::round(route->cruise_airspeed_mps * 10) / 10),
        format_number(std::round(route->tour_length_m)), 100.0 * route->gap_to_bound(),
        order.empty() ? "(none)" : order);
    for (const RouteSkip& skip : route->skipped) {
      fmt::print("  not routed  {}: {}\n",
                 scenario.targets[static_cast<std::size_t>(skip.target)].name, describe(skip.why));
    }
  }
  std::string field = fmt::format("{} of {} targets observed (within 1/k), {} overflown",
                                  report.observed, scenario.targets.size(), report.overflown);
  fmt::print("  field       {}; flown sum of int U dt {:.6g}", field, report.uncertainty_integral);
  if (report.route_start_uncertainty_integral) {
    fmt::print(" (route start {:.6g})", *report.route_start_uncertainty_integral);
  }
  fmt::print("\n");
}

// Hermite-Simpson's local error shrinks as T^4: the segment length that would bring the flight
// within the tolerance, rounded down to two significant digits. On a refined mesh the passes
// have already tried; the warning says why they stopped.
void warn_if_segments_too_long(const Scenario& scenario, const Solution& solution,
                               const PlanReport& report) {
  const double deviation = report.rk4_max_position_deviation_m;
  const double tolerance = scenario.horizon.max_deviation_m;
  if (!(deviation > tolerance)) return;
  if (const std::optional<MeshRefinement>& m = solution.summary.mesh_refinement) {
    if (m->within_tolerance) return;  // in the planner's model; the truth's targets differ only
    fmt::print(stderr,
               "iceplan: warning: the RK4 flight of the plan lies up to {:.3g} m from its "
               "waypoints (more than horizon.max_deviation_m: {} m) after {} of mesh refinement "
               "({}); {}\n",
               deviation, format_number(tolerance), count_of(m->passes.size() - 1, "pass"),
               m->stop_reason,
               m->stop_reason == "max_passes"
                   ? "raise horizon.max_refinement_passes or shorten horizon.segment_length_s"
               : m->stop_reason == "memory" ? "raise solver.max_memory_mb"
                                            : "the last solved plan is written");
    return;
  }
  const double T = scenario.horizon.segment_length_s;
  double suggested = T * std::pow(tolerance / deviation, 0.25);
  const double unit = std::pow(10.0, std::floor(std::log10(suggested)) - 1.0);
  suggested = std::max(unit, std::floor(suggested / unit) * unit);
  const double horizon_s = scenario.horizon.segments * T;
  fmt::print(
      stderr,
      "iceplan: warning: the RK4 flight of the plan lies up to {:.3g} m from its waypoints (more "
      "than {} m): segments of {} s are too long for this model; try "
      "horizon.mesh: refined, or horizon.segment_length_s: {} (segments: {}, the same horizon)\n",
      deviation, format_number(tolerance), format_number(T), format_number(suggested),
      static_cast<long long>(std::ceil(horizon_s / suggested - 1e-9)));
}

// Where the targets were modelled, with solver.target_windows.
void print_windows_line(const Solution& solution) {
  const std::optional<TargetWindowsRecord>& w = solution.summary.target_windows;
  if (!w) return;
  std::size_t never = 0;
  for (const TimeSpan& span : w->spans_s) never += span.empty() ? 1 : 0;
  fmt::print(
      "  windows     {:.1f} of {} targets modelled per node on average (at most {}); {} never "
      "near the flight; {}\n",
      w->mean_targets_per_node, w->spans_s.size(), w->max_targets_per_node, never,
      w->widenings == 0
          ? std::string("no window widened")
          : count_of(static_cast<std::size_t>(w->widenings), "re-solve") + " with wider windows");
}

// The routed targets the plan holds within their footprint (objective.observe_routed).
void print_visits_line(const Solution& solution) {
  const std::vector<RequiredVisit>& visits = solution.summary.required_visits;
  if (visits.empty()) return;
  fmt::print(
      "  visits      {} held within {} m at the plan's closest node (objective.observe_routed)\n",
      count_of(visits.size(), "routed target"), format_number(visits.front().radius_m));
}

// The mesh refinement's passes, when it ran.
void print_mesh_line(const Scenario& scenario, const Solution& solution) {
  const std::optional<MeshRefinement>& m = solution.summary.mesh_refinement;
  if (!m) return;
  const MeshPass& first = m->passes.front();
  if (first.segments != scenario.horizon.segments) {
    // The first pass split the file's segments until they resolve the observation rate.
    fmt::print(
        "  first mesh  {} segments of {} s (the scenario's {} of {} s, split until b T <= 5)\n",
        first.segments, format_number(first.longest_s), scenario.horizon.segments,
        format_number(scenario.horizon.segment_length_s));
  }
  const MeshPass& returned = m->passes[static_cast<std::size_t>(m->returned_pass)];
  if (m->passes.size() == 1) {
    fmt::print("  mesh        uniform, {} segments: flown within {} m of the plan ({})\n",
               first.segments, fixed(first.max_deviation_m, 3), m->stop_reason);
    return;
  }
  fmt::print(
      "  mesh        refined in {}: {} -> {} segments of {}-{} s; flown deviation {} -> {} m "
      "(tolerance {} m, {})\n",
      count_of(m->passes.size() - 1, "pass"), first.segments, returned.segments,
      format_number(std::round(returned.shortest_s * 1000) / 1000),
      format_number(std::round(returned.longest_s * 1000) / 1000), fixed(first.max_deviation_m, 3),
      fixed(returned.max_deviation_m, 3), format_number(m->tolerance_m), m->stop_reason);
}

// The solve's own lines, the first of every report: the problem, its size, how Ipopt ended.
void print_solve_lines(const Scenario& scenario, const SolveSummary& s) {
  fmt::print("\niceplan: {}\n", scenario.name);
  fmt::print("  problem     {}{}\n", describe_problem(scenario),
             scenario.team.empty() ? "" : fmt::format(", {} UAVs", scenario.team.size()));
  fmt::print("  size        {} variables, {} constraints, {} Jacobian / {} Hessian nonzeros\n",
             s.num_variables, s.num_constraints, s.jacobian_nonzeros, s.hessian_nonzeros);
  fmt::print("  status      {} ({}) after {} iterations\n", s.status_message, s.status,
             s.iterations);
  fmt::print("  objective   {:.6g}    max constraint violation {:.2e}\n", s.objective_value,
             s.max_constraint_violation);
  // A user who wrote the weights is told when the NLP solved with another bank weight.
  if (s.bank_weight > scenario.objective.weights.bank) {
    fmt::print("  weights     bank {:.3g} in place of {} (objective.min_bank_share {})\n",
               s.bank_weight, format_number(scenario.objective.weights.bank),
               format_number(scenario.objective.min_bank_share));
  }
  fmt::print("  time        {:.3f} s wall; Ipopt {:.3f} s CPU, function evaluations {:.3f} s CPU\n",
             s.wall_time_s, s.ipopt_cpu_time_s, s.function_evaluation_cpu_time_s);
}

void print_summary(const Scenario& scenario, const Solution& solution, const PlanReport& report,
                   const std::string& out_dir) {
  print_solve_lines(scenario, solution.summary);
  fmt::print("  RK4 check   max position deviation {} m\n",
             fixed(report.rk4_max_position_deviation_m, 3));
  print_mesh_line(scenario, solution);
  print_windows_line(solution);
  print_visits_line(solution);
  for (const TargetReport& t : report.targets) {
    fmt::print("  {:<11} closest {} m at t = {} s\n", t.name, fixed(t.min_distance_m, 2),
               fixed(t.min_distance_t_s, 2));
  }
  print_zone_lines(scenario, report.zones, report.final_vessel_distance_m,
                   report.final_heading_error_rad);
  print_field_lines(scenario, solution, report);
  fmt::print("  wrote       {}/\n", out_dir);
}

// A team plan: the solve's lines, each UAV's route and yardstick, who observed each target, and
// the team's yardstick with the separation its flights kept.
void print_team_summary(const Scenario& scenario, const Solution& solution,
                        const TeamReport& report, const std::string& out_dir) {
  print_solve_lines(scenario, solution.summary);
  fmt::print("  RK4 check   max position deviation {} m (the worst UAV's)\n",
             fixed(report.rk4_max_position_deviation_m, 3));
  print_mesh_line(scenario, solution);
  const auto name_of = [&](int uav) { return scenario.team[static_cast<std::size_t>(uav)].name; };
  for (std::size_t uav = 0; uav < solution.team.size(); ++uav) {
    const PlanReport& own = report.uavs[uav];
    std::string order = "(no route)";
    if (const std::optional<Route>& route = solution.team[uav].route) {
      order.clear();
      for (const RouteVisit& v : route->visits) {
        order +=
            (order.empty() ? "" : " ") + scenario.targets[static_cast<std::size_t>(v.target)].name;
      }
      order = fmt::format("route {} in {} s: {}", route->visits.size(),
                          format_number(std::round(route->tour_time_s)),
                          order.empty() ? "(none)" : order);
    }
    fmt::print("  {:<11} {} observed, {} overflown, {} m flown; {}\n",
               name_of(static_cast<int>(uav)), own.observed, own.overflown,
               format_number(std::round(own.path_length_m)), order);
    // Its zones and recovery, as a one-UAV plan's lines.
    print_zone_lines(uav_scenario(scenario, static_cast<int>(uav)), own.zones,
                     own.final_vessel_distance_m, own.final_heading_error_rad);
  }
  for (const TeamTargetReport& t : report.targets) {
    std::string by;
    for (const int uav : t.observed_by) {
      by += fmt::format("{}{} ({} m)", by.empty() ? "" : ", ", name_of(uav),
                        fixed(t.flown_min_distance_m[static_cast<std::size_t>(uav)], 1));
    }
    fmt::print("  {:<11} {}\n", t.name, by.empty() ? "not observed" : "observed by " + by);
  }
  fmt::print(
      "  team        {} of {} targets observed (within 1/k), {} overflown; flown sum of int U dt "
      "{:.6g}",
      report.observed, scenario.targets.size(), report.overflown, report.uncertainty_integral);
  if (report.route_start_uncertainty_integral) {
    fmt::print(" (route start {:.6g})", *report.route_start_uncertainty_integral);
  }
  fmt::print("\n  separation  closest {} m at t = {} s along the flights ({}){}\n",
             fixed(report.min_separation_m, 2), fixed(report.min_separation_t_s, 2),
             scenario.separation_m > 0.0 ? "separation_m " + format_number(scenario.separation_m)
                                         : std::string("no separation_m"),
             report.separation_violated ? ": VIOLATED" : "");
  fmt::print("  wrote       {}/ ({}/ each, team_summary.json)\n", out_dir,
             fmt::format("{}", fmt::join(
                                   [&] {
                                     std::vector<std::string> names;
                                     for (const TeamUav& uav : scenario.team)
                                       names.push_back(uav.name);
                                     return names;
                                   }(),
                                   "/, ")));
}

// Everything but the last line, the child's "wrote" line (print_summary ends with it).
std::string without_last_line(const std::string& text) {
  const std::size_t end = text.find_last_of('\n', text.size() >= 2 ? text.size() - 2 : 0);
  return end == std::string::npos ? std::string() : text.substr(0, end + 1);
}

std::string describe_start(const StartOutcome& start) {
  const std::string guess =
      start.index == 0 ? start.initial_guess
                       : fmt::format("turn {:+.1f} deg", start.heading_change_rad * 180.0 / M_PI);
  const std::string ending =
      start.status ? fmt::format("{} after {} iterations, objective {:.6g}", *start.status,
                                 start.iterations.value_or(0), start.objective_value.value_or(NAN))
      : !start.signal.empty() ? "ended by " + start.signal
                              : fmt::format("exit {}, no summary", start.exit_code);
  return fmt::format("{:>2} {:<16} {}", start.index, guess, ending);
}

// solver.starts > 1: the starts as child processes, the best plan written as a single solve
// writes its own, and its report printed with a line per start.
int solve_from_starts(const MultiStartRequest& request, const OutputDirectory& directory) {
  const StopOnSignals stop;
  MultiStartRequest with_stop = request;
  with_stop.stop_requested = [] { return StopOnSignals::requested(); };
  const MultiStartResult result = run_multi_start(with_stop);
  if (result.interrupted) {
    fmt::print(stderr, "iceplan solve: interrupted; no plan written\n");
    return kExitInterrupted;
  }
  if (result.kept < 0) {
    std::string starts;
    for (const StartOutcome& start : result.starts) starts += "\n  " + describe_start(start);
    throw std::runtime_error("no start of the multi-start wrote a plan:" + starts);
  }
  directory.write_files(result.files);
  std::fputs(result.kept_stderr.c_str(), stderr);
  fmt::print("{}", without_last_line(result.kept_stdout));
  fmt::print("  starts      {} ({} at a time, {:.3f} s wall), kept {}\n", result.starts.size(),
             request.jobs, result.wall_time_s, result.kept);
  for (const StartOutcome& start : result.starts) fmt::print("    {}\n", describe_start(start));
  fmt::print("  wrote       {}/\n", directory.path());
  return result.starts[result.kept].passed ? kExitSolved : kExitSolverFailed;
}

}  // namespace

Command add_solve_command(CLI::App& app) {
  struct Args {
    ScenarioArgs scenario;
    std::string out_dir;
    bool quiet = false;
    double overflight_radius_m = kDefaultOverflightRadius_m;
    int start_index = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand("solve", "Plan a path for a scenario and write it to CSV");
  args->scenario.add_to(*command);
  command->add_option("--out", args->out_dir,
                      "Output directory (default: the scenario's `output`)");
  command->add_flag("--quiet", args->quiet, "Do not show Ipopt's iteration log");
  command
      ->add_option("--overflight-radius-m", args->overflight_radius_m,
                   "Radius within which a pass counts as an overflight (summary.json)")
      ->check(positive_number("a radius in metres"))
      ->capture_default_str();
  // Internal (hidden from --help): the benchmark of multi-starts solves each start alone.
  command->add_option("--start-index", args->start_index, "Start of a multi-start to solve from")
      ->check(CLI::Range(0, 16))
      ->group("");
  return {command, [args] {
            const Scenario scenario = args->scenario.load();
            const std::string out_dir = args->out_dir.empty() ? scenario.output_dir : args->out_dir;
            SolveOptions options;
            options.print_log = !args->quiet;
            options.start_index = args->start_index;
            Planner planner(scenario, options);  // rejects bad Ipopt options before any output
            const OutputDirectory directory(out_dir);
            if (scenario.solver.starts > 1) {
              MultiStartRequest request;
              request.program = current_executable();
              request.scenario_path = args->scenario.path;
              request.overrides = args->scenario.overrides;
              request.initial_guess = scenario.initial_guess;
              request.starts = scenario.solver.starts;
              request.jobs = std::min(scenario.solver.starts, available_cpus());
              request.quiet = args->quiet;
              request.overflight_radius_m = args->overflight_radius_m;
              return solve_from_starts(request, directory);
            }
            const Solution solution = solve(scenario, options, &planner);
            if (!solution.team.empty()) {
              const TeamReport report =
                  evaluate_team_plan(scenario, solution, args->overflight_radius_m);
              write_team_outputs(out_dir, scenario, solution, report);
              print_team_summary(scenario, solution, report, out_dir);
              return solution.summary.solved ? kExitSolved : kExitSolverFailed;
            }
            const PlanReport report = evaluate_plan(scenario, solution, args->overflight_radius_m);
            directory.write_files(solve_output_files(scenario, solution, report));
            print_summary(scenario, solution, report, out_dir);
            warn_if_segments_too_long(scenario, solution, report);
            if (solution.route && solution.route->visits.empty()) {
              fmt::print(
                  stderr,
                  "iceplan: warning: no target can be reached within the {} s horizon{}; "
                  "the plan starts from the flight without visits\n",
                  format_number(scenario.horizon.segments * scenario.horizon.segment_length_s),
                  scenario.recovery ? " and back to the vessel" : "");
            }
            return solution.summary.solved ? kExitSolved : kExitSolverFailed;
          }};
}

Command add_check_command(CLI::App& app) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* command = app.add_subcommand("check", "Validate a scenario file without solving");
  args->add_to(*command);
  return {command, [args] {
            const Scenario scenario = args->load();
            SolveOptions options;
            options.print_log = false;
            const Planner planner(scenario, options);  // validates the Ipopt options too
            fmt::print("{}: ok ({}; {})\n", args->path, scenario.name, describe_problem(scenario));
            return kExitSolved;
          }};
}

}  // namespace iceplan::cli
