// The iceplan command line: a thin shell over the library, and the only place that chooses
// exit codes (0 solved, 2 bad input, 3 solver failed).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/writers.hpp"

namespace {

constexpr int kExitSolved = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitSolverFailed = 3;

struct ScenarioArgs {
  std::string path;
  std::vector<std::string> overrides;
};

void add_scenario_args(CLI::App& command, ScenarioArgs& args) {
  command.add_option("SCENARIO", args.path, "Scenario file (YAML)")->required();
  command.add_option("--set", args.overrides,
                     "Override a scenario key: --set horizon.segments=60 (repeatable)");
}

iceplan::Scenario load(const ScenarioArgs& args) {
  std::vector<iceplan::Override> overrides;
  for (const std::string& text : args.overrides) overrides.push_back(iceplan::parse_override(text));
  return iceplan::load_scenario(args.path, overrides);
}

std::string describe_problem(const iceplan::Scenario& s) {
  return fmt::format("{} objective, {} target{}, S = {}, T = {} s, {} Hessian",
                     to_string(s.objective.kind), s.targets.size(),
                     s.targets.size() == 1 ? "" : "s", s.horizon.segments,
                     iceplan::format_number(s.horizon.segment_length_s),
                     s.solver.hessian == iceplan::HessianMode::kExact ? "exact" : "BFGS");
}

void print_summary(const iceplan::Scenario& scenario, const iceplan::Solution& solution,
                   const iceplan::PlanReport& report, const std::string& out_dir) {
  const iceplan::SolveSummary& s = solution.summary;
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
  for (const iceplan::TargetReport& t : report.targets) {
    fmt::print("  {:<11} closest {:.2f} m at t = {} s\n", t.name, t.min_distance_m,
               iceplan::format_number(t.min_distance_t_s));
  }
  fmt::print("  wrote       {}/\n", out_dir);
}

int run_solve(const ScenarioArgs& args, const std::string& out_override, bool quiet) {
  iceplan::Scenario scenario = load(args);
  const std::string out_dir = out_override.empty() ? scenario.output_dir : out_override;
  iceplan::SolveOptions options;
  options.print_log = !quiet;
  iceplan::Planner planner(scenario, options);  // rejects bad Ipopt options before any output
  const iceplan::OutputDirectory directory(out_dir);
  const iceplan::Solution solution = planner.solve(scenario);
  const iceplan::PlanReport report = iceplan::evaluate_plan(scenario, solution);
  directory.write_files(iceplan::solve_output_files(scenario, solution, report));
  print_summary(scenario, solution, report, out_dir);
  return solution.summary.solved ? kExitSolved : kExitSolverFailed;
}

int run_check(const ScenarioArgs& args) {
  const iceplan::Scenario scenario = load(args);
  iceplan::SolveOptions options;
  options.print_log = false;
  const iceplan::Planner planner(scenario, options);  // validates the Ipopt options too
  fmt::print("{}: ok ({}; {})\n", args.path, scenario.name, describe_problem(scenario));
  return kExitSolved;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"iceplan: UAV path planning for ice intelligence (collocation NLP + Ipopt)"};
  app.set_version_flag("--version", std::string("iceplan ") + ICEPLAN_VERSION);
  app.require_subcommand(1);

  ScenarioArgs solve_args;
  std::string out_dir;
  bool quiet = false;
  CLI::App* solve = app.add_subcommand("solve", "Plan a path for a scenario and write it to CSV");
  add_scenario_args(*solve, solve_args);
  solve->add_option("--out", out_dir, "Output directory (default: the scenario's `output`)");
  solve->add_flag("--quiet", quiet, "Do not show Ipopt's iteration log");

  ScenarioArgs check_args;
  CLI::App* check = app.add_subcommand("check", "Validate a scenario file without solving");
  add_scenario_args(*check, check_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (solve->parsed()) return run_solve(solve_args, out_dir, quiet);
    if (check->parsed()) return run_check(check_args);
  } catch (const iceplan::ScenarioError& e) {
    fmt::print(stderr, "iceplan: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const iceplan::InputError& e) {
    fmt::print(stderr, "iceplan: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const iceplan::SolveError& e) {
    fmt::print(stderr, "iceplan: solver error: {}\n", e.what());
    return kExitSolverFailed;
  } catch (const std::exception& e) {
    fmt::print(stderr, "iceplan: internal error: {}\n", e.what());
    return kExitSolverFailed;
  }
  return kExitBadInput;
}
