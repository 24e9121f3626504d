// iceplan mpc end to end: a flight with failures exits 0 and writes every file; bad mpc: sections
// are exit 2 naming file, line and key, with nothing written.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "iceplan/errors.hpp"
#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"
#include "mpc/mpc_fixtures.hpp"
#include "support/cli_runner.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::data_file;
using testing::load;

// ------------------------------------------------------------------------------------------
// The CLI.

TEST(MpcCli, FlightWithFailuresExitsZeroAndWritesEveryFile) {
  const fs::path out = testing::scratch_dir("mpc_cli_flight");
  const testing::CliRun run =
      testing::run_cli("mpc " + data_file("still_air.yaml") + " --quiet --out " + out.string() +
                       " --set mpc.duration_s=4 --set mpc.inject_failures_at_steps=[1]");
  EXPECT_EQ(run.exit_code, 0) << run.output;  // the flight completed: failures are logged
  for (const char* file :
       {"flown.csv", "open_loop.csv", "plans.csv", "mpc_log.csv", "summary.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["steps"], 2);
  EXPECT_EQ(summary["failures"], 1);
  EXPECT_EQ(summary["fallbacks"]["previous_plan"], 1);
  fs::remove_all(out);
}

struct BadMpcFile {
  std::string file;
  std::string location;  // "<line>:<column>"
  std::string key;
  std::string expected;
};

// What gtest prints for a parameter (its bytes otherwise).
void PrintTo(const BadMpcFile& bad, std::ostream* out) { *out << bad.file; }

class BadMpcSection : public ::testing::TestWithParam<BadMpcFile> {};

// Exit 2, a message naming the file, the line:column and the key, and nothing written.
TEST_P(BadMpcSection, ExitsTwoNamingFileLineAndKeyAndWritesNothing) {
  const BadMpcFile& bad = GetParam();
  const fs::path out = testing::scratch_dir("mpc_" + bad.file);
  const std::string path = data_file(bad.file);
  const testing::CliRun run = testing::run_cli("mpc " + path + " --out " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(path + ":" + bad.location + ": " + bad.key + ": " + bad.expected),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out)) << "wrote " << out;
}

INSTANTIATE_TEST_SUITE_P(
    MpcCli, BadMpcSection,
    ::testing::Values(BadMpcFile{"bad_replan_not_multiple.yaml", "13:19", "mpc.replan_every_s",
                                 "expected a multiple of horizon.segment_length_s (1 s), got 1.5"},
                      BadMpcFile{"bad_replan_longer_than_horizon.yaml", "13:19",
                                 "mpc.replan_every_s",
                                 "expected at most the planning horizon of 10 s"},
                      BadMpcFile{"bad_negative_duration.yaml", "12:15", "mpc.duration_s",
                                 "expected a number in (0, 86400], got -4.0"},
                      BadMpcFile{"bad_unknown_key.yaml", "13:3", "mpc.replan_evry_s",
                                 "unknown key, did you mean 'replan_every_s'?"}),
    [](const ::testing::TestParamInfo<BadMpcFile>& fixture) {
      // bad_replan_not_multiple.yaml -> ReplanNotMultiple (gtest names: letters and digits)
      const std::string stem = fixture.param.file.substr(4, fixture.param.file.size() - 9);
      std::string name;
      bool upper = true;
      for (const char c : stem) {
        if (c == '_') {
          upper = true;
          continue;
        }
        name += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
        upper = false;
      }
      return name;
    });

// The loader checks each mpc key alone; a failure injected past the flight's last step needs
// the flight's length, and is bad input all the same: exit 2 naming the file and key, nothing
// written (issue 12: `[100]` on a 30-step flight was silently accepted).
TEST(MpcCli, FailureInjectedPastTheLastStepIsBadInputNamingFileAndKey) {
  const fs::path out = testing::scratch_dir("mpc_cli_inject_past_end");
  const std::string path = data_file("still_air.yaml");
  const testing::CliRun run =
      testing::run_cli("mpc " + path + " --quiet --out " + out.string() +
                       " --set mpc.duration_s=60 --set mpc.inject_failures_at_steps=[3,100]");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  // The value came from --set, so the message says so (as for every value an override gives).
  EXPECT_NE(run.output.find("--set: mpc.inject_failures_at_steps[1]: expected a step of this "
                            "flight, 0 to 29 (30 steps"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("got 100"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out)) << "wrote " << out;

  EXPECT_NO_THROW(load("still_air.yaml", {"mpc.inject_failures_at_steps=[4]"}));
  Scenario past_end = load("still_air.yaml");
  past_end.mpc->inject_failures_at_steps = {5};
  try {
    validate(past_end);
    ADD_FAILURE() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "mpc.inject_failures_at_steps[0]");
  }
}

}  // namespace
}  // namespace iceplan
