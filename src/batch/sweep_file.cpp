// Where a sweep comes from: a sweep file (its format: iceplan/batch.hpp), read with the
// scenario's typed YAML reader for its structure only, or the --objectives form. Every value of
// an axis or of `set:` is checked later by the scenario loader itself (expand_sweep), which is
// why they are kept as --set text here.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "batch/sweep_runs.hpp"
#include "iceplan/batch.hpp"
#include "iceplan/errors.hpp"
#include "scenario/schema.hpp"
#include "scenario/yaml_reader.hpp"
#include "spelling.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

constexpr const char* kObjectiveKindPath = "objective.kind";
constexpr std::array<std::string_view, 7> kSweepKeys = {
    "base", "output", "set", "axes", "overflight_radius_m", "sort", "separation_m"};
constexpr std::array<std::string_view, 4> kKindEntryKeys = {"kind", "weights", "exponential_k",
                                                            "label"};
constexpr const char* kKeyPathsToValues = "a map of scenario key paths to values";

SweepLocation location(const std::string& key, const YAML::Mark& mark) {
  const FilePosition position = position_of(mark);
  return {key, position.line, position.column};
}

// Where the value itself was written.
SweepLocation value_location(const Value& value) { return location(value.path(), value.mark()); }

// Where its key was written: a key path given as an axis or in `set:` is reported there.
SweepLocation key_location(const Value& value) { return location(value.path(), value.key_mark()); }

// Characters YAML reads as written in a plain scalar, wherever they stand.
bool is_plain_yaml(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '+' ||
         c == '-';
}

// YAML flow text that reads back as the same value (for --set).
std::string to_flow(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    const bool plain = node.Tag() == "?" && !text.empty() && text != "-" &&
                       std::all_of(text.begin(), text.end(), is_plain_yaml);
    if (plain) return text;
    std::string out = "\"";
    for (const char c : text) {
      switch (c) {
        case '"':
          out += "\\\"";
          break;
        case '\\':
          out += "\\\\";
          break;
        case '\n':
          out += "\\n";
          break;
        case '\t':
          out += "\\t";
          break;
        default:
          out += c;
      }
    }
    return out + "\"";
  }
  std::vector<std::string> items;
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) items.push_back(to_flow(item));
    return "[" + join(items, ", ") + "]";
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    items.push_back(to_flow(it->first) + ": " + to_flow(it->second));
  }
  return "{" + join(items, ", ") + "}";
}

// The syntax of a key path, as --set would check it, reported where the sweep names the path.
void check_key_path_at(const Value& value, const std::string& key_path) {
  try {
    check_key_path(key_path);
  } catch (const ScenarioError& error) {
    value.fail_at_key(error.expected());
  }
}

// One value of a list axis: a scalar, or for objective.kind also an entry map.
AxisValue read_list_value(const Axis& axis, const Value& item) {
  AxisValue value;
  value.where = value_location(item);
  const YAML::Node& node = item.node();
  if (axis.is_team_size()) {
    // A count, not a list of UAVs: each run's team is made from the base's UAV (sweep_runs.cpp).
    const double count = item.number(closed(1.0, static_cast<double>(kMaxTeamUavs)));
    if (count != std::floor(count)) {
      item.fail("expected a whole number of UAVs (1 to " + std::to_string(kMaxTeamUavs) +
                "), got " + item.got());
    }
    value.team_size = static_cast<int>(count);
    value.label = std::to_string(value.team_size);
    return value;
  }
  if (node.IsScalar() || node.IsNull()) {
    value.label = node.IsNull() ? "null" : node.Scalar();
    value.overrides.push_back({axis.key_path, to_flow(node)});
    return value;
  }
  if (!axis.is_objective_kind() || !node.IsMap()) {
    item.fail("expected a single value, got " + item.got() +
              (axis.is_objective_kind() ? " (an objective entry is a kind or a map with keys "
                                          "kind, weights, exponential_k, label)"
                                        : "; list- or map-valued alternatives need names: write "
                                          "the axis as a map {name: value, ...}"));
  }
  const Map entry = item.map(kKindEntryKeys);
  std::optional<std::string> label;
  for (const auto& [name, field] : entry.entries()) {
    if (name == "label") {
      label = field.text("a label");
    } else if (name == "weights") {
      value.gives_weights = true;
      value.overrides.push_back({"objective.weights", to_flow(field.node())});
    } else if (name != "kind") {
      value.overrides.push_back({"objective." + name, to_flow(field.node())});
    }
  }
  const Value kind = entry["kind"];
  if (!kind.present()) item.fail("expected a key 'kind' in the objective entry");
  const std::string kind_text = kind.text("an objective kind");
  value.overrides.insert(value.overrides.begin(),
                         Override{kObjectiveKindPath, to_flow(kind.node())});
  value.label = label.value_or(kind_text);
  return value;
}

Axis read_axis(const std::string& key_path, const Value& values) {
  Axis axis;
  axis.key_path = key_path;
  axis.where = key_location(values);
  check_key_path_at(values, key_path);
  const std::string what =
      axis.is_objective_kind()
          ? "a non-empty list of objective kinds"
          : "a non-empty list of values or a non-empty map of named alternatives";
  const YAML::Node& node = values.node();
  if (node.IsSequence() && node.size() > 0) {
    for (const Value& item : values.list(what)) axis.values.push_back(read_list_value(axis, item));
  } else if (node.IsMap() && node.size() > 0 && !axis.is_objective_kind() && !axis.is_team_size()) {
    const Map alternatives = values.free_map(what);
    for (const auto& [name, alternative] : alternatives.entries()) {
      AxisValue value;
      value.label = name;
      value.where = key_location(alternative);
      value.overrides.push_back({key_path, to_flow(alternative.node())});
      axis.values.push_back(std::move(value));
    }
  } else {
    values.fail_at_key("expected " + what + ", got " + values.got());
  }
  // Labels name folders: after sanitizing, they must differ.
  std::map<std::string, std::string> seen;
  for (const AxisValue& value : axis.values) {
    const auto [it, inserted] = seen.emplace(folder_safe(value.label), value.label);
    if (!inserted) {
      fail_at(values.provenance().file(), value.where,
              "expected distinct values (they name the run folders), got " + quote(value.label) +
                  " after " + quote(it->second) +
                  (axis.is_objective_kind() ? "; give one entry a label:" : ""));
    }
  }
  return axis;
}

}  // namespace

bool is_sweep_file(const std::string& path) {
  // Unreadable or broken files are not sweeps: the scenario loader then says what is wrong.
  try {
    const YAML::Node root = parse_document(read_input_file(path), path);
    return root.IsMap() && (root["base"].IsDefined() || root["axes"].IsDefined());
  } catch (const ScenarioError&) {
    return false;
  } catch (const YAML::Exception&) {
    return false;
  }
}

Sweep load_sweep(const std::string& path) {
  const Provenance provenance(path);
  const Value root(provenance, parse_document(read_input_file(path), path), "", YAML::Mark());
  const Map top = root.map(kSweepKeys);
  Sweep sweep;
  sweep.file = path;

  const Value base = top["base"];
  if (!base.present()) base.fail_expected("a base scenario");
  const fs::path base_path(base.text("a scenario file path"));
  const fs::path resolved = base_path.is_absolute()
                                ? base_path
                                : (fs::path(path).parent_path() / base_path).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    base.fail("expected a scenario file (relative to the sweep file), got " +
              quote(base_path.string()) + ": " + quote(resolved.string()) + " does not exist");
  }
  sweep.base = resolved.string();
  sweep.output_dir = top["output"].text_or("", "an output directory path");
  sweep.sort_metric = top["sort"].text_or("", "a summary column name");
  sweep.overflight_radius_m =
      top["overflight_radius_m"].number_or(sweep.overflight_radius_m, kPositive);
  sweep.separation_m = top["separation_m"].number_or(sweep.separation_m, closed(0.0, 1000.0));

  const Map settings = top["set"].free_map(kKeyPathsToValues);
  for (const auto& [key_path, value] : settings.entries()) {
    SweepSetting setting;
    setting.where = key_location(value);
    check_key_path_at(value, key_path);
    setting.value = {key_path, to_flow(value.node())};
    sweep.settings.push_back(std::move(setting));
  }

  const Value axes = top["axes"];
  if (!axes.present()) axes.fail_expected("axes");
  const Map axis_map = axes.free_map(kKeyPathsToValues);
  if (axis_map.entries().empty()) axes.fail("expected at least one axis, got " + axes.got());
  for (const auto& [key_path, values] : axis_map.entries()) {
    sweep.axes.push_back(read_axis(key_path, values));
  }
  name_axes(sweep.axes);
  return sweep;
}

std::vector<ObjectiveKind> parse_objective_kinds(const std::string& text) {
  const std::span<const Spelling<ObjectiveKind>> table = objective_kind_spellings();
  std::vector<ObjectiveKind> kinds;
  if (text == "all") {
    for (const Spelling<ObjectiveKind>& kind : table) kinds.push_back(kind.value);
    return kinds;
  }
  std::stringstream words(text);
  std::string word;
  while (std::getline(words, word, ',')) {
    const std::optional<ObjectiveKind> kind = value_of(table, word);
    if (!kind || std::find(kinds.begin(), kinds.end(), *kind) != kinds.end()) {
      throw ScenarioError("--objectives", 0, 0, "",
                          "expected all or distinct kinds from " + join(spellings(table), ", ") +
                              " separated by commas, got " + quote(text));
    }
    kinds.push_back(*kind);
  }
  if (kinds.empty()) {
    throw ScenarioError("--objectives", 0, 0, "", "expected all or a list of kinds, got ''");
  }
  return kinds;
}

void set_objective_axis(Sweep& sweep, const std::vector<ObjectiveKind>& kinds) {
  std::erase_if(sweep.axes, [](const Axis& axis) { return axis.is_objective_kind(); });
  Axis axis;
  axis.key_path = kObjectiveKindPath;
  axis.where = {"--objectives", 0, 0};
  for (const ObjectiveKind kind : kinds) {
    AxisValue value;
    value.label = to_string(kind);
    value.overrides.push_back({kObjectiveKindPath, to_string(kind)});
    value.where = axis.where;
    axis.values.push_back(std::move(value));
  }
  sweep.axes.insert(sweep.axes.begin(), std::move(axis));
  name_axes(sweep.axes);
}

Sweep objectives_sweep(const std::string& scenario_path, const std::vector<ObjectiveKind>& kinds) {
  Sweep sweep;
  sweep.file = scenario_path;
  sweep.base = scenario_path;
  set_objective_axis(sweep, kinds);
  return sweep;
}

}  // namespace iceplan
