// run_processes: the concurrency limit, exit codes and signal deaths, output redirection, the
// default environment, and a program that cannot start.
#include "batch/process_pool.hpp"
#include "iceplan/batch.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace iceplan {
namespace {

namespace fs = std::filesystem;

class ProcessPoolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("iceplan_process_pool_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  ProcessSpec shell(const std::string& script, const std::string& name) const {
    ProcessSpec spec;
    spec.program = "/bin/sh";
    spec.args = {"-c", script};
    spec.stdout_path = (dir_ / (name + ".out")).string();
    spec.stderr_path = (dir_ / (name + ".err")).string();
    return spec;
  }

  static std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  fs::path dir_;
};

TEST_F(ProcessPoolTest, RunsAtMostJobsChildrenAtOnce) {
  std::vector<ProcessSpec> specs;
  for (int i = 0; i < 4; ++i) specs.push_back(shell("sleep 0.2", "sleep" + std::to_string(i)));
  int active = 0;
  int most = 0;
  std::vector<std::size_t> started;
  PoolCallbacks callbacks;
  callbacks.on_start = [&](std::size_t index) {
    started.push_back(index);
    most = std::max(most, ++active);
  };
  callbacks.on_finish = [&](std::size_t, const ProcessResult&) { --active; };
  const auto begin = std::chrono::steady_clock::now();
  const std::vector<ProcessResult> results = run_processes(specs, 2, callbacks);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

  EXPECT_EQ(most, 2);
  EXPECT_EQ(active, 0);
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2, 3}));  // index order
  ASSERT_EQ(results.size(), 4u);
  for (const ProcessResult& result : results) {
    EXPECT_TRUE(result.started);
    EXPECT_EQ(result.exit_code, 0);
    EXPECT_EQ(result.signal, 0);
    EXPECT_GE(result.wall_s, 0.15);
    EXPECT_LT(result.wall_s, 0.6);
  }
  // Two waves of 0.2 s: at least 0.4 s (not all four at once), well under 4 x 0.2 x 3.
  EXPECT_GE(elapsed_s, 0.35);
  EXPECT_LT(elapsed_s, 1.2);
}

TEST_F(ProcessPoolTest, OneJobRunsChildrenOneAfterAnother) {
  const fs::path log = dir_ / "log";
  std::vector<ProcessSpec> specs;
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i);
    specs.push_back(shell("echo start" + n + " >> '" + log.string() + "'; sleep 0.02; echo end" +
                              n + " >> '" + log.string() + "'",
                          n));
  }
  const std::vector<ProcessResult> results = run_processes(specs, 1);
  ASSERT_EQ(results.size(), 3u);
  for (const ProcessResult& result : results) EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(read_text(log), "start0\nend0\nstart1\nend1\nstart2\nend2\n");
}

TEST_F(ProcessPoolTest, ReportsExitCodesAndSignalDeaths) {
  const std::vector<ProcessSpec> specs = {shell("exit 0", "zero"), shell("exit 7", "seven"),
                                          shell("exit 255", "max"), shell("kill -TERM $$", "term"),
                                          shell("kill -KILL $$", "kill")};
  std::vector<ProcessResult> finished(specs.size());
  int finish_calls = 0;
  PoolCallbacks callbacks;
  callbacks.on_finish = [&](std::size_t index, const ProcessResult& result) {
    finished.at(index) = result;
    ++finish_calls;
  };
  const std::vector<ProcessResult> results = run_processes(specs, 3, callbacks);
  ASSERT_EQ(results.size(), 5u);
  EXPECT_EQ(finish_calls, 5);
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(results[0].signal, 0);
  EXPECT_EQ(results[1].exit_code, 7);
  EXPECT_EQ(results[1].signal, 0);
  EXPECT_EQ(results[2].exit_code, 255);
  EXPECT_EQ(results[3].exit_code, -1);
  EXPECT_EQ(results[3].signal, SIGTERM);
  EXPECT_EQ(results[4].exit_code, -1);
  EXPECT_EQ(results[4].signal, SIGKILL);
  EXPECT_EQ(signal_name(SIGTERM), "SIGTERM");
  EXPECT_EQ(signal_name(SIGKILL), "SIGKILL");
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_TRUE(results[i].started) << i;
    EXPECT_EQ(finished[i].exit_code, results[i].exit_code) << i;
    EXPECT_EQ(finished[i].signal, results[i].signal) << i;
  }
}

TEST_F(ProcessPoolTest, StdoutAndStderrGoToTheirFiles) {
  ProcessSpec both = shell("printf 'to out\\n'; printf 'to err\\n' >&2", "both");
  // An existing file is truncated.
  std::ofstream(both.stdout_path) << "old contents that must disappear\n";
  ProcessSpec quiet = shell("echo discarded; echo discarded >&2", "quiet");
  quiet.stdout_path.clear();  // /dev/null
  quiet.stderr_path.clear();
  const std::vector<ProcessResult> results = run_processes({both, quiet}, 2);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(results[1].exit_code, 0);
  EXPECT_EQ(read_text(both.stdout_path), "to out\n");
  EXPECT_EQ(read_text(both.stderr_path), "to err\n");
  EXPECT_EQ(read_file_tail(both.stderr_path, 100), "to err\n");
  EXPECT_FALSE(fs::exists(dir_ / "quiet.out"));
  EXPECT_FALSE(fs::exists(dir_ / "quiet.err"));
}

// Every outcome of a child at once: exit codes, a signal death, both outputs, a program that
// cannot start; each reported once.
TEST_F(ProcessPoolTest, RecordsExitCodesSignalsOutputAndStartFailures) {
  std::vector<ProcessSpec> specs = {shell("echo hello", "ok"),
                                    shell("echo oops >&2; exit 3", "fails"),
                                    shell("kill -SEGV $$", "crashes")};
  ProcessSpec missing;
  missing.program = (dir_ / "no_such_program").string();
  specs.push_back(missing);
  std::vector<std::size_t> finished;
  PoolCallbacks callbacks;
  callbacks.on_finish = [&](std::size_t index, const ProcessResult&) { finished.push_back(index); };
  const std::vector<ProcessResult> results = run_processes(specs, 2, callbacks);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(results[0].started);
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(read_text(dir_ / "ok.out"), "hello\n");
  EXPECT_EQ(results[1].exit_code, 3);
  EXPECT_EQ(read_text(dir_ / "fails.err"), "oops\n");
  EXPECT_EQ(read_file_tail((dir_ / "fails.err").string(), 100), "oops\n");
  EXPECT_EQ(results[2].signal, 11);
  EXPECT_EQ(results[2].exit_code, -1);
  EXPECT_EQ(signal_name(results[2].signal), "SIGSEGV");
  EXPECT_FALSE(results[3].started);
  EXPECT_NE(results[3].start_error.find("no_such_program"), std::string::npos);
  std::sort(finished.begin(), finished.end());
  EXPECT_EQ(finished, (std::vector<std::size_t>{0, 1, 2, 3}));  // each reported once
}

TEST_F(ProcessPoolTest, RunsAtMostJobsAtOnceAndEveryChildRuns) {
  const fs::path log = dir_ / "log";
  std::vector<ProcessSpec> specs;
  for (int i = 0; i < 5; ++i) {
    specs.push_back(shell(
        "echo start >> '" + log.string() + "'; sleep 0.05; echo end >> '" + log.string() + "'",
        std::to_string(i)));
  }
  int active = 0;
  int most = 0;
  PoolCallbacks callbacks;
  callbacks.on_start = [&](std::size_t) { most = std::max(most, ++active); };
  callbacks.on_finish = [&](std::size_t, const ProcessResult&) { --active; };
  const std::vector<ProcessResult> results = run_processes(specs, 2, callbacks);
  EXPECT_EQ(most, 2);
  EXPECT_EQ(active, 0);
  for (const ProcessResult& result : results) EXPECT_EQ(result.exit_code, 0);
  // The children's own record: never more than two between a start and its end.
  std::istringstream lines(read_text(log));
  int inside = 0;
  int starts = 0;
  for (std::string line; std::getline(lines, line);) {
    inside += line == "start" ? 1 : -1;
    starts += line == "start" ? 1 : 0;
    EXPECT_LE(inside, 2);
  }
  EXPECT_EQ(starts, 5);
}

TEST_F(ProcessPoolTest, DefaultEnvironmentOnlyWhereUnset) {
  ProcessSpec spec = shell("echo \"$ICEPLAN_POOL_A $HOME\"", "env");
  spec.default_env = {{"ICEPLAN_POOL_A", "one"}, {"HOME", "not-home"}};
  run_processes({spec}, 1);
  EXPECT_EQ(read_text(dir_ / "env.out"), "one " + std::string(std::getenv("HOME")) + "\n");
}

}  // namespace
}  // namespace iceplan
