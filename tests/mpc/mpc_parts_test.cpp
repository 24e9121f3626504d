// The parts of the online planner's loop alone (src/mpc/): the plant and its record, what the
// planner is told (beliefs), and the fallback inputs of a step without a plan. The loop itself
// is flown end to end in mpc_test.cpp.
#include <gtest/gtest.h>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/team.hpp"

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
    plant.fly({inputs}, periods.start_s(k), periods.length_s(k), k == periods.count - 1);
  }
  const std::vector<Trajectory> flights = plant.take_flown();
  ASSERT_EQ(flights.size(), 1u);
  const Trajectory& flown = flights.front();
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
  const Trajectory open = plant.fly_open_loop({turning_inputs()}, 0.0, kSegments * 1.0).front();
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

// flight() flown by a team of three: each UAV in its own kinematics, the shared U along all.
Scenario team_flight() { return testing::with_team(flight(), 3, 20.0); }

TEST(Plant, ATeamFliesAsFlyTeamDoesInTheTrueWorldOnePeriodAfterAnother) {
  const Scenario s = team_flight();
  const ReplanPeriods periods(s);
  Plant plant(s, periods);
  ASSERT_EQ(plant.num_uavs(), 3);
  const std::vector<Eigen::MatrixXd> inputs = {turning_inputs(), -turning_inputs(),
                                               0.5 * turning_inputs()};
  plant.fly(inputs, 0.0, periods.length_s(0), false);
  // The first period is fly_team_from's flight of the same inputs from the starts.
  const std::vector<Trajectory> flown_so_far = Plant(s, periods).fly_open_loop(inputs, 0.0, 2.0);
  std::vector<Eigen::VectorXd> at_start;
  for (const TeamUav& uav : s.team) {
    Eigen::VectorXd x(4);
    x << uav.start.north_m, uav.start.east_m, uav.start.speed_mps, uav.start.heading_rad;
    at_start.push_back(x);
  }
  const Eigen::VectorXd u0 = start_state(s, 2).tail(2);
  std::vector<Eigen::MatrixXd> two_segments;
  for (const Eigen::MatrixXd& each : inputs) two_segments.push_back(each.topRows(3));
  const std::vector<Trajectory> expected =
      fly_team_from(true_model(s), at_start, u0, two_segments, Mesh::uniform(2, 1.0));
  for (int uav = 0; uav < 3; ++uav) {
    const auto u = static_cast<std::size_t>(uav);
    const Eigen::Index end = 2 * kSimulationSubsteps;
    EXPECT_TRUE(plant.state(uav).isApprox(expected[u].states.row(end).transpose(), 1e-12))
        << "UAV " << uav;
    EXPECT_TRUE(flown_so_far[u].states.isApprox(expected[u].states, 1e-12)) << "UAV " << uav;
  }
  // Every UAV's U is the team's.
  EXPECT_EQ(plant.state(0).tail(2), plant.state(2).tail(2));
  for (int k = 1; k < periods.count; ++k) {
    plant.fly(inputs, periods.start_s(k), periods.length_s(k), k == periods.count - 1);
  }
  const std::vector<Trajectory> flights = plant.take_flown();
  ASSERT_EQ(flights.size(), 3u);
  for (const Trajectory& flight : flights) {
    ASSERT_EQ(flight.t_s.size(), 5u * kSimulationSubsteps + 1);
    EXPECT_EQ(flight.states.rightCols(2), flights.front().states.rightCols(2));
  }
  EXPECT_NE(flights[0].states.col(0), flights[1].states.col(0));
}

TEST(Beliefs, EveryUavOfATeamStartsWhereThePlantHasIt) {
  const Scenario s = team_flight();
  const ReplanPeriods periods(s);
  Plant plant(s, periods);
  plant.fly({turning_inputs(), -turning_inputs(), turning_inputs()}, 0.0, 2.0, false);
  Beliefs beliefs(s);
  const Scenario& told = beliefs.at(2.0, plant);
  for (int uav = 0; uav < 3; ++uav) {
    const Eigen::VectorXd& x = plant.state(uav);
    EXPECT_EQ(told.team[static_cast<std::size_t>(uav)].start.north_m, x[state::kNorth]);
    EXPECT_EQ(told.team[static_cast<std::size_t>(uav)].start.heading_rad, x[state::kHeading]);
  }
  EXPECT_EQ(told.start.east_m, plant.state(0)[state::kEast]);
  EXPECT_EQ(told.targets[1].uncertainty.initial, plant.state(2)[state::uncertainty(1)]);
}

TEST(KeepsSeparation, TwoUavsFlyingApartDoButTwoTurningIntoEachOtherDoNot) {
  Scenario s = testing::with_team(flight(), 2, 30.0);
  s.team[0].start = {0.0, 0.0, 15.0, 0.0};   // north
  s.team[1].start = {0.0, 40.0, 15.0, 0.0};  // north, 40 m east of it
  const Eigen::MatrixXd straight = Eigen::MatrixXd::Zero(kSegments + 1, 2);
  EXPECT_TRUE(keeps_separation(s, {straight, straight}));
  Eigen::MatrixXd right = straight, left = straight;
  right.col(input::kBank).setConstant(0.5);  // towards the other
  left.col(input::kBank).setConstant(-0.5);
  EXPECT_FALSE(keeps_separation(s, {right, left}));
  EXPECT_TRUE(keeps_separation(s, {left, right}));  // away from each other
  s.separation_m = 0.0;
  EXPECT_TRUE(keeps_separation(s, {right, left}));  // nothing to keep
}

TEST(FallBack, TheRestOfTheLastGoodPlanZeroPastItsEnd) {
  MpcPlan plan;
  plan.start_time_s = 2.0;
  plan.solution.inputs = turning_inputs();
  const std::vector<MpcPlan> plans{plan};
  Eigen::MatrixXd sequence = Eigen::MatrixXd::Constant(kSegments + 1, 2, 9.0);
  std::string event = "solve failed (Maximum_CpuTime_Exceeded)";
  const MpcUavStep flew = fall_back(plans, 0, 6.0, 1.0, 0, sequence, event);  // 4 nodes on
  EXPECT_EQ(flew.fallback, Fallback::kPreviousPlan);
  EXPECT_EQ(flew.flown_plan, 0);
  EXPECT_EQ(sequence.topRows(3), plan.solution.inputs.bottomRows(3));
  EXPECT_TRUE(sequence.bottomRows(4).isZero(0.0));
  EXPECT_EQ(event,
            "solve failed (Maximum_CpuTime_Exceeded); flying the remaining inputs of the plan "
            "solved at t = 2 s");
}

TEST(FallBack, ATeamsUavFliesItsOwnPartAndSaysWho) {
  MpcPlan plan;
  plan.start_time_s = 2.0;
  plan.solution.inputs = turning_inputs();
  plan.solution.team.resize(2);
  plan.solution.team[0].inputs = turning_inputs();
  plan.solution.team[1].inputs = -2.0 * turning_inputs();
  const std::vector<MpcPlan> plans{plan};
  Eigen::MatrixXd sequence = Eigen::MatrixXd::Constant(kSegments + 1, 2, 9.0);
  std::string event = "failure injected";
  const MpcUavStep flew = fall_back(plans, 0, 3.0, 1.0, 1, sequence, event, "bravo");
  EXPECT_EQ(flew.fallback, Fallback::kPreviousPlan);
  EXPECT_EQ(sequence.topRows(kSegments), plan.solution.team[1].inputs.bottomRows(kSegments));
  EXPECT_EQ(event,
            "failure injected; bravo: flying the remaining inputs of the plan solved at t = 2 s");
}

TEST(FallBack, StraightAndLevelWithoutAPlanOrWithNoneOfItLeft) {
  MpcPlan plan;
  plan.solution.inputs = turning_inputs();
  const std::vector<MpcPlan> plans{plan};
  for (const int held : {-1, 0}) {  // no plan, or all of it flown by t = S T
    Eigen::MatrixXd sequence = Eigen::MatrixXd::Constant(kSegments + 1, 2, 9.0);
    std::string event;
    const MpcUavStep flew = fall_back(plans, held, kSegments * 1.0, 1.0, 0, sequence, event);
    EXPECT_EQ(flew.fallback, Fallback::kStraightLevel);
    EXPECT_EQ(flew.flown_plan, -1);
    EXPECT_TRUE(sequence.isZero(0.0));
    EXPECT_EQ(event, "; no plan left: straight and level flight");
  }
}

}  // namespace
}  // namespace iceplan
