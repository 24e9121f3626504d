#include "cli/command.hpp"

namespace iceplan::cli {

void ScenarioArgs::add_to(CLI::App& command) {
  command.add_option("SCENARIO", path, "Scenario file (YAML)")->required();
  command.add_option("--set", overrides,
                     "Override a scenario key: --set horizon.segments=60 (repeatable)");
}

Scenario ScenarioArgs::load() const {
  std::vector<Override> parsed;
  for (const std::string& text : overrides) parsed.push_back(parse_override(text));
  return load_scenario(path, parsed);
}

}  // namespace iceplan::cli
