// iceplan mpc with a team (uavs:): every UAV re-planned together from its measured state, the
// separation kept along the flights, and fallbacks per UAV: a team solve that fails leaves each
// UAV on its own part of the previous plan; a UAV that misses a plan flies its previous one.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "iceplan/mpc.hpp"
#include "iceplan/team.hpp"
#include "mpc/mpc_fixtures.hpp"

namespace iceplan {
namespace {

using testing::expect_flight_completed;
using testing::held_input;
using testing::load;
using testing::row_at;

constexpr double kT = 1.0;  // horizon.segment_length_s of two_uavs.yaml

// What UAV `uav` flew over the period starting at t_s is `inputs` (node 0 at start_s).
void expect_flew(const Trajectory& flown, double t_s, const Eigen::MatrixXd& inputs,
                 double start_s) {
  for (const double tau : {0.0, 0.5, 1.3}) {
    const Eigen::Index row = row_at(flown, t_s + tau);
    const Input u = held_input(inputs, kT, t_s + tau - start_s);
    EXPECT_NEAR(flown.inputs(row, input::kAccel), u.accel_mps2, 1e-12) << "t = " << t_s + tau;
    EXPECT_NEAR(flown.inputs(row, input::kBank), u.bank_rad, 1e-12) << "t = " << t_s + tau;
  }
}

TEST(TeamMpc, EveryUavIsReplannedFromItsMeasuredStateAndTheSeparationHolds) {
  const Scenario s = load("two_uavs.yaml");
  const MpcResult result = run_mpc(s);
  expect_flight_completed(s, result);
  ASSERT_EQ(result.team.size(), 2u);
  ASSERT_TRUE(result.team_report);
  ASSERT_EQ(result.plans.size(), result.log.size());
  for (const MpcStep& step : result.log) {
    EXPECT_TRUE(step.solved) << "step " << step.step << ": " << step.status;
    ASSERT_EQ(step.uavs.size(), 2u);
    for (const MpcUavStep& uav : step.uavs) EXPECT_EQ(uav.fallback, Fallback::kNone);
  }
  for (const MpcPlan& plan : result.plans) {
    ASSERT_EQ(plan.solution.team.size(), 2u);
    for (std::size_t uav = 0; uav < 2; ++uav) {
      // Node 0 of each plan is the UAV's measured state then, and the team's U there.
      const Trajectory& flown = result.team[uav].flown;
      const Eigen::Index row = row_at(flown, plan.start_time_s);
      const Eigen::MatrixXd& planned = plan.solution.team[uav].states;
      for (int i = 0; i < planned.cols(); ++i) {
        EXPECT_NEAR(planned(0, i), flown.states(row, i), 1e-9 * (1.0 + std::abs(planned(0, i))))
            << "UAV " << uav << ", column " << i << ", t = " << plan.start_time_s;
      }
      expect_flew(flown, plan.start_time_s, plan.solution.team[uav].inputs, plan.start_time_s);
    }
  }
  // The U columns are the team's: the same along both flights.
  EXPECT_EQ(result.team[0].flown.states.rightCols(4), result.team[1].flown.states.rightCols(4));
  const TeamReport& team = *result.team_report;
  EXPECT_FALSE(team.separation_violated);
  EXPECT_GE(team.min_separation_m, s.separation_m - kSeparationTolerance_m);
  EXPECT_EQ(team.targets.size(), 4u);
  // Each UAV's view is a one-UAV flight of its own.
  const MpcResult bravo = uav_result(s, result, 1);
  EXPECT_EQ(bravo.flown.states, result.team[1].flown.states);
  EXPECT_EQ(bravo.plans.front().solution.inputs, result.plans.front().solution.team[1].inputs);
  EXPECT_TRUE(bravo.plans.front().solution.team.empty());
  EXPECT_EQ(bravo.summary.steps, result.summary.steps);
}

TEST(TeamMpc, AFailedTeamSolveLeavesEachUavOnItsOwnPartOfThePreviousPlan) {
  const Scenario s = load("two_uavs.yaml", {"mpc.inject_failures_at_steps=[3]"});
  const MpcResult result = run_mpc(s);
  expect_flight_completed(s, result);
  const MpcStep& failed = result.log[3];
  EXPECT_FALSE(failed.solved);
  EXPECT_EQ(failed.fallback, Fallback::kPreviousPlan);
  ASSERT_EQ(failed.uavs.size(), 2u);
  const MpcPlan& previous = result.plans[static_cast<std::size_t>(result.log[2].flown_plan)];
  for (std::size_t uav = 0; uav < 2; ++uav) {
    EXPECT_EQ(failed.uavs[uav].fallback, Fallback::kPreviousPlan);
    EXPECT_EQ(failed.uavs[uav].flown_plan, result.log[2].flown_plan);
    expect_flew(result.team[uav].flown, failed.t_s, previous.solution.team[uav].inputs,
                previous.start_time_s);
  }
  EXPECT_NE(previous.solution.team[0].inputs, previous.solution.team[1].inputs);
  EXPECT_NE(failed.event.find("alpha: flying the remaining inputs of the plan solved at t = 4 s"),
            std::string::npos)
      << failed.event;
  EXPECT_NE(failed.event.find("bravo: flying the remaining inputs"), std::string::npos)
      << failed.event;
  for (int uav = 0; uav < 2; ++uav) {
    EXPECT_EQ(uav_result(s, result, uav).summary.fallbacks_previous_plan, 1);
  }
  EXPECT_FALSE(result.team_report->separation_violated);
}

TEST(TeamMpc, AUavThatMissesAPlanFliesItsPreviousOneAndTheOtherTheNewOneIfApart) {
  const Scenario s = load("two_uavs.yaml", {"mpc.inject_uav_failures_at_steps={bravo: [3]}"});
  const MpcResult result = run_mpc(s);
  expect_flight_completed(s, result);
  const MpcStep& step = result.log[3];
  EXPECT_TRUE(step.solved);  // the team's solve worked; its plan did not reach bravo
  ASSERT_EQ(step.uavs.size(), 2u);
  const int previous = result.log[2].flown_plan;
  EXPECT_TRUE(step.uavs[1].plan_lost);
  EXPECT_EQ(step.uavs[1].fallback, Fallback::kPreviousPlan);
  EXPECT_EQ(step.uavs[1].flown_plan, previous);
  EXPECT_FALSE(step.uavs[0].plan_lost);
  const MpcPlan& old_plan = result.plans[static_cast<std::size_t>(previous)];
  expect_flew(result.team[1].flown, step.t_s, old_plan.solution.team[1].inputs,
              old_plan.start_time_s);
  EXPECT_NE(step.event.find("bravo missed the plan (injected)"), std::string::npos) << step.event;
  if (step.uavs[0].fallback == Fallback::kNone) {
    // alpha flew the new plan beside bravo's old one: together they keep the separation.
    const MpcPlan& new_plan = result.plans[static_cast<std::size_t>(step.flown_plan)];
    EXPECT_EQ(new_plan.step, 3);
    expect_flew(result.team[0].flown, step.t_s, new_plan.solution.team[0].inputs, step.t_s);
  } else {
    EXPECT_EQ(step.uavs[0].flown_plan, previous);
    EXPECT_NE(step.event.find("would break the separation"), std::string::npos) << step.event;
  }
  EXPECT_EQ(step.fallback, Fallback::kPreviousPlan);  // the team's: its worst UAV's
  // The next step reaches both again, hot-started from the newest plan.
  EXPECT_EQ(result.log[4].uavs[1].fallback, Fallback::kNone);
  EXPECT_TRUE(result.log[4].warm_start);
  EXPECT_EQ(uav_result(s, result, 1).summary.fallbacks_previous_plan, 1);
  EXPECT_EQ(uav_result(s, result, 0).log[3].fallback, step.uavs[0].fallback);
  EXPECT_FALSE(result.team_report->separation_violated);
}

}  // namespace
}  // namespace iceplan
