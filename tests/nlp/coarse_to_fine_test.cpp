// solver.coarse_to_fine: the coarse grid, the interpolated start, and the two-stage solve of
// rows B2 and B9.
#include "nlp/coarse_to_fine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "iceplan/dynamics.hpp"
#include "iceplan/report.hpp"
#include "iceplan/solve.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/plan_interpolation.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

const SolveOptions kQuiet = [] {
  SolveOptions options;
  options.print_log = false;  // no Ipopt log in the test output
  return options;
}();

Scenario thesis_row(const std::string& stem) {
  return load_scenario(std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/" + stem + ".yaml");
}

TEST(CoarseScenario, HalvesTheSegmentsOverTheSameHorizon) {
  Scenario s = testing::row_b9();
  Scenario coarse = coarse_scenario(s);
  EXPECT_EQ(coarse.horizon.segments, 15);
  EXPECT_EQ(coarse.horizon.segment_length_s, 2.0);
  s.horizon.segments = 31;
  s.horizon.segment_length_s = 0.5;
  coarse = coarse_scenario(s);
  EXPECT_EQ(coarse.horizon.segments, 16);
  EXPECT_DOUBLE_EQ(coarse.horizon.segments * coarse.horizon.segment_length_s, 15.5);
}

// A solved coarse plan of B9 and its interpolation to the fine grid.
struct Interpolated {
  Scenario fine = testing::row_b9();
  Scenario coarse = coarse_scenario(fine);
  Solution coarse_plan = solve(coarse, kQuiet);
  Layout layout{fine.horizon.segments, fine.num_modelled_targets()};
  Eigen::VectorXd z = interpolate_plan(coarse, coarse_plan, fine, layout);
};

TEST(InterpolatePlan, CoarseNodesAreCopiedExactly) {
  const Interpolated p;
  ASSERT_TRUE(p.coarse_plan.summary.solved);
  for (int k = 0; k <= p.coarse.horizon.segments; ++k) {
    for (int i = 0; i < p.layout.num_states(); ++i) {
      EXPECT_EQ(p.z[p.layout.state(2 * k, i)], p.coarse_plan.states(k, i)) << k << " " << i;
    }
    for (int i = 0; i < Layout::kNumInputs; ++i) {
      EXPECT_EQ(p.z[p.layout.input(2 * k, i)], p.coarse_plan.inputs(k, i));
    }
  }
}

TEST(InterpolatePlan, OddNodesAreTheHermiteMidpointsAndTheInputsMean) {
  const Interpolated p;
  const ContinuousModel model = planner_model(p.coarse);
  const double Tc = p.coarse.horizon.segment_length_s;
  for (int k = 0; k < p.coarse.horizon.segments; ++k) {
    const Eigen::VectorXd x0 = p.coarse_plan.states.row(k).transpose();
    const Eigen::VectorXd x1 = p.coarse_plan.states.row(k + 1).transpose();
    const Input u0{p.coarse_plan.inputs(k, 0), p.coarse_plan.inputs(k, 1)};
    const Input u1{p.coarse_plan.inputs(k + 1, 0), p.coarse_plan.inputs(k + 1, 1)};
    // Hermite-Simpson's midpoint state (docs/formulation.md).
    const Eigen::VectorXd mid =
        0.5 * (x0 + x1) +
        Tc / 8.0 * (rates(model, k * Tc, x0, u0) - rates(model, (k + 1) * Tc, x1, u1));
    for (int i = 0; i < p.layout.num_states(); ++i) {
      EXPECT_NEAR(p.z[p.layout.state(2 * k + 1, i)], mid[i], 1e-9 * (1 + std::abs(mid[i])));
    }
    EXPECT_DOUBLE_EQ(p.z[p.layout.input(2 * k + 1, Layout::kAccel)],
                     0.5 * (u0.accel_mps2 + u1.accel_mps2));
  }
}

TEST(CoarseToFine, FineSolveStartsAtTheInterpolatedPoint) {
  const Interpolated p;
  Planner planner(p.fine, kQuiet);
  WarmStart start;
  start.z = p.z;
  // No iteration: the returned point is Ipopt's first iterate, the start pushed into the bounds.
  const Solution first = planner.solve(p.fine, &start, {{"max_iter", 0}});
  ASSERT_EQ(first.summary.iterations, 0);
  CollocationNlp nlp(p.fine);
  for (int k = 0; k < p.z.size(); ++k) {
    const double lower = nlp.lower_bounds()[k], upper = nlp.upper_bounds()[k];
    if (lower == upper) continue;  // node 0, fixed: not a variable of Ipopt's
    if (lower < -1e19 && upper > 1e19) {
      EXPECT_EQ(first.z[k], p.z[k]) << "z[" << k << "]";
      continue;
    }
    // A bounded entry Ipopt moves inside its bounds by bound_push = bound_frac = 1e-2 (and the
    // bounds relaxed by bound_relax_factor = 1e-8).
    const double push_lower =
        std::min(1e-2 * std::max(1.0, std::abs(lower)), 1e-2 * (upper - lower));
    const double push_upper =
        std::min(1e-2 * std::max(1.0, std::abs(upper)), 1e-2 * (upper - lower));
    const double expected = std::clamp(p.z[k], lower + push_lower, upper - push_upper);
    EXPECT_NEAR(first.z[k], expected, 1e-6) << "z[" << k << "]";
  }
}

void expect_coarse_to_fine_solves(const std::string& stem) {
  Scenario s = thesis_row(stem);
  s.solver.coarse_to_fine = true;
  const Solution solution = solve(s, kQuiet);
  const SolveSummary& summary = solution.summary;
  EXPECT_EQ(summary.status, "Solve_Succeeded");
  EXPECT_LT(summary.max_constraint_violation, 1e-6);
  ASSERT_TRUE(summary.coarse_solve.has_value());
  const CoarseSolve& coarse = *summary.coarse_solve;
  EXPECT_EQ(coarse.segments, (s.horizon.segments + 1) / 2);
  EXPECT_EQ(coarse.status, "Solve_Succeeded");
  EXPECT_TRUE(coarse.fine_started_from_coarse);
  EXPECT_GT(coarse.iterations, 0);
  EXPECT_GT(coarse.fine_iterations, 0);
  EXPECT_EQ(summary.iterations, coarse.iterations + coarse.fine_iterations);
  EXPECT_GT(coarse.factorizations, 0);
  EXPECT_GT(summary.structured_factorizations + summary.mumps_factorizations,
            coarse.factorizations);
  EXPECT_EQ(solution.num_segments, s.horizon.segments);
  const PlanReport report = evaluate_plan(s, solution);
  EXPECT_LT(report.rk4_max_position_deviation_m, 5.0);
  EXPECT_LT(report.targets[0].min_distance_m, 10.0);
}

TEST(CoarseToFine, SolvesRowB2ToOptimalAndFlyable) {
  expect_coarse_to_fine_solves("b02_quadratic_1target_t1");
}

TEST(CoarseToFine, SolvesRowB9ToOptimalAndFlyable) {
  expect_coarse_to_fine_solves("b09_uncertainty_1target");
}

TEST(CoarseToFine, OffWithoutTheKeyOrOnAShortGrid) {
  Scenario s = testing::row_b2();
  EXPECT_FALSE(solve(s, kQuiet).summary.coarse_solve.has_value());
  s.solver.coarse_to_fine = true;
  s.horizon.segments = kMinCoarseToFineSegments - 1;
  EXPECT_FALSE(solve(s, kQuiet).summary.coarse_solve.has_value());
}

TEST(CoarseToFine, FailedCoarseSolveFallsBackToTheInitialGuess) {
  Scenario s = testing::row_b2();
  s.solver.coarse_to_fine = true;
  s.solver.max_iter = 3;  // both solves stop early
  const Solution solution = solve(s, kQuiet);
  ASSERT_TRUE(solution.summary.coarse_solve.has_value());
  EXPECT_EQ(solution.summary.coarse_solve->status, "Maximum_Iterations_Exceeded");
  EXPECT_FALSE(solution.summary.coarse_solve->fine_started_from_coarse);
  EXPECT_EQ(solution.summary.iterations, 6);
}

}  // namespace
}  // namespace iceplan
