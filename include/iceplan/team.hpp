// Several UAVs on one field (`uavs:`, Scenario::team): the NLP plans them together on the shared
// uncertainty; everything that concerns one UAV alone (its route start, its checks, its files and
// missions) sees it through the one-UAV views made here, so the single-UAV code serves each.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

// The scenario as UAV `uav` of its team alone sees it: its start and bounds, no team and no
// separation; its output directory <output_dir>/<name>. A one-UAV scenario is its own view.
Scenario uav_scenario(const Scenario& scenario, int uav);

// UAV `uav`'s part of a team plan as a one-UAV Solution (its states with the team's U, its inputs
// and route; the team's mesh, multipliers and summary). A one-UAV plan is its own view.
Solution uav_solution(const Solution& plan, int uav);

// The team's flight: each UAV's inputs flown by the one rollout (FirstOrderHoldFlight, the UAV's
// kinematics alone: they do not couple), and every target's uncertainty integrated by RK4 along
// all of them with the observation rates summed; each UAV's position at a step's midpoint is the
// cubic Hermite interpolant of its step's ends. Per UAV: rows at every RK4 step boundary, columns
// as the model's state (N, E, V, psi, then the team's U_0 .. U_{K-1}).
std::vector<Trajectory> fly_team(const Scenario& scenario, const std::vector<Eigen::MatrixXd>& inputs,
                                 const Mesh& mesh, int substeps = kSimulationSubsteps);

}  // namespace iceplan
