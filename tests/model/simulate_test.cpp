// The one rollout (iceplan/simulate.hpp): classical RK4 at T/10 over inputs held first-order,
// to the bit, including flights that end between two steps, run past their last node, or are
// flown in pieces as the online planner's plant flies them.
#include "iceplan/simulate.hpp"

#include <gtest/gtest.h>

#include "iceplan/dynamics.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

constexpr double kT = 0.5;  // a segment length whose tenths are not exact in binary

// Inputs that change at every node, so that the hold's interpolation shows.
Eigen::MatrixXd ramp_inputs(int num_nodes) {
  Eigen::MatrixXd inputs(num_nodes, 2);
  for (int j = 0; j < num_nodes; ++j) {
    inputs(j, 0) = 0.7 * j - 1.1;
    inputs(j, 1) = 0.3 * std::sin(j);
  }
  return inputs;
}

ContinuousModel drifting_world() {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 4, 2);
  s.targets[0].drift_north_mps = 1.5;
  s.targets[1].drift_east_mps = -2.0;
  s.wind = {-3.0, 1.0};
  return true_model(s);
}

Eigen::VectorXd start() {
  Eigen::VectorXd x(6);
  x << 0.0, 0.0, 15.0, 1.0, 100.0, 100.0;
  return x;
}

Input between(const Eigen::MatrixXd& inputs, int node, double weight) {
  return {inputs(node, 0) + weight * (inputs(node + 1, 0) - inputs(node, 0)),
          inputs(node, 1) + weight * (inputs(node + 1, 1) - inputs(node, 1))};
}

TEST(Simulate, WholeSegmentsAreRk4AtTenthsOverLinearInputs) {
  const ContinuousModel model = drifting_world();
  const Eigen::MatrixXd inputs = ramp_inputs(4);
  const Trajectory flown = simulate_inputs(model, start(), inputs, kT);
  ASSERT_EQ(flown.states.rows(), 3 * kSimulationSubsteps + 1);
  const double h = kT / kSimulationSubsteps;
  Eigen::VectorXd x = start();
  for (int s = 0; s < 3; ++s) {
    for (int k = 0; k < kSimulationSubsteps; ++k) {
      const int i = s * kSimulationSubsteps + k;
      EXPECT_EQ(flown.t_s[static_cast<std::size_t>(i)], i * h);
      EXPECT_EQ(Eigen::VectorXd(flown.states.row(i).transpose()), x) << "step " << i;
      x = rk4_step(model, i * h, h, x, between(inputs, s, static_cast<double>(k) / 10),
                   between(inputs, s, static_cast<double>(k + 1) / 10));
    }
  }
  EXPECT_EQ(Eigen::VectorXd(flown.states.row(3 * kSimulationSubsteps).transpose()), x);
}

TEST(Simulate, AFlightEndingBetweenStepsCutsItsLastStepShort) {
  const ContinuousModel model = drifting_world();
  const Eigen::MatrixXd inputs = ramp_inputs(4);
  const double start_s = 7.0;
  const FirstOrderHoldFlight flight(model, inputs, kT, 2.25 * kT, start_s);
  ASSERT_EQ(flight.num_steps(), 23);  // 22.5 tenths
  const double h = kT / kSimulationSubsteps;
  EXPECT_EQ(flight.time_s(22), start_s + 22 * h);
  EXPECT_EQ(flight.time_s(23), start_s + 2.25 * kT);
  const Input end = flight.input(23);
  const Input expected = between(inputs, 2, 0.25);
  EXPECT_NEAR(end.accel_mps2, expected.accel_mps2, 1e-15);
  EXPECT_NEAR(end.bank_rad, expected.bank_rad, 1e-15);
  const Eigen::VectorXd x = start();
  EXPECT_EQ(flight.step(22, x),
            rk4_step(model, start_s + 22 * h, 2.25 * kT - 22 * h, x, flight.input(22), end));
}

TEST(Simulate, InputsPastTheLastNodeAreHeld) {
  const ContinuousModel model = drifting_world();
  const Eigen::MatrixXd inputs = ramp_inputs(3);
  const FirstOrderHoldFlight flight(model, inputs, kT, 4 * kT);
  ASSERT_EQ(flight.num_steps(), 4 * kSimulationSubsteps);
  for (const int boundary : {2 * kSimulationSubsteps, 3 * kSimulationSubsteps + 4, 40}) {
    EXPECT_EQ(flight.input(boundary).accel_mps2, inputs(2, 0)) << boundary;
    EXPECT_EQ(flight.input(boundary).bank_rad, inputs(2, 1)) << boundary;
  }
}

TEST(Simulate, StepCountsOfWholeAndPartialFlights) {
  EXPECT_EQ(FirstOrderHoldFlight::num_steps(0.0, kT), 0);
  EXPECT_EQ(FirstOrderHoldFlight::num_steps(1e-12, kT), 1);
  for (const double T : {0.1, 0.3, 0.5, 1.0, 2.0}) {
    for (const int segments : {1, 7, 30, 60, 200}) {
      EXPECT_EQ(FirstOrderHoldFlight::num_steps(segments * T, T), segments * kSimulationSubsteps)
          << segments << " x " << T;
    }
  }
}

// The plant flies each period's plan from its own node 0: in a world without time in it (still
// targets), flying a sequence in two pieces, the second one shifted by the nodes flown, is the
// flight in one to the bit.
TEST(Simulate, AFlightInPiecesIsTheFlightInOne) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 4, 2);
  s.wind = {-3.0, 1.0};
  const ContinuousModel model = true_model(s);
  const Eigen::MatrixXd inputs = ramp_inputs(5);
  const Trajectory whole = simulate_inputs(model, start(), inputs, kT);

  const Eigen::MatrixXd first = inputs.topRows(3), second = inputs.bottomRows(3);
  const Trajectory a = simulate_inputs(model, start(), first, kT);
  const Trajectory b = simulate_inputs(model, a.states.bottomRows(1).transpose(), second, kT,
                                       kSimulationSubsteps, 2 * kT);
  EXPECT_EQ(whole.states.topRows(a.states.rows()), a.states);
  EXPECT_EQ(whole.states.bottomRows(b.states.rows()), b.states);
}

// A mesh given as node times that are those of the uniform one flies the same flight (to
// rounding: j T against a stored time).
TEST(FirstOrderHoldFlight, NodeTimesOfAUniformMeshFlyTheUniformFlight) {
  const ContinuousModel model = drifting_world();
  const Eigen::MatrixXd inputs = ramp_inputs(5);
  std::vector<double> times;
  for (int j = 0; j <= 4; ++j) times.push_back(j * kT);
  const Trajectory uniform = simulate_inputs(model, start(), inputs, kT);
  const Trajectory listed = simulate_inputs(model, start(), inputs, Mesh::from_node_times(times));
  ASSERT_EQ(listed.states.rows(), uniform.states.rows());
  EXPECT_LT((listed.states - uniform.states).cwiseAbs().maxCoeff(), 1e-9);
  for (std::size_t i = 0; i < uniform.t_s.size(); ++i) {
    EXPECT_NEAR(listed.t_s[i], uniform.t_s[i], 1e-12);
  }
}

// A refined mesh takes T_s / 10 steps in segment s: row s * 10 is node s at its own time, and
// inputs that are the first-order hold of the coarse ones fly the coarse flight (to RK4's
// error at the smaller steps).
TEST(FirstOrderHoldFlight, RefinedMeshStepsEachSegmentInTenthsOfItsLength) {
  const ContinuousModel model = drifting_world();
  const Eigen::MatrixXd coarse_inputs = ramp_inputs(3);
  const Mesh coarse = Mesh::uniform(2, 2.0);
  const Mesh fine = coarse.split({4, 1});  // 0, .5, 1, 1.5, 2, 4
  Eigen::MatrixXd fine_inputs(6, 2);
  for (int j = 0; j < 5; ++j)
    fine_inputs.row(j) = coarse_inputs.row(0) * (1 - j / 4.0) + coarse_inputs.row(1) * (j / 4.0);
  fine_inputs.row(5) = coarse_inputs.row(2);
  const Trajectory a = simulate_inputs(model, start(), coarse_inputs, coarse);
  const Trajectory b = simulate_inputs(model, start(), fine_inputs, fine);
  ASSERT_EQ(b.states.rows(), 5 * 10 + 1);
  for (int j = 0; j < fine.num_nodes(); ++j) {
    EXPECT_NEAR(b.t_s[static_cast<std::size_t>(j * 10)], fine.time_s(j), 1e-12);
  }
  EXPECT_NEAR(b.t_s[5], 0.25, 1e-12);  // half of the first 0.5 s segment
  EXPECT_NEAR(b.t_s[45], 3.0, 1e-12);  // half of the 2 s segment
  // Coarse node 1 (t = 2) is fine node 4, coarse node 2 fine node 5.
  EXPECT_LT((b.states.row(40) - a.states.row(10)).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((b.states.row(50) - a.states.row(20)).cwiseAbs().maxCoeff(), 1e-4);
}

// A flight that ends between two steps of a refined mesh, or after its last node.
TEST(FirstOrderHoldFlight, RefinedMeshFlightsEndWhereTheyAreAskedTo) {
  const ContinuousModel model = drifting_world();
  const Eigen::MatrixXd inputs = ramp_inputs(4);
  const Mesh mesh = Mesh::from_node_times({0.0, 0.5, 2.0, 3.0});
  const FirstOrderHoldFlight inside(model, inputs, mesh, 1.23);
  EXPECT_EQ(inside.num_steps(), 10 + 5);  // 10 of 0.05 s, then 0.73 s in steps of 0.15 s
  EXPECT_DOUBLE_EQ(inside.time_s(inside.num_steps()), 1.23);
  const FirstOrderHoldFlight past(model, inputs, mesh, 3.5);
  EXPECT_EQ(past.num_steps(), 30 + 5);  // the last segment's 0.1 s steps after its end
  EXPECT_DOUBLE_EQ(past.time_s(30), 3.0);
  EXPECT_DOUBLE_EQ(past.time_s(past.num_steps()), 3.5);
}

}  // namespace
}  // namespace iceplan
