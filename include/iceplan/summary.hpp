// summary.json as one typed record (src/output/summary_json.cpp): what iceplan solve and
// iceplan mpc write (docs/outputs.md) is a SummaryFile that the one writer turns into the file,
// and what the exporter, a batch's table and a multi-start read of a plan or a flight is the
// same record, through one reader that names the file and the key of anything malformed. The
// key names are src/output/summary_json.hpp's; no other code spells them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "iceplan/geo.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

// An absent key, or a null (what the writer makes of NaN and infinities), reads as an empty
// optional; a key of the wrong type is an InputError naming the file and the key. The writer
// writes the shared part and the part of the command that wrote the file (`command`: "mpc", or
// absent for iceplan solve) whole, an empty optional as null; the objects and entries marked
// "when ..." only when present.

// A position in degrees too: the same point of the tangent plane (iceplan/geo.hpp), as the
// exporters place it; only for a geo-referenced scenario.
struct SummaryDegrees {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

struct SummaryWeights {
  double target = 0.0;
  double accel = 0.0;
  double bank = 0.0;
  double min_bank_share = 0.0;
  std::optional<double> bank_used;  // iceplan solve: the weight the NLP used (SolveSummary)
};

struct SummaryStart {
  double north_m = 0.0;
  double east_m = 0.0;
  std::optional<SummaryDegrees> degrees;
  double speed_mps = 0.0;
  double heading_rad = 0.0;
};

// A target as the scenario had it (its name, position at t = 0 and drift: the scenario's
// Target), with how the plan or the flight passed it. summary.json carries neither the target's
// uncertainty model nor its exponential_k: read back, they are Target's defaults.
struct SummaryTarget {
  Target target;                          // drifts 0 when absent
  std::optional<SummaryDegrees> degrees;  // at t = 0
  std::optional<double> min_distance_m;
  std::optional<double> min_distance_t_s;
  std::optional<long long> overflights;
  std::optional<double> uncertainty_integral;
  std::optional<double> uncertainty_final;
  std::optional<double> flown_min_distance_m;
  std::optional<double> sensor_footprint_m;  // 1/k
  std::optional<bool> observed;              // flown_min_distance_m <= 1/k
  // iceplan solve with objective.observe_routed: the plan's visit row for it (written only then).
  std::optional<double> required_visit_t_s;
  std::optional<double> required_visit_radius_m;
};

// A circle zone as the scenario had it (its kind, centre and drift: the scenario's Zone), with
// its clearance along the plan or the flight.
struct SummaryZone {
  Zone zone;  // radius_m > 0, margin_m >= 0 (0 when absent), drifts 0 when absent
  std::optional<SummaryDegrees> degrees;  // of the centre at t = 0
  std::optional<double> min_clearance_m;  // along the flown path
  std::optional<double> min_clearance_t_s;
  // Over the plan's nodes and collocation points, to radius_m +- margin_m (the NLP's circle).
  std::optional<double> planned_min_clearance_m;
  std::optional<bool> violated;
  std::optional<double> violation_m;
  std::optional<double> violation_time_s;
};

struct SummaryVessel {
  double north_m = 0.0;  // at t = 0
  double east_m = 0.0;
  std::optional<SummaryDegrees> degrees;
  double speed_mps = 0.0;  // >= 0
  double course_rad = 0.0;
};

// The recovery as the scenario asked for it (its radius and approach heading: the scenario's
// Recovery), with where the plan or the flight ended against it.
struct SummaryRecovery {
  // radius_m > 0. heading_tolerance_rad is written only beside heading_rad (Recovery's default
  // when absent); within_s, the online planner's, is not written.
  Recovery recovery;
  std::optional<bool> at_end;
  double north_m = 0.0;  // the recovery point: the vessel at the end of the horizon
  double east_m = 0.0;
  std::optional<SummaryDegrees> degrees;
  std::optional<double> final_distance_m;
  // When the scenario asks for an approach heading (recovery.heading_rad): the final heading's
  // error.
  std::optional<double> final_heading_error_rad;
};

// The horizon a plan was made over: waypoints.csv has `nodes` rows (segments + 1 when the
// summary does not say), from 0 to segments * segment_length_s.
struct SummaryHorizon {
  long long segments = 0;           // >= 1
  double segment_length_s = 0;      // > 0
  std::optional<std::string> mesh;  // iceplan solve: uniform | refined
  std::optional<long long> nodes;   // when refined
  long long num_nodes() const { return nodes.value_or(segments + 1); }
};

// The field yardstick over all targets, along the flown path (summary.json `field`).
struct SummaryFieldCounts {
  std::optional<long long> observed;      // targets observed within 1/k
  std::optional<long long> route_visits;  // when a route started the plan: its visits
  std::optional<long long> targets;
  std::optional<long long> overflown;
  std::optional<double> uncertainty_integral;
  std::optional<double> route_start_uncertainty_integral;  // when a route started the plan
};

struct SummaryWind {
  double north_mps = 0.0;
  double east_mps = 0.0;
};

// What the planner's model knows of the world.
struct SummaryPlanner {
  std::string targets;  // constant_velocity | stationary
  std::string wind;     // known | none
};

// iceplan solve: the KKT factorizations of the solve (src/kkt/).
struct SummaryLinearSolver {
  std::string name;  // structured | mumps
  long long structured_factorizations = 0;
  long long mumps_factorizations = 0;
  double factorization_wall_time_s = 0.0;
  double solve_wall_time_s = 0.0;
  bool fell_back_to_mumps = false;
  long long fallback_after_factorizations = 0;
  std::string fallback_reason;
};

// iceplan solve with solver.target_windows: where each modelled target was modelled.
struct SummaryTargetWindows {
  struct Window {
    std::string target;
    double from_s = 0.0;
    double to_s = 0.0;  // <= from_s: never modelled
  };
  std::vector<Window> windows;
  long long widenings = 0;
  double mean_targets_per_node = 0.0;
  long long max_targets_per_node = 0;
};

// iceplan solve with initial_guess: route: the tour its start flew (iceplan/route_types.hpp,
// with the targets by name).
struct SummaryRoute {
  struct Visit {
    std::string name;
    double t_s = 0.0;
    double north_m = 0.0;
    double east_m = 0.0;
  };
  struct Skip {
    std::string name;
    std::string why;
  };
  double cruise_airspeed_mps = 0.0;
  double turn_radius_m = 0.0;
  double tour_length_m = 0.0;
  double tour_time_s = 0.0;
  double length_lower_bound_m = 0.0;
  double gap_to_bound = 0.0;
  bool returns_to_vessel = false;
  long long reachable_alone = 0;
  double estimated_uncertainty_integral = 0.0;
  double planning_time_s = 0.0;
  std::vector<Visit> visits;
  std::vector<Skip> skipped;
};

// One start of a multi-start, as its `iceplan solve` child process ended.
struct StartOutcome {
  int index = 0;
  std::string initial_guess;  // the scenario's own ("straight", "collocation") or "turn"
  double heading_change_rad = 0.0;
  int exit_code = -1;                 // -1 when it did not exit normally
  std::string signal;                 // what ended it ("SIGSEGV"), "" when it exited (null)
  std::optional<std::string> status;  // from its summary.json; absent when it wrote none
  std::optional<long long> iterations;
  std::optional<double> objective_value;
  double wall_time_s = 0.0;  // from spawn to exit
  bool passed = false;       // exit 0: Optimal or Acceptable, re-simulated, outputs written
};

// iceplan solve with solver.starts > 1: every start, and the one whose files these are.
struct SummaryStarts {
  long long count = 0;
  long long jobs = 0;  // run at a time
  long long kept = 0;  // the kept start's index
  double wall_time_s = 0.0;
  std::vector<StartOutcome> runs;
};

// iceplan mpc: the fallbacks flown, by kind.
struct SummaryFallbacks {
  long long previous_plan = 0;
  long long straight_level = 0;
  long long total = 0;
};

// iceplan mpc: the solve wall times of the steps that called Ipopt.
struct SummarySolveTimes {
  double median_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
};

// iceplan mpc: what went wrong at a step and what was done.
struct SummaryEvent {
  long long step = 0;
  double t_s = 0.0;
  std::string event;
};

// The `command` of a summary.json that iceplan mpc wrote.
inline constexpr const char* kSummaryCommandMpc = "mpc";

struct SummaryFile {
  std::string path;  // where it was read from; not written

  // Written by both commands.
  std::optional<std::string> iceplan_version;
  std::optional<std::string> scenario;
  std::optional<std::string> scenario_file;
  std::optional<std::string> objective;
  std::optional<SummaryWeights> weights;
  std::optional<std::string> hessian;
  std::optional<SummaryHorizon> horizon;
  std::optional<SummaryStart> start;
  std::optional<std::string> status;
  std::optional<bool> solved;
  std::optional<long long> iterations;  // iceplan mpc: summed over the flight
  std::optional<double> wall_time_s;    // iceplan mpc: the solves', summed over the flight
  std::optional<double> overflight_radius_m;
  std::optional<double> path_length_m;
  std::optional<double> accel_effort_m2ps4;
  std::optional<double> bank_effort_rad2;
  std::vector<SummaryTarget> targets;  // each entry has name, north_m, east_m
  std::optional<SummaryFieldCounts> field;
  std::optional<SummaryWind> wind;
  std::optional<SummaryPlanner> planner;
  std::optional<GeoReference> geo;      // when geo-referenced; origin_lat_deg and origin_lon_deg
  std::vector<SummaryZone> zones;       // when the scenario has zones (empty when absent)
  std::optional<SummaryVessel> vessel;  // when the scenario has one
  std::optional<SummaryRecovery> recovery;  // when the scenario asks for one

  // Written by iceplan solve only.
  std::optional<std::string> initial_guess;
  std::optional<std::string> status_message;
  std::optional<double> objective_value;
  std::optional<double> max_constraint_violation;
  std::optional<double> ipopt_cpu_time_s;
  std::optional<double> function_evaluation_cpu_time_s;
  std::optional<double> evaluation_wall_time_s;
  std::optional<long long> num_variables;
  std::optional<long long> num_constraints;
  std::optional<long long> jacobian_nonzeros;
  std::optional<long long> hessian_nonzeros;
  std::optional<SummaryLinearSolver> linear_solver;
  std::optional<double> rk4_max_position_deviation_m;
  std::optional<CoarseSolve> coarse_to_fine;           // when solver.coarse_to_fine ran
  std::optional<MeshRefinement> mesh_refinement;       // when horizon.mesh: refined
  std::optional<SummaryTargetWindows> target_windows;  // when solver.target_windows
  std::optional<SummaryRoute> route;                   // when a route started the plan
  std::optional<SummaryStarts> starts;                 // when a multi-start made the plan

  // Written by iceplan mpc only.
  std::optional<std::string> command;  // "mpc"; absent for iceplan solve
  std::optional<MpcSettings> mpc;
  std::optional<long long> steps;
  std::optional<double> flown_duration_s;  // how long the flight lasted
  std::optional<long long> failures;
  std::optional<long long> failed_attempts;
  std::optional<long long> retries;
  std::optional<SummaryFallbacks> fallbacks;
  std::optional<long long> warm_steps;
  std::optional<long long> reroutes;
  std::optional<SummarySolveTimes> solve_time_ms;
  std::optional<double> iterations_median;
  std::vector<SummaryEvent> events;

  bool is_mpc() const { return command == kSummaryCommandMpc; }
};

// Reads `path`; InputError when it is missing, not a JSON object, or has a key of the wrong type
// or a value out of its range (a zone's radius <= 0, an unknown zone kind).
SummaryFile read_summary(const std::string& path);

// The same for a summary.json that a run may not have written (a batch's runs): absent (both
// empty), read, or what is wrong with it as read_summary says it.
struct SummaryRead {
  std::optional<SummaryFile> summary;
  std::string problem;
};
SummaryRead read_summary_if_present(const std::string& path);

// A team plan's record for a batch row (its directory holds team_summary.json): the first UAV's
// summary.json with the team's status, counts and times, its yardstick the team's (targets
// observed and overflown once each, the team's int U dt, the UAVs' paths summed, the worst
// flown deviation). Absent (both empty) when the directory holds no team plan.
SummaryRead read_team_run_summary(const std::string& directory);

}  // namespace iceplan
