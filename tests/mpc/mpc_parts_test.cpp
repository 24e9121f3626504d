// The parts of the online planner's loop alone (src/mpc/): the plant and its record, what the
// planner is told (beliefs), and the fallback inputs of a step without a plan. The loop itself
// is flown end to end in mpc_test.cpp.
#include <gtest/gtest.h>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "mpc/beliefs.hpp"
#include "mpc/failure_policy.hpp"
#include "mpc/plant.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

constexpr int kSegments = 6;

// Two drifting uncertainty targets in wind, re-planned every 2 s over 5 s (the last period
// cut to 1 s), the targets heard every 1.5 s.
Scenario flight() {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, kSegments, 2);
  s.targets[0].drift_north_mps = 2.0;
  s.targets[0].drift_east_mps = -1.0;
  s.targets[1].drift_east_mps = 0.5;
  s.wind = {-5.0, 1.0};
  MpcSettings mpc;
  mpc.duration_s = 5.0;
  mpc.replan_every_s = 2.0;
  mpc.target_update_every_s = 1.5;
  s.mpc = mpc;
  return s;
}

Eigen::MatrixXd turning_inputs() {
  Eigen::MatrixXd inputs(kSegments + 1, 2);
  for (int j = 0; j <= kSegments; ++j) inputs.row(j) << 0.5 * j - 1.0, 0.1 * (j % 3);
  return inputs;
}

TEST(ReplanPeriods, WholePeriodsThenTheRestOfTheFlight) {
  const ReplanPeriods periods(flight());
  ASSERT_EQ(periods.count, 3);
  EXPECT_EQ(periods.start_s(2), 4.0);
  EXPECT_EQ(periods.length_s(0), 2.0);
  EXPECT_EQ(periods.length_s(2), 1.0);
}

TEST(Plant, RecordsEveryStepOfTheTrueWorldAndTheEndOnce) {
  const Scenario s = flight();
  const ReplanPeriods periods(s);
  Plant plant(s, periods);
  const Eigen::MatrixXd inputs = turning_inputs();
  for (int k = 0; k < periods.count; ++k) {
    plant.fly(inputs, periods.start_s(k), periods.length_s(k), k == periods.count - 1);
  }
  const Trajectory flown = plant.take_flown();
  ASSERT_EQ(flown.t_s.size(), 5u * kSimulationSubsteps + 1);  // 2 + 2 + 1 s, and the end
  EXPECT_NEAR(flown.t_s.back(), 5.0, kFlightTimeTolerance_s);
  // Each period flies the inputs from their node 0 from the plant's state, in the true world:
  // the first period is the one rollout's flight of the first two segments.
  const Trajectory first = simulate_inputs(true_model(s), start_state(s, 2), inputs.topRows(3),
                                           s.horizon.segment_length_s);
  EXPECT_EQ(flown.states.topRows(2 * kSimulationSubsteps), first.states.topRows(20));
  const Eigen::Index r = 2 * kSimulationSubsteps;  // t = 2 s: the second period's node 0
  EXPECT_EQ(flown.states.row(r), first.states.row(r));
  EXPECT_EQ(flown.inputs(r, 0), inputs(0, 0));
  EXPECT_EQ(flown.inputs(r, 1), inputs(0, 1));
  // The targets' columns are where they truly are at each row's time.
  const ContinuousModel truth = true_model(s);
  for (const Eigen::Index row : {Eigen::Index{0}, r, Eigen::Index{47}}) {
    const double t = flown.t_s[static_cast<std::size_t>(row)];
    EXPECT_EQ(flown.targets(row, 0), truth.targets[0].north_at(t));
    EXPECT_EQ(flown.targets(row, 3), truth.targets[1].east_at(t));
  }
}

TEST(Plant, OpenLoopFlightLeavesThePlantWhereItWas) {
  const Scenario s = flight();
  const Plant plant(s, ReplanPeriods(s));
  const Trajectory open = plant.fly_open_loop(turning_inputs(), 0.0, kSegments * 1.0);
  ASSERT_EQ(open.t_s.size(), kSegments * kSimulationSubsteps + 1u);
  EXPECT_NEAR(open.t_s.back(), kSegments * 1.0, kFlightTimeTolerance_s);
  EXPECT_EQ(plant.state(), start_state(s, 2));
}

TEST(Beliefs, ThePlannerHearsTheLastReportExtrapolatedOnlyIfItModelsTheDrift) {
  Scenario s = flight();
  const Plant plant(s, ReplanPeriods(s));
  const ContinuousModel truth = true_model(s);
  const double t = 4.0;      // the last report was at 3 s
  const double heard = 3.0;  // the targets are heard every 1.5 s
  {
    Beliefs stationary(s);
    const Scenario& told = stationary.at(t, plant);
    EXPECT_EQ(told.targets[0].north_m, truth.targets[0].north_at(heard));
    EXPECT_EQ(told.targets[0].east_m, truth.targets[0].east_at(heard));
  }
  s.planner.targets_constant_velocity = true;
  Beliefs predictive(s);
  const Scenario& told = predictive.at(t, plant);
  EXPECT_DOUBLE_EQ(told.targets[0].north_m, truth.targets[0].north_at(t));
  EXPECT_DOUBLE_EQ(told.targets[0].east_m, truth.targets[0].east_at(t));
  EXPECT_DOUBLE_EQ(told.targets[1].east_m, truth.targets[1].east_at(t));
  // And the plant's state, uncertainty included, is the start of the solve.
  const Eigen::VectorXd& x = plant.state();
  EXPECT_EQ(told.start.north_m, x[state::kNorth]);
  EXPECT_EQ(told.start.speed_mps, x[state::kSpeed]);
  EXPECT_EQ(told.targets[1].uncertainty.initial, x[state::uncertainty(1)]);
}

TEST(FallBack, TheRestOfTheLastGoodPlanZeroPastItsEnd) {
  MpcPlan plan;
  plan.start_time_s = 2.0;
  plan.solution.inputs = turning_inputs();
  const std::vector<MpcPlan> plans{plan};
  Eigen::MatrixXd sequence = Eigen::MatrixXd::Constant(kSegments + 1, 2, 9.0);
  MpcStep step;
  step.event = "solve failed (Maximum_CpuTime_Exceeded)";
  fall_back(plans, 0, 4, sequence, step);
  EXPECT_EQ(step.fallback, Fallback::kPreviousPlan);
  EXPECT_EQ(step.flown_plan, 0);
  EXPECT_EQ(sequence.topRows(3), plan.solution.inputs.bottomRows(3));
  EXPECT_TRUE(sequence.bottomRows(4).isZero(0.0));
  EXPECT_EQ(step.event,
            "solve failed (Maximum_CpuTime_Exceeded); flying the remaining inputs of the plan "
            "solved at t = 2 s");
}

TEST(FallBack, StraightAndLevelWithoutAPlanOrWithNoneOfItLeft) {
  MpcPlan plan;
  plan.solution.inputs = turning_inputs();
  const std::vector<MpcPlan> plans{plan};
  for (const auto& [last_good, elapsed] : {std::pair{-1, 0}, std::pair{0, kSegments}}) {
    Eigen::MatrixXd sequence = Eigen::MatrixXd::Constant(kSegments + 1, 2, 9.0);
    MpcStep step;
    fall_back(plans, last_good, elapsed, sequence, step);
    EXPECT_EQ(step.fallback, Fallback::kStraightLevel);
    EXPECT_EQ(step.flown_plan, -1);
    EXPECT_TRUE(sequence.isZero(0.0));
    EXPECT_EQ(step.event, "; no plan left: straight and level flight");
  }
}

}  // namespace
}  // namespace iceplan
