// Problems that need no fixture file of their own: a misspelt section, a quoted number, a
// boolean, a default at odds with the horizon, a target without a name, grids.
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

// Problems that need no fixture file of their own.
TEST(ScenarioValidation, CaseInsensitiveMatchIsSuggested) {
  const auto error = text_error(std::string(kMinimal) + "Solver: {tol: 1e-6}\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "Solver");
  EXPECT_NE(std::string(error->what()).find("did you mean 'solver'?"), std::string::npos);
}

TEST(ScenarioValidation, QuotedNumberIsAString) {
  const auto error = text_error(kMinimal, {"horizon.segments='30'"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()), "--set: horizon.segments: expected an integer, got '30'");
}

TEST(ScenarioValidation, BooleanMustBeTrueOrFalse) {
  const auto error = text_error(std::string(kMinimal) + "mpc:\n  warm_start: sometimes\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:11:15: mpc.warm_start: expected true or false, got 'sometimes'");
}

TEST(ScenarioValidation, DefaultReplanPeriodMustFitTheHorizon) {
  const auto error = text_error(kMinimal, {"horizon.segment_length_s=0.3", "mpc={}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "mpc.replan_every_s");
  EXPECT_NE(std::string(error->what()).find("got 2 (the default)"), std::string::npos);
}

TEST(ScenarioValidation, TargetNeedsAName) {
  const auto error = text_error(kMinimal, {"targets[0]={north_m: 1, east_m: 2}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "targets[0].name");
  EXPECT_NE(std::string(error->what()).find("(required key is missing)"), std::string::npos);
}

TEST(ScenarioValidation, GridKeysBelongInsideTheGrid) {
  const auto error = text_error(
      kMinimal,
      {"targets[1]={grid: {origin_north_m: 0, origin_east_m: 0, rows: 1, cols: 1, spacing_m: 1},"
       " b: 2}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "targets[1].b");
}

TEST(ScenarioValidation, HugeGridIsRejected) {
  const auto error = text_error(
      kMinimal, {"targets[0]={grid: {origin_north_m: 0, origin_east_m: 0, rows: 1000, cols: 1000,"
                 " spacing_m: 1}}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "targets[0].grid");
  EXPECT_NE(std::string(error->what()).find("got 1000 * 1000"), std::string::npos);
}

TEST(ScenarioValidation, NegativeUncertaintyRateOverride) {
  const auto error = text_error(kMinimal, {"targets[0].k=-1"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "--set: targets[0].k: expected a number in [0, 10], got -1");
}

}  // namespace
}  // namespace iceplan
