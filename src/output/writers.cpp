#include "iceplan/writers.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

#include "iceplan/errors.hpp"
#include "output/csv.hpp"
#include "output/summary_json.hpp"
#include "text.hpp"

namespace iceplan {
namespace fs = std::filesystem;

namespace {

// Writes `content` to `tmp`; false, with `tmp` removed, when it could not be written whole.
bool write_whole_file(const fs::path& tmp, const std::string& content) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << content;
  out.close();
  if (out) return true;
  std::error_code ignored;
  fs::remove(tmp, ignored);
  return false;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  const fs::path final_path(path);
  const fs::path tmp(path + ".tmp");
  std::error_code ec;
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) {
    throw InputError("cannot write '" + path + "': directory '" + parent.string() +
                     "' does not exist");
  }
  if (!write_whole_file(tmp, content)) throw OutputError("cannot write '" + tmp.string() + "'");
  fs::rename(tmp, final_path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw OutputError("cannot rename '" + tmp.string() + "' into '" + path + "': " + ec.message());
  }
}

OutputDirectory::OutputDirectory(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const fs::path dir(path_);
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw InputError("output directory '" + path_ + "' exists and is not a directory");
    }
    const bool owned = fs::exists(dir / kMarker, ec);
    const bool empty = fs::is_empty(dir, ec);
    if (!owned && !empty) {
      throw InputError("output directory '" + path_ +
                       "' is not empty and was not written by iceplan; choose another with "
                       "--out or remove it");
    }
  } else {
    fs::create_directories(dir, ec);
    if (ec) {
      throw OutputError("cannot create output directory '" + path_ + "': " + ec.message());
    }
  }
  std::ofstream marker(dir / kMarker);
  marker << "This directory was written by iceplan; its files may be overwritten by iceplan.\n";
  if (!marker) throw OutputError("cannot write into output directory '" + path_ + "'");
}

void OutputDirectory::write_files(
    const std::vector<std::pair<std::string, std::string>>& name_and_content) const {
  const fs::path dir(path_);
  std::vector<std::pair<fs::path, fs::path>> staged;
  auto discard = [&] {
    std::error_code ignored;
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, ignored);
  };
  for (const auto& [name, content] : name_and_content) {
    const fs::path final_path = dir / name;
    const fs::path tmp = dir / ("." + name + ".tmp");
    if (!write_whole_file(tmp, content)) {
      discard();
      throw OutputError("cannot write '" + final_path.string() + "'");
    }
    staged.emplace_back(tmp, final_path);
  }
  for (const auto& [tmp, final_path] : staged) {
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) {
      discard();
      throw OutputError("cannot rename into '" + final_path.string() + "': " + ec.message());
    }
  }
}

namespace {

// A row of numbers, after the node's index when it has one.
std::string csv_row(std::initializer_list<double> values, int node = -1) {
  std::vector<std::string> cells;
  if (node >= 0) cells.push_back(std::to_string(node));
  for (const double v : values) cells.push_back(format_number(v));
  return csv_line(cells);
}

nlohmann::json summary_json(const Scenario& scenario, const Solution& solution,
                            const PlanReport& report) {
  const SolveSummary& s = solution.summary;
  nlohmann::json j = scenario_summary_json(scenario);
  j["initial_guess"] = to_string(scenario.initial_guess);
  j["status"] = s.status;
  j["status_message"] = s.status_message;
  j["solved"] = s.solved;
  j["iterations"] = s.iterations;
  j["objective_value"] = s.objective_value;
  j["max_constraint_violation"] = s.max_constraint_violation;
  j["wall_time_s"] = s.wall_time_s;
  j["ipopt_cpu_time_s"] = s.ipopt_cpu_time_s;
  j["function_evaluation_cpu_time_s"] = s.function_evaluation_cpu_time_s;
  j["evaluation_wall_time_s"] = s.evaluation_wall_time_s;
  j["num_variables"] = s.num_variables;
  j["num_constraints"] = s.num_constraints;
  j["jacobian_nonzeros"] = s.jacobian_nonzeros;
  j["hessian_nonzeros"] = s.hessian_nonzeros;
  j["linear_solver"] = {{"name", s.linear_solver},
                        {"structured_factorizations", s.structured_factorizations},
                        {"mumps_factorizations", s.mumps_factorizations},
                        {"factorization_wall_time_s", s.factorization_wall_time_s},
                        {"solve_wall_time_s", s.linear_solve_wall_time_s},
                        {"fell_back_to_mumps", s.linear_solver_fell_back},
                        {"fallback_after_factorizations", s.fallback_after_factorizations},
                        {"fallback_reason", s.fallback_reason}};
  j["rk4_max_position_deviation_m"] = report.rk4_max_position_deviation_m;
  j["overflight_radius_m"] = report.overflight_radius_m;
  j["accel_effort_m2ps4"] = report.accel_effort;
  j["bank_effort_rad2"] = report.bank_effort;
  j["path_length_m"] = report.path_length_m;
  add_targets_and_world_json(j, scenario, report.targets);
  return j;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> solve_output_files(const Scenario& scenario,
                                                                    const Solution& solution,
                                                                    const PlanReport& report) {
  std::vector<std::pair<std::string, std::string>> files;
  std::string waypoints = "node,t_s,north_m,east_m,speed_mps,heading_rad\n";
  std::string inputs = "node,t_s,accel_mps2,bank_rad\n";
  for (int j = 0; j < solution.num_nodes(); ++j) {
    const auto x = solution.states.row(j);
    waypoints += csv_row({solution.time_s(j), x[0], x[1], x[2], x[3]}, j);
    inputs += csv_row({solution.time_s(j), solution.inputs(j, 0), solution.inputs(j, 1)}, j);
  }
  files.emplace_back("waypoints.csv", std::move(waypoints));
  files.emplace_back("inputs.csv", std::move(inputs));
  const int num_modelled = static_cast<int>(solution.states.cols()) - state::kNumUav;
  if (num_modelled > 0) {
    std::vector<std::string> header = {"node", "t_s"};
    for (int t = 0; t < num_modelled; ++t) header.push_back("U_" + scenario.targets[t].name);
    std::string u = csv_line(header);
    for (int j = 0; j < solution.num_nodes(); ++j) {
      std::vector<std::string> cells = {std::to_string(j), format_number(solution.time_s(j))};
      for (int t = 0; t < num_modelled; ++t)
        cells.push_back(format_number(solution.states(j, state::uncertainty(t))));
      u += csv_line(cells);
    }
    files.emplace_back("uncertainty.csv", std::move(u));
  }
  std::string sim = "t_s,north_m,east_m,speed_mps,heading_rad\n";
  const Trajectory& trajectory = report.simulation;
  for (std::size_t k = 0; k < trajectory.t_s.size(); ++k) {
    const auto x = trajectory.states.row(static_cast<Eigen::Index>(k));
    sim += csv_row({trajectory.t_s[k], x[0], x[1], x[2], x[3]});
  }
  files.emplace_back("simulation.csv", std::move(sim));
  files.emplace_back("summary.json", summary_json(scenario, solution, report).dump(2) + "\n");
  return files;
}

void write_solve_outputs(const std::string& directory, const Scenario& scenario,
                         const Solution& solution, const PlanReport& report) {
  OutputDirectory(directory).write_files(solve_output_files(scenario, solution, report));
}

}  // namespace iceplan
