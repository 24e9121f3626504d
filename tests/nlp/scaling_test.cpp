// solver.scaling: layout: the scaling vectors follow the rule of src/nlp/scaling.hpp, placed by
// the Layout, and a scaled solve reaches the optimum of the unscaled one.
#include "nlp/scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "iceplan/report.hpp"
#include "iceplan/solve.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

TEST(QuantitySizes, FollowTheScenario) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 30, 2);
  s.targets[1].uncertainty.initial = 250.0;
  const QuantitySizes sizes = quantity_sizes(s);
  EXPECT_DOUBLE_EQ(sizes.position_m, 11.2 * 30 * 1.0);  // the reach beats the targets (180 m)
  EXPECT_DOUBLE_EQ(sizes.speed_mps, 26.8);
  EXPECT_DOUBLE_EQ(sizes.heading_rad, 1.0);
  ASSERT_EQ(sizes.uncertainty.size(), 2u);
  EXPECT_DOUBLE_EQ(sizes.uncertainty[0], 100.0);
  EXPECT_DOUBLE_EQ(sizes.uncertainty[1], 250.0);
  EXPECT_DOUBLE_EQ(sizes.accel_mps2, 3.0);
  EXPECT_DOUBLE_EQ(sizes.bank_rad, s.bounds.bank_max_rad);

  s.targets[0].north_m = 3000.0;  // a target beyond the reach sets the length
  EXPECT_DOUBLE_EQ(quantity_sizes(s).position_m, std::hypot(3000.0, 100.0));
  s.bounds.accel_min_mps2 = -5.0;
  EXPECT_DOUBLE_EQ(quantity_sizes(s).accel_mps2, 5.0);
  s.objective.kind = ObjectiveKind::kQuadratic;  // no uncertainty states, no sizes for them
  EXPECT_TRUE(quantity_sizes(s).uncertainty.empty());
}

TEST(LayoutScaling, EveryEntryByTheSizeOfItsQuantity) {
  const Layout layout(3, 2, 1, true);
  QuantitySizes sizes;
  sizes.position_m = 200.0;
  sizes.speed_mps = 25.0;
  sizes.heading_rad = 2.0;
  sizes.uncertainty = {100.0, 400.0};
  sizes.accel_mps2 = 4.0;
  sizes.bank_rad = 0.5;
  const Eigen::VectorXd x = layout.variable_scaling(sizes);
  ASSERT_EQ(x.size(), layout.num_variables());
  for (int j = 0; j < layout.num_nodes(); ++j) {
    EXPECT_EQ(x[layout.state(j, Layout::kNorth)], 1.0 / 200.0);
    EXPECT_EQ(x[layout.state(j, Layout::kEast)], 1.0 / 200.0);
    EXPECT_EQ(x[layout.state(j, Layout::kSpeed)], 1.0 / 25.0);
    EXPECT_EQ(x[layout.state(j, Layout::kHeading)], 1.0 / 2.0);
    EXPECT_EQ(x[layout.uncertainty(j, 0)], 1.0 / 100.0);
    EXPECT_EQ(x[layout.uncertainty(j, 1)], 1.0 / 400.0);
    EXPECT_EQ(x[layout.input(j, Layout::kAccel)], 1.0 / 4.0);
    EXPECT_EQ(x[layout.input(j, Layout::kBank)], 1.0 / 0.5);
  }
  const Eigen::VectorXd g = layout.constraint_scaling(sizes);
  ASSERT_EQ(g.size(), layout.num_constraints());
  for (int s = 0; s < layout.num_segments(); ++s) {
    for (int i = 0; i < layout.num_states(); ++i) {
      EXPECT_EQ(g[layout.defect_row(s, i)], x[layout.state(s + 1, i)]) << "segment " << s;
    }
  }
  for (int j = 1; j < layout.num_nodes(); ++j) {
    EXPECT_EQ(g[layout.zone_node_row(j, 0)], 1.0);
    EXPECT_EQ(g[layout.recovery_row(j)], 1.0);
  }
  for (int s = 0; s < layout.num_segments(); ++s) EXPECT_EQ(g[layout.zone_midpoint_row(s, 0)], 1.0);
}

TEST(ObjectiveScaling, IpoptsGradientRuleInTheScaledVariables) {
  const Eigen::VectorXd gradient = Eigen::Vector3d(400.0, -1000.0, 5.0);
  const Eigen::VectorXd scaling = Eigen::Vector3d(2.0, 0.01, 1.0);  // |df/dz~| = 200, 1e5, 5
  const Eigen::VectorXd lower = Eigen::Vector3d(-1.0, 0.0, -1.0);
  const Eigen::VectorXd upper = Eigen::Vector3d(1.0, 0.0, 1.0);  // the second is fixed
  EXPECT_DOUBLE_EQ(objective_scaling(gradient, scaling, lower, upper), 100.0 / 200.0);
  EXPECT_DOUBLE_EQ(objective_scaling(Eigen::Vector3d(1.0, 1.0, 1.0), scaling, lower, upper), 1.0);
}

TEST(LayoutScaling, TheNlpAnswersIpoptWithTheLayoutsVectors) {
  const Scenario s = testing::with_zones(testing::row_b9());
  CollocationNlp nlp(s);
  nlp.set_starting_point(initial_guess(s, nlp.layout()));
  const int n = nlp.layout().num_variables(), m = nlp.layout().num_constraints();
  Eigen::VectorXd x(n), g(m);
  double objective_factor = 0.0;
  bool use_x = false, use_g = false;
  ASSERT_TRUE(nlp.get_scaling_parameters(objective_factor, use_x, n, x.data(), use_g, m, g.data()));
  EXPECT_TRUE(use_x);
  EXPECT_TRUE(use_g);
  const QuantitySizes sizes = quantity_sizes(s);
  EXPECT_EQ(x, nlp.layout().variable_scaling(sizes));
  EXPECT_EQ(g, nlp.layout().constraint_scaling(sizes));
  EXPECT_GT(objective_factor, 0.0);
  EXPECT_LE(objective_factor, 1.0);
}

const SolveOptions kQuiet = [] {
  SolveOptions options;
  options.print_log = false;  // no Ipopt log in the test output
  return options;
}();

// Objective to 1e-6 relative, every node within 0.5 m.
void expect_same_optimum(const Solution& a, const Solution& b) {
  EXPECT_NEAR(a.summary.objective_value, b.summary.objective_value,
              1e-6 * std::abs(b.summary.objective_value));
  for (int j = 0; j < b.num_nodes(); ++j) {
    EXPECT_LT(std::hypot(a.states(j, 0) - b.states(j, 0), a.states(j, 1) - b.states(j, 1)), 0.5)
        << "node " << j;
  }
}

TEST(LayoutScaling, ScaledSolveReachesTheUnscaledOptimumSmallUncertainty) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 12, 1);
  // The thesis's NLP, without the U >= 0 bound: with it the two scalings end in two local optima
  // 0.4% apart (10 361 scaled, 10 407 unscaled), which says nothing about the scaling.
  s.solver.uncertainty_nonnegative = false;
  const Solution plain = solve(s, kQuiet);
  s.solver.scaling = NlpScaling::kLayout;
  const Solution scaled = solve(s, kQuiet);
  ASSERT_EQ(plain.summary.status, "Solve_Succeeded");
  ASSERT_EQ(scaled.summary.status, "Solve_Succeeded");
  expect_same_optimum(scaled, plain);
  EXPECT_LT(evaluate_plan(s, scaled).rk4_max_position_deviation_m, 5.0);
}

// B2 has several local optima close together, and the two scalings end in different ones from
// the straight start (scaled 924 890, unscaled 926 457). The scaled optimum is one of the
// unscaled NLP too: the unscaled solve started there stays there. (The other way round the
// scaled solve descends further, to 925 306: not a test of scaling.)
TEST(LayoutScaling, TheScaledOptimumIsAnOptimumOfTheUnscaledNlp) {
  Scenario s = testing::row_b2();
  s.solver.scaling = NlpScaling::kLayout;
  const Solution scaled = solve(s, kQuiet);
  ASSERT_EQ(scaled.summary.status, "Solve_Succeeded");
  s.solver.scaling = NlpScaling::kNone;
  Planner planner(s, kQuiet);
  WarmStart start;
  start.z = scaled.z;
  const Solution again = planner.solve(s, &start);
  ASSERT_EQ(again.summary.status, "Solve_Succeeded");
  expect_same_optimum(again, scaled);
}

}  // namespace
}  // namespace iceplan
