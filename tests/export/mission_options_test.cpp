// The options that make an exported mission one a pilot can load as it is: the end action
// (--end), the altitude frame (--altitude-frame), the waypoints' acceptance radius
// (--acceptance-m, and the warning when waypoints are closer than it), the autopilot's item limit
// (--max-items); each checked in the .plan and the WPL file, and each flag's bad values exit 2
// naming it with nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "export/format_checks.hpp"
#include "export/mission_items.hpp"
#include "export/plan_fixtures.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "support/cli_runner.hpp"
#include "support/file_snapshot.hpp"

namespace iceplan::testing {
namespace {

namespace fs = std::filesystem;

GeoMission b09_mission(std::optional<double> origin_alt_m = std::nullopt) {
  const ExportPlan plan = read_plan_directory(kOfflinePlanDir.string());
  GeoOverride override_geo;
  override_geo.origin_alt_m = origin_alt_m;
  return make_geo_mission(plan, resolve_geo_reference(plan, override_geo), {});
}

std::size_t count_with_command(const std::vector<MavlinkMissionItem>& items, int command) {
  std::size_t n = 0;
  for (const MavlinkMissionItem& item : items) n += item.command == command ? 1 : 0;
  return n;
}

MissionOptions ending(MissionEnd end) {
  MissionOptions options;
  options.end = end;
  return options;
}

// The WPL file's lines after the header, split at the tabs.
std::vector<std::vector<std::string>> wpl_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // QGC WPL 110
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream fields_in(line);
    for (std::string field; std::getline(fields_in, field, '\t');) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

TEST(ExportMissionEnd, LoiterIsTheDefaultAtTheLastWaypoint) {
  const GeoMission mission = b09_mission();
  const std::vector<MavlinkMissionItem> items = mavlink_mission_items(mission, {});
  const MavlinkMissionItem& end = items.back();
  EXPECT_EQ(end.command, kMavCmdNavLoiterUnlim);
  EXPECT_EQ(end.command, 17);
  EXPECT_EQ(end.frame, kMavFrameGlobalRelativeAlt);
  const GeoPoint& last = mission.waypoints.back().position;
  EXPECT_EQ(end.params[4], last.latitude_deg);
  EXPECT_EQ(end.params[5], last.longitude_deg);
  EXPECT_EQ(end.params[6], 100.0);
  EXPECT_EQ(end.params[2], 0.0) << "the autopilot's own loiter radius";
  EXPECT_EQ(items[items.size() - 2].command, kMavCmdNavWaypoint) << "after the last waypoint";
  EXPECT_EQ(count_with_command(items, kMavCmdNavLoiterUnlim), 1u);

  const nlohmann::json plan = nlohmann::json::parse(qgc_plan_text(mission, {}));
  expect_loadable_by_qgroundcontrol(plan);
  const nlohmann::json& saved = plan["mission"]["items"].back();
  EXPECT_EQ(saved["command"], 17);
  EXPECT_EQ(saved["frame"], 3);
  EXPECT_EQ(saved["AltitudeMode"], 1);
  EXPECT_EQ(saved["Altitude"], 100.0);
  EXPECT_TRUE(saved["params"][3].is_null()) << "yaw unset";

  const std::vector<std::vector<std::string>> rows = wpl_rows(waypoint_file_text(mission, {}));
  ASSERT_EQ(rows.size(), items.size() + 1);
  EXPECT_EQ(rows.back()[2], "3");
  EXPECT_EQ(rows.back()[3], "17");
  EXPECT_EQ(rows.back()[10], "100");
  EXPECT_EQ(rows.back()[8], rows[rows.size() - 2][8]) << "at the last waypoint's latitude";
}

TEST(ExportMissionEnd, RtlReturnsToLaunchInEveryFormat) {
  const GeoMission mission = b09_mission();
  const MissionOptions rtl = ending(MissionEnd::kReturnToLaunch);
  const std::vector<MavlinkMissionItem> items = mavlink_mission_items(mission, rtl);
  EXPECT_EQ(items.back().command, kMavCmdNavReturnToLaunch);
  EXPECT_EQ(items.back().command, 20);
  EXPECT_EQ(items.back().frame, kMavFrameMission);
  EXPECT_EQ(count_with_command(items, kMavCmdNavLoiterUnlim), 0u);

  const nlohmann::json plan = nlohmann::json::parse(qgc_plan_text(mission, rtl));
  expect_loadable_by_qgroundcontrol(plan);
  const nlohmann::json& saved = plan["mission"]["items"].back();
  EXPECT_EQ(saved["command"], 20);
  EXPECT_EQ(saved["frame"], 2);
  EXPECT_FALSE(saved.contains("Altitude")) << "no position: QGroundControl writes none";
  EXPECT_EQ(saved["params"], nlohmann::json::array({0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}));

  const std::vector<std::vector<std::string>> rows = wpl_rows(waypoint_file_text(mission, rtl));
  EXPECT_EQ(rows.back()[3], "20");
  EXPECT_EQ(rows.back()[2], "2");

  // GeoJSON and KML: on the last waypoint.
  const nlohmann::json doc = nlohmann::json::parse(geojson_text(mission, rtl));
  const std::vector<nlohmann::json> nodes = features_of_kind(doc, "node");
  EXPECT_EQ(nodes.back()["properties"]["mission_end"], "rtl");
  for (std::size_t n = 0; n + 1 < nodes.size(); ++n) {
    EXPECT_FALSE(nodes[n]["properties"].contains("mission_end")) << n;
  }
  const nlohmann::json loiter = nlohmann::json::parse(geojson_text(mission, {}));
  EXPECT_EQ(features_of_kind(loiter, "node").back()["properties"]["mission_end"], "loiter");
  EXPECT_NE(kml_text(mission, rtl).find("deg; then return to launch"), std::string::npos);
  EXPECT_NE(kml_text(mission, {}).find("deg; then loiter here"), std::string::npos);

  // With a recovery point, the .plan's rally point is where RTL goes.
  const fs::path dir = zoned_plan_dir("rtl_rally");
  const ExportPlan zoned = read_plan_directory(dir.string());
  const GeoMission recovering = make_geo_mission(zoned, resolve_geo_reference(zoned, {}), {});
  const nlohmann::json rally = nlohmann::json::parse(qgc_plan_text(recovering, rtl));
  EXPECT_EQ(rally["mission"]["items"].back()["command"], 20);
  EXPECT_EQ(rally["rallyPoints"]["points"].size(), 1u);
  EXPECT_NE(kml_text(recovering, rtl).find("the recovery point is the rally point"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(ExportAltitudeFrame, AmslAddsTheOriginAltitudeAndUsesFrameGlobal) {
  // A deck 15 m above the sea: the origin at 15 m, the flight 100 m above the origin.
  const GeoMission mission = b09_mission(15.0);
  MissionOptions amsl;
  amsl.altitude_frame = AltitudeFrame::kAmsl;
  for (const MavlinkMissionItem& item : mavlink_mission_items(mission, amsl)) {
    if (item.command == kMavCmdNavWaypoint || item.command == kMavCmdNavLoiterUnlim) {
      EXPECT_EQ(item.frame, kMavFrameGlobal);
      EXPECT_EQ(item.params[6], 115.0);
    }
  }
  const nlohmann::json plan = nlohmann::json::parse(qgc_plan_text(mission, amsl));
  expect_loadable_by_qgroundcontrol(plan);
  EXPECT_EQ(plan["mission"]["globalPlanAltitudeMode"], 2);  // AltitudeModeAbsolute
  const std::vector<nlohmann::json> waypoints = items_with_command(plan, 16);
  ASSERT_EQ(waypoints.size(), 31u);
  for (const nlohmann::json& waypoint : waypoints) {
    EXPECT_EQ(waypoint["frame"], 0);
    EXPECT_EQ(waypoint["AltitudeMode"], 2);
    EXPECT_EQ(waypoint["Altitude"], 115.0);
    EXPECT_EQ(waypoint["params"][6], 115.0);
  }
  EXPECT_EQ(plan["mission"]["plannedHomePosition"][2], 15.0) << "home stays at the origin";

  const std::vector<std::vector<std::string>> rows = wpl_rows(waypoint_file_text(mission, amsl));
  EXPECT_EQ(rows[0][10], "15") << "home";
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][3] == "16" || rows[r][3] == "17") {
      EXPECT_EQ(rows[r][2], "0") << r;
      EXPECT_EQ(rows[r][10], "115") << r;
    }
  }

  // Relative (the default): altitude_m above home, whatever the origin's altitude.
  const nlohmann::json relative = nlohmann::json::parse(qgc_plan_text(mission, {}));
  EXPECT_EQ(relative["mission"]["globalPlanAltitudeMode"], 1);
  for (const nlohmann::json& waypoint : items_with_command(relative, 16)) {
    EXPECT_EQ(waypoint["frame"], 3);
    EXPECT_EQ(waypoint["Altitude"], 100.0);
  }
  EXPECT_EQ(mission_altitude_m(mission.geo, AltitudeFrame::kRelative), 100.0);
  EXPECT_EQ(mission_altitude_m(mission.geo, AltitudeFrame::kAmsl), 115.0);
}

TEST(ExportAcceptance, RadiusIsTheWaypointsParamTwo) {
  const GeoMission mission = b09_mission();
  for (const nlohmann::json& waypoint :
       items_with_command(nlohmann::json::parse(qgc_plan_text(mission, {})), 16)) {
    EXPECT_EQ(waypoint["params"][1], 10.0) << "the default";
  }
  MissionOptions wide;
  wide.acceptance_m = 25.5;
  for (const nlohmann::json& waypoint :
       items_with_command(nlohmann::json::parse(qgc_plan_text(mission, wide)), 16)) {
    EXPECT_EQ(waypoint["params"][1], 25.5);
  }
  for (const std::vector<std::string>& row : wpl_rows(waypoint_file_text(mission, wide))) {
    if (row[3] == "16" && row[0] != "0") {
      EXPECT_EQ(row[5], "25.5");
    }
  }
}

TEST(ExportAcceptance, WarnsOnceWithTheCountAndTheClosestPair) {
  const GeoMission mission = b09_mission();
  // Independently: consecutive nodes of b09 closer than 12 m, and the closest of them.
  std::size_t pairs = 0;
  std::size_t closest = 0;
  double closest_m = std::numeric_limits<double>::infinity();
  for (std::size_t w = 0; w + 1 < mission.waypoints.size(); ++w) {
    const PlanNode& a = mission.waypoints[w].node;
    const PlanNode& b = mission.waypoints[w + 1].node;
    const double d = std::hypot(a.north_m - b.north_m, a.east_m - b.east_m);
    if (d < 12.0) ++pairs;
    if (d < closest_m) {
      closest_m = d;
      closest = w;
    }
  }
  ASSERT_GT(pairs, 1u) << "b09 flies 10.5 to 14 m per second";
  const std::optional<CloseWaypoints> close = waypoints_closer_than(mission, 12.0);
  ASSERT_TRUE(close.has_value());
  EXPECT_EQ(close->pairs, pairs);
  EXPECT_EQ(close->closest, closest);
  EXPECT_DOUBLE_EQ(close->closest_m, closest_m);
  EXPECT_FALSE(waypoints_closer_than(mission, closest_m).has_value()) << "closer than, not at";

  MissionOptions options;
  options.acceptance_m = 12.0;
  const std::vector<std::string> warnings =
      export_warnings(mission, ExportFormat::kQgcPlan, options);
  ASSERT_EQ(warnings.size(), 1u);
  char distance[32];
  std::snprintf(distance, sizeof distance, "%.2f m apart", closest_m);
  for (const std::string& part :
       {std::to_string(pairs) + " pairs of consecutive waypoints",
        std::string("(12 m, --acceptance-m)"),
        "waypoints " + std::to_string(closest) + " and " + std::to_string(closest + 1),
        std::string(distance), std::string("--tolerance-m")}) {
    EXPECT_NE(warnings[0].find(part), std::string::npos) << part << " not in: " << warnings[0];
  }
  EXPECT_EQ(export_warnings(mission, ExportFormat::kWaypointFile, options), warnings);
  EXPECT_TRUE(export_warnings(mission, ExportFormat::kKml, options).empty())
      << "KML has no acceptance radius";
  EXPECT_TRUE(export_warnings(mission, ExportFormat::kQgcPlan, {}).empty())
      << "b09's nodes are all 10 m apart or more";

  // On the command line: one stderr line, the file still written.
  const fs::path dir = export_scratch_dir("acceptance");
  for (const auto& entry : fs::directory_iterator(kOfflinePlanDir)) {
    fs::copy_file(entry.path(), dir / entry.path().filename());
  }
  const CliRun run = run_cli("export " + dir.string() + " --format qgc --acceptance-m 12");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(occurrences(run.output, "iceplan: warning: "), 1u) << run.output;
  EXPECT_NE(run.output.find(warnings[0]), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(dir / "mission.plan"));
  fs::remove_all(dir);
}

TEST(ExportMaxItems, MoreItemsThanTheLimitIsExitTwoWithNothingWritten) {
  const GeoMission mission = b09_mission();
  const std::size_t num_items = mavlink_mission_items(mission, {}).size();
  EXPECT_NO_THROW(require_within_item_limit(num_items, num_items));
  MissionOptions tight;
  tight.max_items = num_items - 1;
  try {
    static_cast<void>(export_text(mission, ExportFormat::kQgcPlan, tight));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("--max-items"), std::string::npos) << message;
    EXPECT_NE(message.find(std::to_string(num_items) + " items"), std::string::npos) << message;
    EXPECT_NE(message.find("--tolerance-m"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(static_cast<void>(export_text(mission, ExportFormat::kGeoJson, tight)))
      << "GeoJSON and KML are not uploaded: no item limit";

  const fs::path dir = export_scratch_dir("max_items");
  for (const auto& entry : fs::directory_iterator(kOfflinePlanDir)) {
    fs::copy_file(entry.path(), dir / entry.path().filename());
  }
  const auto before = snapshot_of(dir);
  for (const char* format : {"qgc", "wpl"}) {
    const CliRun run =
        run_cli("export " + dir.string() + " --format " + format + " --max-items 20");
    EXPECT_EQ(run.exit_code, 2) << format << ": " << run.output;
    EXPECT_NE(run.output.find("--max-items: the mission would have " + std::to_string(num_items) +
                              " items, more than 20"),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("--tolerance-m"), std::string::npos) << run.output;
    EXPECT_EQ(snapshot_of(dir), before) << "nothing written";
  }
  // Thinned within a few metres, the mission fits.
  const CliRun thinned =
      run_cli("export " + dir.string() + " --format qgc --max-items 30 --tolerance-m 3");
  EXPECT_EQ(thinned.exit_code, 0) << thinned.output;
  EXPECT_LE(nlohmann::json::parse(read_text(dir / "mission.plan"))["mission"]["items"].size(), 30u);
  fs::remove_all(dir);
}

TEST(ExportCliOptions, BadValuesOfEachNewFlagAreExitTwoNamingIt) {
  const fs::path dir = export_scratch_dir("bad_flags");
  for (const auto& entry : fs::directory_iterator(kOfflinePlanDir)) {
    fs::copy_file(entry.path(), dir / entry.path().filename());
  }
  const auto before = snapshot_of(dir);
  struct Case {
    std::string args;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"--end land", {"--end", "loiter", "rtl", "'land'"}},
      {"--end ''", {"--end", "loiter", "rtl"}},
      {"--altitude-frame agl", {"--altitude-frame", "relative", "amsl", "'agl'"}},
      {"--altitude-frame RELATIVE", {"--altitude-frame", "relative"}},
      {"--acceptance-m 0", {"--acceptance-m", "> 0", "'0'"}},
      {"--acceptance-m -5", {"--acceptance-m", "> 0"}},
      {"--acceptance-m nan", {"--acceptance-m", "> 0"}},
      {"--acceptance-m inf", {"--acceptance-m", "> 0"}},
      {"--acceptance-m ten", {"--acceptance-m", "'ten'"}},
      {"--max-items 0", {"--max-items", ">= 1", "'0'"}},
      {"--max-items -3", {"--max-items", ">= 1"}},
      {"--max-items 2.5", {"--max-items", ">= 1", "'2.5'"}},
      {"--max-items many", {"--max-items", "'many'"}},
  };
  for (const Case& c : cases) {
    for (const char* format : {"qgc", "kml"}) {
      const CliRun run = run_cli("export " + dir.string() + " --format " + format + " " + c.args);
      EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.output;
      for (const std::string& part : c.expected) {
        EXPECT_NE(run.output.find(part), std::string::npos)
            << c.args << ": '" << part << "' not in: " << run.output;
      }
    }
  }
  EXPECT_EQ(snapshot_of(dir), before) << "nothing written";

  // The library refuses the same values for callers other than the CLI.
  MissionOptions options;
  options.acceptance_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate_mission_options(options), InputError);
  options = {};
  options.max_items = 0;
  EXPECT_THROW(validate_mission_options(options), InputError);
  options = {};
  options.speed_step_mps = -1.0;
  EXPECT_THROW(validate_mission_options(options), InputError);
  EXPECT_EQ(parse_mission_end("rtl"), MissionEnd::kReturnToLaunch);
  EXPECT_EQ(parse_altitude_frame("amsl"), AltitudeFrame::kAmsl);
  EXPECT_STREQ(to_string(MissionEnd::kLoiter), "loiter");
  EXPECT_STREQ(to_string(AltitudeFrame::kRelative), "relative");

  // The good values work together.
  const CliRun good = run_cli("export " + dir.string() +
                              " --format wpl --end rtl --altitude-frame amsl --origin=75,-50,15 "
                              "--acceptance-m 5 --max-items 100");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  const std::vector<std::vector<std::string>> rows = wpl_rows(read_text(dir / "mission.waypoints"));
  EXPECT_EQ(rows.back()[3], "20");
  EXPECT_EQ(rows[1][2], "0");
  EXPECT_EQ(rows[1][5], "5");
  EXPECT_EQ(rows[1][10], "115");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace iceplan::testing
