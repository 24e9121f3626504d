// objective.min_bank_share: the bank weight the NLP uses (effective_bank_weight), what the
// loader defaults it to, and where the kernels carry it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "nlp/kernel_params.hpp"
#include "nlp/layout.hpp"
#include "scenario/scenario_fixtures.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// Two targets never observed: alpha = 0, gamma = 100, U(0) = 100 over 100 s, so each one's
// mean uncertainty is U(0) + gamma H / 2 = 5100.
Scenario two_targets_over_100_s() {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 100, 2);
  for (Target& t : s.targets) {
    t.uncertainty.alpha = 0.0;
    t.uncertainty.gamma = 100.0;
    t.uncertainty.initial = 100.0;
  }
  s.objective.weights = {10.0, 1.0, 0.1};
  return s;
}

TEST(BankFloor, RaisesTheBankWeightToTheShareOfTheUnobservedTargetTerm) {
  Scenario s = two_targets_over_100_s();
  s.objective.min_bank_share = 0.01;
  const double bound = std::numbers::pi / 6.0;  // Table 3.1: 30 degrees
  const double expected = 0.01 * 10.0 * (2.0 * 5100.0) / (bound * bound);
  EXPECT_NEAR(effective_bank_weight(s), expected, 1e-9 * expected);
  // A wider bank bound on one side sets phi_max.
  s.bounds.bank_min_rad = -2.0 * bound;
  EXPECT_NEAR(effective_bank_weight(s), expected / 4.0, 1e-9 * expected);
}

// A refined pass solves the same objective on more segments: 200 of them over the same 100 s
// (segment_length_s stays the first pass's nominal 1 s) must keep the first pass's floor, not
// double its horizon.
TEST(BankFloor, ARefinedMeshKeepsTheFirstPassFloor) {
  Scenario s = two_targets_over_100_s();
  s.objective.min_bank_share = 0.01;
  const double first_pass = effective_bank_weight(s);
  s.horizon.segments = 200;
  s.horizon.refined_node_times_s.clear();
  for (int j = 0; j <= 200; ++j) s.horizon.refined_node_times_s.push_back(0.5 * j);
  EXPECT_NEAR(effective_bank_weight(s), first_pass, 1e-12 * first_pass);
}

TEST(BankFloor, KeepsTheGivenWeightWhenLargerOrOff) {
  Scenario s = two_targets_over_100_s();
  s.objective.min_bank_share = 0.01;
  s.objective.weights.bank = 1e5;  // above the floor of about 3.7e3
  EXPECT_EQ(effective_bank_weight(s), 1e5);
  s.objective.weights.bank = 0.1;
  s.objective.min_bank_share = 0.0;
  EXPECT_EQ(effective_bank_weight(s), 0.1);
  // Only the uncertainty objective has an unobserved target term to measure against.
  s.objective.min_bank_share = 0.01;
  s.objective.kind = ObjectiveKind::kQuadratic;
  EXPECT_EQ(effective_bank_weight(s), 0.1);
}

TEST(BankFloor, TheEffortKernelsCarryTheEffectiveWeight) {
  Scenario s = two_targets_over_100_s();
  s.objective.min_bank_share = 0.01;
  const Layout layout(s.horizon.segments, s.num_modelled_targets());
  const KernelParameters params(s, layout);
  const double weight = effective_bank_weight(s);
  ASSERT_GT(weight, 1000.0);
  for (int j = 0; j < layout.num_nodes(); ++j) {
    EXPECT_DOUBLE_EQ(params.input_effort(j)[generated::InputEffort::kParamWeightBank], weight);
    EXPECT_DOUBLE_EQ(params.input_effort(j)[generated::InputEffort::kParamWeightAccel], 1.0);
  }
}

// The loader's default goes with the route start: the field's pipeline gets the floor, a
// thesis-style straight start keeps the weights as given.
TEST(BankFloor, TheLoaderDefaultFollowsTheInitialGuess) {
  std::string text = testing::kMinimal;
  const std::string first = "  - {name: berg-a, north_m: 100.0, east_m: 100.0}\n";
  text.replace(text.find(first), first.size(),
               first + "  - {name: berg-b, north_m: 300.0, east_m: -50.0}\n");
  const Scenario routed = load_scenario_text(text, "two.yaml");
  EXPECT_EQ(routed.initial_guess, InitialGuessKind::kRoute);
  EXPECT_EQ(routed.objective.min_bank_share, kFieldMinBankShare);
  const Scenario straight =
      load_scenario_text(text, "two.yaml", {parse_override("initial_guess=straight")});
  EXPECT_EQ(straight.objective.min_bank_share, 0.0);
  const Scenario one_target = testing::load_minimal({});
  EXPECT_EQ(one_target.initial_guess, InitialGuessKind::kStraight);
  EXPECT_EQ(one_target.objective.min_bank_share, 0.0);
  const Scenario given = testing::load_minimal({"objective.min_bank_share=0.2"});
  EXPECT_EQ(given.objective.min_bank_share, 0.2);
}

TEST(BankFloor, AShareOutsideZeroToOneNamesTheKeyAndTheRange) {
  for (const char* bad : {"objective.min_bank_share=1.5", "objective.min_bank_share=-0.1"}) {
    const auto error = testing::text_error(testing::kMinimal, {bad});
    ASSERT_TRUE(error.has_value()) << bad;
    const std::string message = error->what();
    EXPECT_NE(message.find("objective.min_bank_share"), std::string::npos) << message;
    EXPECT_NE(message.find("[0, 1]"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace iceplan
