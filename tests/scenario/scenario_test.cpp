#include "iceplan/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "iceplan/errors.hpp"

namespace iceplan {
namespace {

std::string data_path(const std::string& name) {
  return std::string(ICEPLAN_TEST_DATA_DIR) + "/" + name;
}

double degrees(double value) { return value * std::numbers::pi / 180.0; }

// The smallest valid scenario: every optional section absent.
constexpr const char* kMinimal = R"(name: minimal
horizon: {segments: 30, segment_length_s: 1.0}
uav:
  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}
targets:
  - {name: berg-a, north_m: 100.0, east_m: 100.0}
objective:
  kind: uncertainty
  weights: {target: 100.0, accel: 10.0, bank: 1.0}
)";

template <typename F>
std::optional<ScenarioError> error_of(F&& load) {
  try {
    load();
  } catch (const ScenarioError& error) {
    return error;
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return std::nullopt;
}

std::optional<ScenarioError> text_error(const std::string& text,
                                        const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& set : sets) overrides.push_back(parse_override(set));
  return error_of([&] { load_scenario_text(text, "inline.yaml", overrides); });
}

Scenario load_minimal(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& set : sets) overrides.push_back(parse_override(set));
  return load_scenario_text(kMinimal, "inline.yaml", overrides);
}

const IpoptOption* find_option(const SolverSettings& solver, const std::string& name) {
  for (const IpoptOption& option : solver.ipopt) {
    if (option.name == name) return &option;
  }
  return nullptr;
}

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

TEST(LoadScenario, HeadingMayBeAnyFiniteAngle) {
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

struct BadFile {
  const char* file;
  int line;
  int column;
  const char* key;
  const char* expected;
};

std::ostream& operator<<(std::ostream& out, const BadFile& bad) { return out << bad.file; }

class BadScenarioFile : public testing::TestWithParam<BadFile> {};

TEST_P(BadScenarioFile, ReportsFileLineColumnKeyAndExpectation) {
  const BadFile& bad = GetParam();
  const std::string path = data_path(bad.file);
  const auto error = error_of([&] { load_scenario(path); });
  ASSERT_TRUE(error);
  const std::string what = error->what();
  EXPECT_EQ(error->file(), path);
  EXPECT_EQ(error->line(), bad.line) << what;
  EXPECT_EQ(error->column(), bad.column) << what;
  EXPECT_EQ(error->key(), bad.key) << what;
  const std::string location = std::string(bad.file) + ":" + std::to_string(bad.line) + ":" +
                               std::to_string(bad.column) + ": ";
  const std::string prefix = location + (*bad.key != '\0' ? std::string(bad.key) + ": " : "");
  EXPECT_NE(what.find(prefix), std::string::npos) << what;
  EXPECT_NE(what.find(bad.expected), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadScenarioFile,
    testing::Values(
        BadFile{"bad_unknown_key.yaml", 4, 3, "horizon.segmnt_length_s",
                "unknown key, did you mean 'segment_length_s'?"},
        BadFile{"bad_unknown_key_far.yaml", 10, 3, "objective.colour",
                "unknown key, expected one of: kind, weights, exponential_k"},
        BadFile{"bad_wrong_type.yaml", 4, 21, "horizon.segment_length_s",
                "expected a number, got 'fast'"},
        BadFile{"bad_float_for_int.yaml", 3, 13, "horizon.segments",
                "expected an integer, got 30.5"},
        BadFile{"bad_scalar_for_map.yaml", 3, 6, "uav",
                "expected a map with keys start, bounds, got 'fast'"},
        BadFile{"bad_missing_key.yaml", 4, 10, "uav.start.heading_rad",
                "expected a number (required key is missing)"},
        BadFile{"bad_missing_section.yaml", 1, 1, "horizon",
                "expected a map with keys segments, segment_length_s (required key is missing)"},
        BadFile{"bad_segments_zero.yaml", 3, 13, "horizon.segments",
                "expected an integer >= 1, got 0"},
        BadFile{"bad_negative_length.yaml", 4, 21, "horizon.segment_length_s",
                "expected a number in [0.001, 600], got -1.0"},
        BadFile{"bad_bounds_order.yaml", 6, 16, "uav.bounds.speed_mps",
                "expected [lower, upper] with lower < upper, got [26.8, 11.2]"},
        BadFile{"bad_bank.yaml", 6, 16, "uav.bounds.bank_deg[0]",
                "expected a number in (-90, 90), got -90.0"},
        BadFile{"bad_start_speed.yaml", 4, 49, "uav.start.speed_mps",
                "expected a speed within uav.bounds.speed_mps [11.2, 26.8], got 30"},
        BadFile{"bad_no_targets.yaml", 5, 10, "targets",
                "expected at least one target (objective.kind norm"},
        BadFile{"bad_duplicate_names.yaml", 7, 11, "targets[1].grid",
                "expected unique target names, got 'g0_1' again (first at targets[0].name)"},
        BadFile{"bad_duplicate_key.yaml", 5, 3, "horizon.segments",
                "expected each key at most once"},
        BadFile{"bad_nan.yaml", 7, 29, "targets[1].north_m", "expected a finite number, got .nan"},
        BadFile{"bad_inf.yaml", 9, 35, "objective.weights.accel",
                "expected a finite number, got -.inf"},
        BadFile{"bad_enum.yaml", 8, 9, "objective.kind",
                "expected one of quadratic, norm, exponential, uncertainty, got 'quadratc'; "
                "did you mean 'quadratic'?"},
        BadFile{"bad_yaml_syntax.yaml", 3, 4, "", "invalid YAML: end of map flow not found"},
        BadFile{"bad_mpc_replan_multiple.yaml", 12, 19, "mpc.replan_every_s",
                "expected a multiple of horizon.segment_length_s (1 s), got 2.5"},
        BadFile{"bad_mpc_replan_long.yaml", 12, 19, "mpc.replan_every_s",
                "expected at most the planning horizon of 30 s"},
        BadFile{"bad_mpc_duration.yaml", 11, 15, "mpc.duration_s",
                "expected a number in (0, 86400], got -5.0"},
        BadFile{"bad_latitude.yaml", 10, 23, "geo.origin_lat_deg",
                "expected a number in [-90, 90], got 95.0"},
        BadFile{"bad_ipopt_nested.yaml", 13, 18, "solver.ipopt.print_level",
                "expected a single option value (a string, an integer or a number), got a map"},
        BadFile{"bad_grid_rows.yaml", 9, 13, "targets[0].grid.rows",
                "expected an integer > 0, got 0"},
        BadFile{"bad_name.yaml", 1, 7, "name",
                "expected a name of letters, digits, '_', '.' and '-', got 'my scenario'"}),
    [](const testing::TestParamInfo<BadFile>& fixture) {
      const std::string file = fixture.param.file;
      return file.substr(0, file.find('.'));  // the test name is the fixture's name
    });

// Problems that need no fixture file of their own.
TEST(ScenarioValidation, CaseInsensitiveMatchIsSuggested) {
  const auto error = text_error(std::string(kMinimal) + "Solver: {tol: 1e-6}\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "Solver");
  EXPECT_NE(std::string(error->what()).find("did you mean 'solver'?"), std::string::npos);
}

TEST(ScenarioValidation, QuotedNumberIsAString) {
  const auto error = text_error(kMinimal, {"horizon.segments='30'"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()), "--set: horizon.segments: expected an integer, got '30'");
}

TEST(ScenarioValidation, MehrotraAlgorithmIsRefusedBecauseIpoptCrashesWithIt) {
  const auto error = text_error(kMinimal, {"solver.ipopt.mehrotra_algorithm=yes"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "solver.ipopt.mehrotra_algorithm");
  EXPECT_NE(std::string(error->what()).find("crashes in its restoration phase"), std::string::npos)
      << error->what();
  const auto in_file =
      text_error(std::string(kMinimal) + "solver:\n  ipopt: {mehrotra_algorithm: \"yes\"}\n");
  ASSERT_TRUE(in_file);
  EXPECT_EQ(std::string(in_file->what()).rfind("inline.yaml:", 0), 0u) << in_file->what();
  const Scenario off = load_minimal({"solver.ipopt.mehrotra_algorithm=no"});
  ASSERT_NE(find_option(off.solver, "mehrotra_algorithm"), nullptr);
}

TEST(ScenarioValidation, BooleanMustBeTrueOrFalse) {
  const auto error = text_error(std::string(kMinimal) + "mpc:\n  warm_start: sometimes\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:11:15: mpc.warm_start: expected true or false, got 'sometimes'");
}

TEST(ScenarioValidation, DefaultReplanPeriodMustFitTheHorizon) {
  const auto error = text_error(kMinimal, {"horizon.segment_length_s=0.3", "mpc={}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "mpc.replan_every_s");
  EXPECT_NE(std::string(error->what()).find("got 2 (the default)"), std::string::npos);
}

TEST(ScenarioValidation, TargetNeedsAName) {
  const auto error = text_error(kMinimal, {"targets[0]={north_m: 1, east_m: 2}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "targets[0].name");
  EXPECT_NE(std::string(error->what()).find("(required key is missing)"), std::string::npos);
}

TEST(ScenarioValidation, GridKeysBelongInsideTheGrid) {
  const auto error = text_error(
      kMinimal,
      {"targets[1]={grid: {origin_north_m: 0, origin_east_m: 0, rows: 1, cols: 1, spacing_m: 1},"
       " b: 2}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "targets[1].b");
}

TEST(ScenarioValidation, HugeGridIsRejected) {
  const auto error = text_error(
      kMinimal, {"targets[0]={grid: {origin_north_m: 0, origin_east_m: 0, rows: 1000, cols: 1000,"
                 " spacing_m: 1}}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "targets[0].grid");
  EXPECT_NE(std::string(error->what()).find("got 1000 * 1000"), std::string::npos);
}

TEST(ScenarioValidation, IpoptIntegerOutOfRange) {
  const auto error = text_error(kMinimal, {"solver.ipopt.max_iter=99999999999"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->key(), "solver.ipopt.max_iter");
  EXPECT_NE(std::string(error->what()).find("within the range of int"), std::string::npos);
}

TEST(LoadScenario, SolverStartsIsRead) {
  EXPECT_EQ(load_minimal({"solver.starts=4"}).solver.starts, 4);
  EXPECT_EQ(load_scenario_text(std::string(kMinimal) + "solver: {starts: 16}\n", "inline.yaml")
                .solver.starts,
            kMaxSolverStarts);
}

TEST(ScenarioValidation, SolverStartsOutOfRangeNamesTheKey) {
  for (const char* bad : {"0", "-3", "17", "1000000", "99999999999", "2.5", "many"}) {
    const auto error = text_error(kMinimal, {std::string("solver.starts=") + bad});
    ASSERT_TRUE(error) << bad;
    EXPECT_EQ(error->key(), "solver.starts") << bad;
    EXPECT_NE(std::string(error->what()).find("expected an integer"), std::string::npos)
        << error->what();
  }
  const auto in_file = text_error(std::string(kMinimal) + "solver: {starts: 0}\n", {});
  ASSERT_TRUE(in_file);
  EXPECT_EQ(std::string(in_file->what()).rfind("inline.yaml:", 0), 0u) << in_file->what();
  EXPECT_NE(
      std::string(in_file->what()).find("solver.starts: expected an integer in [1, 16], got 0"),
      std::string::npos)
      << in_file->what();
}

TEST(ScenarioValidation, NegativeUncertaintyRateOverride) {
  const auto error = text_error(kMinimal, {"targets[0].k=-1"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "--set: targets[0].k: expected a number in [0, 10], got -1");
}

// --set overrides.
TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const Override plain = parse_override("horizon.segments=60");
  EXPECT_EQ(plain.key_path, "horizon.segments");
  EXPECT_EQ(plain.value, "60");
  const Override with_equals = parse_override(" output = a=b");
  EXPECT_EQ(with_equals.key_path, "output");
  EXPECT_EQ(with_equals.value, " a=b");
  EXPECT_EQ(parse_override("targets[0].north_m=").value, "");
}

TEST(ParseOverride, RejectsMalformedText) {
  for (const std::string text :
       {"noequals", "=5", "  =5", "a..b=1", "a.=1", "a[x]=1", "a[0=1", "[0].b=1", "a[0]b=1"}) {
    const auto error = error_of([&] { parse_override(text); });
    ASSERT_TRUE(error) << text;
    EXPECT_EQ(error->file(), "--set") << text;
    EXPECT_EQ(error->line(), 0) << text;
  }
  const auto error = error_of([] { parse_override("noequals"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()), "--set: expected key.path=value, got 'noequals'");
}

TEST(Overrides, ChangeIntDoubleAndEnum) {
  const Scenario s =
      load_minimal({"horizon.segments=60", "horizon.segment_length_s=0.25", "objective.kind=norm"});
  EXPECT_EQ(s.horizon.segments, 60);
  EXPECT_DOUBLE_EQ(s.horizon.segment_length_s, 0.25);
  EXPECT_EQ(s.objective.kind, ObjectiveKind::kNorm);
}

TEST(Overrides, IpoptOptionIntoAbsentSection) {
  const Scenario s =
      load_minimal({"solver.ipopt.print_level=0", "solver.ipopt.linear_solver=mumps"});
  ASSERT_EQ(s.solver.ipopt.size(), 2u);
  const IpoptOption* print_level = find_option(s.solver, "print_level");
  ASSERT_NE(print_level, nullptr);
  EXPECT_EQ(std::get<int>(print_level->value), 0);
  const IpoptOption* linear_solver = find_option(s.solver, "linear_solver");
  ASSERT_NE(linear_solver, nullptr);
  EXPECT_EQ(std::get<std::string>(linear_solver->value), "mumps");
}

TEST(Overrides, OverrideReplacesAFileValue) {
  const Scenario file = load_scenario(data_path("good_full.yaml"),
                                      {parse_override("solver.ipopt.bound_push=0.01"),
                                       parse_override("mpc.inject_failures_at_steps=[7]")});
  const IpoptOption* bound_push = find_option(file.solver, "bound_push");
  ASSERT_NE(bound_push, nullptr);
  EXPECT_DOUBLE_EQ(std::get<double>(bound_push->value), 0.01);
  ASSERT_TRUE(file.mpc.has_value());
  EXPECT_EQ(file.mpc->inject_failures_at_steps, (std::vector<int>{7}));
}

TEST(Overrides, TargetFieldByIndexInBothSpellings) {
  const Scenario s = load_minimal({"targets[0].north_m=5.5", "targets.0.east_m=-7"});
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_DOUBLE_EQ(s.targets[0].north_m, 5.5);
  EXPECT_DOUBLE_EQ(s.targets[0].east_m, -7.0);
}

TEST(Overrides, FlowCollectionsAndAppending) {
  const Scenario s =
      load_minimal({"uav.bounds.speed_mps=[10, 30]", "wind={north_mps: -5, east_mps: 1}",
                    "targets[1]={name: berg-b, north_m: 1, east_m: 2}", "targets[2].name=berg-c",
                    "targets[2].north_m=3", "targets[2].east_m=4"});
  EXPECT_DOUBLE_EQ(s.bounds.speed_min_mps, 10.0);
  EXPECT_DOUBLE_EQ(s.bounds.speed_max_mps, 30.0);
  EXPECT_DOUBLE_EQ(s.wind.north_mps, -5.0);
  EXPECT_DOUBLE_EQ(s.wind.east_mps, 1.0);
  ASSERT_EQ(s.targets.size(), 3u);
  EXPECT_EQ(s.targets[1].name, "berg-b");
  EXPECT_EQ(s.targets[2].name, "berg-c");
  EXPECT_DOUBLE_EQ(s.targets[2].east_m, 4.0);
}

TEST(Overrides, CanBuildAScenarioFromNothing) {
  const Scenario s = load_scenario_text(
      "", "empty.yaml",
      {parse_override("name=built"), parse_override("horizon={segments: 5, segment_length_s: 2}"),
       parse_override("uav.start={north_m: 0, east_m: 0, speed_mps: 12, heading_rad: 0}"),
       parse_override("targets[0]={name: t, north_m: 1, east_m: 1}"),
       parse_override("objective.kind=quadratic"),
       parse_override("objective.weights={target: 1, accel: 1, bank: 1}")});
  EXPECT_EQ(s.name, "built");
  EXPECT_EQ(s.horizon.segments, 5);
  EXPECT_EQ(s.objective.kind, ObjectiveKind::kQuadratic);
  EXPECT_EQ(s.output_dir, "out/built");
}

TEST(Overrides, BadValueReportsSetAndTheKey) {
  const auto error = text_error(kMinimal, {"horizon.segments=abc"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->line(), 0);
  EXPECT_EQ(error->column(), 0);
  EXPECT_EQ(error->key(), "horizon.segments");
  EXPECT_EQ(std::string(error->what()), "--set: horizon.segments: expected an integer, got 'abc'");
}

TEST(Overrides, BadValueInsideAnOverriddenMap) {
  const auto error = text_error(kMinimal, {"uav.start={north_m: 0, east_m: 0, speed_mps: 12}"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->key(), "uav.start.heading_rad");
}

TEST(Overrides, BadEnumSpellingViaSet) {
  const auto error = text_error(kMinimal, {"objective.kind=Norm"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "--set: objective.kind: expected one of quadratic, norm, exponential, uncertainty, "
            "got 'Norm'; did you mean 'norm'?");
}

TEST(Overrides, UnknownKeyGetsDidYouMean) {
  const auto error = text_error(kMinimal, {"horizon.segmnts=60"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "--set: horizon.segmnts: unknown key, did you mean 'segments'?");
}

TEST(Overrides, UnknownSectionViaSetGetsDidYouMean) {
  const auto error = text_error(kMinimal, {"solvr.tol=1e-3"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()), "--set: solvr: unknown key, did you mean 'solver'?");
}

TEST(Overrides, FileErrorsKeepTheirLocation) {
  const auto error =
      text_error(std::string(kMinimal) + "wind: {north_mps: fast}\n", {"horizon.segments=60"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:10:19: wind.north_mps: expected a number, got 'fast'");
}

TEST(Overrides, IndexPastTheEndIsRejected) {
  const auto error = text_error(kMinimal, {"targets[5].north_m=1"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->key(), "targets[5].north_m");
  EXPECT_NE(std::string(error->what()).find("expected an index <= 1"), std::string::npos);
}

TEST(Overrides, InvalidYamlValue) {
  const auto error = text_error(kMinimal, {"uav.bounds.speed_mps=[1, 2"});
  ASSERT_TRUE(error);
  EXPECT_EQ(error->file(), "--set");
  EXPECT_EQ(error->key(), "uav.bounds.speed_mps");
  EXPECT_NE(std::string(error->what()).find("expected a YAML value"), std::string::npos);
}

TEST(Overrides, KeyInsideAFileScalarPointsAtTheFile) {
  const auto error = text_error(std::string(kMinimal) + "initial_guess: straight\n",
                                {"initial_guess.kind=straight"});
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()),
            "inline.yaml:10:16: initial_guess: expected a map (--set initial_guess.kind sets a "
            "key inside it), got a single value");
}

TEST(WeightsByKind, DefaultToTheThesisTypicalWeights) {
  const Scenario s = load_minimal({});
  ASSERT_EQ(s.objective.weights_by_kind.size(), 4u);
  const Weights& quadratic = s.objective.weights_by_kind.at(ObjectiveKind::kQuadratic);
  EXPECT_EQ(quadratic.target, 10.0);
  EXPECT_EQ(quadratic.accel, 120.0);
  EXPECT_EQ(quadratic.bank, 5.0);
  const Weights& norm = s.objective.weights_by_kind.at(ObjectiveKind::kNorm);
  EXPECT_EQ(norm.accel, 100.0);
  EXPECT_EQ(norm.bank, 1.0);
  const Weights& exponential = s.objective.weights_by_kind.at(ObjectiveKind::kExponential);
  EXPECT_EQ(exponential.target, 100.0);
  EXPECT_EQ(exponential.accel, 1.0);
  const Weights& uncertainty = s.objective.weights_by_kind.at(ObjectiveKind::kUncertainty);
  EXPECT_EQ(uncertainty.target, 10.0);
  EXPECT_EQ(uncertainty.bank, 0.1);
  // The scenario's own weights are untouched by the table.
  EXPECT_EQ(s.objective.weights.target, 100.0);
}

TEST(WeightsByKind, AGivenKindReplacesItsEntryOnly) {
  const Scenario s =
      load_minimal({"objective.weights_by_kind.norm={target: 1, accel: 2, bank: 3}"});
  const Weights& norm = s.objective.weights_by_kind.at(ObjectiveKind::kNorm);
  EXPECT_EQ(norm.target, 1.0);
  EXPECT_EQ(norm.accel, 2.0);
  EXPECT_EQ(norm.bank, 3.0);
  EXPECT_EQ(s.objective.weights_by_kind.at(ObjectiveKind::kQuadratic).accel, 120.0);
}

TEST(WeightsByKind, UnknownKindAndMissingWeightAreErrors) {
  const auto unknown =
      text_error(kMinimal, {"objective.weights_by_kind.normal={target: 1, accel: 2, bank: 3}"});
  ASSERT_TRUE(unknown);
  EXPECT_EQ(std::string(unknown->what()),
            "--set: objective.weights_by_kind.normal: unknown key, did you mean 'norm'?");
  const auto missing = text_error(kMinimal, {"objective.weights_by_kind.norm={target: 1}"});
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->key(), "objective.weights_by_kind.norm.accel");
}

}  // namespace
}  // namespace iceplan

namespace iceplan {
namespace {

// kMinimal with zones, a vessel and a recovery appended.
std::string with_sections(const std::string& sections) { return std::string(kMinimal) + sections; }

TEST(Zones, AreReadWithTheirKindMarginAndMotionAndAVesselZoneTakesTheVesselsMotion) {
  const Scenario s = load_scenario_text(with_sections(R"(zones:
  - {name: ship, kind: keep_out, north_m: 50.0, east_m: 60.0, radius_m: 20.0, margin_m: 5.0,
     drift_north_mps: 0.5}
  - {name: radio, kind: keep_in, centre: vessel, radius_m: 2000.0}
vessel: {north_m: -10.0, east_m: 5.0, speed_mps: 2.0, course_rad: 0.0}
recovery: {radius_m: 40.0, at_end: true}
)"),
                                        "inline.yaml");
  ASSERT_EQ(s.zones.size(), 2u);
  EXPECT_EQ(s.zones[0].kind, ZoneKind::kKeepOut);
  EXPECT_DOUBLE_EQ(s.zones[0].planning_radius_m(), 25.0);
  EXPECT_DOUBLE_EQ(s.zones[0].north_at(2.0), 51.0);
  EXPECT_TRUE(s.zones[0].is_moving());
  EXPECT_TRUE(s.zones[1].centred_on_vessel);
  EXPECT_DOUBLE_EQ(s.zones[1].north_m, -10.0);
  EXPECT_DOUBLE_EQ(s.zones[1].drift_north_mps, 2.0);
  EXPECT_NEAR(s.zones[1].drift_east_mps, 0.0, 1e-15);
  ASSERT_TRUE(s.recovery.has_value());
  EXPECT_DOUBLE_EQ(s.recovery->radius_m, 40.0);
  EXPECT_DOUBLE_EQ(s.vessel->north_at(10.0), 10.0);
  EXPECT_STREQ(to_string(ZoneKind::kKeepIn), "keep_in");
}

struct BadZone {
  const char* name;
  const char* sections;
  const char* key;       // the key path the message must name
  const char* expected;  // a part of the message
};

class BadZoneSection : public ::testing::TestWithParam<BadZone> {};

TEST_P(BadZoneSection, NamesTheKeyAndWhatWasExpected) {
  const BadZone& bad = GetParam();
  const auto error = text_error(with_sections(bad.sections));
  ASSERT_TRUE(error.has_value());
  const std::string what = error->what();
  EXPECT_NE(what.find("inline.yaml:"), std::string::npos) << what;
  EXPECT_NE(what.find(bad.key), std::string::npos) << what;
  EXPECT_NE(what.find(bad.expected), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadZoneSection,
    ::testing::Values(
        BadZone{"StartInsideKeepOut",
                "zones:\n  - {name: ship, kind: keep_out, north_m: 3.0, east_m: 4.0, radius_m: "
                "10.0}\n",
                "zones[0]",
                "is 5 m from the centre of zone 'ship', inside its keep_out radius of 10"},
        BadZone{"StartInsideTheMargin",
                "zones:\n  - {name: ship, kind: keep_out, north_m: 3.0, east_m: 4.0, radius_m: "
                "4.0, margin_m: 2.0}\n",
                "zones[0]", "inside its keep_out radius of 6"},
        BadZone{"StartOutsideKeepIn",
                "zones:\n  - {name: radio, kind: keep_in, north_m: 300.0, east_m: 400.0, "
                "radius_m: 100.0}\n",
                "zones[0]", "is 500 m from the centre of zone 'radio', outside"},
        BadZone{"KeepInMarginNotBelowRadius",
                "zones:\n  - {name: radio, kind: keep_in, north_m: 0.0, east_m: 0.0, radius_m: "
                "100.0, margin_m: 100.0}\n",
                "zones[0].margin_m", "expected a margin below the keep-in radius of 100 m"},
        BadZone{"UnknownKind",
                "zones:\n  - {name: a, kind: keepout, north_m: 50.0, east_m: 0.0, radius_m: 1.0}\n",
                "zones[0].kind", "keep_out"},
        BadZone{"ZeroRadius",
                "zones:\n  - {name: a, kind: keep_out, north_m: 50.0, east_m: 0.0, radius_m: 0}\n",
                "zones[0].radius_m", "expected a number in (0, 1e+06], got 0"},
        BadZone{"DuplicateName",
                "zones:\n  - {name: a, kind: keep_out, north_m: 50.0, east_m: 0.0, radius_m: 1}\n"
                "  - {name: a, kind: keep_out, north_m: 80.0, east_m: 0.0, radius_m: 1}\n",
                "zones[1].name", "expected unique zone names"},
        BadZone{"VesselZoneWithoutVessel",
                "zones:\n  - {name: radio, kind: keep_in, centre: vessel, radius_m: 1000.0}\n",
                "zones[0].centre", "expected a `vessel:` section"},
        BadZone{"VesselZoneWithItsOwnPosition",
                "vessel: {north_m: 0.0, east_m: 0.0}\nzones:\n  - {name: radio, kind: keep_in, "
                "centre: vessel, north_m: 5.0, radius_m: 1000.0}\n",
                "zones[0].north_m", "unexpected for a zone centred on the vessel"},
        BadZone{"RecoveryWithoutVessel", "recovery: {radius_m: 30.0}\n", "recovery",
                "expected a `vessel:` section"},
        BadZone{"RecoveryNotAtEnd",
                "vessel: {north_m: 0.0, east_m: 0.0}\nrecovery: {radius_m: "
                "30.0, at_end: false}\n",
                "recovery.at_end", "expected true"},
        BadZone{"NegativeVesselSpeed", "vessel: {north_m: 0.0, east_m: 0.0, speed_mps: -1.0}\n",
                "vessel.speed_mps", "expected a number in [0, 25], got -1.0"}),
    [](const ::testing::TestParamInfo<BadZone>& param_info) {
      return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace iceplan

namespace iceplan {
namespace {

TEST(SolverSettings, ScalingAndCoarseToFineDefaultOffAndAreRead) {
  const Scenario defaults = load_minimal({});
  EXPECT_EQ(defaults.solver.scaling, NlpScaling::kNone);
  EXPECT_FALSE(defaults.solver.coarse_to_fine);
  const Scenario s = load_minimal({"solver.scaling=layout", "solver.coarse_to_fine=true"});
  EXPECT_EQ(s.solver.scaling, NlpScaling::kLayout);
  EXPECT_TRUE(s.solver.coarse_to_fine);
  EXPECT_STREQ(to_string(NlpScaling::kNone), "none");
  EXPECT_STREQ(to_string(NlpScaling::kLayout), "layout");
}

TEST(SolverSettings, BadScalingOrCoarseToFineNamesTheKey) {
  const auto scaling = text_error(std::string(kMinimal) + "solver: {scaling: gradient}\n");
  ASSERT_TRUE(scaling);
  EXPECT_EQ(std::string(scaling->what()),
            "inline.yaml:10:19: solver.scaling: expected one of none, layout, got 'gradient'");
  const auto coarse = text_error(kMinimal, {"solver.coarse_to_fine=2"});
  ASSERT_TRUE(coarse);
  EXPECT_EQ(coarse->key(), "solver.coarse_to_fine");
  EXPECT_NE(std::string(coarse->what()).find("expected"), std::string::npos);
}

}  // namespace
}  // namespace iceplan
