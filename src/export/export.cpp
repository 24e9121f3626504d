// The geo-referenced mission and its four file formats. Formats are built from one
// GeoMission, so a .plan, a .waypoints, a .geojson and a .kml of one export show the same
// waypoints at the same places.
#include "iceplan/export.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <utility>

#include "export/geo_reference.hpp"
#include "export/mission_items.hpp"
#include "export/thinning.hpp"
#include "export/zones.hpp"
#include "iceplan/errors.hpp"
#include "output/summary_json.hpp"
#include "spelling.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

// --format's spelling of each format (a spelling table, spelling.hpp) and the file it writes
// by default.
struct ExportFormatSpelling {
  const char* text;
  ExportFormat value;
  const char* file_name;
};
constexpr ExportFormatSpelling kExportFormats[] = {
    {"qgc", ExportFormat::kQgcPlan, "mission.plan"},
    {"wpl", ExportFormat::kWaypointFile, "mission.waypoints"},
    {"geojson", ExportFormat::kGeoJson, "mission.geojson"},
    {"kml", ExportFormat::kKml, "mission.kml"},
};

// The planner's north/east is a horizontal frame and its altitude a separate constant, so
// every horizontal position (the UAV's and the targets') comes from the tangent plane through
// the origin: a node straight above a target in the plan is straight above it on the map.
GeoPoint horizontal_position(const GeoReference& geo, double north_m, double east_m,
                             double height_m) {
  GeoPoint point = to_geodetic(geo, {north_m, east_m, 0.0});
  point.height_m = height_m;
  return point;
}

double flight_height_m(const GeoReference& geo) { return geo.origin_alt_m + geo.altitude_m; }

double heading_deg(double heading_rad) {
  double degrees = std::fmod(heading_rad * 180.0 / std::numbers::pi, 360.0);
  if (degrees < 0.0) degrees += 360.0;
  return degrees;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// "lon,lat[,alt]": the coordinate order of KML (and of GeoJSON's arrays).
std::string kml_coordinate(const GeoPoint& point, bool with_height) {
  std::string text = format_number(point.longitude_deg);
  text += ',';
  text += format_number(point.latitude_deg);
  if (with_height) {
    text += ',';
    text += format_number(point.height_m);
  }
  return text;
}

// RFC 7946 §3.1.1: longitude first.
nlohmann::ordered_json geojson_position(const GeoPoint& point) {
  return nlohmann::ordered_json::array({point.longitude_deg, point.latitude_deg});
}

// As summary.json spells them.
const char* zone_kind_name(ZoneKind kind) {
  return kind == ZoneKind::kKeepIn ? summary_key::zone::kKeepIn : summary_key::zone::kKeepOut;
}

// A placemark's kind (the GeoJSON's `kind`) as KML extended data: an attribute in QGIS and in
// ogr2ogr's output.
std::string kml_kind(const char* kind) {
  return std::string(R"(<ExtendedData><Data name="kind"><value>)") + kind +
         "</value></Data></ExtendedData>";
}

nlohmann::ordered_json geojson_feature(nlohmann::ordered_json geometry,
                                       nlohmann::ordered_json properties) {
  return {{"type", "Feature"},
          {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

}  // namespace

GeoMission make_geo_mission(const ExportPlan& plan, const GeoReference& geo,
                            const Thinning& thinning) {
  validate_geo_reference(geo, "geo-reference");
  if (plan.nodes.size() < 2) {
    throw InputError(plan.directory + ": a path needs at least two nodes");
  }
  GeoMission mission;
  mission.name = plan.scenario;
  mission.path_file = plan.path_file;
  mission.geo = geo;
  mission.num_plan_nodes = plan.nodes.size();
  mission.extra_columns = plan.extra_columns;
  for (const std::size_t index : thin_nodes(plan, thinning)) {
    const PlanNode& node = plan.nodes[index];
    mission.waypoints.push_back(
        {index, node, horizontal_position(geo, node.north_m, node.east_m, flight_height_m(geo))});
  }
  const double t_first_s = plan.nodes.front().t_s;
  const double t_last_s = plan.nodes.back().t_s;
  for (const Target& target : plan.targets) {
    auto at = [&](double t_s) {
      return horizontal_position(geo, target.north_m + target.drift_north_mps * t_s,
                                 target.east_m + target.drift_east_mps * t_s, geo.origin_alt_m);
    };
    MissionTarget placed{target, at(t_first_s), {}};
    if (target.drifts()) placed.track = {at(t_first_s), at(t_last_s)};
    mission.targets.push_back(std::move(placed));
  }
  for (const Zone& zone : plan.zones) {
    const double north_m = zone.north_m + zone.drift_north_mps * t_first_s;
    const double east_m = zone.east_m + zone.drift_east_mps * t_first_s;
    MissionZone placed{
        zone, t_first_s, horizontal_position(geo, north_m, east_m, geo.origin_alt_m), {}};
    for (const LocalPoint& vertex : zone_outline(north_m, east_m, zone.radius_m)) {
      placed.outline.push_back(
          horizontal_position(geo, vertex.north_m, vertex.east_m, geo.origin_alt_m));
    }
    mission.zones.push_back(std::move(placed));
  }
  if (plan.recovery) {
    mission.recovery = MissionRecovery{
        *plan.recovery, t_last_s,
        horizontal_position(geo, plan.recovery->north_m, plan.recovery->east_m, geo.origin_alt_m)};
  }
  return mission;
}

// The .plan format as QGroundControl writes and reads it: docs.qgroundcontrol.com, "Plan File
// Format" (docs/en/qgc-dev-guide/file_formats/plan.md), checked against the source of
// mavlink/qgroundcontrol: PlanMasterController (fileType "Plan", version 1, groundStation;
// mission, geoFence and rallyPoints objects required), MissionController::save and
// _loadJsonMissionFileV2 (mission version 2; plannedHomePosition [lat, lon, AMSL alt] and
// items arrays, firmwareType and vehicleType numbers, cruiseSpeed, hoverSpeed,
// globalPlanAltitudeMode), MissionItem::save/load (type "SimpleItem", frame, command,
// autoContinue bool, doJumpId, params: 7 values, null for NaN) and SimpleMissionItem::save
// (AltitudeMode, Altitude, AMSLAltAboveTerrain on items with a coordinate; AltitudeMode 1 is
// QGroundControlQmlGlobal::AltitudeModeRelative). QGroundControl's JSON objects are sorted by
// key and indented by 4, as nlohmann::json writes them here.
//
// Zones and the recovery point: the geoFence and rallyPoints sections as GeoFenceController,
// QGCFenceCircle/QGCMapCircle and RallyPointController save and load them: geoFence version 2
// with circles [{circle: {center: [lat, lon], radius}, inclusion, version 1}] and polygons;
// rallyPoints version 2 with points [[lat, lon, alt]], the altitude relative to home (what
// RallyPointManager sends as MAV_FRAME_GLOBAL_RELATIVE_ALT).
std::string qgc_plan_text(const GeoMission& mission, const MissionOptions& options) {
  // QGroundControlQmlGlobal::AltMode: AltitudeModeRelative 1, AltitudeModeAbsolute 2.
  const int altitude_mode = options.altitude_frame == AltitudeFrame::kAmsl ? 2 : 1;
  nlohmann::json items = nlohmann::json::array();
  int sequence = 1;  // 0 is the planned home position
  for (const MavlinkMissionItem& item : mavlink_mission_items(mission, options)) {
    nlohmann::json params = nlohmann::json::array();
    for (const double value : item.params) {
      params.push_back(std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value));
    }
    nlohmann::json saved = {{"type", "SimpleItem"},    {"frame", item.frame},
                            {"command", item.command}, {"autoContinue", item.auto_continue},
                            {"doJumpId", sequence++},  {"params", params}};
    if (item.command == kMavCmdNavWaypoint || item.command == kMavCmdNavLoiterUnlim) {
      saved["AltitudeMode"] = altitude_mode;
      saved["Altitude"] = item.params[6];
      saved["AMSLAltAboveTerrain"] = nullptr;  // QGroundControl: no terrain query made
    }
    items.push_back(std::move(saved));
  }
  // The autopilot's geofence is a fixed place; a zone that moves has none, and export_warnings
  // names each one left out. The radius is the real zone's: the margin is the planner's own
  // allowance, and a fence at the inflated radius would breach where the plan is still clear.
  nlohmann::json circles = nlohmann::json::array();
  for (const MissionZone& placed : mission.zones) {
    if (placed.zone.is_moving()) continue;
    circles.push_back({{"circle",
                        {{"center", {placed.centre.latitude_deg, placed.centre.longitude_deg}},
                         {"radius", placed.zone.radius_m}}},
                       {"inclusion", placed.zone.kind == ZoneKind::kKeepIn},
                       {"version", 1}});
  }
  nlohmann::json rally_points = nlohmann::json::array();
  if (mission.recovery) {
    const GeoPoint& point = mission.recovery->position;
    rally_points.push_back({point.latitude_deg, point.longitude_deg, mission.geo.altitude_m});
  }
  const MissionWaypoint& start = mission.waypoints.front();
  const double cruise_mps = start.node.speed_mps;
  const nlohmann::json plan = {
      {"fileType", "Plan"},
      {"version", 1},
      // QGroundControl only checks that this is a string; the format's documentation and
      // QGroundControl's own files name QGroundControl.
      {"groundStation", "QGroundControl"},
      {"mission",
       {{"version", 2},
        {"firmwareType", kMavAutopilotPx4},
        {"vehicleType", kMavTypeFixedWing},
        {"cruiseSpeed", cruise_mps},
        {"hoverSpeed", cruise_mps},
        {"globalPlanAltitudeMode", altitude_mode},
        {"plannedHomePosition",
         {start.position.latitude_deg, start.position.longitude_deg, mission.geo.origin_alt_m}},
        {"items", items}}},
      {"geoFence", {{"circles", circles}, {"polygons", nlohmann::json::array()}, {"version", 2}}},
      {"rallyPoints", {{"points", rally_points}, {"version", 2}}}};
  return plan.dump(4) + "\n";
}

// The plain-text mission of mavlink.io/en/file_formats ("Mission Plain-Text File Format"):
// "QGC WPL 110", then one tab-separated line per item: INDEX CURRENT FRAME COMMAND PARAM1..4
// LAT LON ALT AUTOCONTINUE. Item 0 is the home position (QGroundControl's
// MissionController::_loadTextMissionFile: "planned home position is already in position 0"),
// with an absolute altitude.
std::string waypoint_file_text(const GeoMission& mission, const MissionOptions& options) {
  auto line = [](int index, bool current, int frame, int command,
                 const std::array<double, 7>& params, bool auto_continue) {
    std::string text = std::to_string(index) + "\t" + (current ? "1" : "0") + "\t" +
                       std::to_string(frame) + "\t" + std::to_string(command);
    // An unset parameter is 0 here: "nan" is not a number every reader of this format takes.
    for (const double value : params) {
      text += '\t';
      text += format_number(std::isnan(value) ? 0.0 : value);
    }
    return text + "\t" + (auto_continue ? "1" : "0") + "\n";
  };
  const MissionWaypoint& start = mission.waypoints.front();
  std::string text = "QGC WPL 110\n";
  text += line(0, true, kMavFrameGlobal, kMavCmdNavWaypoint,
               {0.0, 0.0, 0.0, 0.0, start.position.latitude_deg, start.position.longitude_deg,
                mission.geo.origin_alt_m},
               true);
  int index = 1;
  for (const MavlinkMissionItem& item : mavlink_mission_items(mission, options)) {
    text += line(index++, false, item.frame, item.command, item.params, item.auto_continue);
  }
  return text;
}

// GeoJSON (RFC 7946): positions are [longitude, latitude] in WGS84. One LineString for the
// path, one Point per waypoint with the plan's values (the last one with the mission's end),
// one Point per target and, for a drifting target, a LineString of its track over the plan;
// one Polygon per zone (its outline, moving zones too) and a Point for the recovery. `kind`
// tells the features apart in QGIS and in ogr2ogr's -where.
std::string geojson_text(const GeoMission& mission, const MissionOptions& options) {
  using Json = nlohmann::ordered_json;
  Json features = Json::array();
  Json path = Json::array();
  for (const MissionWaypoint& waypoint : mission.waypoints) {
    path.push_back(geojson_position(waypoint.position));
  }
  features.push_back(geojson_feature({{"type", "LineString"}, {"coordinates", path}},
                                     {{"kind", "path"},
                                      {"scenario", mission.name},
                                      {"source", mission.path_file},
                                      {"waypoints", mission.waypoints.size()},
                                      {"plan_nodes", mission.num_plan_nodes},
                                      {"altitude_m", mission.geo.altitude_m},
                                      {"origin_lat_deg", mission.geo.origin_lat_deg},
                                      {"origin_lon_deg", mission.geo.origin_lon_deg},
                                      {"origin_alt_m", mission.geo.origin_alt_m}}));
  for (std::size_t w = 0; w < mission.waypoints.size(); ++w) {
    const MissionWaypoint& waypoint = mission.waypoints[w];
    const PlanNode& node = waypoint.node;
    Json properties = {{"kind", "node"},
                       {"waypoint", w},
                       {"node", waypoint.node_index},
                       {"t_s", node.t_s},
                       {"north_m", node.north_m},
                       {"east_m", node.east_m},
                       {"altitude_m", mission.geo.altitude_m},
                       {"speed_mps", node.speed_mps},
                       {"heading_rad", node.heading_rad},
                       {"heading_deg", heading_deg(node.heading_rad)}};
    for (std::size_t e = 0; e < mission.extra_columns.size() && e < node.extras.size(); ++e) {
      // NaN is not JSON: an unknown value is null.
      properties[mission.extra_columns[e]] =
          std::isfinite(node.extras[e]) ? Json(node.extras[e]) : Json(nullptr);
    }
    if (w + 1 == mission.waypoints.size()) properties["mission_end"] = to_string(options.end);
    features.push_back(geojson_feature(
        {{"type", "Point"}, {"coordinates", geojson_position(waypoint.position)}}, properties));
  }
  for (const MissionTarget& placed : mission.targets) {
    const Target& target = placed.target;
    features.push_back(
        geojson_feature({{"type", "Point"}, {"coordinates", geojson_position(placed.position)}},
                        {{"kind", "target"},
                         {"name", target.name},
                         {"t_s", mission.waypoints.front().node.t_s},
                         {"north_m", target.north_m},
                         {"east_m", target.east_m},
                         {"drift_north_mps", target.drift_north_mps},
                         {"drift_east_mps", target.drift_east_mps}}));
    if (!placed.track.empty()) {
      Json track = Json::array();
      for (const GeoPoint& point : placed.track) track.push_back(geojson_position(point));
      features.push_back(geojson_feature({{"type", "LineString"}, {"coordinates", track}},
                                         {{"kind", "target_track"},
                                          {"name", target.name},
                                          {"drift_north_mps", target.drift_north_mps},
                                          {"drift_east_mps", target.drift_east_mps}}));
    }
  }
  for (const MissionZone& placed : mission.zones) {
    const Zone& zone = placed.zone;
    Json ring = Json::array();
    for (const GeoPoint& point : placed.outline) ring.push_back(geojson_position(point));
    features.push_back(
        geojson_feature({{"type", "Polygon"}, {"coordinates", Json::array({ring})}},
                        {{"kind", "zone"},
                         {"zone_kind", zone_kind_name(zone.kind)},
                         {"name", zone.name},
                         {"centre", zone.centred_on_vessel ? summary_key::zone::kCentreVessel
                                                           : summary_key::zone::kCentreFixed},
                         {"radius_m", zone.radius_m},
                         {"margin_m", zone.margin_m},
                         {"drift_north_mps", zone.drift_north_mps},
                         {"drift_east_mps", zone.drift_east_mps},
                         {"moves", zone.is_moving()},
                         {"t_s", placed.t_s},
                         {"north_m", zone.north_m},
                         {"east_m", zone.east_m},
                         {"vertices", placed.outline.size() - 1}}));
  }
  if (mission.recovery) {
    const MissionRecovery& placed = *mission.recovery;
    const SummaryRecovery& recovery = placed.recovery;
    features.push_back(
        geojson_feature({{"type", "Point"}, {"coordinates", geojson_position(placed.position)}},
                        {{"kind", "recovery"},
                         {"t_s", placed.t_s},
                         {"north_m", recovery.north_m},
                         {"east_m", recovery.east_m},
                         {"radius_m", recovery.recovery.radius_m}}));
  }
  // Names come from the plan's files (column headers, the directory's name when summary.json
  // has none) and need not be UTF-8, which JSON requires: bytes that are not become U+FFFD.
  auto dump = [](const Json& json) {
    return json.dump(-1, ' ', false, Json::error_handler_t::replace);
  };
  // One feature a line: small, and a diff of two exports reads feature by feature.
  std::string text =
      "{\"type\": \"FeatureCollection\", \"name\": " + dump(Json(mission.name + " mission")) +
      ", \"features\": [\n";
  for (std::size_t f = 0; f < features.size(); ++f) {
    text += dump(features[f]);
    text += f + 1 < features.size() ? ",\n" : "\n";
  }
  return text + "]}\n";
}

// KML 2.2 (OGC): coordinates "lon,lat,alt"; the path flies at its absolute altitude, the
// targets, zones and recovery point sit on the sea (clamped to the ground). One folder per
// `kind` (the GeoJSON's), each of one geometry type, so that every folder reads as one layer
// (GDAL's LIBKML driver) of one type; each placemark also carries its kind as ExtendedData.
std::string kml_text(const GeoMission& mission, const MissionOptions& options) {
  std::string path;
  for (const MissionWaypoint& waypoint : mission.waypoints) {
    if (!path.empty()) path += ' ';
    path += kml_coordinate(waypoint.position, true);
  }
  std::string kml = fmt::format(
      R"(<?xml version="1.0" encoding="UTF-8"?>
<kml xmlns="http://www.opengis.net/kml/2.2">
<Document>
  <name>{} mission</name>
  <description>iceplan plan from {}: {} waypoints of {} nodes at {} m above the origin</description>
  <Style id="path"><LineStyle><color>ff0000ff</color><width>3</width></LineStyle></Style>
  <Style id="track"><LineStyle><color>ffffff00</color><width>2</width></LineStyle></Style>
  <Style id="keep_out"><LineStyle><color>ff0000ff</color><width>2</width></LineStyle><PolyStyle><color>400000ff</color></PolyStyle></Style>
  <Style id="keep_in"><LineStyle><color>ff00ff00</color><width>2</width></LineStyle><PolyStyle><fill>0</fill></PolyStyle></Style>
  <Folder>
    <name>path</name>
    <Placemark>
      <name>planned path</name>
      {}
      <styleUrl>#path</styleUrl>
      <LineString><altitudeMode>absolute</altitudeMode><coordinates>{}</coordinates></LineString>
    </Placemark>
  </Folder>
  <Folder>
    <name>waypoints</name>
)",
      xml_escaped(mission.name), xml_escaped(mission.path_file), mission.waypoints.size(),
      mission.num_plan_nodes, format_number(mission.geo.altitude_m), kml_kind("path"), path);
  for (std::size_t w = 0; w < mission.waypoints.size(); ++w) {
    const MissionWaypoint& waypoint = mission.waypoints[w];
    std::string then;
    if (w + 1 == mission.waypoints.size()) {
      then = options.end == MissionEnd::kLoiter
                 ? "; then loiter here (NAV_LOITER_UNLIM)"
                 : (mission.recovery ? "; then return to launch (the recovery point is the rally "
                                       "point)"
                                     : "; then return to launch (NAV_RETURN_TO_LAUNCH)");
    }
    // For the eye: the exact values are in the GeoJSON export.
    kml += fmt::format(
        "    <Placemark><name>{}</name>{}<description>t = {} s, {:.1f} m/s, heading {:.0f} "
        "deg{}</description><Point><altitudeMode>absolute</altitudeMode><coordinates>{}"
        "</coordinates></Point></Placemark>\n",
        waypoint.node_index, kml_kind("node"), format_number(waypoint.node.t_s),
        waypoint.node.speed_mps, heading_deg(waypoint.node.heading_rad), then,
        kml_coordinate(waypoint.position, true));
  }
  kml += "  </Folder>\n  <Folder>\n    <name>targets</name>\n";
  for (const MissionTarget& placed : mission.targets) {
    kml += "    <Placemark><name>" + xml_escaped(placed.target.name) + "</name>" +
           kml_kind("target") + "<Point><coordinates>" + kml_coordinate(placed.position, false) +
           "</coordinates></Point></Placemark>\n";
  }
  kml += "  </Folder>\n  <Folder>\n    <name>target tracks</name>\n";
  for (const MissionTarget& placed : mission.targets) {
    if (placed.track.empty()) continue;
    std::string track;
    for (const GeoPoint& point : placed.track) {
      if (!track.empty()) track += ' ';
      track += kml_coordinate(point, false);
    }
    kml += "    <Placemark><name>" + xml_escaped(placed.target.name) + " drift</name>" +
           kml_kind("target_track") +
           "<styleUrl>#track</styleUrl><LineString><tessellate>1</tessellate><coordinates>" +
           track + "</coordinates></LineString></Placemark>\n";
  }
  kml += "  </Folder>\n  <Folder>\n    <name>zones</name>\n";
  for (const MissionZone& placed : mission.zones) {
    const Zone& zone = placed.zone;
    std::string ring;
    for (const GeoPoint& point : placed.outline) {
      if (!ring.empty()) ring += ' ';
      ring += kml_coordinate(point, false);
    }
    const std::string how =
        zone.centred_on_vessel
            ? fmt::format("moves with the vessel ({} m/s north, {} m/s east)",
                          format_number(zone.drift_north_mps), format_number(zone.drift_east_mps))
        : zone.is_moving()
            ? fmt::format("drifts {} m/s north, {} m/s east", format_number(zone.drift_north_mps),
                          format_number(zone.drift_east_mps))
            : std::string("fixed");
    kml += fmt::format(
        "    <Placemark><name>{}</name>{}<description>{}: radius {} m (planned with a {} m "
        "margin), {}; drawn at t = {} s</description><styleUrl>#{}</styleUrl><Polygon>"
        "<tessellate>1</tessellate><outerBoundaryIs><LinearRing><coordinates>{}</coordinates>"
        "</LinearRing></outerBoundaryIs></Polygon></Placemark>\n",
        xml_escaped(zone.name), kml_kind("zone"), zone_kind_name(zone.kind),
        format_number(zone.radius_m), format_number(zone.margin_m), how, format_number(placed.t_s),
        zone_kind_name(zone.kind), ring);
  }
  kml += "  </Folder>\n  <Folder>\n    <name>recovery</name>\n";
  if (mission.recovery) {
    kml += fmt::format(
        "    <Placemark><name>recovery</name>{}<description>the vessel at t = {} s, recovery "
        "radius {} m</description><Point><coordinates>{}</coordinates></Point></Placemark>\n",
        kml_kind("recovery"), format_number(mission.recovery->t_s),
        format_number(mission.recovery->recovery.recovery.radius_m),
        kml_coordinate(mission.recovery->position, false));
  }
  kml += "  </Folder>\n</Document>\n</kml>\n";
  return kml;
}

ExportFormat parse_export_format(const std::string& name) {
  if (const std::optional<ExportFormat> format = value_of(kExportFormats, name)) return *format;
  throw InputError(
      "--format: expected qgc (QGroundControl .plan), wpl (QGC WPL 110 waypoints), "
      "geojson or kml, got '" +
      name + "'");
}

std::string default_export_file_name(ExportFormat format, const std::string& uav) {
  std::string name = "mission";
  for (const ExportFormatSpelling& entry : kExportFormats) {
    if (entry.value == format) name = entry.file_name;
  }
  if (uav.empty()) return name;
  // Built by append: GCC 12's -Wrestrict misfires on chained operator+ (PR 105329).
  const std::size_t dot = name.find('.');
  std::string named = name.substr(0, dot);
  named.append("_").append(uav);
  if (dot != std::string::npos) named.append(name, dot, std::string::npos);
  return named;
}

bool carries_mission_items(ExportFormat format) {
  return format == ExportFormat::kQgcPlan || format == ExportFormat::kWaypointFile;
}

std::string export_text(const GeoMission& mission, ExportFormat format,
                        const MissionOptions& options) {
  validate_mission_options(options);
  if (carries_mission_items(format)) {
    require_within_item_limit(mavlink_mission_items(mission, options).size(), options.max_items);
  }
  switch (format) {
    case ExportFormat::kQgcPlan:
      return qgc_plan_text(mission, options);
    case ExportFormat::kWaypointFile:
      return waypoint_file_text(mission, options);
    case ExportFormat::kGeoJson:
      return geojson_text(mission, options);
    case ExportFormat::kKml:
      return kml_text(mission, options);
  }
  return {};
}

}  // namespace iceplan
