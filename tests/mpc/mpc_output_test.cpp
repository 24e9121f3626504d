// The files of iceplan mpc: the documented columns, round-tripping the result.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"
#include "mpc/mpc_fixtures.hpp"

namespace iceplan {
namespace {

using testing::load;

// ------------------------------------------------------------------------------------------
// Output files.

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

const std::string& file_named(const std::vector<std::pair<std::string, std::string>>& files,
                              const std::string& name) {
  for (const auto& [file, content] : files) {
    if (file == name) return content;
  }
  static const std::string none;
  ADD_FAILURE() << "no " << name;
  return none;
}

TEST(MpcOutput, FilesHaveTheDocumentedColumnsAndRoundTripTheResult) {
  const Scenario scenario =
      load("still_air.yaml", {"mpc.duration_s=6.0", "mpc.inject_failures_at_steps=[1]"});
  const MpcResult result = run_mpc(scenario);
  const auto files = mpc_output_files(scenario, result);
  std::vector<std::string> names;
  for (const auto& file : files) names.push_back(file.first);
  EXPECT_EQ(names, (std::vector<std::string>{"flown.csv", "open_loop.csv", "plans.csv",
                                             "mpc_log.csv", "summary.json"}));

  // flown.csv: one row per RK4 step plus the end, every number read back exactly.
  const std::vector<std::string> flown = lines_of(file_named(files, "flown.csv"));
  ASSERT_EQ(flown.size(), result.flown.t_s.size() + 1);
  EXPECT_EQ(flown[0],
            "t_s,north_m,east_m,speed_mps,heading_rad,accel_mps2,bank_rad,"
            "berg-a_north_m,berg-a_east_m,U_berg-a,berg-b_north_m,berg-b_east_m,U_berg-b");
  EXPECT_EQ(lines_of(file_named(files, "open_loop.csv"))[0], flown[0]);
  for (std::size_t r = 0; r < result.flown.t_s.size(); ++r) {
    const std::vector<std::string> f = fields_of(flown[r + 1]);
    ASSERT_EQ(f.size(), 13u) << flown[r + 1];
    const auto row = static_cast<Eigen::Index>(r);
    EXPECT_EQ(std::stod(f[0]), result.flown.t_s[r]);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(std::stod(f[1 + i]), result.flown.states(row, i));
    EXPECT_EQ(std::stod(f[5]), result.flown.inputs(row, 0));
    EXPECT_EQ(std::stod(f[6]), result.flown.inputs(row, 1));
    for (int t = 0; t < 2; ++t) {
      EXPECT_EQ(std::stod(f[7 + 3 * t]), result.flown.targets(row, 2 * t));
      EXPECT_EQ(std::stod(f[8 + 3 * t]), result.flown.targets(row, 2 * t + 1));
      EXPECT_EQ(std::stod(f[9 + 3 * t]), result.flown.states(row, 4 + t));
    }
  }
  EXPECT_EQ(flown[1], "0,0,0,11.2,1," + fields_of(flown[1])[5] + "," + fields_of(flown[1])[6] +
                          ",100,100,100,100,150,100");

  // mpc_log.csv: a row per step.
  const std::vector<std::string> log = lines_of(file_named(files, "mpc_log.csv"));
  ASSERT_EQ(log.size(), result.log.size() + 1);
  EXPECT_EQ(log[0],
            "step,t_s,status,solved,attempts,iterations,solve_wall_ms,warm_start,retried,fallback,"
            "flown_plan");
  for (std::size_t k = 0; k < result.log.size(); ++k) {
    const MpcStep& step = result.log[k];
    const std::vector<std::string> f = fields_of(log[k + 1]);
    ASSERT_EQ(f.size(), 11u) << log[k + 1];
    EXPECT_EQ(f[0], std::to_string(step.step));
    EXPECT_EQ(std::stod(f[1]), step.t_s);
    EXPECT_EQ(f[2], step.status);
    EXPECT_EQ(f[3], step.solved ? "1" : "0");
    EXPECT_EQ(f[4], std::to_string(step.attempts));
    EXPECT_EQ(f[5], std::to_string(step.iterations));
    EXPECT_EQ(std::stod(f[6]), step.solve_wall_ms);
    EXPECT_EQ(f[7], step.warm_start ? "1" : "0");
    EXPECT_EQ(f[8], step.retried ? "1" : "0");
    EXPECT_EQ(f[9], to_string(step.fallback));
    EXPECT_EQ(f[10], std::to_string(step.flown_plan));
  }
  EXPECT_EQ(fields_of(log[2])[2], "Injected_Failure");
  EXPECT_EQ(fields_of(log[2])[9], "previous_plan");
  EXPECT_EQ(fields_of(log[1])[9], "none");

  // summary.json: every MpcSummary field, under its documented name.
  const nlohmann::json j = nlohmann::json::parse(file_named(files, "summary.json"));
  const MpcSummary& s = result.summary;
  EXPECT_EQ(j["command"], "mpc");
  EXPECT_EQ(j["status"], "Flight_Completed");
  EXPECT_EQ(j["solved"], false);  // step 1 had no plan of its own
  EXPECT_EQ(j["steps"], s.steps);
  EXPECT_EQ(j["flown_duration_s"], s.duration_s);
  EXPECT_EQ(j["failures"], s.failed_steps);
  EXPECT_EQ(j["failed_attempts"], s.failed_attempts);
  EXPECT_EQ(j["retries"], s.retries);
  EXPECT_EQ(j["fallbacks"]["previous_plan"], s.fallbacks_previous_plan);
  EXPECT_EQ(j["fallbacks"]["straight_level"], s.fallbacks_straight_level);
  EXPECT_EQ(j["fallbacks"]["total"], s.fallbacks_previous_plan + s.fallbacks_straight_level);
  EXPECT_EQ(j["warm_steps"], s.warm_steps);
  EXPECT_EQ(j["solve_time_ms"]["median"], s.solve_ms_median);
  EXPECT_EQ(j["solve_time_ms"]["p95"], s.solve_ms_p95);
  EXPECT_EQ(j["solve_time_ms"]["max"], s.solve_ms_max);
  EXPECT_EQ(j["iterations_median"], s.iterations_median);
  EXPECT_EQ(j["iterations"], s.total_iterations);
  EXPECT_EQ(j["overflight_radius_m"], s.overflight_radius_m);
  EXPECT_EQ(j["path_length_m"], s.path_length_m);
  EXPECT_EQ(j["accel_effort_m2ps4"], s.accel_effort);
  EXPECT_EQ(j["bank_effort_rad2"], s.bank_effort);
  EXPECT_EQ(j["mpc"]["inject_failures_at_steps"].get<std::vector<int>>(), std::vector<int>{1});
  ASSERT_EQ(j["targets"].size(), s.targets.size());
  for (std::size_t t = 0; t < s.targets.size(); ++t) {
    const nlohmann::json& target = j["targets"][t];
    EXPECT_EQ(target["name"], s.targets[t].name);
    EXPECT_EQ(target["min_distance_m"], s.targets[t].min_distance_m);
    EXPECT_EQ(target["min_distance_t_s"], s.targets[t].min_distance_t_s);
    EXPECT_EQ(target["overflights"], s.targets[t].overflights);
    EXPECT_EQ(target["uncertainty_integral"], s.targets[t].uncertainty_integral);
    EXPECT_EQ(target["uncertainty_final"], s.targets[t].uncertainty_final);
  }
  // The summary agrees with the log it summarizes.
  EXPECT_EQ(s.steps, 3);
  EXPECT_EQ(s.failed_steps, 1);
  EXPECT_EQ(s.fallbacks_previous_plan, 1);
  long iterations = 0;
  for (const MpcStep& step : result.log) iterations += step.iterations;
  EXPECT_EQ(s.total_iterations, iterations);
  ASSERT_EQ(j["events"].size(), 1u);
  EXPECT_EQ(j["events"][0]["step"], 1);
}

}  // namespace
}  // namespace iceplan
