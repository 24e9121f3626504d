// `iceplan solve` and `iceplan check`.
#include <fmt/format.h>

#include <memory>

#include "cli/command.hpp"
#include "cli/positive_option.hpp"
#include "cli/zone_lines.hpp"
#include "iceplan/report.hpp"
#include "iceplan/solve.hpp"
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

void print_summary(const Scenario& scenario, const Solution& solution, const PlanReport& report,
                   const std::string& out_dir) {
  const SolveSummary& s = solution.summary;
  fmt::print("\niceplan: {}\n", scenario.name);
  fmt::print("  problem     {}\n", describe_problem(scenario));
  fmt::print("  size        {} variables, {} constraints, {} Jacobian / {} Hessian nonzeros\n",
             s.num_variables, s.num_constraints, s.jacobian_nonzeros, s.hessian_nonzeros);
  fmt::print("  status      {} ({}) after {} iterations\n", s.status_message, s.status,
             s.iterations);
  fmt::print("  objective   {:.6g}    max constraint violation {:.2e}\n", s.objective_value,
             s.max_constraint_violation);
  fmt::print("  time        {:.3f} s wall; Ipopt {:.3f} s CPU, function evaluations {:.3f} s CPU\n",
             s.wall_time_s, s.ipopt_cpu_time_s, s.function_evaluation_cpu_time_s);
  fmt::print("  RK4 check   max position deviation {:.3f} m\n",
             report.rk4_max_position_deviation_m);
  for (const TargetReport& t : report.targets) {
    fmt::print("  {:<11} closest {:.2f} m at t = {} s\n", t.name, t.min_distance_m,
               format_number(t.min_distance_t_s));
  }
  print_zone_lines(scenario, report.zones, report.final_vessel_distance_m);
  fmt::print("  wrote       {}/\n", out_dir);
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
            const Solution solution = planner.solve(scenario);
            const PlanReport report = evaluate_plan(scenario, solution, args->overflight_radius_m);
            directory.write_files(solve_output_files(scenario, solution, report));
            print_summary(scenario, solution, report, out_dir);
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
