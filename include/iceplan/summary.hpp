// summary.json read back, typed (src/output/summary_json.cpp): what the exporter, a batch's
// table and a multi-start read of a plan or a flight, through one reader that names the file
// and the key of anything malformed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "iceplan/geo.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan {

// What readers of summary.json use, typed. An absent key, or a null (what the writer makes
// of NaN and infinities), is an empty optional; a key of the wrong type is an InputError
// naming the file and the key.
struct SummaryTarget {
  std::string name;
  double north_m = 0.0;
  double east_m = 0.0;
  double drift_north_mps = 0.0;  // 0 when absent
  double drift_east_mps = 0.0;
  std::optional<double> min_distance_m;
  std::optional<double> min_distance_t_s;
  std::optional<long long> overflights;
  std::optional<double> uncertainty_integral;
  std::optional<double> uncertainty_final;

  bool drifts() const { return drift_north_mps != 0.0 || drift_east_mps != 0.0; }
};

// A circle zone as the scenario had it (its kind, centre and drift: the scenario's Zone), with
// its clearance along the plan or the flight.
struct SummaryZone {
  Zone zone;  // radius_m > 0, margin_m >= 0 (0 when absent), drifts 0 when absent
  std::optional<double> min_clearance_m;
  std::optional<bool> violated;
  std::optional<double> violation_m;
  std::optional<double> violation_time_s;
};

struct SummaryVessel {
  double north_m = 0.0;
  double east_m = 0.0;
  double speed_mps = 0.0;  // >= 0
  double course_rad = 0.0;
};

struct SummaryRecovery {
  double radius_m = 0.0;  // > 0
  std::optional<bool> at_end;
  double north_m = 0.0;  // the recovery point: the vessel at the end of the horizon
  double east_m = 0.0;
  std::optional<double> final_distance_m;
  std::optional<double> heading_rad;  // the approach heading, when one was asked
  std::optional<double> final_heading_error_rad;
};

// The horizon a plan was made over: waypoints.csv has `nodes` rows (segments + 1 when the
// summary does not say), from 0 to segments * segment_length_s.
struct SummaryHorizon {
  long long segments = 0;       // >= 1
  double segment_length_s = 0;  // > 0
  std::optional<long long> nodes;
  long long num_nodes() const { return nodes.value_or(segments + 1); }
};

// The field yardstick over all targets (summary.json `field`).
struct SummaryFieldCounts {
  std::optional<long long> observed;      // targets observed within 1/k
  std::optional<long long> route_visits;  // with a route: its visits
};

struct SummaryFile {
  std::string path;
  std::optional<std::string> command;  // "mpc"; absent for iceplan solve
  std::optional<std::string> scenario;
  std::optional<std::string> status;
  std::optional<bool> solved;
  std::optional<long long> iterations;
  std::optional<double> objective_value;
  std::optional<double> max_constraint_violation;
  std::optional<double> wall_time_s;
  std::optional<double> rk4_max_position_deviation_m;
  std::optional<double> accel_effort_m2ps4;
  std::optional<double> bank_effort_rad2;
  std::optional<double> path_length_m;
  std::optional<double> overflight_radius_m;
  std::optional<SummaryHorizon> horizon;
  std::optional<double> flown_duration_s;  // iceplan mpc: how long the flight lasted
  std::vector<SummaryTarget> targets;  // empty when absent; each entry has name, north_m, east_m
  std::optional<SummaryFieldCounts> field;
  std::optional<GeoReference> geo;  // origin_lat_deg and origin_lon_deg required in it
  std::vector<SummaryZone> zones;   // empty when absent
  std::optional<SummaryVessel> vessel;
  std::optional<SummaryRecovery> recovery;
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

}  // namespace iceplan
