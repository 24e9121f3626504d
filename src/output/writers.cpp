#include "iceplan/writers.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/errors.hpp"
#include "output/csv.hpp"
#include "output/csv_schema.hpp"
#include "output/staged_file.hpp"
#include "output/summary_json.hpp"
#include "text.hpp"

namespace iceplan {
namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, const std::string& content) {
  const fs::path final_path(path);
  std::error_code ec;
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) {
    throw InputError("cannot write '" + path + "': directory '" + parent.string() +
                     "' does not exist");
  }
  require_replaceable(final_path);
  StagedFile(final_path, content).commit();
  sync_directory(parent);
}

OutputDirectory::OutputDirectory(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const fs::path dir(path_);
  const fs::path marker = dir / kMarker;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw InputError("output directory '" + path_ + "' exists and is not a directory");
    }
    require_replaceable(marker);  // a link named like the marker proves nothing
    const bool owned = fs::is_regular_file(fs::symlink_status(marker, ec));
    const bool empty = fs::is_empty(dir, ec);
    if (!owned && !empty) {
      throw InputError("output directory '" + path_ +
                       "' is not empty and was not written by iceplan; choose another with "
                       "--out or remove it");
    }
    if (owned) return;
  } else {
    fs::create_directories(dir, ec);
    if (ec) {
      throw OutputError("cannot create output directory '" + path_ + "': " + ec.message());
    }
  }
  StagedFile(marker,
             "This directory was written by iceplan; its files may be overwritten by iceplan.\n")
      .commit();
}

void OutputDirectory::write_files(
    const std::vector<std::pair<std::string, std::string>>& name_and_content) const {
  const fs::path dir(path_);
  const fs::path writing = dir / kWritingMarker;
  std::string names;
  for (const auto& [name, content] : name_and_content) {
    require_replaceable(dir / name);
    names += name + '\n';
  }
  require_replaceable(writing);
  std::vector<StagedFile> staged;  // each removed again if anything below throws
  staged.reserve(name_and_content.size());
  for (const auto& [name, content] : name_and_content) staged.emplace_back(dir / name, content);
  // One rename replaces one file atomically; between the renames of a set the directory holds
  // old and new files side by side, and the writing marker says so until the last is done.
  const bool mixed_while_renaming = staged.size() > 1;
  if (mixed_while_renaming) {
    StagedFile(writing, names).commit();
    sync_directory(dir);
  }
  for (StagedFile& file : staged) file.commit();
  sync_directory(dir);
  if (mixed_while_renaming && ::unlink(writing.c_str()) != 0) {
    throw OutputError("cannot remove '" + writing.string() + "': " + std::strerror(errno));
  }
}

void require_complete_output(const std::string& directory) {
  std::error_code ec;
  const fs::path writing = fs::path(directory) / OutputDirectory::kWritingMarker;
  if (fs::exists(fs::symlink_status(writing, ec))) {
    throw InputError("'" + directory + "': an earlier write was cut short, so its files may be " +
                     "a mix of two runs (" + writing.string() +
                     " lists them); run the command that wrote it again");
  }
}

namespace {

namespace schema = csv_schema;
namespace column = csv_schema::column;

// A row of numbers, after the node's index when it has one.
std::string csv_row(std::initializer_list<double> values, int node = -1) {
  std::vector<std::string> cells;
  if (node >= 0) cells.push_back(std::to_string(node));
  for (const double v : values) cells.push_back(format_number(v));
  return csv_line(cells);
}

// The time and the UAV's states of one row of `states` (schema::uav_state_columns()).
template <typename Row>
std::string state_row(double t_s, const Row& x, int node = -1) {
  return csv_row({t_s, x[state::kNorth], x[state::kEast], x[state::kSpeed], x[state::kHeading]},
                 node);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> solve_output_files(const Scenario& scenario,
                                                                    const Solution& solution,
                                                                    const PlanReport& report) {
  std::vector<std::pair<std::string, std::string>> files;
  std::string waypoints =
      csv_line(schema::then({column::kNode, column::kTime_s}, schema::uav_state_columns()));
  std::string inputs =
      csv_line(schema::then({column::kNode, column::kTime_s}, schema::input_columns()));
  for (int j = 0; j < solution.num_nodes(); ++j) {
    waypoints += state_row(solution.time_s(j), solution.states.row(j), j);
    inputs += csv_row(
        {solution.time_s(j), solution.inputs(j, input::kAccel), solution.inputs(j, input::kBank)},
        j);
  }
  files.emplace_back(schema::kWaypointsFile, std::move(waypoints));
  files.emplace_back(schema::kInputsFile, std::move(inputs));
  const int num_modelled = static_cast<int>(solution.states.cols()) - state::kNumUav;
  if (num_modelled > 0) {
    std::vector<std::string> columns = {column::kNode, column::kTime_s};
    for (int t = 0; t < num_modelled; ++t) {
      columns.push_back(schema::uncertainty_column(scenario.targets[t].name));
    }
    std::string u = csv_line(columns);
    for (int j = 0; j < solution.num_nodes(); ++j) {
      std::vector<std::string> cells = {std::to_string(j), format_number(solution.time_s(j))};
      for (int t = 0; t < num_modelled; ++t)
        cells.push_back(format_number(solution.states(j, state::uncertainty(t))));
      u += csv_line(cells);
    }
    files.emplace_back(schema::kUncertaintyFile, std::move(u));
  }
  std::string sim = csv_line(schema::then({column::kTime_s}, schema::uav_state_columns()));
  const Trajectory& trajectory = report.simulation;
  for (std::size_t k = 0; k < trajectory.t_s.size(); ++k) {
    sim += state_row(trajectory.t_s[k], trajectory.states.row(static_cast<Eigen::Index>(k)));
  }
  files.emplace_back(schema::kSimulationFile, std::move(sim));
  if (solution.route) {
    std::string route = csv_line({column::kVisit, column::kTarget, column::kTime_s,
                                  column::kNorth_m, column::kEast_m, column::kHeading_rad});
    for (std::size_t k = 0; k < solution.route->visits.size(); ++k) {
      const RouteVisit& v = solution.route->visits[k];
      route += csv_line({std::to_string(k + 1),
                         scenario.targets[static_cast<std::size_t>(v.target)].name,
                         format_number(v.time_s), format_number(v.north_m), format_number(v.east_m),
                         format_number(v.heading_rad)});
    }
    files.emplace_back(schema::kRouteFile, std::move(route));
  }
  files.emplace_back(kSummaryFileName, summary_text(solve_summary(scenario, solution, report)));
  return files;
}

void write_solve_outputs(const std::string& directory, const Scenario& scenario,
                         const Solution& solution, const PlanReport& report) {
  OutputDirectory(directory).write_files(solve_output_files(scenario, solution, report));
}

void write_team_outputs(const std::string& directory, const Scenario& scenario,
                        const Solution& solution, const TeamReport& report) {
  const OutputDirectory team(directory);
  for (int uav = 0; uav < static_cast<int>(solution.team.size()); ++uav) {
    const std::string& name = scenario.team[static_cast<std::size_t>(uav)].name;
    OutputDirectory(directory + "/" + name)
        .write_files(solve_output_files(uav_scenario(scenario, uav), uav_solution(solution, uav),
                                        report.uavs[static_cast<std::size_t>(uav)]));
  }
  team.write_files({{kTeamSummaryFileName, team_summary_text(scenario, solution, report)}});
}

}  // namespace iceplan
