#include "batch/sweep_runs.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "batch/summary_table.hpp"
#include "iceplan/errors.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

constexpr std::size_t kMaxRuns = 100000;
constexpr std::size_t kMaxFolderName = 200;  // file systems allow 255 bytes per name

bool is_folder_safe(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '+' ||
         c == '-';
}

// An override of a run with where it came from (nullptr: the command line).
struct SourcedOverride {
  Override value;
  const SweepLocation* key_where = nullptr;
  const SweepLocation* value_where = nullptr;
};

bool is_path_prefix(std::string_view prefix, std::string_view path) {
  return path.size() > prefix.size() && path.substr(0, prefix.size()) == prefix &&
         (path[prefix.size()] == '.' || path[prefix.size()] == '[');
}

bool related(std::string_view a, std::string_view b) {
  return a == b || is_path_prefix(a, b) || is_path_prefix(b, a);
}

std::vector<Override> plain(const std::vector<SourcedOverride>& overrides) {
  std::vector<Override> out;
  for (const SourcedOverride& o : overrides) out.push_back(o.value);
  return out;
}

std::string describe_overrides(const std::vector<SourcedOverride>& overrides) {
  std::vector<std::string> parts;
  for (const SourcedOverride& o : overrides)
    parts.push_back(o.value.key_path + "=" + o.value.value);
  return join(parts, " ");
}

// Loads with the overrides; a loader error caused by one of them is reported where that
// override was written. `context` (e.g. the run) is added to errors that no override explains.
Scenario load_checked(const Sweep& sweep, const std::string& base_text,
                      const std::vector<SourcedOverride>& overrides, const std::string& context) {
  try {
    return load_scenario_text(base_text, sweep.base, plain(overrides));
  } catch (const ScenarioError& error) {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
      if (!related(it->value.key_path, error.key())) continue;
      if (it->key_where == nullptr) throw;  // the command line's own --set: already right
      // A key the schema lacks, or a value where the override's path needs a map or a list:
      // the key path is wrong, so the sweep's key is where to look.
      const bool at_key = error.kind() == ScenarioError::Kind::kUnknownKey ||
                          is_path_prefix(error.key(), it->value.key_path);
      const SweepLocation& where = at_key ? *it->key_where : *it->value_where;
      std::string message = error.expected();
      if (error.key() != it->value.key_path) message = error.key() + ": " + message;
      fail_at(sweep.file, where, message, error.kind());
    }
    if (context.empty()) throw;
    throw ScenarioError(error.file(), error.line(), error.column(), error.key(),
                        error.expected() + " (" + context + ")", error.kind());
  }
}

std::string weights_flow(const Weights& w) {
  return "{target: " + format_number(w.target) + ", accel: " + format_number(w.accel) +
         ", bank: " + format_number(w.bank) + "}";
}

std::string run_name(const Sweep& sweep, const std::vector<std::string>& labels, int index) {
  std::vector<std::string> parts;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    parts.push_back(sweep.axes[a].name + "=" + folder_safe(labels[a]));
  }
  std::string name = join(parts, "_");
  if (name.empty()) name = "base";
  if (name.size() > kMaxFolderName) {
    std::string number = std::to_string(index);
    name = "run-" + std::string(number.size() < 5 ? 5 - number.size() : 0, '0') + number;
  }
  return name;
}
}  // namespace

std::string folder_safe(std::string_view label) {
  std::string out;
  for (const char c : label) out += is_folder_safe(c) ? c : '-';
  return out;
}

void name_axes(std::vector<Axis>& axes) {
  const auto short_name = [](const std::string& key_path) {
    std::string path = key_path;
    while (!path.empty() && path.back() == ']') path.erase(path.rfind('['));
    const std::size_t dot = path.rfind('.');
    return dot == std::string::npos ? path : path.substr(dot + 1);
  };
  const auto full_name = [](const std::string& key_path) {
    std::string out;
    for (const char c : key_path) {
      if (c == '[')
        out += '.';
      else if (c != ']')
        out += c;
    }
    return out;
  };
  const std::vector<std::string>& fixed = summary_metric_columns();
  for (Axis& axis : axes) {
    const std::string name = short_name(axis.key_path);
    const bool ambiguous =
        std::count_if(axes.begin(), axes.end(),
                      [&](const Axis& other) { return short_name(other.key_path) == name; }) > 1 ||
        std::find(fixed.begin(), fixed.end(), name) != fixed.end();
    axis.name = ambiguous ? full_name(axis.key_path) : name;
  }
}

void fail_at(const std::string& file, const SweepLocation& where, const std::string& message,
             ScenarioError::Kind kind) {
  throw ScenarioError(file, where.line, where.column, where.key, message, kind);
}

// A `uavs` axis's team: the scenario's one UAV (as loaded) launched `size` times from its start,
// named uav-1, uav-2, ..., kept the sweep's separation_m apart.
std::vector<Override> team_overrides(const Sweep& sweep, const Scenario& scenario, int size) {
  const UavState& s = scenario.start;
  const UavBounds& b = scenario.bounds;
  const auto degrees = [](double rad) { return format_number(rad * 180.0 / M_PI); };
  // Built by append: GCC 12's -Wrestrict misfires on chained operator+ (PR 105329).
  std::string uav;
  uav.append("start: {north_m: ").append(format_number(s.north_m));
  uav.append(", east_m: ").append(format_number(s.east_m));
  uav.append(", speed_mps: ").append(format_number(s.speed_mps));
  uav.append(", heading_rad: ").append(format_number(s.heading_rad));
  uav.append("}, bounds: {speed_mps: [").append(format_number(b.speed_min_mps));
  uav.append(", ").append(format_number(b.speed_max_mps));
  uav.append("], accel_mps2: [").append(format_number(b.accel_min_mps2));
  uav.append(", ").append(format_number(b.accel_max_mps2));
  uav.append("], bank_deg: [").append(degrees(b.bank_min_rad));
  uav.append(", ").append(degrees(b.bank_max_rad)).append("]}");
  std::string team = "[";
  for (int i = 1; i <= size; ++i) {
    team.append(i > 1 ? ", " : "").append("{name: uav-").append(std::to_string(i));
    team.append(", ").append(uav).append("}");
  }
  team.append("]");
  return {{"uav", "null"}, {"uavs", team}, {"separation_m", format_number(sweep.separation_m)}};
}

std::vector<SweepRun> expand_sweep(const Sweep& sweep, const std::vector<Override>& extra) {
  // Read once: every run is the same file under other overrides (up to kMaxRuns of them).
  const std::string base_text = read_scenario_file(sweep.base);
  // The base with what every run shares: its errors are the base file's or the set:'s own.
  std::vector<SourcedOverride> shared;
  for (const SweepSetting& setting : sweep.settings) {
    shared.push_back({setting.value, &setting.where, &setting.where});
  }
  std::vector<SourcedOverride> command_line;
  for (const Override& o : extra) command_line.push_back({o, nullptr, nullptr});
  {
    std::vector<SourcedOverride> all = shared;
    all.insert(all.end(), command_line.begin(), command_line.end());
    load_checked(sweep, base_text, all, "");
  }

  std::size_t total = 1;
  for (const Axis& axis : sweep.axes) {
    total *= axis.values.size();
    if (total > kMaxRuns) {
      fail_at(sweep.file, axis.where,
              "expected at most " + std::to_string(kMaxRuns) +
                  " runs in a sweep (the product of the axis sizes)");
    }
  }

  std::vector<SweepRun> runs;
  std::vector<std::size_t> digit(sweep.axes.size(), 0);  // odometer, last axis fastest
  std::map<std::string, int> names;
  for (std::size_t r = 0; r < total; ++r) {
    SweepRun run;
    run.index = static_cast<int>(r);
    std::vector<SourcedOverride> axis_overrides;
    const AxisValue* kind_value = nullptr;
    const AxisValue* team_value = nullptr;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      const Axis& axis = sweep.axes[a];
      const AxisValue& value = axis.values[digit[a]];
      run.labels.push_back(value.label);
      if (axis.is_objective_kind()) kind_value = &value;
      if (axis.is_team_size()) team_value = &value;
      for (const Override& o : value.overrides) {
        axis_overrides.push_back({o, &axis.where, &value.where});
      }
    }
    run.name = run_name(sweep, run.labels, run.index);

    std::vector<SourcedOverride> overrides = shared;
    overrides.insert(overrides.end(), axis_overrides.begin(), axis_overrides.end());
    overrides.insert(overrides.end(), command_line.begin(), command_line.end());
    const std::string context =
        "run " + std::to_string(r) + " " + run.name + ": --set " + describe_overrides(overrides);
    Scenario scenario = load_checked(sweep, base_text, overrides, context);
    if (kind_value != nullptr && !kind_value->gives_weights) {
      // The kind's weights from the table, before the axes so that a weights axis still wins.
      const Weights weights = scenario.objective.weights_by_kind.at(scenario.objective.kind);
      const SourcedOverride derived{
          {"objective.weights", weights_flow(weights)}, &kind_value->where, &kind_value->where};
      overrides.insert(overrides.begin() + static_cast<std::ptrdiff_t>(shared.size()), derived);
      scenario = load_checked(sweep, base_text, overrides, context);
    }
    if (team_value != nullptr && team_value->team_size > 1) {
      // After the axes (the team is the UAV they made), before the command line's own --set.
      auto at = overrides.end() - static_cast<std::ptrdiff_t>(command_line.size());
      for (const Override& o : team_overrides(sweep, scenario, team_value->team_size)) {
        at = overrides.insert(at, SourcedOverride{o, &team_value->where, &team_value->where}) + 1;
      }
      scenario = load_checked(sweep, base_text, overrides, context);
    }

    run.overrides = plain(overrides);
    run.kind = scenario.objective.kind;
    run.weights = scenario.objective.weights;
    run.hessian = scenario.solver.hessian;
    run.segments = scenario.horizon.segments;
    run.segment_length_s = scenario.horizon.segment_length_s;
    for (const Target& target : scenario.targets) run.target_names.push_back(target.name);
    for (const Zone& zone : scenario.zones) run.zone_names.push_back(zone.name);
    run.has_vessel = scenario.vessel.has_value();
    if (const auto [it, inserted] = names.emplace(run.name, run.index); !inserted) {
      throw ScenarioError(sweep.file, 0, 0, "axes",
                          "expected distinct run folder names, got " + quote(run.name) +
                              " for runs " + std::to_string(it->second) + " and " +
                              std::to_string(run.index));
    }
    runs.push_back(std::move(run));

    for (std::size_t a = sweep.axes.size(); a-- > 0;) {
      if (++digit[a] < sweep.axes[a].values.size()) break;
      digit[a] = 0;
    }
  }
  return runs;
}

}  // namespace iceplan
