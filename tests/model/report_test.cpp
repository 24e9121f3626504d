// The yardstick: metrics of a plan that do not depend on its objective.
#include <gtest/gtest.h>

#include <cmath>

#include "iceplan/report.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// A plan flying due north at constant speed from the origin: exact in the model.
Solution straight_north_plan(int segments, double T, double speed) {
  Solution s;
  s.num_segments = segments;
  s.mesh = Mesh::uniform(segments, T);
  s.states = Eigen::MatrixXd::Zero(segments + 1, 4);
  s.inputs = Eigen::MatrixXd::Zero(segments + 1, 2);
  for (int j = 0; j <= segments; ++j) {
    s.states(j, 0) = speed * j * T;
    s.states(j, 2) = speed;
  }
  return s;
}

TEST(Report, StraightPassOverOneTargetAndFarFromAnother) {
  Scenario scenario = testing::small_scenario(ObjectiveKind::kQuadratic, 20, 0);
  scenario.start = {0.0, 0.0, 12.0, 0.0};
  scenario.targets.push_back(testing::make_target("over", 120.0, 0.0));
  scenario.targets.push_back(testing::make_target("far", 0.0, 1e5));  // beta = 0 there
  const Solution plan = straight_north_plan(20, 1.0, 12.0);
  const PlanReport report = evaluate_plan(scenario, plan);

  EXPECT_LT(report.rk4_max_position_deviation_m, 1e-9);
  EXPECT_NEAR(report.path_length_m, 240.0, 1e-9);
  EXPECT_DOUBLE_EQ(report.accel_effort, 0.0);
  ASSERT_EQ(report.targets.size(), 2u);
  EXPECT_NEAR(report.targets[0].min_distance_m, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(report.targets[0].min_distance_t_s, 10.0);
  EXPECT_EQ(report.targets[0].overflights, 1);
  EXPECT_EQ(report.targets[1].overflights, 0);
  // Far away: dU/dt = gamma, so U = 100 + 100 t and its integral over 20 s is 2000 + 20000.
  EXPECT_NEAR(report.targets[1].uncertainty_final, 100.0 + 100.0 * 20.0, 1e-6);
  EXPECT_NEAR(report.targets[1].uncertainty_integral, 100.0 * 20.0 + 0.5 * 100.0 * 400.0, 1e-6);
  // Passing over the target reduces its uncertainty below the far one's.
  EXPECT_LT(report.targets[0].uncertainty_integral, report.targets[1].uncertainty_integral);
}

TEST(Report, DriftingTargetIsMeasuredAtItsTruePosition) {
  Scenario scenario = testing::small_scenario(ObjectiveKind::kQuadratic, 20, 0);
  scenario.start = {0.0, 0.0, 12.0, 0.0};
  // 10 m east of the path, drifting north at half the UAV's speed: the UAV catches up with
  // it at t = 10 s (a stationary target there would be closest at t = 5 s).
  Target target = testing::make_target("drifter", 60.0, 10.0);
  target.drift_north_mps = 6.0;
  scenario.targets.push_back(target);
  const PlanReport report = evaluate_plan(scenario, straight_north_plan(20, 1.0, 12.0));
  EXPECT_NEAR(report.targets[0].min_distance_m, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(report.targets[0].min_distance_t_s, 10.0);
}

}  // namespace
}  // namespace iceplan

namespace iceplan {
namespace {

// The field yardstick on a hand-made flight: due north at 10 m/s past four targets at known
// lateral offsets, k = 0.05 (footprint 20 m), overflight radius 5 m.
TEST(Report, FieldCountsOnAHandMadeFlight) {
  std::vector<double> t_s;
  Eigen::MatrixXd states(101, 4 + 4);
  for (int k = 0; k <= 100; ++k) {
    t_s.push_back(k * 0.5);
    states.row(k) << 5.0 * k, 0.0, 10.0, 0.0, 100.0, 100.0, 100.0, 100.0;
  }
  std::vector<TargetMotion> targets(4);
  const double offsets_m[] = {0.0, 4.0, 19.0, 21.0};  // over, over, observed only, missed
  for (int t = 0; t < 4; ++t) {
    targets[t].north_m = 100.0 + 50.0 * t;
    targets[t].east_m = offsets_m[t];
    targets[t].uncertainty.k = 0.05;
  }
  const PathScore score = score_sampled_path(t_s, states, targets, 5.0);
  const bool observed[] = {true, true, true, false};
  const int overflights[] = {1, 1, 0, 0};
  for (int t = 0; t < 4; ++t) {
    EXPECT_NEAR(score.targets[t].flown_min_distance_m, offsets_m[t], 1e-12);
    EXPECT_DOUBLE_EQ(score.targets[t].sensor_footprint_m, 20.0);
    EXPECT_EQ(score.targets[t].observed, observed[t]) << t;
    EXPECT_EQ(score.targets[t].overflights, overflights[t]) << t;
  }
  const FieldCounts counts = field_counts(score.targets);
  EXPECT_EQ(counts.observed, 3);
  EXPECT_EQ(counts.overflown, 2);
  EXPECT_NEAR(counts.uncertainty_integral, 4 * 100.0 * 50.0, 1e-9);  // U = 100 for 50 s each
}

}  // namespace
}  // namespace iceplan
