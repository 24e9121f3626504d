// Reading a plan back from its output directory (docs/outputs.md): summary.json for the
// scenario's name, targets and geo-reference; waypoints.csv (+ inputs.csv, uncertainty.csv)
// for an offline plan, flown.csv for an online flight. Columns are found by name, so files
// that gain columns still read; a file that is truncated, short of a column or out of step
// with its siblings is a partial directory and says so.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "iceplan/writers.hpp"
#include "output/summary_json.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

constexpr const char* kWaypointsFile = "waypoints.csv";
constexpr const char* kInputsFile = "inputs.csv";
constexpr const char* kUncertaintyFile = "uncertainty.csv";
constexpr const char* kFlownFile = "flown.csv";

bool parse_number(std::string_view text, double& value) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  const std::optional<double> number = iceplan::parse_number(text);
  if (number) value = *number;
  return number.has_value();
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.emplace_back();
  return fields;
}

// A CSV file of iceplan's: a header row, then rows of numbers.
struct CsvTable {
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

  double finite(std::size_t row, std::size_t column) const {
    const double value = rows[row][column];
    if (!std::isfinite(value)) {
      throw InputError(file + ":" + std::to_string(lines[row]) + ": column '" + columns[column] +
                       "': expected a finite number, got " + format_number(value));
    }
    return value;
  }
};

CsvTable read_csv(const fs::path& path) {
  CsvTable table;
  table.file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + table.file + "'");
  std::string line;
  if (!std::getline(in, line) || line.empty() || line == "\r") {
    throw InputError(table.file + " is empty: the output directory is partial; solve again");
  }
  if (line.back() == '\r') line.pop_back();
  table.columns = split(line, ',');
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line, ',');
    if (fields.size() != table.columns.size()) {
      throw InputError(table.file + ":" + std::to_string(line_number) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(table.columns.size()) +
                       ": the file is truncated or not iceplan's");
    }
    std::vector<double> row(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (!parse_number(fields[c], row[c])) {
        throw InputError(table.file + ":" + std::to_string(line_number) + ": column '" +
                         table.columns[c] + "': expected a number, got '" + fields[c] + "'");
      }
    }
    table.rows.push_back(std::move(row));
    table.lines.push_back(line_number);
  }
  if (table.rows.size() < 2) {
    throw InputError(table.file + ": " + std::to_string(table.rows.size()) +
                     " rows; a path needs at least two nodes");
  }
  return table;
}

std::vector<PlanNode> read_nodes(const CsvTable& table) {
  const std::size_t t = table.column("t_s");
  const std::size_t north = table.column("north_m");
  const std::size_t east = table.column("east_m");
  const std::size_t speed = table.column("speed_mps");
  const std::size_t heading = table.column("heading_rad");
  std::vector<PlanNode> nodes(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    nodes[r].t_s = table.finite(r, t);
    nodes[r].north_m = table.finite(r, north);
    nodes[r].east_m = table.finite(r, east);
    nodes[r].speed_mps = table.finite(r, speed);
    nodes[r].heading_rad = table.finite(r, heading);
  }
  return nodes;
}

// Adds every column of `table` except those in `skip` as extras of the plan's nodes.
void add_extras(ExportPlan& plan, const CsvTable& table, const std::vector<std::string>& skip) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (std::find(skip.begin(), skip.end(), table.columns[c]) != skip.end()) continue;
    plan.extra_columns.push_back(table.columns[c]);
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      plan.nodes[r].extras.push_back(table.rows[r][c]);
  }
}

// inputs.csv and uncertainty.csv hold one row per node of waypoints.csv, in the same order.
void require_same_nodes(const CsvTable& sibling, const CsvTable& waypoints) {
  if (sibling.rows.size() != waypoints.rows.size()) {
    throw InputError(sibling.file + " has " + std::to_string(sibling.rows.size()) + " rows but " +
                     waypoints.file + " has " + std::to_string(waypoints.rows.size()) +
                     ": the output directory is partial or mixes two runs; solve again");
  }
  const std::size_t node = sibling.column("node");
  const std::size_t waypoint_node = waypoints.column("node");
  for (std::size_t r = 0; r < sibling.rows.size(); ++r) {
    if (sibling.rows[r][node] != waypoints.rows[r][waypoint_node]) {
      throw InputError(sibling.file + ":" + std::to_string(sibling.lines[r]) + ": node " +
                       format_number(sibling.rows[r][node]) + " where " + waypoints.file +
                       " has node " + format_number(waypoints.rows[r][waypoint_node]) +
                       ": the output directory mixes two runs; solve again");
    }
  }
}

// summary.json's scenario name (else the directory's), targets and geo-reference.
void add_summary(const fs::path& path, ExportPlan& plan) {
  const SummaryFile summary = read_summary(path.string());
  plan.scenario = summary.scenario.value_or(fs::path(plan.directory).filename().string());
  for (const SummaryTarget& t : summary.targets) {
    plan.targets.push_back({t.name, t.north_m, t.east_m, t.drift_north_mps, t.drift_east_mps});
  }
  plan.geo = summary.geo;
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
  add_summary(dir / kSummaryFileName, plan);

  if (has_waypoints) {
    plan.path_file = kWaypointsFile;
    const CsvTable waypoints = read_csv(dir / kWaypointsFile);
    waypoints.column("node");
    plan.nodes = read_nodes(waypoints);
    add_extras(plan, waypoints, {"node", "t_s", "north_m", "east_m", "speed_mps", "heading_rad"});
    for (const char* sibling_file : {kInputsFile, kUncertaintyFile}) {
      if (!fs::exists(dir / sibling_file, ec)) continue;
      const CsvTable sibling = read_csv(dir / sibling_file);
      require_same_nodes(sibling, waypoints);
      add_extras(plan, sibling, {"node", "t_s"});
    }
  } else {
    plan.path_file = kFlownFile;
    const CsvTable flown = read_csv(dir / kFlownFile);
    plan.nodes = read_nodes(flown);
    add_extras(plan, flown, {"t_s", "north_m", "east_m", "speed_mps", "heading_rad"});
  }
  return plan;
}

}  // namespace iceplan
