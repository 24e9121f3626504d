// Sweeps, their runs, and the one summary table of a batch. The sweep file is read here for its
// structure only; every value is checked by the scenario loader itself, by loading the base
// scenario with each run's overrides before anything runs, and a loader error is mapped back
// to the sweep file's line and key. Runs are child processes (process_pool.hpp); the summary is
// built from what they leave on disk (run.json by the batch, summary.json by iceplan solve), so
// a batch, a shard and a merge of shards all build it the same way.
#include "iceplan/batch.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "batch/process_pool.hpp"
#include "batch/summary_table.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/exit_codes.hpp"
#include "iceplan/writers.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kObjectiveKindPath = "objective.kind";
constexpr std::size_t kMaxRuns = 100000;
constexpr std::size_t kMaxFolderName = 200;  // file systems allow 255 bytes per name
constexpr std::size_t kStderrTailBytes = 2000;
constexpr const char* kManifestFile = "batch.json";
constexpr const char* kSummaryCsvFile = "summary.csv";
constexpr const char* kSummaryMdFile = "summary.md";
constexpr const char* kRunRecordFile = "run.json";

constexpr std::array<std::string_view, 6> kSweepKeys = {
    "base", "output", "set", "axes", "overflight_radius_m", "sort"};
constexpr std::array<std::string_view, 4> kKindEntryKeys = {"kind", "weights", "exponential_k",
                                                            "label"};

// ---------------------------------------------------------------------------------------------
// Text.

bool is_plain_safe(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '+' ||
         c == '-';
}

// A folder-name-safe version of a label.
std::string sanitize(std::string_view label) {
  std::string out;
  for (const char c : label) out += is_plain_safe(c) ? c : '-';
  return out;
}

// ---------------------------------------------------------------------------------------------
// YAML of the sweep file.

SweepLocation location(const std::string& key, const YAML::Mark& mark) {
  return {key, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return node.size() == 0 ? "an empty map" : "a map";
  if (node.IsSequence()) return node.size() == 0 ? "an empty list" : "a list";
  return quote(node.Scalar());
}

// YAML flow text that reads back as the same value (for --set).
std::string to_flow(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    const bool plain = node.Tag() == "?" && !text.empty() && text != "-" &&
                       std::all_of(text.begin(), text.end(), is_plain_safe);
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

class SweepReader {
 public:
  explicit SweepReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const SweepLocation& where, const std::string& message) const {
    throw ScenarioError(file_, where.line, where.column, where.key, message);
  }
  [[noreturn]] void fail(const std::string& key, const YAML::Node& node,
                         const std::string& message) const {
    fail(location(key, node.Mark()), message);
  }

  // The entries of a map, its keys plain scalars and none twice.
  std::vector<std::pair<std::string, std::pair<YAML::Node, YAML::Node>>> entries(
      const std::string& key, const YAML::Node& map, const std::string& what) const {
    if (!map.IsMap()) fail(key, map, "expected " + what + ", got " + describe(map));
    std::vector<std::pair<std::string, std::pair<YAML::Node, YAML::Node>>> out;
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string path = key.empty() ? "" : key + ".";
      if (!it->first.IsScalar()) fail(key, it->first, "expected plain keys in " + what);
      const std::string name = it->first.Scalar();
      if (!seen.insert(name).second) {
        fail(path + name, it->first, "expected each key at most once, got it again");
      }
      out.push_back({name, {it->first, it->second}});
    }
    return out;
  }

  std::string text(const std::string& key, const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar() || node.Scalar().empty()) {
      fail(key, node, "expected " + what + ", got " + describe(node));
    }
    return node.Scalar();
  }

  // Syntax of a key path, as --set would check it.
  void check_key_path(const std::string& key, const std::string& key_path,
                      const YAML::Node& at) const {
    try {
      iceplan::check_key_path(key_path);
    } catch (const ScenarioError& error) {
      fail(key, at, error.expected());
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// One value of a list axis: a scalar, or for objective.kind also an entry map.
AxisValue read_list_value(const SweepReader& reader, const Axis& axis, const YAML::Node& node,
                          std::size_t index) {
  AxisValue value;
  const std::string key = "axes." + axis.key_path + "[" + std::to_string(index) + "]";
  value.where = location(key, node.Mark());
  if (node.IsScalar() || node.IsNull()) {
    value.label = node.IsNull() ? "null" : node.Scalar();
    value.overrides.push_back({axis.key_path, to_flow(node)});
    return value;
  }
  if (!axis.is_objective_kind() || !node.IsMap()) {
    reader.fail(value.where, std::string("expected a single value, got ") + describe(node) +
                                 (axis.is_objective_kind()
                                      ? " (an objective entry is a kind or a map with keys "
                                        "kind, weights, exponential_k, label)"
                                      : "; list- or map-valued alternatives need names: write "
                                        "the axis as a map {name: value, ...}"));
  }
  std::optional<std::string> label;
  YAML::Node kind;
  for (const auto& [name, key_and_value] : reader.entries(key, node, "an objective entry")) {
    const auto& [key_node, entry] = key_and_value;
    const std::string entry_key = key + "." + name;
    if (std::find(kKindEntryKeys.begin(), kKindEntryKeys.end(), name) == kKindEntryKeys.end()) {
      reader.fail(entry_key, key_node,
                  "unknown key, expected one of: " + join(kKindEntryKeys, ", "));
    }
    if (name == "kind") {
      kind = entry;
    } else if (name == "label") {
      label = reader.text(entry_key, entry, "a label");
    } else if (name == "weights") {
      value.gives_weights = true;
      value.overrides.push_back({"objective.weights", to_flow(entry)});
    } else {
      value.overrides.push_back({"objective." + name, to_flow(entry)});
    }
  }
  if (!kind.IsDefined()) reader.fail(value.where, "expected a key 'kind' in the objective entry");
  const std::string kind_text = reader.text(key + ".kind", kind, "an objective kind");
  value.overrides.insert(value.overrides.begin(), Override{kObjectiveKindPath, to_flow(kind)});
  value.label = label.value_or(kind_text);
  return value;
}

Axis read_axis(const SweepReader& reader, const std::string& key_path, const YAML::Node& key_node,
               const YAML::Node& node) {
  Axis axis;
  axis.key_path = key_path;
  axis.where = location("axes." + key_path, key_node.Mark());
  reader.check_key_path(axis.where.key, key_path, key_node);
  const std::string what =
      axis.is_objective_kind()
          ? "a non-empty list of objective kinds"
          : "a non-empty list of values or a non-empty map of named alternatives";
  if (node.IsSequence() && node.size() > 0) {
    std::size_t index = 0;
    for (const YAML::Node& item : node)
      axis.values.push_back(read_list_value(reader, axis, item, index++));
  } else if (node.IsMap() && node.size() > 0 && !axis.is_objective_kind()) {
    for (const auto& [name, key_and_value] : reader.entries(axis.where.key, node, what)) {
      AxisValue value;
      value.label = name;
      value.where = location(axis.where.key + "." + name, key_and_value.first.Mark());
      value.overrides.push_back({key_path, to_flow(key_and_value.second)});
      axis.values.push_back(std::move(value));
    }
  } else {
    reader.fail(axis.where, "expected " + what + ", got " + describe(node));
  }
  // Labels name folders: after sanitizing, they must differ.
  std::map<std::string, std::string> seen;
  for (const AxisValue& value : axis.values) {
    const auto [it, inserted] = seen.emplace(sanitize(value.label), value.label);
    if (!inserted) {
      reader.fail(value.where, "expected distinct values (they name the run folders), got " +
                                   quote(value.label) + " after " + quote(it->second) +
                                   (axis.is_objective_kind() ? "; give one entry a label:" : ""));
    }
  }
  return axis;
}

// The last step of a key path: "horizon.segments" -> "segments", "targets[0].north_m" ->
// "north_m"; the full path (brackets as dots) when that is ambiguous.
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

// ---------------------------------------------------------------------------------------------
// Expansion and validation.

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
      const bool at_key = error.expected().rfind("unknown key", 0) == 0 ||
                          is_path_prefix(error.key(), it->value.key_path);
      const SweepLocation& where = at_key ? *it->key_where : *it->value_where;
      std::string message = error.expected();
      if (error.key() != it->value.key_path) message = error.key() + ": " + message;
      throw ScenarioError(sweep.file, where.line, where.column, where.key, message);
    }
    if (context.empty()) throw;
    throw ScenarioError(error.file(), error.line(), error.column(), error.key(),
                        error.expected() + " (" + context + ")");
  }
}

std::string weights_flow(const Weights& w) {
  return "{target: " + format_number(w.target) + ", accel: " + format_number(w.accel) +
         ", bank: " + format_number(w.bank) + "}";
}

std::string run_name(const Sweep& sweep, const std::vector<std::string>& labels, int index) {
  std::vector<std::string> parts;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    parts.push_back(sweep.axes[a].name + "=" + sanitize(labels[a]));
  }
  std::string name = join(parts, "_");
  if (name.empty()) name = "base";
  if (name.size() > kMaxFolderName) {
    std::string number = std::to_string(index);
    name = "run-" + std::string(number.size() < 5 ? 5 - number.size() : 0, '0') + number;
  }
  return name;
}

// ---------------------------------------------------------------------------------------------
// Records on disk.

json run_static_json(const SweepRun& run, const Sweep& sweep, const std::string& run_dir) {
  return {
      {"index", run.index},
      {"name", run.name},
      {"labels", run.labels},
      {"arguments", solve_arguments(sweep, run, run_dir)},
      {"objective", to_string(run.kind)},
      {"weights",
       {{"target", run.weights.target}, {"accel", run.weights.accel}, {"bank", run.weights.bank}}},
      {"hessian", to_string(run.hessian)},
      {"segments", run.segments},
      {"segment_length_s", run.segment_length_s},
      {"targets", run.target_names}};
}

std::optional<json> read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

RunOutcome classify(const RunRecord& record, const std::optional<json>& summary,
                    bool stop_requested) {
  if (record.start_error == kInterruptedStartError) return RunOutcome::kInterrupted;
  if (!record.start_error.empty()) return RunOutcome::kError;
  // The pool's SIGTERM (or the terminal's SIGINT) after a stop request is not a crash.
  if (stop_requested && (record.signal == SIGTERM || record.signal == SIGINT)) {
    return RunOutcome::kInterrupted;
  }
  if (record.signal != 0) return RunOutcome::kCrashed;
  const bool has_summary = summary && summary->is_object() && summary->contains("status");
  const bool solved = has_summary && summary->value("solved", false);
  if (record.exit_code == kExitSolved && solved) return RunOutcome::kSolved;
  if (record.exit_code == kExitSolverFailed && has_summary) return RunOutcome::kFailed;
  return RunOutcome::kError;
}

json manifest_json(const Sweep& sweep, const std::vector<SweepRun>& runs, const Shard& shard,
                   const std::string& sort_metric) {
  json axes = json::array();
  for (const Axis& axis : sweep.axes) {
    json labels = json::array();
    for (const AxisValue& value : axis.values) labels.push_back(value.label);
    axes.push_back({{"key_path", axis.key_path}, {"name", axis.name}, {"labels", labels}});
  }
  // With each run's overrides, so that shards run with another `set:` or --set do not merge.
  json run_list = json::array();
  for (const SweepRun& run : runs) {
    json overrides = json::array();
    for (const Override& o : run.overrides) overrides.push_back(o.key_path + "=" + o.value);
    run_list.push_back({{"index", run.index}, {"name", run.name}, {"set", overrides}});
  }
  return {{"iceplan_version", ICEPLAN_VERSION},
          {"sweep", sweep.file},
          {"base", sweep.base},
          {"overflight_radius_m", sweep.overflight_radius_m},
          {"sort", sort_metric},
          {"axes", axes},
          {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"runs", run_list}};
}

// ---------------------------------------------------------------------------------------------
// The table.

const std::vector<std::string>& head_columns() {
  static const std::vector<std::string> columns = {"run", "run_dir"};
  return columns;
}

const std::vector<std::string>& target_metrics() {
  static const std::vector<std::string> metrics = {"min_distance_m", "min_distance_t_s",
                                                   "overflights", "uncertainty_integral_s",
                                                   "uncertainty_final"};
  return metrics;
}

const std::set<std::string>& timing_columns() {
  static const std::set<std::string> columns = {"solve_wall_ms", "run_wall_ms", "overhead_ms"};
  return columns;
}

struct LoadedRun {
  json record;  // run.json
  std::optional<json> summary;
};

bool is_solved(const LoadedRun& run) {
  return run.record.value("outcome", std::string()) == to_string(RunOutcome::kSolved);
}

std::size_t count_solved(const std::vector<LoadedRun>& runs) {
  return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), is_solved));
}

// obj[key] without inserting or asserting: null when obj is not an object or lacks the key.
const json& field(const json& obj, const char* key) {
  static const json null_value;
  if (!obj.is_object()) return null_value;
  const auto it = obj.find(key);
  return it == obj.end() ? null_value : *it;
}

std::string cell(const json& value) {
  if (value.is_null()) return "";
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  if (value.is_number_unsigned()) return std::to_string(value.get<unsigned long long>());
  if (value.is_number()) return format_number(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

std::optional<double> number_of(const json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return std::nullopt;
  return object[key].get<double>();
}

std::string number_cell(std::optional<double> value) { return value ? format_number(*value) : ""; }

// Wall times to the microsecond: finer digits are noise.
std::string milliseconds_cell(double ms) { return format_number(std::round(ms * 1000.0) / 1000.0); }

std::vector<std::string> table_columns(const std::vector<std::string>& axis_names,
                                       const std::vector<const json*>& records) {
  std::vector<std::string> columns = head_columns();
  columns.insert(columns.end(), axis_names.begin(), axis_names.end());
  const std::vector<std::string>& metrics = summary_metric_columns();
  columns.insert(columns.end(), metrics.begin() + 2, metrics.end());  // after run, run_dir
  std::vector<std::string> targets;
  for (const json* record : records) {
    for (const json& name : record->value("targets", json::array())) {
      const std::string text = name.get<std::string>();
      if (std::find(targets.begin(), targets.end(), text) == targets.end()) targets.push_back(text);
    }
  }
  for (const std::string& target : targets) {
    for (const std::string& metric : target_metrics()) columns.push_back(target + "/" + metric);
  }
  return columns;
}

std::map<std::string, std::string> row_cells(const LoadedRun& run) {
  std::map<std::string, std::string> cells;
  const json& r = run.record;
  cells["run"] = cell(field(r, "index"));
  cells["run_dir"] = cell(field(r, "name"));
  cells["objective"] = cell(field(r, "objective"));
  cells["weight_target"] = cell(field(field(r, "weights"), "target"));
  cells["weight_accel"] = cell(field(field(r, "weights"), "accel"));
  cells["weight_bank"] = cell(field(field(r, "weights"), "bank"));
  cells["hessian"] = cell(field(r, "hessian"));
  cells["horizon_segments"] = cell(field(r, "segments"));
  cells["horizon_segment_length_s"] = cell(field(r, "segment_length_s"));
  cells["num_targets"] = std::to_string(r.value("targets", json::array()).size());
  cells["outcome"] = cell(field(r, "outcome"));
  const int signal = r.value("signal", 0);
  const bool started = r.value("start_error", std::string()).empty();
  cells["exit_code"] = signal == 0 && started ? cell(field(r, "exit_code")) : "";
  cells["signal"] = signal != 0 ? signal_name(signal) : "";
  const std::optional<double> run_ms = number_of(r, "wall_ms");
  cells["run_wall_ms"] = run_ms ? milliseconds_cell(*run_ms) : "";
  if (!run.summary) return cells;

  const json& s = *run.summary;
  cells["status"] = cell(s.value("status", json()));
  cells["iterations"] = cell(s.value("iterations", json()));
  cells["objective_value"] = cell(s.value("objective_value", json()));
  cells["max_constraint_violation"] = cell(s.value("max_constraint_violation", json()));
  const std::optional<double> solve_s = number_of(s, "wall_time_s");
  if (solve_s) cells["solve_wall_ms"] = milliseconds_cell(*solve_s * 1000.0);
  if (solve_s && run_ms) cells["overhead_ms"] = milliseconds_cell(*run_ms - *solve_s * 1000.0);
  for (const char* key : {"rk4_max_position_deviation_m", "accel_effort_m2ps4", "bank_effort_rad2",
                          "path_length_m", "overflight_radius_m"}) {
    cells[key] = cell(s.value(key, json()));
  }
  const json targets = s.value("targets", json::array());
  int overflown = 0;
  long long overflights = 0;
  double worst = -1.0;
  double distance_sum = 0.0;
  double integral_sum = 0.0;
  double final_sum = 0.0;
  bool distances = !targets.empty();
  bool uncertainties = !targets.empty();
  for (const json& t : targets) {
    const std::string name = t.value("name", std::string());
    const std::optional<double> distance = number_of(t, "min_distance_m");
    const std::optional<double> integral = number_of(t, "uncertainty_integral");
    const std::optional<double> final_value = number_of(t, "uncertainty_final");
    const int passes = t.value("overflights", 0);
    cells[name + "/min_distance_m"] = number_cell(distance);
    cells[name + "/min_distance_t_s"] = number_cell(number_of(t, "min_distance_t_s"));
    cells[name + "/overflights"] = std::to_string(passes);
    cells[name + "/uncertainty_integral_s"] = number_cell(integral);
    cells[name + "/uncertainty_final"] = number_cell(final_value);
    overflights += passes;
    if (passes > 0) ++overflown;
    if (distance) {
      worst = std::max(worst, *distance);
      distance_sum += *distance;
    } else {
      distances = false;
    }
    if (integral && final_value) {
      integral_sum += *integral;
      final_sum += *final_value;
    } else {
      uncertainties = false;
    }
  }
  cells["targets_overflown"] = std::to_string(overflown);
  cells["overflights_total"] = std::to_string(overflights);
  if (distances) {
    cells["min_distance_worst_m"] = format_number(worst);
    cells["min_distance_mean_m"] =
        format_number(distance_sum / static_cast<double>(targets.size()));
  }
  if (uncertainties) {
    cells["uncertainty_integral_total_s"] = format_number(integral_sum);
    cells["uncertainty_final_total"] = format_number(final_sum);
  }
  return cells;
}

SummaryTable build_table(const std::vector<std::string>& axis_names,
                         const std::vector<LoadedRun>& runs) {
  std::vector<const json*> records;
  for (const LoadedRun& run : runs) records.push_back(&run.record);
  SummaryTable table;
  table.columns = table_columns(axis_names, records);
  for (const LoadedRun& run : runs) {
    std::map<std::string, std::string> cells = row_cells(run);
    const json labels = run.record.value("labels", json::array());
    for (std::size_t a = 0; a < axis_names.size() && a < labels.size(); ++a) {
      cells[axis_names[a]] = cell(labels[a]);
    }
    std::vector<std::string> row;
    for (const std::string& column : table.columns) {
      const auto it = cells.find(column);
      row.push_back(it == cells.end() ? "" : it->second);
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

// `metric` or `metric:asc` ascending; `metric:desc` or `-metric` descending.
struct SortKey {
  std::string column;
  bool descending = false;
};

SortKey parse_sort(const std::string& text) {
  SortKey key;
  key.column = text.empty() ? "run" : text;
  for (const std::string suffix : {":desc", ":asc"}) {
    if (key.column.size() > suffix.size() &&
        key.column.compare(key.column.size() - suffix.size(), suffix.size(), suffix) == 0) {
      key.descending = suffix == ":desc";
      key.column.erase(key.column.size() - suffix.size());
      return key;
    }
  }
  if (key.column.size() > 1 && key.column[0] == '-') {
    key.descending = true;
    key.column.erase(0, 1);
  }
  return key;
}

void check_sort(const std::string& sort_metric, const std::vector<std::string>& columns) {
  const SortKey key = parse_sort(sort_metric);
  if (std::find(columns.begin(), columns.end(), key.column) == columns.end()) {
    throw InputError("--sort " + quote(sort_metric) +
                     ": no such column; expected one of: " + join(columns, ", "));
  }
}

std::vector<std::size_t> sorted_rows(const SummaryTable& table, const SortKey& key) {
  std::vector<std::size_t> order(table.rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::optional<std::size_t> column = table.column(key.column);
  if (!column) return order;
  const auto less = [&](std::size_t a, std::size_t b) {
    const std::string& x = table.rows[a][*column];
    const std::string& y = table.rows[b][*column];
    if (x.empty() != y.empty()) return y.empty();  // empty cells last, either direction
    if (x.empty()) return false;
    const std::optional<double> nx = parse_number(x);
    const std::optional<double> ny = parse_number(y);
    if (nx && ny) return key.descending ? *nx > *ny : *nx < *ny;
    return key.descending ? x > y : x < y;
  };
  std::stable_sort(order.begin(), order.end(), less);
  return order;
}

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::vector<std::string> axis_names_of(const json& manifest) {
  std::vector<std::string> names;
  for (const json& axis : manifest.value("axes", json::array())) {
    names.push_back(axis.value("name", std::string()));
  }
  return names;
}

// A measured value to six significant digits, for the eye (summary.csv has it exactly).
std::string rounded(const std::string& text) {
  if (text.find_first_of(".eE") == std::string::npos) return text;  // integers and words
  const std::optional<double> value = parse_number(text);
  if (!value || !std::isfinite(*value)) return text;
  return fmt::format("{:.6g}", *value);
}

std::string to_markdown(const SummaryTable& table, const json& manifest,
                        const std::vector<LoadedRun>& runs, const std::string& sort_metric) {
  const SortKey key = parse_sort(sort_metric);
  // Axis labels name the run folders: as written. Everything after them is rounded.
  std::vector<bool> round(table.columns.size(), false);
  const std::vector<std::string> axes = axis_names_of(manifest);
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const std::string& name = table.columns[c];
    round[c] =
        std::find(head_columns().begin(), head_columns().end(), name) == head_columns().end() &&
        std::find(axes.begin(), axes.end(), name) == axes.end();
  }
  std::ostringstream md;
  const std::size_t solved = count_solved(runs);
  md << "# iceplan batch: " << manifest.value("sweep", std::string()) << "\n\n";
  md << "Base scenario `" << manifest.value("base", std::string()) << "`; " << runs.size()
     << " runs, " << solved << " solved, " << runs.size() - solved << " not; sorted by `"
     << key.column << "`" << (key.descending ? " (descending)" : "") << ". Overflights within "
     << format_number(manifest.value("overflight_radius_m", 0.0))
     << " m. Numbers to 6 significant digits (summary.csv has them exactly); columns: "
        "docs/outputs.md, \"iceplan batch\".\n\n";
  md << "| " << join(table.columns, " | ") << " |\n|";
  for (std::size_t c = 0; c < table.columns.size(); ++c) md << "---|";
  md << "\n";
  for (const std::size_t r : sorted_rows(table, key)) {
    std::vector<std::string> cells;
    for (std::size_t c = 0; c < table.rows[r].size(); ++c) {
      const std::string& text = table.rows[r][c];
      cells.push_back(markdown_cell(round[c] ? rounded(text) : text));
    }
    md << "| " << join(cells, " | ") << " |\n";
  }
  bool heading = false;
  for (const LoadedRun& run : runs) {
    const json& r = run.record;
    if (is_solved(run)) continue;
    if (!heading) md << "\n## Runs that did not solve\n";
    heading = true;
    md << "\n### run " << r.value("index", 0) << ": `" << r.value("name", std::string())
       << "`: " << r.value("outcome", std::string());
    if (const int signal = r.value("signal", 0); signal != 0) {
      md << " (" << signal_name(signal) << ")";
    } else if (const std::string error = r.value("start_error", std::string()); !error.empty()) {
      md << " (" << error << ")";
    } else {
      md << " (exit code " << r.value("exit_code", -1);
      if (run.summary) md << ", " << run.summary->value("status", std::string());
      md << ")";
    }
    const std::string tail = r.value("stderr_tail", std::string());
    if (tail.empty()) {
      md << "\n\nIts stderr is empty; `" << r.value("name", std::string())
         << "/stdout.txt` has iceplan solve's report.\n";
      continue;
    }
    md << "\n\nThe end of its stderr:\n\n```\n"
       << tail << (tail.back() == '\n' ? "" : "\n") << "```\n";
  }
  return md.str();
}

LoadedRun load_run(const fs::path& run_dir) {
  LoadedRun run;
  std::optional<json> record = read_json(run_dir / kRunRecordFile);
  if (record && record->is_object()) run.record = std::move(*record);
  run.summary = read_json(run_dir / "summary.json");
  if (run.summary && !run.summary->is_object()) run.summary.reset();
  return run;
}

// DIR/batch.json, checked for what merge relies on; InputError naming the file otherwise.
json read_manifest(const std::string& dir) {
  const fs::path file = fs::path(dir) / kManifestFile;
  const auto bad = [&](const std::string& what) {
    return InputError("merge: '" + dir + "' is not an iceplan batch directory (" + file.string() +
                      ": " + what + ")");
  };
  const std::optional<json> read = read_json(file);
  if (!read) throw bad("missing or not JSON");
  const json& manifest = *read;
  if (!field(manifest, "runs").is_array() || !field(manifest, "axes").is_array()) {
    throw bad("expected an object with the arrays runs and axes");
  }
  const json& shard = field(manifest, "shard");
  const json& index = field(shard, "index");
  const json& count = field(shard, "count");
  if (!index.is_number_integer() || !count.is_number_integer() || count.get<int>() < 1 ||
      index.get<int>() < 1 || index.get<int>() > count.get<int>()) {
    throw bad("expected shard: {index, count} with 1 <= index <= count");
  }
  for (const json& run : manifest["runs"]) {
    const json& name = field(run, "name");
    const bool plain_name = name.is_string() && !name.get<std::string>().empty() &&
                            name.get<std::string>().find('/') == std::string::npos && name != "." &&
                            name != "..";
    if (!field(run, "index").is_number_integer() || !plain_name) {
      throw bad("expected runs of {index, name} with folder names");
    }
  }
  for (const json& axis : manifest["axes"]) {
    if (!field(axis, "name").is_string()) throw bad("expected axes of {name, ...}");
  }
  return manifest;
}

// Writes summary.csv, summary.md and batch.json into `out`.
BatchResult write_summary(const OutputDirectory& out, const json& manifest,
                          const std::vector<LoadedRun>& runs, const std::string& sort_metric) {
  const SummaryTable table = build_table(axis_names_of(manifest), runs);
  out.write_files({{kSummaryCsvFile, to_csv(table)},
                   {kSummaryMdFile, to_markdown(table, manifest, runs, sort_metric)},
                   {kManifestFile, manifest.dump(2) + "\n"}});
  const fs::path dir(out.path());
  BatchResult result;
  result.runs = static_cast<int>(runs.size());
  result.solved = static_cast<int>(count_solved(runs));
  result.written = {(dir / kSummaryCsvFile).string(), (dir / kSummaryMdFile).string(),
                    (dir / kManifestFile).string()};
  return result;
}

// Run folders about to be (re)written: every one is checked (and created when absent) before
// any is emptied of a previous run's files, so a user's folder in the way stops the batch with
// nothing of anyone's touched.
void prepare_run_dirs(const std::vector<fs::path>& paths) {
  for (const fs::path& path : paths) OutputDirectory{path.string()};
  for (const fs::path& path : paths) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(path, ec)) {
      if (entry.path().filename() == OutputDirectory::kMarker) continue;
      fs::remove_all(entry.path(), ec);
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public functions.

bool is_sweep_file(const std::string& path) {
  try {
    const YAML::Node root = YAML::LoadFile(path);
    return root.IsMap() && (root["base"].IsDefined() || root["axes"].IsDefined());
  } catch (const YAML::Exception&) {
    return false;
  }
}

Sweep load_sweep(const std::string& path) {
  const SweepReader reader(path);
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec)) throw ScenarioError(path, 0, 0, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(path, error.mark.line + 1, error.mark.column + 1, "",
                        "invalid YAML: " + error.msg);
  }
  const std::string what = "a sweep: a map with keys " + join(kSweepKeys, ", ");
  Sweep sweep;
  sweep.file = path;
  bool has_base = false;
  bool has_axes = false;
  for (const auto& [name, key_and_value] : reader.entries("", root, what)) {
    const auto& [key_node, node] = key_and_value;
    if (std::find(kSweepKeys.begin(), kSweepKeys.end(), name) == kSweepKeys.end()) {
      reader.fail(name, key_node, "unknown key, expected one of: " + join(kSweepKeys, ", "));
    }
    if (name == "base") {
      has_base = true;
      const fs::path base(reader.text(name, node, "a scenario file path"));
      const fs::path resolved =
          base.is_absolute() ? base : (fs::path(path).parent_path() / base).lexically_normal();
      if (!fs::is_regular_file(resolved, ec)) {
        reader.fail(name, node,
                    "expected a scenario file (relative to the sweep file), got " +
                        quote(base.string()) + ": " + quote(resolved.string()) + " does not exist");
      }
      sweep.base = resolved.string();
    } else if (name == "output") {
      sweep.output_dir = reader.text(name, node, "an output directory path");
    } else if (name == "sort") {
      sweep.sort_metric = reader.text(name, node, "a summary column name");
    } else if (name == "overflight_radius_m") {
      const std::optional<double> radius =
          node.IsScalar() ? parse_number(node.Scalar()) : std::nullopt;
      if (!radius || !std::isfinite(*radius) || *radius <= 0.0) {
        reader.fail(name, node, "expected a number > 0, got " + describe(node));
      }
      sweep.overflight_radius_m = *radius;
    } else if (name == "set") {
      for (const auto& [key_path, entry] :
           reader.entries(name, node, "a map of scenario key paths to values")) {
        SweepSetting setting;
        setting.where = location("set." + key_path, entry.first.Mark());
        reader.check_key_path(setting.where.key, key_path, entry.first);
        setting.value = {key_path, to_flow(entry.second)};
        sweep.settings.push_back(std::move(setting));
      }
    } else {  // axes
      has_axes = true;
      const auto axes = reader.entries(name, node, "a map of scenario key paths to values");
      if (axes.empty()) reader.fail(name, node, "expected at least one axis, got an empty map");
      for (const auto& [key_path, entry] : axes) {
        sweep.axes.push_back(read_axis(reader, key_path, entry.first, entry.second));
      }
    }
  }
  if (!has_base) {
    reader.fail(location("base", root.Mark()),
                "expected a base scenario (required key is missing)");
  }
  if (!has_axes) {
    reader.fail(location("axes", root.Mark()), "expected axes (required key is missing)");
  }
  name_axes(sweep.axes);
  return sweep;
}

std::vector<ObjectiveKind> parse_objective_kinds(const std::string& text) {
  constexpr std::array<ObjectiveKind, 4> kAll = {ObjectiveKind::kQuadratic, ObjectiveKind::kNorm,
                                                 ObjectiveKind::kExponential,
                                                 ObjectiveKind::kUncertainty};
  if (text == "all") return {kAll.begin(), kAll.end()};
  std::vector<ObjectiveKind> kinds;
  std::stringstream words(text);
  std::string word;
  while (std::getline(words, word, ',')) {
    const auto it = std::find_if(kAll.begin(), kAll.end(),
                                 [&](ObjectiveKind kind) { return word == to_string(kind); });
    if (it == kAll.end() || std::find(kinds.begin(), kinds.end(), *it) != kinds.end()) {
      throw ScenarioError("--objectives", 0, 0, "",
                          "expected all or distinct kinds from quadratic, norm, exponential, "
                          "uncertainty separated by commas, got " +
                              quote(text));
    }
    kinds.push_back(*it);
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

Shard parse_shard(const std::string& text) {
  Shard shard;
  const std::size_t slash = text.find('/');
  const auto integer = [](std::string_view digits, int& out) {
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), out);
    return result.ec == std::errc() && result.ptr == digits.data() + digits.size();
  };
  if (slash == std::string::npos ||
      !integer(std::string_view(text).substr(0, slash), shard.index) ||
      !integer(std::string_view(text).substr(slash + 1), shard.count) || shard.count < 1 ||
      shard.index < 1 || shard.index > shard.count) {
    throw InputError("--shard: expected i/n with 1 <= i <= n, got " + quote(text));
  }
  return shard;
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
      throw ScenarioError(sweep.file, axis.where.line, axis.where.column, axis.where.key,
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
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      const Axis& axis = sweep.axes[a];
      const AxisValue& value = axis.values[digit[a]];
      run.labels.push_back(value.label);
      if (axis.is_objective_kind()) kind_value = &value;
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

    run.overrides = plain(overrides);
    run.kind = scenario.objective.kind;
    run.weights = scenario.objective.weights;
    run.hessian = scenario.solver.hessian;
    run.segments = scenario.horizon.segments;
    run.segment_length_s = scenario.horizon.segment_length_s;
    for (const Target& target : scenario.targets) run.target_names.push_back(target.name);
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

std::vector<std::string> solve_arguments(const Sweep& sweep, const SweepRun& run,
                                         const std::string& run_dir) {
  std::vector<std::string> args = {"solve",
                                   sweep.base,
                                   "--quiet",
                                   "--out",
                                   run_dir,
                                   "--overflight-radius-m",
                                   format_number(sweep.overflight_radius_m)};
  for (const Override& o : run.overrides) {
    args.push_back("--set");
    args.push_back(o.key_path + "=" + o.value);
  }
  return args;
}

const char* to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kSolved:
      return "solved";
    case RunOutcome::kFailed:
      return "failed";
    case RunOutcome::kError:
      return "error";
    case RunOutcome::kCrashed:
      return "crashed";
    case RunOutcome::kInterrupted:
      return "interrupted";
  }
  return "error";
}

void check_sort_metric(const Sweep& sweep, const std::vector<SweepRun>& runs,
                       const std::string& metric) {
  std::vector<json> records;
  for (const SweepRun& run : runs) records.push_back({{"targets", run.target_names}});
  std::vector<const json*> pointers;
  for (const json& record : records) pointers.push_back(&record);
  std::vector<std::string> axis_names;
  for (const Axis& axis : sweep.axes) axis_names.push_back(axis.name);
  check_sort(metric.empty() ? sweep.sort_metric : metric, table_columns(axis_names, pointers));
}

BatchResult run_batch(const Sweep& sweep, const std::vector<SweepRun>& runs,
                      const BatchOptions& options,
                      const std::function<void(const BatchProgress&)>& progress) {
  const std::string sort_metric =
      options.sort_metric.empty() ? sweep.sort_metric : options.sort_metric;
  std::vector<const SweepRun*> selected;
  for (const SweepRun& run : runs) {
    if (options.shard.contains(run.index)) selected.push_back(&run);
  }
  check_sort_metric(sweep, runs, sort_metric);
  std::vector<json> statics;
  const fs::path out_path(options.out_dir);
  for (const SweepRun* run : selected) {
    statics.push_back(run_static_json(*run, sweep, (out_path / run->name).string()));
  }
  if (options.executable.empty()) throw InputError("cannot find the iceplan executable to run");

  const OutputDirectory out(options.out_dir);
  std::vector<fs::path> run_dirs;
  for (const SweepRun* run : selected) run_dirs.push_back(out_path / run->name);
  prepare_run_dirs(run_dirs);
  // The manifest first, so that a shard cut short still merges (--partial); a previous
  // batch's summary goes, so that the folder never shows a summary of other runs.
  const json manifest = manifest_json(sweep, runs, options.shard, sort_metric);
  for (const char* stale : {kSummaryCsvFile, kSummaryMdFile}) {
    std::error_code ec;
    fs::remove(out_path / stale, ec);
  }
  out.write_files({{kManifestFile, manifest.dump(2) + "\n"}});

  std::vector<ProcessSpec> specs;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    ProcessSpec spec;
    spec.program = options.executable;
    spec.args = statics[i]["arguments"].get<std::vector<std::string>>();
    spec.stdout_path = (run_dirs[i] / "stdout.txt").string();
    spec.stderr_path = (run_dirs[i] / "stderr.txt").string();
    // One core per run: --jobs is the parallelism.
    spec.default_env = {{"OMP_NUM_THREADS", "1"}, {"OPENBLAS_NUM_THREADS", "1"}};
    specs.push_back(std::move(spec));
  }

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  BatchProgress state;
  state.total = static_cast<int>(selected.size());
  std::vector<LoadedRun> loaded(selected.size());

  PoolCallbacks callbacks;
  callbacks.on_start = [&](std::size_t) { ++state.running; };
  callbacks.on_finish = [&](std::size_t i, const ProcessResult& process) {
    const fs::path run_dir = out_path / selected[i]->name;
    RunRecord record;
    record.exit_code = process.exit_code;
    record.signal = process.signal;
    record.start_error = process.start_error;
    record.wall_ms = process.wall_s * 1000.0;
    record.stderr_tail = read_file_tail((run_dir / "stderr.txt").string(), kStderrTailBytes);
    std::optional<json> summary = read_json(run_dir / "summary.json");
    const RunOutcome outcome =
        classify(record, summary, options.stop_requested && options.stop_requested());
    json full = statics[i];
    full["outcome"] = to_string(outcome);
    full["exit_code"] = record.exit_code;
    full["signal"] = record.signal;
    full["start_error"] = record.start_error;
    full["wall_ms"] = record.wall_ms;
    full["stderr_tail"] = record.stderr_tail;
    OutputDirectory(run_dir.string()).write_files({{kRunRecordFile, full.dump(2) + "\n"}});
    loaded[i] = {full, summary && summary->is_object() ? summary : std::nullopt};

    --state.running;
    ++state.done;
    if (outcome != RunOutcome::kSolved) ++state.failed;
    if (progress) {
      BatchProgress event = state;
      event.elapsed_s = elapsed();
      event.run = selected[i];
      event.record = &record;
      event.outcome = outcome;
      if (summary && summary->is_object()) event.status = cell(field(*summary, "status"));
      progress(event);
    }
  };
  if (progress) {
    callbacks.on_tick = [&] {
      BatchProgress event = state;
      event.elapsed_s = elapsed();
      progress(event);
    };
  }
  callbacks.stop_requested = options.stop_requested;
  run_processes(specs, options.jobs, callbacks);
  const double wall_s = elapsed();
  BatchResult result = write_summary(out, manifest, loaded, sort_metric);
  result.wall_s = wall_s;
  return result;
}

BatchResult merge_batches(const std::vector<std::string>& dirs, const MergeOptions& options) {
  if (dirs.empty()) throw InputError("merge: expected at least one batch directory");
  std::optional<json> first;
  std::map<int, std::pair<fs::path, LoadedRun>> found;  // run index -> (its folder, record)
  for (const std::string& dir : dirs) {
    const json manifest = read_manifest(dir);
    if (!first) {
      first = manifest;
    } else {
      for (const char* key : {"base", "axes", "runs", "overflight_radius_m"}) {
        if (field(manifest, key) != field(*first, key)) {
          throw InputError("merge: '" + dir + "' is a batch of another sweep than '" + dirs[0] +
                           "' (its " + key + " differ" +
                           (std::string_view(key) == "runs" ? ": other runs or other --set" : "") +
                           ")");
        }
      }
    }
    const Shard shard{manifest["shard"]["index"].get<int>(), manifest["shard"]["count"].get<int>()};
    for (const json& run : manifest["runs"]) {
      const int run_index = run["index"].get<int>();
      if (!shard.contains(run_index)) continue;
      const fs::path run_dir = fs::path(dir) / run["name"].get<std::string>();
      LoadedRun loaded = load_run(run_dir);
      // Not run, or stopped before it finished: as good as missing (rerun it, or --partial).
      if (loaded.record.is_null() ||
          loaded.record.value("outcome", std::string()) == to_string(RunOutcome::kInterrupted)) {
        continue;
      }
      if (const auto it = found.find(run_index); it != found.end()) {
        throw InputError("merge: run " + std::to_string(run_index) + " (" +
                         run.value("name", std::string()) + ") is in both '" +
                         it->second.first.parent_path().string() + "' and '" + dir + "'");
      }
      found.emplace(run_index, std::make_pair(run_dir, std::move(loaded)));
    }
  }
  std::vector<std::string> missing;
  for (const json& run : (*first)["runs"]) {
    if (found.count(run["index"].get<int>()) == 0)
      missing.push_back(run["name"].get<std::string>());
  }
  if (!missing.empty() && !options.allow_partial) {
    const std::size_t shown = std::min<std::size_t>(missing.size(), 5);
    throw InputError(
        "merge: " + std::to_string(missing.size()) + " of " +
        std::to_string((*first)["runs"].size()) + " runs are in none of the directories (e.g. " +
        join(std::vector<std::string>(missing.begin(), missing.begin() + static_cast<long>(shown)),
             ", ") +
        "); merge every shard, or pass --partial");
  }

  json manifest = *first;
  manifest["shard"] = {{"index", 1}, {"count", 1}};
  const std::string sort_metric =
      options.sort_metric.empty() ? manifest.value("sort", std::string()) : options.sort_metric;
  manifest["sort"] = sort_metric;
  if (!missing.empty()) manifest["missing"] = missing;

  std::vector<LoadedRun> runs;
  std::vector<const json*> records;
  for (const auto& [index, entry] : found) records.push_back(&entry.second.record);
  check_sort(sort_metric, table_columns(axis_names_of(manifest), records));

  const OutputDirectory out(options.out_dir);
  std::vector<std::pair<fs::path, fs::path>> copies;  // source, target
  for (const auto& [index, entry] : found) {
    const fs::path& source = entry.first;
    const fs::path target = fs::path(out.path()) / source.filename();
    std::error_code ec;
    if (!fs::equivalent(source, target, ec)) copies.emplace_back(source, target);
  }
  std::vector<fs::path> targets;
  for (const auto& copy : copies) targets.push_back(copy.second);
  prepare_run_dirs(targets);
  for (const auto& [source, target] : copies) {
    std::error_code ec;
    fs::copy(source, target, fs::copy_options::recursive | fs::copy_options::overwrite_existing,
             ec);
    if (ec) throw OutputError("merge: cannot copy '" + source.string() + "': " + ec.message());
  }
  for (auto& [index, entry] : found) runs.push_back(std::move(entry.second));
  return write_summary(out, manifest, runs, sort_metric);
}

bool is_timing_column(const std::string& column) { return timing_columns().count(column) > 0; }

const std::vector<std::string>& summary_metric_columns() {
  static const std::vector<std::string> columns = {"run",
                                                   "run_dir",
                                                   "objective",
                                                   "weight_target",
                                                   "weight_accel",
                                                   "weight_bank",
                                                   "hessian",
                                                   "horizon_segments",
                                                   "horizon_segment_length_s",
                                                   "num_targets",
                                                   "outcome",
                                                   "exit_code",
                                                   "signal",
                                                   "status",
                                                   "iterations",
                                                   "objective_value",
                                                   "max_constraint_violation",
                                                   "solve_wall_ms",
                                                   "run_wall_ms",
                                                   "overhead_ms",
                                                   "rk4_max_position_deviation_m",
                                                   "accel_effort_m2ps4",
                                                   "bank_effort_rad2",
                                                   "path_length_m",
                                                   "overflight_radius_m",
                                                   "targets_overflown",
                                                   "overflights_total",
                                                   "min_distance_worst_m",
                                                   "min_distance_mean_m",
                                                   "uncertainty_integral_total_s",
                                                   "uncertainty_final_total"};
  return columns;
}

}  // namespace iceplan
