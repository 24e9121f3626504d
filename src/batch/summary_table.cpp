#include "batch/summary_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "batch/process_pool.hpp"
#include "iceplan/batch.hpp"
#include "iceplan/errors.hpp"
#include "output/csv_schema.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

using nlohmann::json;
namespace schema = csv_schema;
namespace column = csv_schema::batch_column;

const std::vector<std::string>& head_columns() {
  static const std::vector<std::string> columns = {column::kRun, column::kRunDir};
  return columns;
}

const std::vector<std::string>& target_metrics() {
  static const std::vector<std::string> metrics = {
      column::kTargetMinDistance_m, column::kTargetMinDistanceTime_s, column::kTargetOverflights,
      column::kTargetUncertaintyIntegral_s, column::kTargetUncertaintyFinal};
  return metrics;
}

// Per zone of the scenario, from summary.json's zones (the RK4 re-simulation of the plan).
const std::vector<std::string>& zone_metrics() {
  static const std::vector<std::string> metrics = {column::kZoneMinClearance_m,
                                                   column::kZoneViolated};
  return metrics;
}

const std::set<std::string>& timing_columns() {
  static const std::set<std::string> columns = {column::kSolveWall_ms, column::kRunWall_ms,
                                                column::kOverhead_ms};
  return columns;
}

bool is_solved(const LoadedRun& run) {
  return run.record.value("outcome", std::string()) == to_string(RunOutcome::kSolved);
}

std::optional<double> number_of(const json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return std::nullopt;
  return object[key].get<double>();
}

std::string number_cell(std::optional<double> value) { return value ? format_number(*value) : ""; }
std::string integer_cell(std::optional<long long> value) {
  return value ? std::to_string(*value) : "";
}

// Wall times to the microsecond: finer digits are noise.
std::string milliseconds_cell(double ms) { return format_number(std::round(ms * 1000.0) / 1000.0); }

std::map<std::string, std::string> row_cells(const LoadedRun& run) {
  std::map<std::string, std::string> cells;
  const json& r = run.record;
  cells[column::kRun] = cell(field(r, "index"));
  cells[column::kRunDir] = cell(field(r, "name"));
  cells[column::kObjective] = cell(field(r, "objective"));
  cells[column::kWeightTarget] = cell(field(field(r, "weights"), "target"));
  cells[column::kWeightAccel] = cell(field(field(r, "weights"), "accel"));
  cells[column::kWeightBank] = cell(field(field(r, "weights"), "bank"));
  cells[column::kHessian] = cell(field(r, "hessian"));
  cells[column::kHorizonSegments] = cell(field(r, "segments"));
  cells[column::kHorizonSegmentLength_s] = cell(field(r, "segment_length_s"));
  cells[column::kNumTargets] = std::to_string(r.value("targets", json::array()).size());
  cells[column::kOutcome] = cell(field(r, "outcome"));
  const int signal = r.value("signal", 0);
  const bool started = r.value("start_error", std::string()).empty();
  cells[column::kExitCode] = signal == 0 && started ? cell(field(r, "exit_code")) : "";
  cells[column::kSignal] = signal != 0 ? signal_name(signal) : "";
  const std::optional<double> run_ms = number_of(r, "wall_ms");
  cells[column::kRunWall_ms] = run_ms ? milliseconds_cell(*run_ms) : "";
  if (!run.summary) return cells;

  const SummaryFile& s = *run.summary;
  cells[column::kStatus] = s.status.value_or("");
  cells[column::kIterations] = integer_cell(s.iterations);
  cells[column::kObjectiveValue] = number_cell(s.objective_value);
  cells[column::kMaxConstraintViolation] = number_cell(s.max_constraint_violation);
  if (s.wall_time_s) cells[column::kSolveWall_ms] = milliseconds_cell(*s.wall_time_s * 1000.0);
  if (s.wall_time_s && run_ms) {
    cells[column::kOverhead_ms] = milliseconds_cell(*run_ms - *s.wall_time_s * 1000.0);
  }
  cells[column::kRk4MaxPositionDeviation_m] = number_cell(s.rk4_max_position_deviation_m);
  cells[column::kAccelEffort_m2ps4] = number_cell(s.accel_effort_m2ps4);
  cells[column::kBankEffort_rad2] = number_cell(s.bank_effort_rad2);
  cells[column::kPathLength_m] = number_cell(s.path_length_m);
  cells[column::kOverflightRadius_m] = number_cell(s.overflight_radius_m);
  int overflown = 0;
  long long overflights = 0;
  double worst = -1.0;
  double distance_sum = 0.0;
  double integral_sum = 0.0;
  double final_sum = 0.0;
  bool distances = !s.targets.empty();
  bool uncertainties = !s.targets.empty();
  for (const SummaryTarget& t : s.targets) {
    const std::string& name = t.target.name;
    const long long passes = t.overflights.value_or(0);
    cells[schema::target_metric_column(name, column::kTargetMinDistance_m)] =
        number_cell(t.min_distance_m);
    cells[schema::target_metric_column(name, column::kTargetMinDistanceTime_s)] =
        number_cell(t.min_distance_t_s);
    cells[schema::target_metric_column(name, column::kTargetOverflights)] = std::to_string(passes);
    cells[schema::target_metric_column(name, column::kTargetUncertaintyIntegral_s)] =
        number_cell(t.uncertainty_integral);
    cells[schema::target_metric_column(name, column::kTargetUncertaintyFinal)] =
        number_cell(t.uncertainty_final);
    overflights += passes;
    if (passes > 0) ++overflown;
    if (t.min_distance_m) {
      worst = std::max(worst, *t.min_distance_m);
      distance_sum += *t.min_distance_m;
    } else {
      distances = false;
    }
    if (t.uncertainty_integral && t.uncertainty_final) {
      integral_sum += *t.uncertainty_integral;
      final_sum += *t.uncertainty_final;
    } else {
      uncertainties = false;
    }
  }
  // A team's record counts the team's (each target once); one UAV's field says the same.
  cells[column::kTargetsOverflown] =
      std::to_string(s.field && s.field->overflown ? *s.field->overflown : overflown);
  // The field yardstick (summary.json `field`): observed within 1/k, and the route's visits.
  const SummaryFieldCounts field_counts = s.field.value_or(SummaryFieldCounts{});
  cells[column::kTargetsObserved] = integer_cell(field_counts.observed);
  cells[column::kRouteVisits] = integer_cell(field_counts.route_visits);
  cells[column::kOverflightsTotal] = std::to_string(overflights);
  if (distances) {
    cells[column::kMinDistanceWorst_m] = format_number(worst);
    cells[column::kMinDistanceMean_m] =
        format_number(distance_sum / static_cast<double>(s.targets.size()));
  }
  if (uncertainties) {
    cells[column::kUncertaintyIntegralTotal_s] = format_number(integral_sum);
    cells[column::kUncertaintyFinalTotal] = format_number(final_sum);
  }
  for (const SummaryZone& z : s.zones) {
    cells[schema::zone_metric_column(z.zone.name, column::kZoneMinClearance_m)] =
        number_cell(z.min_clearance_m);
    cells[schema::zone_metric_column(z.zone.name, column::kZoneViolated)] =
        z.violated ? (*z.violated ? "true" : "false") : "";
  }
  cells[column::kFinalVesselDistance_m] =
      number_cell(s.recovery ? s.recovery->final_distance_m : std::nullopt);
  return cells;
}

// `metric` or `metric:asc` ascending; `metric:desc` or `-metric` descending.
struct SortKey {
  std::string column;
  bool descending = false;
};

SortKey parse_sort(const std::string& text) {
  SortKey key;
  key.column = text.empty() ? column::kRun : text;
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

// A measured value to six significant digits, for the eye (summary.csv has it exactly).
std::string rounded(const std::string& text) {
  if (text.find_first_of(".eE") == std::string::npos) return text;  // integers and words
  const std::optional<double> value = parse_number(text);
  if (!value || !std::isfinite(*value)) return text;
  return fmt::format("{:.6g}", *value);
}

}  // namespace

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
    for (const std::string& metric : target_metrics()) {
      columns.push_back(schema::target_metric_column(target, metric.c_str()));
    }
  }
  std::vector<std::string> zones;
  bool vessel = false;
  for (const json* record : records) {
    // run.json of an older iceplan has neither; anything but names and a bool is ignored
    const json& names = field(*record, "zones");
    for (const json& name : names.is_array() ? names : json::array()) {
      if (!name.is_string()) continue;
      const std::string text = name.get<std::string>();
      if (std::find(zones.begin(), zones.end(), text) == zones.end()) zones.push_back(text);
    }
    const json& has_vessel = field(*record, "vessel");
    vessel = vessel || (has_vessel.is_boolean() && has_vessel.get<bool>());
  }
  for (const std::string& zone : zones) {
    for (const std::string& metric : zone_metrics())
      columns.push_back(schema::zone_metric_column(zone, metric.c_str()));
  }
  if (vessel) columns.push_back(column::kFinalVesselDistance_m);
  return columns;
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

void check_sort(const std::string& sort_metric, const std::vector<std::string>& columns) {
  const SortKey key = parse_sort(sort_metric);
  if (std::find(columns.begin(), columns.end(), key.column) == columns.end()) {
    throw InputError("--sort " + quote(sort_metric) +
                     ": no such column; expected one of: " + join(columns, ", "));
  }
}

std::vector<std::string> axis_names_of(const json& manifest) {
  std::vector<std::string> names;
  for (const json& axis : manifest.value("axes", json::array())) {
    names.push_back(axis.value("name", std::string()));
  }
  return names;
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
      if (run.summary) md << ", " << run.summary->status.value_or("");
      md << ")";
    }
    if (const std::string error = r.value("summary_error", std::string()); !error.empty()) {
      md << "\n\nIts summary.json could not be read: " << error;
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

void check_sort_metric(const Sweep& sweep, const std::vector<SweepRun>& runs,
                       const std::string& metric) {
  std::vector<json> records;
  for (const SweepRun& run : runs) {
    records.push_back(
        {{"targets", run.target_names}, {"zones", run.zone_names}, {"vessel", run.has_vessel}});
  }
  std::vector<const json*> pointers;
  for (const json& record : records) pointers.push_back(&record);
  std::vector<std::string> axis_names;
  for (const Axis& axis : sweep.axes) axis_names.push_back(axis.name);
  check_sort(metric.empty() ? sweep.sort_metric : metric, table_columns(axis_names, pointers));
}

bool is_timing_column(const std::string& column) { return timing_columns().count(column) > 0; }

const std::vector<std::string>& summary_metric_columns() {
  static const std::vector<std::string> columns = {column::kRun,
                                                   column::kRunDir,
                                                   column::kObjective,
                                                   column::kWeightTarget,
                                                   column::kWeightAccel,
                                                   column::kWeightBank,
                                                   column::kHessian,
                                                   column::kHorizonSegments,
                                                   column::kHorizonSegmentLength_s,
                                                   column::kNumTargets,
                                                   column::kOutcome,
                                                   column::kExitCode,
                                                   column::kSignal,
                                                   column::kStatus,
                                                   column::kIterations,
                                                   column::kObjectiveValue,
                                                   column::kMaxConstraintViolation,
                                                   column::kSolveWall_ms,
                                                   column::kRunWall_ms,
                                                   column::kOverhead_ms,
                                                   column::kRk4MaxPositionDeviation_m,
                                                   column::kAccelEffort_m2ps4,
                                                   column::kBankEffort_rad2,
                                                   column::kPathLength_m,
                                                   column::kOverflightRadius_m,
                                                   column::kTargetsOverflown,
                                                   column::kTargetsObserved,
                                                   column::kRouteVisits,
                                                   column::kOverflightsTotal,
                                                   column::kMinDistanceWorst_m,
                                                   column::kMinDistanceMean_m,
                                                   column::kUncertaintyIntegralTotal_s,
                                                   column::kUncertaintyFinalTotal};
  return columns;
}

}  // namespace iceplan
