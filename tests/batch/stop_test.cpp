// Stopping a batch (SIGINT/SIGTERM, Slurm's time limit): no run starts after the stop, running
// runs are terminated, the summary covers every run, and merge takes what finished (--partial).
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>

#include "batch/batch_fixtures.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::batch_scratch_dir;
using testing::cell;
using testing::CliRun;
using testing::FakeBatch;
using testing::kSmallSweep;
using testing::read_json;
using testing::read_summary;
using testing::run_cli;

// A stop request (what SIGINT/SIGTERM set in the CLI) after the first run has finished: no
// further run starts, and the summary covers every run, the unstarted ones as interrupted.
TEST(BatchStop, NoRunStartsAfterAStopRequestAndTheSummaryIsStillWritten) {
  FakeBatch batch("stop_between_runs", "#!/bin/sh\nexit 2\n");
  batch.options.jobs = 1;
  int finished = 0;
  batch.options.stop_requested = [&] { return finished >= 1; };
  const BatchResult result = batch.run([&](const BatchProgress& p) { finished += p.run ? 1 : 0; });
  EXPECT_EQ(result.runs, 4);
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "outcome"), "error");  // it ran: exit 2
  for (std::size_t r = 1; r < 4; ++r) {
    EXPECT_EQ(cell(table, r, "outcome"), "interrupted") << r;
    EXPECT_EQ(read_json(batch.run_dir(r) / "run.json")["start_error"], "interrupted") << r;
    EXPECT_FALSE(fs::exists(batch.run_dir(r) / "stdout.txt")) << r;  // never started
  }
}

// Runs that are going when the stop comes are sent SIGTERM: the batch does not wait for them.
TEST(BatchStop, RunningRunsAreTerminatedAndMarkedInterrupted) {
  FakeBatch batch("stop_running", "#!/bin/sh\nexec sleep 30\n");
  batch.options.jobs = 2;
  const auto start = std::chrono::steady_clock::now();
  batch.options.stop_requested = [&] {
    return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(300);
  };
  const BatchResult result = batch.run();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(result.solved, 0);
  for (std::size_t r = 0; r < 4; ++r) EXPECT_EQ(cell(table, r, "outcome"), "interrupted") << r;
  EXPECT_EQ(cell(table, 0, "signal"), "SIGTERM");
  EXPECT_EQ(cell(table, 2, "signal"), "");  // never started
}

// The CLI: SIGTERM (Slurm's time limit, kill) once the first run has finished gives exit 130,
// a message, and a summary of the whole shard.
TEST(BatchStop, SigtermToTheCliWritesTheSummaryAndExits130) {
  const fs::path out = batch_scratch_dir("sigterm_cli");
  const std::string script = std::string(ICEPLAN_CLI_PATH) + " batch " + kSmallSweep +
                             " --jobs 1 --out " + out.string() + " & pid=$!; while ! ls " +
                             out.string() + "/*/run.json >/dev/null 2>&1; do sleep 0.02; done; " +
                             "kill -TERM $pid; wait $pid; echo exit=$?";
  FILE* pipe = popen(("sh -c '" + script + "' 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  pclose(pipe);
  EXPECT_NE(output.find("exit=130"), std::string::npos) << output;
  EXPECT_NE(output.find("interrupted"), std::string::npos) << output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 4u);
  int interrupted = 0;
  for (std::size_t r = 0; r < 4; ++r) interrupted += cell(table, r, "outcome") == "interrupted";
  EXPECT_GE(interrupted, 1);
  EXPECT_NE(cell(table, 0, "outcome"), "interrupted");  // the first run had finished

  // Interrupted runs count as missing when merging: --partial takes what finished.
  const fs::path merged = batch_scratch_dir("sigterm_cli_merged");
  const CliRun strict = run_cli("batch merge " + out.string() + " --out " + merged.string());
  EXPECT_EQ(strict.exit_code, 2) << strict.output;
  EXPECT_NE(strict.output.find("--partial"), std::string::npos) << strict.output;
  const CliRun partial =
      run_cli("batch merge " + out.string() + " --partial --out " + merged.string());
  EXPECT_NE(partial.exit_code, 2) << partial.output;
  EXPECT_EQ(read_summary(merged).rows.size(), static_cast<std::size_t>(4 - interrupted));
  fs::remove_all(merged);
  fs::remove_all(out);
}

}  // namespace
}  // namespace iceplan
