// A step whose solve fails: injected failures flying the previous plan's remaining inputs,
// straight and level with no plan left, the cold retry of a failed warm attempt, and the
// flight's yardsticks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"
#include "mpc/mpc_fixtures.hpp"

namespace iceplan {
namespace {

using testing::expect_flight_completed;
using testing::held_input;
using testing::kTimeTolerance_s;
using testing::load;
using testing::row_at;

// ------------------------------------------------------------------------------------------
// Failures and fallbacks.

TEST(Mpc, InjectedFailuresFlyThePreviousPlansRemainingInputs) {
  // Steps 2 and 3 (t = 4 s and 6 s) fail: both fly the plan solved at step 1 (t = 2 s), from
  // 2 and 4 nodes into it.
  const Scenario scenario = load("still_air.yaml", {"mpc.inject_failures_at_steps=[2, 3]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  EXPECT_EQ(result.summary.failed_steps, 2);
  EXPECT_EQ(result.summary.fallbacks_previous_plan, 2);
  EXPECT_EQ(result.summary.fallbacks_straight_level, 0);
  EXPECT_EQ(result.summary.failed_attempts, 0);  // no Ipopt call failed: they were not made
  ASSERT_EQ(result.plans.size(), 3u);            // steps 0, 1 and 4
  ASSERT_TRUE(result.log[1].solved);
  const int previous_index = result.log[1].flown_plan;
  ASSERT_GE(previous_index, 0);
  const MpcPlan& previous = result.plans[static_cast<std::size_t>(previous_index)];
  EXPECT_EQ(previous.step, 1);
  const double T = scenario.horizon.segment_length_s;
  const double replan_s = scenario.mpc->replan_every_s;
  for (const int k : {2, 3}) {
    const MpcStep& step = result.log[static_cast<std::size_t>(k)];
    EXPECT_EQ(step.status, "Injected_Failure") << "step " << k;
    EXPECT_FALSE(step.solved) << "step " << k;
    EXPECT_EQ(step.attempts, 0) << "step " << k;
    EXPECT_EQ(step.iterations, 0) << "step " << k;
    EXPECT_EQ(step.fallback, Fallback::kPreviousPlan) << "step " << k;
    EXPECT_EQ(step.flown_plan, previous_index) << "step " << k;
    EXPECT_NE(step.event.find("failure injected"), std::string::npos) << step.event;
    // Every flown sample of the failed step's period: the previous plan's input at that time
    // of its own clock; node values exactly at node times.
    int nodes_checked = 0;
    for (std::size_t r = 0; r < result.flown.t_s.size(); ++r) {
      const double t = result.flown.t_s[r];
      if (t < step.t_s - kTimeTolerance_s || t >= step.t_s + replan_s - kTimeTolerance_s) continue;
      const double tau = t - previous.start_time_s;
      const auto row = static_cast<Eigen::Index>(r);
      const double node = std::round(tau / T);
      if (std::abs(tau - node * T) < kTimeTolerance_s) {
        const auto j = static_cast<Eigen::Index>(node);
        EXPECT_EQ(result.flown.inputs(row, 0), previous.solution.inputs(j, 0)) << "t = " << t;
        EXPECT_EQ(result.flown.inputs(row, 1), previous.solution.inputs(j, 1)) << "t = " << t;
        ++nodes_checked;
      }
      const Input expected = held_input(previous.solution.inputs, T, tau);
      EXPECT_NEAR(result.flown.inputs(row, 0), expected.accel_mps2, 1e-12) << "t = " << t;
      EXPECT_NEAR(result.flown.inputs(row, 1), expected.bank_rad, 1e-12) << "t = " << t;
    }
    EXPECT_EQ(nodes_checked, 2) << "step " << k;  // a 2 s period of 1 s segments
  }
  // Step 4 solves again, hot-started from the last good plan (step 1's), 6 nodes on.
  EXPECT_TRUE(result.log[4].solved);
  EXPECT_TRUE(result.log[4].warm_start);
  EXPECT_EQ(result.log[4].fallback, Fallback::kNone);
}

TEST(Mpc, FailureAtStepZeroFliesStraightAndLevel) {
  const Scenario scenario = load("still_air.yaml", {"mpc.inject_failures_at_steps=[0]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  const MpcStep& first = result.log[0];
  EXPECT_EQ(first.status, "Injected_Failure");
  EXPECT_FALSE(first.solved);
  EXPECT_FALSE(first.warm_start);
  EXPECT_EQ(first.fallback, Fallback::kStraightLevel);
  EXPECT_EQ(first.flown_plan, -1);
  EXPECT_EQ(result.summary.fallbacks_straight_level, 1);
  const double replan_s = scenario.mpc->replan_every_s;
  for (std::size_t r = 0; r < result.flown.t_s.size(); ++r) {
    const auto row = static_cast<Eigen::Index>(r);
    if (result.flown.t_s[r] > replan_s + kTimeTolerance_s) break;
    if (result.flown.t_s[r] < replan_s - kTimeTolerance_s) {  // step 0's own period
      EXPECT_EQ(result.flown.inputs(row, 0), 0.0) << "t = " << result.flown.t_s[r];
      EXPECT_EQ(result.flown.inputs(row, 1), 0.0) << "t = " << result.flown.t_s[r];
    }
    // Straight and level in still air, up to and including the end of the period: the start's
    // speed and heading held.
    EXPECT_NEAR(result.flown.states(row, 2), scenario.start.speed_mps, 1e-12);
    EXPECT_NEAR(result.flown.states(row, 3), scenario.start.heading_rad, 1e-12);
  }
  // Step 1 has no plan to hot-start from: a cold solve, which succeeds and is flown.
  EXPECT_TRUE(result.log[1].solved);
  EXPECT_FALSE(result.log[1].warm_start);
  ASSERT_FALSE(result.plans.empty());
  EXPECT_EQ(result.plans[0].step, 1);
}

// The yardstick's path and effort terms over a flight with no plan at all (every solve
// fails): straight and level in still air, so the path is speed x duration and no effort.
// With plans, the efforts are the sums over the node times of the inputs flown there.
TEST(Mpc, FlightPathLengthAndEffortsAreTheYardsticks) {
  const Scenario level = load("still_air.yaml", {"mpc.inject_failures_at_steps=[0, 1, 2, 3, 4]"});
  const MpcResult straight = run_mpc(level);
  expect_flight_completed(level, straight);
  EXPECT_NEAR(straight.summary.path_length_m, level.start.speed_mps * level.mpc->duration_s, 1e-9);
  EXPECT_EQ(straight.summary.accel_effort, 0.0);
  EXPECT_EQ(straight.summary.bank_effort, 0.0);

  const Scenario scenario = load("still_air.yaml");
  const MpcResult result = run_mpc(scenario);
  const Trajectory& flown = result.flown;
  double accel = 0.0, bank = 0.0;
  const double T = scenario.horizon.segment_length_s;
  for (int j = 0; j * T <= scenario.mpc->duration_s + kTimeTolerance_s; ++j) {
    const Eigen::Index row = row_at(flown, j * T);
    accel += flown.inputs(row, 0) * flown.inputs(row, 0);
    bank += flown.inputs(row, 1) * flown.inputs(row, 1);
  }
  EXPECT_NEAR(result.summary.accel_effort, accel, 1e-12 * std::max(1.0, accel));
  EXPECT_NEAR(result.summary.bank_effort, bank, 1e-12 * std::max(1.0, bank));
  EXPECT_GT(result.summary.bank_effort, 0.0);  // it turned towards the targets
  // Longer than the straight line from start to end, shorter than flying at top speed.
  const Eigen::Index end = static_cast<Eigen::Index>(flown.t_s.size()) - 1;
  EXPECT_GT(result.summary.path_length_m, std::hypot(flown.states(end, 0), flown.states(end, 1)));
  EXPECT_LT(result.summary.path_length_m, scenario.bounds.speed_max_mps * scenario.mpc->duration_s);
}

// The last good plan runs out: 2 s steps into a 12-segment plan of 1 s segments, so failures
// from step 1 on fly plan 0 from nodes 2, 4, .., 10; at step 6 (node 12, its end) nothing is
// left and the UAV flies straight and level.
TEST(Mpc, FallbackPastTheLastPlansHorizonIsStraightAndLevel) {
  const Scenario scenario = load("still_air.yaml", {"mpc.duration_s=16.0",
                                                    "mpc.inject_failures_at_steps=[1, 2, 3, 4, "
                                                    "5, 6, 7]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  ASSERT_EQ(result.plans.size(), 1u);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].fallback, Fallback::kPreviousPlan) << k;
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].flown_plan, 0) << k;
  }
  for (int k = 6; k <= 7; ++k) {
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].fallback, Fallback::kStraightLevel) << k;
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].flown_plan, -1) << k;
  }
  // Flown inputs over steps 1..5 are plan 0's at its own clock, all the way to its last node.
  const double T = scenario.horizon.segment_length_s;
  const MpcPlan& plan = result.plans[0];
  for (std::size_t r = 0; r < result.flown.t_s.size(); ++r) {
    const double t = result.flown.t_s[r];
    const auto row = static_cast<Eigen::Index>(r);
    const Input expected =
        t < 12.0 - kTimeTolerance_s ? held_input(plan.solution.inputs, T, t) : Input{};
    EXPECT_NEAR(result.flown.inputs(row, 0), expected.accel_mps2, 1e-12) << "t = " << t;
    EXPECT_NEAR(result.flown.inputs(row, 1), expected.bank_rad, 1e-12) << "t = " << t;
  }
}

TEST(Mpc, FailedWarmAttemptIsRetriedColdAndTheStepSolves) {
  const Scenario scenario = load("still_air.yaml");
  MpcOptions options;
  options.fail_warm_attempt_at_steps = {2};
  const MpcResult result = run_mpc(scenario, options);
  expect_flight_completed(scenario, result);
  const MpcStep& step = result.log[2];
  EXPECT_TRUE(step.warm_start);
  EXPECT_TRUE(step.retried);
  EXPECT_TRUE(step.solved);
  EXPECT_EQ(step.status, "Solve_Succeeded");
  EXPECT_EQ(step.attempts, 1);  // the injected warm failure makes no Ipopt call
  EXPECT_GT(step.iterations, 0);
  EXPECT_EQ(step.fallback, Fallback::kNone);
  EXPECT_NE(step.event.find("Injected_Warm_Failure"), std::string::npos) << step.event;
  EXPECT_NE(step.event.find("cold retry"), std::string::npos) << step.event;
  ASSERT_GE(step.flown_plan, 0);
  EXPECT_EQ(result.plans[static_cast<std::size_t>(step.flown_plan)].step, 2);
  EXPECT_EQ(result.summary.retries, 1);
  EXPECT_EQ(result.summary.failed_steps, 0);
  // Only step 2 was retried.
  for (const MpcStep& other : result.log) {
    if (other.step != 2) {
      EXPECT_FALSE(other.retried) << "step " << other.step;
    }
  }
}

}  // namespace
}  // namespace iceplan
