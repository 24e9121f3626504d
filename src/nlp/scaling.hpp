// The sizes `solver.scaling: layout` scales the NLP by (the Layout places them in z and g), and
// the objective's factor.
#pragma once

#include <Eigen/Core>

#include "iceplan/scenario.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// Positions by the scenario's reach: the larger of the distance flown at the start speed over
// the horizon and the distance from the start to the farthest target or zone centre (at least
// 1 m). Speed by its upper bound, heading by 1 rad, each uncertainty by its initial value (at
// least 1), acceleration and bank by the larger magnitude of their bounds.
QuantitySizes quantity_sizes(const Scenario& scenario);

// Ipopt's own rule for the objective (nlp_scaling_max_gradient, 100 by default), applied in the
// scaled variables: min(1, max_gradient / max_i |df/dz_i| / variable_scaling_i) over the free
// entries of z (lower < upper) at the starting point.
double objective_scaling(const Eigen::VectorXd& gradient, const Eigen::VectorXd& variable_scaling,
                         const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         double max_gradient = 100.0);

}  // namespace iceplan
