// Routed targets observed (objective.observe_routed): the bound on a target's uncertainty at its
// window's end against a simulated pass, the visit rows' place in the layout, a required visit
// in a solve, and the loader's default.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "iceplan/dynamics.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "nlp/layout.hpp"
#include "nlp/target_windows.hpp"
#include "scenario/scenario_fixtures.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// U at the end of a straight pass at top speed, `offset_m` beside one target, over 60 s with the
// target passed at 30 s; and the bound for the window [0, 60 s].
struct Pass {
  double final_uncertainty;
  double bound;
};
Pass straight_pass(double offset_m) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 60, 1);
  s.targets[0].north_m = 0.0, s.targets[0].east_m = 0.0;
  s.targets[0].uncertainty = {0.0, 5.0, 0.05, 100.0, 100.0};
  const double speed = s.bounds.speed_max_mps;
  s.start = {-30.0 * speed, offset_m, speed, 0.0};
  const Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(61, 2);
  const Trajectory flight = simulate_inputs(planner_model(s), start_state(s, 1), inputs, 1.0);
  return {flight.states(flight.states.rows() - 1, state::kNumUav),
          observation_bound(s.targets[0].uncertainty, 0.0, 60.0, speed)};
}

// The bound is loose by the window's growth after the pass: a pass at 3/k in mid-window meets
// it too. It keeps the NLP from abandoning a routed target; the visit rows then bring a pass
// outside the footprint inside it.
TEST(ObservationBound, APassWithinTheFootprintMeetsItAndAFlightThatKeepsAwayDoesNot) {
  const Pass within = straight_pass(0.9 / 0.05);
  EXPECT_LE(within.final_uncertainty, within.bound);
  const Pass loose = straight_pass(3.0 / 0.05);
  EXPECT_LE(loose.final_uncertainty, loose.bound);
  const Pass away = straight_pass(10.0 / 0.05);
  EXPECT_GT(away.final_uncertainty, away.bound);
  // Without observation the window's growth alone: 100 + 100 * 60.
  EXPECT_LT(within.bound, 100.0 + 100.0 * 60.0);
  EXPECT_GT(within.bound, 100.0 * 60.0);
}

TEST(VisitRows, FollowTheRecoveryRowsAndJoinTheStageOfTheirNode) {
  const Layout layout(4, 1, 1, true, {}, {2, 4});
  ASSERT_EQ(layout.num_visits(), 2);
  EXPECT_EQ(layout.num_path_rows(), 2 * 4 * 1 + 4 + 2);
  EXPECT_EQ(layout.visit_row(0), layout.recovery_row(4) + 1);
  EXPECT_EQ(layout.visit_row(1), layout.num_constraints() - 1);
  EXPECT_EQ(layout.constraint_stage(layout.visit_row(0)), 2);
  EXPECT_EQ(layout.constraint_stage(layout.visit_row(1)), 4);
  EXPECT_THROW(Layout(4, 1, 0, false, {}, {0}), std::invalid_argument);
  EXPECT_THROW(Layout(4, 1, 0, false, {}, {5}), std::invalid_argument);
}

class RequiredVisit : public ::testing::TestWithParam<LinearSolverKind> {};

// A target 60 m beside the straight flight: a visit required at 10 s brings the plan's node at
// 10 s within the radius, with either linear solver.
TEST_P(RequiredVisit, BringsThePlanWithinItsRadiusAtItsNode) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 20, 1);
  s.solver.linear_solver = GetParam();
  s.targets[0].north_m = 120.0, s.targets[0].east_m = 60.0;
  SolveOptions options;
  options.print_log = false;
  const Solution free_plan = solve(s, options);
  ASSERT_TRUE(free_plan.summary.solved) << free_plan.summary.status;
  const auto distance_at = [&](const Solution& plan, int node) {
    return std::hypot(plan.states(node, state::kNorth) - 120.0,
                      plan.states(node, state::kEast) - 60.0);
  };
  ASSERT_GT(distance_at(free_plan, 10), 10.0);
  s.required_visits = {{0, 10.0, 5.0}};
  const Solution plan = solve(s, options);
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  EXPECT_LE(distance_at(plan, 10), 5.0 + 1e-6);
}

INSTANTIATE_TEST_SUITE_P(BothLinearSolvers, RequiredVisit,
                         ::testing::Values(LinearSolverKind::kStructured, LinearSolverKind::kMumps),
                         [](const ::testing::TestParamInfo<LinearSolverKind>& param_info) {
                           return std::string(param_info.param == LinearSolverKind::kStructured
                                                  ? "structured"
                                                  : "mumps");
                         });

// Field row F1's six bergs over 1.2 km in 3 minutes, through the whole offline pipeline (route
// start, windows, refinement): the flight observes every target the route visits, and flies less
// uncertainty than the route start alone.
TEST(ObserveRouted, TheFlightObservesEveryRoutedTarget) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 180, 0);
  s.start = {0.0, 0.0, 15.0, 0.8};
  const double bergs[6][2] = {{250, 180}, {620, -150}, {900, 420},
                              {480, 760}, {1150, 980}, {150, 1100}};
  for (int i = 0; i < 6; ++i) {
    s.targets.push_back(testing::make_target("b" + std::to_string(i), bergs[i][0], bergs[i][1]));
  }
  s.initial_guess = InitialGuessKind::kRoute;
  s.horizon.mesh = MeshKind::kRefined;
  s.solver.target_windows = true;
  s.objective.min_bank_share = kFieldMinBankShare;
  s.objective.observe_routed = true;
  SolveOptions options;
  options.print_log = false;
  const Solution plan = solve(s, options);
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  ASSERT_TRUE(plan.route.has_value());
  const PlanReport report = evaluate_plan(s, plan);
  EXPECT_EQ(report.observed, static_cast<int>(plan.route->visits.size()));
  ASSERT_TRUE(report.route_start_uncertainty_integral.has_value());
  EXPECT_LT(report.uncertainty_integral, *report.route_start_uncertainty_integral);
  EXPECT_LE(report.rk4_max_position_deviation_m, s.horizon.max_deviation_m);
}

// The loader's default goes with the route start, as the bank floor's.
TEST(ObserveRouted, TheLoaderDefaultFollowsTheInitialGuess) {
  std::string text = testing::kMinimal;
  const std::string first = "  - {name: berg-a, north_m: 100.0, east_m: 100.0}\n";
  text.replace(text.find(first), first.size(),
               first + "  - {name: berg-b, north_m: 300.0, east_m: -50.0}\n");
  EXPECT_TRUE(load_scenario_text(text, "two.yaml").objective.observe_routed);
  EXPECT_FALSE(load_scenario_text(text, "two.yaml", {parse_override("initial_guess=straight")})
                   .objective.observe_routed);
  EXPECT_FALSE(testing::load_minimal({}).objective.observe_routed);
  EXPECT_FALSE(
      load_scenario_text(text, "two.yaml", {parse_override("objective.observe_routed=false")})
          .objective.observe_routed);
}

}  // namespace
}  // namespace iceplan
