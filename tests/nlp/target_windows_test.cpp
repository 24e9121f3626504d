// Targets modelled only in their windows (nlp/target_windows.*, the windowed Layout): the
// layout's indices and stages, the objective against the full model's at the closed form, the
// windows a flight needs and their widening, and solves that equal the full model's when every
// window spans the horizon.
#include "nlp/target_windows.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "nlp/memory_estimate.hpp"
#include "route/uncertainty_growth.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// Target 0 on nodes 1 .. 3 of 4, target 1 on 0 .. 2, target 2 on none.
Layout windowed_layout() { return Layout(4, 3, 1, true, {{1, 3}, {0, 2}, {}}); }

TEST(WindowedLayout, EveryIndexOnceAndTheStagesOfTheirNodes) {
  const Layout l = windowed_layout();
  EXPECT_FALSE(l.full());
  EXPECT_EQ(l.num_states(), 7);
  const int expected_states[] = {5, 6, 6, 5, 4};
  std::set<int> seen;
  for (int j = 0; j <= 4; ++j) {
    EXPECT_EQ(l.node_states(j), expected_states[j]) << j;
    EXPECT_EQ(l.node_size(j), expected_states[j] + 2);
    for (int i = 0; i < 7; ++i) {
      if (!l.holds(j, i)) continue;
      EXPECT_TRUE(seen.insert(l.state(j, i)).second);
      EXPECT_EQ(l.variable_stage(l.state(j, i)), j);
    }
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(seen.insert(l.input(j, i)).second);
      EXPECT_EQ(l.variable_stage(l.input(j, i)), j);
    }
  }
  EXPECT_EQ(static_cast<int>(seen.size()), l.num_variables());
  EXPECT_EQ(*seen.rbegin(), l.num_variables() - 1);
  EXPECT_FALSE(l.holds(0, 4));  // target 0 before its window
  EXPECT_FALSE(l.holds(3, 5));  // target 1 after its
  EXPECT_FALSE(l.holds(2, 6));  // target 2 never
  // Defect rows: target 0 on segments 1, 2; target 1 on 0, 1.
  const std::vector<int> on_segment[] = {{1}, {0, 1}, {0}, {}};
  std::set<int> rows;
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(l.segment_targets(s), on_segment[s]) << s;
    EXPECT_EQ(l.segment_rows(s), 4 + static_cast<int>(on_segment[s].size()));
    for (int i = 0; i < 7; ++i) {
      const int row = l.defect_row(s, i);
      if (row < 0) continue;
      EXPECT_TRUE(rows.insert(row).second);
      EXPECT_EQ(l.constraint_stage(row), s + 1);
    }
  }
  EXPECT_EQ(static_cast<int>(rows.size()), l.num_defects());
  EXPECT_EQ(l.constraint_stage(l.zone_node_row(2, 0)), 2);
  EXPECT_EQ(l.constraint_stage(l.recovery_row(4)), 4);
}

TEST(WindowedLayout, WithoutWindowsItIsTheFullLayout) {
  const Layout full(5, 2, 1, false);
  const Layout spanning(5, 2, 1, false, {{0, 5}, {0, 5}});
  EXPECT_TRUE(full.full());
  EXPECT_TRUE(spanning.full());
  EXPECT_EQ(full.num_variables(), 6 * 8);
  for (int j = 0; j <= 5; ++j) {
    for (int i = 0; i < 6; ++i) EXPECT_EQ(spanning.state(j, i), j * 8 + i);
  }
  EXPECT_EQ(spanning.defect_row(3, 5), 3 * 6 + 5);
}

// Three targets, windows set by hand: target 0 from 5 s, target 1 until 10 s, target 2 never.
Scenario windowed_scenario() {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 20, 3);
  for (Target& t : s.targets) t.uncertainty = {0.01, 5.0, 0.05, 100.0, 100.0};
  s.uncertainty_windows_s = {{5.0, 20.0}, {0.0, 10.0}, {}};
  return s;
}

TEST(TargetWindows, NodeWindowsCoverTheirSpans) {
  const std::vector<NodeWindow> w = node_windows(windowed_scenario());
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].first, 5);
  EXPECT_EQ(w[0].last, 20);
  EXPECT_EQ(w[1].first, 0);
  EXPECT_EQ(w[1].last, 11);
  EXPECT_TRUE(w[2].empty());
  EXPECT_TRUE(node_windows(testing::small_scenario(ObjectiveKind::kUncertainty, 20, 3)).empty());
}

// The memory estimate of a windowed scenario counts the windowed Layout's sizes (a node holds
// only the targets of its windows), so that refinement is not refused for the full model's
// blocks: every variable, every constraint, and the stage blocks' entries.
TEST(TargetWindows, MemoryEstimateCountsTheWindowedLayout) {
  Scenario s = windowed_scenario();
  s.zones.push_back(Zone{});
  s.recovery = Recovery{};
  const Layout layout(s.horizon.segments, s.num_modelled_targets(),
                      static_cast<int>(s.zones.size()), true, node_windows(s));
  const MemoryEstimate estimate = estimate_memory(s);
  EXPECT_EQ(estimate.variables, layout.num_variables());
  EXPECT_EQ(estimate.constraints, layout.num_constraints());
  std::vector<double> rows(static_cast<std::size_t>(layout.num_stages()), 0.0);
  for (int z = 0; z < layout.num_variables(); ++z) ++rows[layout.variable_stage(z)];
  for (int g = 0; g < layout.num_constraints(); ++g) ++rows[layout.constraint_stage(g)];
  double entries = 0.0;
  for (const double r : rows) entries += r * r;
  EXPECT_EQ(estimate.stage_rows, *std::max_element(rows.begin(), rows.end()));
  EXPECT_DOUBLE_EQ(estimate.bytes,
                   kBytesPerRow * (layout.num_variables() + layout.num_constraints()) +
                       kStageBlockCopies * entries * static_cast<double>(sizeof(double)));
  Scenario full = s;
  full.uncertainty_windows_s.clear();
  EXPECT_GT(estimate_memory(full).bytes, estimate.bytes);
}

// With every uncertainty outside its window on the closed form, the windowed objective (its
// variables' terms, the tail weights and the constant) is the full model's objective.
TEST(TargetWindows, ObjectiveEqualsTheFullModelsOnTheClosedForm) {
  const Scenario windowed = windowed_scenario();
  Scenario full_scenario = windowed;
  full_scenario.uncertainty_windows_s.clear();
  const CollocationNlp nlp(windowed);
  const CollocationNlp full(full_scenario);
  const Eigen::VectorXd z_full = straight_flight_guess(full_scenario, full.layout());
  Eigen::VectorXd z(nlp.layout().num_variables());
  const Eigen::MatrixXd states = full_states(full_scenario, full.layout(), z_full);
  for (int j = 0; j < nlp.layout().num_nodes(); ++j) {
    nlp.layout().set_node_states(j, states.row(j).transpose(), z);
    for (int i = 0; i < 2; ++i) z[nlp.layout().input(j, i)] = z_full[full.layout().input(j, i)];
  }
  // The full point with each uncertainty outside its window replaced by the closed form.
  const Eigen::MatrixXd closed = full_states(windowed, nlp.layout(), z);
  Eigen::VectorXd z_closed = z_full;
  for (int j = 0; j < full.layout().num_nodes(); ++j) {
    full.layout().set_node_states(j, closed.row(j).transpose(), z_closed);
  }
  double windowed_value = 0.0, full_value = 0.0;
  ASSERT_TRUE(nlp.objective(z.data(), windowed_value));
  ASSERT_TRUE(full.objective(z_closed.data(), full_value));
  EXPECT_NEAR(windowed_value, full_value, 1e-10 * std::abs(full_value));
  // And the closed form is what the window's absent uncertainties are: before target 0's
  // window from U(0), after target 1's from its last node.
  const UncertaintyModel& m = windowed.targets[0].uncertainty;
  EXPECT_NEAR(closed(3, 4), route::free_uncertainty(m, m.initial, 3.0), 1e-12);
  EXPECT_NEAR(closed(15, 5), route::free_uncertainty(m, z[nlp.layout().uncertainty(11, 1)], 4.0),
              1e-9);
}

// The windowed NLP's bounds: a window that opens late opens on the closed form's value.
TEST(TargetWindows, ALateWindowOpensOnTheClosedForm) {
  const Scenario s = windowed_scenario();
  CollocationNlp nlp(s);
  const Layout& l = nlp.layout();
  std::vector<double> xl(static_cast<std::size_t>(l.num_variables())),
      xu(static_cast<std::size_t>(l.num_variables())),
      gl(static_cast<std::size_t>(l.num_constraints())),
      gu(static_cast<std::size_t>(l.num_constraints()));
  ASSERT_TRUE(nlp.get_bounds_info(l.num_variables(), xl.data(), xu.data(), l.num_constraints(),
                                  gl.data(), gu.data()));
  const UncertaintyModel& m = s.targets[0].uncertainty;
  const int u5 = l.uncertainty(5, 0);
  EXPECT_DOUBLE_EQ(xl[static_cast<std::size_t>(u5)], route::free_uncertainty(m, m.initial, 5.0));
  EXPECT_DOUBLE_EQ(xu[static_cast<std::size_t>(u5)], xl[static_cast<std::size_t>(u5)]);
  const int u0 = l.uncertainty(0, 1);
  EXPECT_DOUBLE_EQ(xl[static_cast<std::size_t>(u0)], 100.0);  // the start, as without windows
}

TEST(TargetWindows, SpansFromAFlightAndTheirWidening) {
  Scenario s = windowed_scenario();
  s.uncertainty_windows_s.clear();
  s.targets[0].north_m = 0.0, s.targets[0].east_m = 150.0;      // passed at t = 10 s
  s.targets[1].north_m = 5000.0, s.targets[1].east_m = 5000.0;  // never near
  s.targets[2].north_m = 0.0, s.targets[2].east_m = 250.0;      // passed at t = 16.7 s
  const Mesh mesh = s.horizon.node_mesh();
  Eigen::MatrixXd flight = Eigen::MatrixXd::Zero(21, 4);
  for (int j = 0; j <= 20; ++j) flight(j, 1) = 15.0 * j;  // due east at 15 m/s
  const std::vector<TimeSpan> spans = spans_from_flight(s, mesh, flight);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_FALSE(spans[0].empty());
  EXPECT_LE(spans[0].from_s, 10.0 - kWindowPadding_s + 1e-9);
  EXPECT_TRUE(spans[1].empty());
  EXPECT_GE(spans[2].to_s, 16.0);
  // A window cut short is widened to where the flight needs it; the others hold.
  s.uncertainty_windows_s = spans;
  s.uncertainty_windows_s[0] = {14.0, 20.0};
  const WindowWidening widening = widen_windows(s, mesh, flight);
  EXPECT_EQ(widening.targets, std::vector<int>{0});
  EXPECT_LE(widening.spans[0].from_s, spans[0].from_s + 1e-9);
  EXPECT_TRUE(widening.spans[1].empty());
  s.uncertainty_windows_s = widening.spans;
  EXPECT_TRUE(widen_windows(s, mesh, flight).targets.empty());
}

SolveOptions quiet() {
  SolveOptions options;
  options.print_log = false;
  return options;
}

// Targets near the whole flight: every window spans the horizon, and the windowed solve is the
// full model's (same start, same options, same layout), with both linear solvers.
class WindowedSolve : public ::testing::TestWithParam<LinearSolverKind> {};

TEST_P(WindowedSolve, WindowsSpanningTheHorizonGiveTheFullModelsPlan) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 30, 2);
  s.initial_guess = InitialGuessKind::kRoute;
  s.solver.linear_solver = GetParam();
  Scenario windowed = s;
  windowed.solver.target_windows = true;
  const Solution full = solve(s, quiet());
  const Solution plan = solve(windowed, quiet());
  ASSERT_TRUE(plan.summary.target_windows.has_value());
  EXPECT_DOUBLE_EQ(plan.summary.target_windows->mean_targets_per_node, 2.0);
  EXPECT_EQ(plan.summary.target_windows->widenings, 0);
  EXPECT_EQ(plan.summary.iterations, full.summary.iterations);
  EXPECT_DOUBLE_EQ(plan.summary.objective_value, full.summary.objective_value);
  EXPECT_LT((plan.states - full.states).cwiseAbs().maxCoeff(), 1e-9);
}

// A field where each target matters for a part of the flight: fewer targets per node, and the
// returned plan's own flight stays outside every window far from its target.
TEST_P(WindowedSolve, AFieldModelsFewerTargetsPerNodeAndItsFlightHoldsTheWindows) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 60, 0, 2.0);
  s.start = {0.0, 0.0, 15.0, 0.0};
  const double bergs[4][2] = {{300, 0}, {700, 200}, {900, 700}, {400, 900}};
  for (int t = 0; t < 4; ++t) {
    std::string name = "b";  // not "b" + ...: GCC 12 -Wrestrict false positive (PR 105329)
    name += std::to_string(t);
    s.targets.push_back(testing::make_target(name, bergs[t][0], bergs[t][1]));
    s.targets.back().uncertainty = {0.0, 5.0, 0.05, 100.0, 100.0};
  }
  s.objective.weights = {10.0, 1.0, 0.1};
  s.initial_guess = InitialGuessKind::kRoute;
  s.solver.target_windows = true;
  s.solver.linear_solver = GetParam();
  const Solution plan = solve(s, quiet());
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  const TargetWindowsRecord& w = *plan.summary.target_windows;
  EXPECT_LT(w.mean_targets_per_node, 3.0);
  EXPECT_GT(w.mean_targets_per_node, 0.0);
  Scenario held = s;
  held.uncertainty_windows_s = w.spans_s;
  ContinuousModel uav = planner_model(s);
  uav.targets.clear();
  const Trajectory flown =
      simulate_inputs(uav, plan.states.row(0).leftCols(4).transpose(), plan.inputs, plan.mesh);
  Eigen::MatrixXd nodes(plan.num_nodes(), 4);
  for (int j = 0; j < plan.num_nodes(); ++j) nodes.row(j) = flown.states.row(j * 10);
  EXPECT_TRUE(widen_windows(held, plan.mesh, nodes).targets.empty() || w.widenings == 2);
}

INSTANTIATE_TEST_SUITE_P(BothLinearSolvers, WindowedSolve,
                         ::testing::Values(LinearSolverKind::kStructured, LinearSolverKind::kMumps),
                         [](const ::testing::TestParamInfo<LinearSolverKind>& param_info) {
                           return std::string(to_string(param_info.param));
                         });

}  // namespace
}  // namespace iceplan
