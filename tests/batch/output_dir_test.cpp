// Where a batch writes: never into a user's directory, its manifest first, and nothing of a
// previous batch left behind; a user's folder where a run goes stops the batch before any
// folder is emptied.
#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "batch/batch_fixtures.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/writers.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::batch_scratch_dir;
using testing::CliRun;
using testing::FakeBatch;
using testing::kSmallSweep;
using testing::read_json;
using testing::read_text;
using testing::run_cli;
using testing::write_file;

TEST(Batch, RefusesAUsersOutputDirectoryAndTouchesNothing) {
  const fs::path mine = batch_scratch_dir("users_dir");
  write_file(mine / "notes.txt", "mine\n");
  const CliRun run = run_cli("batch " + kSmallSweep + " --out " + mine.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("'" + mine.string() + "' is not empty and was not written by iceplan"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("runs of"), std::string::npos) << run.output;  // nothing started
  EXPECT_EQ(std::distance(fs::directory_iterator(mine), fs::directory_iterator()), 1);
  EXPECT_EQ(read_text(mine / "notes.txt"), "mine\n");
  fs::remove_all(mine);
}

// Reports on stderr what it finds of a previous batch, and exits 2.
constexpr const char* kReporter = R"(#!/bin/sh
test -f "$5/../batch.json" && echo manifest >&2
test -f "$5/../summary.csv" && echo stale-summary >&2
test -f "$5/old.txt" && echo stale-run-file >&2
exit 2
)";

TEST(Batch, ManifestComesFirstAndAPreviousBatchLeavesNothingBehind) {
  const FakeBatch batch("manifest_first", kReporter);
  for (int pass = 0; pass < 2; ++pass) {
    batch.run();  // the first leaves a summary and run files behind
    ASSERT_TRUE(fs::exists(batch.dir / "out" / "summary.csv"));
    for (std::size_t r = 0; r < batch.runs.size(); ++r) {
      const nlohmann::json record = read_json(batch.run_dir(r) / "run.json");
      EXPECT_EQ(record["stderr_tail"], "manifest\n") << "pass " << pass << ", run " << r;
    }
    write_file(batch.run_dir(0) / "old.txt", "a previous run's file\n");
  }
}

TEST(Batch, AUsersFolderWhereARunGoesStopsTheBatchBeforeAnyFolderIsEmptied) {
  const FakeBatch batch("run_folder_in_the_way", kReporter);
  batch.run();
  write_file(batch.run_dir(0) / "old.txt", "a previous run's file\n");
  fs::remove(batch.run_dir(3) / OutputDirectory::kMarker);  // now a user's folder
  EXPECT_THROW(batch.run(), InputError);
  EXPECT_TRUE(fs::exists(batch.run_dir(0) / "old.txt"));
  EXPECT_TRUE(fs::exists(batch.run_dir(3) / "run.json"));
}

}  // namespace
}  // namespace iceplan
