// The CSV files of iceplan's output directories (docs/outputs.md): their names and column names,
// one spelling for every writer (output/writers.cpp, mpc/mpc_writers.cpp, batch/summary_table.cpp)
// and reader (export/plan_directory.cpp), so that a renamed column cannot leave a reader behind.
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

// The summary table of iceplan batch (summary.csv and summary.md: docs/outputs.md, "iceplan
// batch"), one row per run: the run and its scenario (from run.json), then the run's
// summary.json through its typed record, in this order; after the axes' columns and before the
// per-target and per-zone ones.
inline constexpr const char* kBatchSummaryFile = "summary.csv";
inline constexpr const char* kBatchSummaryMarkdownFile = "summary.md";
namespace batch_column {
inline constexpr const char* kRun = "run";
inline constexpr const char* kRunDir = "run_dir";
inline constexpr const char* kObjective = "objective";
inline constexpr const char* kWeightTarget = "weight_target";
inline constexpr const char* kWeightAccel = "weight_accel";
inline constexpr const char* kWeightBank = "weight_bank";
inline constexpr const char* kHessian = "hessian";
inline constexpr const char* kHorizonSegments = "horizon_segments";
inline constexpr const char* kHorizonSegmentLength_s = "horizon_segment_length_s";
inline constexpr const char* kNumTargets = "num_targets";
inline constexpr const char* kOutcome = "outcome";
inline constexpr const char* kExitCode = "exit_code";
inline constexpr const char* kSignal = "signal";
inline constexpr const char* kStatus = "status";
inline constexpr const char* kIterations = "iterations";
inline constexpr const char* kObjectiveValue = "objective_value";
inline constexpr const char* kMaxConstraintViolation = "max_constraint_violation";
inline constexpr const char* kSolveWall_ms = "solve_wall_ms";
inline constexpr const char* kRunWall_ms = "run_wall_ms";
inline constexpr const char* kOverhead_ms = "overhead_ms";
inline constexpr const char* kRk4MaxPositionDeviation_m = "rk4_max_position_deviation_m";
inline constexpr const char* kAccelEffort_m2ps4 = "accel_effort_m2ps4";
inline constexpr const char* kBankEffort_rad2 = "bank_effort_rad2";
inline constexpr const char* kPathLength_m = "path_length_m";
inline constexpr const char* kOverflightRadius_m = "overflight_radius_m";
inline constexpr const char* kTargetsOverflown = "targets_overflown";
inline constexpr const char* kTargetsObserved = "targets_observed";
inline constexpr const char* kRouteVisits = "route_visits";
inline constexpr const char* kOverflightsTotal = "overflights_total";
inline constexpr const char* kMinDistanceWorst_m = "min_distance_worst_m";
inline constexpr const char* kMinDistanceMean_m = "min_distance_mean_m";
inline constexpr const char* kUncertaintyIntegralTotal_s = "uncertainty_integral_total_s";
inline constexpr const char* kUncertaintyFinalTotal = "uncertainty_final_total";
// Per target and per zone of the runs: <target>/<metric>, zone_<zone>_<metric>.
inline constexpr const char* kTargetMinDistance_m = "min_distance_m";
inline constexpr const char* kTargetMinDistanceTime_s = "min_distance_t_s";
inline constexpr const char* kTargetOverflights = "overflights";
inline constexpr const char* kTargetUncertaintyIntegral_s = "uncertainty_integral_s";
inline constexpr const char* kTargetUncertaintyFinal = "uncertainty_final";
inline constexpr const char* kZoneMinClearance_m = "min_clearance_m";
inline constexpr const char* kZoneViolated = "violated";
// With a vessel in any run: the distance from the plan's end to the vessel.
inline constexpr const char* kFinalVesselDistance_m = "final_vessel_distance_m";
}  // namespace batch_column

inline std::string target_metric_column(const std::string& target, const char* metric) {
  return target + "/" + metric;
}
inline std::string zone_metric_column(const std::string& zone, const char* metric) {
  return "zone_" + zone + "_" + metric;
}

// A header's columns: `leading`, then `more` (the UAV's states, its inputs).
inline std::vector<std::string> then(std::vector<std::string> leading,
                                     const std::vector<std::string>& more) {
  leading.insert(leading.end(), more.begin(), more.end());
  return leading;
}

}  // namespace iceplan::csv_schema
