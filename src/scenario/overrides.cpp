#include "scenario/overrides.hpp"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "iceplan/errors.hpp"
#include "scenario/yaml_reader.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

// One step of a key path: a map key, or a list index. A bare number ("targets.0") is an index
// when the node it applies to is a list, and a key otherwise.
struct PathStep {
  std::string key;
  bool bracketed = false;  // written as [N]
};

[[noreturn]] void fail_key_path(const std::string& key_path) {
  throw ScenarioError(kOverrideSource, 0, 0, key_path,
                      "expected a key path like horizon.segments or targets[0].north_m");
}

std::vector<PathStep> parse_key_path(const std::string& key_path) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (true) {
    const std::size_t end = key_path.find_first_of(".[", i);
    const std::string key = key_path.substr(i, end == std::string::npos ? end : end - i);
    if (key.empty()) fail_key_path(key_path);
    steps.push_back({key, false});
    i = end;
    while (i != std::string::npos && key_path[i] == '[') {
      const std::size_t close = key_path.find(']', i);
      if (close == std::string::npos) fail_key_path(key_path);
      const std::string digits = key_path.substr(i + 1, close - i - 1);
      if (digits.empty() || !std::all_of(digits.begin(), digits.end(), is_digit)) {
        fail_key_path(key_path);
      }
      steps.push_back({digits, true});
      i = close + 1 < key_path.size() ? close + 1 : std::string::npos;
    }
    if (i == std::string::npos) return steps;
    if (key_path[i] != '.') fail_key_path(key_path);
    ++i;
  }
}

std::string node_kind(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  return "a single value";
}

}  // namespace

void apply_override(YAML::Node& root, const Override& override_value, Provenance& provenance) {
  const std::string& key_path = override_value.key_path;
  const std::vector<PathStep> steps = parse_key_path(key_path);
  YAML::Node value;
  try {
    value = load_bounded(override_value.value, kOverrideSource);
  } catch (const ScenarioError& error) {  // nested too deeply or too many values
    throw ScenarioError(kOverrideSource, 0, 0, key_path, error.expected());
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(
        kOverrideSource, 0, 0, key_path,
        "expected a YAML value, got " + quote(override_value.value) + " (" + error.msg + ")");
  }

  // An empty document has no node to share; give the walk below a map to write into.
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // yaml-cpp nodes are references: walk with reset(), since assignment would overwrite.
  YAML::Node node;
  node.reset(root);
  std::string path;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const PathStep& step = steps[s];
    const bool last = s + 1 == steps.size();
    const bool empty = !node.IsDefined() || node.IsNull();
    const bool is_index =
        step.bracketed ||
        (node.IsSequence() && std::all_of(step.key.begin(), step.key.end(), is_digit));
    const std::string parent = path;
    YAML::Node child;
    if (is_index) {
      if (!empty && !node.IsSequence()) {
        provenance.fail(
            parent, node.Mark(),
            "expected a list (--set " + key_path + " indexes it), got " + node_kind(node));
      }
      std::size_t index = 0;
      const auto result =
          std::from_chars(step.key.data(), step.key.data() + step.key.size(), index);
      const std::size_t size = empty ? 0 : node.size();
      if (result.ec != std::errc() || index > size) {
        throw ScenarioError(kOverrideSource, 0, 0, key_path,
                            "expected an index <= " + std::to_string(size) + " (the list has " +
                                count_of(size, "element") + "; index " + std::to_string(size) +
                                " appends one), got " + step.key);
      }
      path = index_path(parent, index);
      if (index == size) {
        node.push_back(last ? value : YAML::Node());
        provenance.add_override(path);
      } else if (last) {
        node[index] = value;
      }
      child.reset(node[index]);
    } else {
      if (!empty && !node.IsMap()) {
        provenance.fail(
            parent, node.Mark(),
            "expected a map (--set " + key_path + " sets a key inside it), got " + node_kind(node));
      }
      path = join_path(parent, step.key);
      if (last) {
        node[step.key] = value;
      } else if (!node[step.key].IsDefined() || node[step.key].IsNull()) {
        provenance.add_override(path);  // created by the override, so reported as --set
      }
      child.reset(node[step.key]);
    }
    node.reset(child);
  }
  provenance.add_override(path);
}

void check_key_path(const std::string& key_path) { parse_key_path(key_path); }

Override parse_override(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    throw ScenarioError(kOverrideSource, 0, 0, "", "expected key.path=value, got " + quote(text));
  }
  Override result;
  result.key_path = std::string(trim(std::string_view(text).substr(0, equals)));
  if (result.key_path.empty()) {
    throw ScenarioError(kOverrideSource, 0, 0, "",
                        "expected key.path=value with a key path before '=', got " + quote(text));
  }
  check_key_path(result.key_path);  // report a malformed path now, before any file is read
  result.value = text.substr(equals + 1);
  return result;
}

}  // namespace iceplan
