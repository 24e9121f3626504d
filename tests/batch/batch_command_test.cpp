// iceplan batch's arguments: --objectives all runs a scenario under every kind; a scenario
// without --objectives, a bad shard, sort metric, job count or radius is bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "batch/batch_fixtures.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::batch_scratch_dir;
using testing::cell;
using testing::CliRun;
using testing::kBase;
using testing::kSmallSweep;
using testing::number;
using testing::read_summary;
using testing::run_cli;

TEST(Batch, ObjectivesAllRunsTheScenarioUnderEveryKind) {
  const fs::path out = batch_scratch_dir("objectives");
  const CliRun run = run_cli("batch " + kBase + " --objectives all --jobs 2 --out " + out.string() +
                             " --sort uncertainty_integral_total_s");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "kind"), "quadratic");
  EXPECT_EQ(cell(table, 1, "weight_accel"), "100");   // norm: thesis 10, 100, 1
  EXPECT_EQ(cell(table, 2, "weight_target"), "100");  // exponential: 100, 1, 1
  EXPECT_EQ(cell(table, 3, "weight_bank"), "0.1");    // uncertainty: 10, 1, 0.1
  fs::remove_all(out);
}

TEST(Batch, ScenarioWithoutObjectivesAndBadArgumentsAreBadInput) {
  const CliRun scenario = run_cli("batch " + kBase);
  EXPECT_EQ(scenario.exit_code, 2) << scenario.output;
  EXPECT_NE(scenario.output.find("--objectives"), std::string::npos) << scenario.output;
  EXPECT_EQ(run_cli("batch " + kSmallSweep + " --shard 3/2").exit_code, 2);
  const CliRun sort = run_cli("batch " + kSmallSweep + " --sort no_such_metric --out " +
                              batch_scratch_dir("never").string());
  EXPECT_EQ(sort.exit_code, 2) << sort.output;
  EXPECT_NE(sort.output.find("uncertainty_integral_total_s"), std::string::npos) << sort.output;
  EXPECT_FALSE(fs::exists(batch_scratch_dir("never")));
}

// CLI11's own check answered `--jobs 0` with "Value 0 not in range 0.000000 to 1797...".
TEST(Batch, JobsZeroIsBadInputSayingWhatIsExpected) {
  const fs::path out = batch_scratch_dir("jobs_zero");
  for (const char* jobs : {"0", "-2", "two"}) {
    const CliRun run =
        run_cli("batch " + kSmallSweep + " --jobs " + jobs + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("--jobs"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("expected a whole number >= 1"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("not in range"), std::string::npos) << run.output;
  }
  const CliRun radius =
      run_cli("batch " + kSmallSweep + " --overflight-radius-m 0 --out " + out.string());
  EXPECT_EQ(radius.exit_code, 2) << radius.output;
  EXPECT_NE(radius.output.find("--overflight-radius-m: expected a radius in metres > 0"),
            std::string::npos)
      << radius.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace iceplan
