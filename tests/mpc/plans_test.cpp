// The flown path against the plans: the first replan period flies plan 0's re-simulation, and
// every plan starts from the plant's state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "iceplan/mpc.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "mpc/mpc_fixtures.hpp"

namespace iceplan {
namespace {

using testing::expect_flight_completed;
using testing::load;
using testing::row_at;

// ------------------------------------------------------------------------------------------
// The flown path against the plans.

// No wind and stationary targets: the planner's model is the world's, so over the first replan
// period the plant flies exactly the RK4 re-simulation of plan 0 (same T/10 steps, same
// first-order hold of the inputs). It can differ from plan 0's nodes by no more than that
// re-simulation does: the plan's own RK4 deviation (evaluate_plan, as summary.json's
// rk4_max_position_deviation_m). Slack 1e-9 m: the flight and the re-simulation compute the
// same sample times in different orders (t0 + i T/10 against s T + k h), rounding only.
TEST(Mpc, FlownPathFollowsTheFirstPlanWithinItsRk4DeviationForTheFirstPeriod) {
  const Scenario scenario = load("still_air.yaml");
  ASSERT_EQ(scenario.wind.north_mps, 0.0);
  ASSERT_EQ(scenario.wind.east_mps, 0.0);
  const MpcResult result = run_mpc(scenario);
  ASSERT_FALSE(result.plans.empty());
  const MpcPlan& first = result.plans[0];
  ASSERT_EQ(first.step, 0);
  Solution plan;
  plan.num_segments = scenario.horizon.segments;
  plan.mesh = scenario.horizon.node_mesh();
  plan.states = first.solution.states;
  plan.inputs = first.solution.inputs;
  const double deviation = evaluate_plan(scenario, plan).rk4_max_position_deviation_m;
  EXPECT_LT(deviation, 1.0);  // a plan worth following: Hermite-Simpson against RK4, < 1 m
  const double tolerance = deviation + 1e-9;
  const double T = scenario.horizon.segment_length_s;
  const int period_nodes = static_cast<int>(std::lround(scenario.mpc->replan_every_s / T));
  double largest_off = 0.0;
  for (int j = 0; j <= period_nodes; ++j) {
    const Eigen::Index row = row_at(result.flown, j * T);
    const double off = std::hypot(result.flown.states(row, 0) - first.solution.states(j, 0),
                                  result.flown.states(row, 1) - first.solution.states(j, 1));
    EXPECT_LE(off, tolerance) << "node " << j;
    largest_off = std::max(largest_off, off);
  }
  RecordProperty("rk4_deviation_m", std::to_string(deviation));
  RecordProperty("largest_flown_offset_m", std::to_string(largest_off));
}

// The bug that crashed the thesis's hot start (4.11): the start node's uncertainty states were
// left at the previous plan's prediction instead of the plant's. Every plan's node 0 must be the
// plant's state at that step's start, uncertainty included. The world differs from the
// planner's model (drifting targets the planner believes stationary), so the prediction and the
// plant really disagree; step 2 fails, so a start after a fallback is checked too.
TEST(Mpc, EveryPlanStartsFromThePlantsStateUncertaintyIncluded) {
  const Scenario scenario =
      load("still_air.yaml", {"targets[0].drift_north_mps=2.0", "targets[0].drift_east_mps=1.0",
                              "targets[1].drift_north_mps=2.0", "targets[1].drift_east_mps=2.0",
                              "mpc.inject_failures_at_steps=[2]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  const int n = 4 + scenario.num_modelled_targets();
  ASSERT_EQ(n, 6);
  ASSERT_EQ(result.plans.size(), result.log.size() - 1);
  double largest_prediction_error = 0.0;
  for (std::size_t p = 0; p < result.plans.size(); ++p) {
    const MpcPlan& plan = result.plans[p];
    const Eigen::Index row = row_at(result.flown, plan.start_time_s);
    for (int i = 0; i < n; ++i) {
      EXPECT_DOUBLE_EQ(plan.solution.states(0, i), result.flown.states(row, i))
          << "plan " << p << " (step " << plan.step << ") state " << i;
    }
    if (p > 0) {
      const MpcPlan& previous = result.plans[p - 1];
      const auto node = static_cast<Eigen::Index>(std::lround(
          (plan.start_time_s - previous.start_time_s) / scenario.horizon.segment_length_s));
      for (int t = 0; t < 2; ++t) {
        largest_prediction_error = std::max(
            largest_prediction_error,
            std::abs(previous.solution.states(node, 4 + t) - plan.solution.states(0, 4 + t)));
      }
    }
  }
  // The check above can tell the plant from the prediction: they differ by more than rounding.
  EXPECT_GT(largest_prediction_error, 1e-3);
  RecordProperty("largest_uncertainty_prediction_error", std::to_string(largest_prediction_error));
}

}  // namespace
}  // namespace iceplan
