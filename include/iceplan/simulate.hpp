// Verification of a plan: fly its inputs through the continuous model with RK4 (inputs
// linearly interpolated between nodes, first-order hold) and compare with the planned nodes.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

inline constexpr int kSimulationSubsteps = 10;  // RK4 step T/10, as the thesis (4.5)

struct Trajectory {
  std::vector<double> t_s;
  Eigen::MatrixXd states;  // one row per time, columns as the model's state
};

// RK4 from x0 through the nodes' inputs, `substeps` steps per segment.
Trajectory simulate_inputs(const ContinuousModel& model, const Eigen::VectorXd& x0,
                           const Eigen::MatrixXd& inputs, double segment_length_s,
                           int substeps = kSimulationSubsteps);

// Largest horizontal distance between the simulated and the planned position at the nodes.
double max_position_deviation(const Trajectory& simulated, const Solution& plan,
                              int substeps = kSimulationSubsteps);

}  // namespace iceplan
