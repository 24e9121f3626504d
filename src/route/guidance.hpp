// The start that flies the route: pursuit guidance towards each visit in turn (the wind
// triangle solved for the heading, keep-out circles passed on their tangents), then revisits of
// the longest-unseen targets, or the way home and a loiter over the vessel when recovery is
// asked. Flown through the one RK4 rollout (FirstOrderHoldFlight) in the planner's model, each
// node's input chosen from the state the rollout reaches there, inside every input bound: the
// states and inputs it gives satisfy the model and the bounds by construction.
#pragma once

#include <Eigen/Core>

#include "iceplan/route.hpp"
#include "iceplan/scenario.hpp"

namespace iceplan::route {

// One row [a, phi] per node of scenario.horizon; flying them with simulate_inputs() from the
// start state reproduces the guided flight.
Eigen::MatrixXd guided_inputs(const Scenario& scenario, const Route& route);

}  // namespace iceplan::route
