// Exporting plans: the geo-reference (GeographicLib round trip, axes the right way round),
// reading output directories (offline, online, partial), thinning within its band, and each
// file format checked structurally against what its reader requires; then the CLI end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "export/format_checks.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "iceplan/writers.hpp"
#include "support/cli_runner.hpp"
#include "support/file_snapshot.hpp"

namespace {

namespace fs = std::filesystem;
using iceplan::ExportFormat;
using iceplan::GeoMission;
using iceplan::GeoReference;
using iceplan::InputError;
using iceplan::LocalPoint;
using iceplan::testing::expect_loadable_by_qgroundcontrol;
using iceplan::testing::expect_valid_geojson;
using iceplan::testing::features_of_kind;
using iceplan::testing::items_with_command;
using iceplan::testing::occurrences;

const fs::path kFixtures = fs::path(ICEPLAN_TEST_DATA_DIR) / "export";
const fs::path kOfflineDir = kFixtures / "b09_geo";  // a real `iceplan solve` with geo set
const fs::path kFlownDir = kFixtures / "flown";      // an online flight: flown.csv only
// A real `iceplan solve` of field row f02 with geo set: horizon.mesh: refined split its 60
// segments of 2 s into 119 of 0.5 to 2 s (120 nodes at their own t_s).
const fs::path kRefinedDir = kFixtures / "f02_refined";

GeoReference reference_at(double lat_deg, double lon_deg) {
  GeoReference geo;
  geo.origin_lat_deg = lat_deg;
  geo.origin_lon_deg = lon_deg;
  geo.origin_alt_m = 0.0;
  geo.altitude_m = 100.0;
  return geo;
}

fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("iceplan_export_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Expects `call` to throw InputError whose message contains every one of `parts`.
template <typename Call>
void expect_input_error(Call call, const std::vector<std::string>& parts) {
  try {
    call();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

// ---- Geo-reference --------------------------------------------------------------------------

TEST(GeoReference, RoundTripWithinAMillimetreOverTenKilometresAt75North) {
  const GeoReference geo = reference_at(75.0, -50.0);
  double worst_m = 0.0;
  for (double north = -5000.0; north <= 5000.0; north += 250.0) {
    for (double east = -5000.0; east <= 5000.0; east += 250.0) {
      for (const double up : {0.0, 100.0}) {
        const iceplan::GeoPoint point = iceplan::to_geodetic(geo, {north, east, up});
        const LocalPoint back = iceplan::to_local(geo, point);
        worst_m =
            std::max(worst_m, std::hypot(back.north_m - north, back.east_m - east, back.up_m - up));
      }
    }
  }
  EXPECT_LT(worst_m, 1e-3);
}

// Independent of GeographicLib: a kilometre north or east at 75 deg N moves the latitude or
// longitude by 1 km over WGS84's meridional or prime-vertical radius of curvature.
TEST(GeoReference, NorthIsLatitudeAndEastIsLongitude) {
  const double a = 6378137.0;
  const double f = 1.0 / 298.257223563;
  const double e2 = f * (2.0 - f);
  const double phi = 75.0 * std::numbers::pi / 180.0;
  const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  const double meridional_m = a * (1.0 - e2) / std::pow(w, 1.5);
  const double prime_vertical_m = a / std::sqrt(w);
  const double rad_to_deg = 180.0 / std::numbers::pi;
  const GeoReference geo = reference_at(75.0, -50.0);

  const iceplan::GeoPoint north = iceplan::to_geodetic(geo, {1000.0, 0.0, 0.0});
  EXPECT_NEAR(north.latitude_deg - 75.0, 1000.0 / meridional_m * rad_to_deg, 1e-7);
  EXPECT_NEAR(north.longitude_deg, -50.0, 1e-12);
  const iceplan::GeoPoint east = iceplan::to_geodetic(geo, {0.0, 1000.0, 0.0});
  EXPECT_NEAR(east.longitude_deg + 50.0, 1000.0 / (prime_vertical_m * std::cos(phi)) * rad_to_deg,
              1e-7);
  // The tangent plane leaves the parallel, which curves poleward: d^2 tan(phi) / (2 N) south.
  EXPECT_NEAR(
      east.latitude_deg - 75.0,
      -1000.0 * 1000.0 * std::tan(phi) / (2.0 * prime_vertical_m) / meridional_m * rad_to_deg,
      1e-8);
}

TEST(GeoReference, LatitudeOutsideNinetyDegreesIsBadInput) {
  for (const double lat : {90.5, -91.0, std::nan("")}) {
    expect_input_error([&] { iceplan::validate_geo_reference(reference_at(lat, 0.0), "--origin"); },
                       {"--origin", "latitude", "[-90, 90]"});
  }
  expect_input_error([] { iceplan::validate_geo_reference(reference_at(0.0, 181.0), "x"); },
                     {"longitude"});
  EXPECT_NO_THROW(iceplan::validate_geo_reference(reference_at(-90.0, 180.0), "x"));
}

TEST(GeoReference, OriginOptionParsesTwoOrThreeNumbers) {
  iceplan::GeoOverride two;
  iceplan::parse_origin("75.5,-50", two);
  EXPECT_EQ(*two.origin_lat_deg, 75.5);
  EXPECT_EQ(*two.origin_lon_deg, -50.0);
  EXPECT_FALSE(two.origin_alt_m.has_value());
  iceplan::GeoOverride three;
  iceplan::parse_origin("75, -50, 12.5", three);
  EXPECT_EQ(*three.origin_alt_m, 12.5);
  for (const char* bad : {"75", "75,-50,1,2", "north,east", "75,", ""}) {
    iceplan::GeoOverride ignored;
    expect_input_error([&] { iceplan::parse_origin(bad, ignored); }, {"--origin", "LAT,LON"});
  }
}

TEST(GeoReference, OverridesWinOverSummaryAndNeitherNamesBothWays) {
  iceplan::ExportPlan plan = iceplan::read_plan_directory(kOfflineDir.string());
  ASSERT_TRUE(plan.geo.has_value());
  iceplan::GeoOverride override_geo;
  override_geo.altitude_m = 250.0;
  GeoReference geo = iceplan::resolve_geo_reference(plan, override_geo);
  EXPECT_EQ(geo.origin_lat_deg, 75.0);
  EXPECT_EQ(geo.altitude_m, 250.0);
  iceplan::parse_origin("-70,10", override_geo);
  geo = iceplan::resolve_geo_reference(plan, override_geo);
  EXPECT_EQ(geo.origin_lat_deg, -70.0);
  EXPECT_EQ(geo.origin_lon_deg, 10.0);

  plan.geo.reset();
  expect_input_error([&] { iceplan::resolve_geo_reference(plan, {}); },
                     {"no geo-reference", "--origin", "geo:"});
  iceplan::GeoOverride far_north;
  iceplan::parse_origin("95,0", far_north);
  expect_input_error([&] { iceplan::resolve_geo_reference(plan, far_north); },
                     {"--origin", "latitude"});
}

// ---- Output directories ---------------------------------------------------------------------

TEST(PlanDirectory, ReadsAnOfflinePlanWithInputsAndUncertainty) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kOfflineDir.string());
  EXPECT_EQ(plan.scenario, "b09-uncertainty-1-target");
  EXPECT_EQ(plan.path_file, "waypoints.csv");
  ASSERT_EQ(plan.nodes.size(), 31u);
  EXPECT_EQ(plan.nodes[0].speed_mps, 11.2);
  EXPECT_EQ(plan.nodes[0].heading_rad, 1.0);
  EXPECT_EQ(plan.nodes[30].t_s, 30.0);
  EXPECT_EQ(plan.extra_columns, (std::vector<std::string>{"accel_mps2", "bank_rad", "U_berg-a"}));
  EXPECT_EQ(plan.nodes[0].extras, (std::vector<double>{3.0, -0.5235987755982988, 100.0}));
  ASSERT_EQ(plan.targets.size(), 1u);
  EXPECT_EQ(plan.targets[0].name, "berg-a");
  EXPECT_FALSE(plan.targets[0].drifts());
  ASSERT_TRUE(plan.geo.has_value());
  EXPECT_EQ(plan.geo->origin_lon_deg, -50.0);
}

// A refined mesh: waypoints.csv has summary.json's horizon.nodes rows, not segments + 1, at
// non-uniform times, and a mission is made from every node or from a thinned subset.
TEST(PlanDirectory, ReadsARefinedPlanAtItsOwnNodeTimes) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kRefinedDir.string());
  ASSERT_EQ(plan.nodes.size(), 120u);
  double shortest = INFINITY, longest = 0.0;
  for (std::size_t j = 1; j < plan.nodes.size(); ++j) {
    const double step = plan.nodes[j].t_s - plan.nodes[j - 1].t_s;
    ASSERT_GT(step, 0.0) << j;
    shortest = std::min(shortest, step);
    longest = std::max(longest, step);
  }
  EXPECT_LT(shortest, 1.0);
  EXPECT_DOUBLE_EQ(longest, 2.0);
  EXPECT_DOUBLE_EQ(plan.nodes.back().t_s, 120.0);
  const iceplan::GeoReference geo = iceplan::resolve_geo_reference(plan, {});
  EXPECT_EQ(iceplan::make_geo_mission(plan, geo, {}).waypoints.size(), 120u);
  const GeoMission thinned = iceplan::make_geo_mission(plan, geo, {1, 2.0});
  EXPECT_LT(thinned.waypoints.size(), 120u);
  EXPECT_GE(thinned.waypoints.size(), 2u);
}

TEST(PlanDirectory, FallsBackToFlownCsvOfAnOnlineFlight) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kFlownDir.string());
  EXPECT_EQ(plan.path_file, "flown.csv");
  EXPECT_EQ(plan.nodes.size(), 31u);
  EXPECT_EQ(plan.extra_columns, (std::vector<std::string>{"accel_mps2", "bank_rad", "U_berg-a"}));
  ASSERT_EQ(plan.targets.size(), 1u);
  EXPECT_TRUE(plan.targets[0].drifts());
  EXPECT_EQ(plan.geo->altitude_m, 120.0);
}

TEST(PlanDirectory, MissingOrPartialDirectoriesNameWhatIsWrong) {
  expect_input_error([] { iceplan::read_plan_directory("/nonexistent/plan"); },
                     {"/nonexistent/plan", "does not exist"});

  const fs::path only_summary = scratch_dir("only_summary");
  fs::copy_file(kOfflineDir / "summary.json", only_summary / "summary.json");
  expect_input_error([&] { iceplan::read_plan_directory(only_summary.string()); },
                     {"waypoints.csv", "flown.csv"});

  const fs::path no_summary = scratch_dir("no_summary");
  fs::copy_file(kOfflineDir / "waypoints.csv", no_summary / "waypoints.csv");
  expect_input_error([&] { iceplan::read_plan_directory(no_summary.string()); },
                     {"summary.json", "missing"});

  // A file cut short mid-row, as a copy interrupted halfway leaves it.
  const fs::path truncated = scratch_dir("truncated");
  fs::copy_file(kOfflineDir / "summary.json", truncated / "summary.json");
  std::string waypoints = read_text(kOfflineDir / "waypoints.csv");
  waypoints.resize(waypoints.size() - 30);
  std::ofstream(truncated / "waypoints.csv") << waypoints;
  expect_input_error([&] { iceplan::read_plan_directory(truncated.string()); },
                     {"waypoints.csv:32", "truncated"});

  // inputs.csv from a shorter run next to this run's waypoints.csv.
  const fs::path mixed = scratch_dir("mixed");
  for (const char* file : {"summary.json", "waypoints.csv"}) {
    fs::copy_file(kOfflineDir / file, mixed / file);
  }
  std::ifstream inputs(kOfflineDir / "inputs.csv");
  std::ofstream short_inputs(mixed / "inputs.csv");
  std::string line;
  for (int i = 0; i < 10 && std::getline(inputs, line); ++i) short_inputs << line << "\n";
  short_inputs.close();
  expect_input_error([&] { iceplan::read_plan_directory(mixed.string()); },
                     {"inputs.csv", "9 rows", "31"});

  const fs::path no_column = scratch_dir("no_column");
  fs::copy_file(kOfflineDir / "summary.json", no_column / "summary.json");
  std::ofstream(no_column / "waypoints.csv") << "node,t_s,north_m,east_m,speed_mps\n0,0,0,0,11\n"
                                                "1,1,1,1,11\n";
  expect_input_error([&] { iceplan::read_plan_directory(no_column.string()); },
                     {"waypoints.csv", "heading_rad"});

  const fs::path bad_json = scratch_dir("bad_json");
  fs::copy_file(kOfflineDir / "waypoints.csv", bad_json / "waypoints.csv");
  std::ofstream(bad_json / "summary.json") << "{\"scenario\": ";
  expect_input_error([&] { iceplan::read_plan_directory(bad_json.string()); },
                     {"summary.json", "JSON"});
  for (const fs::path& dir : {only_summary, no_summary, truncated, mixed, no_column, bad_json}) {
    fs::remove_all(dir);
  }
}

// ---- Thinning -------------------------------------------------------------------------------

TEST(Thinning, EveryNthKeepsTheLastNode) {
  EXPECT_EQ(iceplan::thin_every(31, 5), (std::vector<std::size_t>{0, 5, 10, 15, 20, 25, 30}));
  EXPECT_EQ(iceplan::thin_every(31, 7), (std::vector<std::size_t>{0, 7, 14, 21, 28, 30}));
  EXPECT_EQ(iceplan::thin_every(3, 100), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(iceplan::thin_every(4, 1).size(), 4u);
  expect_input_error([] { iceplan::validate_thinning({0, 0.0}); }, {"--every"});
  expect_input_error([] { iceplan::validate_thinning({1, -1.0}); }, {"--tolerance-m"});
}

TEST(Thinning, ToleranceDropsCollinearNodes) {
  std::vector<LocalPoint> line;
  for (int i = 0; i <= 20; ++i) line.push_back({3.0 * i, -2.0 * i, 0.0});
  EXPECT_EQ(iceplan::thin_to_tolerance(line, 0.01), (std::vector<std::size_t>{0, 20}));
}

double distance_to_polyline(double north, double east, const std::vector<LocalPoint>& line) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double dn = line[i + 1].north_m - line[i].north_m;
    const double de = line[i + 1].east_m - line[i].east_m;
    const double length2 = dn * dn + de * de;
    const double s =
        length2 > 0.0
            ? std::clamp(((north - line[i].north_m) * dn + (east - line[i].east_m) * de) / length2,
                         0.0, 1.0)
            : 0.0;
    best = std::min(best,
                    std::hypot(north - line[i].north_m - s * dn, east - line[i].east_m - s * de));
  }
  return best;
}

// The farthest any point of `from` (sampled densely along each segment) is from `to`.
double one_sided_distance(const std::vector<LocalPoint>& from, const std::vector<LocalPoint>& to) {
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < from.size(); ++i) {
    for (int k = 0; k <= 64; ++k) {
      const double s = k / 64.0;
      worst = std::max(worst, distance_to_polyline(
                                  from[i].north_m + s * (from[i + 1].north_m - from[i].north_m),
                                  from[i].east_m + s * (from[i + 1].east_m - from[i].east_m), to));
    }
  }
  return worst;
}

TEST(Thinning, ThinnedPathNeverLeavesTheToleranceBand) {
  // The b09 plan (a turn and a loop over its target) and a dense spiral, as flown.csv has.
  std::vector<LocalPoint> b09;
  for (const iceplan::PlanNode& node : iceplan::read_plan_directory(kOfflineDir.string()).nodes) {
    b09.push_back({node.north_m, node.east_m, 0.0});
  }
  std::vector<LocalPoint> spiral;
  for (int i = 0; i < 600; ++i) {
    const double angle = 0.05 * i;
    spiral.push_back({(20.0 + 0.4 * i) * std::cos(angle), (20.0 + 0.4 * i) * std::sin(angle), 0.0});
  }
  for (const std::vector<LocalPoint>* path : {&b09, &spiral}) {
    std::size_t previous_kept = path->size() + 1;
    for (const double tolerance_m : {0.25, 1.0, 3.0, 10.0, 40.0}) {
      const std::vector<std::size_t> kept = iceplan::thin_to_tolerance(*path, tolerance_m);
      ASSERT_GE(kept.size(), 2u);
      EXPECT_EQ(kept.front(), 0u);
      EXPECT_EQ(kept.back(), path->size() - 1);
      std::vector<LocalPoint> thinned;
      for (const std::size_t k : kept) thinned.push_back((*path)[k]);
      EXPECT_LE(one_sided_distance(thinned, *path), tolerance_m + 1e-9) << tolerance_m;
      EXPECT_LE(one_sided_distance(*path, thinned), tolerance_m + 1e-9) << tolerance_m;
      EXPECT_LE(kept.size(), previous_kept) << "a looser band never needs more waypoints";
      previous_kept = kept.size();
    }
    EXPECT_LT(previous_kept, path->size() / 3) << "40 m thins a path of tens of metres a lot";
  }
}

// ---- Formats --------------------------------------------------------------------------------

GeoMission offline_mission(const iceplan::Thinning& thinning = {}) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kOfflineDir.string());
  return iceplan::make_geo_mission(plan, iceplan::resolve_geo_reference(plan, {}), thinning);
}

GeoMission flown_mission() {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kFlownDir.string());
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
  EXPECT_STREQ(iceplan::default_export_file_name(ExportFormat::kQgcPlan), "mission.plan");
  EXPECT_STREQ(iceplan::default_export_file_name(ExportFormat::kWaypointFile), "mission.waypoints");
}

TEST(Formats, FileIsWrittenAtomically) {
  const fs::path dir = scratch_dir("atomic");
  const std::string path = (dir / "mission.plan").string();
  iceplan::write_file_atomically(path, "first\n");
  iceplan::write_file_atomically(path, "second\n");
  EXPECT_EQ(read_text(path), "second\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  expect_input_error([&] { iceplan::write_file_atomically((dir / "no/such/x.plan").string(), ""); },
                     {"no/such", "does not exist"});
  fs::remove_all(dir);
}

// ---- The command line -----------------------------------------------------------------------

using iceplan::testing::CliRun;
using iceplan::testing::run_cli;

const std::string kScenario =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/b09_uncertainty_1target.yaml";

TEST(ExportCli, SolvedPlanExportsToEveryFormat) {
  const fs::path out = fs::temp_directory_path() / "iceplan_export_test_cli_solve";
  fs::remove_all(out);
  const CliRun solve = run_cli("solve " + kScenario + " --quiet --out " + out.string() +
                               " --set geo.origin_lat_deg=75.0 --set geo.origin_lon_deg=-50.0");
  ASSERT_EQ(solve.exit_code, 0) << solve.output;
  for (const char* format : {"qgc", "wpl", "geojson", "kml"}) {
    const CliRun run = run_cli("export " + out.string() + " --format " + format);
    EXPECT_EQ(run.exit_code, 0) << format << ": " << run.output;
  }
  const nlohmann::json plan = nlohmann::json::parse(read_text(out / "mission.plan"));
  expect_loadable_by_qgroundcontrol(plan);
  expect_valid_geojson(nlohmann::json::parse(read_text(out / "mission.geojson")));
  EXPECT_EQ(read_text(out / "mission.waypoints").rfind("QGC WPL 110\n", 0), 0u);
  EXPECT_NE(read_text(out / "mission.kml").find("</kml>"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }

  const CliRun thinned =
      run_cli("export " + out.string() + " --format qgc --every 5 -o " + (out / "t.plan").string());
  ASSERT_EQ(thinned.exit_code, 0) << thinned.output;
  EXPECT_EQ(items_with_command(nlohmann::json::parse(read_text(out / "t.plan")), 16).size(), 7u);
  fs::remove_all(out);
}

TEST(ExportCli, BadInputExitsTwoWithAMessage) {
  const fs::path dir = scratch_dir("cli_bad");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv"}) {
    fs::copy_file(kOfflineDir / file, dir / file);
  }
  // A summary without geo, as a scenario without a geo: section leaves it.
  nlohmann::json summary = nlohmann::json::parse(read_text(kOfflineDir / "summary.json"));
  summary.erase("geo");
  std::ofstream(dir / "summary.json") << summary.dump(2);
  const std::string outdir = dir.string();

  const CliRun no_origin = run_cli("export " + outdir + " --format qgc");
  EXPECT_EQ(no_origin.exit_code, 2) << no_origin.output;
  EXPECT_NE(no_origin.output.find("--origin"), std::string::npos) << no_origin.output;
  EXPECT_NE(no_origin.output.find("geo:"), std::string::npos) << no_origin.output;
  EXPECT_FALSE(fs::exists(dir / "mission.plan"));

  const CliRun with_origin =
      run_cli("export " + outdir + " --format wpl --origin=-75.5,10,3 --altitude-m 80");
  EXPECT_EQ(with_origin.exit_code, 0) << with_origin.output;
  EXPECT_NE(read_text(dir / "mission.waypoints").find("\t-75.5\t10\t3\t1\n"), std::string::npos);

  struct Case {
    std::string args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"export " + outdir + " --format shapefile --origin=75,-50", "shapefile"},
      {"export " + outdir + " --format qgc --origin=95,-50", "latitude"},
      {"export " + outdir + " --format qgc --origin=75", "--origin"},
      {"export " + outdir + " --format qgc --origin=75,-50 --every 2 --tolerance-m 3",
       "--tolerance-m"},
      {"export " + outdir + " --format qgc --origin=75,-50 --tolerance-m 0", "--tolerance-m"},
      {"export " + outdir + " --format qgc --origin=75,-50 --every 0", "--every"},
      {"export /nonexistent/plan --format qgc --origin=75,-50", "/nonexistent/plan"},
      {"export " + kFixtures.string() + " --format qgc --origin=75,-50", "flown.csv"},
      {"export " + outdir + " --format qgc --origin=75,-50 -o /nonexistent/dir/m.plan",
       "/nonexistent/dir"},
  };
  for (const Case& c : cases) {
    const CliRun run = run_cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.args << ": " << run.output;
  }
  EXPECT_FALSE(fs::exists(dir / "mission.plan"));
  fs::remove_all(dir);
}

}  // namespace

TEST(ExportCli, ExistingOutputFileIsLeftAloneUnlessForced) {
  const fs::path dir = scratch_dir("cli_existing");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv", "summary.json"}) {
    fs::copy_file(kOfflineDir / file, dir / file);
  }
  const fs::path users = dir / "users_mission.plan";
  std::ofstream(users) << "the user's own file\n";
  const std::string args =
      "export " + dir.string() + " --format qgc --origin=75,-50 -o " + users.string();

  const CliRun refused = run_cli(args);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(users.string()), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  EXPECT_EQ(read_text(users), "the user's own file\n");

  const CliRun forced = run_cli(args + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  expect_loadable_by_qgroundcontrol(nlohmann::json::parse(read_text(users)));

  // OUTDIR's own mission file is iceplan's: exporting again replaces it without --force.
  ASSERT_EQ(run_cli("export " + dir.string() + " --format wpl --origin=75,-50").exit_code, 0);
  EXPECT_EQ(run_cli("export " + dir.string() + " --format wpl --origin=75,-50").exit_code, 0);
  fs::remove_all(dir);
}

namespace {

using iceplan::testing::snapshot_of;

// A plan directory copied by a user (no .iceplan-output): its mission.* are replaced only when
// iceplan wrote them, as -o FILE is; a directory iceplan wrote is iceplan's to rewrite.
TEST(ExportCli, MissionFileIceplanDidNotWriteIsLeftAloneUnlessForced) {
  const fs::path dir = scratch_dir("cli_users_mission");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv", "summary.json"}) {
    fs::copy_file(kOfflineDir / file, dir / file);
  }
  std::ofstream(dir / "mission.plan") << "the user's own plan\n";
  const auto before = snapshot_of(dir);
  const std::string args = "export " + dir.string() + " --format qgc";
  const CliRun refused = run_cli(args);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find((dir / "mission.plan").string()), std::string::npos)
      << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  EXPECT_EQ(snapshot_of(dir), before);  // nothing written, the user's file unchanged

  const CliRun forced = run_cli(args + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  expect_loadable_by_qgroundcontrol(nlohmann::json::parse(read_text(dir / "mission.plan")));

  // The mission files iceplan wrote there it may replace; a record that is a link proves nothing.
  ASSERT_EQ(run_cli("export " + dir.string() + " --format kml").exit_code, 0);
  EXPECT_EQ(read_text(dir / ".iceplan-exports"), "mission.plan\nmission.kml\n");
  EXPECT_EQ(run_cli("export " + dir.string() + " --format kml").exit_code, 0);
  EXPECT_EQ(run_cli(args).exit_code, 0);
  fs::remove(dir / ".iceplan-exports");
  std::ofstream(dir / "list.txt") << "mission.kml\n";
  fs::create_symlink("list.txt", dir / ".iceplan-exports");
  const auto linked = snapshot_of(dir);
  const CliRun link = run_cli("export " + dir.string() + " --format kml");
  EXPECT_EQ(link.exit_code, 2) << link.output;
  EXPECT_NE(link.output.find(".iceplan-exports"), std::string::npos) << link.output;
  EXPECT_EQ(snapshot_of(dir), linked);
  fs::remove_all(dir);

  // An iceplan solve's directory has the marker: its mission files are iceplan's.
  const fs::path solved = scratch_dir("cli_solved_mission");
  fs::remove_all(solved);
  ASSERT_EQ(run_cli("solve " + kScenario + " --quiet --out " + solved.string() +
                    " --set geo.origin_lat_deg=75.0 --set geo.origin_lon_deg=-50.0")
                .exit_code,
            0);
  std::ofstream(solved / "mission.kml") << "written before, by whoever\n";
  EXPECT_EQ(run_cli("export " + solved.string() + " --format kml").exit_code, 0);
  EXPECT_NE(read_text(solved / "mission.kml").find("</kml>"), std::string::npos);
  EXPECT_FALSE(fs::exists(solved / ".iceplan-exports"));
  fs::remove_all(solved);
}

TEST(ExportCli, FlightAltitudeMustBeFiniteAndAtLeastTheMinimumNamingWhereItCameFrom) {
  const fs::path dir = scratch_dir("cli_altitude");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv", "summary.json"}) {
    fs::copy_file(kOfflineDir / file, dir / file);
  }
  const auto before = snapshot_of(dir);
  for (const char* altitude : {"nan", "inf", "0", "-50", "0.5"}) {
    const CliRun run = run_cli("export " + dir.string() + " --format qgc --altitude-m " + altitude);
    EXPECT_EQ(run.exit_code, 2) << altitude << ": " << run.output;
    EXPECT_NE(run.output.find("--altitude-m"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(">= 1"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("summary.json"), std::string::npos) << run.output;
  }
  EXPECT_EQ(snapshot_of(dir), before);
  EXPECT_EQ(run_cli("export " + dir.string() + " --format qgc --altitude-m 1").exit_code, 0);

  // The same bound on the altitude summary.json gives, named as summary.json's.
  nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  summary["geo"]["altitude_m"] = 0.0;
  std::ofstream(dir / "summary.json") << summary.dump(2);
  const CliRun from_summary = run_cli("export " + dir.string() + " --format kml");
  EXPECT_EQ(from_summary.exit_code, 2) << from_summary.output;
  EXPECT_NE(from_summary.output.find("summary.json: geo"), std::string::npos)
      << from_summary.output;
  EXPECT_FALSE(fs::exists(dir / "mission.kml"));
  fs::remove_all(dir);
}

}  // namespace
