// A whole batch through the CLI: its summary has a row per run matching each run's summary.json,
// zone and vessel columns only where there are zones and a vessel, the same table whatever the
// number of jobs; and summary.csv quotes only what needs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/batch_fixtures.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::batch_scratch_dir;
using testing::cell;
using testing::CliRun;
using testing::kSmallSweep;
using testing::kSweepDir;
using testing::number;
using testing::read_json;
using testing::read_summary;
using testing::read_text;
using testing::run_cli;
using testing::without_timing;

TEST(Batch, SummaryHasOneRowPerRunMatchingEachRunsSummaryJson) {
  const fs::path out = batch_scratch_dir("small");
  const CliRun run = run_cli("batch " + kSmallSweep + " --jobs 2 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 4u);
  for (const auto& row : table.rows) ASSERT_EQ(row.size(), table.columns.size());
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(cell(table, r, "run"), std::to_string(r));
    const fs::path run_dir = out / cell(table, r, "run_dir");
    const nlohmann::json s = read_json(run_dir / "summary.json");
    EXPECT_EQ(cell(table, r, "objective"), s["objective"].get<std::string>());
    EXPECT_EQ(cell(table, r, "kind"), s["objective"].get<std::string>());
    EXPECT_EQ(std::stoi(cell(table, r, "segments")), s["horizon"]["segments"].get<int>());
    EXPECT_EQ(cell(table, r, "outcome"), "solved");
    EXPECT_EQ(cell(table, r, "exit_code"), "0");
    EXPECT_EQ(cell(table, r, "status"), s["status"].get<std::string>());
    EXPECT_EQ(std::stoi(cell(table, r, "iterations")), s["iterations"].get<int>());
    // Round-trip numbers: the very same doubles.
    for (const char* key : {"objective_value", "rk4_max_position_deviation_m", "accel_effort_m2ps4",
                            "bank_effort_rad2", "path_length_m"}) {
      EXPECT_EQ(number(table, r, key), s[key].get<double>()) << key;
    }
    EXPECT_EQ(number(table, r, "weight_accel"), s["weights"]["accel"].get<double>());
    const nlohmann::json& t = s["targets"][0];
    EXPECT_EQ(number(table, r, "berg-a/min_distance_m"), t["min_distance_m"].get<double>());
    EXPECT_EQ(number(table, r, "berg-a/min_distance_t_s"), t["min_distance_t_s"].get<double>());
    EXPECT_EQ(std::stoi(cell(table, r, "berg-a/overflights")), t["overflights"].get<int>());
    EXPECT_EQ(number(table, r, "berg-a/uncertainty_integral_s"),
              t["uncertainty_integral"].get<double>());
    EXPECT_EQ(number(table, r, "berg-a/uncertainty_final"), t["uncertainty_final"].get<double>());
    EXPECT_EQ(number(table, r, "uncertainty_integral_total_s"),
              t["uncertainty_integral"].get<double>());
    EXPECT_EQ(number(table, r, "solve_wall_ms"),
              std::round(s["wall_time_s"].get<double>() * 1e6) / 1e3);
    EXPECT_TRUE(fs::exists(run_dir / "waypoints.csv"));
    EXPECT_TRUE(fs::exists(run_dir / "stderr.txt"));
    const nlohmann::json record = read_json(run_dir / "run.json");
    EXPECT_EQ(record["exit_code"], 0);
    EXPECT_EQ(record["outcome"], "solved");
  }
  // The uncertainty runs are scored by the same model as the quadratic ones: the scenario's
  // (k = 0.05), whatever the objective; the yardstick is present for every run.
  EXPECT_EQ(cell(table, 0, "kind"), "quadratic");
  EXPECT_FALSE(cell(table, 0, "uncertainty_final_total").empty());
  // summary.md: the same rows as a Markdown table.
  const std::string md = read_text(out / "summary.md");
  EXPECT_NE(md.find("| run | run_dir | kind | segments |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | kind=uncertainty_segments=15 |"), std::string::npos) << md;
  fs::remove_all(out);
}

TEST(Batch, ZoneAndVesselColumnsMatchEachRunsSummaryJson) {
  const fs::path out = batch_scratch_dir("zones");
  const CliRun run =
      run_cli("batch " + kSweepDir + "/zones.sweep.yaml --jobs 2 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 2u);
  // After the per-target columns: the zone's two, then the distance to the vessel.
  const std::vector<std::string> tail(table.columns.end() - 3, table.columns.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"zone_floe_min_clearance_m", "zone_floe_violated",
                                            "final_vessel_distance_m"}));
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(table.rows[r].size(), table.columns.size());
    EXPECT_EQ(cell(table, r, "outcome"), "solved");
    const nlohmann::json s = read_json(out / cell(table, r, "run_dir") / "summary.json");
    const nlohmann::json& zone = s["zones"][0];
    const double clearance = number(table, r, "zone_floe_min_clearance_m");
    EXPECT_EQ(clearance, zone["min_clearance_m"].get<double>());
    EXPECT_EQ(cell(table, r, "zone_floe_violated"), "false");
    // The plan keeps the margin; the flown path at least stays out of the real circle, and
    // no farther from it than the start (sqrt(2) 30 m from its centre).
    EXPECT_GT(clearance, 0.0);
    EXPECT_LT(clearance, std::sqrt(2.0) * 30.0 - zone["radius_m"].get<double>());
    const double final_distance = number(table, r, "final_vessel_distance_m");
    EXPECT_EQ(final_distance, s["recovery"]["final_distance_m"].get<double>());
    EXPECT_GE(final_distance, 0.0);
    EXPECT_LE(final_distance, 90.0 + 0.5);  // within the recovery radius (RK4 tolerance)
  }
  // The sweep sorts summary.md by the zone's clearance (check_sort_metric knows the column).
  const std::string md = read_text(out / "summary.md");
  EXPECT_NE(md.find("sorted by `zone_floe_min_clearance_m`"), std::string::npos) << md;
  EXPECT_NE(md.find("| zone_floe_min_clearance_m | zone_floe_violated | final_vessel_distance_m |"),
            std::string::npos)
      << md;
  fs::remove_all(out);
}

// A batch without zones or a vessel has none of their columns.
TEST(Batch, NoZoneOrVesselColumnsWithoutThem) {
  std::vector<nlohmann::json> records = {
      {{"targets", {"berg-a"}}},
      {{"targets", {"berg-a"}}, {"zones", nlohmann::json::array()}, {"vessel", false}}};
  std::vector<const nlohmann::json*> pointers = {&records[0], &records[1]};
  for (const std::string& column : table_columns({}, pointers)) {
    EXPECT_EQ(column.rfind("zone_", 0), std::string::npos) << column;
    EXPECT_NE(column, "final_vessel_distance_m");
  }
  records[1]["zones"] = {"floe", 7};  // not a name: ignored
  records[1]["vessel"] = true;
  const std::vector<std::string> columns = table_columns({}, pointers);
  const std::vector<std::string> tail(columns.end() - 3, columns.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"zone_floe_min_clearance_m", "zone_floe_violated",
                                            "final_vessel_distance_m"}));
}

TEST(Batch, JobsDoNotChangeTheSummary) {
  const fs::path one = batch_scratch_dir("jobs1");
  const fs::path two = batch_scratch_dir("jobs2");
  const CliRun a = run_cli("batch " + kSmallSweep + " --jobs 1 --out " + one.string());
  const CliRun b = run_cli("batch " + kSmallSweep + " --jobs 2 --out " + two.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const SummaryTable x = read_summary(one);
  const SummaryTable y = read_summary(two);
  EXPECT_EQ(x.columns, y.columns);
  EXPECT_EQ(without_timing(x).rows, without_timing(y).rows);
  EXPECT_EQ(x.rows.size(), 4u);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(SummaryCsv, QuotesOnlyWhatNeedsIt) {
  SummaryTable table;
  table.columns = {"a", "b"};
  table.rows = {{"1", "x,y"}, {"say \"hi\"", ""}};
  const std::string text = to_csv(table);
  EXPECT_EQ(text, "a,b\n1,\"x,y\"\n\"say \"\"hi\"\"\",\n");
  const SummaryTable back = parse_csv(text, "summary.csv");
  EXPECT_EQ(back.columns, table.columns);
  EXPECT_EQ(back.rows, table.rows);
}

}  // namespace
}  // namespace iceplan
