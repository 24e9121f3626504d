// Exporting a plan to the systems operators fly and look with: QGroundControl missions
// (.plan, PX4 and ArduPilot), MAVLink waypoint files (QGC WPL 110), GeoJSON (QGIS) and KML
// (Google Earth). The stages, each a plain function tested alone:
//
//   output directory --read_plan_directory--> ExportPlan      local north/east, SI units
//   ExportPlan + Thinning --thin_nodes--> kept node indices
//   ExportPlan + GeoReference --make_geo_mission--> GeoMission  WGS84 (GeographicLib)
//   GeoMission + MissionOptions --mavlink_mission_items--> the items an autopilot flies
//   GeoMission + MissionOptions --qgc_plan_text | waypoint_file_text | geojson_text |
//                                kml_text--> file text
//
// The inner stages (thin_nodes, the zone outlines, the MAVLink items and their constants, the
// geo-reference's checks) are declared beside their code in src/export/'s private headers.
//
// Every error a user can fix (no geo origin, a partial directory, a bad option) is an
// InputError whose message names the file or option and what to do.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/geo.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/summary.hpp"

namespace iceplan {

// North/east become WGS84 through iceplan/geo.hpp, as everywhere in iceplan. The exporters carry
// altitudes separately (see GeoMission), so only the horizontal positions come from there.

// ---- A plan's output directory -------------------------------------------------------------

struct PlanNode {
  double t_s = 0.0;
  double north_m = 0.0;
  double east_m = 0.0;
  double speed_mps = 0.0;
  double heading_rad = 0.0;    // from north towards east
  std::vector<double> extras;  // one value per ExportPlan::extra_columns
};

struct ExportPlan {
  std::string directory;
  std::string scenario;   // summary.json "scenario"
  std::string path_file;  // where the nodes came from: "waypoints.csv" or "flown.csv"
  // Per-node values besides the state, in file order: accel_mps2, bank_rad (inputs.csv),
  // U_<target> (uncertainty.csv), or whatever else flown.csv carries.
  std::vector<std::string> extra_columns;
  std::vector<PlanNode> nodes;      // at least two
  std::vector<Target> targets;      // summary.json "targets"
  std::optional<GeoReference> geo;  // summary.json "geo", when the scenario had a geo: section
  std::vector<Zone> zones;          // summary.json "zones"; none in a plan without them
  std::optional<SummaryRecovery> recovery;  // where the vessel will be at the horizon's end
};

// Reads summary.json and the path: waypoints.csv (with inputs.csv and uncertainty.csv when
// present), or flown.csv (an online flight) when there is no waypoints.csv. Throws InputError
// naming the missing or malformed file.
ExportPlan read_plan_directory(const std::string& directory);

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

// ---- The geo-referenced mission ------------------------------------------------------------

struct MissionWaypoint {
  std::size_t node_index = 0;  // into ExportPlan::nodes
  PlanNode node;
  GeoPoint position;  // height_m: origin_alt_m + altitude_m, the constant flight altitude
};

struct MissionTarget {
  Target target;
  GeoPoint position;            // at the first waypoint's time; height_m: origin_alt_m
  std::vector<GeoPoint> track;  // when it drifts: positions at the first and last node time
};

struct MissionZone {
  Zone zone;
  double t_s = 0.0;               // the time the centre and outline show: the first waypoint's
  GeoPoint centre;                // height_m: origin_alt_m
  std::vector<GeoPoint> outline;  // zone_outline at t_s; height_m: origin_alt_m
};

struct MissionRecovery {
  SummaryRecovery recovery;
  double t_s = 0.0;   // the end of the plan (the last node's time)
  GeoPoint position;  // height_m: origin_alt_m
};

struct GeoMission {
  std::string name;  // the scenario's
  std::string path_file;
  GeoReference geo;
  std::size_t num_plan_nodes = 0;
  std::vector<std::string> extra_columns;
  std::vector<MissionWaypoint> waypoints;  // the kept nodes, in flight order
  std::vector<MissionTarget> targets;
  std::vector<MissionZone> zones;  // every zone, moving ones included
  std::optional<MissionRecovery> recovery;
};

GeoMission make_geo_mission(const ExportPlan& plan, const GeoReference& geo,
                            const Thinning& thinning);

// ---- Mission options (the MAVLink items: src/export/mission_items.hpp) ---------------------

inline constexpr double kDefaultSpeedStep_mps = 1.0;
inline constexpr double kDefaultAcceptance_m = 10.0;
// PX4's mission storage (NUM_MISSIONS_SUPPORTED: 500 items in current releases, 256 in early
// ones): the vehicle refuses an upload of more, and QGroundControl does not check beforehand.
inline constexpr std::size_t kPx4MaxMissionItems = 500;

// --end: what the vehicle does after the last waypoint.
enum class MissionEnd {
  kLoiter,          // NAV_LOITER_UNLIM at the last waypoint, until the pilot takes over
  kReturnToLaunch,  // NAV_RETURN_TO_LAUNCH: home, or the nearest rally point (the recovery)
};
// --altitude-frame: what the waypoints' altitude is measured from.
enum class AltitudeFrame {
  kRelative,  // MAV_FRAME_GLOBAL_RELATIVE_ALT: altitude_m above home, where the vehicle armed
  kAmsl,      // MAV_FRAME_GLOBAL: origin_alt_m + altitude_m above mean sea level
};

// How the mission is to be flown: the options of iceplan export besides the format.
struct MissionOptions {
  double speed_step_mps = kDefaultSpeedStep_mps;            // --speed-step-mps
  MissionEnd end = MissionEnd::kLoiter;                     // --end
  AltitudeFrame altitude_frame = AltitudeFrame::kRelative;  // --altitude-frame
  double acceptance_m = kDefaultAcceptance_m;               // --acceptance-m: NAV_WAYPOINT's param2
  std::size_t max_items = kPx4MaxMissionItems;              // --max-items
};

// "loiter" | "rtl" and "relative" | "amsl"; InputError naming the flag and listing them
// otherwise.
MissionEnd parse_mission_end(const std::string& text);
AltitudeFrame parse_altitude_frame(const std::string& text);
const char* to_string(MissionEnd end);
const char* to_string(AltitudeFrame frame);

// InputError naming the flag unless speed_step_mps is finite and >= 0, acceptance_m finite
// and > 0, and max_items >= 1.
void validate_mission_options(const MissionOptions& options);

// ---- Formats -------------------------------------------------------------------------------

enum class ExportFormat { kQgcPlan, kWaypointFile, kGeoJson, kKml };

// "qgc", "wpl", "geojson", "kml"; InputError listing them otherwise.
ExportFormat parse_export_format(const std::string& name);
// mission.plan, mission.waypoints, mission.geojson, mission.kml; for UAV `uav` of a team,
// mission_<uav>.plan etc.
std::string default_export_file_name(ExportFormat format, const std::string& uav = "");

// Whether the format carries MAVLink mission items (and so --max-items and --acceptance-m).
bool carries_mission_items(ExportFormat format);

std::string qgc_plan_text(const GeoMission& mission, const MissionOptions& options);
std::string waypoint_file_text(const GeoMission& mission, const MissionOptions& options);
std::string geojson_text(const GeoMission& mission, const MissionOptions& options);
std::string kml_text(const GeoMission& mission, const MissionOptions& options);

// The file's text, after validate_mission_options and, for the MAVLink formats,
// require_within_item_limit (src/export/mission_items.hpp): InputError before anything is
// written.
std::string export_text(const GeoMission& mission, ExportFormat format,
                        const MissionOptions& options);

// What the operator should know about a file of `format` (one line each, no prefix): waypoints
// closer than the acceptance radius, zones left out of the geofence because they move, zones
// and the recovery point a WPL file cannot carry.
std::vector<std::string> export_warnings(const GeoMission& mission, ExportFormat format,
                                         const MissionOptions& options);

// Where an export's mission file goes, and when iceplan may replace a file already there: the
// rule of output directories (iceplan never overwrites a file it did not write) for one file
// (src/export/mission_file.cpp).

// Lists, one name a line, the mission files iceplan wrote into a plan directory that is not
// iceplan's own (one without OutputDirectory's marker, e.g. a copy of a plan's files).
inline constexpr const char* kExportRecordFile = ".iceplan-exports";

struct MissionFileDestination {
  std::string plan_directory;
  std::string output;  // -o FILE; "" for plan_directory/mission.<ext>
  ExportFormat format = ExportFormat::kQgcPlan;
  bool force = false;  // --force: replace an existing file whoever wrote it
  // A team's UAV (iceplan solve with uavs:): its mission is plan_directory/mission_<uav>.<ext>,
  // its plan the one-UAV file set in plan_directory/<uav>/.
  std::string uav;
};

// The path the mission file will have. Throws InputError, before anything is written, when the
// path is a symbolic link or not a regular file, or holds a file iceplan may not replace: an
// existing -o FILE, or a mission.<ext> in a directory that is not iceplan's and whose record
// does not name it (both allowed with --force).
std::string checked_mission_path(const MissionFileDestination& destination);

// Writes `text` atomically to checked_mission_path(destination) and, in a plan directory that is
// not iceplan's, records the default mission file as iceplan's. Returns the path written.
std::string write_mission_file(const MissionFileDestination& destination, const std::string& text);

}  // namespace iceplan
