// Mesh refinement (nlp/mesh_refinement.*, the passes of nlp/passes.cpp): the local errors
// against a brute-force RK4, the split rule, the interpolant onto a refined mesh, and a row of
// 5 s segments refined until its flight is within 1 m, its refined plan checked by a
// Hermite-Simpson defect written by hand, with both linear solvers.
#include "nlp/mesh_refinement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/report.hpp"
#include "iceplan/solve.hpp"
#include "nlp/layout.hpp"
#include "nlp/plan_interpolation.hpp"
#include "support/team_plans.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// Thesis row B4: one target, 30 segments of 5 s, whose uniform plan flies ~18 m off its nodes.
Scenario row_b4(MeshKind mesh) {
  Scenario s = testing::row_b2();
  s.horizon.segment_length_s = 5.0;
  s.horizon.mesh = mesh;
  return s;
}

SolveOptions quiet() {
  SolveOptions options;
  options.print_log = false;
  return options;
}

const Solution& uniform_b4() {
  static const Solution plan = solve(row_b4(MeshKind::kUniform), quiet());
  return plan;
}

// One segment flown by RK4 in `steps` steps from its planned node, against the next node.
double brute_force_error(const Scenario& s, const Solution& plan, int segment, int steps) {
  return segment_errors(s, plan, steps)[static_cast<std::size_t>(segment)].position_m;
}

TEST(SegmentErrors, AgreeWithABruteForceRk4) {
  const Scenario s = row_b4(MeshKind::kUniform);
  const Solution& plan = uniform_b4();
  ASSERT_TRUE(plan.summary.solved);
  const std::vector<SegmentError> errors = segment_errors(s, plan);
  ASSERT_EQ(errors.size(), 30u);
  double worst = 0.0;
  for (int seg = 0; seg < 30; ++seg) {
    const double fine = brute_force_error(s, plan, seg, 2000);
    // RK4 at T / 10 is far more accurate than Hermite-Simpson at T: the estimate is the error.
    EXPECT_NEAR(errors[static_cast<std::size_t>(seg)].position_m, fine, 1e-3 + 1e-3 * fine)
        << "segment " << seg;
    worst = std::max(worst, fine);
  }
  EXPECT_GT(worst, 0.05);  // segments of 5 s do have an error to find
  // The contributions carry the speed and heading errors to the end: the last segment's is its
  // own position error.
  EXPECT_DOUBLE_EQ(errors.back().contribution_m, errors.back().position_m);
  EXPECT_GE(errors.front().contribution_m, errors.front().position_m);
}

// Two UAVs meeting head on, 25 m apart abeam, each at 15 m/s: they are closer than 30 m only
// while they pass, |100 - 30 t| < sqrt(30^2 - 25^2) = 16.58 m for t in (2.78, 3.89) s, which
// are segments 2 and 3 of 1 s; the separation rows, at the nodes and midpoints, see 3.0, 3.5
// and 4.0 s, and the refinement must split where the flights are, not where the rows are.
TEST(SegmentsBelowSeparation, AreTheSegmentsInWhichAPairPasses) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 10, 1, 1.0);
  s.team.push_back({"a", {0.0, 0.0, 15.0, 0.0}, s.bounds, {}});
  s.team.push_back({"b", {100.0, 25.0, 15.0, std::numbers::pi}, s.bounds, {}});
  s.start = s.team[0].start;
  s.separation_m = 30.0;
  const Solution plan = testing::straight_team_plan(s);
  EXPECT_EQ(segments_below_separation(s, plan), (std::vector<int>{2, 3}));
  s.separation_m = 24.0;  // never closer than 25 m
  EXPECT_TRUE(segments_below_separation(s, plan).empty());
  s.separation_m = 0.0;
  EXPECT_TRUE(segments_below_separation(s, plan).empty());
}

TEST(RefinementPieces, SplitWhereTheShareOfTheDeviationIs) {
  // Contributions 0, 1, 8 and 64 m sum to 73 m; a deviation of 73 / 8 m against a 1 m
  // tolerance asks for a reduction of 73 / 4 (to half the tolerance), which leaves each of
  // the 4 segments a share of 1 m: a segment n times over it is split into n^(1/3) pieces.
  std::vector<SegmentError> errors(4);
  const double contributions[] = {0.0, 1.0, 8.0, 64.0};
  for (int s = 0; s < 4; ++s) errors[static_cast<std::size_t>(s)].contribution_m = contributions[s];
  EXPECT_EQ(refinement_pieces(errors, 73.0 / 8.0, 1.0), (std::vector<int>{1, 1, 2, 4}));
  // Within the tolerance: nothing to split.
  EXPECT_EQ(refinement_pieces(errors, 0.9, 1.0), std::vector<int>(4, 1));
  // One segment far over its share is split at most kMaxPiecesPerPass times in a pass.
  errors[3].contribution_m = 1e9;
  EXPECT_EQ(refinement_pieces(errors, 1e6, 1.0)[3], kMaxPiecesPerPass);
}

TEST(PlanInterpolation, ARefinedMeshKeepsTheSharedNodesExactly) {
  const Scenario s = row_b4(MeshKind::kUniform);
  const Solution& plan = uniform_b4();
  std::vector<int> pieces(30, 1);
  pieces[3] = 3;
  pieces[10] = 2;
  Scenario refined = s;
  const Mesh mesh = plan.mesh.split(pieces);
  refined.horizon.segments = mesh.num_segments();
  refined.horizon.refined_node_times_s = mesh.node_times_s();
  const Layout layout(refined.horizon.segments, 0, 0, false);
  const Eigen::VectorXd z = interpolate_plan(s, plan, refined, layout);
  // Fine node 3 is coarse node 3; 4 and 5 lie inside coarse segment 3; 6 is coarse node 4.
  for (const auto& [fine, coarse] : {std::pair{3, 3}, std::pair{6, 4}, std::pair{14, 11}}) {
    for (int i = 0; i < layout.num_states(); ++i) {
      EXPECT_EQ(z[layout.state(fine, i)], plan.states(coarse, i));
    }
  }
  // Inside a split segment: the inputs' first-order hold, the states between their ends.
  EXPECT_NEAR(z[layout.input(4, 0)], (2.0 * plan.inputs(3, 0) + plan.inputs(4, 0)) / 3.0, 1e-12);
  const double north = z[layout.state(4, Layout::kNorth)];
  EXPECT_GT(north, std::min(plan.states(3, 0), plan.states(4, 0)) - 5.0);
  EXPECT_LT(north, std::max(plan.states(3, 0), plan.states(4, 0)) + 5.0);
}

// The Hermite-Simpson UAV defect of every segment, written from the plain model with each
// segment's own length: an independent check of the refined NLP's solution.
double worst_hand_written_defect(const Scenario& s, const Solution& plan) {
  ContinuousModel model = planner_model(s);
  model.targets.clear();
  double worst = 0.0;
  for (int seg = 0; seg < plan.num_segments; ++seg) {
    const double t0 = plan.mesh.time_s(seg), T = plan.mesh.length_s(seg);
    const Eigen::VectorXd a = plan.states.row(seg).leftCols(4).transpose();
    const Eigen::VectorXd b = plan.states.row(seg + 1).leftCols(4).transpose();
    const Input ua{plan.inputs(seg, 0), plan.inputs(seg, 1)};
    const Input ub{plan.inputs(seg + 1, 0), plan.inputs(seg + 1, 1)};
    const Eigen::VectorXd f0 = rates(model, t0, a, ua), f1 = rates(model, t0 + T, b, ub);
    const Eigen::VectorXd xc = 0.5 * (a + b) + (T / 8.0) * (f0 - f1);
    const Input uc{0.5 * (ua.accel_mps2 + ub.accel_mps2), 0.5 * (ua.bank_rad + ub.bank_rad)};
    const Eigen::VectorXd d =
        rates(model, t0 + 0.5 * T, xc, uc) - ((1.5 / T) * (b - a) - 0.25 * (f0 + f1));
    worst = std::max(worst, d.cwiseAbs().maxCoeff());
  }
  return worst;
}

class RefinedSolve : public ::testing::TestWithParam<LinearSolverKind> {};

TEST_P(RefinedSolve, FliesWithinTheToleranceWithinThreePasses) {
  Scenario s = row_b4(MeshKind::kRefined);
  s.solver.linear_solver = GetParam();
  const Solution plan = solve(s, quiet());
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  ASSERT_TRUE(plan.summary.mesh_refinement.has_value());
  const MeshRefinement& m = *plan.summary.mesh_refinement;
  EXPECT_TRUE(m.within_tolerance);
  EXPECT_EQ(m.stop_reason, "within_tolerance");
  ASSERT_GE(m.passes.size(), 2u);
  EXPECT_LE(m.passes.size(), 4u);
  EXPECT_EQ(m.passes.front().segments, 30);
  EXPECT_GT(m.passes.front().max_deviation_m, 1.0);
  EXPECT_EQ(m.returned_pass, static_cast<int>(m.passes.size()) - 1);
  EXPECT_EQ(plan.num_segments, m.passes.back().segments);
  EXPECT_GT(plan.num_segments, 30);
  EXPECT_FALSE(plan.mesh.is_uniform());
  EXPECT_DOUBLE_EQ(plan.mesh.duration_s(), 150.0);
  // The yardstick's own re-simulation agrees, and the totals count every pass.
  const PlanReport report = evaluate_plan(s, plan);
  EXPECT_LE(report.rk4_max_position_deviation_m, 1.0);
  EXPECT_NEAR(report.rk4_max_position_deviation_m, m.passes.back().max_deviation_m, 1e-9);
  int iterations = 0;
  for (const MeshPass& pass : m.passes) iterations += pass.iterations;
  EXPECT_EQ(plan.summary.iterations, iterations);
  // The refined plan, checked independently: defects, bounds, the fixed start.
  EXPECT_LT(worst_hand_written_defect(s, plan), 1e-6);
  for (int j = 0; j < plan.num_nodes(); ++j) {
    EXPECT_GE(plan.states(j, 2), s.bounds.speed_min_mps - 1e-6);
    EXPECT_LE(plan.states(j, 2), s.bounds.speed_max_mps + 1e-6);
    EXPECT_LE(std::abs(plan.inputs(j, 1)), s.bounds.bank_max_rad + 1e-6);
    EXPECT_LE(std::abs(plan.inputs(j, 0)), s.bounds.accel_max_mps2 + 1e-6);
  }
  EXPECT_EQ(plan.states(0, 0), s.start.north_m);
  EXPECT_EQ(plan.states(0, 3), s.start.heading_rad);
}

INSTANTIATE_TEST_SUITE_P(BothLinearSolvers, RefinedSolve,
                         ::testing::Values(LinearSolverKind::kStructured, LinearSolverKind::kMumps),
                         [](const ::testing::TestParamInfo<LinearSolverKind>& param_info) {
                           return std::string(to_string(param_info.param));
                         });

TEST(RefinedSolve, AUniformMeshIsTheSingleSolve) {
  const Scenario s = row_b4(MeshKind::kUniform);
  Planner planner(s, quiet());
  const Solution single = planner.solve(s);
  const Solution& driven = uniform_b4();
  EXPECT_FALSE(driven.summary.mesh_refinement.has_value());
  EXPECT_EQ(driven.summary.iterations, single.summary.iterations);
  EXPECT_EQ(driven.summary.objective_value, single.summary.objective_value);
  EXPECT_TRUE(driven.mesh.is_uniform());
}

// With a refined mesh the first pass's uniform segments are split until b T <= 5 for every
// modelled target (B9's berg: b = 5, so T = 2 s becomes two segments of 1 s); a uniform mesh,
// or a rate the segments resolve, keeps the grid asked for.
TEST(RefinedSolve, TheFirstPassResolvesTheObservationRate) {
  Scenario s = testing::row_b9();
  s.horizon.segments = 15;
  s.horizon.segment_length_s = 2.0;
  s.horizon.mesh = MeshKind::kRefined;
  s.horizon.max_refinement_passes = 0;
  const Solution split = solve(s, quiet());
  ASSERT_TRUE(split.summary.mesh_refinement.has_value());
  EXPECT_EQ(split.summary.mesh_refinement->passes.front().segments, 30);
  EXPECT_EQ(split.num_segments, 30);
  EXPECT_DOUBLE_EQ(split.mesh.duration_s(), 30.0);
  EXPECT_DOUBLE_EQ(split.mesh.longest_s(), 1.0);
  s.targets[0].uncertainty.b = 2.0;  // b T = 4
  EXPECT_EQ(solve(s, quiet()).num_segments, 15);
  s.targets[0].uncertainty.b = 5.0;
  s.horizon.mesh = MeshKind::kUniform;
  EXPECT_EQ(solve(s, quiet()).num_segments, 15);
}

TEST(RefinedSolve, StopsAtTheMaxPassesWithTheLastPlan) {
  Scenario s = row_b4(MeshKind::kRefined);
  s.horizon.max_refinement_passes = 0;
  const Solution plan = solve(s, quiet());
  ASSERT_TRUE(plan.summary.mesh_refinement.has_value());
  const MeshRefinement& m = *plan.summary.mesh_refinement;
  EXPECT_EQ(m.stop_reason, "max_passes");
  EXPECT_FALSE(m.within_tolerance);
  EXPECT_EQ(m.passes.size(), 1u);
  EXPECT_EQ(plan.num_segments, 30);
  EXPECT_EQ(plan.summary.objective_value, uniform_b4().summary.objective_value);
  // A tolerance the uniform plan meets: one pass, nothing split.
  s.horizon.max_refinement_passes = 3;
  s.horizon.max_deviation_m = 100.0;
  const Solution loose = solve(s, quiet());
  EXPECT_EQ(loose.summary.mesh_refinement->stop_reason, "within_tolerance");
  EXPECT_EQ(loose.num_segments, 30);
}

}  // namespace
}  // namespace iceplan
