// Zones and the recovery at the vessel: their rows in the Layout, the scenario loader's checks,
// and solved plans: around a keep-out circle (every node and midpoint clear, the flown path's
// clearance reported), ending at a moving vessel, infeasibility reported, not crashed, and the
// online planner recovering at the vessel. Their derivatives are in nlp_test (finite
// differences) and derivative_checker_test (Ipopt's checker), which carry zones too.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "iceplan/mpc.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solve.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/layout.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

TEST(ZoneLayout, PathRowsFollowTheDefectsAndJoinTheStageOfTheirLastNode) {
  const int S = 3, K = 1, Z = 2;
  const Layout layout(S, K, Z, true);
  EXPECT_EQ(layout.num_defects(), S * (4 + K));
  EXPECT_EQ(layout.num_path_rows(), 2 * S * Z + S);
  EXPECT_EQ(layout.num_constraints(), layout.num_defects() + layout.num_path_rows());
  std::set<int> rows;
  for (int z = 0; z < Z; ++z) {
    for (int j = 1; j <= S; ++j) {
      EXPECT_EQ(layout.constraint_stage(layout.zone_node_row(j, z)), j);
      rows.insert(layout.zone_node_row(j, z));
    }
    for (int s = 0; s < S; ++s) {
      EXPECT_EQ(layout.constraint_stage(layout.zone_midpoint_row(s, z)), s + 1);
      rows.insert(layout.zone_midpoint_row(s, z));
    }
  }
  for (int j = 1; j <= S; ++j) {
    EXPECT_EQ(layout.constraint_stage(layout.recovery_row(j)), j);
    rows.insert(layout.recovery_row(j));
  }
  // Every path row once, right after the defects.
  ASSERT_EQ(static_cast<int>(rows.size()), layout.num_path_rows());
  EXPECT_EQ(*rows.begin(), layout.num_defects());
  EXPECT_EQ(*rows.rbegin(), layout.num_constraints() - 1);
  for (int row : rows) EXPECT_FALSE(layout.is_defect_row(row));
  EXPECT_TRUE(layout.is_defect_row(layout.num_defects() - 1));
}

// Row B9 (one target ahead to the north-east) with a keep-out circle on the straight line to
// it. The margin covers the chords between collocation points (see ClearanceIsMeasured...).
Scenario b9_with_a_ship_in_the_way(double margin_m = 2.0) {
  Scenario s = testing::row_b9();
  s.start.heading_rad = std::atan2(100.0, 100.0);
  Zone ship;
  ship.name = "ship";
  ship.kind = ZoneKind::kKeepOut;
  ship.north_m = 50.0, ship.east_m = 50.0, ship.radius_m = 25.0, ship.margin_m = margin_m;
  s.zones = {ship};
  return s;
}

SolveOptions quiet() {
  SolveOptions options;
  options.print_log = false;
  return options;
}

Solution solve_with(Scenario s, LinearSolverKind linear_solver) {
  s.solver.linear_solver = linear_solver;
  return solve(s, quiet());
}

// The NLP's own rows at the plan: every zone row (nodes and midpoints) on the allowed side.
void expect_every_path_row_feasible(const Scenario& s, const Solution& plan) {
  const CollocationNlp nlp(s);
  const Layout& layout = nlp.layout();
  Eigen::VectorXd g(layout.num_constraints()), lower, upper;
  ASSERT_TRUE(nlp.constraints(plan.z.data(), g.data()));
  nlp.constraint_bounds(lower, upper);
  for (int row = layout.num_defects(); row < layout.num_constraints(); ++row) {
    EXPECT_GE(g[row], lower[row] - 1e-6) << "path row " << row;
    EXPECT_LE(g[row], upper[row] + 1e-6) << "path row " << row;
  }
}

class ZonePlan : public ::testing::TestWithParam<LinearSolverKind> {};

TEST_P(ZonePlan, GoesAroundAKeepOutCircleThatTheFreePlanCrosses) {
  const Scenario free = testing::row_b9();
  Scenario blocked = b9_with_a_ship_in_the_way();
  const Zone& ship = blocked.zones[0];
  blocked.start.heading_rad = free.start.heading_rad;  // the thesis row's start, as `free`

  const Solution without = solve_with(free, GetParam());
  ASSERT_TRUE(without.summary.solved) << without.summary.status;
  double closest_without = 1e9;
  for (int j = 0; j < without.num_nodes(); ++j) {
    closest_without = std::min(
        closest_without,
        ship.clearance_m(without.states(j, state::kNorth), without.states(j, state::kEast), 0.0));
  }
  EXPECT_LT(closest_without, -5.0) << "the free plan should cross the ship's circle";

  const Solution with = solve_with(blocked, GetParam());
  ASSERT_TRUE(with.summary.solved) << with.summary.status;
  EXPECT_LT(with.summary.max_constraint_violation, 1e-6);
  expect_every_path_row_feasible(blocked, with);

  const PlanReport report = evaluate_plan(blocked, with);
  ASSERT_EQ(report.zones.size(), 1u);
  EXPECT_EQ(report.zones[0].name, "ship");
  EXPECT_FALSE(report.zones[0].violated);
  EXPECT_GT(report.zones[0].min_clearance_m, 0.0);                  // the margin absorbs the chords
  EXPECT_LT(report.zones[0].min_clearance_m, ship.margin_m + 0.5);  // and the circle binds
  EXPECT_NEAR(report.zones[0].planned_min_clearance_m, 0.0, 0.5);
  EXPECT_LT(report.rk4_max_position_deviation_m, 1.0);
}

INSTANTIATE_TEST_SUITE_P(BothLinearSolvers, ZonePlan,
                         ::testing::Values(LinearSolverKind::kStructured, LinearSolverKind::kMumps),
                         [](const ::testing::TestParamInfo<LinearSolverKind>& param_info) {
                           return std::string(to_string(param_info.param));
                         });

TEST(ZoneClearance, IsMeasuredAlongTheFlownPathAndAChordThatClipsTheCircleIsReported) {
  // Without a margin the nodes and midpoints keep out exactly, and the path between them may
  // cut the circle's edge: the re-simulation must say so, by how much and when.
  const Scenario s = b9_with_a_ship_in_the_way(0.0);
  const Solution plan = solve(s, quiet());
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  const PlanReport report = evaluate_plan(s, plan);
  const ZoneReport& ship = report.zones[0];
  double sampled_min = 1e9;
  for (Eigen::Index k = 0; k < report.simulation.states.rows(); ++k) {
    sampled_min = std::min(
        sampled_min, s.zones[0].clearance_m(report.simulation.states(k, state::kNorth),
                                            report.simulation.states(k, state::kEast),
                                            report.simulation.t_s[static_cast<std::size_t>(k)]));
  }
  EXPECT_DOUBLE_EQ(ship.min_clearance_m, sampled_min);
  EXPECT_EQ(ship.violated, ship.min_clearance_m < -kZoneViolationTolerance_m);
  EXPECT_GT(ship.min_clearance_m, -1.0);  // a clipped chord, not a path through the circle
  EXPECT_GE(ship.min_clearance_t_s, 0.0);
  EXPECT_LE(ship.min_clearance_t_s, plan.time_s(plan.num_segments));
}

TEST(Recovery, TheLastNodeEndsWithinTheRadiusOfTheMovingVessel) {
  Scenario s = testing::row_b9();
  s.vessel = Vessel{-40.0, 60.0, 3.0, 0.5};
  s.recovery = Recovery{};
  s.recovery->radius_m = 20.0;
  const Solution plan = solve(s, quiet());
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  const double end_s = plan.time_s(plan.num_segments);
  const double last_north = plan.states(plan.num_segments, state::kNorth);
  const double last_east = plan.states(plan.num_segments, state::kEast);
  const double distance =
      std::hypot(last_north - s.vessel->north_at(end_s), last_east - s.vessel->east_at(end_s));
  EXPECT_LE(distance, 20.0 + 1e-6);
  const PlanReport report = evaluate_plan(s, plan);
  ASSERT_TRUE(report.final_vessel_distance_m.has_value());
  EXPECT_LE(*report.final_vessel_distance_m, 20.0 + kRecoveryTolerance_m);
}

// The last node's heading is bounded to the approach heading's tolerance, on the branch of the
// start's own last heading: both linear solvers end there, and so does the flown path.
TEST(Recovery, TheLastNodeLinesUpWithTheApproachHeading) {
  for (const LinearSolverKind solver : {LinearSolverKind::kStructured, LinearSolverKind::kMumps}) {
    Scenario s = testing::row_b9();
    s.solver.linear_solver = solver;
    s.vessel = Vessel{-40.0, 60.0, 3.0, 0.5};
    s.recovery = Recovery{};
    s.recovery->radius_m = 20.0;
    s.recovery->heading_rad = -2.0;
    s.recovery->heading_tolerance_rad = 0.1;
    const Solution plan = solve(s, quiet());
    ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
    const double last = plan.states(plan.num_segments, state::kHeading);
    EXPECT_LE(std::abs(std::remainder(last + 2.0, 2.0 * M_PI)), 0.1 + 1e-6);
    const PlanReport report = evaluate_plan(s, plan);
    ASSERT_TRUE(report.final_heading_error_rad.has_value());
    EXPECT_LE(*report.final_heading_error_rad, 0.1 + kApproachHeadingSlack_rad);
    ASSERT_TRUE(report.final_vessel_distance_m.has_value());
    EXPECT_LE(*report.final_vessel_distance_m, 20.0 + kRecoveryTolerance_m);
  }
}

TEST(Recovery, AVesselOutOfReachIsReportedAsInfeasibleNotCrashed) {
  Scenario s = testing::row_b9();
  // 30 s at most 26.8 m/s is 804 m: a vessel 5 km away cannot be reached.
  s.vessel = Vessel{5000.0, 0.0, 0.0, 0.0};
  s.recovery = Recovery{};
  s.recovery->radius_m = 20.0;
  s.solver.max_iter = 300;
  Solution plan;
  ASSERT_NO_THROW(plan = solve(s, quiet()));
  EXPECT_FALSE(plan.summary.solved) << plan.summary.status;
  EXPECT_GT(plan.summary.max_constraint_violation, 1.0);
  const PlanReport report = evaluate_plan(s, plan);
  ASSERT_TRUE(report.final_vessel_distance_m.has_value());
  EXPECT_GT(*report.final_vessel_distance_m, 4000.0);
}

TEST(ZoneOnline, ThePlannerEndsTheFlightWithinTheRecoveryRadiusOfTheMovingVessel) {
  Scenario s = testing::row_b9();
  s.horizon.segments = 20;
  s.vessel = Vessel{-30.0, 40.0, 2.0, 0.3};
  s.recovery = Recovery{};
  s.recovery->radius_m = 25.0;
  s.zones = {testing::radio_range(*s.vessel, 300.0, 10.0)};
  MpcSettings mpc;
  mpc.duration_s = 20.0;  // one horizon: the last re-plan ends at the flight's end
  mpc.replan_every_s = 2.0;
  mpc.max_cpu_time_s = 5.0;  // a loaded test machine must not turn a plan into a fallback
  s.mpc = mpc;
  const MpcResult result = run_mpc(s);
  EXPECT_EQ(result.summary.failed_steps, 0);
  ASSERT_TRUE(result.summary.final_vessel_distance_m.has_value());
  EXPECT_LE(*result.summary.final_vessel_distance_m, 25.0 + kRecoveryTolerance_m);
  ASSERT_EQ(result.summary.zones.size(), 1u);
  EXPECT_FALSE(result.summary.zones[0].violated);
}

}  // namespace
}  // namespace iceplan
