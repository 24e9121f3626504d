// Loading a scenario: every key of a full file read, the defaults of absent and empty sections,
// and the spellings of the enums as the file format has them.
#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/scenario_fixtures.hpp"

namespace iceplan {
namespace {

using testing::data_path;
using testing::degrees;
using testing::error_of;
using testing::kMinimal;
using testing::load_minimal;

TEST(ScenarioEnums, SpellingsMatchTheFileFormat) {
  EXPECT_STREQ(to_string(ObjectiveKind::kQuadratic), "quadratic");
  EXPECT_STREQ(to_string(ObjectiveKind::kNorm), "norm");
  EXPECT_STREQ(to_string(ObjectiveKind::kExponential), "exponential");
  EXPECT_STREQ(to_string(ObjectiveKind::kUncertainty), "uncertainty");
  EXPECT_STREQ(to_string(HessianMode::kExact), "exact");
  EXPECT_STREQ(to_string(HessianMode::kLimitedMemory), "bfgs");
  EXPECT_STREQ(to_string(InitialGuessKind::kStraight), "straight");
  EXPECT_STREQ(to_string(InitialGuessKind::kCollocation), "collocation");
}

TEST(LoadScenario, GoodFullReadsEveryKey) {
  const std::string path = data_path("good_full.yaml");
  const Scenario s = load_scenario(path);

  EXPECT_EQ(s.name, "full-example_1.0");
  EXPECT_EQ(s.source_path, path);
  EXPECT_EQ(s.horizon.segments, 40);
  EXPECT_DOUBLE_EQ(s.horizon.segment_length_s, 0.5);

  EXPECT_DOUBLE_EQ(s.start.north_m, 10.0);
  EXPECT_DOUBLE_EQ(s.start.east_m, -20.0);
  EXPECT_DOUBLE_EQ(s.start.speed_mps, 15.0);
  EXPECT_DOUBLE_EQ(s.start.heading_rad, -2.5);

  EXPECT_DOUBLE_EQ(s.bounds.speed_min_mps, 12.0);
  EXPECT_DOUBLE_EQ(s.bounds.speed_max_mps, 25.0);
  EXPECT_DOUBLE_EQ(s.bounds.accel_min_mps2, -2.0);
  EXPECT_DOUBLE_EQ(s.bounds.accel_max_mps2, 4.0);
  EXPECT_DOUBLE_EQ(s.bounds.bank_min_rad, -std::numbers::pi / 4.0);
  EXPECT_DOUBLE_EQ(s.bounds.bank_max_rad, std::numbers::pi / 6.0);

  EXPECT_DOUBLE_EQ(s.uncertainty.alpha, 0.05);
  EXPECT_DOUBLE_EQ(s.uncertainty.b, 6.0);
  EXPECT_DOUBLE_EQ(s.uncertainty.k, 0.04);
  EXPECT_DOUBLE_EQ(s.uncertainty.gamma, 90.0);
  EXPECT_DOUBLE_EQ(s.uncertainty.initial, 120.0);

  EXPECT_EQ(s.objective.kind, ObjectiveKind::kExponential);
  EXPECT_DOUBLE_EQ(s.objective.weights.target, 100.0);
  EXPECT_DOUBLE_EQ(s.objective.weights.accel, 10.0);
  EXPECT_DOUBLE_EQ(s.objective.weights.bank, 2.0);
  EXPECT_DOUBLE_EQ(s.exponential_k, 0.008);
  EXPECT_EQ(s.num_modelled_targets(), 0);

  // Two explicit targets, a 2 x 3 grid "g", a 1 x 2 grid with the default prefix.
  ASSERT_EQ(s.targets.size(), 10u);
  const std::vector<std::string> names = {"berg-a", "berg-b", "g0_0", "g0_1",    "g0_2",
                                          "g1_0",   "g1_1",   "g1_2", "grid0_0", "grid0_1"};
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(s.targets[i].name, names[i]);

  const Target& a = s.targets[0];  // no overrides: the scenario-wide values
  EXPECT_DOUBLE_EQ(a.north_m, 100.0);
  EXPECT_DOUBLE_EQ(a.east_m, 150.0);
  EXPECT_DOUBLE_EQ(a.drift_north_mps, 0.0);
  EXPECT_DOUBLE_EQ(a.drift_east_mps, 0.0);
  EXPECT_DOUBLE_EQ(a.uncertainty.alpha, 0.05);
  EXPECT_DOUBLE_EQ(a.uncertainty.b, 6.0);
  EXPECT_DOUBLE_EQ(a.uncertainty.k, 0.04);
  EXPECT_DOUBLE_EQ(a.uncertainty.gamma, 90.0);
  EXPECT_DOUBLE_EQ(a.uncertainty.initial, 120.0);
  EXPECT_DOUBLE_EQ(a.exponential_k, 0.008);

  const Target& b = s.targets[1];  // every per-target override
  EXPECT_DOUBLE_EQ(b.north_m, -50.0);
  EXPECT_DOUBLE_EQ(b.east_m, 75.5);
  EXPECT_DOUBLE_EQ(b.drift_north_mps, 2.0);
  EXPECT_DOUBLE_EQ(b.drift_east_mps, -1.0);
  EXPECT_DOUBLE_EQ(b.uncertainty.alpha, 0.1);
  EXPECT_DOUBLE_EQ(b.uncertainty.b, 3.0);
  EXPECT_DOUBLE_EQ(b.uncertainty.k, 0.2);
  EXPECT_DOUBLE_EQ(b.uncertainty.gamma, 50.0);
  EXPECT_DOUBLE_EQ(b.uncertainty.initial, 10.0);
  EXPECT_DOUBLE_EQ(b.exponential_k, 0.01);

  // Grid: north-major, north = 200 + r * 50, east = 300 + c * 50.
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) {
      const Target& g = s.targets[2 + 3 * r + c];
      EXPECT_DOUBLE_EQ(g.north_m, 200.0 + 50.0 * r) << g.name;
      EXPECT_DOUBLE_EQ(g.east_m, 300.0 + 50.0 * c) << g.name;
      EXPECT_DOUBLE_EQ(g.drift_north_mps, 0.5);
      EXPECT_DOUBLE_EQ(g.drift_east_mps, 0.25);
      EXPECT_DOUBLE_EQ(g.uncertainty.alpha, 0.01);
      EXPECT_DOUBLE_EQ(g.uncertainty.b, 4.0);
      EXPECT_DOUBLE_EQ(g.uncertainty.k, 0.03);
      EXPECT_DOUBLE_EQ(g.uncertainty.gamma, 80.0);
      EXPECT_DOUBLE_EQ(g.uncertainty.initial, 20.0);
      EXPECT_DOUBLE_EQ(g.exponential_k, 0.02);
    }
  }
  const Target& last = s.targets[9];
  EXPECT_DOUBLE_EQ(last.north_m, -100.0);
  EXPECT_DOUBLE_EQ(last.east_m, 10.0);
  EXPECT_DOUBLE_EQ(last.uncertainty.b, 6.0);
  EXPECT_DOUBLE_EQ(last.exponential_k, 0.008);

  EXPECT_EQ(s.solver.hessian, HessianMode::kLimitedMemory);
  EXPECT_DOUBLE_EQ(s.solver.tol, 1e-6);
  EXPECT_EQ(s.solver.max_iter, 500);
  ASSERT_EQ(s.solver.ipopt.size(), 6u);
  const std::vector<std::string> option_names = {"print_level",     "bound_push",
                                                 "mu_strategy",     "warm_start_init_point",
                                                 "derivative_test", "max_cpu_time"};
  for (std::size_t i = 0; i < option_names.size(); ++i) {
    EXPECT_EQ(s.solver.ipopt[i].name, option_names[i]);  // file order
  }
  EXPECT_EQ(std::get<int>(s.solver.ipopt[0].value), 0);
  EXPECT_DOUBLE_EQ(std::get<double>(s.solver.ipopt[1].value), 1e-8);
  EXPECT_EQ(std::get<std::string>(s.solver.ipopt[2].value), "adaptive");
  EXPECT_EQ(std::get<std::string>(s.solver.ipopt[3].value), "yes");
  EXPECT_EQ(std::get<std::string>(s.solver.ipopt[4].value), "none");
  EXPECT_EQ(std::get<int>(s.solver.ipopt[5].value), 2);

  EXPECT_EQ(s.initial_guess, InitialGuessKind::kCollocation);
  EXPECT_EQ(s.output_dir, "out/full");
  EXPECT_DOUBLE_EQ(s.wind.north_mps, -5.0);
  EXPECT_DOUBLE_EQ(s.wind.east_mps, 1.5);
  EXPECT_TRUE(s.planner.targets_constant_velocity);
  EXPECT_TRUE(s.planner.wind_known);

  ASSERT_TRUE(s.geo.has_value());
  EXPECT_DOUBLE_EQ(s.geo->origin_lat_deg, 75.0);
  EXPECT_DOUBLE_EQ(s.geo->origin_lon_deg, -40.0);
  EXPECT_DOUBLE_EQ(s.geo->origin_alt_m, 12.5);
  EXPECT_DOUBLE_EQ(s.geo->altitude_m, 150.0);

  ASSERT_TRUE(s.mpc.has_value());
  EXPECT_DOUBLE_EQ(s.mpc->duration_s, 60.0);
  EXPECT_DOUBLE_EQ(s.mpc->replan_every_s, 1.5);
  EXPECT_DOUBLE_EQ(s.mpc->target_update_every_s, 0.5);
  EXPECT_FALSE(s.mpc->warm_start);
  EXPECT_DOUBLE_EQ(s.mpc->max_cpu_time_s, 0.75);
  EXPECT_EQ(s.mpc->inject_failures_at_steps, (std::vector<int>{3, 4}));
}

TEST(LoadScenario, DefaultsApplyWhenOptionalSectionsAreAbsent) {
  const Scenario s = load_scenario_text(kMinimal, "inline.yaml");
  const UavBounds defaults;
  EXPECT_DOUBLE_EQ(s.bounds.speed_min_mps, 11.2);
  EXPECT_DOUBLE_EQ(s.bounds.speed_max_mps, 26.8);
  EXPECT_DOUBLE_EQ(s.bounds.accel_min_mps2, -3.0);
  EXPECT_DOUBLE_EQ(s.bounds.accel_max_mps2, 3.0);
  EXPECT_DOUBLE_EQ(s.bounds.bank_min_rad, degrees(-30.0));
  EXPECT_DOUBLE_EQ(s.bounds.bank_max_rad, defaults.bank_max_rad);

  EXPECT_DOUBLE_EQ(s.uncertainty.alpha, 0.0);
  EXPECT_DOUBLE_EQ(s.uncertainty.b, 5.0);
  EXPECT_DOUBLE_EQ(s.uncertainty.k, 0.05);
  EXPECT_DOUBLE_EQ(s.uncertainty.gamma, 100.0);
  EXPECT_DOUBLE_EQ(s.uncertainty.initial, 100.0);
  EXPECT_DOUBLE_EQ(s.exponential_k, 0.007);
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_DOUBLE_EQ(s.targets[0].uncertainty.b, 5.0);
  EXPECT_DOUBLE_EQ(s.targets[0].exponential_k, 0.007);
  EXPECT_EQ(s.num_modelled_targets(), 1);

  EXPECT_EQ(s.solver.hessian, HessianMode::kExact);
  EXPECT_DOUBLE_EQ(s.solver.tol, 1e-8);
  EXPECT_EQ(s.solver.max_iter, 3000);
  EXPECT_TRUE(s.solver.ipopt.empty());
  EXPECT_EQ(s.solver.starts, 1);
  EXPECT_EQ(s.initial_guess, InitialGuessKind::kStraight);
  EXPECT_EQ(s.output_dir, "out/minimal");
  EXPECT_DOUBLE_EQ(s.wind.north_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.wind.east_mps, 0.0);
  EXPECT_FALSE(s.planner.targets_constant_velocity);
  EXPECT_FALSE(s.planner.wind_known);
  EXPECT_FALSE(s.geo.has_value());
  EXPECT_FALSE(s.mpc.has_value());
  EXPECT_EQ(s.source_path, "");
}

TEST(LoadScenario, EmptyOptionalSectionsTakeDefaults) {
  const Scenario s = load_scenario_text(std::string(kMinimal) +
                                            "mpc: {}\ngeo: {origin_lat_deg: -10, "
                                            "origin_lon_deg: 170}\nsolver:\nwind: {north_mps: 3}\n",
                                        "inline.yaml");
  ASSERT_TRUE(s.mpc.has_value());
  EXPECT_DOUBLE_EQ(s.mpc->duration_s, 30.0);
  EXPECT_DOUBLE_EQ(s.mpc->replan_every_s, 2.0);
  EXPECT_DOUBLE_EQ(s.mpc->target_update_every_s, 1.0);
  EXPECT_TRUE(s.mpc->warm_start);
  EXPECT_DOUBLE_EQ(s.mpc->max_cpu_time_s, 1.0);
  EXPECT_TRUE(s.mpc->inject_failures_at_steps.empty());
  ASSERT_TRUE(s.geo.has_value());
  EXPECT_DOUBLE_EQ(s.geo->origin_lat_deg, -10.0);
  EXPECT_DOUBLE_EQ(s.geo->origin_lon_deg, 170.0);
  EXPECT_DOUBLE_EQ(s.geo->origin_alt_m, 0.0);
  EXPECT_DOUBLE_EQ(s.geo->altitude_m, 100.0);
  EXPECT_EQ(s.solver.max_iter, 3000);
  EXPECT_DOUBLE_EQ(s.wind.north_mps, 3.0);
  EXPECT_DOUBLE_EQ(s.wind.east_mps, 0.0);
}

TEST(LoadScenario, ReplanPeriodWithinToleranceOfAMultiple) {
  // 0.3 / 0.1 is not exactly 3 in binary floating point.
  const Scenario s = load_minimal({"horizon.segment_length_s=0.1", "mpc.replan_every_s=0.3"});
  ASSERT_TRUE(s.mpc.has_value());
  EXPECT_DOUBLE_EQ(s.mpc->replan_every_s, 0.3);
}

TEST(LoadScenario, HeadingMayBeAnyAngleOfAFewTurns) {
  EXPECT_DOUBLE_EQ(load_minimal({"uav.start.heading_rad=-100.5"}).start.heading_rad, -100.5);
}

TEST(LoadScenario, MissingFileIsAScenarioError) {
  const std::string path = data_path("does_not_exist.yaml");
  const auto error = error_of([&] { load_scenario(path); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), path);
  EXPECT_EQ(error->line(), 0);
  EXPECT_NE(std::string(error->what()).find("cannot open file"), std::string::npos);
}

}  // namespace
}  // namespace iceplan
