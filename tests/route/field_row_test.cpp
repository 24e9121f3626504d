// One field row end to end with each linear solver: loaded from scenarios/field/, routed, solved
// from the route start, re-simulated and scored on the field yardstick.
#include <gtest/gtest.h>

#include <string>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/solve.hpp"

namespace iceplan {
namespace {

class FieldRow : public ::testing::TestWithParam<LinearSolverKind> {};

TEST_P(FieldRow, FourBergsAreRoutedSolvedAndObserved) {
  Scenario s = load_scenario(std::string(ICEPLAN_SOURCE_DIR) +
                             "/scenarios/field/f02_four_bergs_1km_2min_t2.yaml");
  ASSERT_EQ(s.initial_guess, InitialGuessKind::kRoute);  // the default for two targets or more
  s.solver.linear_solver = GetParam();
  SolveOptions quiet;
  quiet.print_log = false;
  const Solution plan = solve(s, quiet);
  ASSERT_EQ(plan.summary.status, "Solve_Succeeded");
  ASSERT_TRUE(plan.route.has_value());
  EXPECT_EQ(plan.route->visits.size(), 4u);
  const PlanReport report = evaluate_plan(s, plan);
  // Every routed berg observed; the NLP no worse than the start that flew the route.
  EXPECT_EQ(report.observed, 4);
  ASSERT_TRUE(report.route_start_uncertainty_integral.has_value());
  EXPECT_LT(report.uncertainty_integral, *report.route_start_uncertainty_integral);
  // T = 2 s: Hermite-Simpson and RK4 agree to a few metres (the mesh issue tightens this).
  EXPECT_LT(report.rk4_max_position_deviation_m, 10.0);
}

INSTANTIATE_TEST_SUITE_P(BothLinearSolvers, FieldRow,
                         ::testing::Values(LinearSolverKind::kStructured, LinearSolverKind::kMumps),
                         [](const auto& row) { return std::string(to_string(row.param)); });

}  // namespace
}  // namespace iceplan
