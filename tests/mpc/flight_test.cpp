// Online flights end to end on small scenarios (tests/data/mpc/): hot start against cold start over
// one flight, a flight in wind, and the first step's open-loop flight against the offline
// re-simulation.
#include <gtest/gtest.h>

#include "iceplan/dynamics.hpp"
#include "iceplan/mpc.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "mpc/mpc_fixtures.hpp"

namespace iceplan {
namespace {

using testing::expect_flight_completed;
using testing::kTimeTolerance_s;
using testing::load;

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
  plan.states = first.solution.states;
  plan.inputs = first.solution.inputs;
  const double rk4 = evaluate_plan(scenario, plan).rk4_max_position_deviation_m;
  const auto end = static_cast<Eigen::Index>(result.open_loop.t_s.size()) - 1;
  EXPECT_NEAR(result.open_loop.t_s.back(), horizon_s, kTimeTolerance_s);
  EXPECT_NEAR(result.open_loop.states(end, 0) - first.solution.states(S, 0), -5.0 * horizon_s,
              rk4 + 1e-6);
  EXPECT_NEAR(result.open_loop.states(end, 1) - first.solution.states(S, 1), 0.0, rk4 + 1e-6);
  // And every re-plan starts from the drifted plant, not from where the last plan said.
  for (std::size_t p = 1; p < result.plans.size(); ++p) {
    const MpcPlan& previous = result.plans[p - 1];
    const double elapsed_s = result.plans[p].start_time_s - previous.start_time_s;
    const auto node =
        static_cast<Eigen::Index>(std::lround(elapsed_s / scenario.horizon.segment_length_s));
    EXPECT_LT(result.plans[p].solution.states(0, 0), previous.solution.states(node, 0) - 5.0)
        << "plan " << p;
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
  plan.states = result.plans[0].solution.states;
  plan.inputs = result.plans[0].solution.inputs;
  const PlanReport report = evaluate_plan(scenario, plan);
  EXPECT_EQ(result.open_loop.t_s, report.simulation.t_s);
  EXPECT_EQ(result.open_loop.states.leftCols(state::kNumUav), report.simulation.states);
}

}  // namespace
}  // namespace iceplan
