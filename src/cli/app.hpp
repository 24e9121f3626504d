// The command line's grammar: the app with every subcommand registered. main() parses argv with
// it and runs the parsed command; the fuzz target (tests/fuzz/) parses with the same app.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <vector>

#include "cli/command.hpp"

namespace iceplan::cli {

struct CommandLine {
  CLI::App app{"iceplan: UAV path planning for ice intelligence (collocation NLP + Ipopt)"};
  std::vector<Command> commands;
};

// A fresh app (CLI11 keeps what it parsed, so one parse per app).
std::unique_ptr<CommandLine> make_command_line();

}  // namespace iceplan::cli
