// iceplan solve and export of a team (uavs:): each UAV's file set and the team's summary, one
// mission per UAV at its own altitude with the shared geofence, and -o refused for a team.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

using iceplan::testing::CliRun;
using iceplan::testing::run_cli;

const std::string kTeamScenario =
    std::string(ICEPLAN_SOURCE_DIR) + "/tests/data/good_team_geo.yaml";

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// Every waypoint of a QGC mission at `altitude`, and more than ten of them.
void expect_waypoints_at(const nlohmann::json& mission, double altitude, const std::string& uav) {
  int waypoints = 0;
  for (const nlohmann::json& item : mission["mission"]["items"]) {
    if (item["command"].get<int>() != 16) continue;  // MAV_CMD_NAV_WAYPOINT
    ++waypoints;
    EXPECT_EQ(item["params"][6].get<double>(), altitude) << uav;
  }
  EXPECT_GT(waypoints, 10) << uav;
}

TEST(TeamCli, SolveWritesEachUavsFileSetAndTheTeamSummary) {
  const fs::path out = iceplan::testing::scratch_dir("team_cli_solve");
  const CliRun run = run_cli("solve " + kTeamScenario + " --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("3 of 3 targets observed"), std::string::npos) << run.output;
  for (const char* uav : {"alpha", "bravo"}) {
    for (const char* file : {"waypoints.csv", "inputs.csv", "uncertainty.csv", "simulation.csv",
                             "route.csv", "summary.json"}) {
      EXPECT_TRUE(fs::exists(out / uav / file)) << uav << "/" << file;
    }
  }
  const nlohmann::json team = read_json(out / "team_summary.json");
  EXPECT_TRUE(team["solved"].get<bool>());
  EXPECT_EQ(team["separation_m"].get<double>(), 25.0);
  EXPECT_EQ(team["uavs"].size(), 2u);
  EXPECT_EQ(team["team"]["observed"].get<int>(), 3);
  EXPECT_FALSE(team["team"]["separation_violated"].get<bool>());
  std::size_t observations = 0;
  for (const nlohmann::json& target : team["targets"]) observations += target["observed_by"].size();
  EXPECT_GE(observations, 3u);  // every target by at least one UAV
  // Each UAV's summary.json is a one-UAV plan's, at its own altitude.
  EXPECT_EQ(read_json(out / "alpha" / "summary.json")["geo"]["altitude_m"].get<double>(), 90.0);
  EXPECT_EQ(read_json(out / "bravo" / "summary.json")["geo"]["altitude_m"].get<double>(), 130.0);
}

TEST(TeamCli, ExportWritesOneMissionPerUavAtItsAltitudeWithTheSharedGeofence) {
  const fs::path out = iceplan::testing::scratch_dir("team_cli_export");
  ASSERT_EQ(run_cli("solve " + kTeamScenario + " --quiet --out " + out.string()).exit_code, 0);
  const CliRun run = run_cli("export " + out.string() + " --format qgc");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const auto& [uav, altitude] : {std::pair{"alpha", 90.0}, std::pair{"bravo", 130.0}}) {
    const fs::path plan = out / (std::string("mission_") + uav + ".plan");
    ASSERT_TRUE(fs::exists(plan)) << run.output;
    const nlohmann::json mission = read_json(plan);
    expect_waypoints_at(mission, altitude, uav);
    EXPECT_EQ(mission["geoFence"]["circles"].size(), 1u) << uav;  // the radio range, both
  }
  const CliRun one_file =
      run_cli("export " + out.string() + " --format qgc -o " + (out / "x.plan").string());
  EXPECT_EQ(one_file.exit_code, 2);
  EXPECT_NE(one_file.output.find("holds a team plan"), std::string::npos) << one_file.output;
  EXPECT_FALSE(fs::exists(out / "x.plan"));
}

// iceplan mpc of a team: each UAV's online file set, the team's summary of the flight, and a
// mission per UAV from its flown path.
TEST(TeamCli, MpcFliesTheTeamAndWritesEachUavsFlightAndTheTeamSummary) {
  const fs::path out = iceplan::testing::scratch_dir("team_cli_mpc");
  const std::string scenario = std::string(ICEPLAN_SOURCE_DIR) + "/tests/data/mpc/two_uavs.yaml";
  const CliRun run = run_cli("mpc " + scenario + " --quiet --out " + out.string() +
                             " --set 'mpc.inject_uav_failures_at_steps={bravo: [2]}'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("iceplan mpc: mpc-test-two-uavs (2 UAVs)"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("separation  closest"), std::string::npos) << run.output;
  for (const char* uav : {"alpha", "bravo"}) {
    for (const char* file :
         {"flown.csv", "open_loop.csv", "plans.csv", "mpc_log.csv", "summary.json"}) {
      EXPECT_TRUE(fs::exists(out / uav / file)) << uav << "/" << file;
    }
  }
  const nlohmann::json team = read_json(out / "team_summary.json");
  EXPECT_EQ(team["command"], "mpc");
  EXPECT_EQ(team["status"], "Flight_Completed");
  EXPECT_EQ(team["steps"].get<int>(), 7);
  EXPECT_EQ(team["uavs"][1]["name"], "bravo");
  EXPECT_EQ(team["uavs"][1]["plans_lost"].get<int>(), 1);
  EXPECT_EQ(team["uavs"][1]["fallbacks_previous_plan"].get<int>(), 1);
  EXPECT_EQ(team["uavs"][0]["plans_lost"].get<int>(), 0);
  EXPECT_EQ(team["inject_uav_failures_at_steps"]["bravo"][0].get<int>(), 2);
  EXPECT_FALSE(team["team"]["separation_violated"].get<bool>());
  EXPECT_EQ(team["targets"].size(), 4u);
  EXPECT_EQ(read_json(out / "bravo" / "summary.json")["command"], "mpc");

  const CliRun exported = run_cli("export " + out.string() + " --format qgc");
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  for (const auto& [uav, altitude] : {std::pair{"alpha", 120.0}, std::pair{"bravo", 150.0}}) {
    expect_waypoints_at(read_json(out / (std::string("mission_") + uav + ".plan")), altitude, uav);
  }
}

}  // namespace
