// The iceplan command line: a thin shell over the library, and the only place that chooses
// exit codes (iceplan/exit_codes.hpp).
#include <fmt/format.h>

#include <exception>
#include <memory>
#include <vector>

#include "cli/app.hpp"
#include "cli/heap.hpp"
#include "iceplan/errors.hpp"

int main(int argc, char** argv) {
  using namespace iceplan::cli;
  iceplan::keep_large_allocations_on_the_heap();
  const std::unique_ptr<CommandLine> line = make_command_line();
  CLI::App& app = line->app;
  const std::vector<Command>& commands = line->commands;

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSolved : kExitBadInput;
  }
  try {
    for (const Command& command : commands) {
      if (command.app->parsed()) return command.run();
    }
  } catch (const iceplan::ScenarioError& e) {
    fmt::print(stderr, "iceplan: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const iceplan::InputError& e) {
    fmt::print(stderr, "iceplan: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const iceplan::OutputError& e) {
    fmt::print(stderr, "iceplan: error: {}\n", e.what());
    return kExitOutputFailed;
  } catch (const iceplan::SolveError& e) {
    fmt::print(stderr, "iceplan: solver error: {}\n", e.what());
    return kExitSolverFailed;
  } catch (const std::exception& e) {
    // Every input and output error has its own type above: what reaches here is a bug.
    fmt::print(stderr, "iceplan: internal error (please report): {}\n", e.what());
    return kExitInternalError;
  }
  return kExitBadInput;
}
