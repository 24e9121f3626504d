// Every bad scenario fixture of tests/data/: a ScenarioError naming the file, line, column and
// key, and what was expected.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "iceplan/errors.hpp"
#include "iceplan/scenario.hpp"
#include "scenario/scenario_fixtures.hpp"

namespace iceplan {
namespace {

using testing::data_path;
using testing::error_of;

struct BadFile {
  const char* file;
  int line;
  int column;
  const char* key;
  const char* expected;
};

std::ostream& operator<<(std::ostream& out, const BadFile& bad) { return out << bad.file; }

class BadScenarioFile : public ::testing::TestWithParam<BadFile> {};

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
    ::testing::Values(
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
                "expected a map with keys segments, segment_length_s, mesh, max_deviation_m, "
                "max_refinement_passes (required key is missing)"},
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
                "expected a name of letters, digits, '_', '.' and '-', not dots alone, got 'my "
                "scenario'"}),
    [](const ::testing::TestParamInfo<BadFile>& fixture) {
      const std::string file = fixture.param.file;
      return file.substr(0, file.find('.'));  // the test name is the fixture's name
    });

}  // namespace
}  // namespace iceplan
