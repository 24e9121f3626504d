// Each mission format checked structurally against what its reader requires: QGroundControl's
// plan, the waypoint file, GeoJSON and KML.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "export/format_checks.hpp"
#include "export/mission_items.hpp"
#include "export/plan_fixtures.hpp"
#include "export/thinning.hpp"
#include "iceplan/export.hpp"
#include "iceplan/writers.hpp"

namespace {

namespace fs = std::filesystem;
using iceplan::ExportFormat;
using iceplan::GeoMission;
using iceplan::testing::expect_input_error;
using iceplan::testing::expect_loadable_by_qgroundcontrol;
using iceplan::testing::expect_valid_geojson;
using iceplan::testing::export_scratch_dir;
using iceplan::testing::features_of_kind;
using iceplan::testing::items_with_command;
using iceplan::testing::kFlownPlanDir;
using iceplan::testing::kOfflinePlanDir;
using iceplan::testing::occurrences;
using iceplan::testing::read_text;

GeoMission offline_mission(const iceplan::Thinning& thinning = {}) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kOfflinePlanDir.string());
  return iceplan::make_geo_mission(plan, iceplan::resolve_geo_reference(plan, {}), thinning);
}

GeoMission flown_mission() {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kFlownPlanDir.string());
  return iceplan::make_geo_mission(plan, iceplan::resolve_geo_reference(plan, {}), {});
}

iceplan::MissionOptions with_speed_step(double speed_step_mps) {
  iceplan::MissionOptions options;
  options.speed_step_mps = speed_step_mps;
  return options;
}

TEST(QgcPlan, CarriesEveryFieldQGroundControlRequiresAndStartsAtTheStart) {
  const GeoMission mission = offline_mission();
  const nlohmann::json plan = nlohmann::json::parse(iceplan::qgc_plan_text(mission, {}));
  expect_loadable_by_qgroundcontrol(plan);
  const std::vector<nlohmann::json> waypoints = items_with_command(plan, 16);
  ASSERT_EQ(waypoints.size(), 31u);
  // The b09 plan starts at the local origin: the first waypoint is the origin itself.
  EXPECT_EQ(plan["mission"]["items"][0]["command"], 16);
  EXPECT_DOUBLE_EQ(waypoints[0]["params"][4].get<double>(), 75.0);
  EXPECT_DOUBLE_EQ(waypoints[0]["params"][5].get<double>(), -50.0);
  EXPECT_EQ(waypoints[0]["params"][6], 100.0);
  const nlohmann::json& home = plan["mission"]["plannedHomePosition"];
  EXPECT_EQ(home[0], waypoints[0]["params"][4]);
  EXPECT_EQ(home[1], waypoints[0]["params"][5]);
  EXPECT_EQ(plan["mission"]["cruiseSpeed"], 11.2);
  // A plan without zones or a recovery has an empty fence and no rally point.
  EXPECT_EQ(plan["geoFence"]["circles"], nlohmann::json::array());
  EXPECT_EQ(plan["geoFence"]["polygons"], nlohmann::json::array());
  EXPECT_EQ(plan["rallyPoints"]["points"], nlohmann::json::array());
}

TEST(QgcPlan, WaypointCountFollowsTheThinning) {
  for (const int every : {1, 2, 5, 7, 30, 100}) {
    const GeoMission mission = offline_mission({every, 0.0});
    const nlohmann::json plan = nlohmann::json::parse(iceplan::qgc_plan_text(mission, {}));
    EXPECT_EQ(items_with_command(plan, 16).size(), iceplan::thin_every(31, every).size()) << every;
  }
  const GeoMission thinned = offline_mission({1, 2.0});
  const nlohmann::json plan = nlohmann::json::parse(iceplan::qgc_plan_text(thinned, {}));
  expect_loadable_by_qgroundcontrol(plan);
  EXPECT_EQ(items_with_command(plan, 16).size(), thinned.waypoints.size());
  EXPECT_LT(thinned.waypoints.size(), 31u);
}

TEST(QgcPlan, ChangesSpeedWherePlannedSpeedMovesByMoreThanTheStep) {
  const GeoMission mission = offline_mission();
  const nlohmann::json plan = nlohmann::json::parse(iceplan::qgc_plan_text(mission, {}));
  const nlohmann::json& items = plan["mission"]["items"];
  // The first change (to the start speed) follows the first waypoint.
  ASSERT_GE(items.size(), 2u);
  EXPECT_EQ(items[1]["command"], 178);
  double commanded = 0.0;
  std::size_t waypoint = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i]["command"] == 178) {
      // QGroundControl's SpeedSection form for a fixed wing: airspeed, throttle unchanged.
      EXPECT_EQ(items[i]["frame"], 2);
      EXPECT_EQ(items[i]["params"][0], 0.0);
      EXPECT_EQ(items[i]["params"][2], -1.0);
      EXPECT_EQ(items[i]["params"][3], 0.0);
      const double speed = items[i]["params"][1].get<double>();
      EXPECT_EQ(speed, mission.waypoints[waypoint - 1].node.speed_mps);
      EXPECT_TRUE(i == 1 || std::abs(speed - commanded) > 1.0);
      commanded = speed;
    } else if (items[i]["command"] == 16) {
      // Between changes the planned speed stays within the step of the commanded one (the
      // last waypoint, which ends the mission, changes nothing).
      const bool last = waypoint + 1 == mission.waypoints.size();
      if (waypoint > 0 && !last && items[i + 1]["command"] != 178) {
        EXPECT_LE(std::abs(mission.waypoints[waypoint].node.speed_mps - commanded), 1.0);
      }
      ++waypoint;
    }
  }
  EXPECT_GT(items_with_command(plan, 178).size(), 2u) << "b09 speeds up and slows down";
  const nlohmann::json steady =
      nlohmann::json::parse(iceplan::qgc_plan_text(mission, with_speed_step(100.0)));
  EXPECT_EQ(items_with_command(steady, 178).size(), 1u);
}

TEST(WaypointFile, HasTheHeaderAndOneLineOfTwelveFieldsPerItem) {
  const GeoMission mission = offline_mission({3, 0.0});
  const std::string text = iceplan::waypoint_file_text(mission, {});
  std::istringstream in(text);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "QGC WPL 110");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream fields_in(line);
    while (std::getline(fields_in, field, '\t')) fields.push_back(field);
    EXPECT_EQ(fields.size(), 12u) << line;
    rows.push_back(fields);
  }
  const std::size_t num_items = iceplan::mavlink_mission_items(mission, {}).size();
  ASSERT_EQ(rows.size(), num_items + 1) << "home, then one line per mission item";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][0], std::to_string(r));
    EXPECT_EQ(rows[r][1], r == 0 ? "1" : "0");
    for (const std::string& value : rows[r]) {
      std::size_t used = 0;
      EXPECT_NO_THROW(static_cast<void>(std::stod(value, &used))) << value;
      EXPECT_EQ(used, value.size()) << value;
    }
  }
  EXPECT_EQ(rows[0][2], "0");  // home: MAV_FRAME_GLOBAL
  EXPECT_EQ(rows[1][3], "16");
  EXPECT_EQ(rows[1][8], "75");
  EXPECT_EQ(rows[1][9], "-50");
  EXPECT_EQ(rows[1][10], "100");
}

TEST(GeoJson, PathNodesAndTargetsWithLongitudeFirst) {
  const GeoMission mission = offline_mission();
  const nlohmann::json doc = nlohmann::json::parse(iceplan::geojson_text(mission, {}));
  expect_valid_geojson(doc);
  const std::vector<nlohmann::json> paths = features_of_kind(doc, "path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0]["geometry"]["type"], "LineString");
  EXPECT_EQ(paths[0]["geometry"]["coordinates"].size(), 31u);
  // Longitude first: the origin is 75 N, 50 W.
  EXPECT_EQ(paths[0]["geometry"]["coordinates"][0], nlohmann::json::array({-50.0, 75.0}));

  const std::vector<nlohmann::json> nodes = features_of_kind(doc, "node");
  ASSERT_EQ(nodes.size(), 31u);
  for (const char* key :
       {"t_s", "speed_mps", "heading_rad", "heading_deg", "accel_mps2", "bank_rad", "U_berg-a"}) {
    EXPECT_TRUE(nodes[10]["properties"].at(key).is_number()) << key;
  }
  EXPECT_EQ(nodes[10]["properties"]["t_s"], 10.0);
  EXPECT_EQ(nodes[0]["properties"]["U_berg-a"], 100.0);

  const std::vector<nlohmann::json> targets = features_of_kind(doc, "target");
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_EQ(targets[0]["geometry"]["type"], "Point");
  EXPECT_EQ(targets[0]["properties"]["name"], "berg-a");
  EXPECT_TRUE(features_of_kind(doc, "target_track").empty()) << "berg-a does not drift";
  // 100 m north and east of the origin at 75 N: ~0.0009 deg of latitude, ~0.0035 of longitude.
  EXPECT_NEAR(targets[0]["geometry"]["coordinates"][1].get<double>() - 75.0, 0.000896, 1e-5);
  EXPECT_NEAR(targets[0]["geometry"]["coordinates"][0].get<double>() + 50.0, 0.003465, 1e-5);
}

// A column header that is not UTF-8 (plan_directory_fuzz feeds such headers) made the JSON
// writer throw (exit 70, "internal error"). JSON must be UTF-8; such bytes become U+FFFD.
TEST(GeoJson, NamesThatAreNotUtf8AreReplacedNotFatal) {
  GeoMission mission = offline_mission();
  mission.extra_columns.back() = "U_berg\xff";
  mission.name = "plan\xc3";
  std::string text;
  ASSERT_NO_THROW(text = iceplan::geojson_text(mission, {}));
  const nlohmann::json doc = nlohmann::json::parse(text);
  expect_valid_geojson(doc);
  EXPECT_TRUE(features_of_kind(doc, "node")[0]["properties"].contains("U_berg\xef\xbf\xbd"));
}

TEST(GeoJson, DriftingTargetOfAFlightHasItsTrack) {
  const GeoMission mission = flown_mission();
  const nlohmann::json doc = nlohmann::json::parse(iceplan::geojson_text(mission, {}));
  expect_valid_geojson(doc);
  const std::vector<nlohmann::json> tracks = features_of_kind(doc, "target_track");
  ASSERT_EQ(tracks.size(), 1u);
  const nlohmann::json& track = tracks[0]["geometry"]["coordinates"];
  ASSERT_EQ(track.size(), 2u);
  // Drifting north (0.5 m/s) and west (0.25 m/s) for 30 s.
  EXPECT_GT(track[1][1].get<double>(), track[0][1].get<double>());
  EXPECT_LT(track[1][0].get<double>(), track[0][0].get<double>());
  EXPECT_EQ(features_of_kind(doc, "path")[0]["properties"]["source"], "flown.csv");
  EXPECT_EQ(features_of_kind(doc, "path")[0]["properties"]["altitude_m"], 120.0);
}

TEST(Kml, PathWaypointsAndTargetsForGoogleEarth) {
  const GeoMission mission = flown_mission();
  const std::string kml = iceplan::kml_text(mission, {});
  EXPECT_EQ(kml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  EXPECT_NE(kml.find("<kml xmlns=\"http://www.opengis.net/kml/2.2\">"), std::string::npos);
  EXPECT_EQ(occurrences(kml, "<Placemark>"), occurrences(kml, "</Placemark>"));
  // The path, 31 waypoints, the target and its drift.
  EXPECT_EQ(occurrences(kml, "<Placemark>"), 1u + 31u + 1u + 1u);
  const std::size_t path_begin = kml.find("<coordinates>") + 13;
  const std::string path = kml.substr(path_begin, kml.find("</coordinates>") - path_begin);
  EXPECT_EQ(occurrences(path, " ") + 1, 31u);
  EXPECT_EQ(path.rfind("-50,75,120 ", 0), 0u) << "lon,lat,alt at the flight altitude";
}

TEST(Formats, NamesAndDefaultFiles) {
  EXPECT_EQ(iceplan::parse_export_format("qgc"), ExportFormat::kQgcPlan);
  EXPECT_EQ(iceplan::parse_export_format("wpl"), ExportFormat::kWaypointFile);
  EXPECT_EQ(iceplan::parse_export_format("geojson"), ExportFormat::kGeoJson);
  EXPECT_EQ(iceplan::parse_export_format("kml"), ExportFormat::kKml);
  expect_input_error([] { iceplan::parse_export_format("shapefile"); },
                     {"--format", "shapefile", "qgc", "wpl", "geojson", "kml"});
  EXPECT_EQ(iceplan::default_export_file_name(ExportFormat::kQgcPlan), "mission.plan");
  EXPECT_EQ(iceplan::default_export_file_name(ExportFormat::kWaypointFile), "mission.waypoints");
  // A team UAV's mission (iceplan export of a team plan).
  EXPECT_EQ(iceplan::default_export_file_name(ExportFormat::kQgcPlan, "alpha"),
            "mission_alpha.plan");
  EXPECT_EQ(iceplan::default_export_file_name(ExportFormat::kKml, "bravo"), "mission_bravo.kml");
}

TEST(Formats, FileIsWrittenAtomically) {
  const fs::path dir = export_scratch_dir("atomic");
  const std::string path = (dir / "mission.plan").string();
  iceplan::write_file_atomically(path, "first\n");
  iceplan::write_file_atomically(path, "second\n");
  EXPECT_EQ(read_text(path), "second\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  expect_input_error([&] { iceplan::write_file_atomically((dir / "no/such/x.plan").string(), ""); },
                     {"no/such", "does not exist"});
  fs::remove_all(dir);
}

}  // namespace
