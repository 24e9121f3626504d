// Several UAVs in one field (`uavs:`): the entries read as `uav:` with a name, separation_m and
// geo.uav_altitudes_m; every refusal with its key path; the team's checks for a Scenario built in
// code; and --set into a team's entries.
#include <gtest/gtest.h>

#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/scenario_fixtures.hpp"

namespace iceplan {
namespace {

using testing::degrees;
using testing::error_of;
using testing::text_error;

// Two UAVs: alpha with its own bounds, bravo with Table 3.1's. Line 4 is alpha's entry, 7 bravo's.
constexpr const char* kTwo = R"(name: team
horizon: {segments: 30, segment_length_s: 1.0}
uavs:
  - name: alpha
    start: {north_m: 10.0, east_m: -20.0, speed_mps: 15.0, heading_rad: 0.6}
    bounds: {speed_mps: [12.0, 25.0], accel_mps2: [-2.0, 4.0], bank_deg: [-45.0, 30.0]}
  - name: bravo
    start: {north_m: 0.0, east_m: 5.0, speed_mps: 14.0, heading_rad: 1.0}
separation_m: 30.0
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
)";

// The same field flown by one UAV.
constexpr const char* kOne = R"(name: one
horizon: {segments: 30, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 15.0, heading_rad: 0.6}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
)";

const std::string kExample =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/examples/two_uavs_field.yaml";

std::vector<Override> overrides_of(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& set : sets) overrides.push_back(parse_override(set));
  return overrides;
}

Scenario load_two(const std::vector<std::string>& sets = {}) {
  return load_scenario_text(kTwo, "team.yaml", overrides_of(sets));
}

std::string message_of(const std::optional<ScenarioError>& error) {
  return error ? std::string(error->what()) : std::string();
}

void expect_table_3_1(const UavBounds& b) {
  EXPECT_DOUBLE_EQ(b.speed_min_mps, 11.2);
  EXPECT_DOUBLE_EQ(b.speed_max_mps, 26.8);
  EXPECT_DOUBLE_EQ(b.accel_min_mps2, -3.0);
  EXPECT_DOUBLE_EQ(b.accel_max_mps2, 3.0);
  EXPECT_DOUBLE_EQ(b.bank_min_rad, -std::numbers::pi / 6.0);
  EXPECT_DOUBLE_EQ(b.bank_max_rad, std::numbers::pi / 6.0);
}

// ------------------------------------------------------------------------------------------
// What a team file reads as.

TEST(TeamLoader, TwoUavsReadNamesStartsBoundsAndSeparation) {
  const Scenario s = load_two();
  ASSERT_EQ(s.team.size(), 2u);
  EXPECT_EQ(s.num_uavs(), 2);
  EXPECT_DOUBLE_EQ(s.separation_m, 30.0);

  const TeamUav& alpha = s.team[0];
  EXPECT_EQ(alpha.name, "alpha");
  EXPECT_DOUBLE_EQ(alpha.start.north_m, 10.0);
  EXPECT_DOUBLE_EQ(alpha.start.east_m, -20.0);
  EXPECT_DOUBLE_EQ(alpha.start.speed_mps, 15.0);
  EXPECT_DOUBLE_EQ(alpha.start.heading_rad, 0.6);
  EXPECT_DOUBLE_EQ(alpha.bounds.speed_min_mps, 12.0);
  EXPECT_DOUBLE_EQ(alpha.bounds.speed_max_mps, 25.0);
  EXPECT_DOUBLE_EQ(alpha.bounds.accel_min_mps2, -2.0);
  EXPECT_DOUBLE_EQ(alpha.bounds.accel_max_mps2, 4.0);
  EXPECT_DOUBLE_EQ(alpha.bounds.bank_min_rad, -std::numbers::pi / 4.0);
  EXPECT_DOUBLE_EQ(alpha.bounds.bank_max_rad, std::numbers::pi / 6.0);
  EXPECT_FALSE(alpha.altitude_m.has_value());

  const TeamUav& bravo = s.team[1];
  EXPECT_EQ(bravo.name, "bravo");
  EXPECT_DOUBLE_EQ(bravo.start.north_m, 0.0);
  EXPECT_DOUBLE_EQ(bravo.start.east_m, 5.0);
  EXPECT_DOUBLE_EQ(bravo.start.speed_mps, 14.0);
  EXPECT_DOUBLE_EQ(bravo.start.heading_rad, 1.0);
  expect_table_3_1(bravo.bounds);  // no bounds: given
  EXPECT_FALSE(bravo.altitude_m.has_value());

  // The first UAV is also the scenario's start and bounds.
  EXPECT_DOUBLE_EQ(s.start.north_m, 10.0);
  EXPECT_DOUBLE_EQ(s.start.east_m, -20.0);
  EXPECT_DOUBLE_EQ(s.start.speed_mps, 15.0);
  EXPECT_DOUBLE_EQ(s.start.heading_rad, 0.6);
  EXPECT_DOUBLE_EQ(s.bounds.speed_min_mps, 12.0);
  EXPECT_DOUBLE_EQ(s.bounds.bank_min_rad, -std::numbers::pi / 4.0);
}

TEST(TeamLoader, ThreeUavsInDegreesWithTheirAltitudes) {
  const Scenario s = load_scenario_text(R"(name: three
geo:
  origin_lat_deg: 75.0
  origin_lon_deg: -50.0
  altitude_m: 120.0
  uav_altitudes_m: {alpha: 100.0, charlie: 140.0}
horizon: {segments: 30, segment_length_s: 1.0}
uavs:
  - {name: alpha, start: {north_m: 0.0, east_m: 0.0, speed_mps: 12.0, heading_rad: 0.0}}
  - {name: bravo_2, start: {north_m: 50.0, east_m: 0.0, speed_mps: 13.0, heading_rad: 0.5}}
  - name: charlie
    start: {lat_deg: 75.0, lon_deg: -50.0, speed_mps: 14.0, heading_rad: -0.5}
    bounds: {speed_mps: [11.0, 20.0]}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
)",
                                        "three.yaml");
  ASSERT_EQ(s.team.size(), 3u);
  EXPECT_EQ(s.num_uavs(), 3);
  EXPECT_EQ(s.team[0].name, "alpha");
  EXPECT_EQ(s.team[1].name, "bravo_2");
  EXPECT_EQ(s.team[2].name, "charlie");
  EXPECT_DOUBLE_EQ(s.team[1].start.north_m, 50.0);
  EXPECT_DOUBLE_EQ(s.team[1].start.speed_mps, 13.0);
  EXPECT_DOUBLE_EQ(s.team[1].start.heading_rad, 0.5);
  // The origin's own latitude and longitude is the plane's origin.
  EXPECT_NEAR(s.team[2].start.north_m, 0.0, 1e-6);
  EXPECT_NEAR(s.team[2].start.east_m, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.team[2].start.speed_mps, 14.0);
  EXPECT_DOUBLE_EQ(s.team[2].start.heading_rad, -0.5);
  // A partial bounds: keeps Table 3.1 for what it leaves out.
  EXPECT_DOUBLE_EQ(s.team[2].bounds.speed_min_mps, 11.0);
  EXPECT_DOUBLE_EQ(s.team[2].bounds.speed_max_mps, 20.0);
  EXPECT_DOUBLE_EQ(s.team[2].bounds.accel_min_mps2, -3.0);
  EXPECT_DOUBLE_EQ(s.team[2].bounds.bank_max_rad, degrees(30.0));
  expect_table_3_1(s.team[0].bounds);
  expect_table_3_1(s.team[1].bounds);

  ASSERT_TRUE(s.team[0].altitude_m.has_value());
  EXPECT_DOUBLE_EQ(*s.team[0].altitude_m, 100.0);
  EXPECT_FALSE(s.team[1].altitude_m.has_value());  // flies at geo.altitude_m
  ASSERT_TRUE(s.team[2].altitude_m.has_value());
  EXPECT_DOUBLE_EQ(*s.team[2].altitude_m, 140.0);
  ASSERT_TRUE(s.geo.has_value());
  EXPECT_DOUBLE_EQ(s.geo->altitude_m, 120.0);
  EXPECT_DOUBLE_EQ(s.separation_m, 0.0);  // the default: none
}

TEST(TeamLoader, OneUavHasNoTeam) {
  const Scenario s = load_scenario_text(kOne, "one.yaml");
  EXPECT_TRUE(s.team.empty());
  EXPECT_EQ(s.num_uavs(), 1);
  EXPECT_DOUBLE_EQ(s.separation_m, 0.0);
  EXPECT_DOUBLE_EQ(s.start.heading_rad, 0.6);
}

TEST(TeamLoader, TheExampleFileLoads) {
  const Scenario s = load_scenario(kExample);
  ASSERT_EQ(s.team.size(), 2u);
  EXPECT_EQ(s.team[0].name, "alpha");
  EXPECT_EQ(s.team[1].name, "bravo");
  for (const TeamUav& uav : s.team) {
    EXPECT_DOUBLE_EQ(uav.start.north_m, 0.0);
    EXPECT_DOUBLE_EQ(uav.start.east_m, 0.0);
    EXPECT_DOUBLE_EQ(uav.start.speed_mps, 15.0);
    expect_table_3_1(uav.bounds);
  }
  EXPECT_DOUBLE_EQ(s.team[0].start.heading_rad, 0.6);
  EXPECT_DOUBLE_EQ(s.team[1].start.heading_rad, 1.0);
  EXPECT_DOUBLE_EQ(s.separation_m, 30.0);
  EXPECT_EQ(s.targets.size(), 8u);
  EXPECT_EQ(s.objective.kind, ObjectiveKind::kUncertainty);
  EXPECT_DOUBLE_EQ(s.objective.weights.target, 10.0);
  EXPECT_DOUBLE_EQ(s.objective.weights.accel, 1.0);
  EXPECT_DOUBLE_EQ(s.objective.weights.bank, 0.1);
  EXPECT_EQ(s.horizon.segments, 120);
  EXPECT_DOUBLE_EQ(s.horizon.segment_length_s, 2.0);
  EXPECT_DOUBLE_EQ(s.uncertainty.k, 0.05);
  EXPECT_DOUBLE_EQ(s.uncertainty.gamma, 100.0);
}

// ------------------------------------------------------------------------------------------
// --set reaches into the entries.

TEST(TeamLoader, SetReachesAnEntryByIndex) {
  const Scenario s =
      load_two({"uavs[1].start.north_m=250", "uavs.1.start.east_m=-40", "uavs[0].start.east_m=7"});
  EXPECT_DOUBLE_EQ(s.team[1].start.north_m, 250.0);
  EXPECT_DOUBLE_EQ(s.team[1].start.east_m, -40.0);
  EXPECT_DOUBLE_EQ(s.team[0].start.east_m, 7.0);
  EXPECT_DOUBLE_EQ(s.start.east_m, 7.0);            // uavs[0] is the scenario's start
  EXPECT_DOUBLE_EQ(s.team[0].start.north_m, 10.0);  // the rest as written
}

TEST(TeamLoader, SetAppendsAThirdUav) {
  const Scenario s =
      load_two({"uavs[2]={name: charlie, start: {north_m: -30, east_m: 0, "
                "speed_mps: 20, heading_rad: 3.0}}",
                "geo={origin_lat_deg: 75, origin_lon_deg: -50}", "geo.uav_altitudes_m.charlie=90"});
  ASSERT_EQ(s.team.size(), 3u);
  EXPECT_EQ(s.team[2].name, "charlie");
  EXPECT_DOUBLE_EQ(s.team[2].start.north_m, -30.0);
  EXPECT_DOUBLE_EQ(s.team[2].start.speed_mps, 20.0);
  ASSERT_TRUE(s.team[2].altitude_m.has_value());
  EXPECT_DOUBLE_EQ(*s.team[2].altitude_m, 90.0);
}

TEST(TeamLoader, SetTurnsOneUavIntoATeam) {
  const Scenario s = load_scenario_text(
      kOne, "one.yaml",
      overrides_of(
          {"uav=null",
           "uavs=[{name: a, start: {north_m: 0, east_m: 0, speed_mps: 12, heading_rad: 0}},"
           " {name: b, start: {north_m: 0, east_m: 0, speed_mps: 12, heading_rad: 1}}]",
           "separation_m=20"}));
  ASSERT_EQ(s.team.size(), 2u);
  EXPECT_EQ(s.team[1].name, "b");
  EXPECT_DOUBLE_EQ(s.team[1].start.heading_rad, 1.0);
  EXPECT_DOUBLE_EQ(s.separation_m, 20.0);
}

TEST(TeamLoader, BadSetValueNamesSetAndTheEntry) {
  const auto error = text_error(kTwo, {"uavs[1].start.speed_mps=40"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->key(), "uavs[1].start.speed_mps");
  EXPECT_EQ(message_of(error),
            "--set: uavs[1].start.speed_mps: expected a speed within uavs[1].bounds.speed_mps "
            "[11.2, 26.8], got 40");
}

// ------------------------------------------------------------------------------------------
// uav: or uavs:, and how many.

TEST(TeamLoader, UavAndUavsTogetherAreRefused) {
  const auto error = text_error(std::string(kTwo) +
                                "uav:\n  start: {north_m: 0.0, east_m: 0.0, "
                                "speed_mps: 15.0, heading_rad: 0.6}\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs");
  EXPECT_EQ(error->line(), 3);
  EXPECT_EQ(error->column(), 1);
  EXPECT_EQ(message_of(error), "inline.yaml:3:1: uavs: expected either uav: or uavs:, not both");
}

TEST(TeamLoader, NeitherUavNorUavsIsRefused) {
  const auto error = text_error(kOne, {"uav=null"});
  ASSERT_TRUE(error);
  EXPECT_EQ(message_of(error), "--set: uav: expected uav: (one UAV) or uavs: (a list of 2 to 3)");

  const std::string without_uav = R"(name: none
horizon: {segments: 30, segment_length_s: 1.0}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 10.0, accel: 1.0, bank: 0.1}
)";
  const auto missing = text_error(without_uav);
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->key(), "uav");
  EXPECT_EQ(message_of(missing),
            "inline.yaml:1:1: uav: expected uav: (one UAV) or uavs: (a list of 2 to 3)");
}

TEST(TeamLoader, OneEntryIsAUavNotATeam) {
  const auto error = text_error(kTwo, {"uavs=[{name: solo, start: {north_m: 0, east_m: 0, "
                                       "speed_mps: 15, heading_rad: 0}}]"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs");
  EXPECT_EQ(message_of(error),
            "--set: uavs: expected 2 to 3 UAVs, got 1: one UAV is written uav: {start, bounds}, "
            "without a name");
}

TEST(TeamLoader, MoreThanTheLimitIsRefused) {
  const std::string entry = "start: {north_m: 0, east_m: 0, speed_mps: 15, heading_rad: 0}}";
  const auto error = text_error(kTwo, {"uavs[2]={name: c, " + entry, "uavs[3]={name: d, " + entry});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs");
  EXPECT_EQ(error->file(), "inline.yaml");
  EXPECT_EQ(error->line(), 4);
  EXPECT_EQ(error->column(), 3);
  EXPECT_NE(message_of(error).find("uavs: expected at most 3 UAVs (kMaxTeamUavs"),
            std::string::npos)
      << message_of(error);
  EXPECT_NE(message_of(error).find("got 4"), std::string::npos) << message_of(error);
}

TEST(TeamLoader, AnEmptyListIsRefused) {
  const auto error = text_error(kTwo, {"uavs=[]"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs");
  EXPECT_EQ(message_of(error),
            "--set: uavs: expected a list of 2 to 3 UAVs {name, start, bounds}, got an empty list");
}

// ------------------------------------------------------------------------------------------
// Names.

TEST(TeamLoader, ANameIsRequired) {
  const auto error = text_error(kTwo, {"uavs[1]={start: {north_m: 0, east_m: 0, speed_mps: 15, "
                                       "heading_rad: 0}}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs[1].name");
  EXPECT_NE(message_of(error).find("(required key is missing)"), std::string::npos)
      << message_of(error);
}

TEST(TeamLoader, ANameIsAFileNameStem) {
  const auto error = text_error(kTwo, {"uavs[1].name=my uav"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs[1].name");
  EXPECT_EQ(message_of(error),
            "--set: uavs[1].name: expected a name of letters, digits, '_', '.' and '-', not dots "
            "alone, got "
            "'my uav'");
  const auto slash = text_error(kTwo, {"uavs[0].name=../alpha"});
  ASSERT_TRUE(slash);
  EXPECT_EQ(slash->key(), "uavs[0].name");
  // Dots alone would name the team's folder or its parent: OUT/./, OUT/../.
  for (const char* dots : {"uavs[1].name=.", "uavs[1].name=.."}) {
    const auto error_dots = text_error(kTwo, {dots});
    ASSERT_TRUE(error_dots) << dots;
    EXPECT_EQ(error_dots->key(), "uavs[1].name");
    EXPECT_NE(message_of(error_dots).find("not dots alone"), std::string::npos)
        << message_of(error_dots);
  }
  // A dot among others is a name.
  EXPECT_EQ(load_scenario_text(kTwo, "<test>", {Override{"uavs[1].name", "b.2"}}).team[1].name,
            "b.2");
}

TEST(TeamLoader, NamesAreUnique) {
  std::string text = kTwo;
  text.replace(text.find("name: bravo"), 11, "name: alpha");
  const auto error = text_error(text);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs[1].name");
  EXPECT_EQ(error->line(), 7);
  EXPECT_EQ(error->column(), 11);
  EXPECT_EQ(message_of(error),
            "inline.yaml:7:11: uavs[1].name: expected unique UAV names, got 'alpha' again (first "
            "at uavs[0].name)");
}

TEST(TeamLoader, AnEntryHasOnlyNameStartAndBounds) {
  const auto error = text_error(kTwo, {"uavs[1].colour=red"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs[1].colour");
  EXPECT_EQ(error->kind(), ScenarioError::Kind::kUnknownKey);
}

// ------------------------------------------------------------------------------------------
// separation_m and geo.uav_altitudes_m.

TEST(TeamLoader, SeparationNeedsATeam) {
  const auto error = text_error(std::string(kOne) + "separation_m: 30.0\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "separation_m");
  EXPECT_EQ(error->line(), 10);
  EXPECT_NE(message_of(error).find("separation_m: separation_m needs uavs:"), std::string::npos)
      << message_of(error);
}

TEST(TeamLoader, SeparationHasItsRange) {
  const auto far = text_error(kTwo, {"separation_m=1500"});
  ASSERT_TRUE(far);
  EXPECT_EQ(message_of(far), "--set: separation_m: expected a number in [0, 1000], got 1500");
  const auto negative = text_error(kTwo, {"separation_m=-1"});
  ASSERT_TRUE(negative);
  EXPECT_EQ(message_of(negative), "--set: separation_m: expected a number in [0, 1000], got -1");
  const auto text = text_error(kTwo, {"separation_m=wide"});
  ASSERT_TRUE(text);
  EXPECT_EQ(message_of(text), "--set: separation_m: expected a number, got 'wide'");
  EXPECT_DOUBLE_EQ(load_two({"separation_m=1000"}).separation_m, 1000.0);
  EXPECT_DOUBLE_EQ(load_two({"separation_m=0"}).separation_m, 0.0);
}

TEST(TeamLoader, AltitudesNameUavsOfTheTeam) {
  const auto error =
      text_error(kTwo, {"geo={origin_lat_deg: 75, origin_lon_deg: -50, uav_altitudes_m: "
                        "{alpha: 100, delta: 120}}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "geo.uav_altitudes_m.delta");
  EXPECT_EQ(message_of(error),
            "--set: geo.uav_altitudes_m.delta: expected the name of a UAV of uavs: (alpha, "
            "bravo), got 'delta'");
}

TEST(TeamLoader, AltitudesNeedATeam) {
  const auto error =
      text_error(kOne, {"geo={origin_lat_deg: 75, origin_lon_deg: -50, uav_altitudes_m: "
                        "{uav: 100}}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "geo.uav_altitudes_m");
  EXPECT_NE(message_of(error).find("geo.uav_altitudes_m needs uavs:"), std::string::npos)
      << message_of(error);
}

TEST(TeamLoader, AltitudesHaveTheRangeOfGeoAltitude) {
  const auto error = text_error(
      kTwo, {"geo={origin_lat_deg: 75, origin_lon_deg: -50}", "geo.uav_altitudes_m.bravo=30000"});
  ASSERT_TRUE(error);
  EXPECT_EQ(message_of(error),
            "--set: geo.uav_altitudes_m.bravo: expected a number in [0, 20000], got 30000");
  const auto map = text_error(
      kTwo, {"geo={origin_lat_deg: 75, origin_lon_deg: -50}", "geo.uav_altitudes_m=[100, 120]"});
  ASSERT_TRUE(map);
  EXPECT_EQ(map->key(), "geo.uav_altitudes_m");
}

// ------------------------------------------------------------------------------------------
// Each UAV's start and bounds, checked as uav:'s are, at its own key path.

struct EntryRefusal {
  const char* name;
  const char* set;
  const char* message;  // from the key on
};

std::ostream& operator<<(std::ostream& out, const EntryRefusal& r) { return out << r.name; }

class TeamEntryRefuses : public ::testing::TestWithParam<EntryRefusal> {};

TEST_P(TeamEntryRefuses, AtTheEntrysKeyPath) {
  const EntryRefusal& r = GetParam();
  const auto error = text_error(kTwo, {r.set});
  ASSERT_TRUE(error);
  EXPECT_EQ(message_of(error), std::string("--set: ") + r.message);
}

INSTANTIATE_TEST_SUITE_P(
    Entries, TeamEntryRefuses,
    ::testing::Values(
        EntryRefusal{"StartSpeedOutsideItsOwnBounds", "uavs[0].start.speed_mps=26",
                     "uavs[0].start.speed_mps: expected a speed within uavs[0].bounds.speed_mps "
                     "[12, 25], got 26"},
        EntryRefusal{"Heading", "uavs[1].start.heading_rad=2000",
                     "uavs[1].start.heading_rad: expected a number in [-1000, 1000], got 2000"},
        EntryRefusal{"Position", "uavs[1].start.north_m=2e6",
                     "uavs[1].start.north_m: expected a number in [-1e+06, 1e+06], got 2e6"},
        EntryRefusal{"BoundsOrder", "uavs[1].bounds.speed_mps=[20, 15]",
                     "uavs[1].bounds.speed_mps: expected [lower, upper] with lower < upper, got "
                     "[20, 15]"},
        EntryRefusal{"Bank", "uavs[0].bounds.bank_deg=[-90, 30]",
                     "uavs[0].bounds.bank_deg[0]: expected a number in (-90, 90), got -90"},
        EntryRefusal{"Acceleration", "uavs[1].bounds.accel_mps2=[-60, 3]",
                     "uavs[1].bounds.accel_mps2[0]: expected a number in [-50, 50], got -60"}),
    [](const ::testing::TestParamInfo<EntryRefusal>& entry) {
      return std::string(entry.param.name);
    });

TEST(TeamLoader, AStartInDegreesNeedsGeo) {
  const auto error = text_error(kTwo, {"uavs[1].start={lat_deg: 75, lon_deg: -50, speed_mps: 15, "
                                       "heading_rad: 0}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key().rfind("uavs[1].start", 0), 0u) << message_of(error);
  EXPECT_NE(message_of(error).find("geo"), std::string::npos) << message_of(error);
}

TEST(TeamLoader, EveryUavStartsOutsideAKeepOutZone) {
  // alpha at (10, -20) is clear of it; bravo at (0, 5) is 5 m from its centre.
  const auto error =
      text_error(kTwo, {"zones=[{name: rig, kind: keep_out, north_m: 0, east_m: 0, radius_m: 8}]"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "zones[0]");
  EXPECT_NE(message_of(error).find("the UAV's start (uavs[1].start) is 5 m from the centre of "
                                   "zone 'rig', inside its keep_out radius of 8 m"),
            std::string::npos)
      << message_of(error);
}

// ------------------------------------------------------------------------------------------
// What a team is not planned with (yet).

class TeamRefusesDistanceObjective : public ::testing::TestWithParam<const char*> {};

TEST_P(TeamRefusesDistanceObjective, AtObjectiveKind) {
  const std::string kind = GetParam();
  const auto error = text_error(kTwo, {"objective.kind=" + kind});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "objective.kind");
  EXPECT_EQ(message_of(error),
            "--set: objective.kind: with several UAVs (uavs:) the distance objectives have no "
            "assignment of UAVs to targets; use objective.kind: uncertainty, whose observations "
            "add over the UAVs (got " +
                kind + ")");
  // One UAV flies them.
  EXPECT_NO_THROW(load_scenario_text(kOne, "one.yaml", overrides_of({"objective.kind=" + kind})));
}

INSTANTIATE_TEST_SUITE_P(Kinds, TeamRefusesDistanceObjective,
                         ::testing::Values("quadratic", "norm", "exponential"));

TEST(TeamLoader, MpcFliesTheTeamAndNamesTheUavsThatMissAPlan) {
  const Scenario team = load_scenario_text(
      std::string(kTwo) +
          "mpc: {duration_s: 10.0, inject_uav_failures_at_steps: {bravo: [1, 3]}}\n",
      "team.yaml");
  ASSERT_TRUE(team.mpc);
  ASSERT_EQ(team.mpc->inject_uav_failures_at_steps.size(), 1u);
  EXPECT_EQ(team.mpc->inject_uav_failures_at_steps[0].uav, "bravo");
  EXPECT_EQ(team.mpc->inject_uav_failures_at_steps[0].steps, (std::vector<int>{1, 3}));
}

TEST(TeamLoader, UavFailuresNameAUavOfTheTeamAndStepsOfTheFlight) {
  const auto unknown = text_error(std::string(kTwo) +
                                  "mpc: {duration_s: 10.0, inject_uav_failures_at_steps: "
                                  "{charlie: [1]}}\n");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->key(), "mpc.inject_uav_failures_at_steps.charlie");
  EXPECT_NE(message_of(unknown).find("expected the name of a UAV of uavs: (alpha, bravo)"),
            std::string::npos)
      << message_of(unknown);
  // 10 s re-planned every 2 s: steps 0 to 4.
  const auto late = text_error(std::string(kTwo) +
                               "mpc: {duration_s: 10.0, inject_uav_failures_at_steps: "
                               "{bravo: [2, 5]}}\n");
  ASSERT_TRUE(late);
  EXPECT_EQ(late->key(), "mpc.inject_uav_failures_at_steps.bravo[1]");
  EXPECT_NE(message_of(late).find("expected a step of this flight, 0 to 4"), std::string::npos)
      << message_of(late);
  // One UAV has inject_failures_at_steps.
  const auto alone = text_error(std::string(kOne) +
                                "mpc: {duration_s: 10.0, inject_uav_failures_at_steps: "
                                "{alpha: [1]}}\n");
  ASSERT_TRUE(alone);
  EXPECT_EQ(alone->key(), "mpc.inject_uav_failures_at_steps");
}

TEST(TeamLoader, MultiStartIsRefused) {
  const auto error = text_error(kTwo, {"solver.starts=4"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "solver.starts");
  EXPECT_EQ(message_of(error),
            "--set: solver.starts: expected 1 with several UAVs (uavs:): a multi-start is for one "
            "UAV, got 4");
  EXPECT_EQ(load_two({"solver.starts=1"}).solver.starts, 1);
  EXPECT_EQ(load_scenario_text(kOne, "one.yaml", overrides_of({"solver.starts=4"})).solver.starts,
            4);
}

TEST(TeamLoader, RefusalsAreScenarioErrors) {
  EXPECT_THROW(load_two({"objective.kind=norm"}), ScenarioError);
  EXPECT_THROW(load_two({"separation_m=2000"}), ScenarioError);
  EXPECT_THROW(load_two({"uavs[1].name=alpha"}), ScenarioError);
  EXPECT_THROW(load_two({"solver.starts=2"}), ScenarioError);
}

// ------------------------------------------------------------------------------------------
// validate() of a Scenario built in code checks the team too.

Scenario built_team(std::size_t size) {
  Scenario s = load_two();
  s.source_path.clear();
  while (s.team.size() < size) {
    TeamUav uav = s.team[1];
    uav.name = "uav" + std::to_string(s.team.size());
    s.team.push_back(uav);
  }
  s.team.resize(size);
  return s;
}

TEST(TeamValidate, ABuiltTeamPasses) { EXPECT_NO_THROW(validate(built_team(3))); }

TEST(TeamValidate, TeamSize) {
  const auto one = error_of([] { validate(built_team(1)); });
  ASSERT_TRUE(one);
  EXPECT_EQ(one->key(), "uavs");
  EXPECT_EQ(one->file(), "<scenario>");
  EXPECT_NE(message_of(one).find("got 1: one UAV is written uav:"), std::string::npos);
  const auto four = error_of([] { validate(built_team(4)); });
  ASSERT_TRUE(four);
  EXPECT_EQ(four->key(), "uavs");
  EXPECT_NE(message_of(four).find("expected at most 3 UAVs"), std::string::npos);
}

TEST(TeamValidate, StartAndBoundsAreTheFirstUavs) {
  Scenario s = built_team(2);
  s.start.heading_rad = 2.0;
  const auto error = error_of([&] { validate(s); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "uavs[0]");
}

TEST(TeamValidate, EachMembersStartAndBounds) {
  Scenario s = built_team(3);
  s.team[2].start.speed_mps = 5.0;
  const auto error = error_of([&] { validate(s); });
  ASSERT_TRUE(error);
  EXPECT_EQ(message_of(error),
            "<scenario>: uavs[2].start.speed_mps: expected a speed within "
            "uavs[2].bounds.speed_mps [11.2, 26.8], got 5");
}

TEST(TeamValidate, AltitudeNeedsGeoAndItsRange) {
  Scenario s = built_team(2);
  s.team[1].altitude_m = 100.0;
  const auto no_geo = error_of([&] { validate(s); });
  ASSERT_TRUE(no_geo);
  EXPECT_EQ(no_geo->key(), "geo.uav_altitudes_m.bravo");
  s.geo = GeoReference{};
  EXPECT_NO_THROW(validate(s));
  s.team[1].altitude_m = -5.0;
  const auto below = error_of([&] { validate(s); });
  ASSERT_TRUE(below);
  EXPECT_EQ(message_of(below),
            "<scenario>: geo.uav_altitudes_m.bravo: expected a number in [0, 20000], got -5");
}

TEST(TeamValidate, SeparationWithoutATeam) {
  Scenario s = load_scenario_text(kOne, "one.yaml");
  s.separation_m = 30.0;
  const auto error = error_of([&] { validate(s); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "separation_m");
  EXPECT_NE(message_of(error).find("separation_m needs uavs:"), std::string::npos);
}

TEST(TeamValidate, DistanceObjectiveAndStarts) {
  Scenario kind = built_team(2);
  kind.objective.kind = ObjectiveKind::kExponential;
  const auto objective = error_of([&] { validate(kind); });
  ASSERT_TRUE(objective);
  EXPECT_EQ(objective->key(), "objective.kind");

  Scenario mpc = built_team(2);
  mpc.mpc = MpcSettings{};
    EXPECT_NO_THROW(validate(mpc));  // iceplan mpc flies the team

  Scenario starts = built_team(2);
  starts.solver.starts = 3;
  const auto multi = error_of([&] { validate(starts); });
  ASSERT_TRUE(multi);
  EXPECT_EQ(multi->key(), "solver.starts");
}

}  // namespace
}  // namespace iceplan
