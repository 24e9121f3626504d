// Zones, the vessel and the recovery as the loader reads them, and what is wrong with bad ones.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/scenario_fixtures.hpp"

namespace iceplan {
namespace {

using testing::kMinimal;
using testing::text_error;

// kMinimal with zones, a vessel and a recovery appended.
std::string with_sections(const std::string& sections) { return std::string(kMinimal) + sections; }

TEST(Zones, AreReadWithTheirKindMarginAndMotionAndAVesselZoneTakesTheVesselsMotion) {
  const Scenario s = load_scenario_text(with_sections(R"(zones:
  - {name: ship, kind: keep_out, north_m: 50.0, east_m: 60.0, radius_m: 20.0, margin_m: 5.0,
     drift_north_mps: 0.5}
  - {name: radio, kind: keep_in, centre: vessel, radius_m: 2000.0}
vessel: {north_m: -10.0, east_m: 5.0, speed_mps: 2.0, course_rad: 0.0}
recovery: {radius_m: 40.0, at_end: true}
)"),
                                        "inline.yaml");
  ASSERT_EQ(s.zones.size(), 2u);
  EXPECT_EQ(s.zones[0].kind, ZoneKind::kKeepOut);
  EXPECT_DOUBLE_EQ(s.zones[0].planning_radius_m(), 25.0);
  EXPECT_DOUBLE_EQ(s.zones[0].north_at(2.0), 51.0);
  EXPECT_TRUE(s.zones[0].is_moving());
  EXPECT_TRUE(s.zones[1].centred_on_vessel);
  EXPECT_DOUBLE_EQ(s.zones[1].north_m, -10.0);
  EXPECT_DOUBLE_EQ(s.zones[1].drift_north_mps, 2.0);
  EXPECT_NEAR(s.zones[1].drift_east_mps, 0.0, 1e-15);
  ASSERT_TRUE(s.recovery.has_value());
  EXPECT_DOUBLE_EQ(s.recovery->radius_m, 40.0);
  EXPECT_FALSE(s.recovery->heading_rad.has_value());
  EXPECT_DOUBLE_EQ(s.vessel->north_at(10.0), 10.0);
  EXPECT_STREQ(to_string(ZoneKind::kKeepIn), "keep_in");
}

TEST(Recovery, ReadsTheApproachHeadingAndItsTolerance) {
  const Scenario s = load_scenario_text(
      with_sections("vessel: {north_m: 0.0, east_m: 0.0}\n"
                    "recovery: {radius_m: 40.0, heading_rad: -1.5, heading_tolerance_rad: 0.1}\n"),
      "inline.yaml");
  ASSERT_TRUE(s.recovery.has_value());
  ASSERT_TRUE(s.recovery->heading_rad.has_value());
  EXPECT_DOUBLE_EQ(*s.recovery->heading_rad, -1.5);
  EXPECT_DOUBLE_EQ(s.recovery->heading_tolerance_rad, 0.1);
  const Scenario by_default =
      load_scenario_text(with_sections("vessel: {north_m: 0.0, east_m: 0.0}\n"
                                       "recovery: {radius_m: 40.0, heading_rad: 0.5}\n"),
                         "inline.yaml");
  EXPECT_DOUBLE_EQ(by_default.recovery->heading_tolerance_rad, 0.26);
}

struct BadZone {
  const char* name;
  const char* sections;
  const char* key;       // the key path the message must name
  const char* expected;  // a part of the message
};

class BadZoneSection : public ::testing::TestWithParam<BadZone> {};

TEST_P(BadZoneSection, NamesTheKeyAndWhatWasExpected) {
  const BadZone& bad = GetParam();
  const auto error = text_error(with_sections(bad.sections));
  ASSERT_TRUE(error.has_value());
  const std::string what = error->what();
  EXPECT_NE(what.find("inline.yaml:"), std::string::npos) << what;
  EXPECT_NE(what.find(bad.key), std::string::npos) << what;
  EXPECT_NE(what.find(bad.expected), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadZoneSection,
    ::testing::Values(
        BadZone{"StartInsideKeepOut",
                "zones:\n  - {name: ship, kind: keep_out, north_m: 3.0, east_m: 4.0, radius_m: "
                "10.0}\n",
                "zones[0]",
                "is 5 m from the centre of zone 'ship', inside its keep_out radius of 10"},
        BadZone{"StartInsideTheMargin",
                "zones:\n  - {name: ship, kind: keep_out, north_m: 3.0, east_m: 4.0, radius_m: "
                "4.0, margin_m: 2.0}\n",
                "zones[0]", "inside its keep_out radius of 6"},
        BadZone{"StartOutsideKeepIn",
                "zones:\n  - {name: radio, kind: keep_in, north_m: 300.0, east_m: 400.0, "
                "radius_m: 100.0}\n",
                "zones[0]", "is 500 m from the centre of zone 'radio', outside"},
        BadZone{"KeepInMarginNotBelowRadius",
                "zones:\n  - {name: radio, kind: keep_in, north_m: 0.0, east_m: 0.0, radius_m: "
                "100.0, margin_m: 100.0}\n",
                "zones[0].margin_m", "expected a margin below the keep-in radius of 100 m"},
        BadZone{"UnknownKind",
                "zones:\n  - {name: a, kind: keepout, north_m: 50.0, east_m: 0.0, radius_m: 1.0}\n",
                "zones[0].kind", "keep_out"},
        BadZone{"ZeroRadius",
                "zones:\n  - {name: a, kind: keep_out, north_m: 50.0, east_m: 0.0, radius_m: 0}\n",
                "zones[0].radius_m", "expected a number in (0, 1e+06], got 0"},
        BadZone{"DuplicateName",
                "zones:\n  - {name: a, kind: keep_out, north_m: 50.0, east_m: 0.0, radius_m: 1}\n"
                "  - {name: a, kind: keep_out, north_m: 80.0, east_m: 0.0, radius_m: 1}\n",
                "zones[1].name", "expected unique zone names"},
        BadZone{"VesselZoneWithoutVessel",
                "zones:\n  - {name: radio, kind: keep_in, centre: vessel, radius_m: 1000.0}\n",
                "zones[0].centre", "expected a `vessel:` section"},
        BadZone{"VesselZoneWithItsOwnPosition",
                "vessel: {north_m: 0.0, east_m: 0.0}\nzones:\n  - {name: radio, kind: keep_in, "
                "centre: vessel, north_m: 5.0, radius_m: 1000.0}\n",
                "zones[0].north_m", "unexpected for a zone centred on the vessel"},
        BadZone{"RecoveryWithoutVessel", "recovery: {radius_m: 30.0}\n", "recovery",
                "expected a `vessel:` section"},
        BadZone{"RecoveryNotAtEnd",
                "vessel: {north_m: 0.0, east_m: 0.0}\nrecovery: {radius_m: "
                "30.0, at_end: false}\n",
                "recovery.at_end", "expected true"},
        // 30 s at 10 m/s due north: the vessel ends at (300, 0), inside the rig's circle.
        BadZone{"RecoveryInsideAKeepOut",
                "vessel: {north_m: 0.0, east_m: 0.0, speed_mps: 10.0, course_rad: 0.0}\n"
                "recovery: {radius_m: 30.0}\nzones:\n  - {name: rig, kind: keep_out, north_m: "
                "310.0, east_m: 0.0, radius_m: 40.0, margin_m: 5.0}\n",
                "zones[0]",
                "the recovery circle (recovery.radius_m 30 m about the vessel at the end of the "
                "flight, t = 30 s, at north 300 m, east 0 m) lies wholly inside zone 'rig'"},
        BadZone{"RecoveryOutsideAKeepIn",
                "vessel: {north_m: 0.0, east_m: 0.0, speed_mps: 10.0, course_rad: 0.0}\n"
                "recovery: {radius_m: 30.0}\nzones:\n  - {name: box, kind: keep_in, north_m: "
                "0.0, east_m: 0.0, radius_m: 200.0}\n",
                "zones[0]", "lies wholly outside zone 'box'"},
        BadZone{"ApproachToleranceWithoutHeading",
                "vessel: {north_m: 0.0, east_m: 0.0}\nrecovery: {radius_m: 30.0, "
                "heading_tolerance_rad: 0.2}\n",
                "recovery.heading_tolerance_rad", "expected recovery.heading_rad beside it"},
        BadZone{"ApproachToleranceZero",
                "vessel: {north_m: 0.0, east_m: 0.0}\nrecovery: {radius_m: 30.0, heading_rad: "
                "1.0, heading_tolerance_rad: 0.0}\n",
                "recovery.heading_tolerance_rad", "expected a number in [0.01, 3.14"},
        BadZone{"NegativeVesselSpeed", "vessel: {north_m: 0.0, east_m: 0.0, speed_mps: -1.0}\n",
                "vessel.speed_mps", "expected a number in [0, 25], got -1.0"}),
    [](const ::testing::TestParamInfo<BadZone>& param_info) {
      return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace iceplan
