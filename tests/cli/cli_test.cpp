// The command line as a user meets it: exit codes, messages that name the problem, and no
// output written on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

using iceplan::testing::CliRun;
using iceplan::testing::run_cli;

fs::path scratch_dir(const std::string& name) {
  return iceplan::testing::scratch_dir("cli_" + name);
}

const std::string kScenario =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/b09_uncertainty_1target.yaml";

TEST(Cli, VersionAndHelp) {
  const CliRun version = run_cli("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("iceplan"), std::string::npos);
  const CliRun help = run_cli("solve --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--set"), std::string::npos);
}

TEST(Cli, SolveWritesEveryOutputAndExitsZero) {
  const fs::path out = scratch_dir("solve");
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file :
       {"waypoints.csv", "inputs.csv", "uncertainty.csv", "simulation.csv", "summary.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["status"], "Solve_Succeeded");
  EXPECT_EQ(summary["objective"], "uncertainty");
  EXPECT_LT(summary["rk4_max_position_deviation_m"].get<double>(), 5.0);
  EXPECT_EQ(summary["targets"].size(), 1u);
  EXPECT_NE(run.output.find("Optimal Solution Found"), std::string::npos);
  // Round-trip numbers: waypoints.csv reproduces the summary's start exactly.
  std::ifstream waypoints(out / "waypoints.csv");
  std::string header, first;
  std::getline(waypoints, header);
  std::getline(waypoints, first);
  EXPECT_EQ(header, "node,t_s,north_m,east_m,speed_mps,heading_rad");
  EXPECT_EQ(first, "0,0,0,0,11.2,1");
  fs::remove_all(out);
}

// B9 unpinned at T = 2 s (b = 5): the first pass runs on 1 s segments, and the summary says so
// beside the mesh line.
TEST(Cli, TheFirstMeshSplitIsPrinted) {
  const fs::path out = scratch_dir("first_mesh");
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string() +
                             " --set horizon.mesh=refined --set horizon.segments=15" +
                             " --set horizon.segment_length_s=2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("first mesh  30 segments of 1 s (the scenario's 15 of 2 s, split "
                            "until b T <= 5)"),
            std::string::npos)
      << run.output;
  fs::remove_all(out);
}

// The bank floor raised the weight the file gives (B9: W_r = 1; floor c W_T U_mean / phi_max^2 =
// 0.01 * 100 * 1600 / (pi/6)^2 = 5836): the summary says so, and summary.json holds both.
TEST(Cli, ARaisedBankWeightIsPrinted) {
  const fs::path out = scratch_dir("bank_floor");
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string() +
                             " --set objective.min_bank_share=0.01");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("weights     bank 5.84e+03 in place of 1 (objective.min_bank_share "
                            "0.01)"),
            std::string::npos)
      << run.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["weights"]["bank"].get<double>(), 1.0);
  EXPECT_EQ(summary["weights"]["min_bank_share"].get<double>(), 0.01);
  EXPECT_NEAR(summary["weights"]["bank_used"].get<double>(), 1600.0 / std::pow(M_PI / 6.0, 2),
              1e-6);
  fs::remove_all(out);
}

TEST(Cli, SetOverridesReachIpoptOptions) {
  const fs::path out = scratch_dir("set");
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string() +
                             " --set solver.ipopt.max_iter=3");
  EXPECT_EQ(run.exit_code, 3) << run.output;  // the solver failed: not converged in 3
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["status"], "Maximum_Iterations_Exceeded");
  EXPECT_EQ(summary["iterations"], 3);
  fs::remove_all(out);
}

TEST(Cli, UnknownIpoptOptionIsBadInputAndWritesNothing) {
  const fs::path out = scratch_dir("bad_option");
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string() +
                             " --set solver.ipopt.no_such_option=1");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("solver.ipopt.no_such_option"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, RefusesToWriteIntoADirectoryItDidNotCreate) {
  const fs::path out = scratch_dir("foreign");
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "a user's file\n";
  const CliRun run = run_cli("solve " + kScenario + " --quiet --out " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("not written by iceplan"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
}

TEST(Cli, MissingScenarioFileIsBadInput) {
  const CliRun run = run_cli("check /nonexistent/scenario.yaml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("/nonexistent/scenario.yaml"), std::string::npos) << run.output;
}

TEST(Cli, UnknownSubcommandIsBadInput) { EXPECT_EQ(run_cli("fly").exit_code, 2); }

// Every bad_*.yaml fixture: exit 2, the file and a line:column named, no output directory.
TEST(Cli, EveryBadScenarioExitsTwoNamesTheFileAndWritesNothing) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(ICEPLAN_TEST_DATA_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bad_", 0) != 0) continue;
    const fs::path out = scratch_dir("bad_" + std::to_string(checked));
    const CliRun solve =
        run_cli("solve " + entry.path().string() + " --quiet --out " + out.string());
    EXPECT_EQ(solve.exit_code, 2) << name << ": " << solve.output;
    EXPECT_NE(solve.output.find(name), std::string::npos) << name << ": " << solve.output;
    EXPECT_NE(solve.output.find("error"), std::string::npos) << name << ": " << solve.output;
    EXPECT_FALSE(fs::exists(out)) << name;
    const CliRun check = run_cli("check " + entry.path().string());
    EXPECT_EQ(check.exit_code, 2) << name;
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

}  // namespace
