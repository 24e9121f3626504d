#include "cli/app.hpp"

#include <string>

namespace iceplan::cli {

std::unique_ptr<CommandLine> make_command_line() {
  auto line = std::make_unique<CommandLine>();
  CLI::App& app = line->app;
  app.set_version_flag("--version", std::string("iceplan ") + ICEPLAN_VERSION);
  app.require_subcommand(1);
  line->commands = {add_solve_command(app), add_check_command(app), add_batch_command(app),
                    add_export_command(app), add_mpc_command(app)};
  return line;
}

}  // namespace iceplan::cli
