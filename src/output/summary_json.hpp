// summary.json of `iceplan solve` and `iceplan mpc` (docs/outputs.md), owned here: its key
// names, the one record both commands fill (SummaryFile, iceplan/summary.hpp) with the parts
// they share (what was planned, the yardstick per target, the world the plan was made for) and
// solve's own, the one writer of that record and its one reader. mpc's own part
// (mpc/mpc_writers.cpp) is filled into the same record; no code outside src/output/ spells a key.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "iceplan/summary.hpp"
#include "iceplan/team.hpp"

namespace iceplan {

inline constexpr const char* kSummaryFileName = "summary.json";

namespace summary_key {

// Written by both commands.
inline constexpr const char* kIceplanVersion = "iceplan_version";
inline constexpr const char* kScenario = "scenario";
inline constexpr const char* kScenarioFile = "scenario_file";
inline constexpr const char* kObjective = "objective";
inline constexpr const char* kWeights = "weights";
inline constexpr const char* kHessian = "hessian";
inline constexpr const char* kHorizon = "horizon";
inline constexpr const char* kStart = "start";
inline constexpr const char* kStatus = "status";
inline constexpr const char* kSolved = "solved";
inline constexpr const char* kIterations = "iterations";
inline constexpr const char* kWallTime_s = "wall_time_s";
inline constexpr const char* kOverflightRadius_m = "overflight_radius_m";
inline constexpr const char* kPathLength_m = "path_length_m";
inline constexpr const char* kAccelEffort_m2ps4 = "accel_effort_m2ps4";
inline constexpr const char* kBankEffort_rad2 = "bank_effort_rad2";
inline constexpr const char* kTargets = "targets";
inline constexpr const char* kWind = "wind";
inline constexpr const char* kPlanner = "planner";
inline constexpr const char* kGeo = "geo";  // only for a geo-referenced scenario
// Circle zones and the vessel recovery (docs/outputs.md): only when the scenario has them.
inline constexpr const char* kZones = "zones";
inline constexpr const char* kVessel = "vessel";
inline constexpr const char* kRecovery = "recovery";

// Written by iceplan solve only.
inline constexpr const char* kInitialGuess = "initial_guess";
inline constexpr const char* kStatusMessage = "status_message";
inline constexpr const char* kObjectiveValue = "objective_value";
inline constexpr const char* kMaxConstraintViolation = "max_constraint_violation";
inline constexpr const char* kIpoptCpuTime_s = "ipopt_cpu_time_s";
inline constexpr const char* kFunctionEvaluationCpuTime_s = "function_evaluation_cpu_time_s";
inline constexpr const char* kEvaluationWallTime_s = "evaluation_wall_time_s";
inline constexpr const char* kNumVariables = "num_variables";
inline constexpr const char* kNumConstraints = "num_constraints";
inline constexpr const char* kJacobianNonzeros = "jacobian_nonzeros";
inline constexpr const char* kHessianNonzeros = "hessian_nonzeros";
inline constexpr const char* kRk4MaxPositionDeviation_m = "rk4_max_position_deviation_m";
// The KKT factorizations of the solve (src/kkt/), an object of these members.
inline constexpr const char* kLinearSolver = "linear_solver";
inline constexpr const char* kLinearSolverName = "name";
inline constexpr const char* kStructuredFactorizations = "structured_factorizations";
inline constexpr const char* kMumpsFactorizations = "mumps_factorizations";
inline constexpr const char* kFactorizationWallTime_s = "factorization_wall_time_s";
inline constexpr const char* kLinearSolveWallTime_s = "solve_wall_time_s";
inline constexpr const char* kFellBackToMumps = "fell_back_to_mumps";
inline constexpr const char* kFallbackAfterFactorizations = "fallback_after_factorizations";
inline constexpr const char* kFallbackReason = "fallback_reason";
// solver.coarse_to_fine's first solve, an object of these members (only when it ran).
inline constexpr const char* kCoarseToFine = "coarse_to_fine";
inline constexpr const char* kCoarseSegments = "coarse_segments";
inline constexpr const char* kCoarseStatus = "coarse_status";
inline constexpr const char* kCoarseIterations = "coarse_iterations";
inline constexpr const char* kFineIterations = "fine_iterations";
inline constexpr const char* kCoarseFactorizations = "coarse_factorizations";
inline constexpr const char* kCoarseWallTime_s = "coarse_wall_time_s";
inline constexpr const char* kFineStartedFromCoarse = "fine_started_from_coarse";
// A multi-start (solver.starts > 1), an object of these members; each entry of runs has
// kIndex, kInitialGuess, kHeadingChange_rad, kExitCode, kSignal, kStatus, kIterations,
// kObjectiveValue, kWallTime_s and kPassed.
inline constexpr const char* kStarts = "starts";
inline constexpr const char* kCount = "count";
inline constexpr const char* kKept = "kept";
inline constexpr const char* kJobs = "jobs";
inline constexpr const char* kRuns = "runs";
inline constexpr const char* kIndex = "index";
inline constexpr const char* kHeadingChange_rad = "heading_change_rad";
inline constexpr const char* kExitCode = "exit_code";
inline constexpr const char* kSignal = "signal";
inline constexpr const char* kPassed = "passed";

// Written by iceplan mpc only.
inline constexpr const char* kCommand = "command";
inline constexpr const char* kMpc = "mpc";
inline constexpr const char* kSteps = "steps";
inline constexpr const char* kFlownDuration_s = "flown_duration_s";
inline constexpr const char* kFailures = "failures";
inline constexpr const char* kFailedAttempts = "failed_attempts";
inline constexpr const char* kRetries = "retries";
inline constexpr const char* kFallbacks = "fallbacks";
inline constexpr const char* kWarmSteps = "warm_steps";
inline constexpr const char* kReroutes = "reroutes";
inline constexpr const char* kSolveTime_ms = "solve_time_ms";
inline constexpr const char* kIterationsMedian = "iterations_median";
inline constexpr const char* kEvents = "events";

// Inside the objects above.
namespace weights {
inline constexpr const char* kTarget = "target";
inline constexpr const char* kAccel = "accel";
inline constexpr const char* kBank = "bank";
// objective.min_bank_share, and the bank weight the NLP used with it (iceplan solve; null from
// iceplan mpc, whose re-plans each have their own).
inline constexpr const char* kMinBankShare = "min_bank_share";
inline constexpr const char* kBankUsed = "bank_used";
}  // namespace weights
namespace horizon {
inline constexpr const char* kSegments = "segments";
inline constexpr const char* kSegmentLength_s = "segment_length_s";
// iceplan solve only: the plan's mesh (uniform | refined) and, when refined, its node count
// (segments + 1 otherwise; waypoints.csv has one row per node, at its t_s).
inline constexpr const char* kMesh = "mesh";
inline constexpr const char* kNodes = "nodes";
}  // namespace horizon
// horizon.mesh: refined, an object of these members; each entry of passes has kKind, kSegments,
// kShortest_s, kLongest_s, kStatus, kIterations, kWallTime_s, kMaxDeviation_m and
// kWorstSegmentError_m.
namespace mesh_refinement {
inline constexpr const char* kObject = "mesh_refinement";
inline constexpr const char* kTolerance_m = "tolerance_m";
inline constexpr const char* kMaxPasses = "max_passes";
inline constexpr const char* kWithinTolerance = "within_tolerance";
inline constexpr const char* kStopReason = "stop_reason";
inline constexpr const char* kReturnedPass = "returned_pass";
inline constexpr const char* kPasses = "passes";
inline constexpr const char* kKind = "kind";  // first | refined | windows | refined+windows
inline constexpr const char* kSegments = "segments";
inline constexpr const char* kShortest_s = "shortest_s";
inline constexpr const char* kLongest_s = "longest_s";
inline constexpr const char* kStatus = "status";
inline constexpr const char* kIterations = "iterations";
inline constexpr const char* kWallTime_s = "wall_time_s";
inline constexpr const char* kMaxDeviation_m = "max_deviation_m";
inline constexpr const char* kWorstSegmentError_m = "worst_segment_error_m";
}  // namespace mesh_refinement
// solver.target_windows, an object of these members; windows has one {from_s, to_s} per
// modelled target (to_s <= from_s: never modelled).
namespace target_windows {
inline constexpr const char* kObject = "target_windows";
inline constexpr const char* kWindows = "windows";
inline constexpr const char* kTarget = "target";
inline constexpr const char* kFrom_s = "from_s";
inline constexpr const char* kTo_s = "to_s";
inline constexpr const char* kWidenings = "widenings";
inline constexpr const char* kMeanTargetsPerNode = "mean_targets_per_node";
inline constexpr const char* kMaxTargetsPerNode = "max_targets_per_node";
}  // namespace target_windows
// Every position is written as north_m/east_m and, when the scenario has geo:, also as
// lat_deg/lon_deg: the same point of the tangent plane (iceplan/geo.hpp), as the exporters
// place it.
namespace start {
inline constexpr const char* kNorth_m = "north_m";
inline constexpr const char* kEast_m = "east_m";
inline constexpr const char* kLat_deg = "lat_deg";  // only for a geo-referenced scenario
inline constexpr const char* kLon_deg = "lon_deg";
inline constexpr const char* kSpeed_mps = "speed_mps";
inline constexpr const char* kHeading_rad = "heading_rad";
}  // namespace start
namespace target {  // an entry of targets
inline constexpr const char* kName = "name";
inline constexpr const char* kNorth_m = "north_m";  // at t = 0
inline constexpr const char* kEast_m = "east_m";
inline constexpr const char* kLat_deg = "lat_deg";  // only for a geo-referenced scenario
inline constexpr const char* kLon_deg = "lon_deg";
inline constexpr const char* kDriftNorth_mps = "drift_north_mps";
inline constexpr const char* kDriftEast_mps = "drift_east_mps";
inline constexpr const char* kMinDistance_m = "min_distance_m";
inline constexpr const char* kMinDistanceTime_s = "min_distance_t_s";
inline constexpr const char* kOverflights = "overflights";
inline constexpr const char* kUncertaintyIntegral = "uncertainty_integral";
inline constexpr const char* kUncertaintyFinal = "uncertainty_final";
inline constexpr const char* kFlownMinDistance_m = "flown_min_distance_m";
inline constexpr const char* kSensorFootprint_m = "sensor_footprint_m";  // 1/k
inline constexpr const char* kObserved = "observed";  // flown_min_distance_m <= 1/k
// Only with a visit row (objective.observe_routed).
inline constexpr const char* kRequiredVisitTime_s = "required_visit_t_s";
inline constexpr const char* kRequiredVisitRadius_m = "required_visit_radius_m";
}  // namespace target
// The field yardstick over all targets, along the flown path (an object of these members).
inline constexpr const char* kField = "field";
namespace field {
inline constexpr const char* kObserved = "observed";
inline constexpr const char* kOverflown = "overflown";
inline constexpr const char* kTargets = "targets";
inline constexpr const char* kRouteVisits = "route_visits";  // with a route: its count
inline constexpr const char* kUncertaintyIntegral = "uncertainty_integral";
inline constexpr const char* kRouteStartUncertaintyIntegral = "route_start_uncertainty_integral";
}  // namespace field
// iceplan solve with initial_guess: route: the tour its start flew (an object of these members).
inline constexpr const char* kRoute = "route";
namespace route {
inline constexpr const char* kCruiseAirspeed_mps = "cruise_airspeed_mps";
inline constexpr const char* kTurnRadius_m = "turn_radius_m";
inline constexpr const char* kTourLength_m = "tour_length_m";
inline constexpr const char* kTourTime_s = "tour_time_s";
inline constexpr const char* kLengthLowerBound_m = "length_lower_bound_m";
inline constexpr const char* kGapToBound = "gap_to_bound";
inline constexpr const char* kReturnsToVessel = "returns_to_vessel";
inline constexpr const char* kReachableAlone = "reachable_alone";
inline constexpr const char* kEstimatedUncertaintyIntegral = "estimated_uncertainty_integral";
inline constexpr const char* kPlanningTime_s = "planning_time_s";
inline constexpr const char* kVisits = "visits";    // entries: kName, kTime_s, north_m, east_m
inline constexpr const char* kSkipped = "skipped";  // entries: kName, kWhy
inline constexpr const char* kName = "name";
inline constexpr const char* kTime_s = "t_s";
inline constexpr const char* kWhy = "why";
}  // namespace route
namespace wind {
inline constexpr const char* kNorth_mps = "north_mps";
inline constexpr const char* kEast_mps = "east_mps";
}  // namespace wind
namespace planner {
inline constexpr const char* kTargets = "targets";
inline constexpr const char* kWind = "wind";
}  // namespace planner
namespace geo {
inline constexpr const char* kOriginLat_deg = "origin_lat_deg";
inline constexpr const char* kOriginLon_deg = "origin_lon_deg";
inline constexpr const char* kOriginAlt_m = "origin_alt_m";
inline constexpr const char* kAltitude_m = "altitude_m";
}  // namespace geo
namespace zone {  // an entry of zones
inline constexpr const char* kName = "name";
inline constexpr const char* kKind = "kind";        // kKeepOut | kKeepIn
inline constexpr const char* kCentre = "centre";    // kCentreFixed | kCentreVessel
inline constexpr const char* kNorth_m = "north_m";  // the centre at t = 0
inline constexpr const char* kEast_m = "east_m";
inline constexpr const char* kLat_deg = "lat_deg";  // only for a geo-referenced scenario
inline constexpr const char* kLon_deg = "lon_deg";
inline constexpr const char* kRadius_m = "radius_m";
inline constexpr const char* kMargin_m = "margin_m";  // the planner's inflation of the radius
inline constexpr const char* kDriftNorth_mps = "drift_north_mps";
inline constexpr const char* kDriftEast_mps = "drift_east_mps";
inline constexpr const char* kMinClearance_m = "min_clearance_m";  // along the flown path
inline constexpr const char* kMinClearanceTime_s = "min_clearance_t_s";
// Over the plan's nodes and collocation points, to radius_m +- margin_m (the NLP's circle).
inline constexpr const char* kPlannedMinClearance_m = "planned_min_clearance_m";
inline constexpr const char* kViolated = "violated";
inline constexpr const char* kViolation_m = "violation_m";
inline constexpr const char* kViolationTime_s = "violation_time_s";
// The values of kind and centre.
inline constexpr const char* kKeepOut = "keep_out";
inline constexpr const char* kKeepIn = "keep_in";
inline constexpr const char* kCentreFixed = "fixed";
inline constexpr const char* kCentreVessel = "vessel";  // moves with the vessel
}  // namespace zone
namespace vessel {
inline constexpr const char* kNorth_m = "north_m";  // at t = 0
inline constexpr const char* kEast_m = "east_m";
inline constexpr const char* kLat_deg = "lat_deg";  // only for a geo-referenced scenario
inline constexpr const char* kLon_deg = "lon_deg";
inline constexpr const char* kSpeed_mps = "speed_mps";
inline constexpr const char* kCourse_rad = "course_rad";  // from north towards east
}  // namespace vessel
namespace recovery {
inline constexpr const char* kRadius_m = "radius_m";
inline constexpr const char* kAtEnd = "at_end";
inline constexpr const char* kNorth_m = "north_m";  // the vessel at the end of the horizon
inline constexpr const char* kEast_m = "east_m";
inline constexpr const char* kLat_deg = "lat_deg";  // only for a geo-referenced scenario
inline constexpr const char* kLon_deg = "lon_deg";
inline constexpr const char* kFinalDistance_m = "final_distance_m";
// Only with an approach heading (recovery.heading_rad).
inline constexpr const char* kHeading_rad = "heading_rad";
inline constexpr const char* kHeadingTolerance_rad = "heading_tolerance_rad";
inline constexpr const char* kFinalHeadingError_rad = "final_heading_error_rad";
}  // namespace recovery
namespace mpc {
inline constexpr const char* kDuration_s = "duration_s";
inline constexpr const char* kReplanEvery_s = "replan_every_s";
inline constexpr const char* kTargetUpdateEvery_s = "target_update_every_s";
inline constexpr const char* kWarmStart = "warm_start";
inline constexpr const char* kMaxCpuTime_s = "max_cpu_time_s";
inline constexpr const char* kInjectFailuresAtSteps = "inject_failures_at_steps";
inline constexpr const char* kReroute = "reroute";
inline constexpr const char* kReports = "reports";  // [{target, at_s}]
inline constexpr const char* kReportTarget = "target";
inline constexpr const char* kReportAt_s = "at_s";
}  // namespace mpc
namespace fallbacks {
inline constexpr const char* kPreviousPlan = "previous_plan";
inline constexpr const char* kStraightLevel = "straight_level";
inline constexpr const char* kTotal = "total";
}  // namespace fallbacks
namespace solve_time {  // solve_time_ms
inline constexpr const char* kMedian = "median";
inline constexpr const char* kP95 = "p95";
inline constexpr const char* kMax = "max";
}  // namespace solve_time
namespace event {  // an entry of events
inline constexpr const char* kStep = "step";
inline constexpr const char* kTime_s = "t_s";
inline constexpr const char* kEvent = "event";
}  // namespace event

}  // namespace summary_key

// The yardstick of a plan or a flight, scored the same way for both commands.
struct SummaryYardstick {
  double overflight_radius_m;
  double path_length_m;
  double accel_effort;                            // sum of a^2 at the node times
  double bank_effort;                             // sum of phi^2 at the node times
  const std::vector<TargetReport>& targets;       // one per target of the scenario, in its order
  const std::vector<ZoneReport>& zones;           // one per zone of the scenario, in its order
  std::optional<double> final_vessel_distance_m;  // with a vessel
  std::optional<double> final_heading_error_rad;  // with recovery.heading_rad
  double end_time_s;  // of the plan or the flight: where the recovery point is
};

// The part both commands write: iceplan_version, scenario, scenario_file, objective, weights,
// hessian, horizon, start; overflight_radius_m, path_length_m, the two efforts and targets
// (each target's position and drift with its yardstick values); wind, planner and, when the
// scenario is geo-referenced, geo (and every position in degrees too); zones (each with its
// clearance), vessel and recovery when the scenario has them.
SummaryFile shared_summary(const Scenario& scenario, const SummaryYardstick& yardstick);

// The whole summary.json of iceplan solve: the shared part and the solve's own.
SummaryFile solve_summary(const Scenario& scenario, const Solution& solution,
                          const PlanReport& report);

// The record as JSON (what summary_text writes), and as the file's text.
nlohmann::json to_json(const SummaryFile& summary);
std::string summary_text(const SummaryFile& summary);

// team_summary.json of `iceplan solve` with a team (uavs:): the team's yardstick beside each
// UAV's own one-UAV file set in <out>/<name>/ (docs/outputs.md). Written only, never read back:
// every UAV's summary.json is the one the exporters and figures read.
inline constexpr const char* kTeamSummaryFileName = "team_summary.json";
namespace team_key {
inline constexpr const char* kScenario = "scenario";
inline constexpr const char* kStatus = "status";
inline constexpr const char* kSolved = "solved";
inline constexpr const char* kIterations = "iterations";
inline constexpr const char* kObjectiveValue = "objective_value";
inline constexpr const char* kWallTime_s = "wall_time_s";
inline constexpr const char* kSeparation_m = "separation_m";
inline constexpr const char* kUavs = "uavs";  // entries: the members below
inline constexpr const char* kName = "name";
inline constexpr const char* kDirectory = "directory";  // of its file set, relative to the file
inline constexpr const char* kObserved = "observed";    // targets: its own flight's, or the team's
inline constexpr const char* kOverflown = "overflown";
inline constexpr const char* kPathLength_m = "path_length_m";
inline constexpr const char* kRk4MaxPositionDeviation_m = "rk4_max_position_deviation_m";
inline constexpr const char* kRouteVisits = "route_visits";
inline constexpr const char* kTeam = "team";  // an object of the members here and below
inline constexpr const char* kTargets = "targets";
inline constexpr const char* kUncertaintyIntegral = "uncertainty_integral";
inline constexpr const char* kRouteStartUncertaintyIntegral = "route_start_uncertainty_integral";
inline constexpr const char* kMinSeparation_m = "min_separation_m";
inline constexpr const char* kMinSeparationTime_s = "min_separation_t_s";
inline constexpr const char* kSeparationViolated = "separation_violated";
// Entries of targets: kName, these, kUncertaintyIntegral and uncertainty_final.
inline constexpr const char* kObservedBy = "observed_by";                   // UAV names
inline constexpr const char* kOverflownBy = "overflown_by";                 // UAV names
inline constexpr const char* kFlownMinDistance_m = "flown_min_distance_m";  // by UAV name
inline constexpr const char* kUncertaintyFinal = "uncertainty_final";
// iceplan mpc's (status Flight_Completed; solved: every step had its own plan): at the top,
inline constexpr const char* kCommand = "command";  // "mpc"; absent for iceplan solve's
inline constexpr const char* kSteps = "steps";
inline constexpr const char* kFailures = "failures";  // steps whose solve gave no plan
inline constexpr const char* kInjectUavFailuresAtSteps = "inject_uav_failures_at_steps";
// and in each uavs entry, beside its observed, overflown and path_length_m:
inline constexpr const char* kFallbacksPreviousPlan = "fallbacks_previous_plan";
inline constexpr const char* kFallbacksStraightLevel = "fallbacks_straight_level";
inline constexpr const char* kPlansLost = "plans_lost";
}  // namespace team_key

// A UAV's entry of uavs, as either command writes it: a member absent from one command's file is
// one the other fills.
struct TeamUavEntry {
  std::string name;  // also the directory of its file set
  int observed = 0;  // by its own flight
  int overflown = 0;
  double path_length_m = 0.0;
  struct Plan {  // iceplan solve's
    double rk4_max_position_deviation_m = 0.0;
    std::optional<std::size_t> route_visits;  // null without a route
  };
  std::optional<Plan> plan;
  struct Flight {  // iceplan mpc's
    int fallbacks_previous_plan = 0;
    int fallbacks_straight_level = 0;
    int plans_lost = 0;
  };
  std::optional<Flight> flight;
};
nlohmann::json team_uav_entry(const TeamUavEntry& uav);

std::string team_summary_text(const Scenario& scenario, const Solution& solution,
                              const TeamReport& report);
// Its team object and targets list (iceplan mpc's team_summary.json has the same).
void put_team_yardstick(nlohmann::json& j, const Scenario& scenario, const TeamReport& report);

// `text`, a summary.json read from `path` (named in errors), as read_summary reads it: what
// summary_text wrote reads back to a record that summary_text writes to the same text.
SummaryFile parse_summary(const std::string& text, const std::string& path);

}  // namespace iceplan
