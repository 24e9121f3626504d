// objective.weights_by_kind: the thesis's typical weights unless a kind is given, and its errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/scenario_fixtures.hpp"

namespace iceplan {
namespace {

using testing::kMinimal;
using testing::load_minimal;
using testing::text_error;

TEST(WeightsByKind, DefaultToTheThesisTypicalWeights) {
  const Scenario s = load_minimal({});
  ASSERT_EQ(s.objective.weights_by_kind.size(), 4u);
  const Weights& quadratic = s.objective.weights_by_kind.at(ObjectiveKind::kQuadratic);
  EXPECT_EQ(quadratic.target, 10.0);
  EXPECT_EQ(quadratic.accel, 120.0);
  EXPECT_EQ(quadratic.bank, 5.0);
  const Weights& norm = s.objective.weights_by_kind.at(ObjectiveKind::kNorm);
  EXPECT_EQ(norm.accel, 100.0);
  EXPECT_EQ(norm.bank, 1.0);
  const Weights& exponential = s.objective.weights_by_kind.at(ObjectiveKind::kExponential);
  EXPECT_EQ(exponential.target, 100.0);
  EXPECT_EQ(exponential.accel, 1.0);
  const Weights& uncertainty = s.objective.weights_by_kind.at(ObjectiveKind::kUncertainty);
  EXPECT_EQ(uncertainty.target, 10.0);
  EXPECT_EQ(uncertainty.bank, 0.1);
  // The scenario's own weights are untouched by the table.
  EXPECT_EQ(s.objective.weights.target, 100.0);
}

TEST(WeightsByKind, AGivenKindReplacesItsEntryOnly) {
  const Scenario s =
      load_minimal({"objective.weights_by_kind.norm={target: 1, accel: 2, bank: 3}"});
  const Weights& norm = s.objective.weights_by_kind.at(ObjectiveKind::kNorm);
  EXPECT_EQ(norm.target, 1.0);
  EXPECT_EQ(norm.accel, 2.0);
  EXPECT_EQ(norm.bank, 3.0);
  EXPECT_EQ(s.objective.weights_by_kind.at(ObjectiveKind::kQuadratic).accel, 120.0);
}

TEST(WeightsByKind, UnknownKindAndMissingWeightAreErrors) {
  const auto unknown =
      text_error(kMinimal, {"objective.weights_by_kind.normal={target: 1, accel: 2, bank: 3}"});
  ASSERT_TRUE(unknown);
  EXPECT_EQ(std::string(unknown->what()),
            "--set: objective.weights_by_kind.normal: unknown key, did you mean 'norm'?");
  const auto missing = text_error(kMinimal, {"objective.weights_by_kind.norm={target: 1}"});
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->key(), "objective.weights_by_kind.norm.accel");
}

}  // namespace
}  // namespace iceplan
