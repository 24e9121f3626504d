// Shards of a batch (--shard i/n): merged, they equal the unsharded batch; merge refuses a
// directory with a bad manifest; --list prints a shard's runs without running them.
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
using testing::kSmallSweep;
using testing::read_json;
using testing::read_summary;
using testing::read_text;
using testing::run_cli;
using testing::without_timing;
using testing::write_file;

TEST(Batch, MergedShardsEqualTheUnshardedSummary) {
  const fs::path whole = batch_scratch_dir("whole");
  const fs::path s1 = batch_scratch_dir("shard1");
  const fs::path s2 = batch_scratch_dir("shard2");
  const fs::path merged = batch_scratch_dir("merged");
  ASSERT_EQ(run_cli("batch " + kSmallSweep + " --jobs 2 --out " + whole.string()).exit_code, 0);
  const CliRun first =
      run_cli("batch " + kSmallSweep + " --shard 1/2 --jobs 1 --out " + s1.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_EQ(
      run_cli("batch " + kSmallSweep + " --shard 2/2 --jobs 1 --out " + s2.string()).exit_code, 0);
  // Shard 1/2 holds runs 0 and 2.
  const SummaryTable part = read_summary(s1);
  ASSERT_EQ(part.rows.size(), 2u);
  EXPECT_EQ(cell(part, 0, "run"), "0");
  EXPECT_EQ(cell(part, 1, "run"), "2");

  const CliRun merge =
      run_cli("batch merge " + s2.string() + " " + s1.string() + " --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  const SummaryTable x = read_summary(whole);
  const SummaryTable y = read_summary(merged);
  EXPECT_EQ(x.columns, y.columns);
  EXPECT_EQ(without_timing(x).rows, without_timing(y).rows);
  EXPECT_TRUE(fs::exists(merged / "kind=quadratic_segments=15" / "waypoints.csv"));
  EXPECT_EQ(read_json(merged / "batch.json"), read_json(whole / "batch.json"));

  // A shard alone is missing runs; a shard twice has runs twice.
  const fs::path bad = batch_scratch_dir("merged_bad");
  const CliRun partial = run_cli("batch merge " + s1.string() + " --out " + bad.string());
  EXPECT_EQ(partial.exit_code, 2) << partial.output;
  EXPECT_NE(partial.output.find("2 of 4 runs"), std::string::npos) << partial.output;
  const CliRun twice =
      run_cli("batch merge " + s1.string() + " " + s1.string() + " --out " + bad.string());
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  const CliRun allowed = run_cli("batch merge " + s1.string() + " --partial --out " + bad.string());
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_EQ(read_summary(bad).rows.size(), 2u);

  // A shard run with another --set is a shard of another sweep.
  const fs::path other = batch_scratch_dir("shard2_other_set");
  ASSERT_EQ(run_cli("batch " + kSmallSweep + " --shard 2/2 --jobs 1 --set solver.max_iter=2999" +
                    " --out " + other.string())
                .exit_code,
            0);
  const CliRun mixed =
      run_cli("batch merge " + s1.string() + " " + other.string() + " --out " + bad.string());
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("--set"), std::string::npos) << mixed.output;

  // A user's directory as --out: refused, nothing in it touched.
  const fs::path mine = batch_scratch_dir("merge_users_dir");
  write_file(mine / "notes.txt", "mine\n");
  const CliRun users =
      run_cli("batch merge " + s1.string() + " " + s2.string() + " --out " + mine.string());
  EXPECT_EQ(users.exit_code, 2) << users.output;
  EXPECT_NE(users.output.find("not written by iceplan"), std::string::npos) << users.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(mine), fs::directory_iterator()), 1);
  EXPECT_EQ(read_text(mine / "notes.txt"), "mine\n");
  for (const fs::path& dir : {whole, s1, s2, merged, bad, other, mine}) fs::remove_all(dir);
}

TEST(Batch, MergeOfADirectoryWithABadManifestIsBadInput) {
  const fs::path dir = batch_scratch_dir("bad_manifest");
  write_file(dir / "batch.json", R"({"runs": [{"index": 0, "name": "../escape"}], "axes": [],
"shard": {"index": 1, "count": 1}})");
  const CliRun run = run_cli("batch merge " + dir.string() + " --out " + (dir / "m").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("batch.json: expected runs of {index, name}"), std::string::npos)
      << run.output;
  write_file(dir / "batch.json", "[1, 2]");
  EXPECT_EQ(run_cli("batch merge " + dir.string() + " --out " + (dir / "m").string()).exit_code, 2);
  write_file(dir / "batch.json", "{\"runs\": [\n  {\"index\": 1e4000}");
  const CliRun broken = run_cli("batch merge " + dir.string() + " --out " + (dir / "m").string());
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_NE(broken.output.find("batch.json: not valid JSON"), std::string::npos) << broken.output;
  EXPECT_FALSE(fs::exists(dir / "m"));
  fs::remove_all(dir);
}

TEST(Batch, ListPrintsTheShardsRunsWithoutRunning) {
  const CliRun run = run_cli("batch " + kSmallSweep + " --shard 2/2 --list --out /nonexistent/x");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("1\tkind=quadratic_segments=15\t"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("3\tkind=uncertainty_segments=15\t"), std::string::npos);
  EXPECT_EQ(run.output.find("segments=10\t"), std::string::npos);
  EXPECT_FALSE(fs::exists("/nonexistent/x"));
}

}  // namespace
}  // namespace iceplan
