// The CSV files of iceplan's output directories (docs/outputs.md): their names and column names,
// one spelling for every writer (output/writers.cpp, mpc/mpc_writers.cpp) and reader
// (export/plan_directory.cpp), so that a renamed column cannot leave a reader behind.
#pragma once

#include <string>
#include <vector>

namespace iceplan::csv_schema {

// iceplan solve.
inline constexpr const char* kWaypointsFile = "waypoints.csv";
inline constexpr const char* kInputsFile = "inputs.csv";
inline constexpr const char* kUncertaintyFile = "uncertainty.csv";  // uncertainty objective
inline constexpr const char* kSimulationFile = "simulation.csv";
inline constexpr const char* kRouteFile = "route.csv";  // initial_guess: route
// iceplan mpc.
inline constexpr const char* kFlownFile = "flown.csv";
inline constexpr const char* kOpenLoopFile = "open_loop.csv";
inline constexpr const char* kPlansFile = "plans.csv";
inline constexpr const char* kMpcLogFile = "mpc_log.csv";

namespace column {
inline constexpr const char* kNode = "node";
inline constexpr const char* kTime_s = "t_s";
// The UAV's state and inputs, named as the model orders them (iceplan/dynamics.hpp).
inline constexpr const char* kNorth_m = "north_m";
inline constexpr const char* kEast_m = "east_m";
inline constexpr const char* kSpeed_mps = "speed_mps";
inline constexpr const char* kHeading_rad = "heading_rad";
inline constexpr const char* kAccel_mps2 = "accel_mps2";
inline constexpr const char* kBank_rad = "bank_rad";
// route.csv.
inline constexpr const char* kVisit = "visit";
inline constexpr const char* kTarget = "target";
// plans.csv.
inline constexpr const char* kPlan = "plan";
inline constexpr const char* kStep = "step";
// mpc_log.csv (and kStep, kTime_s).
inline constexpr const char* kStatus = "status";
inline constexpr const char* kSolved = "solved";
inline constexpr const char* kAttempts = "attempts";
inline constexpr const char* kIterations = "iterations";
inline constexpr const char* kSolveWall_ms = "solve_wall_ms";
inline constexpr const char* kWarmStart = "warm_start";
inline constexpr const char* kRetried = "retried";
inline constexpr const char* kFallback = "fallback";
inline constexpr const char* kFlownPlan = "flown_plan";
inline constexpr const char* kColdStatus = "cold_status";  // with --compare-cold
inline constexpr const char* kColdIterations = "cold_iterations";
inline constexpr const char* kColdSolveWall_ms = "cold_solve_wall_ms";
}  // namespace column

// A target's uncertainty, and in flown.csv and open_loop.csv its true position.
inline std::string uncertainty_column(const std::string& target) { return "U_" + target; }
inline std::string target_north_column(const std::string& target) { return target + "_north_m"; }
inline std::string target_east_column(const std::string& target) { return target + "_east_m"; }

// The UAV's states N, E, V, psi in the model's order (state::kNorth .. state::kHeading), and its
// inputs a, phi (input::kAccel, input::kBank).
inline const std::vector<std::string>& uav_state_columns() {
  static const std::vector<std::string> columns = {column::kNorth_m, column::kEast_m,
                                                   column::kSpeed_mps, column::kHeading_rad};
  return columns;
}
inline const std::vector<std::string>& input_columns() {
  static const std::vector<std::string> columns = {column::kAccel_mps2, column::kBank_rad};
  return columns;
}

// A header's columns: `leading`, then `more` (the UAV's states, its inputs).
inline std::vector<std::string> then(std::vector<std::string> leading,
                                     const std::vector<std::string>& more) {
  leading.insert(leading.end(), more.begin(), more.end());
  return leading;
}

}  // namespace iceplan::csv_schema
