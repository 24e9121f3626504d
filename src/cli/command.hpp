// One subcommand of the CLI: each lives in its own file and registers itself on the app;
// main.cpp runs the parsed one and maps exceptions to exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "iceplan/exit_codes.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan::cli {

using iceplan::kExitBadInput;
using iceplan::kExitInternalError;
using iceplan::kExitInterrupted;
using iceplan::kExitOutputFailed;
using iceplan::kExitSolved;
using iceplan::kExitSolverFailed;

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the exit code; may throw iceplan's error types
};

// SCENARIO and --set, shared by the commands that read a scenario.
struct ScenarioArgs {
  std::string path;
  std::vector<std::string> overrides;

  void add_to(CLI::App& command);
  Scenario load() const;
};

Command add_solve_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_batch_command(CLI::App& app);
Command add_export_command(CLI::App& app);
Command add_mpc_command(CLI::App& app);

}  // namespace iceplan::cli
