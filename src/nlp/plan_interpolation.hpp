// A plan carried onto another mesh over the same horizon: the warm start of every pass that
// re-solves on more (or fewer) nodes, coarse-to-fine and mesh refinement alike.
#pragma once

#include <Eigen/Core>

#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// `plan` (a plan of `from`) at the nodes of `to_layout` (the mesh of `to`), as z: each state by
// the cubic Hermite polynomial of its segment of `from` (the end values and the planner model's
// rates there: the collocation's own interpolant), the inputs linearly (their first-order hold).
// At a node both meshes share the values are the plan's, exactly; node 0 is `to`'s start.
Eigen::VectorXd interpolate_plan(const Scenario& from, const Solution& plan, const Scenario& to,
                                 const Layout& to_layout);

}  // namespace iceplan
