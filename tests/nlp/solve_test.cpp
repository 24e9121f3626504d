// End-to-end solves of docs/formulation.md rows B2 and B9, compared on scalars (status,
// violation, RK4 deviation, geometry), not trajectories byte for byte.
#include <gtest/gtest.h>

#include <cmath>

#include "iceplan/dynamics.hpp"
#include "iceplan/report.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

SolveOptions quiet() {
  SolveOptions o;
  o.print_log = false;
  return o;
}

void expect_verified_plan(const Scenario& s, const Solution& solution) {
  EXPECT_EQ(solution.summary.status, "Solve_Succeeded");
  EXPECT_EQ(solution.summary.status_message, "Optimal Solution Found");
  EXPECT_TRUE(solution.summary.solved);
  EXPECT_GT(solution.summary.iterations, 0);
  EXPECT_LT(solution.summary.max_constraint_violation, 1e-6);
  const PlanReport report = evaluate_plan(s, solution);
  EXPECT_LT(report.rk4_max_position_deviation_m, 5.0);
  // Node 0 is the start state; every node respects the bounds.
  EXPECT_DOUBLE_EQ(solution.states(0, 0), s.start.north_m);
  EXPECT_DOUBLE_EQ(solution.states(0, 2), s.start.speed_mps);
  for (int j = 0; j < solution.num_nodes(); ++j) {
    EXPECT_GE(solution.states(j, 2), s.bounds.speed_min_mps - 1e-8);
    EXPECT_LE(solution.states(j, 2), s.bounds.speed_max_mps + 1e-8);
    EXPECT_LE(std::abs(solution.inputs(j, 0)), s.bounds.accel_max_mps2 + 1e-8);
    EXPECT_LE(std::abs(solution.inputs(j, 1)), s.bounds.bank_max_rad + 1e-8);
  }
}

TEST(Solve, RowB2QuadraticOneTargetIsOptimalAndFlyable) {
  const Scenario s = testing::row_b2();
  const Solution solution = solve(s, quiet());
  expect_verified_plan(s, solution);
  EXPECT_EQ(solution.summary.num_variables, 31 * 6);
  EXPECT_EQ(solution.summary.num_constraints, 30 * 4);
  // The plan reaches the target: from 141 m away at the start to within 10 m.
  const PlanReport report = evaluate_plan(s, solution);
  EXPECT_LT(report.targets[0].min_distance_m, 10.0);
}

TEST(Solve, RowB9UncertaintyOneTargetIsOptimalAndFlyable) {
  const Scenario s = testing::row_b9();
  const Solution solution = solve(s, quiet());
  expect_verified_plan(s, solution);
  EXPECT_EQ(solution.summary.num_variables, 31 * 7);
  EXPECT_EQ(solution.states.cols(), 5);
  // Flying over the target drives its uncertainty down from 100 at some node.
  EXPECT_LT(solution.states.col(4).minCoeff(), 100.0);
  const PlanReport report = evaluate_plan(s, solution);
  EXPECT_LT(report.targets[0].min_distance_m, 10.0);
}

TEST(Solve, MaxIterExhaustedIsReportedNotThrown) {
  Scenario s = testing::row_b2();
  s.solver.max_iter = 2;
  const Solution solution = solve(s, quiet());
  EXPECT_EQ(solution.summary.status, "Maximum_Iterations_Exceeded");
  EXPECT_FALSE(solution.summary.solved);
  EXPECT_EQ(solution.summary.iterations, 2);
  EXPECT_EQ(solution.states.rows(), 31);
}

TEST(Solve, PlannerReusesItsNlpAcrossSolves) {
  const Scenario s = testing::row_b9();
  Planner planner(s, quiet());
  const Solution first = planner.solve(s);
  Scenario moved = s;
  moved.start.north_m = 20.0;
  const Solution second = planner.solve(moved);
  EXPECT_TRUE(first.summary.solved);
  EXPECT_TRUE(second.summary.solved);
  EXPECT_DOUBLE_EQ(second.states(0, 0), 20.0);
}

}  // namespace
}  // namespace iceplan

namespace iceplan {
namespace {

// Issue 6: with the wind in the planner's model, the plant flying in that same wind follows
// the plan; planning without it, the same wind pushes the plant far off.
TEST(Solve, PlanWithKnownWindIsFlownFaithfullyInThatWind) {
  Scenario s = testing::row_b9();
  s.wind = {-5.0, 0.0};  // from the north, as the thesis's 4.10.7
  s.planner.wind_known = true;
  const Solution plan = solve(s, quiet());
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  auto deviation_in_true_wind = [&](const Solution& p) {
    const ContinuousModel truth = true_model(s);
    const Trajectory flown = simulate_inputs(truth, start_state(s, 1), p.inputs, p.mesh);
    return max_position_deviation(flown, p);
  };
  EXPECT_LT(deviation_in_true_wind(plan), 5.0);

  Scenario unaware = s;
  unaware.planner.wind_known = false;
  const Solution naive = solve(unaware, quiet());
  ASSERT_TRUE(naive.summary.solved);
  EXPECT_GT(deviation_in_true_wind(naive), 50.0);  // 5 m/s for 30 s, minus what turns cancel
}

}  // namespace
}  // namespace iceplan
