// The entry points of the scenario loader: a file or a text, its --set overrides written into
// the tree (overrides.hpp), and the tree read by the schema (schema.hpp).
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/overrides.hpp"
#include "scenario/schema.hpp"
#include "scenario/yaml_reader.hpp"

namespace iceplan {

Scenario load_scenario_text(const std::string& yaml_text, const std::string& origin,
                            const std::vector<Override>& overrides) {
  YAML::Node root = parse_document(yaml_text, origin);
  Provenance provenance(origin);
  try {
    for (const Override& override_value : overrides) {
      apply_override(root, override_value, provenance);
    }
  } catch (const YAML::Exception& error) {
    // Defensive: the walk above checks node types, so yaml-cpp should have nothing to reject.
    throw ScenarioError(kOverrideSource, 0, 0, "", std::string("cannot apply: ") + error.what());
  }
  return read_scenario(Value(provenance, root, "", YAML::Mark()));
}

std::string read_scenario_file(const std::string& path) { return read_input_file(path); }

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  Scenario scenario = load_scenario_text(read_scenario_file(path), path, overrides);
  scenario.source_path = path;
  return scenario;
}

}  // namespace iceplan
