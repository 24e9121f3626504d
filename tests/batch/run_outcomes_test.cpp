// What becomes of runs that do not solve: a failed solve is recorded and the batch exits 3; a
// crash or an unreadable summary.json is recorded with why, and the batch goes on.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "batch/batch_fixtures.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::batch_scratch_dir;
using testing::cell;
using testing::CliRun;
using testing::FakeBatch;
using testing::kSweepDir;
using testing::read_json;
using testing::read_summary;
using testing::read_text;
using testing::run_cli;

TEST(Batch, FailedRunIsRecordedAndTheBatchExitsThree) {
  const fs::path out = batch_scratch_dir("fail");
  const CliRun run = run_cli("batch " + kSweepDir + "/fail.sweep.yaml --jobs 2 --out " +
                             out.string() + " --sort iterations:desc");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(cell(table, 0, "max_iter"), "3000");
  EXPECT_EQ(cell(table, 0, "outcome"), "solved");
  EXPECT_EQ(cell(table, 1, "max_iter"), "1");
  EXPECT_EQ(cell(table, 1, "outcome"), "failed");
  EXPECT_EQ(cell(table, 1, "exit_code"), "3");
  EXPECT_EQ(cell(table, 1, "status"), "Maximum_Iterations_Exceeded");
  EXPECT_EQ(cell(table, 1, "iterations"), "1");
  const std::string md = read_text(out / "summary.md");
  EXPECT_NE(md.find("### run 1: `max_iter=1`: failed (exit code 3, Maximum_Iterations_Exceeded)"),
            std::string::npos)
      << md;
  // Sorted by iterations, most first: the solved run's row comes before the failed one's.
  EXPECT_LT(md.find("| 0 | max_iter=3000 |"), md.find("| 1 | max_iter=1 |"));
  fs::remove_all(out);
}

TEST(Batch, CrashedRunsAreRecordedAndTheBatchGoesOn) {
  // Dies of a signal on one run and cannot write on the other.
  const FakeBatch batch("crash", R"(#!/bin/sh
echo "about to crash" >&2
case "$*" in *segments=15*) kill -SEGV $$ ;; esac
exit 2
)");
  int reported = 0;
  const BatchResult result = batch.run([&](const BatchProgress& p) { reported += p.run ? 1 : 0; });
  EXPECT_EQ(result.runs, 4);
  EXPECT_EQ(result.solved, 0);
  EXPECT_EQ(reported, 4);
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "outcome"), "error");  // exit 2, no summary.json
  EXPECT_EQ(cell(table, 0, "exit_code"), "2");
  EXPECT_EQ(cell(table, 1, "outcome"), "crashed");
  EXPECT_EQ(cell(table, 1, "signal"), "SIGSEGV");
  EXPECT_EQ(cell(table, 1, "exit_code"), "");
  EXPECT_EQ(cell(table, 1, "iterations"), "");
  const nlohmann::json record = read_json(batch.run_dir(1) / "run.json");
  EXPECT_EQ(record["stderr_tail"], "about to crash\n");
  EXPECT_NE(read_text(batch.dir / "out" / "summary.md").find("about to crash"), std::string::npos);
}

TEST(Batch, AnUnreadableSummaryIsRecordedWithWhyAndMergeRefusesIt) {
  // Exits 0 with a summary.json cut short, as a full disk could leave it.
  const FakeBatch batch("cut_summary", R"(#!/bin/sh
printf '{"status": "Solve_Succeeded", "solved": tr' > "$5/summary.json"
exit 0
)");
  const BatchResult result = batch.run();
  EXPECT_EQ(result.solved, 0);
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "outcome"), "error");
  const nlohmann::json record = read_json(batch.run_dir(0) / "run.json");
  const std::string error = record.value("summary_error", std::string());
  EXPECT_NE(error.find((batch.run_dir(0) / "summary.json").string()), std::string::npos) << error;
  EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
  EXPECT_NE(error.find("line 1"), std::string::npos) << error;
  EXPECT_NE(read_text(batch.dir / "out" / "summary.md").find("could not be read"),
            std::string::npos);

  // Merging the directory reads those files as outside data: exit 2 naming the one that broke.
  const fs::path merged = batch.dir / "merged";
  const CliRun merge =
      run_cli("batch merge " + (batch.dir / "out").string() + " --out " + merged.string());
  EXPECT_EQ(merge.exit_code, 2) << merge.output;
  EXPECT_NE(merge.output.find("summary.json: not valid JSON"), std::string::npos) << merge.output;
  EXPECT_FALSE(fs::exists(merged));
}

}  // namespace
}  // namespace iceplan
