// The entry points of the scenario loader: a file or a text, its --set overrides written into
// the tree (overrides.hpp), the tree read by the schema (schema.hpp), and what was read checked
// by validate() (validate.hpp), whose messages point back into the tree.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/overrides.hpp"
#include "scenario/schema.hpp"
#include "scenario/validate.hpp"
#include "scenario/yaml_reader.hpp"

namespace iceplan {
namespace {

// One step of a key path: a map key, or a list index.
struct PathStep {
  std::string key;
  std::optional<std::size_t> index;
};

// "uav.bounds.bank_deg[0]" -> uav, bounds, bank_deg, [0]. validate()'s keys are well formed.
std::vector<PathStep> steps_of(std::string_view path) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
    } else if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      steps.push_back({"", std::stoul(std::string(path.substr(i + 1, close - i - 1)))});
      i = close + 1;
    } else {
      const std::size_t end = path.find_first_of(".[", i);
      const std::size_t stop = end == std::string_view::npos ? path.size() : end;
      steps.push_back({std::string(path.substr(i, stop - i)), std::nullopt});
      i = stop;
    }
  }
  return steps;
}

// Keys whose absence does not mean their default: a position given in degrees or by a grid, a
// zone that moves with the vessel. (Absent, the defaults of the others are checked as such.)
bool is_derived(std::string_view key) {
  return key == "north_m" || key == "east_m" || key == "drift_north_mps" || key == "drift_east_mps";
}

// Where validate()'s key paths were written in the tree that was read: the value's own line and
// column, its nearest written ancestor's when the key is absent, or --set for an override.
class TreeSites {
 public:
  TreeSites(const YAML::Node& root, const Provenance& provenance,
            std::vector<std::string> target_entries)
      : root_(root), provenance_(provenance), target_entries_(std::move(target_entries)) {}

  ValueSite operator()(const std::string& scenario_key) const {
    bool whole_entry = false;
    const std::string key = file_key(scenario_key, whole_entry);
    const std::vector<PathStep> steps = steps_of(key);
    YAML::Node node = root_;
    YAML::Mark mark = root_.Mark();
    bool found = true;
    for (const PathStep& step : steps) {
      const YAML::Node next = step.index ? child(node, *step.index) : child(node, step.key);
      if (!next.IsDefined()) {
        found = false;
        break;
      }
      node.reset(next);  // (assignment would write into the tree)
      if (!node.IsNull() && node.Mark().line >= 0) mark = node.Mark();
    }

    ValueSite site;
    site.key = key;
    if (whole_entry) {
      // The site of the entry only: neither its text nor a default is the value's.
    } else if (found) {
      site.written = written(node);
    } else {
      site.is_default = steps.empty() || steps.back().index || !is_derived(steps.back().key);
    }
    if (provenance_.from_override(key)) {
      site.file = kOverrideSource;
    } else {
      site.file = provenance_.file();
      const FilePosition position = position_of(mark);
      site.line = position.line;
      site.column = position.column;
    }
    return site;
  }

 private:
  // targets[i] of the Scenario is the entry the target was read from (a grid gives many);
  // `whole_entry` when that entry has no key for the value (a GeoJSON feature).
  std::string file_key(const std::string& key, bool& whole_entry) const {
    constexpr std::string_view kTargets = "targets[";
    if (key.compare(0, kTargets.size(), kTargets) != 0) return key;
    const std::size_t close = key.find(']');
    const std::size_t index = std::stoul(key.substr(kTargets.size(), close - kTargets.size()));
    if (index >= target_entries_.size()) return key;
    const std::string& entry = target_entries_[index];
    // A GeoJSON feature has no key of its own: its values are the scenario-wide ones.
    if (entry.compare(0, kTargets.size(), kTargets) != 0) {
      whole_entry = true;
      return entry;
    }
    return entry + key.substr(close + 1);
  }

  static YAML::Node child(const YAML::Node& node, const std::string& key) {
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
    }
    return YAML::Node(YAML::NodeType::Undefined);
  }

  static YAML::Node child(const YAML::Node& node, std::size_t index) {
    if (!node.IsSequence() || index >= node.size()) return YAML::Node(YAML::NodeType::Undefined);
    return node[index];
  }

  // The value's text as written: a scalar, or a list of scalars as [a, b].
  static std::optional<std::string> written(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    if (!node.IsSequence()) return std::nullopt;
    std::vector<std::string> items;
    for (const YAML::Node& item : node) {
      if (!item.IsScalar()) return std::nullopt;
      items.push_back(item.Scalar());
    }
    std::string text = "[";  // (appended: GCC 12 warns of "[" + a string, falsely)
    text.append(join(items, ", ")).append("]");
    return text;
  }

  const YAML::Node& root_;
  const Provenance& provenance_;
  std::vector<std::string> target_entries_;
};

}  // namespace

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
  std::vector<std::string> target_entries;
  Scenario scenario = read_scenario(Value(provenance, root, "", YAML::Mark()), &target_entries);
  validate(scenario, TreeSites(root, provenance, std::move(target_entries)));
  return scenario;
}

std::string read_scenario_file(const std::string& path) { return read_input_file(path); }

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  Scenario scenario = load_scenario_text(read_scenario_file(path), path, overrides);
  scenario.source_path = path;
  return scenario;
}

}  // namespace iceplan
