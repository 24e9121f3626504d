// Reading a plan back from its output directory: offline, refined and online plans, and the
// partial directories that say what is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "export/plan_fixtures.hpp"
#include "iceplan/export.hpp"

namespace {

namespace fs = std::filesystem;
using iceplan::GeoMission;
using iceplan::GeoReference;
using iceplan::testing::expect_input_error;
using iceplan::testing::export_scratch_dir;
using iceplan::testing::kFlownPlanDir;
using iceplan::testing::kOfflinePlanDir;
using iceplan::testing::kRefinedPlanDir;
using iceplan::testing::read_text;

TEST(PlanDirectory, ReadsAnOfflinePlanWithInputsAndUncertainty) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kOfflinePlanDir.string());
  EXPECT_EQ(plan.scenario, "b09-uncertainty-1-target");
  EXPECT_EQ(plan.path_file, "waypoints.csv");
  ASSERT_EQ(plan.nodes.size(), 31u);
  EXPECT_EQ(plan.nodes[0].speed_mps, 11.2);
  EXPECT_EQ(plan.nodes[0].heading_rad, 1.0);
  EXPECT_EQ(plan.nodes[30].t_s, 30.0);
  EXPECT_EQ(plan.extra_columns, (std::vector<std::string>{"accel_mps2", "bank_rad", "U_berg-a"}));
  EXPECT_EQ(plan.nodes[0].extras, (std::vector<double>{3.0, -0.5235987755982988, 100.0}));
  ASSERT_EQ(plan.targets.size(), 1u);
  EXPECT_EQ(plan.targets[0].name, "berg-a");
  EXPECT_FALSE(plan.targets[0].drifts());
  ASSERT_TRUE(plan.geo.has_value());
  EXPECT_EQ(plan.geo->origin_lon_deg, -50.0);
}

// A refined mesh: waypoints.csv has summary.json's horizon.nodes rows, not segments + 1, at
// non-uniform times, and a mission is made from every node or from a thinned subset.
TEST(PlanDirectory, ReadsARefinedPlanAtItsOwnNodeTimes) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kRefinedPlanDir.string());
  ASSERT_EQ(plan.nodes.size(), 120u);
  double shortest = INFINITY, longest = 0.0;
  for (std::size_t j = 1; j < plan.nodes.size(); ++j) {
    const double step = plan.nodes[j].t_s - plan.nodes[j - 1].t_s;
    ASSERT_GT(step, 0.0) << j;
    shortest = std::min(shortest, step);
    longest = std::max(longest, step);
  }
  EXPECT_LT(shortest, 1.0);
  EXPECT_DOUBLE_EQ(longest, 2.0);
  EXPECT_DOUBLE_EQ(plan.nodes.back().t_s, 120.0);
  const iceplan::GeoReference geo = iceplan::resolve_geo_reference(plan, {});
  EXPECT_EQ(iceplan::make_geo_mission(plan, geo, {}).waypoints.size(), 120u);
  const GeoMission thinned = iceplan::make_geo_mission(plan, geo, {1, 2.0});
  EXPECT_LT(thinned.waypoints.size(), 120u);
  EXPECT_GE(thinned.waypoints.size(), 2u);
}

TEST(PlanDirectory, FallsBackToFlownCsvOfAnOnlineFlight) {
  const iceplan::ExportPlan plan = iceplan::read_plan_directory(kFlownPlanDir.string());
  EXPECT_EQ(plan.path_file, "flown.csv");
  EXPECT_EQ(plan.nodes.size(), 31u);
  EXPECT_EQ(plan.extra_columns, (std::vector<std::string>{"accel_mps2", "bank_rad", "U_berg-a"}));
  ASSERT_EQ(plan.targets.size(), 1u);
  EXPECT_TRUE(plan.targets[0].drifts());
  EXPECT_EQ(plan.geo->altitude_m, 120.0);
}

TEST(PlanDirectory, MissingOrPartialDirectoriesNameWhatIsWrong) {
  expect_input_error([] { iceplan::read_plan_directory("/nonexistent/plan"); },
                     {"/nonexistent/plan", "does not exist"});

  const fs::path only_summary = export_scratch_dir("only_summary");
  fs::copy_file(kOfflinePlanDir / "summary.json", only_summary / "summary.json");
  expect_input_error([&] { iceplan::read_plan_directory(only_summary.string()); },
                     {"waypoints.csv", "flown.csv"});

  const fs::path no_summary = export_scratch_dir("no_summary");
  fs::copy_file(kOfflinePlanDir / "waypoints.csv", no_summary / "waypoints.csv");
  expect_input_error([&] { iceplan::read_plan_directory(no_summary.string()); },
                     {"summary.json", "missing"});

  // A file cut short mid-row, as a copy interrupted halfway leaves it.
  const fs::path truncated = export_scratch_dir("truncated");
  fs::copy_file(kOfflinePlanDir / "summary.json", truncated / "summary.json");
  std::string waypoints = read_text(kOfflinePlanDir / "waypoints.csv");
  waypoints.resize(waypoints.size() - 30);
  std::ofstream(truncated / "waypoints.csv") << waypoints;
  expect_input_error([&] { iceplan::read_plan_directory(truncated.string()); },
                     {"waypoints.csv:32", "truncated"});

  // inputs.csv from a shorter run next to this run's waypoints.csv.
  const fs::path mixed = export_scratch_dir("mixed");
  for (const char* file : {"summary.json", "waypoints.csv"}) {
    fs::copy_file(kOfflinePlanDir / file, mixed / file);
  }
  std::ifstream inputs(kOfflinePlanDir / "inputs.csv");
  std::ofstream short_inputs(mixed / "inputs.csv");
  std::string line;
  for (int i = 0; i < 10 && std::getline(inputs, line); ++i) short_inputs << line << "\n";
  short_inputs.close();
  expect_input_error([&] { iceplan::read_plan_directory(mixed.string()); },
                     {"inputs.csv", "9 rows", "31"});

  const fs::path no_column = export_scratch_dir("no_column");
  fs::copy_file(kOfflinePlanDir / "summary.json", no_column / "summary.json");
  std::ofstream(no_column / "waypoints.csv") << "node,t_s,north_m,east_m,speed_mps\n0,0,0,0,11\n"
                                                "1,1,1,1,11\n";
  expect_input_error([&] { iceplan::read_plan_directory(no_column.string()); },
                     {"waypoints.csv", "heading_rad"});

  const fs::path bad_json = export_scratch_dir("bad_json");
  fs::copy_file(kOfflinePlanDir / "waypoints.csv", bad_json / "waypoints.csv");
  std::ofstream(bad_json / "summary.json") << "{\"scenario\": ";
  expect_input_error([&] { iceplan::read_plan_directory(bad_json.string()); },
                     {"summary.json", "JSON"});
  for (const fs::path& dir : {only_summary, no_summary, truncated, mixed, no_column, bad_json}) {
    fs::remove_all(dir);
  }
}

}  // namespace
