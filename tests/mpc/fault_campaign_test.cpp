// An online-planning fault campaign: seeded flights with random injected failures, failed warm
// attempts and real solver failures (a tiny max_iter on every re-solve once the first plan is
// in hand), so that the retry, the previous-plan fallback and straight and level flight all
// happen, in random orders, not only after a straight and level start. Every flight must
// complete, cover its duration, stay finite, and write a summary whose counts are its log's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "iceplan/mpc.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan {
namespace {

// Flights of at most 8 re-plans of a 12-segment horizon: the whole campaign takes ~10 s.
constexpr int kFlights = 14;
constexpr unsigned kFirstSeed = 20240;
constexpr double kTimeTolerance_s = 1e-9;

struct Flight {
  Scenario scenario;
  MpcOptions options;
  bool real_failures = false;  // re-solves capped at a few iterations
};

Flight make_flight(unsigned seed) {
  std::mt19937 random(seed);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  auto chance = [&](double p) { return std::bernoulli_distribution(p)(random); };
  const std::vector<double> durations_s = {6.0, 8.0, 10.0, 14.0, 16.0};
  const double duration_s = durations_s[random() % durations_s.size()];
  const int steps = static_cast<int>(std::ceil(duration_s / 2.0 - kTimeTolerance_s));

  std::vector<Override> overrides = {
      {"mpc.duration_s", std::to_string(duration_s)},
      {"uav.start.heading_rad", std::to_string(uniform(0.0, 2.0 * std::numbers::pi))},
      {"uav.start.speed_mps", std::to_string(uniform(11.2, 16.0))},
  };
  std::string injected;
  for (int k = 0; k < steps; ++k) {
    if (!chance(k == 0 ? 0.1 : 0.25)) continue;
    if (!injected.empty()) injected += ',';
    injected += std::to_string(k);
  }
  overrides.push_back({"mpc.inject_failures_at_steps", "[" + injected + "]"});

  Flight flight;
  flight.scenario =
      load_scenario(std::string(ICEPLAN_TEST_DATA_DIR) + "/mpc/still_air.yaml", overrides);
  for (int k = 1; k < steps; ++k) {
    if (chance(0.2)) flight.options.fail_warm_attempt_at_steps.push_back(k);
  }
  flight.real_failures = chance(0.6);
  if (flight.real_failures) {
    const std::vector<int> max_iters = {1, 2, 3, 5};
    flight.options.resolve_ipopt_options = {{"max_iter", max_iters[random() % max_iters.size()]}};
  }
  return flight;
}

std::string file_of(const std::vector<std::pair<std::string, std::string>>& files,
                    const std::string& name) {
  for (const auto& [file, content] : files) {
    if (file == name) return content;
  }
  ADD_FAILURE() << "no " << name;
  return {};
}

// mpc_log.csv as rows of named cells.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& row) {
    std::vector<std::string> cells;
    std::istringstream cells_in(row);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::getline(in, line);
  header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(std::move(row));
  }
  return rows;
}

struct CampaignTotals {
  int real_failed_steps = 0;  // a step whose Ipopt calls all failed
  int previous_plan_after_real_failure = 0;
  int straight_level = 0;
  int retries = 0;
};

void check_flight(const Flight& flight, const MpcResult& result, CampaignTotals& totals) {
  const MpcSettings& mpc = *flight.scenario.mpc;
  const int steps = static_cast<int>(std::ceil(mpc.duration_s / mpc.replan_every_s - 1e-9));

  // Completed, covering its duration, finite.
  ASSERT_EQ(result.log.size(), static_cast<std::size_t>(steps));
  ASSERT_FALSE(result.flown.t_s.empty());
  EXPECT_EQ(result.flown.t_s.front(), 0.0);
  EXPECT_NEAR(result.flown.t_s.back(), mpc.duration_s, kTimeTolerance_s);
  for (std::size_t r = 1; r < result.flown.t_s.size(); ++r) {
    EXPECT_GT(result.flown.t_s[r], result.flown.t_s[r - 1]) << "row " << r;
  }
  EXPECT_TRUE(result.flown.states.allFinite());
  EXPECT_TRUE(result.flown.inputs.allFinite());
  EXPECT_TRUE(result.flown.targets.allFinite());
  EXPECT_TRUE(result.open_loop.states.allFinite());

  // Every step flew something it can name: its own plan, the last good plan, or nothing.
  int last_good = -1;
  for (const MpcStep& step : result.log) {
    SCOPED_TRACE("step " + std::to_string(step.step));
    EXPECT_EQ(step.solved, step.fallback == Fallback::kNone);
    if (step.solved) {
      ASSERT_GE(step.flown_plan, 0);
      EXPECT_EQ(result.plans[static_cast<std::size_t>(step.flown_plan)].step, step.step);
      last_good = step.flown_plan;
    } else if (step.fallback == Fallback::kPreviousPlan) {
      EXPECT_EQ(step.flown_plan, last_good);
    } else {
      EXPECT_EQ(step.flown_plan, -1);
    }
    const bool injected = step.status == "Injected_Failure";
    if (!step.solved && !injected && step.attempts > 0) {
      ++totals.real_failed_steps;
      if (step.fallback == Fallback::kPreviousPlan) ++totals.previous_plan_after_real_failure;
    }
    if (step.fallback == Fallback::kStraightLevel) ++totals.straight_level;
    if (step.retried) ++totals.retries;
  }
  // The written summary's counts are the written log's.
  const auto files = mpc_output_files(flight.scenario, result);
  const nlohmann::json summary = nlohmann::json::parse(file_of(files, "summary.json"));
  const auto log = csv_rows(file_of(files, "mpc_log.csv"));
  ASSERT_EQ(log.size(), static_cast<std::size_t>(steps));
  int failures = 0, retries = 0, warm = 0, previous = 0, straight = 0, failed_attempts = 0;
  long iterations = 0;
  for (const auto& row : log) {
    const bool solved = row.at("solved") == "1";
    failures += solved ? 0 : 1;
    retries += row.at("retried") == "1";
    warm += row.at("warm_start") == "1";
    previous += row.at("fallback") == "previous_plan";
    straight += row.at("fallback") == "straight_level";
    failed_attempts += std::stoi(row.at("attempts")) - (solved ? 1 : 0);
    iterations += std::stol(row.at("iterations"));
  }
  EXPECT_EQ(summary.at("steps"), steps);
  EXPECT_EQ(summary.at("failures"), failures);
  EXPECT_EQ(summary.at("failed_attempts"), failed_attempts);
  EXPECT_EQ(summary.at("retries"), retries);
  EXPECT_EQ(summary.at("warm_steps"), warm);
  EXPECT_EQ(summary.at("fallbacks").at("previous_plan"), previous);
  EXPECT_EQ(summary.at("fallbacks").at("straight_level"), straight);
  EXPECT_EQ(summary.at("fallbacks").at("total"), previous + straight);
  EXPECT_EQ(summary.at("iterations"), iterations);
  EXPECT_EQ(summary.at("solved"), failures == 0);
  EXPECT_NEAR(summary.at("flown_duration_s").get<double>(), mpc.duration_s, kTimeTolerance_s);
}

TEST(MpcFaultCampaign, EveryFlightCompletesFiniteWithItsSummaryCountingItsLog) {
  CampaignTotals totals;
  for (int i = 0; i < kFlights; ++i) {
    const unsigned seed = kFirstSeed + static_cast<unsigned>(i);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Flight flight = make_flight(seed);
    const MpcResult result = run_mpc(flight.scenario, flight.options);
    check_flight(flight, result, totals);
  }
  RecordProperty("real_failed_steps", totals.real_failed_steps);
  RecordProperty("previous_plan_after_real_failure", totals.previous_plan_after_real_failure);
  RecordProperty("retries", totals.retries);
  RecordProperty("straight_level", totals.straight_level);
  // The campaign exercised what it is for: real failures after a good plan, rescued by the
  // plan in hand, retries, and flights that ran out of plan.
  EXPECT_GE(totals.real_failed_steps, 5);
  EXPECT_GE(totals.previous_plan_after_real_failure, 3);
  EXPECT_GE(totals.retries, 3);
  EXPECT_GE(totals.straight_level, 1);
}

}  // namespace
}  // namespace iceplan
