// iceplan export end to end: every format from a solved plan, bad input as exit 2, and when a
// mission file already there is replaced.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "export/format_checks.hpp"
#include "export/plan_fixtures.hpp"
#include "iceplan/export.hpp"
#include "support/cli_runner.hpp"
#include "support/file_snapshot.hpp"

namespace {

namespace fs = std::filesystem;
using iceplan::testing::expect_loadable_by_qgroundcontrol;
using iceplan::testing::expect_valid_geojson;
using iceplan::testing::export_scratch_dir;
using iceplan::testing::items_with_command;
using iceplan::testing::kExportFixtures;
using iceplan::testing::kOfflinePlanDir;
using iceplan::testing::read_text;

using iceplan::testing::CliRun;
using iceplan::testing::run_cli;

const std::string kScenario =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/b09_uncertainty_1target.yaml";

TEST(ExportCli, SolvedPlanExportsToEveryFormat) {
  const fs::path out = fs::temp_directory_path() / "iceplan_export_test_cli_solve";
  fs::remove_all(out);
  const CliRun solve = run_cli("solve " + kScenario + " --quiet --out " + out.string() +
                               " --set geo.origin_lat_deg=75.0 --set geo.origin_lon_deg=-50.0");
  ASSERT_EQ(solve.exit_code, 0) << solve.output;
  for (const char* format : {"qgc", "wpl", "geojson", "kml"}) {
    const CliRun run = run_cli("export " + out.string() + " --format " + format);
    EXPECT_EQ(run.exit_code, 0) << format << ": " << run.output;
  }
  const nlohmann::json plan = nlohmann::json::parse(read_text(out / "mission.plan"));
  expect_loadable_by_qgroundcontrol(plan);
  expect_valid_geojson(nlohmann::json::parse(read_text(out / "mission.geojson")));
  EXPECT_EQ(read_text(out / "mission.waypoints").rfind("QGC WPL 110\n", 0), 0u);
  EXPECT_NE(read_text(out / "mission.kml").find("</kml>"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }

  const CliRun thinned =
      run_cli("export " + out.string() + " --format qgc --every 5 -o " + (out / "t.plan").string());
  ASSERT_EQ(thinned.exit_code, 0) << thinned.output;
  EXPECT_EQ(items_with_command(nlohmann::json::parse(read_text(out / "t.plan")), 16).size(), 7u);
  fs::remove_all(out);
}

TEST(ExportCli, BadInputExitsTwoWithAMessage) {
  const fs::path dir = export_scratch_dir("cli_bad");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv"}) {
    fs::copy_file(kOfflinePlanDir / file, dir / file);
  }
  // A summary without geo, as a scenario without a geo: section leaves it.
  nlohmann::json summary = nlohmann::json::parse(read_text(kOfflinePlanDir / "summary.json"));
  summary.erase("geo");
  std::ofstream(dir / "summary.json") << summary.dump(2);
  const std::string outdir = dir.string();

  const CliRun no_origin = run_cli("export " + outdir + " --format qgc");
  EXPECT_EQ(no_origin.exit_code, 2) << no_origin.output;
  EXPECT_NE(no_origin.output.find("--origin"), std::string::npos) << no_origin.output;
  EXPECT_NE(no_origin.output.find("geo:"), std::string::npos) << no_origin.output;
  EXPECT_FALSE(fs::exists(dir / "mission.plan"));

  const CliRun with_origin =
      run_cli("export " + outdir + " --format wpl --origin=-75.5,10,3 --altitude-m 80");
  EXPECT_EQ(with_origin.exit_code, 0) << with_origin.output;
  EXPECT_NE(read_text(dir / "mission.waypoints").find("\t-75.5\t10\t3\t1\n"), std::string::npos);

  struct Case {
    std::string args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"export " + outdir + " --format shapefile --origin=75,-50", "shapefile"},
      {"export " + outdir + " --format qgc --origin=95,-50", "latitude"},
      {"export " + outdir + " --format qgc --origin=75", "--origin"},
      {"export " + outdir + " --format qgc --origin=75,-50 --every 2 --tolerance-m 3",
       "--tolerance-m"},
      {"export " + outdir + " --format qgc --origin=75,-50 --tolerance-m 0", "--tolerance-m"},
      {"export " + outdir + " --format qgc --origin=75,-50 --every 0", "--every"},
      {"export /nonexistent/plan --format qgc --origin=75,-50", "/nonexistent/plan"},
      {"export " + kExportFixtures.string() + " --format qgc --origin=75,-50", "flown.csv"},
      {"export " + outdir + " --format qgc --origin=75,-50 -o /nonexistent/dir/m.plan",
       "/nonexistent/dir"},
  };
  for (const Case& c : cases) {
    const CliRun run = run_cli(c.args);
    EXPECT_EQ(run.exit_code, 2) << c.args << ": " << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << c.args << ": " << run.output;
  }
  EXPECT_FALSE(fs::exists(dir / "mission.plan"));
  fs::remove_all(dir);
}

TEST(ExportCli, ExistingOutputFileIsLeftAloneUnlessForced) {
  const fs::path dir = export_scratch_dir("cli_existing");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv", "summary.json"}) {
    fs::copy_file(kOfflinePlanDir / file, dir / file);
  }
  const fs::path users = dir / "users_mission.plan";
  std::ofstream(users) << "the user's own file\n";
  const std::string args =
      "export " + dir.string() + " --format qgc --origin=75,-50 -o " + users.string();

  const CliRun refused = run_cli(args);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(users.string()), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  EXPECT_EQ(read_text(users), "the user's own file\n");

  const CliRun forced = run_cli(args + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  expect_loadable_by_qgroundcontrol(nlohmann::json::parse(read_text(users)));

  // OUTDIR's own mission file is iceplan's: exporting again replaces it without --force.
  ASSERT_EQ(run_cli("export " + dir.string() + " --format wpl --origin=75,-50").exit_code, 0);
  EXPECT_EQ(run_cli("export " + dir.string() + " --format wpl --origin=75,-50").exit_code, 0);
  fs::remove_all(dir);
}

using iceplan::testing::snapshot_of;

// A plan directory copied by a user (no .iceplan-output): its mission.* are replaced only when
// iceplan wrote them, as -o FILE is; a directory iceplan wrote is iceplan's to rewrite.
TEST(ExportCli, MissionFileIceplanDidNotWriteIsLeftAloneUnlessForced) {
  const fs::path dir = export_scratch_dir("cli_users_mission");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv", "summary.json"}) {
    fs::copy_file(kOfflinePlanDir / file, dir / file);
  }
  std::ofstream(dir / "mission.plan") << "the user's own plan\n";
  const auto before = snapshot_of(dir);
  const std::string args = "export " + dir.string() + " --format qgc";
  const CliRun refused = run_cli(args);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find((dir / "mission.plan").string()), std::string::npos)
      << refused.output;
  EXPECT_NE(refused.output.find("--force"), std::string::npos) << refused.output;
  EXPECT_EQ(snapshot_of(dir), before);  // nothing written, the user's file unchanged

  const CliRun forced = run_cli(args + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  expect_loadable_by_qgroundcontrol(nlohmann::json::parse(read_text(dir / "mission.plan")));

  // The mission files iceplan wrote there it may replace; a record that is a link proves nothing.
  ASSERT_EQ(run_cli("export " + dir.string() + " --format kml").exit_code, 0);
  EXPECT_EQ(read_text(dir / ".iceplan-exports"), "mission.plan\nmission.kml\n");
  EXPECT_EQ(run_cli("export " + dir.string() + " --format kml").exit_code, 0);
  EXPECT_EQ(run_cli(args).exit_code, 0);
  fs::remove(dir / ".iceplan-exports");
  std::ofstream(dir / "list.txt") << "mission.kml\n";
  fs::create_symlink("list.txt", dir / ".iceplan-exports");
  const auto linked = snapshot_of(dir);
  const CliRun link = run_cli("export " + dir.string() + " --format kml");
  EXPECT_EQ(link.exit_code, 2) << link.output;
  EXPECT_NE(link.output.find(".iceplan-exports"), std::string::npos) << link.output;
  EXPECT_EQ(snapshot_of(dir), linked);
  fs::remove_all(dir);

  // An iceplan solve's directory has the marker: its mission files are iceplan's.
  const fs::path solved = export_scratch_dir("cli_solved_mission");
  fs::remove_all(solved);
  ASSERT_EQ(run_cli("solve " + kScenario + " --quiet --out " + solved.string() +
                    " --set geo.origin_lat_deg=75.0 --set geo.origin_lon_deg=-50.0")
                .exit_code,
            0);
  std::ofstream(solved / "mission.kml") << "written before, by whoever\n";
  EXPECT_EQ(run_cli("export " + solved.string() + " --format kml").exit_code, 0);
  EXPECT_NE(read_text(solved / "mission.kml").find("</kml>"), std::string::npos);
  EXPECT_FALSE(fs::exists(solved / ".iceplan-exports"));
  fs::remove_all(solved);
}

TEST(ExportCli, FlightAltitudeMustBeFiniteAndAtLeastTheMinimumNamingWhereItCameFrom) {
  const fs::path dir = export_scratch_dir("cli_altitude");
  for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv", "summary.json"}) {
    fs::copy_file(kOfflinePlanDir / file, dir / file);
  }
  const auto before = snapshot_of(dir);
  for (const char* altitude : {"nan", "inf", "0", "-50", "0.5"}) {
    const CliRun run = run_cli("export " + dir.string() + " --format qgc --altitude-m " + altitude);
    EXPECT_EQ(run.exit_code, 2) << altitude << ": " << run.output;
    EXPECT_NE(run.output.find("--altitude-m"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(">= 1"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("summary.json"), std::string::npos) << run.output;
  }
  EXPECT_EQ(snapshot_of(dir), before);
  EXPECT_EQ(run_cli("export " + dir.string() + " --format qgc --altitude-m 1").exit_code, 0);

  // The same bound on the altitude summary.json gives, named as summary.json's.
  nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  summary["geo"]["altitude_m"] = 0.0;
  std::ofstream(dir / "summary.json") << summary.dump(2);
  const CliRun from_summary = run_cli("export " + dir.string() + " --format kml");
  EXPECT_EQ(from_summary.exit_code, 2) << from_summary.output;
  EXPECT_NE(from_summary.output.find("summary.json: geo"), std::string::npos)
      << from_summary.output;
  EXPECT_FALSE(fs::exists(dir / "mission.kml"));
  fs::remove_all(dir);
}

}  // namespace
