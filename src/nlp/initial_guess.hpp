// Initial points of the NLP (thesis 3.9).
#pragma once

#include <Eigen/Core>

#include "iceplan/scenario.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// Straight flight: zero inputs flown from the start state by the one rollout (simulate_inputs,
// RK4 at T/10), uncertainty states included; all inputs 0. Returns z.
Eigen::VectorXd straight_flight_guess(const Scenario& scenario, const Layout& layout);

// Straight flight with zero inputs integrated by the collocation scheme itself: node s+1
// solves segment s's Hermite-Simpson defect by Newton (thesis eq. 2.41), so the initial point
// satisfies every defect (to 1e-12) instead of only approximately (RK4).
Eigen::VectorXd collocation_guess(const Scenario& scenario, const Layout& layout);

// The guess scenario.initial_guess names, its nodes then moved to the allowed side of every
// zone (radially, to 1.1 times a keep-out planning radius or 0.9 times a keep-in one).
Eigen::VectorXd initial_guess(const Scenario& scenario, const Layout& layout);

}  // namespace iceplan
