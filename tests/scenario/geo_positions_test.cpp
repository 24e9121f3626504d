// Positions in latitude and longitude: every section that takes north_m/east_m also takes
// lat_deg/lon_deg about the geo: origin, and targets_from reads targets from GeoJSON. Degrees
// must give the scenario (and so the NLP) that metres give, and every misuse is a ScenarioError
// naming the file and the key.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/geo.hpp"
#include "iceplan/scenario.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "scenario/yaml_reader.hpp"
#include "support/cli_runner.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

constexpr double kMillimetre = 1e-3;
const GeoReference kGeo{75.0, -50.0, 0.0, 120.0};

std::string data_path(const std::string& name) {
  return std::string(ICEPLAN_TEST_DATA_DIR) + "/" + name;
}

std::string geo_section() {
  return "geo: {origin_lat_deg: " + format_number(kGeo.origin_lat_deg) +
         ", origin_lon_deg: " + format_number(kGeo.origin_lon_deg) + ", altitude_m: 120}\n";
}

// `lat_deg: .., lon_deg: ..` (with `prefix` before each key) of the point of the tangent plane at
// north/east, as summary.json and the exporters turn metres into degrees.
std::string degrees_of(double north_m, double east_m, const std::string& prefix = "") {
  const GeoPoint point = to_geodetic(kGeo, {north_m, east_m, 0.0});
  return prefix + "lat_deg: " + format_number(point.latitude_deg) + ", " + prefix +
         "lon_deg: " + format_number(point.longitude_deg);
}

std::string metres_of(double north_m, double east_m, const std::string& prefix = "") {
  return prefix + "north_m: " + format_number(north_m) + ", " + prefix +
         "east_m: " + format_number(east_m);
}

// One scenario with a position in every section that has one, written with `position`.
template <typename Position>
std::string every_position(Position position) {
  return "name: every-position\n"
         "horizon: {segments: 8, segment_length_s: 1.0}\n" +
         geo_section() + "uav:\n  start: {" + position(-30.0, 20.0, "") +
         ", speed_mps: 12.0, heading_rad: 0.7}\n"
         "targets:\n"
         "  - {name: berg-a, " +
         position(1200.0, 900.0, "") +
         ", drift_north_mps: 0.3}\n"
         "  - grid: {" +
         position(-800.0, 400.0, "origin_") +
         ", rows: 2, cols: 2, spacing_m: 150}\n"
         "uncertainty: {alpha: 0.0, b: 5.0, k: 0.05, gamma: 100.0, initial: 100.0}\n"
         "objective:\n  kind: uncertainty\n  weights: {target: 10.0, accel: 1.0, bank: 0.1}\n"
         "planner: {targets: constant_velocity}\n"
         "vessel: {" +
         position(-400.0, -300.0, "") +
         ", speed_mps: 2.0, course_rad: 0.4}\n"
         "zones:\n"
         "  - {name: ship, kind: keep_out, " +
         position(150.0, 160.0, "") +
         ", radius_m: 30.0, margin_m: 5.0}\n"
         "  - {name: radio, kind: keep_in, centre: vessel, radius_m: 6000.0}\n"
         "recovery: {radius_m: 60.0}\n";
}

Scenario in_metres() { return load_scenario_text(every_position(metres_of), "metres.yaml"); }
Scenario in_degrees() {
  return load_scenario_text(every_position([](double n, double e, const std::string& prefix) {
                              return degrees_of(n, e, prefix);
                            }),
                            "degrees.yaml");
}

void expect_same_position(double north_a, double east_a, double north_b, double east_b,
                          const std::string& what) {
  EXPECT_NEAR(north_a, north_b, kMillimetre) << what;
  EXPECT_NEAR(east_a, east_b, kMillimetre) << what;
}

TEST(GeoPositions, DegreesGiveTheScenarioMetresGiveToAMillimetre) {
  const Scenario m = in_metres();
  const Scenario d = in_degrees();
  expect_same_position(m.start.north_m, m.start.east_m, d.start.north_m, d.start.east_m,
                       "uav.start");
  ASSERT_EQ(m.targets.size(), 5u);
  ASSERT_EQ(d.targets.size(), m.targets.size());
  for (std::size_t t = 0; t < m.targets.size(); ++t) {
    EXPECT_EQ(d.targets[t].name, m.targets[t].name);
    expect_same_position(m.targets[t].north_m, m.targets[t].east_m, d.targets[t].north_m,
                         d.targets[t].east_m, m.targets[t].name);
  }
  ASSERT_TRUE(d.vessel.has_value());
  expect_same_position(m.vessel->north_m, m.vessel->east_m, d.vessel->north_m, d.vessel->east_m,
                       "vessel");
  ASSERT_EQ(d.zones.size(), 2u);
  for (std::size_t z = 0; z < m.zones.size(); ++z) {
    expect_same_position(m.zones[z].north_m, m.zones[z].east_m, d.zones[z].north_m,
                         d.zones[z].east_m, m.zones[z].name);
  }
  // The grid's cells are metres from its origin, wherever that was given.
  EXPECT_NEAR(d.targets[4].north_m - d.targets[1].north_m, 150.0, kMillimetre);
}

TEST(GeoPositions, DegreesGiveTheNlpMetresGive) {
  const Scenario m = in_metres();
  const Scenario d = in_degrees();
  const CollocationNlp nlp_m(m);
  const CollocationNlp nlp_d(d);
  const Layout& layout = nlp_m.layout();
  ASSERT_EQ(nlp_d.layout().num_variables(), layout.num_variables());
  ASSERT_EQ(nlp_d.layout().num_constraints(), layout.num_constraints());

  const Eigen::VectorXd z = straight_flight_guess(m, layout);
  Eigen::VectorXd g_m(layout.num_constraints());
  Eigen::VectorXd g_d(layout.num_constraints());
  ASSERT_TRUE(nlp_m.constraints(z.data(), g_m.data()));
  ASSERT_TRUE(nlp_d.constraints(z.data(), g_d.data()));
  // Positions agree to far below a millimetre; the rows are metres, m/s or (rho / r)^2.
  EXPECT_LT((g_m - g_d).lpNorm<Eigen::Infinity>(), 1e-6);
  double f_m = 0.0;
  double f_d = 0.0;
  ASSERT_TRUE(nlp_m.objective(z.data(), f_m));
  ASSERT_TRUE(nlp_d.objective(z.data(), f_d));
  EXPECT_NEAR(f_m, f_d, 1e-9 * std::abs(f_m));
  // Node 0 is fixed to the start: the bounds carry the start position.
  EXPECT_LT((nlp_m.lower_bounds() - nlp_d.lower_bounds()).lpNorm<Eigen::Infinity>(), kMillimetre);
}

TEST(GeoPositions, OriginIsTheZeroAndNorthIsLatitude) {
  const Scenario s = load_scenario_text(
      every_position([](double n, double e, const std::string& prefix) {
        return n == -30.0 ? prefix + "lat_deg: 75.0, " + prefix + "lon_deg: -50.0"
                          : metres_of(n, e, prefix);
      }),
      "inline.yaml");
  EXPECT_NEAR(s.start.north_m, 0.0, 1e-9);
  EXPECT_NEAR(s.start.east_m, 0.0, 1e-9);
  const Scenario north =
      load_scenario_text(every_position(metres_of), "inline.yaml",
                         {parse_override("targets[0]={name: b, lat_deg: 75.01, lon_deg: -50}")});
  // 0.01 degrees of latitude at 75 N: about 1116 m (the meridional radius is 6.395e6 m).
  EXPECT_NEAR(north.targets[0].north_m, 1116.2, 1.0);
  EXPECT_NEAR(north.targets[0].east_m, 0.0, 1e-6);
}

// An override of a degree key reads as if written in the file.
TEST(GeoPositions, OverridesSetDegreesAsIfWrittenInTheFile) {
  const std::string text = every_position(
      [](double n, double e, const std::string& prefix) { return degrees_of(n, e, prefix); });
  const Scenario moved =
      load_scenario_text(text, "inline.yaml",
                         {parse_override("targets[0].lat_deg=75.02"),
                          parse_override("targets[1].grid.origin_lon_deg=-50.01")});
  EXPECT_NEAR(moved.targets[0].north_m, 2232.5, 2.0);
  EXPECT_LT(moved.targets[1].east_m, -280.0);  // 0.01 deg of longitude at 75 N is 289 m
  const Scenario appended = load_scenario_text(
      text, "inline.yaml",
      {parse_override("targets[2]={name: berg-c, lat_deg: 75.001, lon_deg: -50.002}")});
  ASSERT_EQ(appended.targets.size(), 6u);
  EXPECT_EQ(appended.targets[5].name, "berg-c");
  EXPECT_GT(appended.targets[5].north_m, 100.0);
}

struct BadPosition {
  const char* name;
  const char* section;  // appended to the scenario, after `geo` when with_geo
  std::vector<std::string> overrides;
  bool with_geo;
  const char* file;      // the file the message names: "inline.yaml" or "--set"
  const char* key;       // the key path the error names
  const char* expected;  // a part of the message
};

std::ostream& operator<<(std::ostream& out, const BadPosition& bad) { return out << bad.name; }

std::string with_position_section(const BadPosition& bad) {
  std::string text =
      "name: bad-position\n"
      "horizon: {segments: 8, segment_length_s: 1.0}\n"
      "uav:\n  start: {north_m: 0.0, east_m: 0.0, speed_mps: 12.0, heading_rad: 0.7}\n"
      "objective:\n  kind: uncertainty\n  weights: {target: 10.0, accel: 1.0, bank: 0.1}\n";
  if (bad.with_geo) text += geo_section();
  return text + bad.section;
}

class BadGeoPosition : public ::testing::TestWithParam<BadPosition> {};

TEST_P(BadGeoPosition, NamesTheKeyAndWhatWasExpected) {
  const BadPosition& bad = GetParam();
  std::vector<Override> overrides;
  for (const std::string& text : bad.overrides) overrides.push_back(parse_override(text));
  try {
    load_scenario_text(with_position_section(bad), "inline.yaml", overrides);
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.file(), bad.file) << what;
    EXPECT_EQ(error.key(), bad.key) << what;
    EXPECT_NE(what.find(std::string(bad.key) + ": "), std::string::npos) << what;
    EXPECT_NE(what.find(bad.expected), std::string::npos) << what;
    if (std::string(bad.file) != kOverrideSource) {
      EXPECT_GT(error.line(), 0) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadGeoPosition,
    ::testing::Values(
        BadPosition{"DegreesWithoutGeo",
                    "targets:\n  - {name: a, lat_deg: 75.001, lon_deg: -50.0}\n",
                    {},
                    false,
                    "inline.yaml",
                    "targets[0].lat_deg",
                    "needs a geo: origin"},
        BadPosition{"LongitudeAloneWithoutGeo",
                    "targets:\n  - {name: a, north_m: 1, east_m: 1}\n"
                    "vessel: {lon_deg: -50.0}\n",
                    {},
                    false,
                    "inline.yaml",
                    "vessel.lon_deg",
                    "needs a geo: origin"},
        BadPosition{"GridOriginWithoutGeo",
                    "targets:\n  - grid: {origin_lat_deg: 75.0, origin_lon_deg: -50.0, rows: 1, "
                    "cols: 1, spacing_m: 10}\n",
                    {},
                    false,
                    "inline.yaml",
                    "targets[0].grid.origin_lat_deg",
                    "needs a geo: origin"},
        BadPosition{"BothForms",
                    "targets:\n  - {name: a, north_m: 5, east_m: 5, lat_deg: 75.001, lon_deg: "
                    "-50.0}\n",
                    {},
                    true,
                    "inline.yaml",
                    "targets[0].lat_deg",
                    "got both: north_m is given too"},
        BadPosition{"BothFormsOfAZone",
                    "targets:\n  - {name: a, north_m: 5, east_m: 5}\n"
                    "zones:\n  - {name: z, kind: keep_out, east_m: 500, lon_deg: -50.0, "
                    "radius_m: 5}\n",
                    {},
                    true,
                    "inline.yaml",
                    "zones[0].lon_deg",
                    "got both: east_m is given too"},
        BadPosition{"BothFormsBySet",
                    "targets:\n  - {name: a, north_m: 5, east_m: 5}\n",
                    {"targets[0].lat_deg=75.001"},
                    true,
                    "--set",
                    "targets[0].lat_deg",
                    "in metres (north_m/east_m) or in degrees (lat_deg/lon_deg), got both"},
        BadPosition{"OnlyLatitude",
                    "targets:\n  - {name: a, lat_deg: 75.001}\n",
                    {},
                    true,
                    "inline.yaml",
                    "targets[0].lon_deg",
                    "expected a longitude in [-180, 180] beside lat_deg (required key is missing)"},
        BadPosition{"OnlyGridOriginLongitude",
                    "targets:\n  - grid: {origin_lon_deg: -50.0, rows: 1, cols: 1, spacing_m: "
                    "10}\n",
                    {},
                    true,
                    "inline.yaml",
                    "targets[0].grid.origin_lat_deg",
                    "expected a latitude in [-90, 90] beside origin_lon_deg"},
        BadPosition{"NeitherForm",
                    "targets:\n  - {name: a}\n",
                    {},
                    true,
                    "inline.yaml",
                    "targets[0].north_m",
                    "expected a number (or lat_deg/lon_deg in place of north_m/east_m) (required "
                    "key is missing)"},
        BadPosition{"LatitudeOutOfRange",
                    "targets:\n  - {name: a, north_m: 5, east_m: 5}\n"
                    "vessel: {lat_deg: 95.0, lon_deg: -50.0}\n",
                    {},
                    true,
                    "inline.yaml",
                    "vessel.lat_deg",
                    "expected a number in [-90, 90], got 95.0"},
        BadPosition{"LongitudeOutOfRangeBySet",
                    "targets:\n  - {name: a, north_m: 5, east_m: 5}\n",
                    {"uav.start={lat_deg: 75, lon_deg: 190, speed_mps: 12, heading_rad: 0}"},
                    true,
                    "--set",
                    "uav.start.lon_deg",
                    "expected a number in [-180, 180], got 190"},
        BadPosition{"TooFarFromTheOrigin",
                    "targets:\n  - {name: a, lat_deg: 76.0, lon_deg: -50.0}\n",
                    {},
                    true,
                    "inline.yaml",
                    "targets[0].lat_deg",
                    "expected a position within 100 km of the geo: origin (75, -50), got one "
                    "111.7 km away"},
        BadPosition{"AntipodeIsFarToo",
                    "targets:\n  - {name: a, lat_deg: -75.0, lon_deg: 130.0}\n",
                    {},
                    true,
                    "inline.yaml",
                    "targets[0].lat_deg",
                    "expected a position within 100 km"},
        BadPosition{"VesselZoneWithDegrees",
                    "targets:\n  - {name: a, north_m: 5, east_m: 5}\n"
                    "vessel: {north_m: 0, east_m: 0}\n"
                    "zones:\n  - {name: radio, kind: keep_in, centre: vessel, lat_deg: 75.0, "
                    "radius_m: 500}\n",
                    {},
                    true,
                    "inline.yaml",
                    "zones[0].lat_deg",
                    "unexpected for a zone centred on the vessel"}),
    [](const ::testing::TestParamInfo<BadPosition>& param_info) {
      return std::string(param_info.param.name);
    });

// ---- targets_from: GeoJSON -----------------------------------------------------------------

std::string targets_from_scenario(const std::string& targets_from, bool with_geo = true,
                                  const std::string& targets = "") {
  return "name: from-geojson\n"
         "horizon: {segments: 8, segment_length_s: 1.0}\n" +
         (with_geo ? geo_section() : std::string()) +
         "uav:\n  start: {north_m: 0.0, east_m: 0.0, speed_mps: 12.0, heading_rad: 0.7}\n" +
         targets + "targets_from: " + targets_from +
         "\n"
         "uncertainty: {alpha: 0.0, b: 4.0, k: 0.03, gamma: 90.0, initial: 80.0}\n"
         "objective:\n  kind: uncertainty\n  weights: {target: 10.0, accel: 1.0, bank: 0.1}\n";
}

std::string fixture(const std::string& name) { return data_path("geojson/" + name); }

TEST(GeoJsonTargets, AreReadInFileOrderPlacedFromLonLatWithTheScenarioDefaults) {
  const Scenario s = load_scenario(data_path("geo_latlon.yaml"));
  // targets: first (berg-a and a 1 x 2 grid), then the GeoJSON's features.
  ASSERT_EQ(s.targets.size(), 6u);
  const std::vector<std::string> names = {"berg-a",  "grid0_0", "grid0_1",
                                          "berg-11", "berg-12", "berg-13"};
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(s.targets[i].name, names[i]);
  ASSERT_TRUE(s.geo.has_value());
  // [lon, lat] in the file: each target lies where its degrees say, on the tangent plane.
  const double lon_lat[3][2] = {{-49.98, 75.005}, {-50.01, 74.998}, {-50.0, 75.0}};
  for (int f = 0; f < 3; ++f) {
    const Target& t = s.targets[3 + f];
    const GeoPoint back = to_geodetic(*s.geo, {t.north_m, t.east_m, 0.0});
    EXPECT_NEAR(back.longitude_deg, lon_lat[f][0], 1e-10) << t.name;
    EXPECT_NEAR(back.latitude_deg, lon_lat[f][1], 1e-10) << t.name;
    EXPECT_DOUBLE_EQ(t.uncertainty.b, 5.0);  // the scenario's uncertainty:, no per-target keys
    EXPECT_DOUBLE_EQ(t.drift_north_mps, 0.0);
  }
  EXPECT_GT(s.targets[3].north_m, 500.0);  // 0.005 deg north
  EXPECT_GT(s.targets[3].east_m, 500.0);   // 0.02 deg east at 75 N
  EXPECT_NEAR(s.targets[5].north_m, 0.0, 1e-9);
}

TEST(GeoJsonTargets, NamePropertyPicksTheNamesAndTargetsConcatenate) {
  const Scenario s = load_scenario_text(
      targets_from_scenario("{file: " + fixture("bergs.geojson") + ", name_property: id}", true,
                            "targets:\n  - {name: A11x, north_m: 10, east_m: 10, k: 0.5}\n"),
      "inline.yaml");
  ASSERT_EQ(s.targets.size(), 4u);
  EXPECT_EQ(s.targets[0].name, "A11x");
  EXPECT_DOUBLE_EQ(s.targets[0].uncertainty.k, 0.5);
  EXPECT_EQ(s.targets[1].name, "A11");
  EXPECT_EQ(s.targets[3].name, "A13");
  EXPECT_DOUBLE_EQ(s.targets[3].uncertainty.k, 0.03);
}

TEST(GeoJsonTargets, ATargetsFromOverrideIsRelativeToTheScenarioFile) {
  const Scenario s = load_scenario(
      data_path("geo_latlon.yaml"),
      {parse_override("targets_from={file: geojson/bergs.geojson, name_property: id}")});
  ASSERT_EQ(s.targets.size(), 6u);
  EXPECT_EQ(s.targets[3].name, "A11");
}

struct BadGeoJson {
  const char* name;
  std::string targets_from;  // the value of targets_from:
  std::string targets;       // a targets: section before it, or ""
  bool with_geo;
  std::string file;      // the file the error names
  std::string key;       // the key path it names
  std::string expected;  // a part of the message
  int line;              // the line it names (0: none; -1: any, a line of the scenario)
};

std::ostream& operator<<(std::ostream& out, const BadGeoJson& bad) { return out << bad.name; }

class BadGeoJsonTargets : public ::testing::TestWithParam<BadGeoJson> {};

TEST_P(BadGeoJsonTargets, NameTheFileTheFeatureAndWhatWasExpected) {
  const BadGeoJson& bad = GetParam();
  try {
    load_scenario_text(targets_from_scenario(bad.targets_from, bad.with_geo, bad.targets),
                       "inline.yaml");
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.file(), bad.file) << what;
    EXPECT_EQ(error.key(), bad.key) << what;
    if (bad.line >= 0) {
      EXPECT_EQ(error.line(), bad.line) << what;
    } else {
      EXPECT_GT(error.line(), 0) << what;
    }
    EXPECT_NE(what.find(bad.expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadGeoJsonTargets,
    ::testing::Values(
        BadGeoJson{"NotAFeatureCollection", fixture("bad_not_collection.geojson"), "", true,
                   fixture("bad_not_collection.geojson"), "type",
                   "expected \"FeatureCollection\" (targets_from reads a FeatureCollection of "
                   "Point features), got 'Feature'",
                   0},
        BadGeoJson{"ALineString", fixture("bad_line_feature.geojson"), "", true,
                   fixture("bad_line_feature.geojson"), "features[1].geometry.type",
                   "expected \"Point\" (a target is a point), got 'LineString'", 0},
        BadGeoJson{"MissingName", fixture("bad_missing_name.geojson"), "", true,
                   fixture("bad_missing_name.geojson"), "features[1].properties.name",
                   "expected a string property 'name' naming the target", 0},
        BadGeoJson{"MissingNameProperty",
                   "{file: " + fixture("bergs.geojson") + ", name_property: title}", "", true,
                   fixture("bergs.geojson"), "features[0].properties.title",
                   "expected a string property 'title' naming the target", 0},
        BadGeoJson{"NumericName", fixture("bad_number_name.geojson"), "", true,
                   fixture("bad_number_name.geojson"), "features[0].properties.name",
                   "naming the target (a name of letters, digits, '_', '.' and '-', not dots "
                   "alone), got 11",
                   0},
        BadGeoJson{"NameWithASpace",
                   "{file: " + fixture("bergs.geojson") + ", name_property: label}", "", true,
                   fixture("bergs.geojson"), "features[0].properties.label", "got 'Berg A 11'", 0},
        BadGeoJson{"TextCoordinate", fixture("bad_coordinates.geojson"), "", true,
                   fixture("bad_coordinates.geojson"), "features[1].geometry.coordinates[1]",
                   "expected a number ([longitude, latitude] or [longitude, latitude, altitude] "
                   "in degrees), got '74.998'",
                   0},
        BadGeoJson{"LatitudeFirst", fixture("bad_swapped_coordinates.geojson"), "", true,
                   fixture("bad_swapped_coordinates.geojson"), "features[0].geometry.coordinates",
                   "expected a position within 100 km of the geo: origin", 0},
        BadGeoJson{"SyntaxError", fixture("bad_syntax.geojson"), "", true,
                   fixture("bad_syntax.geojson"), "", "invalid JSON: syntax error", 4},
        BadGeoJson{"NameAlsoInTargets", fixture("bergs.geojson"),
                   "targets:\n  - {name: berg-12, north_m: 10, east_m: 10}\n", true,
                   fixture("bergs.geojson"), "features[1].properties.name",
                   "expected unique target names, got 'berg-12' again (first at targets[0].name)",
                   0},
        BadGeoJson{"WithoutGeo", fixture("bergs.geojson"), "", false, "inline.yaml", "targets_from",
                   "targets_from needs a geo: origin", -1},
        BadGeoJson{"MissingFile", fixture("no_such.geojson"), "", true, "inline.yaml",
                   "targets_from",
                   "cannot read '" + fixture("no_such.geojson") + "': cannot open file", -1},
        BadGeoJson{"ADirectory", "{file: " + data_path("geojson") + "}", "", true, "inline.yaml",
                   "targets_from.file", "it is a directory", -1},
        BadGeoJson{"NotARegularFile", "/dev/null", "", true, "inline.yaml", "targets_from",
                   "expected a regular file", -1},
        BadGeoJson{"AList", "[a.geojson]", "", true, "inline.yaml", "targets_from",
                   "expected a GeoJSON file name, or a map with keys file, name_property, got a "
                   "list",
                   -1}),
    [](const ::testing::TestParamInfo<BadGeoJson>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(GeoJsonTargets, FileLargerThanTheInputLimitIsRejectedBeforeReading) {
  const fs::path dir = testing::scratch_dir("geojson_oversized");
  fs::create_directories(dir);
  const fs::path big = dir / "big.geojson";
  std::ofstream(big) << "{\"type\": \"FeatureCollection\", \"features\": []}";
  fs::resize_file(big, kMaxYamlFileBytes + 1);
  try {
    load_scenario_text(targets_from_scenario(big.string()), "inline.yaml");
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.key(), "targets_from");
    EXPECT_NE(std::string(error.what()).find("expected a file of at most 16 MiB"),
              std::string::npos)
        << error.what();
  }
}

// ---- The command line ----------------------------------------------------------------------

TEST(GeoPositionsCli, CheckAcceptsALatLonScenario) {
  const testing::CliRun run = testing::run_cli("check " + data_path("geo_latlon.yaml"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("ok (geo-latlon"), std::string::npos) << run.output;
}

TEST(GeoPositionsCli, CheckRejectsLatLonWithoutGeoNamingTheKey) {
  const std::string path = data_path("bad_latlon_without_geo.yaml");
  const testing::CliRun run = testing::run_cli("check " + path);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(path + ":6:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("targets[0].lat_deg: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("needs a geo: origin"), std::string::npos) << run.output;
}

TEST(GeoPositionsCli, CheckTakesDegreesBySet) {
  const std::string path = data_path("geo_latlon.yaml");
  const testing::CliRun moved =
      testing::run_cli("check " + path + " --set 'targets[0].lat_deg=75.002'");
  EXPECT_EQ(moved.exit_code, 0) << moved.output;
  const testing::CliRun both = testing::run_cli("check " + path + " --set 'targets[0].north_m=10'");
  EXPECT_EQ(both.exit_code, 2) << both.output;
  EXPECT_NE(both.output.find("targets[0].lat_deg: "), std::string::npos) << both.output;
}

}  // namespace
}  // namespace iceplan
