// The planner's circle zones and vessel recovery in the exported mission: read from
// summary.json, fixed zones as the .plan's geofence circles (the real radius) and the recovery
// as its rally point, moving zones left out with a line each, every zone drawn in GeoJSON and KML
// as a polygon that encloses its circle.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "export/format_checks.hpp"
#include "export/plan_fixtures.hpp"
#include "export/zones.hpp"
#include "iceplan/export.hpp"
#include "support/cli_runner.hpp"
#include "support/file_snapshot.hpp"

namespace iceplan::testing {
namespace {

namespace fs = std::filesystem;

GeoMission mission_of(const fs::path& dir) {
  const ExportPlan plan = read_plan_directory(dir.string());
  return make_geo_mission(plan, resolve_geo_reference(plan, {}), {});
}

const MissionZone& zone_named(const GeoMission& mission, const std::string& name) {
  for (const MissionZone& placed : mission.zones) {
    if (placed.zone.name == name) return placed;
  }
  throw std::runtime_error("no zone " + name);
}

TEST(ExportZones, PlanDirectoryReadsZonesAndRecoveryFromSummary) {
  const fs::path dir = zoned_plan_dir("read");
  const ExportPlan plan = read_plan_directory(dir.string());
  ASSERT_EQ(plan.zones.size(), 4u);
  const Zone& ship = plan.zones[0];
  EXPECT_EQ(ship.name, "ship");
  EXPECT_EQ(ship.kind, ZoneKind::kKeepOut);
  EXPECT_FALSE(ship.centred_on_vessel);
  EXPECT_EQ(ship.north_m, 300.0);
  EXPECT_EQ(ship.east_m, -50.0);
  EXPECT_EQ(ship.radius_m, 80.0);
  EXPECT_EQ(ship.margin_m, 10.0);
  EXPECT_FALSE(ship.is_moving());
  EXPECT_EQ(plan.zones[1].kind, ZoneKind::kKeepIn);
  EXPECT_FALSE(plan.zones[1].is_moving());
  EXPECT_TRUE(plan.zones[2].centred_on_vessel);
  EXPECT_TRUE(plan.zones[2].is_moving()) << "radio moves with the vessel";
  EXPECT_TRUE(plan.zones[3].is_moving()) << "floe drifts";
  ASSERT_TRUE(plan.recovery.has_value());
  EXPECT_EQ(plan.recovery->north_m, 120.0);
  EXPECT_EQ(plan.recovery->east_m, 30.0);
  EXPECT_EQ(plan.recovery->recovery.radius_m, 50.0);

  const ExportPlan old = read_plan_directory(kOfflinePlanDir.string());
  EXPECT_TRUE(old.zones.empty()) << "a plan from before zones has none";
  EXPECT_FALSE(old.recovery.has_value());
  fs::remove_all(dir);
}

// Twice the signed area of a ring on the east/north plane: > 0 when counter-clockwise.
double signed_area(const std::vector<LocalPoint>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    twice += ring[i].east_m * ring[i + 1].north_m - ring[i + 1].east_m * ring[i].north_m;
  }
  return twice;
}

// Every vertex at or beyond the radius, every edge touching the circle at most (its midpoint,
// the edge's nearest point to the centre, at the radius or beyond), the whole within the bulge.
void expect_encloses_circle(const std::vector<LocalPoint>& ring, double north_m, double east_m,
                            double radius_m, double tolerance_m) {
  ASSERT_GE(ring.size(), kZoneOutlineMinVertices + 1);
  EXPECT_NEAR(ring.front().north_m, ring.back().north_m, 1e-9);
  EXPECT_NEAR(ring.front().east_m, ring.back().east_m, 1e-9);
  EXPECT_GT(signed_area(ring), 0.0) << "counter-clockwise, RFC 7946's exterior ring";
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    const double vertex_m = std::hypot(ring[i].north_m - north_m, ring[i].east_m - east_m);
    EXPECT_GE(vertex_m, radius_m - tolerance_m) << "vertex " << i;
    EXPECT_LE(vertex_m, radius_m + kZoneOutlineMaxBulge_m + tolerance_m) << "vertex " << i;
    const double mid_north = 0.5 * (ring[i].north_m + ring[i + 1].north_m);
    const double mid_east = 0.5 * (ring[i].east_m + ring[i + 1].east_m);
    EXPECT_GE(std::hypot(mid_north - north_m, mid_east - east_m), radius_m - tolerance_m)
        << "edge " << i;
  }
}

TEST(ExportZones, OutlineEnclosesTheCircleWithinAMetre) {
  for (const double radius_m : {0.5, 40.0, 80.0, 1000.0, 2000.0, 50000.0}) {
    const std::size_t n = zone_outline_vertices(radius_m);
    EXPECT_GE(n, kZoneOutlineMinVertices);
    EXPECT_LE(n, kZoneOutlineMaxVertices);
    const std::vector<LocalPoint> ring = zone_outline(300.0, -50.0, radius_m);
    EXPECT_EQ(ring.size(), n + 1) << radius_m;
    expect_encloses_circle(ring, 300.0, -50.0, radius_m, 1e-9 * radius_m);
    // The vertices lie exactly at r / cos(pi / n), the smallest polygon that encloses.
    EXPECT_NEAR(std::hypot(ring[0].north_m - 300.0, ring[0].east_m + 50.0),
                radius_m / std::cos(std::numbers::pi / static_cast<double>(n)), 1e-9 * radius_m);
  }
  EXPECT_EQ(zone_outline_vertices(80.0), kZoneOutlineMinVertices) << "small zones: 72 vertices";
  EXPECT_GT(zone_outline_vertices(2000.0), kZoneOutlineMinVertices) << "more to stay within 1 m";

  // On the map: the outlines mapped to WGS84 and back. The outline's vertices sit on the
  // origin's height rather than on the tangent plane (0.3 m below it 2 km out), which moves
  // them by well under a millimetre horizontally.
  const fs::path dir = zoned_plan_dir("outline");
  const GeoMission mission = mission_of(dir);
  ASSERT_EQ(mission.zones.size(), 4u);
  for (const MissionZone& placed : mission.zones) {
    std::vector<LocalPoint> ring;
    for (const GeoPoint& point : placed.outline) ring.push_back(to_local(mission.geo, point));
    const Zone& zone = placed.zone;
    // Drawn where the zone is at the first waypoint's time (t = 0 in b09).
    EXPECT_EQ(placed.t_s, 0.0);
    expect_encloses_circle(ring, zone.north_m, zone.east_m, zone.radius_m, 1e-3);
  }
  fs::remove_all(dir);
}

TEST(ExportZones, GeofenceHasTheFixedZonesAtTheirRealRadiusAndTheRecoveryAsRallyPoint) {
  const fs::path dir = zoned_plan_dir("geofence");
  const GeoMission mission = mission_of(dir);
  const nlohmann::json plan = nlohmann::json::parse(qgc_plan_text(mission, {}));
  expect_loadable_by_qgroundcontrol(plan);

  const nlohmann::json& fence = plan.at("geoFence");
  EXPECT_EQ(fence.at("polygons"), nlohmann::json::array());
  const nlohmann::json& circles = fence.at("circles");
  ASSERT_EQ(circles.size(), 2u) << "ship and area; radio and floe move";
  const struct {
    const char* name;
    bool inclusion;
    double radius_m;  // the zone's, not inflated by its planning margin
  } expected[] = {{"ship", false, 80.0}, {"area", true, 1000.0}};
  for (std::size_t c = 0; c < 2; ++c) {
    const MissionZone& placed = zone_named(mission, expected[c].name);
    const GeoPoint centre = to_geodetic(mission.geo, {placed.zone.north_m, placed.zone.east_m, 0});
    const nlohmann::json& circle = circles[c];
    EXPECT_EQ(circle.at("inclusion"), expected[c].inclusion) << expected[c].name;
    EXPECT_EQ(circle.at("version"), 1);
    EXPECT_EQ(circle.at("circle").at("radius"), expected[c].radius_m);
    EXPECT_NEAR(circle.at("circle").at("center")[0].get<double>(), centre.latitude_deg, 1e-12);
    EXPECT_NEAR(circle.at("circle").at("center")[1].get<double>(), centre.longitude_deg, 1e-12);
    EXPECT_EQ(circle.size(), 3u) << "circle, inclusion, version: QGroundControl's keys only";
  }

  const nlohmann::json& points = plan.at("rallyPoints").at("points");
  ASSERT_EQ(points.size(), 1u);
  const GeoPoint recovery = to_geodetic(mission.geo, {120.0, 30.0, 0.0});
  EXPECT_NEAR(points[0][0].get<double>(), recovery.latitude_deg, 1e-12);
  EXPECT_NEAR(points[0][1].get<double>(), recovery.longitude_deg, 1e-12);
  EXPECT_EQ(points[0][2], 100.0) << "rally altitudes are relative to home: the flight altitude";
  fs::remove_all(dir);
}

TEST(ExportZones, MovingZonesAreLeftOutOfTheGeofenceWithOneLineEach) {
  const fs::path dir = zoned_plan_dir("moving");
  const GeoMission mission = mission_of(dir);
  const std::vector<std::string> warnings =
      export_warnings(mission, ExportFormat::kQgcPlan, MissionOptions{});
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("zone 'radio' moves with the vessel"), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[1].find("zone 'floe' drifts (0.1 m/s north, 0 m/s east)"), std::string::npos)
      << warnings[1];
  for (const std::string& warning : warnings) {
    EXPECT_NE(warning.find("left out of the geofence"), std::string::npos) << warning;
    EXPECT_EQ(warning.find('\n'), std::string::npos) << "one line";
  }
  EXPECT_TRUE(export_warnings(mission, ExportFormat::kGeoJson, {}).empty()) << "GeoJSON has all";

  // The command line: exit 0, the file written, one stderr line per moving zone.
  const CliRun run = run_cli("export " + dir.string() + " --format qgc");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(occurrences(run.output, "iceplan: warning: zone 'radio' moves with the vessel"), 1u)
      << run.output;
  EXPECT_EQ(occurrences(run.output, "iceplan: warning: zone 'floe' drifts"), 1u) << run.output;
  EXPECT_EQ(occurrences(run.output, "left out of the geofence"), 2u) << run.output;
  const nlohmann::json plan = nlohmann::json::parse(read_text(dir / "mission.plan"));
  expect_loadable_by_qgroundcontrol(plan);
  EXPECT_EQ(plan["geoFence"]["circles"].size(), 2u);
  fs::remove_all(dir);
}

TEST(ExportZones, GeoJsonDrawsEveryZoneAsAnEnclosingPolygonAndTheRecoveryAsAPoint) {
  const fs::path dir = zoned_plan_dir("geojson");
  const GeoMission mission = mission_of(dir);
  const nlohmann::json doc = nlohmann::json::parse(geojson_text(mission, {}));
  expect_valid_geojson(doc);
  const std::vector<nlohmann::json> zones = features_of_kind(doc, "zone");
  ASSERT_EQ(zones.size(), 4u) << "moving zones too";
  const char* names[] = {"ship", "area", "radio", "floe"};
  const char* kinds[] = {"keep_out", "keep_in", "keep_in", "keep_out"};
  for (std::size_t z = 0; z < zones.size(); ++z) {
    const nlohmann::json& geometry = zones[z].at("geometry");
    EXPECT_EQ(geometry.at("type"), "Polygon");
    const nlohmann::json& properties = zones[z].at("properties");
    EXPECT_EQ(properties.at("name"), names[z]);
    EXPECT_EQ(properties.at("zone_kind"), kinds[z]);
    for (const char* key :
         {"radius_m", "margin_m", "drift_north_mps", "drift_east_mps", "t_s", "north_m"}) {
      EXPECT_TRUE(properties.at(key).is_number()) << key;
    }
    EXPECT_EQ(properties.at("moves"), z >= 2);
    // The ring is the outline, in [lon, lat].
    const MissionZone& placed = mission.zones[z];
    const nlohmann::json& ring = geometry.at("coordinates").at(0);
    ASSERT_EQ(ring.size(), placed.outline.size());
    EXPECT_EQ(ring[5][0], placed.outline[5].longitude_deg);
    EXPECT_EQ(ring[5][1], placed.outline[5].latitude_deg);
    EXPECT_EQ(properties.at("vertices"), placed.outline.size() - 1);
  }
  EXPECT_EQ(zones[0]["properties"]["radius_m"], 80.0);
  EXPECT_EQ(zones[0]["properties"]["margin_m"], 10.0);
  EXPECT_EQ(zones[2]["properties"]["centre"], "vessel");
  EXPECT_EQ(zones[2]["properties"]["drift_north_mps"], 2.0);
  EXPECT_EQ(zones[2]["properties"]["drift_east_mps"], 0.5);
  EXPECT_EQ(zones[3]["properties"]["centre"], "fixed");
  EXPECT_EQ(zones[3]["properties"]["drift_north_mps"], 0.1);

  const std::vector<nlohmann::json> recovery = features_of_kind(doc, "recovery");
  ASSERT_EQ(recovery.size(), 1u);
  EXPECT_EQ(recovery[0]["geometry"]["type"], "Point");
  EXPECT_EQ(recovery[0]["properties"]["radius_m"], 50.0);
  EXPECT_EQ(recovery[0]["properties"]["t_s"], 30.0) << "the vessel at the end of the plan";
  const GeoPoint at = to_geodetic(mission.geo, {120.0, 30.0, 0.0});
  EXPECT_EQ(recovery[0]["geometry"]["coordinates"][0], at.longitude_deg);
  EXPECT_EQ(recovery[0]["geometry"]["coordinates"][1], at.latitude_deg);

  const nlohmann::json plain = nlohmann::json::parse(geojson_text(mission_of(kOfflinePlanDir), {}));
  EXPECT_TRUE(features_of_kind(plain, "zone").empty());
  EXPECT_TRUE(features_of_kind(plain, "recovery").empty());
  fs::remove_all(dir);
}

TEST(ExportZones, KmlHasOneFolderPerKindWithZonePolygonsAndTheRecovery) {
  const fs::path dir = zoned_plan_dir("kml");
  const std::string kml = kml_text(mission_of(dir), {});
  for (const char* folder :
       {"<Folder>\n    <name>path</name>", "<Folder>\n    <name>waypoints</name>",
        "<Folder>\n    <name>targets</name>", "<Folder>\n    <name>target tracks</name>",
        "<Folder>\n    <name>zones</name>", "<Folder>\n    <name>recovery</name>"}) {
    EXPECT_EQ(occurrences(kml, folder), 1u) << folder;
  }
  EXPECT_EQ(occurrences(kml, "<Polygon>"), 4u);
  EXPECT_EQ(occurrences(kml, "<outerBoundaryIs><LinearRing>"), 4u);
  EXPECT_EQ(occurrences(kml, "<value>zone</value>"), 4u);
  EXPECT_EQ(occurrences(kml, "<value>recovery</value>"), 1u);
  EXPECT_EQ(occurrences(kml, "<value>node</value>"), 31u);
  EXPECT_NE(kml.find("<name>radio</name>"), std::string::npos);
  EXPECT_NE(kml.find("moves with the vessel (2 m/s north, 0.5 m/s east)"), std::string::npos);
  EXPECT_NE(kml.find("radius 80 m (planned with a 10 m margin), fixed"), std::string::npos);
  EXPECT_EQ(occurrences(kml, "<Placemark>"), occurrences(kml, "</Placemark>"));
  fs::remove_all(dir);
}

TEST(ExportZones, WaypointFileCarriesNoFenceAndSaysSo) {
  const fs::path dir = zoned_plan_dir("wpl");
  const GeoMission mission = mission_of(dir);
  const std::string text = waypoint_file_text(mission, {});
  EXPECT_EQ(text, waypoint_file_text(mission_of(kOfflinePlanDir), {}))
      << "the same mission as without zones: WPL has no fence or rally items";
  const std::vector<std::string> loiter = export_warnings(mission, ExportFormat::kWaypointFile, {});
  ASSERT_EQ(loiter.size(), 1u);
  EXPECT_NE(loiter[0].find("4 zones and the recovery point left out"), std::string::npos)
      << loiter[0];
  MissionOptions rtl;
  rtl.end = MissionEnd::kReturnToLaunch;
  const std::vector<std::string> home = export_warnings(mission, ExportFormat::kWaypointFile, rtl);
  ASSERT_EQ(home.size(), 1u);
  EXPECT_NE(home[0].find("--end rtl returns to home, not to the recovery point"), std::string::npos)
      << home[0];
  fs::remove_all(dir);
}

TEST(ExportZones, MalformedZonesInSummaryAreExitTwoNamingTheKey) {
  const fs::path dir = zoned_plan_dir("malformed");
  nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  summary["zones"][1]["radius_m"] = 0.0;
  std::ofstream(dir / "summary.json") << summary.dump(2);
  const auto before = snapshot_of(dir);
  const CliRun run = run_cli("export " + dir.string() + " --format qgc");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("summary.json: zones[1].radius_m: expected a radius in metres > 0"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(snapshot_of(dir), before);

  summary["zones"][1]["radius_m"] = 10.0;
  summary["zones"][1]["kind"] = "no_fly";
  std::ofstream(dir / "summary.json") << summary.dump(2);
  const CliRun kind = run_cli("export " + dir.string() + " --format geojson");
  EXPECT_EQ(kind.exit_code, 2) << kind.output;
  EXPECT_NE(kind.output.find(R"(zones[1].kind: expected "keep_out" or "keep_in", got "no_fly")"),
            std::string::npos)
      << kind.output;
  EXPECT_FALSE(fs::exists(dir / "mission.geojson"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace iceplan::testing
