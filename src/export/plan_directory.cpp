// Reading a plan back from its output directory (docs/outputs.md): summary.json for the
// scenario's name, targets, geo-reference, zones and recovery point; waypoints.csv (+ inputs.csv,
// uncertainty.csv) for an offline plan, flown.csv for an online flight. Columns are found by name,
// so files that gain columns still read; a file that is truncated, short of a column or out of step
// with its siblings is a partial directory and says so.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "iceplan/writers.hpp"
#include "output/csv.hpp"
#include "output/csv_schema.hpp"
#include "output/summary_json.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

using csv_schema::kFlownFile;
using csv_schema::kInputsFile;
using csv_schema::kUncertaintyFile;
using csv_schema::kWaypointsFile;
namespace column = csv_schema::column;

// A CSV file of iceplan's: a header row, then rows of numbers.
struct NumberTable {
  std::string file;  // as named in messages
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // the line each row came from

  std::optional<std::size_t> find(const std::string& column) const {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (columns[c] == column) return c;
    }
    return std::nullopt;
  }

  std::size_t column(const std::string& column) const {
    if (const auto c = find(column)) return *c;
    std::string header;
    for (const std::string& name : columns) header += (header.empty() ? "" : ",") + name;
    throw InputError(file + ": no column '" + column + "' (header: " + header +
                     "); the output directory is partial or not iceplan's");
  }
};

NumberTable read_number_table(const fs::path& path) {
  const CsvTable text = read_csv_file(path.string());
  NumberTable table;
  table.file = path.string();
  if (text.columns.empty()) {
    throw InputError(table.file + " is empty: the output directory is partial; solve again");
  }
  table.columns = text.columns;
  table.lines = text.lines;
  for (std::size_t r = 0; r < text.rows.size(); ++r) {
    const std::vector<std::string>& fields = text.rows[r];
    std::vector<double> row(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::optional<double> number = parse_number(trim(fields[c]));
      if (!number) {
        throw InputError(table.file + ":" + std::to_string(text.lines[r]) + ": column '" +
                         table.columns[c] + "': expected a number, got '" + fields[c] + "'");
      }
      if (!std::isfinite(*number)) {
        throw InputError(table.file + ":" + std::to_string(text.lines[r]) + ": column '" +
                         table.columns[c] + "': expected a finite number, got '" + fields[c] +
                         "': the plan is not one iceplan wrote after a solve");
      }
      row[c] = *number;
    }
    table.rows.push_back(std::move(row));
  }
  if (table.rows.size() < 2) {
    throw InputError(table.file + ": " + std::to_string(table.rows.size()) +
                     " rows; a path needs at least two nodes");
  }
  return table;
}

std::vector<PlanNode> read_nodes(const NumberTable& table) {
  const std::size_t t = table.column(column::kTime_s);
  const std::size_t north = table.column(column::kNorth_m);
  const std::size_t east = table.column(column::kEast_m);
  const std::size_t speed = table.column(column::kSpeed_mps);
  const std::size_t heading = table.column(column::kHeading_rad);
  std::vector<PlanNode> nodes(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    nodes[r].t_s = table.rows[r][t];
    nodes[r].north_m = table.rows[r][north];
    nodes[r].east_m = table.rows[r][east];
    nodes[r].speed_mps = table.rows[r][speed];
    nodes[r].heading_rad = table.rows[r][heading];
  }
  return nodes;
}

// Times a path file's rows: from 0, increasing, as iceplan writes them.
void require_increasing_time(const NumberTable& table, const std::vector<PlanNode>& nodes) {
  if (nodes.front().t_s != 0.0) {
    throw InputError(table.file + ":" + std::to_string(table.lines.front()) +
                     ": column 't_s': expected the path to start at 0, got " +
                     format_number(nodes.front().t_s));
  }
  for (std::size_t r = 1; r < nodes.size(); ++r) {
    if (!(nodes[r].t_s > nodes[r - 1].t_s)) {
      throw InputError(table.file + ":" + std::to_string(table.lines[r]) +
                       ": column 't_s': expected a time after " + format_number(nodes[r - 1].t_s) +
                       ", got " + format_number(nodes[r].t_s) +
                       ": the rows are out of order or not iceplan's");
    }
  }
}

// Relative tolerance of a time written by iceplan and recomputed from summary.json.
constexpr double kTimeTolerance = 1e-9;

bool same_time(double a, double b) {
  return std::abs(a - b) <= kTimeTolerance * std::max({1.0, std::abs(a), std::abs(b)});
}

// waypoints.csv holds every node of the horizon summary.json describes.
void require_whole_horizon(const NumberTable& table, const std::vector<PlanNode>& nodes,
                           const SummaryFile& summary) {
  if (!summary.horizon) {
    throw InputError(summary.path + ": no horizon (segments, segment_length_s), which " +
                     table.file + " is read against: the file is not iceplan's");
  }
  const SummaryHorizon& horizon = *summary.horizon;
  const auto expected_rows = static_cast<std::size_t>(horizon.num_nodes());
  if (nodes.size() != expected_rows) {
    throw InputError(table.file + " has " + count_of(nodes.size(), "row") + " but " + summary.path +
                     " says the plan has " +
                     count_of(static_cast<std::size_t>(expected_rows - 1), "segment") + " (" +
                     std::to_string(expected_rows) +
                     " nodes): the output directory is partial; solve again");
  }
  const double end_s = static_cast<double>(horizon.segments) * horizon.segment_length_s;
  if (!same_time(nodes.back().t_s, end_s)) {
    throw InputError(table.file + ":" + std::to_string(table.lines.back()) +
                     ": column 't_s': expected the horizon's end " + format_number(end_s) +
                     " s (summary.json), got " + format_number(nodes.back().t_s));
  }
}

// flown.csv reaches the end of the flight summary.json reports.
void require_whole_flight(const NumberTable& table, const std::vector<PlanNode>& nodes,
                          const SummaryFile& summary) {
  if (!summary.flown_duration_s) {
    throw InputError(summary.path + ": no flown_duration_s, which " + table.file +
                     " is read against: the file is not iceplan mpc's");
  }
  const double end_s = *summary.flown_duration_s;
  if (nodes.back().t_s < end_s && !same_time(nodes.back().t_s, end_s)) {
    throw InputError(table.file + " ends at t = " + format_number(nodes.back().t_s) + " s but " +
                     summary.path + " says the flight lasted " + format_number(end_s) +
                     " s: the file is truncated; fly again");
  }
}

// Adds every column of `table` except those in `skip` as extras of the plan's nodes.
void add_extras(ExportPlan& plan, const NumberTable& table, const std::vector<std::string>& skip) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (std::find(skip.begin(), skip.end(), table.columns[c]) != skip.end()) continue;
    plan.extra_columns.push_back(table.columns[c]);
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      plan.nodes[r].extras.push_back(table.rows[r][c]);
  }
}

// inputs.csv and uncertainty.csv hold one row per node of waypoints.csv, in the same order.
void require_same_nodes(const NumberTable& sibling, const NumberTable& waypoints) {
  if (sibling.rows.size() != waypoints.rows.size()) {
    throw InputError(sibling.file + " has " + std::to_string(sibling.rows.size()) + " rows but " +
                     waypoints.file + " has " + std::to_string(waypoints.rows.size()) +
                     ": the output directory is partial or mixes two runs; solve again");
  }
  const std::size_t node = sibling.column(column::kNode);
  const std::size_t waypoint_node = waypoints.column(column::kNode);
  for (std::size_t r = 0; r < sibling.rows.size(); ++r) {
    if (sibling.rows[r][node] != waypoints.rows[r][waypoint_node]) {
      throw InputError(sibling.file + ":" + std::to_string(sibling.lines[r]) + ": node " +
                       format_number(sibling.rows[r][node]) + " where " + waypoints.file +
                       " has node " + format_number(waypoints.rows[r][waypoint_node]) +
                       ": the output directory mixes two runs; solve again");
    }
  }
}

// summary.json's scenario name (else the directory's), targets, geo-reference, zones and
// recovery point.
void add_summary(const SummaryFile& summary, ExportPlan& plan) {
  plan.scenario = summary.scenario.value_or(fs::path(plan.directory).filename().string());
  for (const SummaryTarget& t : summary.targets) plan.targets.push_back(t.target);
  plan.geo = summary.geo;
  for (const SummaryZone& z : summary.zones) plan.zones.push_back(z.zone);
  plan.recovery = summary.recovery;
}

}  // namespace

ExportPlan read_plan_directory(const std::string& directory) {
  const fs::path dir(directory);
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    throw InputError("output directory '" + directory + "' does not exist");
  }
  if (!fs::is_directory(dir, ec)) {
    throw InputError("'" + directory + "' is not a directory; give a plan's output directory");
  }
  ExportPlan plan;
  plan.directory = directory;
  const bool has_waypoints = fs::exists(dir / kWaypointsFile, ec);
  const bool has_flown = fs::exists(dir / kFlownFile, ec);
  if (!has_waypoints && !has_flown) {
    throw InputError("'" + directory + "' has neither " + kWaypointsFile +
                     " (written by iceplan solve) nor " + kFlownFile +
                     " (written by iceplan mpc): give a plan's output directory");
  }
  const SummaryFile summary = read_summary((dir / kSummaryFileName).string());
  add_summary(summary, plan);

  if (has_waypoints) {
    plan.path_file = kWaypointsFile;
    const NumberTable waypoints = read_number_table(dir / kWaypointsFile);
    waypoints.column(column::kNode);
    plan.nodes = read_nodes(waypoints);
    require_increasing_time(waypoints, plan.nodes);
    require_whole_horizon(waypoints, plan.nodes, summary);
    add_extras(plan, waypoints,
               csv_schema::then({column::kNode, column::kTime_s}, csv_schema::uav_state_columns()));
    for (const char* sibling_file : {kInputsFile, kUncertaintyFile}) {
      if (!fs::exists(dir / sibling_file, ec)) continue;
      const NumberTable sibling = read_number_table(dir / sibling_file);
      require_same_nodes(sibling, waypoints);
      add_extras(plan, sibling, {column::kNode, column::kTime_s});
    }
  } else {
    plan.path_file = kFlownFile;
    const NumberTable flown = read_number_table(dir / kFlownFile);
    plan.nodes = read_nodes(flown);
    require_increasing_time(flown, plan.nodes);
    require_whole_flight(flown, plan.nodes, summary);
    add_extras(plan, flown, csv_schema::then({column::kTime_s}, csv_schema::uav_state_columns()));
  }
  return plan;
}

}  // namespace iceplan
