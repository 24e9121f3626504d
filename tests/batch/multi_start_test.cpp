// solver.starts: k starts solved in child processes and the best plan kept, written as a single
// solve writes its own; the choice itself; bad counts; the online planner leaves it alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "batch/multi_start.hpp"
#include "iceplan/batch.hpp"
#include "support/cli_runner.hpp"
#include "support/file_snapshot.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;

// B3: a row whose starts end in local optima far apart (docs/benchmarks/2026-12-16-multi-start.md).
const std::string kRowB3 =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/b03_quadratic_1target_t2.yaml";

nlohmann::json read_summary_json(const fs::path& dir) {
  return nlohmann::json::parse(testing::text_of(dir / "summary.json"));
}

fs::path scratch(const std::string& name) { return testing::scratch_dir("multi_start_" + name); }

StartOutcome start(int index, bool passed, std::optional<double> objective) {
  StartOutcome outcome;
  outcome.index = index;
  outcome.passed = passed;
  outcome.objective_value = objective;
  if (objective) outcome.status = passed ? "Solve_Succeeded" : "Maximum_Iterations_Exceeded";
  return outcome;
}

TEST(ChooseStart, LowestObjectiveAmongThoseThatPassed) {
  EXPECT_EQ(choose_start({start(0, true, 5.0), start(1, false, 1.0), start(2, true, 3.0)}), 2);
  EXPECT_EQ(choose_start({start(0, true, 3.0), start(1, true, 3.0), start(2, true, 4.0)}), 0);
  EXPECT_EQ(choose_start({start(0, true, 4.0), start(1, true, 3.0), start(2, true, 3.0)}), 1);
}

TEST(ChooseStart, NonePassedKeepsTheFirstThatReported) {
  EXPECT_EQ(choose_start({start(0, false, 9.0), start(1, false, 1.0)}), 0);
  EXPECT_EQ(choose_start({start(0, false, std::nullopt), start(1, false, 2.0)}), 1);
  EXPECT_EQ(choose_start({start(0, false, std::nullopt), start(1, false, std::nullopt)}), -1);
}

TEST(MultiStart, KeepsTheBestOfItsStartsAndWritesItsPlan) {
  const fs::path out = scratch("best");
  const CliRun run =
      run_cli("solve " + kRowB3 + " --quiet --set solver.starts=3 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json summary = read_summary_json(out);
  const nlohmann::json& starts = summary.at("starts");
  EXPECT_EQ(starts.at("count"), 3);
  ASSERT_EQ(starts.at("runs").size(), 3u);
  const int kept = starts.at("kept");
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& entry = starts.at("runs")[i];
    EXPECT_EQ(entry.at("index"), i);
    EXPECT_EQ(entry.at("initial_guess"), i == 0 ? "straight" : "turn");
    if (entry.at("passed")) best = std::min(best, entry.at("objective_value").get<double>());
  }
  EXPECT_EQ(starts.at("runs")[kept].at("objective_value").get<double>(), best);
  EXPECT_EQ(summary.at("objective_value").get<double>(), best);
  EXPECT_EQ(summary.at("iterations"), starts.at("runs")[kept].at("iterations"));
  EXPECT_NE(run.output.find("kept " + std::to_string(kept)), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("wrote       " + out.string() + "/"), std::string::npos);

  // The outputs are the kept start's, as a single solve from that start writes them.
  const fs::path alone = scratch("best_alone");
  ASSERT_EQ(run_cli("solve " + kRowB3 + " --quiet --start-index " + std::to_string(kept) +
                    " --out " + alone.string())
                .exit_code,
            0);
  for (const char* file : {"waypoints.csv", "inputs.csv", "simulation.csv"}) {
    EXPECT_EQ(testing::text_of(out / file), testing::text_of(alone / file)) << file;
  }
  const nlohmann::json alone_summary = read_summary_json(alone);
  EXPECT_EQ(alone_summary.at("objective_value"), summary.at("objective_value"));
  EXPECT_FALSE(alone_summary.contains("starts"));

  // Deterministic: the same file gives the same kept plan.
  const fs::path again = scratch("best_again");
  ASSERT_EQ(run_cli("solve " + kRowB3 + " --quiet --set solver.starts=3 --out " + again.string())
                .exit_code,
            0);
  EXPECT_EQ(read_summary_json(again).at("starts").at("kept"), kept);
  EXPECT_EQ(testing::text_of(again / "waypoints.csv"), testing::text_of(out / "waypoints.csv"));
}

TEST(MultiStart, AllStartsFailingReportsAFailedSolve) {
  const fs::path out = scratch("failing");
  const CliRun run =
      run_cli("solve " + kRowB3 + " --quiet --set solver.starts=2 --set solver.max_iter=3 --out " +
              out.string());
  EXPECT_EQ(run.exit_code, 3) << run.output;
  const nlohmann::json summary = read_summary_json(out);
  EXPECT_FALSE(summary.at("solved"));
  EXPECT_EQ(summary.at("status"), "Maximum_Iterations_Exceeded");
  EXPECT_EQ(summary.at("starts").at("kept"), 0);
  for (const nlohmann::json& entry : summary.at("starts").at("runs")) {
    EXPECT_FALSE(entry.at("passed"));
    EXPECT_EQ(entry.at("exit_code"), 3);
  }
  EXPECT_TRUE(fs::exists(out / "waypoints.csv"));
}

TEST(MultiStart, BadCountsAreExit2NamingTheKey) {
  for (const char* bad : {"0", "-2", "17", "100000"}) {
    const fs::path out = scratch("bad");
    const CliRun run =
        run_cli("solve " + kRowB3 + " --set solver.starts=" + bad + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << bad;
    EXPECT_NE(
        run.output.find("solver.starts: expected an integer in [1, 16], got " + std::string(bad)),
        std::string::npos)
        << run.output;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

TEST(MultiStart, OnlinePlannerIgnoresItAndSaysSo) {
  const std::string scenario = std::string(ICEPLAN_TEST_DATA_DIR) + "/mpc/still_air.yaml";
  const fs::path single = scratch("mpc_single"), starts = scratch("mpc_starts");
  ASSERT_EQ(run_cli("mpc " + scenario + " --quiet --out " + single.string()).exit_code, 0);
  const CliRun run =
      run_cli("mpc " + scenario + " --quiet --set solver.starts=4 --out " + starts.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("solver.starts = 4 ignored"), std::string::npos) << run.output;
  EXPECT_EQ(testing::text_of(starts / "flown.csv"), testing::text_of(single / "flown.csv"));
  EXPECT_EQ(testing::text_of(starts / "plans.csv"), testing::text_of(single / "plans.csv"));
}

}  // namespace
}  // namespace iceplan
