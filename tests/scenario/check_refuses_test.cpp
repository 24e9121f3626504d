// `iceplan check` refuses what any command would refuse, with exit 2 and a message naming the
// key, the value and the range: the magnitudes of issue 21 that check used to pass and solve
// then failed on (exit 3), and the mpc: section that only `iceplan mpc` used to check.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::run_cli;

const std::string kOffline =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/thesis/b09_uncertainty_1target.yaml";
const std::string kWithVessel =
    std::string(ICEPLAN_SOURCE_DIR) + "/scenarios/examples/iceberg_survey_from_vessel.yaml";
// 12 segments of 1 s re-planned every 2 s; over 60 s, a flight of 30 steps.
const std::string kOnline = std::string(ICEPLAN_TEST_DATA_DIR) + "/mpc/still_air.yaml";

void expect_refused(const CliRun& run, const std::vector<std::string>& parts) {
  EXPECT_EQ(run.exit_code, 2) << run.output;
  for (const std::string& part : parts) {
    EXPECT_NE(run.output.find(part), std::string::npos)
        << "'" << part << "' not in: " << run.output;
  }
}

struct Magnitude {
  const char* name;
  std::string scenario;
  std::string set;
  std::string message;  // key, range and value
};

std::ostream& operator<<(std::ostream& out, const Magnitude& m) { return out << m.name; }

class CheckRefuses : public ::testing::TestWithParam<Magnitude> {};

TEST_P(CheckRefuses, TheMagnitudeWithExitTwoNamingKeyValueAndRange) {
  const Magnitude& m = GetParam();
  expect_refused(run_cli("check " + m.scenario + " --set '" + m.set + "'"),
                 {"iceplan: error: --set: " + m.message});
}

INSTANTIATE_TEST_SUITE_P(
    Issue21, CheckRefuses,
    ::testing::Values(
        Magnitude{"Wind", kOffline, "wind.north_mps=1e300",
                  "wind.north_mps: expected a number in [-75, 75], got 1e300"},
        Magnitude{"TargetDrift", kOffline, "targets[0].drift_north_mps=1e300",
                  "targets[0].drift_north_mps: expected a number in [-25, 25], got 1e300"},
        Magnitude{"VesselSpeed", kWithVessel, "vessel.speed_mps=1e300",
                  "vessel.speed_mps: expected a number in [0, 25], got 1e300"},
        Magnitude{"Gamma", kOffline, "uncertainty.gamma=1e300",
                  "uncertainty.gamma: expected a number in [0, 10000], got 1e300"},
        Magnitude{"SegmentLength", kOffline, "horizon.segment_length_s=1e-300",
                  "horizon.segment_length_s: expected a number in [0.001, 600], got 1e-300"},
        Magnitude{"TopSpeed", kOffline, "uav.bounds.speed_mps=[11.2,1e300]",
                  "uav.bounds.speed_mps[1]: expected a number in [1, 150], got 1e300"}),
    [](const ::testing::TestParamInfo<Magnitude>& param_info) {
      return std::string(param_info.param.name);
    });

// The flight's own limits: check and mpc refuse a failure injected past the last step alike,
// with one message, and mpc writes nothing.
TEST(CheckRefuses, AFailureInjectedPastTheFlightAsMpcDoes) {
  const std::string sets = " --set mpc.duration_s=60 --set 'mpc.inject_failures_at_steps=[100]'";
  const std::string message =
      "iceplan: error: --set: mpc.inject_failures_at_steps[0]: expected a step of this flight, 0 "
      "to 29 (30 steps: duration_s 60 re-planned every 2 s), got 100";
  expect_refused(run_cli("check " + kOnline + sets), {message});
  const fs::path out = testing::scratch_dir("check_refuses_inject");
  expect_refused(run_cli("mpc " + kOnline + sets + " --quiet --out " + out.string()), {message});
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_cli("check " + kOnline +
                    " --set mpc.duration_s=60 --set "
                    "'mpc.inject_failures_at_steps=[29]'")
                .exit_code,
            0);
}

// Solve refuses what check refuses, before it writes anything.
TEST(CheckRefuses, WhatSolveRefuses) {
  const fs::path out = testing::scratch_dir("check_refuses_solve");
  const std::string set = " --set wind.east_mps=-1e300";
  const std::string message = "wind.east_mps: expected a number in [-75, 75], got -1e300";
  expect_refused(run_cli("check " + kOffline + set), {message});
  expect_refused(run_cli("solve " + kOffline + set + " --quiet --out " + out.string()), {message});
  EXPECT_FALSE(fs::exists(out));
}

// Without an mpc: section a scenario is good input for check (it may never fly online); mpc
// requires the section, with one message.
TEST(CheckRefuses, NotAMissingMpcSectionWhichOnlyMpcRequires) {
  const CliRun check = run_cli("check " + kOffline);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  const fs::path out = testing::scratch_dir("check_refuses_no_mpc");
  expect_refused(run_cli("mpc " + kOffline + " --quiet --out " + out.string()),
                 {"iceplan: error: " + kOffline + ": mpc: expected an mpc: section"});
  EXPECT_FALSE(fs::exists(out));
}

// A value written in the file is named with its line and column.
TEST(CheckRefuses, AValueInTheFileAtItsLineAndColumn) {
  const fs::path dir = testing::scratch_dir("check_refuses_file");
  fs::create_directories(dir);
  const fs::path file = dir / "windy.yaml";
  {
    std::ofstream out(file);
    out << "name: windy\n"
           "horizon: {segments: 30, segment_length_s: 1.0}\n"
           "uav:\n"
           "  start: {north_m: 0.0, east_m: 0.0, speed_mps: 11.2, heading_rad: 1.0}\n"
           "targets:\n"
           "  - {name: berg-a, north_m: 100.0, east_m: 100.0}\n"
           "objective:\n"
           "  kind: uncertainty\n"
           "  weights: {target: 100.0, accel: 10.0, bank: 1.0}\n"
           "wind: {north_mps: 100.0}\n";
  }
  expect_refused(run_cli("check " + file.string()),
                 {file.string() + ":10:19: wind.north_mps: expected a number in [-75, 75], got "
                                  "100.0"});
}

}  // namespace
}  // namespace iceplan
