// --set overrides: parsing key.path=value, writing into the tree as if in the file (ints,
// enums, Ipopt options, flow collections, appended targets), and their errors naming --set.
#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/scenario_fixtures.hpp"

namespace iceplan {
namespace {

using testing::data_path;
using testing::error_of;
using testing::find_option;
using testing::kMinimal;
using testing::load_minimal;
using testing::text_error;

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const Override plain = parse_override("horizon.segments=60");
  EXPECT_EQ(plain.key_path, "horizon.segments");
  EXPECT_EQ(plain.value, "60");
  const Override with_equals = parse_override(" output = a=b");
  EXPECT_EQ(with_equals.key_path, "output");
  EXPECT_EQ(with_equals.value, " a=b");
  EXPECT_EQ(parse_override("targets[0].north_m=").value, "");
}

TEST(ParseOverride, RejectsMalformedText) {
  for (const std::string text :
       {"noequals", "=5", "  =5", "a..b=1", "a.=1", "a[x]=1", "a[0=1", "[0].b=1", "a[0]b=1"}) {
    const auto error = error_of([&] { parse_override(text); });
    ASSERT_TRUE(error) << text;
    EXPECT_EQ(error->file(), "--set") << text;
    EXPECT_EQ(error->line(), 0) << text;
  }
  const auto error = error_of([] { parse_override("noequals"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()), "--set: expected key.path=value, got 'noequals'");
}

TEST(Overrides, ChangeIntDoubleAndEnum) {
  const Scenario s =
      load_minimal({"horizon.segments=60", "horizon.segment_length_s=0.25", "objective.kind=norm"});
  EXPECT_EQ(s.horizon.segments, 60);
  EXPECT_DOUBLE_EQ(s.horizon.segment_length_s, 0.25);
  EXPECT_EQ(s.objective.kind, ObjectiveKind::kNorm);
}

TEST(Overrides, IpoptOptionIntoAbsentSection) {
  const Scenario s =
      load_minimal({"solver.ipopt.print_level=0", "solver.ipopt.linear_solver=mumps"});
  ASSERT_EQ(s.solver.ipopt.size(), 2u);
  const IpoptOption* print_level = find_option(s.solver, "print_level");
  ASSERT_NE(print_level, nullptr);
  EXPECT_EQ(std::get<int>(print_level->value), 0);
  const IpoptOption* linear_solver = find_option(s.solver, "linear_solver");
  ASSERT_NE(linear_solver, nullptr);
  EXPECT_EQ(std::get<std::string>(linear_solver->value), "mumps");
}

TEST(Overrides, OverrideReplacesAFileValue) {
  const Scenario file = load_scenario(data_path("good_full.yaml"),
                                      {parse_override("solver.ipopt.bound_push=0.01"),
                                       parse_override("mpc.inject_failures_at_steps=[7]")});
  const IpoptOption* bound_push = find_option(file.solver, "bound_push");
  ASSERT_NE(bound_push, nullptr);
  EXPECT_DOUBLE_EQ(std::get<double>(bound_push->value), 0.01);
  ASSERT_TRUE(file.mpc.has_value());
  EXPECT_EQ(file.mpc->inject_failures_at_steps, (std::vector<int>{7}));
}

TEST(Overrides, TargetFieldByIndexInBothSpellings) {
  const Scenario s = load_minimal({"targets[0].north_m=5.5", "targets.0.east_m=-7"});
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_DOUBLE_EQ(s.targets[0].north_m, 5.5);
  EXPECT_DOUBLE_EQ(s.targets[0].east_m, -7.0);
}

TEST(Overrides, FlowCollectionsAndAppending) {
  const Scenario s =
      load_minimal({"uav.bounds.speed_mps=[10, 30]", "wind={north_mps: -5, east_mps: 1}",
                    "targets[1]={name: berg-b, north_m: 1, east_m: 2}", "targets[2].name=berg-c",
                    "targets[2].north_m=3", "targets[2].east_m=4"});
  EXPECT_DOUBLE_EQ(s.bounds.speed_min_mps, 10.0);
  EXPECT_DOUBLE_EQ(s.bounds.speed_max_mps, 30.0);
  EXPECT_DOUBLE_EQ(s.wind.north_mps, -5.0);
  EXPECT_DOUBLE_EQ(s.wind.east_mps, 1.0);
  ASSERT_EQ(s.targets.size(), 3u);
  EXPECT_EQ(s.targets[1].name, "berg-b");
  EXPECT_EQ(s.targets[2].name, "berg-c");
  EXPECT_DOUBLE_EQ(s.targets[2].east_m, 4.0);
}

TEST(Overrides, CanBuildAScenarioFromNothing) {
  const Scenario s = load_scenario_text(
      "", "empty.yaml",
      {parse_override("name=built"), parse_override("horizon={segments: 5, segment_length_s: 2}"),
       parse_override("uav.start={north_m: 0, east_m: 0, speed_mps: 12, heading_rad: 0}"),
       parse_override("targets[0]={name: t, north_m: 1, east_m: 1}"),
       parse_override("objective.kind=quadratic"),
       parse_override("objective.weights={target: 1, accel: 1, bank: 1}")});
  EXPECT_EQ(s.name, "built");
  EXPECT_EQ(s.horizon.segments, 5);
  EXPECT_EQ(s.objective.kind, ObjectiveKind::kQuadratic);
  EXPECT_EQ(s.output_dir, "out/built");
}

TEST(Overrides, BadValueReportsSetAndTheKey) {
  const auto error = text_error(kMinimal, {"horizon.segments=abc"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->line(), 0);
  EXPECT_EQ(error->column(), 0);
  EXPECT_EQ(error->key(), "horizon.segments");
  EXPECT_EQ(std::string(error->what()), "--set: horizon.segments: expected an integer, got 'abc'");
}

TEST(Overrides, BadValueInsideAnOverriddenMap) {
  const auto error = text_error(kMinimal, {"uav.start={north_m: 0, east_m: 0, speed_mps: 12}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->key(), "uav.start.heading_rad");
}

TEST(Overrides, BadEnumSpellingViaSet) {
  const auto error = text_error(kMinimal, {"objective.kind=Norm"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "--set: objective.kind: expected one of quadratic, norm, exponential, uncertainty, "
            "got 'Norm'; did you mean 'norm'?");
}

TEST(Overrides, UnknownKeyGetsDidYouMean) {
  const auto error = text_error(kMinimal, {"horizon.segmnts=60"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "--set: horizon.segmnts: unknown key, did you mean 'segments'?");
}

TEST(Overrides, UnknownSectionViaSetGetsDidYouMean) {
  const auto error = text_error(kMinimal, {"solvr.tol=1e-3"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()), "--set: solvr: unknown key, did you mean 'solver'?");
}

TEST(Overrides, FileErrorsKeepTheirLocation) {
  const auto error =
      text_error(std::string(kMinimal) + "wind: {north_mps: fast}\n", {"horizon.segments=60"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:10:19: wind.north_mps: expected a number, got 'fast'");
}

TEST(Overrides, IndexPastTheEndIsRejected) {
  const auto error = text_error(kMinimal, {"targets[5].north_m=1"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->key(), "targets[5].north_m");
  EXPECT_NE(std::string(error->what()).find("expected an index <= 1"), std::string::npos);
}

TEST(Overrides, InvalidYamlValue) {
  const auto error = text_error(kMinimal, {"uav.bounds.speed_mps=[1, 2"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->key(), "uav.bounds.speed_mps");
  EXPECT_NE(std::string(error->what()).find("expected a YAML value"), std::string::npos);
}

TEST(Overrides, KeyInsideAFileScalarPointsAtTheFile) {
  const auto error = text_error(std::string(kMinimal) + "initial_guess: straight\n",
                                {"initial_guess.kind=straight"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:10:16: initial_guess: expected a map (--set initial_guess.kind sets a "
            "key inside it), got a single value");
}

}  // namespace
}  // namespace iceplan
