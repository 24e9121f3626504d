// The online planner (receding-horizon NMPC, src/mpc/mpc.cpp) flown end to end on small scenarios
// (tests/data/mpc/): hot start against cold start, a flight in wind, injected failures and their
// fallbacks, the retry path, the flown path against the first plan, consistent start points,
// the output files, and bad mpc: sections through the CLI.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/mpc.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "support/cli_runner.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

// Time stamps of the flown path are sums of multiples of T/10: equal within rounding.
constexpr double kTimeTolerance_s = 1e-9;

std::string data_file(const std::string& name) {
  return std::string(ICEPLAN_TEST_DATA_DIR) + "/mpc/" + name;
}

// tests/data/mpc/<name> with `--set`-style overrides.
Scenario load(const std::string& name, const std::vector<std::string>& overrides = {}) {
  std::vector<Override> parsed;
  for (const std::string& text : overrides) parsed.push_back(parse_override(text));
  return load_scenario(data_file(name), parsed);
}

// The row of the flown path at flight time t (every step start and node time is a row).
Eigen::Index row_at(const FlownPath& path, double t_s) {
  for (std::size_t k = 0; k < path.t_s.size(); ++k) {
    if (std::abs(path.t_s[k] - t_s) < kTimeTolerance_s) return static_cast<Eigen::Index>(k);
  }
  ADD_FAILURE() << "no flown row at t = " << t_s << " s";
  return 0;
}

// A plan's input tau seconds after its node 0: linear between nodes (first-order hold), zero
// past the last node (the fallback's "zero beyond its horizon").
Input held_input(const Eigen::MatrixXd& inputs, double segment_length_s, double tau_s) {
  const double position = tau_s / segment_length_s;
  const auto last = static_cast<double>(inputs.rows() - 1);
  if (position > last + 1e-9) return {};
  const int s =
      std::min(static_cast<int>(std::floor(position + 1e-9)), static_cast<int>(inputs.rows()) - 2);
  const double w = std::clamp(position - s, 0.0, 1.0);
  return {(1.0 - w) * inputs(s, 0) + w * inputs(s + 1, 0),
          (1.0 - w) * inputs(s, 1) + w * inputs(s + 1, 1)};
}

void expect_flight_completed(const Scenario& scenario, const MpcResult& result) {
  const MpcSettings& mpc = *scenario.mpc;
  const int steps = static_cast<int>(std::ceil(mpc.duration_s / mpc.replan_every_s - 1e-9));
  EXPECT_EQ(result.summary.steps, steps);
  ASSERT_EQ(result.log.size(), static_cast<std::size_t>(steps));
  ASSERT_FALSE(result.flown.t_s.empty());
  EXPECT_NEAR(result.flown.t_s.back(), mpc.duration_s, kTimeTolerance_s);
  EXPECT_NEAR(result.summary.duration_s, mpc.duration_s, kTimeTolerance_s);
  EXPECT_TRUE(result.flown.states.allFinite());
  EXPECT_TRUE(result.flown.inputs.allFinite());
}

// ------------------------------------------------------------------------------------------
// Hot start.

TEST(Mpc, WarmStartNeedsFewerTotalIterationsThanColdOverTheSameFlight) {
  const Scenario warm_scenario = load("still_air.yaml", {"mpc.warm_start=true"});
  const Scenario cold_scenario = load("still_air.yaml", {"mpc.warm_start=false"});
  const MpcResult warm = run_mpc(warm_scenario);
  const MpcResult cold = run_mpc(cold_scenario);
  expect_flight_completed(warm_scenario, warm);
  expect_flight_completed(cold_scenario, cold);
  // Both flights solve every step, so the totals count the same solves.
  EXPECT_EQ(warm.summary.failed_steps, 0);
  EXPECT_EQ(cold.summary.failed_steps, 0);
  EXPECT_EQ(warm.summary.warm_steps, warm.summary.steps - 1);  // all but the first
  EXPECT_EQ(cold.summary.warm_steps, 0);
  // Step 0 has no plan to start from: the same cold solve in both flights.
  EXPECT_EQ(warm.log[0].iterations, cold.log[0].iterations);
  EXPECT_LT(warm.summary.total_iterations, cold.summary.total_iterations)
      << "warm " << warm.summary.total_iterations << ", cold " << cold.summary.total_iterations;
  RecordProperty("warm_total_iterations", std::to_string(warm.summary.total_iterations));
  RecordProperty("cold_total_iterations", std::to_string(cold.summary.total_iterations));
}

// ------------------------------------------------------------------------------------------
// Wind.

// scenarios/thesis/mpc_wind.yaml made small to keep the test fast (tests/data/mpc/wind.yaml): a
// 15-segment horizon over a 16 s flight instead of 30 segments over 30 s, but the same world
// (5 m/s wind from the north, north_mps = -5, unknown to the planner), the same re-planning
// every 2 s and the thesis's own CPU budget of 1 s per solve. Zero failed solves means every
// hot start converged within the budget while the plant drifted off every plan.
TEST(Mpc, WindFlightFliesItsFullDurationWithZeroFailedSolves) {
  const Scenario scenario = load("wind.yaml");
  ASSERT_DOUBLE_EQ(scenario.wind.north_mps, -5.0);
  ASSERT_DOUBLE_EQ(scenario.mpc->max_cpu_time_s, 1.0);
  ASSERT_FALSE(scenario.planner.wind_known);
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  EXPECT_EQ(result.summary.failed_steps, 0);
  EXPECT_EQ(result.summary.failed_attempts, 0);
  EXPECT_EQ(result.summary.retries, 0);
  EXPECT_EQ(result.summary.fallbacks_previous_plan + result.summary.fallbacks_straight_level, 0);
  for (const MpcStep& step : result.log) {
    EXPECT_TRUE(step.solved) << "step " << step.step << ": " << step.status;
    EXPECT_EQ(step.fallback, Fallback::kNone) << "step " << step.step;
  }
  ASSERT_EQ(result.plans.size(), result.log.size());
  // The wind is in the world: the first plan (still air) flown open loop ends S T * 5 m/s
  // south of where it planned, within its RK4 deviation (the kinematics are
  // translation-invariant, so the wind adds exactly w t to the position).
  const MpcPlan& first = result.plans[0];
  const int S = scenario.horizon.segments;
  const double horizon_s = S * scenario.horizon.segment_length_s;
  Solution plan;
  plan.num_segments = S;
  plan.mesh = scenario.horizon.node_mesh();
  plan.states = first.states;
  plan.inputs = first.inputs;
  const double rk4 = evaluate_plan(scenario, plan).rk4_max_position_deviation_m;
  const auto end = static_cast<Eigen::Index>(result.open_loop.t_s.size()) - 1;
  EXPECT_NEAR(result.open_loop.t_s.back(), horizon_s, kTimeTolerance_s);
  EXPECT_NEAR(result.open_loop.states(end, 0) - first.states(S, 0), -5.0 * horizon_s, rk4 + 1e-6);
  EXPECT_NEAR(result.open_loop.states(end, 1) - first.states(S, 1), 0.0, rk4 + 1e-6);
  // And every re-plan starts from the drifted plant, not from where the last plan said.
  for (std::size_t p = 1; p < result.plans.size(); ++p) {
    const MpcPlan& previous = result.plans[p - 1];
    const double elapsed_s = result.plans[p].start_time_s - previous.start_time_s;
    const auto node =
        static_cast<Eigen::Index>(std::lround(elapsed_s / scenario.horizon.segment_length_s));
    EXPECT_LT(result.plans[p].states(0, 0), previous.states(node, 0) - 5.0) << "plan " << p;
  }
}

// One rollout: when the planner's model is the world (it knows the wind), the plant's open-loop
// flight of the first plan is the offline re-simulation of that plan, sample for sample.
TEST(Mpc, OpenLoopFlightIsTheOfflineReSimulationToTheBit) {
  const Scenario scenario = load("wind.yaml", {"planner.wind=known", "mpc.duration_s=2.0"});
  const MpcResult result = run_mpc(scenario);
  ASSERT_FALSE(result.plans.empty());
  Solution plan;
  plan.num_segments = scenario.horizon.segments;
  plan.mesh = scenario.horizon.node_mesh();
  plan.states = result.plans[0].states;
  plan.inputs = result.plans[0].inputs;
  const PlanReport report = evaluate_plan(scenario, plan);
  EXPECT_EQ(result.open_loop.t_s, report.simulation.t_s);
  EXPECT_EQ(result.open_loop.states.leftCols(state::kNumUav), report.simulation.states);
}

// ------------------------------------------------------------------------------------------
// Failures and fallbacks.

TEST(Mpc, InjectedFailuresFlyThePreviousPlansRemainingInputs) {
  // Steps 2 and 3 (t = 4 s and 6 s) fail: both fly the plan solved at step 1 (t = 2 s), from
  // 2 and 4 nodes into it.
  const Scenario scenario = load("still_air.yaml", {"mpc.inject_failures_at_steps=[2, 3]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  EXPECT_EQ(result.summary.failed_steps, 2);
  EXPECT_EQ(result.summary.fallbacks_previous_plan, 2);
  EXPECT_EQ(result.summary.fallbacks_straight_level, 0);
  EXPECT_EQ(result.summary.failed_attempts, 0);  // no Ipopt call failed: they were not made
  ASSERT_EQ(result.plans.size(), 3u);            // steps 0, 1 and 4
  ASSERT_TRUE(result.log[1].solved);
  const int previous_index = result.log[1].flown_plan;
  ASSERT_GE(previous_index, 0);
  const MpcPlan& previous = result.plans[static_cast<std::size_t>(previous_index)];
  EXPECT_EQ(previous.step, 1);
  const double T = scenario.horizon.segment_length_s;
  const double replan_s = scenario.mpc->replan_every_s;
  for (const int k : {2, 3}) {
    const MpcStep& step = result.log[static_cast<std::size_t>(k)];
    EXPECT_EQ(step.status, "Injected_Failure") << "step " << k;
    EXPECT_FALSE(step.solved) << "step " << k;
    EXPECT_EQ(step.attempts, 0) << "step " << k;
    EXPECT_EQ(step.iterations, 0) << "step " << k;
    EXPECT_EQ(step.fallback, Fallback::kPreviousPlan) << "step " << k;
    EXPECT_EQ(step.flown_plan, previous_index) << "step " << k;
    EXPECT_NE(step.event.find("failure injected"), std::string::npos) << step.event;
    // Every flown sample of the failed step's period: the previous plan's input at that time
    // of its own clock; node values exactly at node times.
    int nodes_checked = 0;
    for (std::size_t r = 0; r < result.flown.t_s.size(); ++r) {
      const double t = result.flown.t_s[r];
      if (t < step.t_s - kTimeTolerance_s || t >= step.t_s + replan_s - kTimeTolerance_s) continue;
      const double tau = t - previous.start_time_s;
      const auto row = static_cast<Eigen::Index>(r);
      const double node = std::round(tau / T);
      if (std::abs(tau - node * T) < kTimeTolerance_s) {
        const auto j = static_cast<Eigen::Index>(node);
        EXPECT_EQ(result.flown.inputs(row, 0), previous.inputs(j, 0)) << "t = " << t;
        EXPECT_EQ(result.flown.inputs(row, 1), previous.inputs(j, 1)) << "t = " << t;
        ++nodes_checked;
      }
      const Input expected = held_input(previous.inputs, T, tau);
      EXPECT_NEAR(result.flown.inputs(row, 0), expected.accel_mps2, 1e-12) << "t = " << t;
      EXPECT_NEAR(result.flown.inputs(row, 1), expected.bank_rad, 1e-12) << "t = " << t;
    }
    EXPECT_EQ(nodes_checked, 2) << "step " << k;  // a 2 s period of 1 s segments
  }
  // Step 4 solves again, hot-started from the last good plan (step 1's), 6 nodes on.
  EXPECT_TRUE(result.log[4].solved);
  EXPECT_TRUE(result.log[4].warm_start);
  EXPECT_EQ(result.log[4].fallback, Fallback::kNone);
}

TEST(Mpc, FailureAtStepZeroFliesStraightAndLevel) {
  const Scenario scenario = load("still_air.yaml", {"mpc.inject_failures_at_steps=[0]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  const MpcStep& first = result.log[0];
  EXPECT_EQ(first.status, "Injected_Failure");
  EXPECT_FALSE(first.solved);
  EXPECT_FALSE(first.warm_start);
  EXPECT_EQ(first.fallback, Fallback::kStraightLevel);
  EXPECT_EQ(first.flown_plan, -1);
  EXPECT_EQ(result.summary.fallbacks_straight_level, 1);
  const double replan_s = scenario.mpc->replan_every_s;
  for (std::size_t r = 0; r < result.flown.t_s.size(); ++r) {
    const auto row = static_cast<Eigen::Index>(r);
    if (result.flown.t_s[r] > replan_s + kTimeTolerance_s) break;
    if (result.flown.t_s[r] < replan_s - kTimeTolerance_s) {  // step 0's own period
      EXPECT_EQ(result.flown.inputs(row, 0), 0.0) << "t = " << result.flown.t_s[r];
      EXPECT_EQ(result.flown.inputs(row, 1), 0.0) << "t = " << result.flown.t_s[r];
    }
    // Straight and level in still air, up to and including the end of the period: the start's
    // speed and heading held.
    EXPECT_NEAR(result.flown.states(row, 2), scenario.start.speed_mps, 1e-12);
    EXPECT_NEAR(result.flown.states(row, 3), scenario.start.heading_rad, 1e-12);
  }
  // Step 1 has no plan to hot-start from: a cold solve, which succeeds and is flown.
  EXPECT_TRUE(result.log[1].solved);
  EXPECT_FALSE(result.log[1].warm_start);
  ASSERT_FALSE(result.plans.empty());
  EXPECT_EQ(result.plans[0].step, 1);
}

// The yardstick's path and effort terms over a flight with no plan at all (every solve
// fails): straight and level in still air, so the path is speed x duration and no effort.
// With plans, the efforts are the sums over the node times of the inputs flown there.
TEST(Mpc, FlightPathLengthAndEffortsAreTheYardsticks) {
  const Scenario level = load("still_air.yaml", {"mpc.inject_failures_at_steps=[0, 1, 2, 3, 4]"});
  const MpcResult straight = run_mpc(level);
  expect_flight_completed(level, straight);
  EXPECT_NEAR(straight.summary.path_length_m, level.start.speed_mps * level.mpc->duration_s, 1e-9);
  EXPECT_EQ(straight.summary.accel_effort, 0.0);
  EXPECT_EQ(straight.summary.bank_effort, 0.0);

  const Scenario scenario = load("still_air.yaml");
  const MpcResult result = run_mpc(scenario);
  const FlownPath& flown = result.flown;
  double accel = 0.0, bank = 0.0;
  const double T = scenario.horizon.segment_length_s;
  for (int j = 0; j * T <= scenario.mpc->duration_s + kTimeTolerance_s; ++j) {
    const Eigen::Index row = row_at(flown, j * T);
    accel += flown.inputs(row, 0) * flown.inputs(row, 0);
    bank += flown.inputs(row, 1) * flown.inputs(row, 1);
  }
  EXPECT_NEAR(result.summary.accel_effort, accel, 1e-12 * std::max(1.0, accel));
  EXPECT_NEAR(result.summary.bank_effort, bank, 1e-12 * std::max(1.0, bank));
  EXPECT_GT(result.summary.bank_effort, 0.0);  // it turned towards the targets
  // Longer than the straight line from start to end, shorter than flying at top speed.
  const Eigen::Index end = static_cast<Eigen::Index>(flown.t_s.size()) - 1;
  EXPECT_GT(result.summary.path_length_m, std::hypot(flown.states(end, 0), flown.states(end, 1)));
  EXPECT_LT(result.summary.path_length_m, scenario.bounds.speed_max_mps * scenario.mpc->duration_s);
}

// The last good plan runs out: 2 s steps into a 12-segment plan of 1 s segments, so failures
// from step 1 on fly plan 0 from nodes 2, 4, .., 10; at step 6 (node 12, its end) nothing is
// left and the UAV flies straight and level.
TEST(Mpc, FallbackPastTheLastPlansHorizonIsStraightAndLevel) {
  const Scenario scenario = load("still_air.yaml", {"mpc.duration_s=16.0",
                                                    "mpc.inject_failures_at_steps=[1, 2, 3, 4, "
                                                    "5, 6, 7]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  ASSERT_EQ(result.plans.size(), 1u);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].fallback, Fallback::kPreviousPlan) << k;
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].flown_plan, 0) << k;
  }
  for (int k = 6; k <= 7; ++k) {
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].fallback, Fallback::kStraightLevel) << k;
    EXPECT_EQ(result.log[static_cast<std::size_t>(k)].flown_plan, -1) << k;
  }
  // Flown inputs over steps 1..5 are plan 0's at its own clock, all the way to its last node.
  const double T = scenario.horizon.segment_length_s;
  const MpcPlan& plan = result.plans[0];
  for (std::size_t r = 0; r < result.flown.t_s.size(); ++r) {
    const double t = result.flown.t_s[r];
    const auto row = static_cast<Eigen::Index>(r);
    const Input expected = t < 12.0 - kTimeTolerance_s ? held_input(plan.inputs, T, t) : Input{};
    EXPECT_NEAR(result.flown.inputs(row, 0), expected.accel_mps2, 1e-12) << "t = " << t;
    EXPECT_NEAR(result.flown.inputs(row, 1), expected.bank_rad, 1e-12) << "t = " << t;
  }
}

TEST(Mpc, FailedWarmAttemptIsRetriedColdAndTheStepSolves) {
  const Scenario scenario = load("still_air.yaml");
  MpcOptions options;
  options.fail_warm_attempt_at_steps = {2};
  const MpcResult result = run_mpc(scenario, options);
  expect_flight_completed(scenario, result);
  const MpcStep& step = result.log[2];
  EXPECT_TRUE(step.warm_start);
  EXPECT_TRUE(step.retried);
  EXPECT_TRUE(step.solved);
  EXPECT_EQ(step.status, "Solve_Succeeded");
  EXPECT_EQ(step.attempts, 1);  // the injected warm failure makes no Ipopt call
  EXPECT_GT(step.iterations, 0);
  EXPECT_EQ(step.fallback, Fallback::kNone);
  EXPECT_NE(step.event.find("Injected_Warm_Failure"), std::string::npos) << step.event;
  EXPECT_NE(step.event.find("cold retry"), std::string::npos) << step.event;
  ASSERT_GE(step.flown_plan, 0);
  EXPECT_EQ(result.plans[static_cast<std::size_t>(step.flown_plan)].step, 2);
  EXPECT_EQ(result.summary.retries, 1);
  EXPECT_EQ(result.summary.failed_steps, 0);
  // Only step 2 was retried.
  for (const MpcStep& other : result.log) {
    if (other.step != 2) {
      EXPECT_FALSE(other.retried) << "step " << other.step;
    }
  }
}

// ------------------------------------------------------------------------------------------
// The flown path against the plans.

// No wind and stationary targets: the planner's model is the world's, so over the first replan
// period the plant flies exactly the RK4 re-simulation of plan 0 (same T/10 steps, same
// first-order hold of the inputs). It can differ from plan 0's nodes by no more than that
// re-simulation does: the plan's own RK4 deviation (evaluate_plan, as summary.json's
// rk4_max_position_deviation_m). Slack 1e-9 m: the flight and the re-simulation compute the
// same sample times in different orders (t0 + i T/10 against s T + k h), rounding only.
TEST(Mpc, FlownPathFollowsTheFirstPlanWithinItsRk4DeviationForTheFirstPeriod) {
  const Scenario scenario = load("still_air.yaml");
  ASSERT_EQ(scenario.wind.north_mps, 0.0);
  ASSERT_EQ(scenario.wind.east_mps, 0.0);
  const MpcResult result = run_mpc(scenario);
  ASSERT_FALSE(result.plans.empty());
  const MpcPlan& first = result.plans[0];
  ASSERT_EQ(first.step, 0);
  Solution plan;
  plan.num_segments = scenario.horizon.segments;
  plan.mesh = scenario.horizon.node_mesh();
  plan.states = first.states;
  plan.inputs = first.inputs;
  const double deviation = evaluate_plan(scenario, plan).rk4_max_position_deviation_m;
  EXPECT_LT(deviation, 1.0);  // a plan worth following: Hermite-Simpson against RK4, < 1 m
  const double tolerance = deviation + 1e-9;
  const double T = scenario.horizon.segment_length_s;
  const int period_nodes = static_cast<int>(std::lround(scenario.mpc->replan_every_s / T));
  double largest_off = 0.0;
  for (int j = 0; j <= period_nodes; ++j) {
    const Eigen::Index row = row_at(result.flown, j * T);
    const double off = std::hypot(result.flown.states(row, 0) - first.states(j, 0),
                                  result.flown.states(row, 1) - first.states(j, 1));
    EXPECT_LE(off, tolerance) << "node " << j;
    largest_off = std::max(largest_off, off);
  }
  RecordProperty("rk4_deviation_m", std::to_string(deviation));
  RecordProperty("largest_flown_offset_m", std::to_string(largest_off));
}

// The bug that crashed the thesis's hot start (4.11): the start node's uncertainty states were
// left at the previous plan's prediction instead of the plant's. Every plan's node 0 must be the
// plant's state at that step's start, uncertainty included. The world differs from the
// planner's model (drifting targets the planner believes stationary), so the prediction and the
// plant really disagree; step 2 fails, so a start after a fallback is checked too.
TEST(Mpc, EveryPlanStartsFromThePlantsStateUncertaintyIncluded) {
  const Scenario scenario =
      load("still_air.yaml", {"targets[0].drift_north_mps=2.0", "targets[0].drift_east_mps=1.0",
                              "targets[1].drift_north_mps=2.0", "targets[1].drift_east_mps=2.0",
                              "mpc.inject_failures_at_steps=[2]"});
  const MpcResult result = run_mpc(scenario);
  expect_flight_completed(scenario, result);
  const int n = 4 + scenario.num_modelled_targets();
  ASSERT_EQ(n, 6);
  ASSERT_EQ(result.plans.size(), result.log.size() - 1);
  double largest_prediction_error = 0.0;
  for (std::size_t p = 0; p < result.plans.size(); ++p) {
    const MpcPlan& plan = result.plans[p];
    const Eigen::Index row = row_at(result.flown, plan.start_time_s);
    for (int i = 0; i < n; ++i) {
      EXPECT_DOUBLE_EQ(plan.states(0, i), result.flown.states(row, i))
          << "plan " << p << " (step " << plan.step << ") state " << i;
    }
    if (p > 0) {
      const MpcPlan& previous = result.plans[p - 1];
      const auto node = static_cast<Eigen::Index>(std::lround(
          (plan.start_time_s - previous.start_time_s) / scenario.horizon.segment_length_s));
      for (int t = 0; t < 2; ++t) {
        largest_prediction_error =
            std::max(largest_prediction_error,
                     std::abs(previous.states(node, 4 + t) - plan.states(0, 4 + t)));
      }
    }
  }
  // The check above can tell the plant from the prediction: they differ by more than rounding.
  EXPECT_GT(largest_prediction_error, 1e-3);
  RecordProperty("largest_uncertainty_prediction_error", std::to_string(largest_prediction_error));
}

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

}  // namespace
}  // namespace iceplan

namespace iceplan {
namespace {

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
