// One subcommand of the CLI: each lives in its own file and registers itself on the app;
// main.cpp runs the parsed one and maps exceptions to exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "iceplan/scenario.hpp"

namespace iceplan::cli {

inline constexpr int kExitSolved = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSolverFailed = 3;
inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it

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
