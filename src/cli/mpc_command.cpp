// `iceplan mpc`: fly a scenario's online-planning loop against its simulated world.
#include <fmt/format.h>

#include <memory>

#include "cli/command.hpp"
#include "cli/fixed.hpp"
#include "cli/zone_lines.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/mpc.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/writers.hpp"
#include "text.hpp"

namespace iceplan::cli {
namespace {

void print_step(const MpcStep& s) {
  fmt::print(
      "  step {:3d}  t = {:6.1f} s  {:<28} {:4d} it {:8.1f} ms  {}{}{}\n", s.step, s.t_s, s.status,
      s.iterations, s.solve_wall_ms, s.warm_start ? "warm" : "cold", s.retried ? " +retry" : "",
      s.fallback == Fallback::kNone ? "" : fmt::format("  FALLBACK {}", to_string(s.fallback)));
  if (!s.event.empty()) fmt::print("             {}\n", s.event);
  if (s.cold_iterations >= 0) {
    fmt::print("             cold twin: {} after {} it, {:.1f} ms\n", s.cold_status,
               s.cold_iterations, s.cold_solve_wall_ms);
  }
}

void print_flight_line(const MpcSummary& s, const MpcSettings& mpc) {
  fmt::print("  flight      {} s in {} steps, re-planned every {} s, targets heard every {} s\n",
             format_number(s.duration_s), s.steps, format_number(mpc.replan_every_s),
             format_number(mpc.target_update_every_s));
}

void print_summary(const Scenario& scenario, const MpcResult& result, const std::string& out) {
  const MpcSummary& s = result.summary;
  fmt::print("\niceplan mpc: {}\n", scenario.name);
  print_flight_line(s, *scenario.mpc);
  fmt::print(
      "  solves      {} failed step(s), {} failed attempt(s), {} cold retr{}, "
      "fallbacks: {} previous plan, {} straight and level\n",
      s.failed_steps, s.failed_attempts, s.retries, s.retries == 1 ? "y" : "ies",
      s.fallbacks_previous_plan, s.fallbacks_straight_level);
  fmt::print(
      "  solve time  median {:.1f} ms, p95 {:.1f} ms, max {:.1f} ms; median {} "
      "iterations ({} hot-started steps, {} re-routed)\n",
      s.solve_ms_median, s.solve_ms_p95, s.solve_ms_max, format_number(s.iterations_median),
      s.warm_steps, s.reroutes);
  for (const MpcTargetSummary& t : s.targets) {
    fmt::print("  {:<11} closest {} m at t = {} s; int U dt = {:.6g}\n", t.name,
               fixed(t.min_distance_m, 2), format_number(t.min_distance_t_s),
               t.uncertainty_integral);
  }
  print_zone_lines(scenario, s.zones, s.final_vessel_distance_m, s.final_heading_error_rad);
  fmt::print("  wrote       {}/\n", out);
}

void print_team_summary(const Scenario& scenario, const MpcResult& result, const std::string& out) {
  const MpcSummary& s = result.summary;
  const TeamReport& team = *result.team_report;
  fmt::print("\niceplan mpc: {} ({} UAVs)\n", scenario.name, scenario.num_uavs());
  print_flight_line(s, *scenario.mpc);
  fmt::print(
      "  solves      {} failed step(s), {} failed attempt(s), {} cold retr{}; median {:.1f} ms, "
      "max {:.1f} ms, median {} iterations\n",
      s.failed_steps, s.failed_attempts, s.retries, s.retries == 1 ? "y" : "ies", s.solve_ms_median,
      s.solve_ms_max, format_number(s.iterations_median));
  for (int uav = 0; uav < scenario.num_uavs(); ++uav) {
    const MpcResult own = uav_result(scenario, result, uav);
    const FieldCounts counts = field_counts(own.summary.targets);
    fmt::print(
        "  {:<11} {:.0f} m flown, {} observed, {} overflown; fallbacks: {} previous plan, {} "
        "straight and level\n",
        scenario.team[static_cast<std::size_t>(uav)].name, own.summary.path_length_m,
        counts.observed, counts.overflown, own.summary.fallbacks_previous_plan,
        own.summary.fallbacks_straight_level);
    print_zone_lines(uav_scenario(scenario, uav), own.summary.zones,
                     own.summary.final_vessel_distance_m, own.summary.final_heading_error_rad);
  }
  fmt::print(
      "  team        {} of {} targets observed, {} overflown (each once); int U dt = {:.6g}\n",
      team.observed, team.targets.size(), team.overflown, team.uncertainty_integral);
  fmt::print("  separation  closest {} m at t = {} s (separation_m {}){}\n",
             fixed(team.min_separation_m, 2), format_number(team.min_separation_t_s),
             format_number(scenario.separation_m), team.separation_violated ? ": VIOLATED" : "");
  std::vector<std::string> directories;
  for (const TeamUav& uav : scenario.team) directories.push_back(uav.name + "/");
  fmt::print("  wrote       {}/ ({} each, team_summary.json)\n", out, join(directories, ", "));
}

}  // namespace

Command add_mpc_command(CLI::App& app) {
  struct Args {
    ScenarioArgs scenario;
    std::string out_dir;
    bool quiet = false;
    bool ipopt_log = false;
    bool compare_cold = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand(
      "mpc",
      "Fly the scenario's online-planning loop (its mpc: section) in a simulated world and write "
      "flown.csv, open_loop.csv, plans.csv, mpc_log.csv and summary.json. Exit status 0 when the "
      "flight completed, even if some solves failed and fallbacks were flown (mpc_log.csv and "
      "summary.json say which); 2 on bad input.");
  args->scenario.add_to(*command);
  command->add_option("--out", args->out_dir,
                      "Output directory (default: the scenario's `output`)");
  command->add_flag("--quiet", args->quiet, "Print only the summary, not a line per step");
  command->add_flag("--ipopt-log", args->ipopt_log, "Show Ipopt's log of every solve");
  command->add_flag("--compare-cold", args->compare_cold,
                    "Also solve every hot-started step cold from the same state (not flown) and "
                    "log its iterations and time in mpc_log.csv (cold_* columns)");
  return {command, [args] {
            const Scenario scenario = args->scenario.load();
            require_mpc_section(scenario);  // the rest of mpc: is validated as loaded
            if (scenario.solver.starts > 1) {
              // Every plan after the first is hot-started from its predecessor with its
              // multipliers, which a start in a child process does not hand back
              // (docs/solver.md).
              fmt::print(stderr,
                         "iceplan mpc: solver.starts = {} ignored: the online planner makes each "
                         "plan with one solve\n",
                         scenario.solver.starts);
            }
            const std::string out_dir = args->out_dir.empty() ? scenario.output_dir : args->out_dir;
            {
              SolveOptions options;
              options.print_log = false;
              const Planner check(scenario, options);  // rejects bad Ipopt options before output
            }
            const OutputDirectory directory(out_dir);
            MpcOptions options;
            options.print_ipopt_log = args->ipopt_log;
            options.compare_cold = args->compare_cold;
            if (!args->quiet) options.on_step = print_step;
            const MpcResult result = run_mpc(scenario, options);
            if (scenario.team.empty()) {
              directory.write_files(mpc_output_files(scenario, result));
              print_summary(scenario, result, out_dir);
            } else {
              write_team_mpc_outputs(out_dir, scenario, result);
              print_team_summary(scenario, result, out_dir);
            }
            return kExitSolved;
          }};
}

}  // namespace iceplan::cli
