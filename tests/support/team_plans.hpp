// Team plans built in code for tests: flights whose geometry a test can state in closed form.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solution.hpp"
#include "iceplan/team.hpp"

namespace iceplan::testing {

// A team plan of straight, level flights from each UAV's start (inputs 0), states by fly_team.
inline Solution straight_team_plan(const Scenario& s) {
  Solution plan;
  plan.num_segments = s.horizon.segments;
  plan.mesh = s.horizon.node_mesh();
  std::vector<Eigen::MatrixXd> inputs(s.team.size(),
                                      Eigen::MatrixXd::Zero(s.horizon.segments + 1, 2));
  const std::vector<Trajectory> flights = fly_team(s, inputs, plan.mesh);
  for (std::size_t u = 0; u < s.team.size(); ++u) {
    UavPlan part;
    part.name = s.team[u].name;
    part.inputs = inputs[u];
    part.states = states_at_nodes(flights[u], plan.num_nodes());
    plan.team.push_back(std::move(part));
  }
  plan.states = plan.team[0].states;
  plan.inputs = plan.team[0].inputs;
  return plan;
}

}  // namespace iceplan::testing
