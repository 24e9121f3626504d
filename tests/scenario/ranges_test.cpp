// validate(): every quantity out of its range is a ScenarioError naming the key, the value as
// written and the range; where the value was written (file:line:column, --set, a grid's entry);
// and the ranges' ends are still good input.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// Every optional section present, so that every key can be set.
constexpr const char* kEverySection = R"(name: ranges
horizon: {segments: 30, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
geo: {origin_lat_deg: 75.0, origin_lon_deg: -50.0}
vessel: {north_m: -200.0, east_m: 0.0, speed_mps: 2.0, course_rad: 0.5}
recovery: {radius_m: 60.0}
zones:
  - {name: ship, kind: keep_out, north_m: 300.0, east_m: 0.0, radius_m: 20.0, margin_m: 5.0}
mpc: {duration_s: 30.0, replan_every_s: 2.0}
)";

std::vector<Override> parsed(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& set : sets) overrides.push_back(parse_override(set));
  return overrides;
}

std::optional<ScenarioError> error_of(const std::string& text,
                                      const std::vector<std::string>& sets) {
  try {
    load_scenario_text(text, "inline.yaml", parsed(sets));
  } catch (const ScenarioError& error) {
    return error;
  }
  return std::nullopt;
}

struct OutOfRange {
  const char* name;
  std::vector<std::string> sets;  // the last one gives the bad value
  const char* key;                // the key the message names
  const char* range;              // how the message states the range
  const char* got;                // the value as the message quotes it
};

std::ostream& operator<<(std::ostream& out, const OutOfRange& c) { return out << c.name; }

class ValueOutOfRange : public ::testing::TestWithParam<OutOfRange> {};

TEST_P(ValueOutOfRange, NamesTheKeyTheValueAndTheRange) {
  const OutOfRange& c = GetParam();
  const auto error = error_of(kEverySection, c.sets);
  ASSERT_TRUE(error) << "accepted: " << c.sets.back();
  const std::string what = error->what();
  EXPECT_EQ(error->file(), "--set") << what;  // the value came from --set
  EXPECT_EQ(error->key(), c.key) << what;
  EXPECT_EQ(what.rfind(std::string("--set: ") + c.key + ": expected ", 0), 0u) << what;
  EXPECT_NE(what.find(c.range), std::string::npos) << what;
  EXPECT_NE(what.find(std::string(", got ") + c.got), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    EveryRange, ValueOutOfRange,
    ::testing::Values(
        // The horizon.
        OutOfRange{"SegmentLengthTiny",
                   {"horizon.segment_length_s=1e-300"},
                   "horizon.segment_length_s",
                   "a number in [0.001, 600]",
                   "1e-300"},
        OutOfRange{"SegmentLengthLong",
                   {"horizon.segment_length_s=601"},
                   "horizon.segment_length_s",
                   "a number in [0.001, 600]",
                   "601"},
        OutOfRange{
            "NoSegments", {"horizon.segments=0"}, "horizon.segments", "an integer >= 1", "0"},
        OutOfRange{"HorizonLongerThanADay",
                   {"horizon.segments=200", "horizon.segment_length_s=600"},
                   "horizon.segments",
                   "horizon.segment_length_s) of at most 86400 s",
                   "200 * 600 s = 120000 s"},
        // The UAV.
        OutOfRange{"TopSpeedHuge",
                   {"uav.bounds.speed_mps=[11.2, 1e300]"},
                   "uav.bounds.speed_mps[1]",
                   "a number in [1, 150]",
                   "1e300"},
        OutOfRange{"StallSpeedTooLow",
                   {"uav.bounds.speed_mps=[0.5, 26.8]"},
                   "uav.bounds.speed_mps[0]",
                   "a number in [1, 150]",
                   "0.5"},
        OutOfRange{"SpeedBoundsReversed",
                   {"uav.bounds.speed_mps=[26.8, 11.2]"},
                   "uav.bounds.speed_mps",
                   "[lower, upper] with lower < upper",
                   "[26.8, 11.2]"},
        OutOfRange{"Acceleration",
                   {"uav.bounds.accel_mps2=[-100, 3]"},
                   "uav.bounds.accel_mps2[0]",
                   "a number in [-50, 50]",
                   "-100"},
        OutOfRange{"KnifeEdgeBank",
                   {"uav.bounds.bank_deg=[-30, 90]"},
                   "uav.bounds.bank_deg[1]",
                   "a number in (-90, 90)",
                   "90"},
        OutOfRange{"StartSpeedOutsideTheBounds",
                   {"uav.start.speed_mps=1e300"},
                   "uav.start.speed_mps",
                   "a speed within uav.bounds.speed_mps [11.2, 26.8]",
                   "1e300"},
        OutOfRange{"Heading",
                   {"uav.start.heading_rad=1e4"},
                   "uav.start.heading_rad",
                   "a number in [-1000, 1000]",
                   "1e4"},
        OutOfRange{"StartFarAway",
                   {"uav.start.north_m=2e6"},
                   "uav.start.north_m",
                   "a number in [-1e+06, 1e+06]",
                   "2e6"},
        // Targets.
        OutOfRange{"TargetFarAway",
                   {"targets[0].east_m=-2e6"},
                   "targets[0].east_m",
                   "a number in [-1e+06, 1e+06]",
                   "-2e6"},
        OutOfRange{"TargetDrift",
                   {"targets[0].drift_north_mps=1e300"},
                   "targets[0].drift_north_mps",
                   "a number in [-25, 25]",
                   "1e300"},
        OutOfRange{"TargetDriftEast",
                   {"targets[0].drift_east_mps=-30"},
                   "targets[0].drift_east_mps",
                   "a number in [-25, 25]",
                   "-30"},
        OutOfRange{"TargetK", {"targets[0].k=-1"}, "targets[0].k", "a number in [0, 10]", "-1"},
        OutOfRange{"TargetExponentialK",
                   {"targets[0].exponential_k=0"},
                   "targets[0].exponential_k",
                   "a number in (0, 10]",
                   "0"},
        // The uncertainty model.
        OutOfRange{
            "Alpha", {"uncertainty.alpha=2"}, "uncertainty.alpha", "a number in [-1, 1]", "2"},
        OutOfRange{"AlphaOverTheHorizon",
                   {"horizon.segments=100", "uncertainty.alpha=0.5"},
                   "uncertainty.alpha",
                   "of at most 30",
                   "0.5 * 100 s = 50"},
        OutOfRange{"B", {"uncertainty.b=101"}, "uncertainty.b", "a number in [0, 100]", "101"},
        OutOfRange{"K", {"uncertainty.k=11"}, "uncertainty.k", "a number in [0, 10]", "11"},
        OutOfRange{"GammaHuge",
                   {"uncertainty.gamma=1e300"},
                   "uncertainty.gamma",
                   "a number in [0, 10000]",
                   "1e300"},
        OutOfRange{"GammaNegative",
                   {"uncertainty.gamma=-1"},
                   "uncertainty.gamma",
                   "a number in [0, 10000]",
                   "-1"},
        OutOfRange{"Initial",
                   {"uncertainty.initial=2e6"},
                   "uncertainty.initial",
                   "a number in [0, 1e+06]",
                   "2e6"},
        // The objective.
        OutOfRange{"Weight",
                   {"objective.weights.target=1e7"},
                   "objective.weights.target",
                   "a number in [0, 1e+06]",
                   "1e7"},
        OutOfRange{"NegativeWeight",
                   {"objective.weights.bank=-1"},
                   "objective.weights.bank",
                   "a number in [0, 1e+06]",
                   "-1"},
        OutOfRange{"WeightOfAnotherKind",
                   {"objective.weights_by_kind.norm={target: 1, accel: 1, bank: -1}"},
                   "objective.weights_by_kind.norm.bank",
                   "a number in [0, 1e+06]",
                   "-1"},
        OutOfRange{"ExponentialK",
                   {"objective.exponential_k=100"},
                   "objective.exponential_k",
                   "a number in (0, 10]",
                   "100"},
        // The solver's settings.
        OutOfRange{"Tolerance", {"solver.tol=0"}, "solver.tol", "a number > 0", "0"},
        OutOfRange{"MaxIter", {"solver.max_iter=-1"}, "solver.max_iter", "an integer >= 0", "-1"},
        OutOfRange{"Memory",
                   {"solver.max_memory_mb=0"},
                   "solver.max_memory_mb",
                   "an integer in [1, 1048576]",
                   "0"},
        OutOfRange{"Starts", {"solver.starts=17"}, "solver.starts", "an integer in [1, 16]", "17"},
        // The world.
        OutOfRange{"WindHuge",
                   {"wind.north_mps=1e300"},
                   "wind.north_mps",
                   "a number in [-75, 75]",
                   "1e300"},
        OutOfRange{
            "WindEast", {"wind.east_mps=-76"}, "wind.east_mps", "a number in [-75, 75]", "-76"},
        OutOfRange{"OriginAltitude",
                   {"geo.origin_alt_m=1e300"},
                   "geo.origin_alt_m",
                   "a number in [-500, 9000]",
                   "1e300"},
        OutOfRange{"FlightAltitude",
                   {"geo.altitude_m=-1"},
                   "geo.altitude_m",
                   "a number in [0, 20000]",
                   "-1"},
        OutOfRange{"VesselSpeedHuge",
                   {"vessel.speed_mps=1e300"},
                   "vessel.speed_mps",
                   "a number in [0, 25]",
                   "1e300"},
        OutOfRange{"VesselCourse",
                   {"vessel.course_rad=1e9"},
                   "vessel.course_rad",
                   "a number in [-1000, 1000]",
                   "1e9"},
        OutOfRange{"VesselFarAway",
                   {"vessel.north_m=1e7"},
                   "vessel.north_m",
                   "a number in [-1e+06, 1e+06]",
                   "1e7"},
        OutOfRange{"RecoveryRadius",
                   {"recovery.radius_m=0.5"},
                   "recovery.radius_m",
                   "a number in [1, 1e+05]",
                   "0.5"},
        OutOfRange{"ZoneRadius",
                   {"zones[0].radius_m=0"},
                   "zones[0].radius_m",
                   "a number in (0, 1e+06]",
                   "0"},
        OutOfRange{"ZoneMargin",
                   {"zones[0].margin_m=-1"},
                   "zones[0].margin_m",
                   "a number in [0, 1e+06]",
                   "-1"},
        OutOfRange{"ZoneDrift",
                   {"zones[0].drift_north_mps=30"},
                   "zones[0].drift_north_mps",
                   "a number in [-25, 25]",
                   "30"},
        OutOfRange{"ZoneFarAway",
                   {"zones[0].north_m=1e300"},
                   "zones[0].north_m",
                   "a number in [-1e+06, 1e+06]",
                   "1e300"},
        // Online planning.
        OutOfRange{"FlightDuration",
                   {"mpc.duration_s=1e300"},
                   "mpc.duration_s",
                   "a number in (0, 86400]",
                   "1e300"},
        OutOfRange{"ReplanPeriod",
                   {"mpc.replan_every_s=0"},
                   "mpc.replan_every_s",
                   "a number in [0.001, 86400]",
                   "0"},
        OutOfRange{"TargetUpdatePeriod",
                   {"mpc.target_update_every_s=0"},
                   "mpc.target_update_every_s",
                   "a number in [0.001, 86400]",
                   "0"},
        OutOfRange{"CpuBudget",
                   {"mpc.max_cpu_time_s=1e300"},
                   "mpc.max_cpu_time_s",
                   "a number in [0.001, 3600]",
                   "1e300"},
        OutOfRange{"FailureInjectedPastTheFlight",
                   {"mpc.inject_failures_at_steps=[100]"},
                   "mpc.inject_failures_at_steps[0]",
                   "a step of this flight, 0 to 14 (15 steps: duration_s 30 re-planned every 2 s)",
                   "100"},
        OutOfRange{"FailureInjectedBeforeTheFlight",
                   {"mpc.inject_failures_at_steps=[3, -1]"},
                   "mpc.inject_failures_at_steps[1]",
                   "a step of this flight, 0 to 14",
                   "-1"}),
    [](const ::testing::TestParamInfo<OutOfRange>& param_info) {
      return std::string(param_info.param.name);
    });

// The ends of the ranges are good input; with every section present, nothing else complains.
TEST(Ranges, TheirEndsAreGoodInput) {
  EXPECT_NO_THROW(load_scenario_text(kEverySection, "inline.yaml"));
  const std::vector<std::vector<std::string>> ends = {
      {"horizon.segment_length_s=0.001", "mpc.replan_every_s=0.002"},
      {"horizon.segment_length_s=600", "mpc.replan_every_s=600"},
      {"horizon.segments=144", "horizon.segment_length_s=600", "mpc.replan_every_s=600"},
      {"wind.north_mps=-75"},
      {"wind.east_mps=75"},
      {"uav.bounds.bank_deg=[-89.9, 89.9]"},
      {"uav.start.heading_rad=-1000"},
      {"uav.bounds.speed_mps=[1, 150]"},
      {"uav.bounds.accel_mps2=[-50, 50]"},
      {"targets[0].drift_north_mps=-25"},
      {"vessel.speed_mps=25"},
      {"uncertainty.gamma=10000"},
      {"uncertainty.gamma=0"},
      {"uncertainty.alpha=1"},
      {"uncertainty.initial=1e6"},
      {"targets[0].north_m=1e6"},
      {"recovery.radius_m=1"},
      {"zones[0]={name: area, kind: keep_in, north_m: 0, east_m: 0, radius_m: 1e6}"},
      {"mpc.inject_failures_at_steps=[0, 14]"},
      {"mpc.max_cpu_time_s=3600"},
      {"solver.starts=16"}};
  for (const std::vector<std::string>& sets : ends) {
    EXPECT_NO_THROW(load_scenario_text(kEverySection, "inline.yaml", parsed(sets))) << sets.back();
  }
}

// A value written in the file is reported at its line and column, with the text as written.
TEST(Ranges, AValueInTheFileIsReportedWhereItIsWritten) {
  const auto error =
      error_of(std::string(kEverySection) + "wind: {north_mps: 0.0, east_mps: 9e9}\n", {});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:16:34: wind.east_mps: expected a number in [-75, 75], got 9e9");
  EXPECT_EQ(error->file(), "inline.yaml");
  EXPECT_EQ(error->line(), 16);
  EXPECT_EQ(error->column(), 34);
}

// A target of a grid is reported at the grid's key; a target after the grid at its own entry.
TEST(Ranges, AGridTargetIsReportedAtItsGridAndTheNextTargetAtItsEntry) {
  const std::string grid =
      "{grid: {origin_north_m: 100, origin_east_m: 100, rows: 2, cols: 2, spacing_m: 10, k: 20}}";
  const auto in_grid = error_of(kEverySection, {"targets[0]=" + grid});
  ASSERT_TRUE(in_grid);
  EXPECT_EQ(in_grid->key(), "targets[0].grid.k") << in_grid->what();
  EXPECT_NE(std::string(in_grid->what()).find("got 20"), std::string::npos) << in_grid->what();

  const auto after_grid =
      error_of(kEverySection, {"targets[0]={grid: {origin_north_m: 100, origin_east_m: 100, rows: "
                               "2, cols: 2, spacing_m: 10}}",
                               "targets[1]={name: late, north_m: 50, east_m: 50, b: -3}"});
  ASSERT_TRUE(after_grid);
  EXPECT_EQ(after_grid->key(), "targets[1].b") << after_grid->what();  // Scenario target 4
}

// A default at odds with a written value is reported where its section is, as the default.
TEST(Ranges, ADefaultAtOddsWithAWrittenValueSaysSo) {
  const std::string text = R"(name: default-period
horizon: {segments: 30, segment_length_s: 0.3}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
mpc: {duration_s: 6.0}
)";
  const auto error = error_of(text, {});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:10:6: mpc.replan_every_s: expected a multiple of "
            "horizon.segment_length_s (0.3 s), got 2 (the default)");
}

// A Scenario built in code is validated the same way, its keys named without a line.
TEST(Ranges, AScenarioBuiltInCodeIsValidatedToo) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 10, 2);
  EXPECT_NO_THROW(validate(s));
  s.wind.north_mps = 1e300;
  try {
    validate(s);
    ADD_FAILURE() << "no ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(std::string(error.what()),
              "<scenario>: wind.north_mps: expected a number in [-75, 75], got 1e+300");
    EXPECT_EQ(error.line(), 0);
  }
  s.wind.north_mps = 0.0;
  s.targets[1].drift_east_mps = std::nan("");
  s.source_path = "built.yaml";
  try {
    validate(s);
    ADD_FAILURE() << "no ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(std::string(error.what()),
              "built.yaml: targets[1].drift_east_mps: expected a number in [-25, 25], got nan");
  }
}

// iceplan mpc's one requirement beyond validate(), with one message.
TEST(Ranges, FlyingOnlineRequiresAnMpcSection) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 10, 1);
  s.source_path = "offline.yaml";
  try {
    require_mpc_section(s);
    ADD_FAILURE() << "no ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.key(), "mpc");
    EXPECT_EQ(std::string(error.what()).rfind("offline.yaml: mpc: expected an mpc: section", 0), 0u)
        << error.what();
  }
  s.mpc = MpcSettings{};
  EXPECT_NO_THROW(require_mpc_section(s));
}

}  // namespace
}  // namespace iceplan
