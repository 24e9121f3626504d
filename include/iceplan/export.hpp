// Exporting a plan to the systems operators fly and look with: QGroundControl missions
// (.plan, PX4 and ArduPilot), MAVLink waypoint files (QGC WPL 110), GeoJSON (QGIS) and KML
// (Google Earth). The stages, each a plain function tested alone:
//
//   output directory --read_plan_directory--> ExportPlan      local north/east, SI units
//   ExportPlan + Thinning --thin_nodes--> kept node indices
//   ExportPlan + GeoReference --make_geo_mission--> GeoMission  WGS84 (GeographicLib)
//   GeoMission --qgc_plan_text | waypoint_file_text | geojson_text | kml_text--> file text
//
// Every error a user can fix (no geo origin, a partial directory, a bad option) is an
// InputError whose message names the file or option and what to do.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/geo.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan {

// ---- Geo-reference -------------------------------------------------------------------------

// North/east become WGS84 through iceplan/geo.hpp, as everywhere in iceplan. The exporters carry
// altitudes separately (see GeoMission), so only the horizontal positions come from there.

// Throws InputError naming `source` (e.g. "--origin", "summary.json") unless the latitude is
// in [-90, 90], the longitude in [-180, 180], every value finite and the flight altitude at
// least kMinFlightAltitude_m.
void validate_geo_reference(const GeoReference& geo, const std::string& source);

// ---- A plan's output directory -------------------------------------------------------------

struct PlanNode {
  double t_s = 0.0;
  double north_m = 0.0;
  double east_m = 0.0;
  double speed_mps = 0.0;
  double heading_rad = 0.0;    // from north towards east
  std::vector<double> extras;  // one value per ExportPlan::extra_columns
};

struct ExportTarget {
  std::string name;
  double north_m = 0.0;  // at t = 0
  double east_m = 0.0;
  double drift_north_mps = 0.0;
  double drift_east_mps = 0.0;

  bool drifts() const { return drift_north_mps != 0.0 || drift_east_mps != 0.0; }
};

struct ExportPlan {
  std::string directory;
  std::string scenario;   // summary.json "scenario"
  std::string path_file;  // where the nodes came from: "waypoints.csv" or "flown.csv"
  // Per-node values besides the state, in file order: accel_mps2, bank_rad (inputs.csv),
  // U_<target> (uncertainty.csv), or whatever else flown.csv carries.
  std::vector<std::string> extra_columns;
  std::vector<PlanNode> nodes;  // at least two
  std::vector<ExportTarget> targets;
  std::optional<GeoReference> geo;  // summary.json "geo", when the scenario had a geo: section
};

// Reads summary.json and the path: waypoints.csv (with inputs.csv and uncertainty.csv when
// present), or flown.csv (an online flight) when there is no waypoints.csv. Throws InputError
// naming the missing or malformed file.
ExportPlan read_plan_directory(const std::string& directory);

// The lowest flight altitude above the origin an export accepts: a mission at or below its home
// altitude would fly into the ground (or the sea) at every waypoint.
inline constexpr double kMinFlightAltitude_m = 1.0;

// `--origin LAT,LON[,ALT]` and `--altitude-m`, each overriding summary.json's geo.
struct GeoOverride {
  std::optional<double> origin_lat_deg;
  std::optional<double> origin_lon_deg;
  std::optional<double> origin_alt_m;
  std::optional<double> altitude_m;
};

// Parses "LAT,LON" or "LAT,LON,ALT" into `into` (InputError naming the text otherwise).
void parse_origin(const std::string& text, GeoOverride& into);

// summary.json's geo with the overrides applied; validated, each value named as the flag when
// it came from one. Throws InputError naming both ways to give an origin when neither has one.
GeoReference resolve_geo_reference(const ExportPlan& plan, const GeoOverride& override_geo);

// ---- Thinning ------------------------------------------------------------------------------

struct Thinning {
  int every = 1;             // keep nodes 0, N, 2N, ... and always the last
  double tolerance_m = 0.0;  // > 0: Douglas-Peucker within this distance instead of `every`
};

// Throws InputError unless every >= 1 and tolerance_m is finite and >= 0.
void validate_thinning(const Thinning& thinning);

// Indices of the kept nodes, ascending, always with the first and the last.
std::vector<std::size_t> thin_every(std::size_t num_nodes, int every);

// Douglas-Peucker on the north/east plane: every dropped node lies within tolerance_m of the
// kept polyline, and so (the dropped stretch being a connected curve between two kept nodes)
// every point of either polyline lies within tolerance_m of the other.
std::vector<std::size_t> thin_to_tolerance(const std::vector<LocalPoint>& path, double tolerance_m);

std::vector<std::size_t> thin_nodes(const ExportPlan& plan, const Thinning& thinning);

// ---- The geo-referenced mission ------------------------------------------------------------

struct MissionWaypoint {
  std::size_t node_index = 0;  // into ExportPlan::nodes
  PlanNode node;
  GeoPoint position;  // height_m: origin_alt_m + altitude_m, the constant flight altitude
};

struct MissionTarget {
  ExportTarget target;
  GeoPoint position;            // at the first waypoint's time; height_m: origin_alt_m
  std::vector<GeoPoint> track;  // when it drifts: positions at the first and last node time
};

struct GeoMission {
  std::string name;  // the scenario's
  std::string path_file;
  GeoReference geo;
  std::size_t num_plan_nodes = 0;
  std::vector<std::string> extra_columns;
  std::vector<MissionWaypoint> waypoints;  // the kept nodes, in flight order
  std::vector<MissionTarget> targets;
};

GeoMission make_geo_mission(const ExportPlan& plan, const GeoReference& geo,
                            const Thinning& thinning);

// ---- MAVLink mission items (shared by .plan and WPL) ---------------------------------------

inline constexpr int kMavCmdNavWaypoint = 16;         // MAV_CMD_NAV_WAYPOINT
inline constexpr int kMavCmdDoChangeSpeed = 178;      // MAV_CMD_DO_CHANGE_SPEED
inline constexpr int kMavFrameGlobal = 0;             // MAV_FRAME_GLOBAL (AMSL altitude)
inline constexpr int kMavFrameMission = 2;            // MAV_FRAME_MISSION (not a position)
inline constexpr int kMavFrameGlobalRelativeAlt = 3;  // altitude above home
inline constexpr int kMavTypeFixedWing = 1;           // MAV_TYPE_FIXED_WING
inline constexpr int kMavAutopilotPx4 = 12;           // MAV_AUTOPILOT_PX4

inline constexpr double kDefaultSpeedStep_mps = 1.0;

struct MavlinkMissionItem {
  int command = kMavCmdNavWaypoint;
  int frame = kMavFrameGlobalRelativeAlt;
  std::array<double, 7> params{};  // param1..4, x = lat, y = lon, z = alt; NaN = unset
  bool auto_continue = true;
};

// One NAV_WAYPOINT per mission waypoint (the first is the start), and a DO_CHANGE_SPEED to the
// planned speed after the first waypoint and after every later one whose planned speed differs
// from the last commanded by more than speed_step_mps (the last waypoint ends the mission and
// gets none). A DO item takes effect when the preceding waypoint is reached.
std::vector<MavlinkMissionItem> mavlink_mission_items(const GeoMission& mission,
                                                      double speed_step_mps);

// ---- Formats -------------------------------------------------------------------------------

enum class ExportFormat { kQgcPlan, kWaypointFile, kGeoJson, kKml };

// "qgc", "wpl", "geojson", "kml"; InputError listing them otherwise.
ExportFormat parse_export_format(const std::string& name);
// mission.plan, mission.waypoints, mission.geojson, mission.kml
const char* default_export_file_name(ExportFormat format);

std::string qgc_plan_text(const GeoMission& mission, double speed_step_mps);
std::string waypoint_file_text(const GeoMission& mission, double speed_step_mps);
std::string geojson_text(const GeoMission& mission);
std::string kml_text(const GeoMission& mission);

std::string export_text(const GeoMission& mission, ExportFormat format, double speed_step_mps);

}  // namespace iceplan
