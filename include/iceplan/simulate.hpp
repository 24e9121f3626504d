// The one rollout: node-wise inputs flown through the continuous model by classical RK4, each
// input linearly interpolated between its nodes (first-order hold). It verifies a plan (the
// flight against the planned nodes), makes the straight-flight initial guess and a hot start's
// rollout and tail, and is the online planner's plant: all of them fly through
// FirstOrderHoldFlight, so they agree to the bit when they fly the same inputs.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/mesh.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

inline constexpr int kSimulationSubsteps = 10;  // RK4 steps per segment: T/10, as the thesis (4.5)

// `inputs` (one row [a, phi] per node, node j at start_time_s + the mesh's time of node j) held
// first-order: linear from node j's input to node j + 1's, the last node's held after it. Flown
// for duration_s in RK4 steps of h = (segment s's length) / substeps within segment s, and of the
// last segment's h after the last node, the last step cut short where the flight ends between
// two. Step boundaries are numbered 0 .. num_steps(): boundary s * substeps is node s, the last
// one the end of the flight. Holds references: `model` and `inputs` must outlive it.
class FirstOrderHoldFlight {
 public:
  FirstOrderHoldFlight(const ContinuousModel& model, const Eigen::MatrixXd& inputs,
                       const Mesh& mesh, double duration_s, double start_time_s = 0.0,
                       int substeps = kSimulationSubsteps);
  // Segments of segment_length_s (as many as `inputs` has after its first row).
  FirstOrderHoldFlight(const ContinuousModel& model, const Eigen::MatrixXd& inputs,
                       double segment_length_s, double duration_s, double start_time_s = 0.0,
                       int substeps = kSimulationSubsteps);
  FirstOrderHoldFlight(const ContinuousModel&, Eigen::MatrixXd&&, double, double, double = 0.0,
                       int = kSimulationSubsteps) = delete;  // would hold a dead temporary
  FirstOrderHoldFlight(const ContinuousModel&, Eigen::MatrixXd&&, const Mesh&, double, double = 0.0,
                       int = kSimulationSubsteps) = delete;

  // The RK4 steps of a flight of duration_s (none for a duration <= 0) on a uniform mesh.
  static int num_steps(double duration_s, double segment_length_s,
                       int substeps = kSimulationSubsteps);
  int num_steps() const { return num_steps_; }

  double time_s(int boundary) const;
  // The input applied from `boundary` on; at the last boundary, the input there.
  Input input(int boundary) const;
  // The state at boundary `step` + 1 from `x`, the state at boundary `step`.
  Eigen::VectorXd step(int step, const Eigen::VectorXd& x) const;

 private:
  // The input `weight` (0 .. 1) of the way through `segment`.
  Input held(int segment, double weight) const;
  // The whole step from `boundary` on, and the time of a boundary from the flight's start.
  double step_length_s(int boundary) const;
  double offset_s(int boundary) const;
  bool last_step_is_short() const { return last_step_s_ != step_length_s(num_steps_ - 1); }

  const ContinuousModel& model_;
  const Eigen::MatrixXd& inputs_;
  Mesh mesh_;
  int substeps_;
  double start_time_s_;
  double duration_s_;
  int num_steps_;
  double last_step_s_;  // the whole step unless the flight ends between two step boundaries
};

// A flight sampled in time, the one sampled-path type: row k of each matrix is at t_s[k]. The
// rollout below fills t_s and states; the online planner's plant (src/mpc/plant.hpp), which
// samples its flight at every RK4 step (T/10), also records the input applied from that time on
// (the last row: the input at the end) and each target's true position (p0 + v t).
struct Trajectory {
  std::vector<double> t_s;
  Eigen::MatrixXd states;   // one row per time, columns as the model's state
  Eigen::MatrixXd inputs;   // a, phi; empty unless recorded
  Eigen::MatrixXd targets;  // per target: north, east; empty unless recorded
};

// The flight of all of `inputs`' segments from x0, sampled at every RK4 step boundary (row
// j * substeps is node j).
Trajectory simulate_inputs(const ContinuousModel& model, const Eigen::VectorXd& x0,
                           const Eigen::MatrixXd& inputs, const Mesh& mesh,
                           int substeps = kSimulationSubsteps, double start_time_s = 0.0);
Trajectory simulate_inputs(const ContinuousModel& model, const Eigen::VectorXd& x0,
                           const Eigen::MatrixXd& inputs, double segment_length_s,
                           int substeps = kSimulationSubsteps, double start_time_s = 0.0);

// The states of a flight flown from node 0 at its nodes 0 .. num_nodes - 1 (row j * substeps),
// one row per node as Solution::states: what a rollout gives a guess or a pass to start from.
Eigen::MatrixXd states_at_nodes(const Trajectory& flight, int num_nodes,
                                int substeps = kSimulationSubsteps);

// Largest horizontal distance between the simulated and the planned position at the nodes.
double max_position_deviation(const Trajectory& simulated, const Solution& plan,
                              int substeps = kSimulationSubsteps);

}  // namespace iceplan
